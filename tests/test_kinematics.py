"""Leg inverse kinematics, Newton direct kinematics and the Jacobians against independent checks.

References: IK -> DK round trips, the rigid lengths of arm and rod, bisection onto the
workspace boundary, central differences of the closed-form IK for every rate, and the
literal wrenches of ``hexa_check.index.literal`` for J_x.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexa_check.index.literal import literal_wrenches
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_NOT_CONVERGED, DK_NOT_FINITE, DK_OK, direct_kinematics
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.jacobians import direct_jacobian, inverse_jacobian_diagonal, joint_rates
from hexa_check.kinematics.rotation import matrix_to_rpy, rpy_to_matrix
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot

SEED = 20240612
N_SAMPLES = 400
MIN_POSES = 300
GUESS_OFFSET = 1e-3  # [m] and [rad] on every pose component
POSE_ATOL = 1e-9  # [m] and [rad]
# A single DK solve has no history: next to a direct singularity two assembly modes lie closer
# than GUESS_OFFSET and Newton may land on the other one (a valid solution, another mode).
# The pose round trip is asked only where I is clear of that (the supervisor stops at 0.029).
ROUND_TRIP_MIN_INDEX = 0.01  # [m]
LENGTH_ATOL = 1e-12  # [m]
FD_STEP = 1e-6
FD_RTOL = 1e-7
TILTED_POSE = np.array([0.03, -0.02, 0.42, 0.15, -0.2, 0.3])


@pytest.fixture(scope="module")
def robot(hexa: Robot) -> Robot:
    return hexa


@pytest.fixture(scope="module")
def poses(robot: Robot, sample_poses) -> np.ndarray:
    raw = sample_poses(SEED, N_SAMPLES)
    return raw[solve_legs(robot, raw).status == kernels.STATUS_OK]


@pytest.fixture(scope="module")
def legs(robot: Robot, poses: np.ndarray):
    return solve_legs(robot, poses)


@pytest.fixture(scope="module")
def trajectory() -> np.ndarray:
    """A smooth 2000-sample programme (4 s at 500 Hz) around z = 0.43 m, shape (2000, 6)."""
    t = np.linspace(0.0, 4.0, 2000)
    w = 2.0 * math.pi
    return np.column_stack(
        [
            0.06 * np.sin(w * 0.5 * t),
            0.05 * np.sin(w * 0.7 * t + 0.3),
            0.43 + 0.08 * np.sin(w * 0.3 * t),
            0.2 * np.sin(w * 0.4 * t),
            0.15 * np.sin(w * 0.6 * t + 1.0),
            0.3 * np.sin(w * 0.25 * t),
        ]
    )


# --- IK -> DK round trips ---------------------------------------------------------------------


def test_enough_random_reachable_poses(poses: np.ndarray) -> None:
    assert poses.shape[0] >= MIN_POSES


def test_direct_kinematics_inverts_inverse_kinematics(robot: Robot, poses: np.ndarray, legs) -> None:
    index, _ = index_with_status(robot, poses)
    clear = index >= ROUND_TRIP_MIN_INDEX
    assert np.count_nonzero(clear) >= MIN_POSES
    errors = []
    for pose, q in zip(poses[clear], legs.joints[clear], strict=True):
        sol = direct_kinematics(robot, q, guess=pose + GUESS_OFFSET)
        assert sol.status[0] == DK_OK
        errors.append(np.abs(sol.poses[0] - pose).max())
    assert max(errors) <= POSE_ATOL, f"max IK->DK pose error {max(errors):.3g}"


def test_direct_kinematics_solution_closes_the_legs_everywhere(robot: Robot, poses: np.ndarray, legs) -> None:
    """Even next to a singularity, a DK_OK pose reproduces the joint angles it was asked for."""
    for pose, q in zip(poses, legs.joints, strict=True):
        sol = direct_kinematics(robot, q, guess=pose + GUESS_OFFSET)
        assert sol.status[0] == DK_OK
        assert sol.residual_m[0] <= 1e-12
        back = solve_legs(robot, sol.poses)
        assert back.status[0] == kernels.STATUS_OK
        np.testing.assert_allclose(back.joints[0], q, rtol=0, atol=POSE_ATOL)


def test_direct_kinematics_along_a_smooth_trajectory(robot: Robot, trajectory: np.ndarray) -> None:
    legs = solve_legs(robot, trajectory)
    assert np.all(legs.status == kernels.STATUS_OK) and np.all(legs.within_limits)
    index, _ = index_with_status(robot, trajectory)
    assert index.min() > robot.stop_threshold_m, "the programme must stay clear of singularities"
    sol = direct_kinematics(robot, legs.joints, guess=trajectory[0] + GUESS_OFFSET)
    assert sol.poses.shape == (2000, 6)
    np.testing.assert_array_equal(sol.status, DK_OK)
    assert np.abs(sol.poses - trajectory).max() <= POSE_ATOL


def test_direct_kinematics_restarts_after_a_bad_sample(robot: Robot, trajectory: np.ndarray) -> None:
    q = solve_legs(robot, trajectory).joints.copy()
    q[1000] = np.nan
    sol = direct_kinematics(robot, q, guess=trajectory[0] + GUESS_OFFSET)
    assert sol.status[1000] == DK_NOT_FINITE
    assert np.isnan(sol.poses[1000]).all()
    ok = np.arange(2000) != 1000
    np.testing.assert_array_equal(sol.status[ok], DK_OK)
    assert np.abs(sol.poses[ok] - trajectory[ok]).max() <= POSE_ATOL


# --- DK failure reporting ---------------------------------------------------------------------


def test_direct_kinematics_far_joints_give_no_pose(robot: Robot) -> None:
    """All q = 3.0 rad (172 deg, arms folded back under the base): no pose on the robot's elbow branch.

    Newton does find a pose closing the six leg lengths, but in the other working mode (the
    robot's branch reaches it with q = 0.67 rad): returning it as DK_OK would be a silent lie.
    """
    q = np.full(6, 3.0)
    sol = direct_kinematics(robot, q)
    if sol.status[0] == DK_OK:
        back = solve_legs(robot, sol.poses)
        pytest.fail(
            f"DK_OK for q = 3.0 rad x 6 with pose {np.round(sol.poses[0], 4).tolist()}, "
            f"whose IK on elbow branch {robot.geometry.elbow_branch:+.0f} is q = {np.round(back.joints[0], 4).tolist()}"
        )
    assert np.isnan(sol.poses[0]).all()


def test_direct_kinematics_never_returns_a_pose_of_another_working_mode(robot: Robot, legs) -> None:
    """Joint vectors solved one by one from home: a DK_OK pose must give back the same joints by IK.

    Half are IK joints of reachable poses (they must converge), half uniform in (-pi, pi].
    """
    rng = np.random.default_rng(SEED + 3)
    reachable = legs.joints[:100]
    joints = np.concatenate([reachable, rng.uniform(-math.pi, math.pi, (100, 6))])
    inconsistent, converged = [], 0
    for n, q in enumerate(joints):
        sol = direct_kinematics(robot, q)
        if sol.status[0] != DK_OK:
            assert np.isnan(sol.poses[0]).all()
            continue
        converged += 1
        back = solve_legs(robot, sol.poses)
        if back.status[0] != kernels.STATUS_OK or np.abs(back.joints[0] - q).max() > POSE_ATOL:
            inconsistent.append(n)
    assert converged >= 90, "the IK joints of reachable poses must mostly converge from home"
    assert not inconsistent, f"{len(inconsistent)} of {converged} DK_OK poses are on another elbow branch"


def test_direct_kinematics_not_converged_is_reported(robot: Robot) -> None:
    q = solve_legs(robot, TILTED_POSE).joints
    sol = direct_kinematics(robot, q, guess=[0.1, 0.1, 0.2, 0.5, 0.5, 0.5], max_iter=1)
    assert sol.status[0] == DK_NOT_CONVERGED
    assert np.isnan(sol.poses[0]).all()
    assert sol.residual_m[0] > 1e-3


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_direct_kinematics_not_finite_joints(robot: Robot, bad: float) -> None:
    q = solve_legs(robot, TILTED_POSE).joints[0].copy()
    q[2] = bad
    sol = direct_kinematics(robot, q)
    assert sol.status[0] == DK_NOT_FINITE
    assert np.isnan(sol.poses[0]).all()


# --- elbows and rods --------------------------------------------------------------------------


def test_arm_and_rod_lengths_are_rigid(robot: Robot, legs) -> None:
    g = robot.geometry
    arm = legs.elbows - g.base_joints
    rod = legs.platform_joints - legs.elbows
    assert legs.elbows.shape == (legs.poses.shape[0], 6, 3)
    assert np.abs(np.linalg.norm(arm, axis=-1) - g.arm_lengths).max() <= LENGTH_ATOL
    assert np.abs(np.linalg.norm(rod, axis=-1) - g.rod_lengths).max() <= LENGTH_ATOL
    assert np.abs(np.sum(arm * g.drive_axes, axis=-1)).max() <= LENGTH_ATOL, "the arm turns about u"
    np.testing.assert_allclose(legs.rods, rod / g.rod_lengths[:, None], rtol=0, atol=1e-12)


def test_platform_joints_follow_the_pose(robot: Robot, poses: np.ndarray, legs) -> None:
    R = rpy_to_matrix(poses[:, 3:])
    expected = poses[:, None, :3] + np.einsum("nij,kj->nki", R, robot.geometry.platform_joints)
    assert np.abs(legs.platform_joints - expected).max() <= 1e-13


def test_joint_angles_reproduce_elbows(robot: Robot, legs) -> None:
    g = robot.geometry
    q = legs.joints[..., None]
    elbows = g.base_joints + g.arm_lengths[:, None] * (np.cos(q) * g.arm_zero + np.sin(q) * g.arm_normal)
    assert np.abs(elbows - legs.elbows).max() <= 1e-13
    assert np.all(np.abs(legs.joints) <= math.pi)


# --- reachability edge ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def boundary(robot: Robot) -> tuple[np.ndarray, float]:
    """(pose, z*) with z* the largest z [m] before the generic tilted pose becomes unreachable along +z."""
    pose = np.array([0.01, -0.02, 0.0, 0.05, -0.03, 0.1])
    lo, hi = 0.4, 0.9
    for z in (lo, hi):
        pose[2] = z
        assert (solve_legs(robot, pose).status[0] == kernels.STATUS_UNREACHABLE) == (z == hi)
    while hi - lo > 1e-13:
        mid = 0.5 * (lo + hi)
        pose[2] = mid
        if solve_legs(robot, pose).status[0] == kernels.STATUS_UNREACHABLE:
            hi = mid
        else:
            lo = mid
    pose[2] = lo
    return pose, lo


def test_boundary_status_just_inside_and_outside(robot: Robot, boundary) -> None:
    pose, z_star = boundary
    assert 0.6 < z_star < 0.75
    inside, outside = pose.copy(), pose.copy()
    inside[2], outside[2] = z_star - 1e-7, z_star + 1e-7
    _, status = index_with_status(robot, np.array([inside, outside]))
    assert status[0] in (kernels.STATUS_OK, kernels.STATUS_LEG_SINGULAR)
    assert status[1] == kernels.STATUS_UNREACHABLE
    legs = solve_legs(robot, np.array([inside, outside]))
    assert legs.status[0] in (kernels.STATUS_OK, kernels.STATUS_LEG_SINGULAR)
    assert legs.status[1] == kernels.STATUS_UNREACHABLE
    assert np.isnan(legs.joints[1]).all()


def test_boundary_is_a_leg_singularity(robot: Robot, boundary) -> None:
    pose, _ = boundary
    legs = solve_legs(robot, pose)
    assert legs.status[0] == kernels.STATUS_LEG_SINGULAR
    assert not legs.reachable[0]
    assert not legs.within_limits[0]
    _, status = index_with_status(robot, pose)
    assert status[0] == kernels.STATUS_LEG_SINGULAR
    # the stretched leg: its rod is perpendicular to the elbow's path, J_q,ii = 0
    assert np.abs(inverse_jacobian_diagonal(robot, legs)[0]).min() <= 1e-5


# --- joint limits -----------------------------------------------------------------------------


def test_active_joint_outside_its_range(robot: Robot) -> None:
    pose = np.array([0.35, 0.0, 0.4, 0.0, 0.0, 0.0])
    legs = solve_legs(robot, pose)
    assert legs.reachable[0] and not legs.within_limits[0]
    high = robot.joint_limits[:, 1]
    over = legs.joints[0] > high
    assert over.any() and not over.all()
    np.testing.assert_allclose(legs.joint_margin[0][over], (high - legs.joints[0])[over], rtol=0, atol=1e-15)
    assert np.all(legs.joint_margin[0][over] < 0.0)
    assert np.all(legs.joint_margin[0][~over] > 0.0)


def test_home_is_inside_every_limit(robot: Robot) -> None:
    legs = solve_legs(robot, robot.home_pose)
    assert legs.within_limits[0]
    np.testing.assert_allclose(legs.universal_angle[0], 0.0, atol=1e-7)
    np.testing.assert_allclose(legs.spherical_angle[0], 0.0, atol=1e-7)


@pytest.fixture(scope="module")
def narrow_cone_robot(hexa_text: str, tmp_path_factory, write_robot) -> Robot:
    import yaml

    doc = yaml.safe_load(hexa_text)
    doc["limits"]["universal_cone"] = 5
    doc["limits"]["spherical_cone"] = 5
    return load_robot(write_robot(tmp_path_factory.mktemp("cones"), doc, "narrow_cones.yaml"))


def test_passive_cone_limits(narrow_cone_robot: Robot) -> None:
    tilted = np.array([0.0, 0.0, 0.4, 0.2, 0.0, 0.0])
    legs = solve_legs(narrow_cone_robot, np.array([narrow_cone_robot.home_pose, tilted]))
    assert narrow_cone_robot.spherical_cone_half_angle == pytest.approx(math.radians(5), abs=1e-15)
    assert list(legs.within_limits) == [True, False]
    assert legs.reachable[1]
    assert np.all(legs.joint_margin[1] > 0.0), "only the passive joints are out"
    assert legs.spherical_angle[1].max() > math.radians(5)
    # independent value of one spherical angle: rod in the platform frame vs its home direction
    R = rpy_to_matrix(tilted[3:])
    home_rod = solve_legs(narrow_cone_robot, narrow_cone_robot.home_pose).rods[0]
    k = int(np.argmax(legs.spherical_angle[1]))
    expected = math.acos(np.clip((R.T @ legs.rods[1, k]) @ home_rod[k], -1.0, 1.0))
    assert legs.spherical_angle[1, k] == pytest.approx(expected, abs=1e-12)


# --- Jacobians --------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def jacobian_poses(robot: Robot) -> np.ndarray:
    rng = np.random.default_rng(SEED + 4)
    raw = TILTED_POSE + rng.normal(scale=0.05, size=(300, 6))
    legs = solve_legs(robot, raw)
    chosen = raw[legs.within_limits]
    assert chosen.shape[0] >= 100
    return chosen


def test_joint_rates_equal_central_differences(robot: Robot, jacobian_poses: np.ndarray) -> None:
    rng = np.random.default_rng(SEED + 5)
    rates = rng.normal(size=jacobian_poses.shape)
    legs = solve_legs(robot, jacobian_poses)
    analytic = joint_rates(robot, legs, rates)
    plus = solve_legs(robot, jacobian_poses + FD_STEP * rates).joints
    minus = solve_legs(robot, jacobian_poses - FD_STEP * rates).joints
    numeric = (plus - minus) / (2.0 * FD_STEP)
    rel = np.linalg.norm(analytic - numeric, axis=1) / np.linalg.norm(numeric, axis=1)
    assert analytic.shape == jacobian_poses.shape
    assert rel.max() <= FD_RTOL, f"max relative joint-rate error {rel.max():.3g}"


def test_direct_jacobian_rows_are_the_literal_wrenches(robot: Robot, jacobian_poses: np.ndarray) -> None:
    J = direct_jacobian(solve_legs(robot, jacobian_poses))
    literal = np.array([literal_wrenches(robot, p) for p in jacobian_poses])
    assert J.shape == (jacobian_poses.shape[0], 6, 6)
    assert np.abs(J - literal).max() <= 1e-12


def _rotation_about(axis_angle: np.ndarray) -> np.ndarray:
    """Rodrigues: exp([axis_angle]x), a (3, 3) rotation."""
    angle = float(np.linalg.norm(axis_angle))
    if angle == 0.0:
        return np.eye(3)
    k = axis_angle / angle
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * K @ K


def test_joint_rates_from_a_twist(robot: Robot, jacobian_poses: np.ndarray) -> None:
    """q_dot = J_q^-1 J_x t for a ray-order twist t = [omega; v_O] (v_O: the body point at the origin)."""
    rng = np.random.default_rng(SEED + 6)
    for pose in jacobian_poses[:40]:
        twist = rng.normal(size=6)
        omega, v_origin = twist[:3], twist[3:]
        legs = solve_legs(robot, pose)
        analytic = (direct_jacobian(legs)[0] @ twist) / inverse_jacobian_diagonal(robot, legs)[0]
        R = rpy_to_matrix(pose[3:])
        moved = []
        for eps in (FD_STEP, -FD_STEP):
            position = pose[:3] + eps * (v_origin + np.cross(omega, pose[:3]))
            rpy = matrix_to_rpy(_rotation_about(eps * omega) @ R)
            moved.append(np.concatenate([position, rpy]))
        q_plus, q_minus = solve_legs(robot, np.array(moved)).joints
        numeric = (q_plus - q_minus) / (2.0 * FD_STEP)
        rel = np.linalg.norm(analytic - numeric) / np.linalg.norm(numeric)
        assert rel <= FD_RTOL, f"relative error {rel:.3g} at pose {pose}"


@pytest.mark.parametrize("name", ["hexa", "hexapod", "linear_hexa"])
def test_joint_margin_is_the_kernels_bit_for_bit_and_holds_no_array(name: str) -> None:
    """LegLimits.joint_margin, computed from q and the limits on each call, equals the margin the
    limits kernel writes, bit for bit (NaN where it writes NaN); the per-row limits it reads are
    broadcast views of the robot's (no (N, 6) array kept per sample)."""
    from hexa_check.kinematics.architecture import kinematics_of
    from hexa_check.kinematics.inverse import leg_limits, limits_kernel_args

    robot = load_robot(name)
    rng = np.random.default_rng(7)
    poses = np.asarray(robot.home_pose) + rng.normal(size=(20_000, 6)) * [0.1, 0.1, 0.1, 0.4, 0.4, 0.6]
    poses[:3] = np.nan
    poses[3:6, 4] = np.inf
    n = poses.shape[0]
    q, margin, u_cos, s_cos = (np.empty((n, 6)) for _ in range(4))
    status, within = np.empty(n, dtype=np.int8), np.empty(n, dtype=np.bool_)
    kinematics_of(robot).limits(poses, *limits_kernel_args(robot), q, status, margin, u_cos, s_cos, within)
    limits = leg_limits(robot, poses)
    computed = limits.joint_margin
    assert np.array_equal(np.isnan(computed), np.isnan(margin))
    assert np.isnan(margin).any(axis=1).sum() >= 6 and (~np.isnan(margin)).any()
    finite = ~np.isnan(margin)
    assert np.array_equal(computed[finite].view(np.int64), margin[finite].view(np.int64))
    assert limits.joint_lower.strides[0] == 0 and limits.joint_upper.strides[0] == 0  # one row, broadcast
    rows = np.array([10, 7, 10])
    assert np.array_equal(limits.take(rows).joint_margin, computed[rows], equal_nan=True)
