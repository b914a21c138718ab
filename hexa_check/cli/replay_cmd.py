"""``hexa-check replay``: audit joint logs recorded on the robot."""

from __future__ import annotations

import click

from hexa_check.cli.report_options import html_option, report_options
from hexa_check.vocabulary import STOP_MODELS


@click.command(
    epilog="""\b
Log format: CSV with a header t,q1,q2,q3,q4,q5,q6 (time [s], six actuator angles), units per
column (q1[deg]) or in a comment line '# units: deg', or given with --units.

\b
Examples:
  hexa-check replay robot_log.csv --units deg
  hexa-check replay logs/*.csv --format junit -o reports/replay.xml
  hexa-check replay robot_log.csv --units deg --backend mujoco

Exit codes: 0 safe, 1 findings, 2 input, usage or internal error."""
)
@click.argument("files", nargs=-1, required=True)
@click.option(
    "--units",
    "angle_unit",
    type=click.Choice(["rad", "deg", "m", "mm"]),
    default=None,
    help="Joint unit when the log declares none (a length unit for prismatic actuators: 6-UPS, 6-PUS).",
)
@report_options
@html_option
@click.option(
    "--robot", "robot_ref", default=None, metavar="NAME|PATH", help="The robot the log comes from (default hexa)."
)
@click.option(
    "--stop-model",
    type=click.Choice(STOP_MODELS),
    default=None,
    help="Check only this stop model (as validate: without it every model of the robot and the configuration "
    "is checked, the path stop along the log's own path; dropping one is printed as a warning).",
)
@click.option(
    "--backend",
    type=click.Choice(["kinematic", "mujoco"]),
    default="kinematic",
    show_default=True,
    help="mujoco: drive a simulated robot with the log as servo targets, audit and compare what it does.",
)
def replay(
    files: tuple[str, ...],
    angle_unit: str | None,
    fmt: str,
    output: str | None,
    html_dir: str | None,
    robot_ref: str | None,
    stop_model: str | None,
    backend: str,
) -> int:
    """Direct kinematics of every logged cycle, the index, braking: findings and policy as in validate.

    Certified between rows under the assumption that the joints obey the robot's motion limits
    there (the log's second differences are checked against it)."""
    from hexa_check.cli.report_options import finish_report, write_html
    from hexa_check.cli.validate_cmd import expand_paths
    from hexa_check.options import ValidationOptions
    from hexa_check.replay import replay_file

    context = click.get_current_context()
    # a configuration's stop model adds to the robot's through the policy (as in validate), not as --stop-model
    if context.get_parameter_source("stop_model") == click.core.ParameterSource.DEFAULT_MAP:
        stop_model = None
    options = ValidationOptions(robot=robot_ref, stop_model=stop_model, backend=backend, config=context.obj)
    results = [replay_file(p, options, angle_unit) for p in expand_paths(files)]
    write_html(results, html_dir)
    return finish_report(results, fmt, output)
