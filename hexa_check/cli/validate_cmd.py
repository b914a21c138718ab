"""``hexa-check validate``: the CI gate for new programmes."""

from __future__ import annotations

import glob
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING

import click

from hexa_check.cli.report_options import html_option, report_options
from hexa_check.exit_codes import ExitCode
from hexa_check.vocabulary import STOP_MODELS

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions
    from hexa_check.results import TrajectoryResult


@click.command(
    epilog="""\b
Examples:
  hexa-check validate trajectories/pick_place_safe.yaml
  hexa-check validate 'trajectories/*.yaml' --format json -o reports/validate.json
  hexa-check validate new_programme.yaml --stop-model phase --rate 2000
  hexa-check validate new_programme.yaml --propose proposals/   # adjusted, re-validated files
  hexa-check validate programmes/*.yaml --format github     # annotations in a GitHub job
  hexa-check validate trajectories/*.yaml --html reports/     # reports/index.html, one page each

Exit codes: 0 all safe, 1 any unsafe, 2 input, usage or internal error (never hidden)."""
)
@click.argument("files", nargs=-1, required=True)
@report_options
@click.option("--robot", "robot_ref", default=None, metavar="NAME|PATH", help="Robot overriding the files' own.")
@click.option(
    "--rate",
    "rate_hz",
    type=click.FloatRange(min=1.0, max=100_000.0),
    help="Sampling rate [Hz]: at least the robot's controller rate (higher samples more finely).",
)
@click.option(
    "--stop-model",
    type=click.Choice(STOP_MODELS),
    default=None,
    help="Check only this stop model (each actuator as fast as it can: independent; synchronised: phase; "
    "along the programmed path: path). "
    "Without it every model of the robot, the programme and the configuration is checked; dropping one "
    "is printed as a warning.",
)
@click.option(
    "--stop-threshold",
    "stop_threshold_m",
    type=click.FloatRange(min=0.0, min_open=True, max=1.0, max_open=True),
    default=None,
    metavar="M",
    help="Stop threshold [m] for this run. Below the robot's own it is printed as a warning in every report.",
)
@click.option(
    "--release-threshold",
    "release_threshold_m",
    type=click.FloatRange(min=0.0, min_open=True, max=1.0, max_open=True),
    default=None,
    metavar="M",
    help="Release threshold [m] for this run (escapes). Below the robot's own: a warning in every report.",
)
@click.option(
    "--exhaustive/--screened",
    default=False,
    help="Follow every stop cycle by cycle (no screen; slower). --screened (default) overrides "
    "`exhaustive = true` in the configuration.",
)
@click.option(
    "--propose",
    "propose_dir",
    type=click.Path(file_okay=False),
    help="Write an adjusted, re-validated trajectory per unsafe input into DIR.",
)
@click.option(
    "--diff",
    "show_diff",
    is_flag=True,
    help="With --propose: print each proposal as a unified diff against its input (after a terminal report; "
    "on stderr with a machine format or -o).",
)
@click.option(
    "--lock", "locks", multiple=True, metavar="AXIS", help="Escape locks (x y z roll pitch yaw), overriding the files'."
)
@click.option("--no-escape", is_flag=True, help="Skip the escape computed for each finding.")
@click.option(
    "-j",
    "--jobs",
    type=click.IntRange(min=1, max=64),
    default=1,
    show_default=True,
    help="Files validated in parallel (at most one process per core; they share the memory budget).",
)
@html_option
def validate(
    files: tuple[str, ...],
    fmt: str,
    output: str | None,
    robot_ref: str | None,
    rate_hz: float | None,
    stop_model: str | None,
    stop_threshold_m: float | None,
    release_threshold_m: float | None,
    exhaustive: bool,
    propose_dir: str | None,
    show_diff: bool,
    locks: tuple[str, ...],
    no_escape: bool,
    jobs: int,
    html_dir: str | None,
) -> int:
    """Validate trajectory files: index along the path, braking from every sample, limits."""
    from hexa_check.cli.progress import progress_steps
    from hexa_check.cli.report_options import finish_report, write_html
    from hexa_check.input_files import note_input, refuse_input
    from hexa_check.locks import parse_lock_option
    from hexa_check.options import ValidationOptions

    paths = expand_paths(files)
    for path in paths:  # -o onto a trajectory is refused now, not after the whole run
        note_input(path)
    if output:
        refuse_input(output, "report")
    if propose_dir:  # a folder the proposals cannot go to is refused now, not file by file after the checks
        from hexa_check.atomic import check_folder

        check_folder(propose_dir)
    context = click.get_current_context()
    # the configuration's rate and stop model reach the policy through the config itself (located,
    # and a stop model there adds to the robot's instead of replacing them): not as options
    if context.get_parameter_source("rate_hz") == click.core.ParameterSource.DEFAULT_MAP:
        rate_hz = None
    if context.get_parameter_source("stop_model") == click.core.ParameterSource.DEFAULT_MAP:
        stop_model = None
    lock_list = parse_lock_option(locks)
    options = ValidationOptions(
        robot=robot_ref,
        rate_hz=rate_hz,
        stop_model=stop_model,
        stop_threshold_m=stop_threshold_m,
        release_threshold_m=release_threshold_m,
        exhaustive=exhaustive,
        escapes=not no_escape,
        propose_dir=propose_dir,
        locks=lock_list or None,
        inputs=tuple(paths),
        config=context.obj,
    )
    following = dict(zip(paths, [*paths[1:], ""], strict=True))  # the bar names the file in work
    with progress_steps("validating", len(paths), first=paths[0] if paths else "") as step:
        results = run_validation(
            paths, options, jobs, on_done=lambda path: step(following[path]), page_data=bool(html_dir)
        )
    write_html(results, html_dir)
    code = finish_report(results, fmt, output)
    if show_diff:
        print_diffs(results, to_stderr=fmt != "terminal" or bool(output))
    return code


def print_diffs(results: list[TrajectoryResult], to_stderr: bool) -> None:
    """Each written proposal as ``diff -u`` against its input."""
    from pathlib import Path

    from hexa_check.proposals.text_edit import unified_diff
    from hexa_check.safe_text import printable

    for result in results:
        if not result.proposal_file:
            continue
        try:
            before = Path(result.file).read_text(encoding="utf-8")
            after = Path(result.proposal_file).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            click.echo(f"{printable(result.file)}: cannot diff the proposal: {exc}", err=True)
            continue
        diff = unified_diff(before, after, printable(result.file), printable(result.proposal_file))
        click.echo("".join(printable(line.rstrip("\n")) + "\n" for line in diff.splitlines()), nl=False, err=to_stderr)


def expand_paths(patterns: tuple[str, ...]) -> list[str]:
    """Files and glob patterns -> paths in the order given (each glob sorted, no duplicates).

    An existing path is taken literally, even when it holds glob characters (``[x].yaml``).
    """
    import os

    from hexa_check.errors import InputError

    paths: list[str] = []
    for pattern in patterns:
        if any(ch in pattern for ch in "*?[") and not os.path.lexists(pattern):
            matches = sorted(glob.glob(pattern, recursive=True))
            if not matches:
                raise InputError(f"no file matches {pattern!r}")
            paths.extend(matches)
        else:
            paths.append(pattern)
    return list(dict.fromkeys(paths))


def run_validation(
    paths: list[str],
    options: ValidationOptions,
    jobs: int,
    on_done: Callable[[str], None] | None = None,
    page_data: bool = False,
) -> list[TrajectoryResult]:
    """Validate ``paths``, in parallel processes when ``jobs`` > 1; results in input order.

    ``on_done(path)`` is called as each file finishes. With ``page_data``, parallel workers
    compute what each HTML page draws (its ``html_data``) before dropping the per-sample arrays.
    """
    import os

    from hexa_check.pipeline import validate_file

    done = on_done or (lambda path: None)
    if jobs == 1 or len(paths) == 1:
        results = []
        for path in paths:
            results.append(validate_file(path, options))
            done(path)
        return results
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from hexa_check.input_files import merge_inputs

    out: list[TrajectoryResult | None] = [None] * len(paths)
    from hexa_check.memory_budget import set_jobs

    workers = min(jobs, len(paths), os.cpu_count() or 1)  # more processes than cores only cost memory
    with ProcessPoolExecutor(max_workers=workers, initializer=set_jobs, initargs=(workers,)) as pool:
        futures = {pool.submit(_validate_light, path, options, page_data): k for k, path in enumerate(paths)}
        for future in as_completed(futures):
            k = futures[future]
            out[k], noted = future.result()
            merge_inputs(noted)  # so that no report or page overwrites a file a worker read
            done(paths[k])
    return [r for r in out if r is not None]


def _validate_light(
    path: str, options: ValidationOptions, page_data: bool = False
) -> tuple[TrajectoryResult, dict[tuple[int, int], str]]:
    """Validate in a worker, compute its HTML page's data if asked, and drop the per-sample arrays
    before sending the result back: (result, the inputs the worker read)."""
    from dataclasses import replace

    from hexa_check.input_files import inputs_read
    from hexa_check.pipeline import validate_file

    result = validate_file(path, options)
    if page_data:
        from hexa_check.report.html.page_data import with_page_data

        result = with_page_data(result)
    return replace(result, sampled=None, braking=None), inputs_read()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(ExitCode.ERROR)
