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
from hexa_check.kinematics.rotation import matrix_to_rpy, rpy_to_matrix
from hexa_check.timing.path import LinearPath, _exp_so3, _unwrap_towards
from hexa_check.timing.profile import PathProfile

if TYPE_CHECKING:
    from hexa_check.sampling import Piece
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
    offset_s: float = 0.0  #: chain time of u = 0 (the start of the step this window belongs to) [s]

    def progress(self, t: FloatArray) -> FloatArray:
        """s_i at chain times t, shape (M, moves): 0 before a move starts, 1 after it ends."""
        out = np.empty((t.size, len(self.moves)))
        for i, move in enumerate(self.moves):
            local = np.clip(t - move.start_s, 0.0, move.profile.duration_s)
            s, _, _ = move.profile.evaluate(local)
            out[:, i] = np.where(local >= move.profile.duration_s, 1.0, s)
        return out

    def poses(self, u: FloatArray) -> FloatArray:
        """Poses (M, 6) [m, rad] at times u (M,) [s] from the window's start."""
        t = np.asarray(u, dtype=float) + self.offset_s
        s = self.progress(t)
        first = self.moves[0].path
        position = first.start[:3] + sum(
            s[:, i, None] * (move.path.end[:3] - move.path.start[:3]) for i, move in enumerate(self.moves)
        )
        R = np.broadcast_to(rpy_to_matrix(first.start[3:]), (t.size, 3, 3))
        reference = np.broadcast_to(first.start[3:], (t.size, 3)).copy()
        for i, move in enumerate(self.moves):
            if move.path.rotvec.any():
                R = R @ _exp_so3(s[:, i, None] * move.path.rotvec)
            reference += s[:, i, None] * (move.path.end[3:] - move.path.start[3:])
        rpy = _unwrap_towards(matrix_to_rpy(R), reference)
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
        path = BlendedPath(tuple(moves))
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
