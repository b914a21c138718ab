"""``hexa-check validate``: the CI gate for new programmes."""

from __future__ import annotations

import glob
import sys

import click

from hexa_check.exit_codes import ExitCode


@click.command(
    epilog="""\b
Examples:
  hexa-check validate trajectories/pick_place_safe.yaml
  hexa-check validate 'trajectories/*.yaml' --format json -o reports/validate.json
  hexa-check validate new_programme.yaml --stop-model phase --rate 2000
  hexa-check validate new_programme.yaml --propose proposals/   # adjusted, re-validated files
  hexa-check validate programmes/*.yaml --format github     # annotations in a GitHub job

Exit codes: 0 all safe, 1 any unsafe, 2 input, usage or internal error (never hidden)."""
)
@click.argument("files", nargs=-1, required=True)
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["terminal", "json", "junit", "github"]),
    default="terminal",
    show_default=True,
    help="Report format (machine formats are never coloured).",
)
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the report to FILE (whole or not at all).")
@click.option("--robot", "robot_ref", default=None, metavar="NAME|PATH", help="Robot overriding the files' own.")
@click.option("--rate", "rate_hz", type=click.FloatRange(min=1.0, max=100_000.0), help="Controller rate override [Hz].")
@click.option(
    "--stop-model",
    type=click.Choice(["independent", "phase"]),
    default=None,
    help="How the actuators brake: each as fast as it can (independent, default) or synchronised (phase).",
)
@click.option("--exhaustive", is_flag=True, help="Follow every stop cycle by cycle (no screen; slower).")
@click.option("--propose", "propose_dir", type=click.Path(file_okay=False), help="Write an adjusted, re-validated trajectory per unsafe input into DIR.")
@click.option("--lock", "locks", multiple=True, metavar="AXIS", help="Escape locks (x y z roll pitch yaw), overriding the files'.")
@click.option("--no-escape", is_flag=True, help="Skip the escape computed for each finding.")
@click.option("-j", "--jobs", type=click.IntRange(min=1, max=64), default=1, show_default=True, help="Files validated in parallel.")
def validate(
    files: tuple[str, ...],
    fmt: str,
    output: str | None,
    robot_ref: str | None,
    rate_hz: float | None,
    stop_model: str | None,
    exhaustive: bool,
    propose_dir: str | None,
    locks: tuple[str, ...],
    no_escape: bool,
    jobs: int,
) -> int:
    """Validate trajectory files: index along the path, braking from every sample, limits."""
    from hexa_check.gate import exit_code
    from hexa_check.report.core import render_report, summary_line
    from hexa_check.validation import ValidationOptions

    from hexa_check.robot.loader import parse_locks

    paths = expand_paths(files)
    lock_list = parse_locks([a.strip() for item in locks for a in item.split(",") if a.strip()], None, None)
    options = ValidationOptions(
        robot=robot_ref,
        rate_hz=rate_hz,
        stop_model=stop_model,
        exhaustive=exhaustive,
        escapes=not no_escape,
        propose_dir=propose_dir,
        locks=lock_list or None,
        inputs=tuple(paths),
    )
    results = run_validation(paths, options, jobs)
    render_report(results, fmt, output)
    if fmt != "terminal" or output:
        click.echo(summary_line(results), err=True)
    return exit_code(r.status for r in results)


def expand_paths(patterns: tuple[str, ...]) -> list[str]:
    """Files and glob patterns -> paths in the order given (each glob sorted, no duplicates)."""
    from hexa_check.errors import InputError

    paths: list[str] = []
    for pattern in patterns:
        if any(ch in pattern for ch in "*?["):
            matches = sorted(glob.glob(pattern, recursive=True))
            if not matches:
                raise InputError(f"no file matches {pattern!r}")
            paths.extend(matches)
        else:
            paths.append(pattern)
    return list(dict.fromkeys(paths))


def run_validation(paths: list[str], options: object, jobs: int) -> list:  # type: ignore[type-arg]
    """Validate ``paths``, in parallel processes when ``jobs`` > 1; results in input order."""
    from hexa_check.validation import validate_file

    if jobs == 1 or len(paths) == 1:
        return [validate_file(p, options) for p in paths]  # type: ignore[arg-type]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(jobs, len(paths))) as pool:
        return list(pool.map(_validate_light, paths, [options] * len(paths)))


def _validate_light(path: str, options: object):  # type: ignore[no-untyped-def]
    """Validate in a worker and drop the per-sample arrays before sending the result back."""
    from dataclasses import replace

    from hexa_check.validation import validate_file

    result = validate_file(path, options)  # type: ignore[arg-type]
    return replace(result, sampled=None, braking=None)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(ExitCode.ERROR)
