"""Escape paths (paper eq. 19) and proposals (slowdown, reshape) for findings."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.escape import escape
from hexa_check.index.measure import index_detail
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import POSE_AXES
from hexa_check.validation import ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
TILTED = np.array([0.0, 0.0, 0.41, np.radians(20), np.radians(20), 0.0])  # I = 0.0199 m


@pytest.fixture(scope="module")
def robot():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


@pytest.mark.parametrize("locks", [(), ("z",), ("x", "y", "z"), ("roll", "yaw")])
def test_escape_reaches_release_keeps_locks_and_never_lowers_the_index(robot, locks) -> None:  # type: ignore[no-untyped-def]
    result = escape(robot, TILTED, locks)
    assert result.ok, result.message
    assert result.final_index >= robot.release_threshold_m
    assert result.index[0] == pytest.approx(0.019869, abs=1e-5)
    for axis in locks:
        column = result.poses[:, POSE_AXES.index(axis)]
        assert np.abs(column - column[0]).max() <= 1e-12, axis
    assert np.diff(result.index).min() >= -1e-9  # monotone up to numerical noise
    speeds = np.abs(np.diff(result.poses, axis=0)) / (1.0 / robot.rate_hz)
    assert np.linalg.norm(speeds[:, :3], axis=1).max() <= robot.escape_linear_speed * (1 + 1e-6)
    assert np.linalg.norm(speeds[:, 3:], axis=1).max() <= robot.escape_angular_speed * (1 + 1e-6)
    assert np.abs(result.displacement - (result.poses[-1] - result.poses[0])).max() == 0.0


def test_escape_ends_at_rest(robot) -> None:  # type: ignore[no-untyped-def]
    result = escape(robot, TILTED)
    last_step = np.abs(result.poses[-1] - result.poses[-2]).max()
    assert last_step < 1e-7  # m or rad per cycle at the end: at rest


def test_z_carries_a_large_part_of_the_gradient(robot) -> None:  # type: ignore[no-untyped-def]
    """The paper's observation (section 7): +z carries an important part of grad I."""
    gradient = index_detail(robot, TILTED[None, :]).gradient[0]
    assert gradient[2] > 0  # I grows with +z
    assert abs(gradient[2]) / np.linalg.norm(gradient[:3]) > 0.5
    free = escape(robot, TILTED)
    locked = escape(robot, TILTED, ("z",))
    assert free.displacement[2] > 0.01  # more than 10 mm up when z is free
    assert locked.displacement[2] == 0.0
    assert locked.duration_s > 1.1 * free.duration_s  # without z the way out is longer


@pytest.mark.parametrize(
    ("pose", "reason"),
    [
        (TILTED, "the gradient of I vanishes"),  # yaw = 0 is a symmetry: d I / d yaw = 0 there
        (TILTED + np.array([0.02, 0.01, 0, 0, 0, 0]), "I stops rising"),  # a local maximum in yaw
    ],
)
def test_no_escape_names_the_lock_to_lift(robot, pose, reason) -> None:  # type: ignore[no-untyped-def]
    result = escape(robot, pose, ("x", "y", "z", "roll", "pitch"))
    assert not result.ok
    assert f"no escape: {reason}" in result.message
    gradient = index_detail(robot, result.poses[-1:]).gradient[0]
    best = POSE_AXES[int(np.argmax(np.abs(gradient[:5])))]  # the locked axis I depends on most
    assert f"lift the lock on {best}" in result.message
    assert result.duration_s < 5.0  # no endless loop


def test_escape_cli_json_and_exit_codes(capsys) -> None:  # type: ignore[no-untyped-def]
    assert (
        run(["escape", "--pose", "0", "0", "410", "20", "20", "0", "--units", "mm,deg", "--lock", "z", "--json"]) == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert set(data) >= {"duration_s", "final_pose", "final_index", "displacement", "path"}
    assert len(data["displacement"]) == 6 and data["displacement"][2] == 0.0
    assert data["final_index"] >= 0.031
    assert (
        run(["escape", "--pose", "0", "0", "410", "20", "20", "0", "--units", "mm,deg", "--lock", "x,y,z,roll,pitch"])
        == 1
    )


@pytest.fixture(scope="module")
def proposals(tmp_path_factory):  # type: ignore[no-untyped-def]
    folder = tmp_path_factory.mktemp("proposals")
    inputs = folder / "in"
    shutil.copytree(ROOT / "trajectories", inputs)
    before = {p.name: p.read_bytes() for p in inputs.glob("*.yaml")}
    report = folder / "report.json"
    code = run(
        ["validate", str(inputs / "*.yaml"), "--propose", str(folder / "out"), "--format", "json", "-o", str(report)]
    )
    return folder, code, json.loads(report.read_text()), before, inputs


def test_every_proposed_file_revalidates_safe(proposals) -> None:  # type: ignore[no-untyped-def]
    folder, code, _report, before, inputs = proposals
    assert code == 1
    written = sorted((folder / "out").glob("*.yaml"))
    assert [p.name for p in written] == [
        "braking_fast_approach.proposed.yaml",
        "fig3_escape.proposed.yaml",
        "hexapod_fichter.proposed.yaml",
        "joint_move_singular.proposed.yaml",
        "linear_hexa_tilt.proposed.yaml",
        "singular_crossing.proposed.yaml",
    ]
    for path in written:
        assert validate_file(str(path), ValidationOptions(escapes=False)).status == "safe", path
        assert path.read_text().startswith("# Proposed by hexa-check for ")
    assert {p.name: p.read_bytes() for p in inputs.glob("*.yaml")} == before  # inputs untouched


def test_proposal_kinds_in_json(proposals) -> None:  # type: ignore[no-untyped-def]
    _, _, report, _, _ = proposals
    kinds = {Path(t["file"]).name: [s["proposal"]["kind"] for s in t["segments"]] for t in report["trajectories"]}
    assert kinds == {
        "braking_fast_approach.yaml": ["slowdown"],
        "circle_safe.yaml": [],
        "fig3_escape.yaml": ["reshape"],
        "hexapod_fichter.yaml": ["reshape"],  # no free tolerances: every axis free, flagged for review
        "hexapod_safe.yaml": [],
        "linear_hexa_safe.yaml": [],
        "linear_hexa_tilt.yaml": ["reshape"],  # no free tolerances: every axis free, flagged for review
        "joint_move_singular.yaml": ["reshape", "reshape"],  # joint moves split at via configurations
        "pick_place_safe.yaml": [],
        "singular_crossing.yaml": ["reshape"],
    }
    for trajectory in report["trajectories"]:
        proposed = [s for s in trajectory["segments"] if s["proposal"]["kind"] != "none"]
        for segment in trajectory["segments"]:
            assert segment["escape"]["final_index"] >= 0.031
        for segment in proposed:
            assert segment["proposal"]["file"].endswith(".proposed.yaml")
        if proposed:
            assert trajectory["proposal_status"] == "safe"


def test_joint_move_vias_are_joint_moves_whose_joint_lines_clear_the_target(proposals) -> None:  # type: ignore[no-untyped-def]
    """joint_move_singular's proposal keeps each move's kind, timing keys and end pose, and every
    joint line between the vias keeps I above the release threshold (dense DK sampling, independent
    of the proposal's own grid)."""
    folder, *_ = proposals
    from hexa_check.index.measure import index_with_status
    from hexa_check.kinematics.inverse import leg_limits
    from hexa_check.timing.joint import poses_along
    from hexa_check.trajectory import load_trajectory

    robot = load_robot("hexa")
    original = load_trajectory(ROOT / "trajectories" / "joint_move_singular.yaml")
    proposed = load_trajectory(folder / "out" / "joint_move_singular.proposed.yaml")
    kinds = [s.kind for s in proposed.steps]
    assert kinds[0] == "ptp" and kinds[-1] == "joint" and "dwell" in kinds and len(kinds) <= 3 + 2 * 3
    assert np.allclose(proposed.steps[kinds.index("dwell") - 1].target, original.steps[0].target, atol=1e-9)
    assert np.allclose(proposed.steps[-1].joints, original.steps[2].joints, atol=1e-9)
    pose = np.asarray(proposed.start)
    q = leg_limits(robot, pose[None, :]).joints[0]
    for step in proposed.steps:
        if step.kind == "dwell":
            continue
        q_next = step.joints if step.kind == "joint" else leg_limits(robot, step.target[None, :]).joints[0]
        s = np.linspace(0.0, 1.0, 2001)[:, None]
        poses = poses_along(robot, q + s * (q_next - q), pose)
        index, status = index_with_status(robot, poses)
        assert np.all(status == 0) and index.min() >= robot.release_threshold_m, (step.name, index.min())
        q, pose = q_next, poses[-1]


def test_slowdown_is_the_smallest_that_works(proposals) -> None:  # type: ignore[no-untyped-def]
    folder, *_ = proposals
    from hexa_check.trajectory import load_trajectory

    proposed = load_trajectory(folder / "out" / "braking_fast_approach.proposed.yaml")
    speed = proposed.steps[0].speed_mps
    assert speed is not None and 0.05 < speed < 0.3  # slower than 300 mm/s
    # 5 % faster than proposed is unsafe again: the reduction is not larger than it needs to be
    text = (folder / "out" / "braking_fast_approach.proposed.yaml").read_text()
    faster = folder / "faster.yaml"
    faster.write_text(text.replace(f"speed: {speed * 1000:g}", f"speed: {speed * 1000 * 1.05:.4g}", 1))
    assert faster.read_text() != text
    assert validate_file(str(faster), ValidationOptions(escapes=False)).status == "unsafe"


def test_reshape_changes_only_free_axes_within_tolerance(proposals) -> None:  # type: ignore[no-untyped-def]
    """The reshape is written as blended linear moves whose via points lie on the reshaped path:
    each via differs from the programmed path (at its path parameter) only in the free axes, within
    their tolerances."""
    folder, *_ = proposals
    from hexa_check.sampling import sample_trajectory
    from hexa_check.trajectory import load_trajectory

    robot = load_robot("hexa")
    original = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "singular_crossing.yaml"))
    proposed = load_trajectory(folder / "out" / "singular_crossing.proposed.yaml")
    moves = [s for s in proposed.steps if (s.name or "").startswith("deburr pass (")]
    assert 2 <= len(moves) <= 4 and all(m.kind == "linear" for m in moves)
    assert moves[0].blend_m is not None and moves[0].blend_m > 0 and moves[-1].blend_m is None
    piece = original.pieces[1]
    free = original.trajectory.steps[1].free
    vias = np.array([m.target for m in moves])
    base = piece.path.poses(np.arange(1, len(moves) + 1) / len(moves))
    offset = vias - base
    for i, axis in enumerate(POSE_AXES):
        bound = free.get(axis, 0.0)
        # written to 6 significant digits: 1e-6 m, 2e-6 rad
        assert np.abs(offset[:, i]).max() <= bound + 2e-6, axis
    # the pass dips at its very end (its target is below the threshold): the end pose moves too,
    # and the next step starts from there
    assert np.abs(offset[-1]).max() > 1e-3


def test_an_escape_from_a_pose_above_release_is_not_needed() -> None:
    """A stop that ends above the release threshold needs no escape; reports say so instead of 'escape 0 s'."""
    from hexa_check.escape import escape
    from hexa_check.robot.loader import load_robot

    robot = load_robot("hexa")
    clear = escape(robot, np.array([0.0, 0.0, 0.42, 0.0, 0.0, 0.0]), ("z",), 1000.0)
    assert clear.ok and not clear.needed and clear.index[0] >= robot.release_threshold_m
    low = escape(robot, np.array([0.0, 0.0, 0.41, np.radians(20), np.radians(20), 0.0]), (), 1000.0)
    assert low.index[0] < robot.stop_threshold_m and low.needed


def test_a_configured_lock_adds_to_the_programmes_and_never_replaces_it() -> None:
    """A config's ``locks = ["roll"]`` replaced the programme's ``lock: [z]``, and the escape moved
    4.7 mm in z, towards what the lock keeps it off (an audit's case)."""
    from hexa_check.errors import InputError
    from hexa_check.locks import escape_locks

    assert escape_locks(["roll"], ("z",), ("x",)) == ("z", "roll")  # the programme's, plus the config's
    assert escape_locks(None, (), ("z",)) == ("z",)  # the robot's when the programme has none
    assert escape_locks(["x"], (), ("z",)) == ("x", "z")
    with pytest.raises(InputError, match="all six axes locked"):
        escape_locks(["x", "y", "roll"], ("z", "pitch", "yaw"), ())
