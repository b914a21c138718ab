"""Blended linear moves: velocity blending of two jerk-limited moves (hexa_check.timing.blend).

References: the same moves timed rest to rest (the profile of each move is its own), the
programmed via points, and finite differences of the sampled joints.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.timing.blend import BlendedPath
from hexa_check.timing.path import LinearPath
from hexa_check.trajectory import load_trajectory

HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"
CORNERS = (
    "  - linear: {to: [60, 0, 420, 0, 0, 0], speed: 100, blend: 15}\n"
    "  - linear: {to: [60, 60, 420, 0, 0, 10], speed: 100, blend: 10}\n"
    "  - linear: {to: [0, 60, 430, 0, 0, 0], speed: 100}\n"
    "  - dwell: 0.2\n"
)
VIA_POINTS_M = np.array([[0.06, 0.0, 0.42], [0.06, 0.06, 0.42]])
RADII_M = (0.015, 0.010)


def _write(tmp_path: Path, body: str, name: str = "traj.yaml") -> Path:
    path = tmp_path / name
    path.write_text(HEAD + body)
    return path


@pytest.fixture(scope="module")
def robot():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


@pytest.fixture()
def both(tmp_path: Path, robot):  # type: ignore[no-untyped-def]
    """The blended corners and the same moves without blends, sampled."""
    blended = sample_trajectory(robot, load_trajectory(_write(tmp_path, CORNERS, "blended.yaml")))
    sharp_text = CORNERS.replace(", blend: 15", "").replace(", blend: 10", "")
    sharp = sample_trajectory(robot, load_trajectory(_write(tmp_path, sharp_text, "sharp.yaml")))
    return blended, sharp


def test_each_move_keeps_its_own_profile_outside_the_overlaps(both) -> None:  # type: ignore[no-untyped-def]
    blended, sharp = both
    first, last = blended.pieces[0], blended.pieces[2]
    handover = blended.pieces[1].start_s
    before = blended.times < handover
    assert np.array_equal(blended.poses[before], sharp.poses[: before.sum()])  # move 1 alone: identical
    # after the second overlap only move 3 moves: its rest-to-rest path and profile, shifted
    chain = last.path
    assert isinstance(chain, BlendedPath) and isinstance(first.path, BlendedPath)
    third = chain.moves[2]
    end_of_second = chain.moves[1].start_s + chain.moves[1].profile.duration_s
    t = np.linspace(end_of_second, third.start_s + third.profile.duration_s, 200)
    s, _, _ = sharp.pieces[2].profile.evaluate(t - third.start_s)
    expected = LinearPath(sharp.pieces[2].path.start, sharp.pieces[2].path.end).poses(s)
    np.testing.assert_allclose(chain.poses(t - chain.offset_s), expected, atol=1e-12)


def test_the_next_move_starts_when_this_one_is_r_from_its_target(both) -> None:  # type: ignore[no-untyped-def]
    blended, sharp = both
    for k, (via, radius) in enumerate(zip(VIA_POINTS_M, RADII_M, strict=True)):
        piece = sharp.pieces[k]
        chain = blended.pieces[k + 1].path
        assert isinstance(chain, BlendedPath)
        into_move = chain.offset_s - chain.moves[k].start_s  # time since move k started
        s, _, _ = piece.profile.evaluate(np.array([into_move]))
        where = piece.path.poses(s)[0, :3]
        assert np.linalg.norm(where - via) == pytest.approx(radius, abs=1e-9)
    saved = sum(p.duration_s for p in sharp.pieces[:3]) - sum(p.duration_s for p in blended.pieces[:3])
    assert blended.duration_s == pytest.approx(sharp.duration_s - saved, abs=1.5e-3)
    assert saved > 0.1  # the corners no longer stop the robot


def test_the_platform_rounds_the_corners_without_stopping(both) -> None:  # type: ignore[no-untyped-def]
    blended, _ = both
    for via, radius in zip(VIA_POINTS_M, RADII_M, strict=True):
        closest = np.linalg.norm(blended.poses[:, :3] - via, axis=1).min()
        assert 1e-4 < closest < radius  # near the via point, not through it
    speed = np.linalg.norm(np.gradient(blended.poses[:, :3], blended.times, axis=0), axis=1)
    moving = (blended.times > 0.2) & (blended.times < blended.pieces[2].start_s + 0.3)
    assert speed[moving].min() > 0.05  # m/s: no stop at either via point
    np.testing.assert_allclose(blended.poses[-1], [0.0, 0.06, 0.43, 0.0, 0.0, 0.0], atol=1e-12)


def test_sampled_joint_rates_are_the_derivatives_of_the_sampled_joints(both) -> None:  # type: ignore[no-untyped-def]
    blended, _ = both
    inner = slice(2, -2)
    qd_fd = np.gradient(blended.joints, blended.times, axis=0)
    assert np.abs(qd_fd - blended.joint_velocity)[inner].max() < 1e-3 * np.abs(blended.joint_velocity).max()
    qdd_fd = np.gradient(blended.joint_velocity, blended.times, axis=0)
    # central differences of a jerk-limited motion err by about jerk * period / 2 at phase switches
    assert np.abs(qdd_fd - blended.joint_acceleration)[inner].max() < 0.05 * np.abs(blended.joint_acceleration).max()


def test_poses_are_continuous_across_the_handovers(both) -> None:  # type: ignore[no-untyped-def]
    blended, _ = both
    for piece in blended.pieces[1:3]:
        before, after = blended.pieces[piece.step.index - 1].path, piece.path
        assert isinstance(before, BlendedPath) and isinstance(after, BlendedPath)
        at = np.array([piece.start_s - blended.pieces[piece.step.index - 1].start_s])
        np.testing.assert_allclose(before.poses(at), after.poses(np.zeros(1)), atol=1e-15)


def test_a_blend_the_joints_cannot_follow_is_a_limits_finding(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """Each move alone is within the limits at 600 mm/s; their sum in the corner is not."""
    body = (
        "  - linear: {to: [80, 0, 420, 0, 0, 0], speed: %s, blend: 40}\n"
        "  - linear: {to: [80, 80, 420, 0, 0, 0], speed: %s}\n"
    )
    sharp = _write(tmp_path, body.replace(", blend: 40", "") % (600, 600), "sharp.yaml")
    assert run(["validate", str(sharp), "--format", "json"]) == 0
    capsys.readouterr()
    blended = _write(tmp_path, body % (600, 600), "blended.yaml")
    assert run(["validate", str(blended), "--format", "json"]) == 1
    import json

    report = json.loads(capsys.readouterr().out)["trajectories"][0]
    assert [s["cause"] for s in report["segments"]] == ["limits"]
    # the platform stays far from the singular region: the report says no escape is needed
    assert run(["validate", str(blended), "--format", "terminal"]) == 1
    out = capsys.readouterr().out
    assert "no escape needed: the robot stops at I = 0.0" in out and "escape 0.00 s" not in out


@pytest.mark.parametrize(
    ("body", "line", "message"),
    [
        ("  - linear: {to: [80, 0, 420, 0, 0, 0], speed: 50, blend: 10}\n", 6, "blend: expected a linear move after"),
        (
            "  - linear: {to: [80, 0, 420, 0, 0, 0], speed: 50, blend: 10}\n  - dwell: 1\n",
            6,
            "got a dwell step",
        ),
        (
            "  - linear: {to: [80, 0, 420, 0, 0, 0], speed: 50}\n"
            "  - linear: {to: [80, 10, 420, 0, 0, 0], speed: 50, blend: 6}\n"
            "  - linear: {to: [80, 10, 480, 0, 0, 0], speed: 50}\n",
            7,
            "radius 6 mm is more than half of this move (10 mm long), expected at most 5 mm",
        ),
        (
            "  - linear: {to: [80, 0, 420, 0, 0, 0], speed: 50, blend: 10}\n"
            "  - linear: {to: [80, 0, 420, 0, 0, 20], angular_speed: 10}\n",
            6,
            "more than half of the next move (0 mm long)",
        ),
    ],
    ids=["at-the-end", "before-a-dwell", "radius-too-large", "into-a-pure-rotation"],
)
def test_a_blend_that_cannot_be_built_is_a_located_input_error(  # type: ignore[no-untyped-def]
    tmp_path: Path, capsys, body: str, line: int, message: str
) -> None:
    path = _write(tmp_path, body)
    assert run(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"{path}:{line}: "), err
    assert message in err[0]


def test_blend_zero_is_no_blend(tmp_path: Path, robot) -> None:  # type: ignore[no-untyped-def]
    plain = (
        "  - linear: {to: [60, 0, 420, 0, 0, 0], speed: 100}\n  - linear: {to: [60, 60, 420, 0, 0, 0], speed: 100}\n"
    )
    zero = plain.replace("speed: 100}", "speed: 100, blend: 0}", 1)
    a = sample_trajectory(robot, load_trajectory(_write(tmp_path, plain, "a.yaml")))
    b = sample_trajectory(robot, load_trajectory(_write(tmp_path, zero, "b.yaml")))
    assert np.array_equal(a.poses, b.poses) and np.array_equal(a.joint_velocity, b.joint_velocity)


def test_a_proposal_keeps_the_blend(tmp_path: Path) -> None:
    """The shipped fast approach, entered through a blended corner: the slowdown keeps the blend."""
    text = (
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [32.1, -24.0, 383.6, 6.3, -1.5, 24.7]\n"
        "segments:\n"
        "  - linear: {to: [0, -34, 420, -8, -8, 20], speed: 300, blend: 10}\n"
        "  - linear: {to: [-35.6, -43.6, 461.1, -23.1, -15.9, 15.2], speed: 300}\n"
        "  - dwell: 0.2\n"
    )
    path = tmp_path / "approach.yaml"
    path.write_text(text)
    out = tmp_path / "proposals"
    report_file = tmp_path / "r.json"
    assert run(["validate", str(path), "--propose", str(out), "--format", "json", "-o", str(report_file)]) == 1
    import json

    segments = json.loads(report_file.read_text())["trajectories"][0]["segments"]
    assert [(s["cause"], s["line"], s["proposal"]["kind"]) for s in segments] == [("braking", 7, "slowdown")]
    written = out / "approach.proposed.yaml"
    proposed = load_trajectory(written)
    assert proposed.steps[0].blend_m == pytest.approx(0.010, abs=1e-15)
    assert proposed.steps[1].speed_mps < 0.3
    assert run(["validate", str(written)]) == 0
    assert path.read_text() == text  # the input is untouched


def _superposed(chain: BlendedPath, t: np.ndarray) -> np.ndarray:
    """Every move of the chain summed at chain times t: the definition, without shortcuts."""
    from hexa_check.kinematics.rotation import exp_so3, matrix_to_rpy, rpy_to_matrix

    first = chain.moves[0].path.start
    position = np.broadcast_to(first[:3], (t.size, 3)).copy()
    R = np.broadcast_to(rpy_to_matrix(first[3:]), (t.size, 3, 3))
    for move in chain.moves:
        local = np.clip(t - move.start_s, 0.0, move.profile.duration_s)
        s = np.where(local >= move.profile.duration_s, 1.0, move.profile.evaluate(local)[0])
        position += s[:, None] * (move.path.end[:3] - move.path.start[:3])
        R = R @ exp_so3(s[:, None] * move.path.rotvec)
    return np.concatenate([position, matrix_to_rpy(R)], axis=1)


def test_windows_equal_the_full_superposition(both) -> None:  # type: ignore[no-untyped-def]
    """Each window evaluates only the moves under way; the sum over every move gives the same poses."""
    from hexa_check.kinematics.rotation import rpy_to_matrix

    blended, _ = both
    rng = np.random.default_rng(7)
    for piece in blended.pieces[:3]:
        window = piece.path
        assert isinstance(window, BlendedPath)
        u = np.sort(rng.uniform(-1e-3, piece.duration_s + 1e-3, 400))
        got = window.poses(u)
        expected = _superposed(window, u + window.offset_s)
        np.testing.assert_allclose(got[:, :3], expected[:, :3], atol=1e-15)
        np.testing.assert_allclose(rpy_to_matrix(got[:, 3:]), rpy_to_matrix(expected[:, 3:]), atol=1e-12)


def test_a_long_blended_chain_costs_per_window_not_per_move(tmp_path: Path, robot) -> None:  # type: ignore[no-untyped-def]
    """A zig-zag of 300 blended moves (a glue bead, say) samples like 300 separate moves."""
    import time

    zig = "".join(
        f"  - linear: {{to: [{(k % 2) * 40 - 20}, {k * 0.5 - 75:.1f}, 430, 0, 0, {(k % 3) - 1}], "
        "speed: 200, blend: 5}\n"
        for k in range(300)
    )
    zig = zig[: zig.rindex(", blend: 5")] + "}\n"  # the last move stops
    start = time.perf_counter()
    samples = sample_trajectory(robot, load_trajectory(_write(tmp_path, zig + "  - dwell: 0.1\n")))
    seconds = time.perf_counter() - start
    assert all(isinstance(p.path, BlendedPath) for p in samples.pieces[:300])
    assert len(samples.pieces[0].path.moves) == 300  # one chain
    assert seconds < 30.0  # was quadratic in the chain length; about 1 s now
    assert np.all(np.isfinite(samples.joint_velocity))


def test_yaw_across_180_degrees_stays_continuous(tmp_path: Path, robot) -> None:  # type: ignore[no-untyped-def]
    """170 deg to -170 deg is a 20 deg turn, also when blended: the sampled yaw has no 360 deg jump."""
    body = (
        "  - linear: {to: [40, 0, 430, 0, 0, 170], speed: 100, angular_speed: 60, blend: 10}\n"
        "  - linear: {to: [40, 40, 430, 0, 0, -170], speed: 100, angular_speed: 60}\n"
    )
    text = body.replace("start: [0, 0, 420, 0, 0, 0]", "")
    path = tmp_path / "yaw.yaml"
    path.write_text(HEAD.replace("start: [0, 0, 420, 0, 0, 0]", "start: [0, 0, 430, 0, 0, 160]") + text)
    samples = sample_trajectory(robot, load_trajectory(path))
    yaw = np.degrees(samples.poses[:, 5])
    assert np.abs(np.diff(yaw)).max() < 1.0  # deg per sample
    assert abs(((yaw[-1] + 180) % 360) - 180 - (-170)) < 1e-9
