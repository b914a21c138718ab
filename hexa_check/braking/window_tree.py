"""The screen's proof of independent-model stops, refined window by window where it falls short.

A stop [0, T] is cut into windows by boundaries on a dyadic grid of the travel measure u in
[0, 1] (t = T (1 - sqrt(1 - u)): equal travel for a linear fall of speed, so the early, fast
windows are short), at most ``2 ** DEPTH`` windows. Every window is bounded from its two
boundary states with the single-ended rule of docs/certified_bounds.md, section 4
(hexa_check.index.bounds.node_windows_bounds); any partition of a stop gives a proven bound
(section 7). A window whose bound falls short of its stop's wanted bound (or whose cone margin
is not proven) is split at its u-midpoint: only the new midpoint state is computed (closed-form
joint state, direct kinematics warm-started from the window's start or from the seed's same
boundary, the boundary constants), every other boundary is kept. A split window's bound is the better of its own and
the smaller of its two halves'; a stop's bound is the smallest over its windows.

Start partitions: every ``SEED_EVERY``-th stop starts from one window; the stops between start
from the windows both neighbouring seeds ended with (the common coarsening of their partitions:
neighbouring stops, a controller period apart, need about the same windows), their boundaries
solved across the stops from the seed's (_Group.solve_start). The start sets only the cost,
never a window's bound.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.windows import stop_acceleration_bound, stop_segments
from hexa_check.index.bounds import COSTLY_ROWS, PoseConstants, boundary_states, certifiable, node_windows_bounds
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_OK, direct_sequences
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

DEPTH = 6  #: a window is split at most this many times: 2 ** DEPTH windows per stop at most
GRID = 1 << DEPTH  #: boundaries sit at u = g / GRID, g = 0 .. GRID
SEED_EVERY = 8  #: stops whose partition is found from one window up; the stops between inherit theirs
GROUP_STOPS = 8_192  #: stops proven at once (bounds the working memory)
JUMP_M = 0.05  #: direct kinematics' branch-jump step [m or rad] (as for followed stops)
#: a boundary is continued from its seed's (same grid position) only within this joint distance [rad]
ANCHOR_RAD = 0.02

#: split masks, one per stop: bit h set = the window at heap position h (level L, j-th of 2^L:
#: h = 2^L + j) is split; 0 = one window

#: the wanted bound of stops from their standstill: (stops, as indices into ``picked``; their
#: standstill I [m], NaN where unresolved) -> the bound [m] each stop's windows are refined to
WantedRule = Callable[[NDArray[np.intp], FloatArray], FloatArray]


@dataclass
class WindowProof:
    """Per stop: the proven lower bound of I [m] over the whole stop (-inf: not proven), whether
    every passive-cone margin is proven >= 0, and the windows it used; the proof's size."""

    bound: FloatArray  #: (N,) [m]
    cones: NDArray[np.bool_]  #: (N,)
    masks: NDArray[np.uint64]  #: (N,) the split windows (heap bits, see START)
    #: per stop, its standstill boundary (the last): whether the proof computed it (stops with a
    #: finite duration), its pose (N, 6), I [m] (NaN: unresolved) and whether direct kinematics
    #: and I resolved there; the braking check takes its standstill from here
    end_known: NDArray[np.bool_]
    end_pose: FloatArray
    end_index: FloatArray
    end_ok: NDArray[np.bool_]
    windows: int = 0  #: windows bounded (the proof's cost)
    boundaries: int = 0  #: boundary states computed
    continued: int = 0  #: of them, solved from a seed's boundary (not along their own stop)


def window_tree_proof(
    samples: SampledTrajectory,
    picked: NDArray[np.intp],
    duration: FloatArray,
    wanted: FloatArray | WantedRule,
) -> WindowProof:
    """Prove the independent-model stops from samples ``picked`` (N,) clear, window by window.

    ``duration`` (N,) [s] (a stop with a non-finite one is not proven), ``wanted`` (N,) [m] or a
    WantedRule (evaluated once each stop's standstill is solved): a window is split until its
    bound reaches its stop's value (inf: to the depth limit) and its cone margin is proven >= 0.
    """
    n = picked.size
    out = WindowProof(
        np.full(n, -np.inf), np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.uint64),
        np.zeros(n, dtype=np.bool_), np.full((n, 6), np.nan), np.full(n, np.nan), np.zeros(n, dtype=np.bool_),
    )  # fmt: skip
    if n == 0 or not certifiable(samples.robot):  # nothing to prove, or no proven bound at all
        return out
    provable = np.isfinite(duration)
    seeds = np.zeros(n, dtype=np.bool_)
    seeds[::SEED_EVERY] = True
    seeds[-1] = True
    anchors = _Anchors()
    _prove(samples, picked, duration, wanted, np.flatnonzero(provable & seeds), out, anchors)
    at = np.flatnonzero(seeds)
    after = np.clip(np.searchsorted(at, np.arange(n)), 0, at.size - 1)
    before = np.clip(np.searchsorted(at, np.arange(n), side="right") - 1, 0, at.size - 1)
    others = np.flatnonzero(provable & ~seeds)
    out.masks[others] = out.masks[at[before[others]]] & out.masks[at[after[others]]]
    anchors.finish(samples.joints[picked])
    _prove(samples, picked, duration, wanted, others, out, anchors, at[before])
    return out


def _wanted_of(wanted: FloatArray | WantedRule, group: NDArray[np.intp]) -> Callable[[FloatArray], FloatArray]:
    """The wanted bounds of the stops ``group`` from their standstill I (given, or by the rule)."""
    if callable(wanted):
        return lambda end_index: wanted(group, end_index)
    return lambda _end_index: wanted[group]


class _Anchors:
    """The seeds' boundary states (stop, grid position g, joints, pose, resolved), which the
    boundaries of the stops after each seed are continued from (see _Group.solve_start)."""

    def __init__(self) -> None:
        self.parts: list[tuple[NDArray[np.intp], NDArray[np.int64], FloatArray, FloatArray, NDArray[np.bool_]]] = []

    def add(
        self, stop: NDArray[np.intp], g: NDArray[np.int64], x: FloatArray, pose: FloatArray, ok: NDArray[np.bool_]
    ) -> None:
        self.parts.append((stop, g, x, pose, ok))

    def finish(self, trip_joints: FloatArray) -> None:
        """Sort by (stop, g); ``trip_joints`` (N, 6) [rad]: every stop's joints at its trip."""
        stop = np.concatenate([p[0] for p in self.parts]) if self.parts else np.empty(0, dtype=np.intp)
        g = np.concatenate([p[1] for p in self.parts]) if self.parts else np.empty(0, dtype=np.int64)
        order = np.argsort(stop * (GRID + 1) + g, kind="stable")
        self.key = (stop * (GRID + 1) + g)[order]
        cat = (lambda i: np.concatenate([p[i] for p in self.parts])[order]) if self.parts else None
        self.joints = trip_joints[stop[order]] + cat(2) if cat else np.empty((0, 6))
        self.pose = cat(3) if cat else np.empty((0, 6))
        self.ok = cat(4) if cat else np.empty(0, dtype=np.bool_)


def _prove(
    samples: SampledTrajectory,
    picked: NDArray[np.intp],
    duration: FloatArray,
    wanted: FloatArray | WantedRule,
    stops: NDArray[np.intp],
    out: WindowProof,
    anchors: _Anchors,
    anchor_of: NDArray[np.intp] | None = None,
) -> None:
    """Prove ``stops`` (indices into ``picked``) from their start masks, group by group (in place).
    Without ``anchor_of`` the stops' boundaries are recorded in ``anchors``; with it (N,), each
    stop's first boundaries are continued from those of the seed ``anchor_of`` names."""
    for first in range(0, stops.size, GROUP_STOPS):
        group = stops[first : first + GROUP_STOPS]
        proof = _Group(samples, picked[group], duration[group], _wanted_of(wanted, group), out.masks[group])
        if anchor_of is not None:
            proof.anchors, proof.anchor = anchors, anchor_of[group]
        proof.run(out, group)
        if anchor_of is None:
            d = proof.nodes
            anchors.add(group[d["stop"]], d["g"], d["x"], d["pose"], d["ok"])


#: what each boundary state holds: name -> (shape per boundary, dtype)
_NODE_FIELDS: dict[str, tuple[tuple[int, ...], type]] = {
    "stop": ((), np.intp),
    "g": ((), np.int64),
    "t": ((), np.float64),
    "x": ((6,), np.float64),  # joint displacement from the trip state [rad]
    "v": ((6,), np.float64),  # joint velocity [rad/s]
    "pose": ((6,), np.float64),
    "ok": ((), np.bool_),
    "index": ((), np.float64),
    "sigma_b": ((), np.float64),
    "wa": ((), np.float64),
    "cond": ((6,), np.float64),
    "um": ((6,), np.float64),
    "sm": ((6,), np.float64),
    "twist": ((4,), np.float64),
}


class _Nodes:
    """Boundary states, appended round by round (capacity doubles)."""

    def __init__(self, capacity: int) -> None:
        self.size = 0
        self.data: dict[str, NDArray[Any]] = {
            k: np.empty((capacity, *shape), dtype=dt) for k, (shape, dt) in _NODE_FIELDS.items()
        }

    def append(self, **values: NDArray[np.generic]) -> slice:
        count = next(iter(values.values())).shape[0]
        if self.size + count > self.data["t"].shape[0]:
            capacity = max(self.data["t"].shape[0] * 3 // 2, self.size + count)
            for k, a in self.data.items():
                grown = np.empty((capacity, *a.shape[1:]), dtype=a.dtype)
                grown[: self.size] = a[: self.size]
                self.data[k] = grown
        rows = slice(self.size, self.size + count)
        for k, a in values.items():
            self.data[k][rows] = a
        self.size += count
        return rows

    def __getitem__(self, name: str) -> NDArray[Any]:
        """The field ``name`` of every boundary so far (a view)."""
        return self.data[name][: self.size]

    def constants(self) -> PoseConstants:
        """The bounds' constants of every boundary so far (views; no joint margins: not used)."""
        return PoseConstants(
            self["index"], self["sigma_b"], self["wa"], self["cond"], self["um"], self["sm"],
            np.broadcast_to(np.float64(0.0), (self.size, 6)),
        )  # fmt: skip


class _Group:
    """One group of stops: its boundary states and windows, refined round by round."""

    def __init__(
        self,
        samples: SampledTrajectory,
        picked: NDArray[np.intp],
        duration: FloatArray,
        wanted: Callable[[FloatArray], FloatArray],
        masks: NDArray[np.uint64],
    ) -> None:
        """``wanted``: the stops' wanted bounds [m] from their standstill I [m] (see WantedRule)."""
        robot = samples.robot
        self.samples, self.robot, self.lim = samples, robot, robot.braking_limits
        self.v0, self.a0 = samples.joint_velocity[picked], samples.joint_acceleration[picked]
        self.q0, self.pose0 = samples.joints[picked], samples.poses[picked]
        self.trip_ok = samples.index_status[picked] == kernels.STATUS_OK
        self.duration, self.wanted_of, self.masks = duration, wanted, masks.copy()
        self.wanted = np.full(picked.size, np.inf)  #: set once the standstills are solved (run)
        self.accel = stop_acceleration_bound(self.a0, self.lim.acceleration)
        self.nodes = _Nodes(3 * picked.size + 16)
        self.anchors: _Anchors | None = None
        self.anchor: NDArray[np.intp] | None = None  #: per stop, the seed its boundaries continue from
        self.continued = 0

    def _anchored(
        self, stop: NDArray[np.intp], g: NDArray[np.int64], joints: FloatArray
    ) -> tuple[NDArray[np.intp], NDArray[np.bool_]]:
        """Per boundary (stop, grid position g, joints (B, 6) [rad]): the row of its seed's same
        boundary in ``anchors``, and whether that one resolved and lies within ``ANCHOR_RAD`` of
        ``joints`` (every joint)."""
        if self.anchors is None or self.anchor is None or not self.anchors.key.size:
            return np.zeros(stop.size, dtype=np.intp), np.zeros(stop.size, dtype=np.bool_)
        key = self.anchor[stop] * (GRID + 1) + g
        at = np.clip(np.searchsorted(self.anchors.key, key), 0, self.anchors.key.size - 1)
        found = (self.anchors.key[at] == key) & self.anchors.ok[at]
        found &= np.abs(joints - self.anchors.joints[at]).max(axis=1) <= ANCHOR_RAD
        return at, found

    def solve_start(
        self, stop: NDArray[np.intp], g: NDArray[np.int64], joints: FloatArray, starts: NDArray[np.bool_]
    ) -> tuple[FloatArray, NDArray[np.bool_]]:
        """Direct kinematics of the start boundaries (per stop in time order; ``starts``: its trip).

        A seed's boundaries are one warm-started sequence from the trip pose. A stop whose every
        boundary after the trip is also one of its seed's, each within ``ANCHOR_RAD`` of its joints
        (every joint), is solved across the stops instead: per seed boundary, a sequence from the
        seed's pose through the same boundary of each stop after it (neighbouring stops, a
        controller period apart: close poses; the branch-jump checks apply between them); a row
        after a failure in its sequence counts as unresolved. Returns poses
        (B, 6) and whether each resolved (B,).
        """
        poses, ok = np.full((stop.size, 6), np.nan), np.zeros(stop.size, dtype=np.bool_)
        at, found = self._anchored(stop, g, joints)
        every = np.bincount(stop, weights=~(found | starts), minlength=self.masks.size) == 0
        anchored = every[stop] & ~starts
        self.continued += int(anchored.sum())
        # the trip of a stop continued across the stops heads no sequence: its pose is the sample's
        # own (direct kinematics from it would return it), resolved where the sample's index is
        lone_trip = every[stop] & starts
        trips = np.flatnonzero(lone_trip)
        poses[trips], ok[trips] = self.pose0[stop[trips]], self.trip_ok[stop[trips]]
        own = np.flatnonzero(~(anchored | lone_trip))  # whole stops in time order
        col = np.flatnonzero(anchored)
        joints_rows, guesses, restart = [joints[own]], [self.pose0[stop[own]]], [starts[own]]
        if col.size:
            assert self.anchors is not None
            col = col[np.argsort(at[col] * self.masks.size + stop[col], kind="stable")]
            seq, first = np.unique(at[col], return_index=True)
            rows = np.arange(col.size) + np.searchsorted(first, np.arange(col.size), side="right")
            head = first + np.arange(seq.size)  # the seed's row heads each sequence
            total = col.size + seq.size
            j_col, p_col, r_col = np.empty((total, 6)), np.empty((total, 6)), np.zeros(total, dtype=np.bool_)
            j_col[head], p_col[head], r_col[head] = self.anchors.joints[seq], self.anchors.pose[seq], True
            j_col[rows], p_col[rows] = joints[col], self.anchors.pose[at[col]]
            joints_rows.append(j_col)
            guesses.append(p_col)
            restart.append(r_col)
        solution = direct_sequences(
            self.robot, np.concatenate(joints_rows), np.concatenate(guesses), np.concatenate(restart), jump_m=JUMP_M,
            min_rows=COSTLY_ROWS, whole_sequences=True,
        )  # fmt: skip
        good = solution.status == DK_OK
        poses[own], ok[own] = solution.poses[: own.size], good[: own.size]
        if col.size:
            good_col = good[own.size :]
            # unresolved from the first failure of its sequence on (head included)
            failures = np.cumsum(~good_col)
            since_head = failures - np.repeat(failures[head] - (~good_col[head]), np.diff(np.append(head, total)))
            poses[col] = solution.poses[own.size :][rows]
            ok[col] = (since_head == 0)[rows]
        return poses, ok

    def _times(self, stop: NDArray[np.intp], g: NDArray[np.int64]) -> FloatArray:
        fraction = 1.0 - np.sqrt(1.0 - g / GRID)
        fraction[g == GRID] = 1.0
        return np.asarray(self.duration[stop] * fraction)

    def _segments(
        self, stop: NDArray[np.intp], begin: FloatArray, end: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
        return stop_segments(self.v0, self.a0, self.lim.acceleration, self.lim.jerk, stop, begin, end)

    def _states(self, rows: slice, accel: FloatArray) -> None:
        """Boundary constants and twists at node ``rows`` (poses and DK status already set)."""
        d = self.nodes.data
        base, status, twist = boundary_states(self.robot, d["pose"][rows], d["v"][rows], accel)
        d["index"][rows], d["sigma_b"][rows], d["wa"][rows] = base.index, base.sigma_b, base.wa_norm
        d["cond"][rows], d["um"][rows], d["sm"][rows] = base.conditioning, base.universal_margin, base.spherical_margin
        d["twist"][rows] = twist
        d["ok"][rows] &= status == kernels.STATUS_OK

    def _bounds(
        self, stop: NDArray[np.intp], left: NDArray[np.intp], right: NDArray[np.intp], low: FloatArray, high: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """Each window's own bound of I [m] and of the cone margins [rad] from its two ends (-inf:
        not proven): joint_windows_twist_bounds' rule, one window per row."""
        nodes = self.nodes
        lowest, cone = node_windows_bounds(
            self.robot, nodes.constants(), nodes["twist"], nodes["v"], nodes["x"], nodes["t"],
            left, right, stop, low, high, self.accel, self.lim.jerk, self.wanted[stop],
        )  # fmt: skip
        resolved = nodes["ok"][left] & nodes["ok"][right]
        return np.where(resolved, lowest, -np.inf), np.where(resolved, cone, -np.inf)

    def run(self, out: WindowProof, group: NDArray[np.intp]) -> None:
        """Prove every stop of the group; write bound, cones and masks into ``out`` at ``group``."""
        nodes = self.nodes
        stop, level, g0 = _leaves(self.masks)
        # the start nodes, per stop in time order: each window's start, then the stop's end
        count = np.bincount(stop, minlength=self.masks.size)
        first_window = np.concatenate([[0], np.cumsum(count)[:-1]])
        left = np.arange(stop.size) + stop  # one end node per stop before it
        ends = first_window + count - 1 + np.arange(self.masks.size) + 1
        n_nodes = stop.size + self.masks.size
        node_stop = np.empty(n_nodes, dtype=np.intp)
        node_g = np.empty(n_nodes, dtype=np.int64)
        node_stop[left], node_g[left] = stop, g0
        node_stop[ends], node_g[ends] = np.arange(self.masks.size), GRID
        node_t = self._times(node_stop, node_g)
        t0, t1 = node_t[left], node_t[left + 1]
        x, v, a, low, high = self._segments(stop, t0, t1)
        node_x, node_v, node_a = np.zeros((n_nodes, 6)), np.empty((n_nodes, 6)), np.empty((n_nodes, 6))
        starts = node_g == 0
        node_v[starts], node_a[starts] = self.v0[node_stop[starts]], self.a0[node_stop[starts]]
        node_x[left + 1], node_v[left + 1], node_a[left + 1] = x, v, a
        node_pose, node_ok = self.solve_start(node_stop, node_g, self.q0[node_stop] + node_x, starts)
        rows = nodes.append(stop=node_stop, g=node_g, t=node_t, x=node_x, v=node_v, pose=node_pose, ok=node_ok)
        self._states(rows, node_a)
        end_rows = rows.start + ends
        end_ok = nodes["ok"][end_rows]
        end_index = np.where(end_ok, nodes["index"][end_rows], np.nan)
        self.wanted = np.asarray(self.wanted_of(end_index), dtype=np.float64)
        out.end_known[group], out.end_pose[group] = True, nodes["pose"][end_rows]
        out.end_index[group], out.end_ok[group] = end_index, end_ok
        boundaries = n_nodes
        # the windows, round by round: a round's windows are the halves of the last round's short ones
        w_stop, w_level, w_g0, w_left, w_right = stop, level, g0, rows.start + left, rows.start + left + 1
        own_i, own_c = self._bounds(w_stop, w_left, w_right, low, high)
        rounds = [(own_i, own_c, np.full(stop.size, -1, dtype=np.intp))]
        offset, windows = 0, stop.size
        while True:
            d = nodes.data  # (grown buffers are new arrays)
            short = (own_i < self.wanted[w_stop]) | (own_c < 0)
            short &= (w_level < DEPTH) & d["ok"][w_left] & d["ok"][w_right]
            split = np.flatnonzero(short)
            if split.size == 0:
                break
            s_stop, s_level, s_g0 = w_stop[split], w_level[split], w_g0[split]
            s_left, s_right = w_left[split], w_right[split]
            heap = (np.int64(1) << s_level) + (s_g0 >> (DEPTH - s_level))
            # (windows come sorted by stop: OR each stop's split bits in one reduction)
            first = np.flatnonzero(np.r_[True, s_stop[1:] != s_stop[:-1]])
            bits = np.bitwise_or.reduceat(np.left_shift(np.uint64(1), heap.astype(np.uint64)), first)
            self.masks[s_stop[first]] |= bits
            g_mid = s_g0 + (GRID >> (s_level + 1))
            t_mid = self._times(s_stop, g_mid)
            both = self._segments(np.repeat(s_stop, 2), np.stack([d["t"][s_left], t_mid], axis=1).ravel(),
                                  np.stack([t_mid, d["t"][s_right]], axis=1).ravel())  # fmt: skip
            x, v, a = both[0][::2], both[1][::2], both[2][::2]
            # direct kinematics of each midpoint warm-started from its window's start, or from the
            # seed's same boundary where solve_start's rule allows (a pair per midpoint: the head,
            # already solved, gives the assembly mode's sign check)
            head_joints, head_pose = self.q0[s_stop] + d["x"][s_left], d["pose"][s_left]
            mid_joints = self.q0[s_stop] + x
            at, found = self._anchored(s_stop, g_mid, mid_joints)
            self.continued += int(found.sum())
            if found.any():
                assert self.anchors is not None
                head_joints[found], head_pose[found] = self.anchors.joints[at[found]], self.anchors.pose[at[found]]
            pair_joints = np.stack([head_joints, mid_joints], axis=1).reshape(-1, 6)
            guesses = np.repeat(head_pose, 2, axis=0)
            restart = np.zeros(2 * split.size, dtype=np.bool_)
            restart[::2] = True
            solution = direct_sequences(
                self.robot, pair_joints, guesses, restart, jump_m=JUMP_M, min_rows=COSTLY_ROWS, whole_sequences=True
            )  # pairs are never cut
            status = solution.status.reshape(-1, 2)
            mid_rows = nodes.append(
                stop=s_stop, g=g_mid, t=t_mid, x=x, v=v, pose=solution.poses[1::2],
                ok=(status[:, 0] == DK_OK) & (status[:, 1] == DK_OK),
            )  # fmt: skip
            self._states(mid_rows, a)
            mid = np.arange(mid_rows.start, mid_rows.stop)
            boundaries += split.size
            # the halves: (start, midpoint), (midpoint, end), in pairs
            w_stop = np.repeat(s_stop, 2)
            w_level = np.repeat(s_level + 1, 2)
            w_g0 = np.stack([s_g0, g_mid], axis=1).ravel()
            w_left = np.stack([s_left, mid], axis=1).ravel()
            w_right = np.stack([mid, s_right], axis=1).ravel()
            low, high = both[3], both[4]  # the halves in pairs, as the windows below
            own_i, own_c = self._bounds(w_stop, w_left, w_right, low, high)
            rounds.append((own_i, own_c, np.repeat(offset + split, 2)))
            offset += rounds[-2][0].size
            windows += w_stop.size
        bound, cones = _combine(rounds, stop, self.masks.size)
        out.bound[group], out.cones[group], out.masks[group] = bound, cones, self.masks
        out.windows += windows
        out.boundaries += boundaries
        out.continued += self.continued


def _leaves(masks: NDArray[np.uint64]) -> tuple[NDArray[np.intp], NDArray[np.int64], NDArray[np.int64]]:
    """The windows of the partitions ``masks`` (one per stop): (stop, level, grid start g0), sorted
    by stop and then by time."""
    n = masks.size
    present = np.ones((n, 1), dtype=np.bool_)
    stops, levels, starts = [], [], []
    for level in range(DEPTH + 1):
        width = 1 << level
        if level < DEPTH:
            heap = (np.uint64(width) + np.arange(width, dtype=np.uint64))[None, :]
            split = present & ((masks[:, None] >> heap) & np.uint64(1)).astype(np.bool_)
        else:
            split = np.zeros_like(present)
        s, j = np.nonzero(present & ~split)
        stops.append(s)
        levels.append(np.full(s.size, level, dtype=np.int64))
        starts.append(j.astype(np.int64) << (DEPTH - level))
        if not split.any():  # no deeper windows
            break
        present = np.repeat(split, 2, axis=1)
    stop, depth, g0 = np.concatenate(stops), np.concatenate(levels), np.concatenate(starts)
    order = np.lexsort((g0, stop))
    return stop[order].astype(np.intp), depth[order], g0[order]


def _combine(
    rounds: list[tuple[FloatArray, FloatArray, NDArray[np.intp]]], top_stop: NDArray[np.intp], n: int
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Per stop: the smallest window bound of I and whether every cone margin is proven, a split
    window's bound being max(its own, min(its halves')); ``rounds``: per round the windows' own
    bounds of I and of the cones and their parents (global window ids; -1 for the start windows)."""
    index = np.concatenate([r[0] for r in rounds])
    cone = np.concatenate([r[1] for r in rounds])
    # global ids: round r's windows follow rounds 0 .. r-1
    offsets = np.cumsum([0] + [r[0].size for r in rounds])
    for r in range(len(rounds) - 1, 0, -1):
        ids = np.arange(offsets[r], offsets[r + 1])
        parent = rounds[r][2][::2]
        halves_i = np.minimum(index[ids[::2]], index[ids[1::2]])
        halves_c = np.minimum(cone[ids[::2]], cone[ids[1::2]])
        index[parent] = np.maximum(index[parent], halves_i)
        cone[parent] = np.maximum(cone[parent], halves_c)
    bound, cone_min = np.full(n, np.inf), np.full(n, np.inf)
    first = np.flatnonzero(np.r_[True, top_stop[1:] != top_stop[:-1]])  # (sorted by stop)
    bound[top_stop[first]] = np.minimum.reduceat(index[: offsets[1]], first)
    cone_min[top_stop[first]] = np.minimum.reduceat(cone[: offsets[1]], first)
    return bound, np.asarray(cone_min >= 0, dtype=np.bool_)
