"""What timing makes of a programme: one timed :class:`Piece` per step, and the steps the robot
cannot follow as written (:class:`LimitNote`). Read by sampling, blending and the joint checks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hexa_check.timing.blend import BlendedPath
    from hexa_check.timing.joint import JointPath
    from hexa_check.timing.path import HoldPath, LinearPath, SplinePath
    from hexa_check.timing.profile import PathProfile
    from hexa_check.trajectory.model import Step


@dataclass(frozen=True)
class LimitNote:
    """A step the robot cannot follow as written (timing), with its file line.

    ``from_s`` / ``to_s`` narrow the finding to part of the programme [s] (None: the whole
    step); ``file`` is the file of ``line`` when it is not the trajectory file (a samples CSV);
    ``cause`` is the finding's: "limits", or "unreachable" for a samples path between rows.
    """

    step_index: int
    line: int
    message: str
    from_s: float | None = None
    to_s: float | None = None
    file: str | None = None
    cause: str = "limits"


@dataclass(frozen=True)
class Piece:
    """One timed step: where it starts [s], how long it lasts [s], its path."""

    step: Step
    start_s: float
    duration_s: float
    path: LinearPath | SplinePath | HoldPath | BlendedPath | JointPath  #: a blended move's window of its chain
    profile: PathProfile | None  #: the path profile of a linear or joint move (rest to rest)
