"""index/measure.py: the index against the literal 6x6 form (paper eq. 16), statuses fail closed.

Focused for mutation testing (``make mutation``, docs/mutation.md); moved from test_mutation_targets.py.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_findings import PROGRAMME  # the three-segment programme of the findings tests

from hexa_check.index.literal import literal_lambdas
from hexa_check.index.measure import STATUS_TEXT, index_detail, index_with_status, singularity_index
from hexa_check.kinematics import kernels
from hexa_check.robot.model import Robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

THRESHOLD_M = 0.029


POSES = np.array(
    [
        [0.0, 0.0, 0.4, 0.0, 0.0, 0.0],
        [0.01, -0.02, 0.42, -0.1, 0.05, 0.2],
        [0.05, 0.03, 0.35, 0.2, -0.15, -0.3],
        [0.0, 0.0, 0.4, 0.0, 0.5, 0.0],  # I ~ 0.018 m, below the threshold
    ]
)


def test_measure_index_equals_the_literal_form(hexa: Robot) -> None:
    index, status = index_with_status(hexa, POSES)
    detail = index_detail(hexa, POSES)
    assert status.tolist() == [kernels.STATUS_OK] * 4
    literal = np.array([literal_lambdas(hexa, p) for p in POSES])
    np.testing.assert_allclose(detail.lambdas, literal, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(index, np.sqrt(literal[:, 0]), rtol=1e-9, atol=0)
    np.testing.assert_array_equal(detail.index, index)
    np.testing.assert_array_equal(singularity_index(hexa, POSES), index)
    assert detail.evaluable.tolist() == [True] * 4
    assert index[0] == pytest.approx(0.05915065, abs=1e-8)
    assert index[3] < THRESHOLD_M


def test_measure_one_pose_gives_arrays_of_one(hexa: Robot) -> None:
    index, status = index_with_status(hexa, POSES[0])
    assert index.shape == (1,) and status.shape == (1,)
    assert status.dtype == np.int8
    detail = index_detail(hexa, POSES[0])
    assert detail.lambdas.shape == (1, 3)
    assert detail.least_constrained_twist.shape == (1, 6)
    assert detail.gradient.shape == (1, 6)


def test_measure_least_constrained_twist_and_gradient(hexa: Robot) -> None:
    """At poses with a simple lambda_min (not the symmetric home pose, where it is double)."""
    poses = POSES[1:3]
    detail = index_detail(hexa, poses)
    omega = detail.least_constrained_twist[:, :3]
    np.testing.assert_allclose(np.linalg.norm(omega, axis=1), 1.0, rtol=0, atol=1e-12)
    step = 1e-6
    for k in range(6):
        shift = np.zeros(6)
        shift[k] = step
        central = (singularity_index(hexa, poses + shift) - singularity_index(hexa, poses - shift)) / (2 * step)
        np.testing.assert_allclose(detail.gradient[:, k], central, rtol=0, atol=1e-6)
    no_gradient = index_detail(hexa, poses, gradient=False)
    assert np.isnan(no_gradient.gradient).all()
    np.testing.assert_array_equal(no_gradient.index, detail.index)


def test_measure_statuses_fail_closed(hexa: Robot) -> None:
    poses = np.array(
        [[0.0, 0.0, 0.9, 0, 0, 0], [np.nan, 0, 0.4, 0, 0, 0], [0, 0, np.inf, 0, 0, 0], [0, 0, 0.4, 0, 0, 0]]
    )
    index, status = index_with_status(hexa, poses)
    assert status.tolist() == [kernels.STATUS_UNREACHABLE, kernels.STATUS_NOT_FINITE, kernels.STATUS_NOT_FINITE, 0]
    assert np.isnan(index[:3]).all() and np.isfinite(index[3])
    detail = index_detail(hexa, poses)
    assert detail.evaluable.tolist() == [False, False, False, True]
    np.testing.assert_array_equal(detail.status, status)
    assert np.isnan(detail.gradient[:3]).all()
    assert STATUS_TEXT == {
        kernels.STATUS_OK: "ok",
        kernels.STATUS_UNREACHABLE: "unreachable",
        kernels.STATUS_LEG_SINGULAR: "leg (inverse) singularity",
        kernels.STATUS_TRANSLATIONAL: "translational singularity (all rods parallel to a plane)",
        kernels.STATUS_NOT_FINITE: "pose is not finite",
    }  # what inspect prints per pose
    assert sorted(STATUS_TEXT) == [0, 1, 2, 3, 4]


def test_measure_many_poses_across_thread_chunks(hexa: Robot, sample_poses) -> None:  # type: ignore[no-untyped-def]
    poses = sample_poses(11, 5000)
    index, status = index_with_status(hexa, poses)
    single = np.array([index_with_status(hexa, p)[0][0] for p in poses[::500]])
    np.testing.assert_array_equal(index[::500], single)
    assert index.shape == (5000,) and status.shape == (5000,)


def test_measure_detail_on_a_programme_path(tmp_path: Path, hexa: Robot) -> None:
    """The sampled index of a programme equals the index at its poses (one shared kernel)."""
    path = tmp_path / "prog.yaml"
    path.write_text(PROGRAMME)
    samples = sample_trajectory(hexa, load_trajectory(path))
    np.testing.assert_array_equal(samples.index, index_detail(hexa, samples.poses, gradient=False).index)
