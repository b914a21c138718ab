"""Proposals people can review: the input's text with only the changed segments rewritten, reshapes
as a few blended linear moves, a unified diff under 30 lines (``--diff``), and every proposal
re-validates safe."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from hexa_check.cli.main import run
from hexa_check.proposals.text_edit import edited_text, linear_item, unified_diff
from hexa_check.trajectory import load_trajectory
from hexa_check.validation import ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
UNSAFE_WITH_PROPOSALS = (
    "braking_fast_approach",
    "fig3_escape",
    "hexapod_fichter",  # 6-UPS, no free axes: every axis free, flagged for review
    "joint_move_singular",  # ptp and joint moves: split at via configurations
    "linear_hexa_tilt",  # 6-PUS, no free axes
    "singular_crossing",
)


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, str]:
    folder = tmp_path_factory.mktemp("text")
    inputs = folder / "in"
    shutil.copytree(ROOT / "trajectories", inputs)
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        import io
        from contextlib import redirect_stdout

        out = io.StringIO()
        with redirect_stdout(out):
            code = run(["validate", "in/*.yaml", "--propose", "out", "--diff", "--no-escape", "-q"])
    assert code == 1
    return inputs, folder / "out", out.getvalue()


@pytest.mark.parametrize("name", UNSAFE_WITH_PROPOSALS)
def test_each_proposal_is_a_small_diff_that_revalidates_safe(written: tuple[Path, Path, str], name: str) -> None:
    inputs, out, _ = written
    before = (inputs / f"{name}.yaml").read_text("utf-8")
    after = (out / f"{name}.proposed.yaml").read_text("utf-8")
    diff = unified_diff(before, after, "a", "b")
    assert 0 < len(diff.splitlines()) < 30, diff
    assert validate_file(str(out / f"{name}.proposed.yaml"), ValidationOptions(escapes=False)).status == "safe"
    # every comment and every unchanged line of the input is kept, in order
    kept = [line for line in before.splitlines() if line not in {d[1:] for d in diff.splitlines() if d[:1] == "-"}]
    assert [line for line in after.splitlines() if line in set(kept)][-len(kept) :] == kept
    removed = [d for d in diff.splitlines() if d.startswith("-") and not d.startswith("---")]
    kinds = [s.kind for s in load_trajectory(inputs / f"{name}.yaml").steps if s.kind != "dwell"]
    # the unsafe segments' lines changed, nothing else
    assert 1 <= len(removed) <= len(kinds) and all(r.lstrip("- ").split(":")[0] in kinds for r in removed)
    assert all(not line.startswith("#") for line in before.splitlines() if f"-{line}" in removed)


def test_reshapes_are_blended_linear_moves_not_samples(written: tuple[Path, Path, str]) -> None:
    _, out, _ = written
    for name in ("fig3_escape", "singular_crossing"):
        steps = load_trajectory(out / f"{name}.proposed.yaml").steps
        assert all(step.kind != "samples" for step in steps)
        moves = [s for s in steps if s.name and re.search(r"\(\d/\d\)$", s.name)]
        assert 2 <= len(moves) <= 4 and any(m.blend_m for m in moves)


def test_diff_option_prints_each_diff(written: tuple[Path, Path, str]) -> None:
    _, _, printed = written
    for name in UNSAFE_WITH_PROPOSALS:
        assert f"--- in/{name}.yaml\n+++ out/{name}.proposed.yaml\n" in printed
    before = "-  - linear: {to: [-35.6, -43.6, 461.1, -23.1, -15.9, 15.2], speed: 300, name: fast approach}"
    assert before in printed
    after = re.search(
        r"^\+  - linear: \{to: \[-35\.6, -43\.6, 461\.1, -23\.1, -15\.9, 15\.2\], speed: ([0-9.]+), "
        r"name: fast approach\}$",
        printed,
        re.M,
    )
    assert after is not None and 0 < float(after.group(1)) < 300  # only the speed changed, and it is lower


def test_every_shipped_unsafe_programme_gets_a_short_diff_that_revalidates_safe(
    written: tuple[Path, Path, str],
) -> None:
    """The issue's must-show, over every trajectories/*.yaml whose verdict is unsafe (each has a finding
    in the run's output): ``--diff`` prints its proposal as a diff under 30 lines, and the proposal,
    validated on its own, is safe; joint moves and reshapes are moves, never inline samples."""
    _, out, printed = written
    unsafe = sorted({m.group(1) for m in re.finditer(r"^in/(\w+)\.yaml:\d+", printed, re.M)})
    assert set(UNSAFE_WITH_PROPOSALS) <= set(unsafe) and len(unsafe) == len(UNSAFE_WITH_PROPOSALS), unsafe
    blocks = re.split(r"^(?=--- in/)", printed, flags=re.M)[1:]
    diffs = {re.match(r"--- in/(\w+)\.yaml", b).group(1): b.splitlines() for b in blocks}  # type: ignore[union-attr]
    assert sorted(diffs) == unsafe
    for name in unsafe:
        lines = diffs[name]
        assert lines[1] == f"+++ out/{name}.proposed.yaml", name
        assert len(lines) < 30, (name, len(lines))
        assert not any(re.match(r"^\+\s*-? ?samples:", line) for line in lines), name
        assert validate_file(str(out / f"{name}.proposed.yaml"), ValidationOptions(escapes=False)).status == "safe"


def test_a_segment_over_several_lines_is_not_edited_in_place(tmp_path: Path) -> None:
    text = (
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
        "  - linear:\n      to: [0, 0, 440, 0, 0, 0]\n      speed: 50\n"
    )
    path = tmp_path / "block.yaml"
    path.write_text(text)
    trajectory = load_trajectory(path)
    from dataclasses import replace

    slower = replace(trajectory.steps[0], speed_mps=0.025)
    assert edited_text(text, trajectory, {0: slower}, "") is None  # the caller writes the whole programme
    flow = text.replace(
        "  - linear:\n      to: [0, 0, 440, 0, 0, 0]\n      speed: 50\n",
        "  - linear: {to: [0, 0, 440, 0, 0, 0], speed: 50}  # keep\n",
    )
    path.write_text(flow)
    trajectory = load_trajectory(path)
    edited = edited_text(flow, trajectory, {0: replace(trajectory.steps[0], speed_mps=0.025)}, "note")
    assert edited == "# note\n" + flow.replace("speed: 50}", "speed: 25}")


def test_a_name_that_needs_quotes_round_trips(tmp_path: Path) -> None:
    import numpy as np

    trajectory = load_trajectory(ROOT / "trajectories" / "singular_crossing.yaml")
    from dataclasses import replace

    step = replace(
        trajectory.steps[1],
        name="pass: a, b {x} # y (1/2)",
        blend_m=0.004,
        target=np.array([0.01, 0, 0.437, 0.2, 0.2, 0]),
    )
    item = linear_item(step, trajectory.units)
    path = tmp_path / "q.yaml"
    path.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
        f"  - linear: {item}\n  - linear: {{to: [0, 0, 450, 0, 0, 0], speed: 50}}\n"
    )
    loaded = load_trajectory(path).steps[0]
    assert loaded.name == step.name and loaded.blend_m == pytest.approx(0.004)
    np.testing.assert_allclose(loaded.target, step.target, atol=2e-6)  # 6 significant digits [m, rad]


def test_a_step_slowed_in_two_rounds_has_one_note_from_the_programmed_speed() -> None:
    """When the whole adjusted programme still brakes badly after a step's slowdown, the next round
    slows that step again: the header then has one line from the programmed speed to the final one
    (before: a second, near-identical line such as "85.5 -> 84.82")."""
    import re
    from types import SimpleNamespace

    from hexa_check.options import ValidationOptions
    from hexa_check.proposals.propose import propose_for
    from hexa_check.proposals.slowdown import find_slowdown
    from hexa_check.robot.loader import load_robot
    from hexa_check.vocabulary import Cause, Status

    trajectory = load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml")

    limits = {"alone": 0.1, "whole": 0.1}

    def fake_validate(robot, candidate, options):  # type: ignore[no-untyped-def]
        """Safe when the fast approach runs at most ``limits`` [m/s], alone or within the programme
        (where, e.g., a blend that the check alone leaves out can make it a little lower)."""
        limit = limits["alone" if len(candidate.steps) == 1 else "whole"]
        bad = [
            k
            for k, step in enumerate(candidate.steps)
            if step.name == "fast approach" and (step.speed_mps or 0.0) > limit
        ]
        findings = tuple(SimpleNamespace(cause=Cause.BRAKING, step_index=k) for k in bad)
        return SimpleNamespace(status=Status.UNSAFE if bad else Status.SAFE, findings=findings)

    first = find_slowdown(load_robot("hexa"), trajectory, 0, ValidationOptions(), fake_validate)  # type: ignore[arg-type]
    assert first is not None and first.step.speed_mps is not None
    limits["whole"] = first.step.speed_mps * 0.998  # the first round's speed fails within the programme
    finding = SimpleNamespace(cause=Cause.BRAKING, step_index=0, line=12)
    _, adjusted, notes, _ = propose_for(
        load_robot("hexa"),
        trajectory,
        None,
        (finding,),
        ValidationOptions(),
        fake_validate,  # type: ignore[arg-type]
    )
    assert adjusted is not None and fake_validate(None, adjusted, None).status == Status.SAFE
    assert len(notes) == 1, notes
    match = re.fullmatch(r"line 12: speed 300 -> ([0-9.]+) mm/s \(([0-9.]+)% of the programmed speed\) .*", notes[0])
    assert match is not None, notes[0]
    final = adjusted.steps[0].speed_mps * 1000
    assert float(match.group(1)) == pytest.approx(final, abs=0.01) and final <= limits["whole"] * 1000
    assert float(match.group(2)) == pytest.approx(final / 3, abs=0.1)


def test_joint_vias_are_written_in_the_file_units_of_their_robot() -> None:
    """A via of a joint move is written as ``- joint: {to: [...]}`` in the file's angle unit, or in its
    length unit on a robot with prismatic actuators (6-UPS leg lengths, 6-PUS slider positions)."""
    import numpy as np

    from hexa_check.proposals.text_edit import move_item
    from hexa_check.trajectory.model import Step
    from hexa_check.units import Units

    units = Units("mm", "deg")
    step = Step(
        kind="joint",
        index=0,
        line=7,
        name="back (1/2)",
        target=np.zeros(6),
        joints=np.array([0.5, 0.6, 0.7, 0.8, 0.9, 1.0]),
        speed_fraction=0.5,
    )
    assert (
        move_item(step, units, prismatic=True) == "{to: [500, 600, 700, 800, 900, 1000], speed: 0.5, name: back (1/2)}"
    )
    revolute = move_item(step, units)
    assert revolute.startswith("{to: [28.6479, 34.3775, 40.107, 45.8366, 51.5662, 57.2958], speed: 0.5")


@pytest.mark.parametrize("name", ["singular_crossing", "fig3_escape"])
def test_a_reshape_says_what_it_does_to_the_timing(written: tuple[Path, Path, str], name: str) -> None:
    """The via-point moves of a reshape are timed by the robot, and blended corners add the moves'
    speeds: the proposal sped a 50 mm/s pass up to 76 mm/s and a 1.5 s step to 1.16 s without a
    word (an audit's case). Reference: the TCP positions of both programmes sampled at 1 kHz."""
    import numpy as np

    from hexa_check.robot.loader import load_robot
    from hexa_check.sampling import sample_trajectory

    inputs, out, _ = written
    text = (out / f"{name}.proposed.yaml").read_text()
    match = re.search(
        r"the stretch takes (\S+) s at up to (\S+) mm/s \(as programmed: (\S+) s at up to (\S+) mm/s", text
    )
    assert match, text[:2000]
    robot = load_robot("hexa")

    def stretch(path: Path, lines: set[int]) -> tuple[float, float]:
        samples = sample_trajectory(robot, load_trajectory(path))
        steps = [s.index for s in samples.trajectory.steps if s.line in lines]
        rows = np.flatnonzero(np.isin(samples.step_of_sample, steps))
        positions = samples.poses[rows[0] : rows[-1] + 2, :3]
        speed = np.linalg.norm(np.diff(positions, axis=0), axis=1) / np.diff(samples.times[rows[0] : rows[-1] + 2])
        pieces = [p for p in samples.pieces if p.step.index in steps]
        return pieces[-1].start_s + pieces[-1].duration_s - pieces[0].start_s, float(speed.max()) * 1e3

    original = load_trajectory(inputs / f"{name}.yaml")
    reshaped = next(s for s in original.steps if f"line {s.line}: reshaped" in text)
    proposed = load_trajectory(out / f"{name}.proposed.yaml")
    new_lines = {s.line for s in proposed.steps if s.name and s.name.startswith(f"{reshaped.name} (")}
    new_s, new_v = stretch(out / f"{name}.proposed.yaml", new_lines)
    old_s, old_v = stretch(inputs / f"{name}.yaml", {reshaped.line})
    figures = [float(v) for v in match.groups()]
    assert figures[0] == pytest.approx(new_s, rel=5e-3) and figures[2] == pytest.approx(old_s, rel=5e-3)
    assert figures[1] == pytest.approx(new_v, rel=2e-2) and figures[3] == pytest.approx(old_v, rel=2e-2)
    cap = reshaped.speed_mps * 1e3 if reshaped.speed_mps else None
    assert (cap is not None and new_v > cap * 1.001) == ("above the step's speed cap" in text)


def test_a_reshape_that_moves_the_end_pose_says_so(written: tuple[Path, Path, str]) -> None:
    """hexapod_fichter's reshape stops 5 deg short of the programmed yaw: the note called that a
    "peak offset" (an audit's case). Reference: the proposal's last via target against the
    programmed target."""
    import numpy as np

    inputs, out, _ = written
    text = (out / "hexapod_fichter.proposed.yaml").read_text()
    match = re.search(r"\(end pose moved by yaw (\S+) deg\)", text)
    assert match and "the steps after it start from the moved end pose" in text, text[:1500]
    original = load_trajectory(inputs / "hexapod_fichter.yaml")
    proposed = load_trajectory(out / "hexapod_fichter.proposed.yaml")
    reshaped = next(s for s in original.steps if f"line {s.line}: " in text and s.target is not None)
    stem = f"{reshaped.name or 'reshaped'} ("
    last = [s for s in proposed.steps if s.name and s.name.startswith(stem)][-1]
    moved = np.degrees(np.asarray(last.target) - np.asarray(reshaped.target))
    assert moved[5] == pytest.approx(float(match.group(1)), abs=0.01) and np.abs(moved[:5]).max() < 1e-6
