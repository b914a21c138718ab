"""``hexa-check escape``: the paper's escape along the gradient of I from a pose."""

from __future__ import annotations

import click
import numpy as np

from hexa_check.cli.options import json_option, pose_option, pose_units_option, robot_option
from hexa_check.exit_codes import ExitCode


@click.command(
    epilog="""\b
Examples:
  hexa-check escape --pose 0 0 410 20 20 0 --units mm,deg
  hexa-check escape --pose 0 0 410 20 20 0 --units mm,deg --lock z     # objects under the tool
  hexa-check escape --pose 0 0 0.41 0.35 0.35 0 --json

Exit code 0 when the escape reaches the release threshold, 1 when it cannot, 2 on bad input."""
)
@pose_option("Start pose (at rest): position and roll/pitch/yaw, in --units.")
@click.option(
    "--lock",
    "locks",
    multiple=True,
    metavar="AXIS",
    help="Pose component kept fixed: x y z roll pitch yaw (repeat, or comma-separate).",
)
@pose_units_option("--pose")
@robot_option
@click.option("--rate", "rate_hz", type=click.FloatRange(min=1.0, max=100_000.0), help="Controller rate [Hz].")
@json_option
def escape(
    pose: tuple[float, ...] | None,
    locks: tuple[str, ...],
    units_text: str,
    robot_ref: str,
    rate_hz: float | None,
    as_json: bool,
) -> int:
    """Drive out along grad I (locked axes zeroed) until I reaches the release threshold."""
    from hexa_check.errors import InputError
    from hexa_check.escape import escape as run_escape
    from hexa_check.locks import parse_lock_option
    from hexa_check.robot.loader import load_robot
    from hexa_check.units import command_line_pose, parse_units_option

    if pose is None:
        raise InputError("--pose X Y Z ROLL PITCH YAW is required")
    units = parse_units_option(units_text)
    robot = load_robot(robot_ref)
    if rate_hz is not None and rate_hz < robot.rate_hz * (1.0 - 1e-9):  # as validate and simulate
        raise InputError(
            f"--rate {rate_hz:g} is below the controller rate of robot {robot.file} ({robot.rate_hz:g} Hz): "
            f"an escape is commanded every controller cycle; expected {robot.rate_hz:g} Hz or more"
        )
    lock_list = parse_lock_option(locks)
    result = run_escape(robot, np.array(command_line_pose(pose, units)), lock_list or robot.escape_locks, rate_hz)
    if as_json:
        from hexa_check.report.json_text import json_text

        click.echo(json_text(result.as_json()), nl=False)
    else:
        from hexa_check.cli.escape_view import render_escape

        render_escape(result, units)
    return ExitCode.SAFE if result.ok else ExitCode.FINDINGS
