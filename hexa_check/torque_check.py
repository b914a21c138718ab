"""Actuator torques along a replayed or simulated run, flagged against the motor torque limits."""

from __future__ import annotations

from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from hexa_check.findings import Finding, plain_finding
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]


def torque_findings(
    robot: Robot, times: FloatArray, poses: FloatArray, lines: NDArray[np.int64], threshold_m: float
) -> tuple[dict[str, object] | None, list[Finding]]:
    """Torque summary and one ``torque`` finding per span where an actuator exceeds its limit
    (forces [N] and their limits on robots with prismatic actuators; the cause stays ``torque``).

    ``lines`` gives the input-file line of every sample. Nothing is computed when the robot
    file has no masses (``dynamics``). Samples whose torques cannot be evaluated (at a
    singularity) count as over the limit: fail closed.
    """
    if robot.dynamics is None:
        return None, []
    from hexa_check.dynamics.torques import actuator_torques, torque_summary

    finite = np.all(np.isfinite(poses), axis=1)
    if finite.sum() < 3:
        return None, []
    result = actuator_torques(robot, np.where(finite[:, None], poses, robot.home_pose), times)
    summary = torque_summary(result)
    findings = []
    spans = cast("list[dict[str, Any]]", summary["over_limit_spans"])  # torque_summary's documented shape
    for span in spans:
        start = int(np.searchsorted(times, span["start_s"]))
        end = int(np.searchsorted(times, span["end_s"]))
        peak = span["peak_abs"]
        unit = robot.effort_unit  # torques [N m]; forces [N] on prismatic actuators
        what = f"{peak:.1f} {unit}" if peak is not None else "not evaluable (singular)"
        limit = robot.dynamics.torque_limits
        limit_text = f" (limit {limit[span['actuator'] - 1]:.1f} {unit})" if limit is not None else ""
        findings.append(
            plain_finding(
                "torque",
                times,
                poses,
                start,
                end,
                int(lines[start]),
                0,
                threshold_m,
                f"actuator {span['actuator']} {robot.effort_name} {what}{limit_text} from t = {times[start]:.3f} s",
            )
        )
    return summary, findings
