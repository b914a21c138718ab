"""Attach escapes and proposals to a validation result, and write the adjusted trajectory."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from hexa_check.escape import EscapeResult, escape
from hexa_check.options import ValidationOptions, Validator
from hexa_check.results import TrajectoryResult
from hexa_check.robot.model import Robot
from hexa_check.trajectory.model import Trajectory, dump_trajectory_yaml

MAX_ESCAPES = 20  #: escapes computed per trajectory (the first findings)


def attach(
    result: TrajectoryResult, robot: Robot, trajectory: Trajectory, options: ValidationOptions, validate: Validator
) -> TrajectoryResult:
    """``result`` with an escape per finding and, with ``options.propose_dir``, proposals.

    ``options`` are the run's; ``validate`` is the check every proposal is searched and
    re-validated with (the pipeline passes :func:`hexa_check.check.validate_trajectory`).
    """
    from hexa_check.locks import escape_locks

    locks = escape_locks(options.locks, trajectory.locks, robot.escape_locks)  # extra ones add, never replace
    escapes: list[EscapeResult | None] = []
    if options.escapes:
        for n, finding in enumerate(result.findings):
            if n >= MAX_ESCAPES:
                escapes.append(None)
                continue
            start = finding.latest_safe_stop_pose
            if start is None or not np.all(np.isfinite(start)):
                start = finding.start_pose  # no safe trip before the segment: from where it begins
            escapes.append(escape(robot, start, tuple(locks), result.rate_hz))
    result = replace(result, escapes=tuple(escapes))
    if not options.propose_dir:
        return result
    return _propose(result, robot, trajectory, options, validate)


def _propose(
    result: TrajectoryResult, robot: Robot, trajectory: Trajectory, options: ValidationOptions, validate: Validator
) -> TrajectoryResult:
    from hexa_check.atomic import write_text_atomic
    from hexa_check.proposals.propose import header, proposal_path, propose_for, robot_reference

    assert options.propose_dir is not None
    assert result.sampled is not None  # the check keeps its samples
    out_dir = Path(options.propose_dir)
    run_options = proposal_options(result, options)
    proposals, adjusted, notes, changes = propose_for(
        robot, trajectory, result.sampled, result.findings, run_options, validate
    )
    if adjusted is None:
        return replace(result, proposals=tuple(proposals))
    inputs = {Path(p).resolve() for p in (*options.inputs, result.file)}
    target = proposal_path(out_dir, Path(result.file), inputs, tuple(options.inputs))
    edited = _edited(trajectory, changes, str(target), robot.prismatic)  # the input's text, changed lines only
    if edited is not None:
        body, adjusted = edited
        status = validate(robot, adjusted, run_options).status  # of the text as written
        comment = header(result.file, notes, status, result.findings)
        text = "".join(f"# {line}".rstrip() + "\n" for line in comment.splitlines()) + body
    else:
        status = validate(robot, adjusted, run_options).status
        text = dump_trajectory_yaml(
            replace(adjusted, name=f"{trajectory.name} (proposed)"),
            header(result.file, notes, status, result.findings),
            robot=robot_reference(trajectory, out_dir),
        )
    write_text_atomic(target, text)
    proposals = [replace(p, file=str(target)) if p.kind != "none" else p for p in proposals]
    return replace(result, proposals=tuple(proposals), proposal_file=str(target), proposal_status=status)


def _edited(
    trajectory: Trajectory, changes: dict, target: str, prismatic: bool = False
) -> tuple[str, Trajectory] | None:
    """The input's own text with only the changed segments' lines rewritten, and that text loaded
    again (what is validated is what is written); None when an in-place edit is not possible."""
    from hexa_check.errors import HexaCheckError
    from hexa_check.proposals.text_edit import edited_text
    from hexa_check.trajectory.loader import parse_trajectory
    from hexa_check.yaml_source import load_yaml_text

    try:
        source = Path(trajectory.file).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    body = edited_text(source, trajectory, changes, "", prismatic)
    if body is None:
        return None
    try:
        reloaded = parse_trajectory(load_yaml_text(body, target, "trajectory file"), target)
    except HexaCheckError:
        return None
    if len(reloaded.steps) != len(trajectory.steps) + sum(len(c) - 1 for c in changes.values() if isinstance(c, tuple)):
        return None
    return body, reloaded


def proposal_options(result: TrajectoryResult, options: ValidationOptions) -> ValidationOptions:
    """The run's options for every validation of a proposal: its rate, ``--exhaustive`` and the
    stop model the run used (the margin travels with the trajectory); no escapes, no proposals."""
    return replace(options, stop_model=result.stop_model, escapes=False, propose_dir=None)
