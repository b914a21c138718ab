"""``hexa-check simulate``: replay programmes through the simulated Hexa under supervision."""

from __future__ import annotations

import click

from hexa_check.cli.report_options import html_option, report_options
from hexa_check.vocabulary import STOP_MODELS


@click.command(
    epilog="""\b
Examples:
  hexa-check simulate trajectories/fig3_escape.yaml
  hexa-check simulate 'trajectories/*.yaml' --format json -o reports/simulate.json --log-dir reports/logs
  hexa-check simulate programme.yaml --lock z
  hexa-check simulate trajectories/fig3_escape.yaml --backend mujoco

The supervisor runs while I >= the stop threshold, stops the robot (Ruckig) at the first
cycle below it, drives it out along grad I until the release threshold, then holds.
With --backend mujoco the robot is simulated in MuJoCo (arm servos, masses, torque limits):
the report adds tracking error, loop-closure error, torques and the realised stop.
Exit codes: 0 no trip, 1 a trip (unsafe), 2 input, usage or internal error."""
)
@click.argument("files", nargs=-1, required=True)
@report_options
@html_option
@click.option("--robot", "robot_ref", default=None, metavar="NAME|PATH", help="Robot overriding the files' own.")
@click.option("--rate", "rate_hz", type=click.FloatRange(min=1.0, max=100_000.0), help="Controller rate override [Hz].")
@click.option("--lock", "locks", multiple=True, metavar="AXIS", help="Escape locks (x y z roll pitch yaw).")
@click.option("--log-dir", type=click.Path(file_okay=False), help="Write each run's per-cycle log (CSV and NPZ) here.")
@click.option(
    "--backend",
    type=click.Choice(["kinematic", "mujoco"]),
    default="kinematic",
    show_default=True,
    help="kinematic: ideal tracking; mujoco: physics (servos, torque limits, masses; 0.25 ms steps).",
)
@click.option(
    "--stop-model",
    type=click.Choice(STOP_MODELS),
    default=None,
    help="The stop the supervisor commands when it trips (default: the robot's first controller.stops "
    "entry; path for the built-in hexa).",
)
def simulate(
    files: tuple[str, ...],
    fmt: str,
    output: str | None,
    html_dir: str | None,
    robot_ref: str | None,
    rate_hz: float | None,
    locks: tuple[str, ...],
    log_dir: str | None,
    backend: str,
    stop_model: str | None,
) -> int:
    """Replay programmes at the controller rate with the paper's online supervisor."""
    from pathlib import Path

    from hexa_check.cli.report_options import finish_report, write_html
    from hexa_check.cli.validate_cmd import expand_paths
    from hexa_check.locks import parse_lock_option
    from hexa_check.options import ValidationOptions
    from hexa_check.simulation import simulate_file

    paths = expand_paths(files)
    lock_list = parse_lock_option(locks)
    context = click.get_current_context()
    # the configuration reaches the policy itself (located; its thresholds, rate and stop model),
    # as in validate and replay, not as options
    if context.get_parameter_source("rate_hz") == click.core.ParameterSource.DEFAULT_MAP:
        rate_hz = None
    if context.get_parameter_source("stop_model") == click.core.ParameterSource.DEFAULT_MAP:
        stop_model = None
    options = ValidationOptions(
        robot=robot_ref,
        rate_hz=rate_hz,
        locks=lock_list or None,
        backend=backend,
        stop_model=stop_model,
        config=context.obj,
    )
    results = [simulate_file(p, options) for p in paths]
    if log_dir:
        from hexa_check.sim_log import write_log

        for result in results:
            if result.log is not None:
                prismatic = result.sampled is not None and result.sampled.robot.prismatic
                write_log(result.log, Path(log_dir) / f"{Path(result.file).stem}.sim", prismatic)
    write_html(results, html_dir)
    return finish_report(results, fmt, output)
