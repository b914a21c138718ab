"""Blended linear moves: a corner the robot rounds instead of stopping at the via point.

A linear step with ``blend: r`` hands over to the next linear step before it arrives: the next
move starts when this one is ``r`` from its target, and from then on the two motions add up
(velocity blending, as many controllers do it). Each move keeps its own jerk-limited profile
s_i(t) from its own timing, so the blended motion is

- position: p(t) = p_0 + sum_i s_i(t - t_i) (P_i - P_(i-1)),
- orientation: R(t) = R_0 prod_i exp(s_i(t - t_i) [w_i]) with w_i the body-frame rotation
  vector of move i (R_(i-1)^T R_i),

with s_i = 0 before move i starts and 1 after it ends. The platform does not stop at the via
point and passes within r of it; velocities and accelerations of overlapping moves add, so a
blend the joints cannot follow shows up as a ``limits`` finding in the sampled rates. Every
programmed via point is kept: when all moves have ended, the pose is the last target.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError
from hexa_check.kinematics.rotation import exp_so3, matrix_to_rpy, rpy_to_matrix, unwrap_towards
from hexa_check.timing.path import LinearPath
from hexa_check.timing.profile import PathProfile

if TYPE_CHECKING:
    from hexa_check.timing.piece import Piece
    from hexa_check.trajectory.model import Trajectory

FloatArray = NDArray[np.float64]

HANDOVER_BISECTIONS = 60  #: bisection steps for the time at which a move is r from its target


@dataclass(frozen=True)
class BlendedMove:
    """One linear move of a blended chain: when it starts on the chain's clock [s], its path and profile."""

    start_s: float
    path: LinearPath
    profile: PathProfile


@dataclass(frozen=True)
class BlendedPath:
    """Superposed linear moves; u is the time from ``offset_s`` on the chain's clock [s]."""

    moves: tuple[BlendedMove, ...]
    ends_s: FloatArray  #: when each move ends on the chain's clock, (moves,) [s]
    turns: FloatArray  #: roll-pitch-yaw change of each move (its own slerp, unwrapped), (moves, 3) [rad]
    offset_s: float = 0.0  #: chain time of u = 0 (the start of the step this window belongs to) [s]

    @classmethod
    def chain(cls, moves: tuple[BlendedMove, ...]) -> BlendedPath:
        """The chain of ``moves`` (windows are copies with another ``offset_s``)."""
        ends = np.array([move.start_s + move.profile.duration_s for move in moves])
        turns = np.array([move.path.poses(np.ones(1))[0, 3:] - move.path.start[3:] for move in moves])
        return cls(moves, ends, turns)

    def poses(self, u: FloatArray) -> FloatArray:
        """Poses (M, 6) [m, rad] at times u (M,) [s] from the window's start.

        Only the moves under way between the earliest and latest of these times are evaluated:
        the moves before them have ended (the pose starts from the via point where the first
        unfinished one begins), the moves after them have not begun.
        """
        t = np.asarray(u, dtype=float) + self.offset_s
        if t.size == 0:
            return np.empty((0, 6))
        unfinished = np.flatnonzero(self.ends_s > t.min())
        first = int(unfinished[0]) if unfinished.size else len(self.moves) - 1  # all before it have ended
        base = self.moves[first].path.start
        position = np.broadcast_to(base[:3], (t.size, 3)).copy()
        R = np.broadcast_to(rpy_to_matrix(base[3:]), (t.size, 3, 3))
        reference = np.broadcast_to(base[3:], (t.size, 3)).copy()
        for i in range(first, len(self.moves)):
            move = self.moves[i]
            if move.start_s >= t.max():  # not begun at any of these times, nor any after it
                break
            local = np.clip(t - move.start_s, 0.0, move.profile.duration_s)
            s, _, _ = move.profile.evaluate(local)
            s = np.where(local >= move.profile.duration_s, 1.0, s)
            position += s[:, None] * (move.path.end[:3] - move.path.start[:3])
            if move.path.rotvec.any():
                R = R @ exp_so3(s[:, None] * move.path.rotvec)
            reference += s[:, None] * self.turns[i]
        rpy = unwrap_towards(matrix_to_rpy(R), reference)
        return np.concatenate([position, rpy], axis=1)


def handover_time(move: LinearPath, profile: PathProfile, radius_m: float) -> float:
    """Time into ``move`` [s] at which it is ``radius_m`` from its target (s = 1 - r / length)."""
    goal = 1.0 - radius_m / move.length_m
    lo, hi = 0.0, profile.duration_s
    for _ in range(HANDOVER_BISECTIONS):
        middle = 0.5 * (lo + hi)
        s, _, _ = profile.evaluate(np.array([middle]))
        lo, hi = (middle, hi) if s[0] < goal else (lo, middle)
    return hi


def blend_pieces(pieces: list[Piece], trajectory: Trajectory) -> list[Piece]:
    """Join the pieces of blended linear steps into chains on one clock (later pieces start earlier).

    ``pieces`` are timed rest to rest, one per step, in order. A blend must hand over to a linear
    move, and its radius may be at most half of either move's length [m].
    """
    out: list[Piece] = []
    shift = 0.0  # how much earlier than rest to rest the current piece starts [s]
    k = 0
    while k < len(pieces):
        chain = [pieces[k]]
        while _blends(chain[-1]):
            _check_blend(chain[-1], pieces[k + len(chain)] if k + len(chain) < len(pieces) else None, trajectory)
            chain.append(pieces[k + len(chain)])
        if len(chain) == 1:
            out.append(replace(chain[0], start_s=chain[0].start_s - shift))
            k += 1
            continue
        start = chain[0].start_s - shift
        moves, starts = [], [0.0]
        for j, piece in enumerate(chain):
            assert isinstance(piece.path, LinearPath) and piece.profile is not None
            moves.append(BlendedMove(starts[-1], piece.path, piece.profile))
            if j + 1 < len(chain):
                radius = piece.step.blend_m or 0.0
                starts.append(starts[-1] + handover_time(piece.path, piece.profile, radius))
        end = starts[-1] + chain[-1].duration_s
        path = BlendedPath.chain(tuple(moves))
        bounds = [*starts, end]
        for j, piece in enumerate(chain):
            window = replace(path, offset_s=bounds[j])
            out.append(replace(piece, start_s=start + bounds[j], duration_s=bounds[j + 1] - bounds[j], path=window))
        rest_to_rest = sum(piece.duration_s for piece in chain)
        shift += rest_to_rest - end
        k += len(chain)
    return out


def _blends(piece: Piece) -> bool:
    """Whether ``piece``'s step asks to blend into the next one."""
    return piece.step.kind == "linear" and bool(piece.step.blend_m)


def _check_blend(piece: Piece, following: Piece | None, trajectory: Trajectory) -> None:
    """A clear input error when ``piece``'s blend cannot be built (lengths in the file's unit)."""
    step, file = piece.step, trajectory.file
    radius = step.blend_m or 0.0
    unit, per_m = trajectory.units.length, 1.0 / trajectory.units.length_to_m
    if following is None:
        raise InputError("blend: expected a linear move after this one to blend into, got the end", file, step.line)
    if following.step.kind != "linear":
        raise InputError(
            f"blend: expected a linear move after this one to blend into, got a {following.step.kind} step",
            file,
            step.line,
        )
    for which, other in (("this move", piece), ("the next move", following)):
        assert isinstance(other.path, LinearPath)
        if radius > other.path.length_m / 2.0 + 1e-12:
            raise InputError(
                f"blend: radius {radius * per_m:.6g} {unit} is more than half of {which} "
                f"({other.path.length_m * per_m:.6g} {unit} long), expected at most "
                f"{other.path.length_m * per_m / 2.0:.6g} {unit}",
                file,
                step.line,
            )
