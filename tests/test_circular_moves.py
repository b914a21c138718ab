"""Circular moves: samples on the circle through the three points (an independent linear-system
centre), through ``via``, orientation by slerp, speed along the arc, located errors, schema."""

from __future__ import annotations

import textwrap
from dataclasses import replace

import numpy as np
import pytest

from hexa_check.errors import InputError
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.timing.circular import CircularPath
from hexa_check.timing.path import LinearPath
from hexa_check.trajectory import spec
from hexa_check.trajectory.loader import parse_trajectory
from hexa_check.trajectory.model import dump_trajectory_yaml
from hexa_check.trajectory.schema import json_schema
from hexa_check.validation import validate_trajectory
from hexa_check.yaml_source import load_yaml_text

ROBOT = load_robot("hexa")
START = [-60.0, 10.0, 440.0, 5.0, 0.0, 0.0]
VIA = [5.0, 55.0, 455.0, 0.0, 0.0, 30.0]  # its orientation is not used
TO = [50.0, -20.0, 450.0, 0.0, 8.0, 15.0]


def _traj(segments: str, start: list[float] = START):  # type: ignore[no-untyped-def]
    text = f"version: 1\nrobot: hexa\nunits: {{length: mm, angle: deg}}\nstart: {start}\nsegments:\n"
    text += textwrap.indent(textwrap.dedent(segments), "  ")
    return parse_trajectory(load_yaml_text(text, "arc.yaml", "trajectory file"), "arc.yaml")


def _m(pose: list[float]) -> np.ndarray:
    return np.array(pose[:3]) / 1000.0


def _centre_reference(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray) -> np.ndarray:
    """Centre of the circle through three points: equidistant from them, in their plane."""
    n = np.cross(p1 - p0, p2 - p0)
    matrix = np.array([2 * (p1 - p0), 2 * (p2 - p0), n])
    rhs = np.array([p1 @ p1 - p0 @ p0, p2 @ p2 - p0 @ p0, n @ p0])
    return np.linalg.solve(matrix, rhs)


def test_samples_lie_on_the_arc_and_pass_through_via() -> None:
    traj = _traj(f"- circular: {{via: {VIA}, to: {TO}, speed: 120}}\n")
    samples = sample_trajectory(ROBOT, traj)
    p0, p1, p2 = _m(START), _m(VIA), _m(TO)
    centre = _centre_reference(p0, p1, p2)
    radius = np.linalg.norm(p0 - centre)
    normal = np.cross(p1 - p0, p2 - p0)
    normal /= np.linalg.norm(normal)
    positions = samples.poses[:, :3]
    assert np.abs(np.linalg.norm(positions - centre, axis=1) - radius).max() <= 1e-9
    assert np.abs((positions - centre) @ normal).max() <= 1e-9
    assert np.abs(positions[0] - p0).max() < 1e-12 and np.abs(positions[-1] - p2).max() < 1e-12
    path = samples.pieces[0].path
    assert isinstance(path, CircularPath)
    assert np.abs(path.poses(np.array([path.via_s]))[0, :3] - p1).max() <= 1e-12
    # the sampled arc passes via: the nearest sample is within half a sample's travel of it
    step = np.linalg.norm(np.diff(positions, axis=0), axis=1)
    nearest = int(np.argmin(np.linalg.norm(positions - p1, axis=1)))
    assert np.linalg.norm(positions[nearest] - p1) <= step.max() / 2 + 1e-12
    assert 0 < nearest < positions.shape[0] - 1  # via is inside the arc, not an end
    # the arc length, and the speed along it: 120 mm/s at the cruise
    angle = np.arccos(((p0 - centre) @ (p2 - centre)) / radius**2)
    long_way = ((p1 - centre) @ (p0 + p2 - 2 * centre)) < 0  # via on the far side of the chord
    sweep = 2 * np.pi - angle if long_way else angle
    assert path.length_m == pytest.approx(radius * sweep, rel=1e-12)
    speed = step * samples.rate_hz
    assert speed.max() == pytest.approx(0.120, rel=1e-3)


def test_orientation_is_the_slerp_from_start_to_to() -> None:
    traj = _traj(f"- circular: {{via: {VIA}, to: {TO}, duration: 2}}\n")
    samples = sample_trajectory(ROBOT, traj)
    piece = samples.pieces[0]
    assert piece.profile is not None
    s, _, _ = piece.profile.evaluate(samples.times)
    start = np.r_[_m(START), np.radians(START[3:])]
    end = np.r_[_m(TO), np.radians(TO[3:])]
    slerp = LinearPath(start, end).poses(s)
    assert np.abs(samples.poses[:, 3:] - slerp[:, 3:]).max() < 1e-12
    assert np.abs(samples.poses[-1, 3:] - np.radians(TO[3:])).max() < 1e-12


def test_half_circle_goes_the_way_of_via() -> None:
    # start and to opposite: via on +y or -y picks the half circle
    for sign in (1, -1):
        traj = _traj(
            f"- circular: {{via: [0, {60 * sign}, 440, 0, 0, 0], to: [60, 0, 440, 0, 0, 0], speed: 100}}\n",
            start=[-60.0, 0.0, 440.0, 0.0, 0.0, 0.0],
        )
        samples = sample_trajectory(ROBOT, traj)
        assert np.sign(samples.poses[1:-1, 1]).tolist() == [sign] * (samples.times.size - 2)
        assert np.abs(samples.poses[:, 1]).max() == pytest.approx(0.060, abs=1e-6)  # the apex, between samples


@pytest.mark.parametrize(
    ("segment", "line", "fragment"),
    [
        (
            "- circular: {via: [0, 35, 440, 0, 0, 0], to: [60, 60, 440, 0, 0, 0], speed: 100}",
            6,
            "segments[0].circular.via: the start, via and to positions lie on one line",
        ),
        (
            "- circular: {via: [-60, 10, 440, 0, 0, 0], to: [60, 0, 440, 0, 0, 0], speed: 100}",
            6,
            "segments[0].circular.via: the start (where the previous segment ends) and via are the same position",
        ),
        (
            "- circular: {via: [0, 50, 440, 0, 0, 0],\n    to: [-60, 10, 440, 0, 0, 0], speed: 100}",
            7,
            "two circular moves for a full circle",
        ),
        (
            "- circular: {via: [0, 50, 440, 0, 0, 0],\n    to: [0, 50, 440, 0, 0, 0], speed: 100}",
            7,
            "via and to are the same position",
        ),
        ("- circular: {via: [0, 50, 440, 0, 0, 0], to: [60, 0, 440, 0, 0, 0]}", 6, "segments[0].circular: no timing"),
        ("- circular: {to: [60, 0, 440, 0, 0, 0], speed: 100}", 6, "segments[0].circular: missing key 'via'"),
        ("- circular: {via: [0, 50, 440, 0, 0, 0], too: [60, 0, 440, 0, 0, 0], speed: 100}", 6, "did you mean 'to'"),
        (
            "- circular: {via: [0, 50, 440, 0, 0, 0], to: [60, 0, 440, 5, 0, 0], angular_speed: 10}",
            6,
            "the move does not rotate",
        ),
    ],
)
def test_bad_circular_steps_are_located(segment: str, line: int, fragment: str) -> None:
    with pytest.raises(InputError) as info:
        _traj(segment + "\n", start=[-60.0, 10.0, 440.0, 5.0, 0.0, 0.0])
    assert info.value.line == line and fragment in str(info.value), str(info.value)


def test_circular_round_trip_slowdown_and_reshape_message() -> None:
    from hexa_check.proposals.reshape import find_reshape
    from hexa_check.proposals.slowdown import scaled_step

    traj = _traj(f"- circular: {{via: {VIA}, to: {TO}, speed: 120, name: arc}}\n")
    again = parse_trajectory(load_yaml_text(dump_trajectory_yaml(traj), "again.yaml", "trajectory file"), "again.yaml")
    old, new = traj.steps[0], again.steps[0]
    assert new.kind == "circular" and new.name == "arc" and new.speed_mps == pytest.approx(old.speed_mps)
    assert np.abs(np.asarray(new.via) - np.asarray(old.via)).max() < 1e-12
    slow = scaled_step(old, 0.5)
    assert slow.speed_mps == pytest.approx(0.060)
    fast = sample_trajectory(ROBOT, traj).duration_s
    assert sample_trajectory(ROBOT, replace(traj, steps=(slow,))).duration_s > 1.8 * fast
    reshape = find_reshape(ROBOT, sample_trajectory(ROBOT, traj), 0)
    assert reshape.step is None and "not circular" in reshape.summary
    assert validate_trajectory(ROBOT, traj).status == "safe"


def test_schema_has_the_circular_kind() -> None:
    defs = json_schema()["$defs"]
    assert set(defs["circular"]["properties"]) == set(spec.CIRCULAR_KEYS)
    assert defs["circular"]["required"] == ["via", "to"]


def test_shipped_circle_example_is_safe_and_on_its_arcs() -> None:
    from pathlib import Path

    from hexa_check.trajectory.loader import load_trajectory

    traj = load_trajectory(Path(__file__).parents[1] / "trajectories" / "circle_safe.yaml")
    assert [s.kind for s in traj.steps] == ["circular", "dwell", "circular", "linear"]
    samples = sample_trajectory(ROBOT, traj)
    on_first = samples.step_of_sample == 0
    assert np.abs(np.linalg.norm(samples.poses[on_first, :2], axis=1) - 0.060).max() <= 1e-9
    assert validate_trajectory(ROBOT, traj).status == "safe"
