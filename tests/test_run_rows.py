"""hexa_check.kinematics.threads.run_rows with sequences: ``whole_sequences`` moves the threads'
chunk edges to rows that begin a sequence, so warm-started sequences (direct kinematics along a
stop, a midpoint after its window's start) are never cut and the results do not depend on the
thread count."""

from __future__ import annotations

import numpy as np
import pytest

from hexa_check.kinematics.direct import direct_sequences
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.threads import run_rows
from hexa_check.robot.loader import load_robot


def _first_rows(restart_in, out):  # type: ignore[no-untyped-def]
    """A 'kernel' that records which rows begin its chunk."""
    out[:] = 0
    out[0] = 1


def test_chunk_edges_move_to_sequence_starts(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HEXA_CHECK_THREADS", "2")
    n = 1000
    restart = np.zeros(n, dtype=np.bool_)
    restart[::7] = True  # sequences of seven rows
    first = np.zeros(n, dtype=np.int64)
    run_rows(_first_rows, (restart,), (), (first,), restart=restart, min_rows=10, whole_sequences=True)
    edges = np.flatnonzero(first)
    assert edges.size == 2 and (edges % 7 == 0).all()  # the second chunk begins a sequence
    cut = np.zeros(n, dtype=np.bool_)
    cut[::7] = True
    run_rows(_first_rows, (cut,), (), (first,), restart=cut, min_rows=10)  # (without: cut at n / 2)
    assert np.flatnonzero(first)[1] == n // 2 and cut[n // 2]


def test_direct_kinematics_of_many_sequences_is_the_same_on_one_and_two_threads(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    robot = load_robot("hexa")
    rng = np.random.default_rng(3)
    base = robot.home_pose + np.array([0.01, -0.02, 0.0, 0.05, 0.0, -0.03])
    steps = rng.normal(scale=[1e-3, 1e-3, 1e-3, 5e-3, 5e-3, 5e-3], size=(6001, 6))
    poses = base + np.cumsum(steps, axis=0) * 0.2
    joints = solve_legs(robot, poses).joints
    restart = np.zeros(poses.shape[0], dtype=np.bool_)
    restart[::7] = True  # short sequences (a stop's boundaries), the half-way row inside one
    guesses = np.repeat(poses[::7], 7, axis=0)[: poses.shape[0]]
    runs = []
    for threads in ("1", "2"):
        monkeypatch.setenv("HEXA_CHECK_THREADS", threads)
        runs.append(direct_sequences(robot, joints, guesses, restart, min_rows=100, whole_sequences=True))
    np.testing.assert_array_equal(runs[0].poses, runs[1].poses)
    np.testing.assert_array_equal(runs[0].status, runs[1].status)
    np.testing.assert_allclose(runs[0].poses, poses, atol=1e-9, rtol=0)
    assert not restart[poses.shape[0] // 2]  # the plain split would cut a sequence there
