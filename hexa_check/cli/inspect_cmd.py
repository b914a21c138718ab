"""``hexa-check inspect``: the index and the leg state at one or more poses."""

from __future__ import annotations

from typing import Any

import click
import numpy as np

from hexa_check.cli.options import json_option, pose_option, robot_option, units_option
from hexa_check.exit_codes import ExitCode


@click.command(
    epilog="""\b
Examples:
  hexa-check inspect --pose 0 0 0.4 0 0 0
  hexa-check inspect --pose 20 -10 450 0 28 -5 --units mm,deg
  hexa-check inspect --poses poses.csv --units mm,deg --json

Exit code 0 when every pose is reachable, inside its limits and above the stop threshold,
1 otherwise, 2 on bad input."""
)
@pose_option("One pose: position and roll/pitch/yaw (R = Rz Ry Rx), in --units.")
@click.option(
    "--poses", "poses_file", type=click.Path(dir_okay=False), help="CSV with one pose per line (optional header)."
)
@units_option
@robot_option
@json_option
def inspect(
    pose: tuple[float, ...] | None, poses_file: str | None, units_text: str, robot_ref: str, as_json: bool
) -> int:
    """The singularity index I = sqrt(lambda_min) [m] and the leg state at poses."""
    from hexa_check.errors import InputError
    from hexa_check.pose_file import read_pose_csv
    from hexa_check.pose_report import inspect_poses
    from hexa_check.robot.loader import load_robot
    from hexa_check.units import command_line_pose, parse_units_option

    units = parse_units_option(units_text)
    if (pose is None) == (poses_file is None):
        raise InputError("give exactly one of --pose X Y Z ROLL PITCH YAW or --poses FILE")
    robot = load_robot(robot_ref)
    poses = np.array([command_line_pose(pose, units)]) if pose is not None else read_pose_csv(poses_file or "", units)
    reports = inspect_poses(robot, poses)
    if as_json:
        payload: Any = [r.as_json() for r in reports] if poses_file else reports[0].as_json()
        from hexa_check.report.json_text import json_text

        click.echo(json_text(payload), nl=False)
    else:
        from hexa_check.cli.inspect_view import render_reports

        render_reports(reports, robot, units)
        if pose is not None and not reports[0].reachable:
            from hexa_check.unit_hint import reachable_units

            other = reachable_units(robot, list(pose), units)
            if other is not None:
                click.echo(
                    f"hint: the pose is read in {units.length},{units.angle}; as {other.length},{other.angle} it "
                    f"is reachable: try --units {other.length},{other.angle}"
                )
    return ExitCode.SAFE if all(r.safe for r in reports) else ExitCode.FINDINGS
