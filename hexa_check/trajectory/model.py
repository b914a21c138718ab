"""The trajectory as hexa-check uses it: frozen, SI (m, rad, s), read-only arrays.

A :class:`Trajectory` is a start pose and a tuple of :class:`Step` items, one per segment of
the file, in file order. Poses are [x y z roll pitch yaw] [m, m, m, rad, rad, rad]. Timing is
not resolved here (a linear move may carry a speed instead of a duration): the sampler does
that once, from these steps.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.trajectory.spec import AXES, FORMAT_VERSION, LENGTH_AXES
from hexa_check.units import Units

FloatArray = NDArray[np.float64]


def frozen_array(values: Any, shape: tuple[int, ...] | None = None) -> FloatArray:
    """A read-only float copy of ``values`` (optionally reshaped)."""
    array = np.array(values, dtype=float)
    if shape is not None:
        array = array.reshape(shape)
    array.setflags(write=False)
    return array


def frozen_mapping(values: Mapping[str, Any] | None = None) -> Mapping[str, Any]:
    """A read-only view of a copy of ``values``."""
    return MappingProxyType(dict(values or {}))


@dataclass(frozen=True, eq=False)
class Step:
    """One segment of the trajectory file, in SI units.

    ``kind`` is ``"linear"``, ``"dwell"``, ``"samples"``, ``"joint"``, ``"ptp"`` or ``"circular"``:

    - linear: ``target`` [m, rad] shape (6,), and ``duration_s`` [s] or ``speed_mps`` [m/s]
      and/or ``angular_speed_rps`` [rad/s] (with both speeds the move takes the longer time);
      ``free`` tolerances per axis name ([m] for x y z, [rad] for roll pitch yaw); ``blend_m``
      corner radius [m] towards the next segment.
    - dwell: ``duration_s`` [s], the robot holds the pose it is at.
    - samples: ``times_s`` shape (M,) [s] from the segment start, strictly increasing, and
      ``poses`` shape (M, 6) [m, rad]; ``duration_s`` is ``times_s[-1]`` (a first time t0 > 0
      holds the first pose for t0); ``source`` is the resolved CSV path when the samples came
      from a file; ``sample_lines`` the line of each sample (in ``source``, else the trajectory
      file).
    - joint: ``joints`` [rad] shape (6,), the target joint angles; ``target`` the pose they give
      (direct kinematics with the file's robot, so that the next step knows where it starts);
      ``speed_fraction`` (0, 1] and/or ``angular_speed_rps`` (joint speed cap), or ``duration_s``.
    - ptp: ``target`` [m, rad], reached by a joint move (its joints by inverse kinematics), timed
      as a joint step. See ``hexa_check/timing/joint.py``.
    - circular: ``target`` and ``via`` [m, rad] shape (6,), timed as a linear move (speed along
      the arc). See ``hexa_check/timing/circular.py``.

    Compare steps with numpy (``eq=False``: ``==`` is identity, arrays have no truth value).
    """

    kind: str
    index: int  #: 0-based position in ``segments``
    line: int  #: line of the segment item in the trajectory file
    name: str | None = None
    target: FloatArray | None = None  #: [x y z roll pitch yaw] [m, rad], shape (6,)
    speed_mps: float | None = None  #: path speed of the position [m/s]
    angular_speed_rps: float | None = None  #: angular speed [rad/s]
    duration_s: float | None = None  #: [s]
    times_s: FloatArray | None = None  #: shape (M,) [s]
    poses: FloatArray | None = None  #: shape (M, 6) [m, rad]
    free: Mapping[str, float] = field(default_factory=frozen_mapping)  #: axis -> tolerance [m] or [rad]
    blend_m: float | None = None  #: [m]
    source: str | None = None  #: resolved samples CSV path, if any
    sample_lines: tuple[int, ...] = ()  #: line of each sample (in ``source`` if set), samples only
    joints: FloatArray | None = None  #: joint step target [rad], shape (6,)
    speed_fraction: float | None = None  #: joint/ptp step: share of the motion limits, (0, 1]
    via: FloatArray | None = None  #: circular step: the pose the arc passes [m, rad] (its position only)

    def end_pose(self, start: FloatArray) -> FloatArray:
        """The pose [m, rad] shape (6,) at the end of this step, when it begins at ``start``."""
        if self.target is not None:
            return self.target
        if self.poses is not None:
            return self.poses[-1]
        return start


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A validated trajectory file in SI units (m, rad, s); every array is read-only.

    ``units`` are the file's own units (kept so that an adjusted trajectory can be written back
    in them, see :meth:`to_yaml_dict`); ``robot_ref`` is the ``robot`` value as written,
    ``robot_path`` the built-in name or the resolved robot file path. ``lines`` maps each
    top-level key to its line in ``file``.
    """

    file: str
    name: str
    robot_ref: str
    robot_path: str
    robot_line: int
    units: Units
    rate_hz: float | None  #: controller rate override [Hz]; None: the robot's rate
    start: FloatArray  #: [x y z roll pitch yaw] [m, rad], shape (6,)
    start_line: int
    steps: tuple[Step, ...]
    stop_model: str | None = None  #: "independent" | "phase" | "path"; None: the default
    locks: tuple[str, ...] = ()  #: axes locked during escape, out of x y z roll pitch yaw
    margin_m: float | None = None  #: index margin [m]
    description: str = ""
    tool: FloatArray | None = None  #: TCP in the platform frame [m, rad] (6,), overriding the robot's; None: its

    lines: Mapping[str, int] = field(default_factory=frozen_mapping, repr=False)

    def to_yaml_dict(self, robot: str | None = None) -> dict[str, Any]:
        """The trajectory as a plain dict in the file's own units, ready for ``yaml.safe_dump``.

        Samples read from a CSV file are written inline, so the result stands alone. ``robot``
        replaces the robot reference (needed when the new file lives in another folder and
        ``robot_ref`` is a relative path). Numbers are rounded to 15 significant digits, which
        keeps the SI values to ~1e-15 relative and drops conversion noise (500.00000000000006).
        """
        k = self.units.length_to_m
        out: dict[str, Any] = {"version": FORMAT_VERSION, "name": self.name}
        if self.description:
            out["description"] = self.description
        out["robot"] = robot if robot is not None else self.robot_ref
        out["units"] = {"length": self.units.length, "angle": self.units.angle}
        if self.rate_hz is not None:
            out["rate"] = _clean(self.rate_hz)
        out["start"] = pose_from_si(self.start, self.units)
        out["segments"] = [_step_dict(step, self.units) for step in self.steps]
        if self.stop_model is not None:
            out["stop_model"] = self.stop_model
        if self.locks:
            out["lock"] = list(self.locks)
        if self.margin_m is not None:
            out["margin"] = _clean(self.margin_m / k)
        if self.tool is not None:
            out["tool"] = pose_from_si(self.tool, self.units)
        return out


def pose_from_si(pose: FloatArray, units: Units) -> list[float | int]:
    """SI [m m m rad rad rad] -> [x y z roll pitch yaw] in ``units``, cleaned for YAML."""
    k, r = units.length_to_m, units.angle_to_rad
    return [_clean(float(v) / (k if i < 3 else r)) for i, v in enumerate(pose)]


def _step_dict(step: Step, units: Units) -> dict[str, Any]:
    k, r = units.length_to_m, units.angle_to_rad
    if step.kind == "dwell":
        assert step.duration_s is not None  # set by the loader for every dwell
        if step.name is None:
            return {"dwell": _clean(step.duration_s)}
        return {"dwell": {"duration": _clean(step.duration_s), "name": step.name}}
    body: dict[str, Any] = {}
    if step.kind in ("linear", "circular"):
        assert step.target is not None
        if step.via is not None:
            body["via"] = pose_from_si(step.via, units)
        body["to"] = pose_from_si(step.target, units)
        if step.speed_mps is not None:
            body["speed"] = _clean(step.speed_mps / k)
        if step.angular_speed_rps is not None:
            body["angular_speed"] = _clean(step.angular_speed_rps / r)
        if step.speed_mps is None and step.angular_speed_rps is None and step.duration_s is not None:
            body["duration"] = _clean(step.duration_s)
        if step.free:
            body["free"] = {
                axis: _clean(step.free[axis] / (k if axis in LENGTH_AXES else r)) for axis in AXES if axis in step.free
            }
        if step.blend_m is not None:
            body["blend"] = _clean(step.blend_m / k)
    elif step.kind in ("joint", "ptp"):
        assert step.target is not None
        if step.kind == "joint":
            assert step.joints is not None
            body["to"] = [_clean(float(q) / r) for q in step.joints]
        else:
            body["to"] = pose_from_si(step.target, units)
        if step.speed_fraction is not None:
            body["speed"] = _clean(step.speed_fraction)
        if step.angular_speed_rps is not None:
            body["angular_speed"] = _clean(step.angular_speed_rps / r)
        if step.speed_fraction is None and step.angular_speed_rps is None and step.duration_s is not None:
            body["duration"] = _clean(step.duration_s)
    else:
        assert step.times_s is not None and step.poses is not None
        body["times"] = [_clean(float(t)) for t in step.times_s]
        body["poses"] = [pose_from_si(p, units) for p in step.poses]
    if step.name is not None:
        body["name"] = step.name
    return {step.kind: body}


def _clean(value: float) -> float | int:
    """``value`` to 15 significant digits; an int when that is integral (YAML ``500``, not ``500.0``)."""
    rounded = float(f"{value:.15g}")
    if rounded.is_integer() and abs(rounded) < 1e15:
        return int(rounded)
    return rounded


def dump_trajectory_yaml(traj: Trajectory, header_comment: str = "", robot: str | None = None) -> str:
    """YAML text of ``traj`` in its own units, with ``header_comment`` as leading ``# `` lines.

    Poses and other flat lists or mappings are written in flow style (``[0, 0, 500, 0, 20, 0]``),
    the rest in block style; loading the text again gives the same SI data (to ~1e-15 relative).
    ``robot`` as in :meth:`Trajectory.to_yaml_dict`.
    """
    import yaml

    class _Dumper(yaml.SafeDumper):
        def represent_sequence(self, tag: str, sequence: Any, flow_style: bool | None = None) -> Any:
            flat = all(not isinstance(item, (list, dict)) for item in sequence)
            return super().represent_sequence(tag, sequence, flow_style=flat)

        def represent_mapping(self, tag: str, mapping: Any, flow_style: bool | None = None) -> Any:
            values = mapping.values() if isinstance(mapping, dict) else [v for _, v in mapping]
            flat = len(values) > 1 and all(not isinstance(v, (list, dict)) for v in values)
            return super().represent_mapping(tag, mapping, flow_style=flat)

    header = "".join(f"# {line}".rstrip() + "\n" for line in header_comment.splitlines())
    body = yaml.dump(traj.to_yaml_dict(robot), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=120)
    return header + body
