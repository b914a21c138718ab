"""Proposals for an unsafe trajectory: one adjusted file, re-validated, with what changed and why."""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from hexa_check.proposals.reshape import MARGIN_M, find_reshape
from hexa_check.proposals.slowdown import describe_slowdown, find_slowdown, scaled_step
from hexa_check.results import Cause, Finding, Status
from hexa_check.robot.model import Robot
from hexa_check.trajectory.model import Step, Trajectory

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions, Validator
    from hexa_check.sampling import SampledTrajectory

MAX_ROUNDS = 3


@dataclass(frozen=True)
class Proposal:
    """What hexa-check proposes for one finding."""

    kind: str  #: "slowdown", "reshape" or "none"
    summary: str
    file: str | None = None  #: the adjusted trajectory file (shared by the trajectory's findings)

    def as_json(self) -> dict[str, object]:
        """JSON form of the proposal."""
        return {"kind": self.kind, "file": self.file, "summary": self.summary}


def propose_for(
    robot: Robot,
    trajectory: Trajectory,
    samples: SampledTrajectory,
    findings: tuple[Finding, ...],
    options: ValidationOptions,
    validate: Validator,
) -> tuple[list[Proposal], Trajectory | None, list[str], dict[int, Step | tuple[Step, ...]]]:
    """Per-finding proposals, the adjusted trajectory (None when nothing could be changed), the notes
    on what changed, and the changes: the input's step index -> its new step (or moves).

    ``options`` are the run's (rate, stop model, ``--exhaustive``); every validation a
    proposal makes uses them (through ``validate``), with the trajectory's own margin.
    """

    changes: dict[int, Step | tuple[Step, ...]] = {}
    notes: list[str] = []
    slowed: dict[int, tuple[float, str]] = {}  #: the input's step -> its speed factor and note
    reshaped: dict[int, str] = {}  #: the input's step -> its reshape note (its timing is added at the end)
    proposals: list[Proposal] = []
    for finding in findings:
        index = finding.step_index  # the move that led to the dip, or where the segment starts
        if finding.cause in (Cause.UNREACHABLE, Cause.JOINT_LIMIT):
            proposals.append(
                Proposal(
                    "none", f"line {finding.line}: move the programmed pose back inside the workspace and joint limits"
                )
            )
            continue
        if index in changes:
            proposals.append(
                Proposal(
                    _kind(changes[index], trajectory.steps[index]),
                    f"line {trajectory.steps[index].line}: covered by the change above",
                )
            )
            continue
        if finding.cause == Cause.INDEX and trajectory.steps[index].kind in ("joint", "ptp"):
            proposal = _joint_vias(robot, trajectory, samples, index, options, validate)
            if isinstance(proposal, tuple):
                changes[index], summary = proposal
                proposals.append(Proposal("reshape", summary))
                notes.append(summary)
                reshaped[index] = summary
            else:
                proposals.append(Proposal("none", proposal))
            continue
        if finding.cause == Cause.INDEX:
            reshape = find_reshape(robot, samples, index, MARGIN_M + (trajectory.margin_m or 0.0))
            if reshape.step is None:
                proposals.append(Proposal("none", reshape.summary))
                continue
            from hexa_check.proposals.via_points import find_via_moves

            piece = samples.pieces[index]
            found = find_via_moves(
                robot, trajectory, index, piece.path, reshape.offset, reshape.peak, options, validate
            )
            summary = reshape.summary
            moves = None if found is None else found[0]
            if found is not None:  # a few blended linear moves instead of hundreds of samples
                blends = [m.blend_m / trajectory.units.length_to_m for m in found[0] if m.blend_m]
                corner = f", corners blended {min(blends):.3g} {trajectory.units.length} or more" if blends else ""
                summary += f"; written as {len(found[0])} linear moves through via points on the reshaped path{corner}"
                if found[1] < 1.0:
                    summary += f", at {found[1] * 100:.1f}% of the programmed speed so that every stop ends clear"
            changes[index] = moves if moves is not None else reshape.step
            proposals.append(Proposal("reshape", summary))
            notes.append(summary)
            reshaped[index] = summary
        else:
            slowdown = find_slowdown(robot, trajectory, index, options, validate)
            if slowdown is None:
                proposals.append(
                    Proposal("none", f"line {finding.line}: no speed reduction down to 2% makes this step safe")
                )
                continue
            changes[index] = slowdown.step
            proposals.append(Proposal("slowdown", slowdown.summary))
            notes.append(slowdown.summary)
            slowed[index] = (slowdown.factor, slowdown.summary)
    if not changes:
        return proposals, None, notes, changes
    adjusted = _with(trajectory, changes)
    for _ in range(MAX_ROUNDS):  # a reshaped step may still brake badly: slow it down too
        check = validate(robot, adjusted, options)
        if check.status == Status.SAFE:
            break
        slower = (Cause.BRAKING, Cause.LIMITS, Cause.UNCERTIFIED)  # what a slower step can fix
        origin = _origins(trajectory, changes)  # adjusted step -> the input's step it replaces
        if _match_blend_partners(trajectory, check.findings, origin, changes, slowed, notes):
            adjusted = _with(trajectory, changes)
            continue
        fixable = [
            f for f in check.findings if f.cause in slower and isinstance(changes.get(origin[f.step_index]), Step)
        ]
        if not fixable:
            break
        for finding in fixable:
            slowdown = find_slowdown(robot, adjusted, finding.step_index, options, validate)
            if slowdown is not None:
                first = origin[finding.step_index]
                changes[first] = slowdown.step
                if first in slowed:  # slowed again: one note from the programmed speed, not a second one
                    factor, note = slowed[first]
                    total = factor * slowdown.factor
                    again = describe_slowdown(trajectory.steps[first], slowdown.step, trajectory, total)
                    notes[notes.index(note)] = again
                    proposals = [Proposal(q.kind, again) if q.summary == note else q for q in proposals]
                    slowed[first] = (total, again)
                else:
                    notes.append(slowdown.summary)
        adjusted = _with(trajectory, changes)
    if reshaped:  # a reshape's timing is the robot's: say what it is
        from hexa_check.proposals.timing_note import timing_note
        from hexa_check.timing.plan import time_steps

        origin = _origins(trajectory, changes)
        after, _ = time_steps(robot, adjusted)  # timed once for every reshape; the programme's: samples
    for index, summary in reshaped.items():
        timed = summary + timing_note(trajectory, index, samples.pieces, after, origin)
        notes = [timed if n == summary else n for n in notes]
        proposals = [Proposal(q.kind, timed) if q.summary == summary else q for q in proposals]
    return proposals, adjusted, notes, changes


def _match_blend_partners(
    trajectory: Trajectory,
    findings: tuple[Finding, ...],
    origin: list[int],
    changes: dict[int, Step | tuple[Step, ...]],
    slowed: dict[int, tuple[float, str]],
    notes: list[str],
) -> bool:
    """Slow an unchanged step to the speed factor of the slowed step it blends with, where the
    adjusted trajectory has a ``limits`` finding there (in place; True if any was). Two blended
    moves at different speeds overlap their jerk phases differently from the programme's: their
    jerks can add beyond the limit (hexa_check.motion_limits); at one factor the corner is the
    programmed one, only slower."""
    steps = trajectory.steps
    matched = False
    for finding in findings:
        if finding.cause != Cause.LIMITS:
            continue
        i = origin[finding.step_index]
        pairs = [(a, a + 1) for a in (i - 1, i) if 0 <= a < len(steps) - 1 and steps[a].blend_m]
        for pair in pairs:
            ahead = [k for k in pair if k in slowed]
            behind = [k for k in pair if k not in changes]
            if len(ahead) != 1 or len(behind) != 1:
                continue
            done, todo = ahead[0], behind[0]
            factor = slowed[done][0]
            slower = changes[todo] = scaled_step(steps[todo], factor)
            note = describe_slowdown(steps[todo], slower, trajectory, factor).replace(
                "so that every stop ends clear", f"as the move it blends with (line {steps[done].line})"
            )
            notes.append(note)
            slowed[todo] = (factor, note)
            matched = True
    return matched


def _joint_vias(
    robot: Robot,
    trajectory: Trajectory,
    samples: SampledTrajectory,
    index: int,
    options: ValidationOptions,
    validate: Validator,
) -> tuple[tuple[Step, ...], str] | str:
    """Joint step ``index`` split at via configurations, with its summary; or why not."""
    from hexa_check.proposals.joint_via import find_joint_vias
    from hexa_check.timing.joint import JointPath

    step = trajectory.steps[index]
    path = samples.pieces[index].path
    target = robot.release_threshold_m + MARGIN_M + (trajectory.margin_m or 0.0)
    found = None
    if isinstance(path, JointPath):
        found = find_joint_vias(robot, trajectory, index, path, target, options, validate)
    if found is None:
        return (
            f"line {step.line}: no via configuration found that keeps this {step.kind} move clear; "
            "a linear move to the same pose takes another path"
        )
    moves, factor = found
    vias = len(moves) - 1
    summary = (
        f"line {step.line}: {step.kind} move split at {vias} via {'configuration' if vias == 1 else 'configurations'} "
        f"off the singular region (each joint line keeps I >= {target:.3f} m; the end pose is unchanged)"
    )
    if factor < 1.0:
        summary += f", at {factor * 100:.1f}% of the programmed speed so that every stop ends clear"
    return moves, summary


def _kind(new: Step | tuple[Step, ...], old: Step) -> str:
    return "reshape" if not isinstance(new, Step) or new.kind != old.kind else "slowdown"


def _replacements(trajectory: Trajectory, changes: dict[int, Step | tuple[Step, ...]]) -> list[tuple[int, Step]]:
    """(the input's step index, step) per step of the adjusted trajectory: a change may be several moves."""
    out: list[tuple[int, Step]] = []
    for i, step in enumerate(trajectory.steps):
        new = changes.get(i, step)
        out += [(i, s) for s in ((new,) if isinstance(new, Step) else new)]
    return out


def _origins(trajectory: Trajectory, changes: dict[int, Step | tuple[Step, ...]]) -> list[int]:
    return [i for i, _ in _replacements(trajectory, changes)]


def _with(trajectory: Trajectory, changes: dict[int, Step | tuple[Step, ...]]) -> Trajectory:
    steps = tuple(replace(step, index=k) for k, (_, step) in enumerate(_replacements(trajectory, changes)))
    return replace(trajectory, steps=steps)


PROPOSAL_MARK = "# Proposed by hexa-check for "  #: the first line of every proposal written


def proposal_path(out_dir: Path, source: Path, inputs: set[Path], sources: tuple[str, ...] = ()) -> Path:
    """``DIR/<stem>.proposed.yaml``: unique per input among ``sources`` (parent folders added
    where stems clash), never one of the run's inputs, never a file hexa-check did not write."""
    from hexa_check.input_files import input_at
    from hexa_check.output_names import stem_for

    stem = stem_for(str(source), sources)
    candidate = out_dir / f"{stem}.proposed.yaml"
    n = 2
    while candidate.resolve() in inputs or input_at(candidate) is not None or _foreign(candidate):
        candidate = out_dir / f"{stem}.proposed-{n}.yaml"
        n += 1
    return candidate


def _foreign(path: Path) -> bool:
    """Whether ``path`` exists and is not a proposal hexa-check wrote (so must not be overwritten)."""
    import stat

    try:
        if not stat.S_ISREG(os.stat(path).st_mode):  # a FIFO is never opened (it would block)
            return True
        with open(path, "rb") as handle:
            return not handle.read(len(PROPOSAL_MARK)).startswith(PROPOSAL_MARK.encode())
    except FileNotFoundError:
        return os.path.lexists(path)  # a dangling link: not ours either
    except OSError:
        return True


def robot_reference(trajectory: Trajectory, out_dir: Path) -> str:
    """The robot reference as seen from ``out_dir`` (built-in names stay as they are)."""
    ref = trajectory.robot_path
    if not ref.endswith((".yaml", ".yml")):
        return trajectory.robot_ref
    try:
        return str(Path(ref).resolve().relative_to(out_dir.resolve()))
    except ValueError:
        return str(Path(ref).resolve())


def header(source: str, notes: list[str], status: str, findings: tuple[Finding, ...]) -> str:
    """The comment block on top of a proposed file: what changed and why."""
    from hexa_check.safe_text import printable

    lines = [
        f"{PROPOSAL_MARK.removeprefix('# ')}{printable(source)}.",
        f"The original has {len(findings)} unsafe segment(s): "
        + "; ".join(f"line {f.line} {f.cause} {f.start_s:.3f}-{f.end_s:.3f} s" for f in findings[:6]),
        "Changes:",
        *[f"  - {note}" for note in dict.fromkeys(notes)],
        f"Re-validated with hexa-check: {status}.",
    ]
    return "\n".join(lines)
