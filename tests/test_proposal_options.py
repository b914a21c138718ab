"""Proposals are searched and re-checked under the run's options (issue 10, finding 5).

A spy on ``validate_trajectory`` records the options of every validation a proposal makes;
a behavioural test shows the trajectory's margin changes the proposed speed.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

import hexa_check.pipeline as pipeline
from hexa_check.trajectory import load_trajectory
from hexa_check.validation import ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
FAST = ROOT / "trajectories" / "braking_fast_approach.yaml"


def test_every_proposal_validation_uses_the_runs_options(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[tuple[ValidationOptions | None, float | None]] = []
    original = pipeline.validate_trajectory

    def spy(robot, trajectory, options=None):  # type: ignore[no-untyped-def]
        seen.append((options, trajectory.margin_m))
        return original(robot, trajectory, options)

    monkeypatch.setattr(pipeline, "validate_trajectory", spy)
    source = tmp_path / "fast.yaml"
    source.write_text(FAST.read_text().replace("robot: hexa\n", "robot: hexa\nmargin: 0.5\n"))
    options = ValidationOptions(rate_hz=2000.0, exhaustive=True, propose_dir=str(tmp_path / "out"), escapes=False)
    result = validate_file(str(source), options)
    assert result.proposal_file is not None
    assert len(seen) > 5  # the run, the bisection of the slowdown, the re-check
    for n, (used, margin) in enumerate(seen):
        assert used is not None
        assert (used.rate_hz, used.exhaustive) == (2000.0, True)
        # the run's own call, then the proposal's: every declared model
        assert used.stop_model == (None if n == 0 else "path+independent")
        assert margin == pytest.approx(0.0005)


def test_the_recheck_uses_exhaustive_and_the_stop_model(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[ValidationOptions | None] = []
    original = pipeline.validate_trajectory

    def spy(robot, trajectory, options=None):  # type: ignore[no-untyped-def]
        seen.append(options)
        return original(robot, trajectory, options)

    monkeypatch.setattr(pipeline, "validate_trajectory", spy)
    source = tmp_path / "fast.yaml"
    shutil.copy(FAST, source)
    options = ValidationOptions(
        stop_model="independent", exhaustive=True, propose_dir=str(tmp_path / "out"), escapes=False
    )
    result = validate_file(str(source), options)
    assert result.proposal_status == "safe"
    last = seen[-1]  # the re-check of the written proposal
    assert last is not None and last.exhaustive and last.stop_model == "independent"


def _proposed_speed(folder: Path, margin_mm: float | None) -> float:
    source = folder / f"fast_{margin_mm}.yaml"
    extra = "" if margin_mm is None else f"margin: {margin_mm}\n"
    source.write_text(FAST.read_text().replace("robot: hexa\n", "robot: hexa\n" + extra))
    result = validate_file(str(source), ValidationOptions(propose_dir=str(folder / "out"), escapes=False))
    assert result.proposal_status == "safe"
    assert result.proposal_file is not None
    speed = load_trajectory(result.proposal_file).steps[0].speed_mps
    assert speed is not None
    return speed


def test_a_margin_lowers_the_proposed_speed(tmp_path: Path) -> None:
    plain = _proposed_speed(tmp_path, None)
    with_margin = _proposed_speed(tmp_path, 0.5)  # 0.5 mm more index margin: stops must end higher
    assert with_margin < plain * 0.97


def test_a_reshape_reaches_the_margin(tmp_path: Path) -> None:
    """With a 5 mm margin (threshold 34 mm, above the release threshold) the reshape still lifts
    the pass clear of the raised threshold: its target includes the margin."""
    source = tmp_path / "crossing.yaml"
    text = (ROOT / "trajectories" / "singular_crossing.yaml").read_text()
    source.write_text(text.replace("robot: hexa\n", "robot: hexa\nmargin: 5\n").replace("z: 15", "z: 40"))
    result = validate_file(str(source), ValidationOptions(propose_dir=str(tmp_path / "out"), escapes=False))
    kinds = [p.kind if p else None for p in result.proposals]
    assert "reshape" in kinds
    assert result.proposal_status == "safe"
