"""What a reshape does to the programme's timing, said in its note.

A reshape replaces a step by other steps (via-point moves with blended corners, a samples step):
their timing is the robot's, not the programme's, and blended moves add their speeds at the
corners. So the note of every reshaped step says how long the stretch takes and how fast the
tool point moves at most, before and after, and says so when the new stretch is faster than the
step's programmed speed cap.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from hexa_check.sampling import piece_poses

if TYPE_CHECKING:
    from hexa_check.timing.piece import Piece
    from hexa_check.trajectory.model import Trajectory

STEP_S = 1e-3  #: the speed is taken from positions this far apart [s]


def stretch_timing(pieces: Sequence[Piece], which: list[int]) -> tuple[float, float]:
    """(duration [s], peak speed of the programme's point [m/s]) of the consecutive pieces ``which``."""
    chosen = [pieces[k] for k in which]
    start = chosen[0].start_s
    end = chosen[-1].start_s + chosen[-1].duration_s
    peak = 0.0
    for piece in chosen:
        n = max(2, int(np.ceil(piece.duration_s / STEP_S)) + 1)
        t = np.linspace(0.0, piece.duration_s, n)
        positions = piece_poses(piece, t)[:, :3]
        if n > 1 and piece.duration_s > 0:
            speed = np.linalg.norm(np.diff(positions, axis=0), axis=1) / np.diff(t)
            peak = max(peak, float(np.nanmax(speed)))
    return end - start, peak


def timing_note(
    original: Trajectory, index: int, before: Sequence[Piece], after: Sequence[Piece], origin: list[int]
) -> str:
    """``; the stretch takes 0.465 s at up to 76.2 mm/s (as programmed: 0.732 s at up to 22.4 mm/s;
    above the step's speed cap of 50 mm/s: blended corners add the moves' speeds)`` for the input's
    step ``index``: ``before``, the programme's timed pieces, ``after``, the adjusted one's, whose
    steps ``origin`` maps to the input's."""
    old_s, old_v = stretch_timing(before, [index])
    new_s, new_v = stretch_timing(after, [k for k, i in enumerate(origin) if i == index])
    unit = original.units.length
    scale = original.units.length_to_m
    note = (
        f"; the stretch takes {new_s:.3g} s at up to {new_v / scale:.3g} {unit}/s (as programmed: {old_s:.3g} s "
        f"at up to {old_v / scale:.3g} {unit}/s"
    )
    cap = original.steps[index].speed_mps
    if cap is not None and new_v > cap * (1.0 + 1e-3):
        note += f"; above the step's speed cap of {cap / scale:.3g} {unit}/s: blended corners add the moves' speeds"
    return note + ")"
