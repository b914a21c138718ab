"""The compiled timing loops against plain numpy forms of the same maths."""

from __future__ import annotations

import numpy as np
import pytest

from hexa_check.kinematics.rotation import exp_so3, matrix_to_rpy, rpy_to_matrix
from hexa_check.timing.constant_jerk import evaluate
from hexa_check.timing.path import LinearPath


def _numpy_constant_jerk(times, p, v, a, durations, jerks):  # type: ignore[no-untyped-def]
    """Integrate phase by phase with numpy (searchsorted), the form the kernel replaced."""
    starts = np.concatenate([[0.0], np.cumsum(durations)])
    state = [(p, v, a)]
    for t, j in zip(durations, jerks, strict=True):
        p, v, a = p + v * t + a * t * t / 2 + j * t**3 / 6, v + a * t + j * t * t / 2, a + j * t
        state.append((p, v, a))
    state_arr = np.array(state)
    phase = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(durations))
    tau = times - starts[phase]
    jerk = np.append(jerks, 0.0)[phase]
    sa = np.where(phase == len(durations), 0.0, state_arr[phase, 2])
    sp, sv = state_arr[phase, 0], state_arr[phase, 1]
    return sp + sv * tau + sa * tau**2 / 2 + jerk * tau**3 / 6, sv + sa * tau + jerk * tau**2 / 2, sa + jerk * tau


@pytest.mark.parametrize("seed", range(5))
def test_constant_jerk_kernel_equals_numpy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    durations = rng.uniform(0.0, 0.2, 7)
    durations[rng.integers(0, 7)] = 0.0  # an empty phase
    jerks = rng.uniform(-50, 50, 7)
    times = np.sort(rng.uniform(-0.1, durations.sum() + 0.3, 500))
    times[:3] = [0.0, durations[0], durations.sum()]  # on phase edges
    got = evaluate(times, 0.1, -0.5, 2.0, durations, jerks)
    ref = _numpy_constant_jerk(times, 0.1, -0.5, 2.0, durations, jerks)
    for g, r in zip(got, ref, strict=True):
        np.testing.assert_allclose(g, r, rtol=0, atol=1e-12)
    assert evaluate(np.float64(0.05), 0.0, 1.0, 0.0, durations, jerks)[0].shape == ()


@pytest.mark.parametrize("seed", range(5))
def test_linear_poses_kernel_equals_numpy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    start = np.concatenate([rng.uniform(-0.1, 0.1, 3), rng.uniform(-3.0, 3.0, 3)])
    end = np.concatenate([rng.uniform(-0.1, 0.1, 3), rng.uniform(-3.0, 3.0, 3)])
    path = LinearPath(start, end)
    s = np.concatenate([rng.uniform(-0.01, 1.01, 300), [0.0, 1.0]])
    got = path.poses(s)
    position = start[:3] + s[:, None] * (end[:3] - start[:3])
    R = rpy_to_matrix(start[3:]) @ exp_so3(s[:, None] * path.rotvec)
    rpy = start[3:] + (matrix_to_rpy(R) - start[3:] + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(got[:, :3], position, rtol=0, atol=1e-15)
    np.testing.assert_allclose(got[:, 3:], rpy, rtol=0, atol=1e-12)
    # the ends are the programmed poses (the same rotations; a pitch beyond 90 deg reads back
    # as another roll-pitch-yaw triple)
    np.testing.assert_allclose(rpy_to_matrix(got[-1, 3:]), rpy_to_matrix(end[3:]), atol=1e-12)
    np.testing.assert_allclose(rpy_to_matrix(got[-2, 3:]), rpy_to_matrix(start[3:]), atol=1e-12)
    np.testing.assert_allclose(got[-2, :3], start[:3], atol=1e-15)


def test_pure_translation_keeps_the_orientation() -> None:
    start = np.array([0.0, 0.0, 0.4, 0.1, -0.2, 0.3])
    path = LinearPath(start, np.array([0.05, 0.0, 0.42, 0.1, -0.2, 0.3]))
    got = path.poses(np.linspace(0, 1, 11))
    assert np.array_equal(got[:, 3:], np.broadcast_to(start[3:], (11, 3)))


def test_gimbal_lock_gives_yaw_zero() -> None:
    start = np.array([0.0, 0.0, 0.4, 0.0, 0.0, 0.0])
    path = LinearPath(start, np.array([0.0, 0.0, 0.4, 0.0, np.pi / 2, 0.0]))
    got = path.poses(np.array([1.0]))[0]
    assert got[4] == pytest.approx(np.pi / 2, abs=1e-7) and got[5] == 0.0
