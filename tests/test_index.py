"""The power-inspired index against independent references (docs/domain.md, "The power-inspired measure").

References: the literal 6x6 form eig(M^-1 D) of paper eq. 16 (``hexa_check.index.literal``),
an exact-rational Gramian for ill-conditioned poses, central differences for the gradient,
the robot's 3-fold symmetry, frame and unit invariance, and constructed singular robots.
"""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import hexa_check
from hexa_check.cli.main import run
from hexa_check.index.literal import D, literal_lambdas, literal_wrenches
from hexa_check.index.measure import index_detail, index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.rotation import matrix_to_rpy, rpy_to_matrix
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot

SEED = 20240611
N_SAMPLES = 1300
MIN_POSES = 1000
LAMBDA_ATOL = 1e-10  # [m^2], Schur form vs literal eig(M^-1 D)
INDEX_ATOL = 1e-10  # [m]
# eig(inv(M) @ D) is not backward stable: at cond(M) ~ 1e12 (I ~ 2e-6 m) it is off by ~2e-9 m^2
# while the Schur form stays at 1e-17 (see test_schur_form_is_accurate_where_literal_form_is_not).
# The literal form is therefore a 1e-10 reference only where M is reasonably conditioned.
LITERAL_COND_MAX = 1e10  # literal error seen: 4e-12 m^2 at cond 7e9, 2e-9 m^2 at cond 1e12
TWIST_ATOL = 1e-9
FD_STEP = 1e-6  # [m] and [rad]
FD_RTOL = 1e-5
MIN_GRADIENT_POSES = 200
REPEATED_RATIO = 0.9  # lambda_1 / lambda_2 above this: near a repeated root, dI/dp not smooth
MIN_INDEX_FOR_FD = 1e-3  # [m]: near I = 0, I ~ |distance| bends too sharply for h = 1e-6
INVARIANCE_ATOL = 1e-12  # [m], on I where I >= INVARIANCE_MIN_INDEX
INVARIANCE_MIN_INDEX = 1e-3  # [m]: below, dI = dlambda / (2 I) magnifies 1e-16 m^2 roundings
LAMBDA_INVARIANCE_ATOL = 1e-14  # [m^2], on all three lambda at every pose
TILTED_POSE = np.array([0.03, -0.02, 0.42, 0.15, -0.2, 0.3])


# --- module fixtures ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def robot(hexa: Robot) -> Robot:
    return hexa


@pytest.fixture(scope="module")
def poses(robot: Robot, sample_poses) -> np.ndarray:
    """Random poses of the brief's box with STATUS_OK (fixed seed)."""
    raw = sample_poses(SEED, N_SAMPLES)
    _, status = index_with_status(robot, raw)
    return raw[status == kernels.STATUS_OK]


@pytest.fixture(scope="module")
def detail(robot: Robot, poses: np.ndarray):
    return index_detail(robot, poses)


@pytest.fixture(scope="module")
def literal(robot: Robot, poses: np.ndarray) -> dict[str, np.ndarray]:
    """Literal lambdas, the Gramians M and cond(M), one pose at a time."""
    lambdas, gramians = [], []
    for pose in poses:
        wrenches = literal_wrenches(robot, pose)
        assert wrenches is not None
        gramians.append(wrenches.T @ wrenches)
        lambdas.append(literal_lambdas(robot, pose))
    gramians_a = np.array(gramians)
    return {"lambdas": np.array(lambdas), "M": gramians_a, "cond": np.linalg.cond(gramians_a)}


def _rotz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rotated_about_z(poses: np.ndarray, angle: float) -> np.ndarray:
    """The pose seen by a robot whose base and platform are both turned by ``angle`` about z.

    Leg i maps onto leg j with A_j = Rz A_i and c_j = Rz c_i, so the pose maps to
    p' = Rz p, R' = Rz R Rz^T (at roll = pitch = 0 the yaw is unchanged).
    """
    Rz = _rotz(angle)
    out = np.empty_like(poses)
    out[:, :3] = poses[:, :3] @ Rz.T
    out[:, 3:] = matrix_to_rpy(Rz @ rpy_to_matrix(poses[:, 3:]) @ Rz.T)
    return out


def _assert_same_index(other, detail) -> None:
    large = detail.index >= INVARIANCE_MIN_INDEX
    assert np.count_nonzero(large) >= MIN_POSES
    assert np.abs(other.index - detail.index)[large].max() <= INVARIANCE_ATOL
    assert np.abs(other.lambdas - detail.lambdas).max() <= LAMBDA_INVARIANCE_ATOL


def _exact_schur_lambdas(wrenches: np.ndarray) -> np.ndarray:
    """lambda of det(M - lambda D) = 0 from the double wrenches with an exact rational Gramian.

    M and S = A - B C^-1 B^T are computed exactly in fractions; only the 3x3 eigen-solve of the
    rounded S is floating point (error ~ eps |S|).
    """
    w = [[Fraction(float(x)) for x in row] for row in wrenches]
    M = [[sum(w[i][r] * w[i][c] for i in range(6)) for c in range(6)] for r in range(6)]
    A = [row[:3] for row in M[:3]]
    B = [row[3:] for row in M[:3]]
    C = [row[3:] for row in M[3:]]
    (a, b, c), (d, e, f), (g, h, i) = C
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    adj = [[e * i - f * h, c * h - b * i, b * f - c * e], [f * g - d * i, a * i - c * g, c * d - a * f],
           [d * h - e * g, b * g - a * h, a * e - b * d]]  # fmt: skip
    Ci = [[x / det for x in row] for row in adj]
    BCi = [[sum(B[r][k] * Ci[k][c] for k in range(3)) for c in range(3)] for r in range(3)]
    S = [[A[r][c] - sum(BCi[r][k] * B[c][k] for k in range(3)) for c in range(3)] for r in range(3)]
    return np.linalg.eigvalsh(np.array([[float(x) for x in row] for row in S]))


# --- Schur form vs the literal 6x6 form --------------------------------------------------------


def test_enough_random_reachable_poses(poses: np.ndarray, literal: dict[str, np.ndarray]) -> None:
    assert poses.shape[0] >= MIN_POSES
    assert np.count_nonzero(literal["cond"] <= LITERAL_COND_MAX) >= MIN_POSES


def test_schur_lambdas_equal_literal_lambdas(detail, literal: dict[str, np.ndarray]) -> None:
    well = literal["cond"] <= LITERAL_COND_MAX
    error = np.abs(detail.lambdas[well] - literal["lambdas"][well])
    assert detail.lambdas.shape == (literal["lambdas"].shape[0], 3)
    assert np.all(np.isfinite(error))
    assert error.max() <= LAMBDA_ATOL, f"max |lambda_schur - lambda_literal| = {error.max():.3g} m^2"


def test_singularity_index_equals_literal_index(robot: Robot, poses: np.ndarray, literal) -> None:
    index = hexa_check.singularity_index(robot, poses)
    literal_index = np.sqrt(literal["lambdas"][:, 0])
    assert index.shape == (poses.shape[0],)
    error = np.abs(index - literal_index)
    assert error.max() <= INDEX_ATOL, f"max |I_schur - I_literal| = {error.max():.3g} m"


def test_index_detail_index_is_sqrt_of_its_lambda_min(robot: Robot, poses: np.ndarray, detail) -> None:
    np.testing.assert_array_equal(detail.index, np.sqrt(detail.lambdas[:, 0]))
    # two compiled kernels with fused multiply-adds: equal to rounding, not bit for bit
    np.testing.assert_allclose(detail.index, hexa_check.singularity_index(robot, poses), rtol=0, atol=1e-14)
    assert np.all(np.diff(detail.lambdas, axis=1) >= 0.0), "lambdas must be ascending"


def test_schur_form_is_accurate_where_literal_form_is_not(robot: Robot, sample_poses) -> None:
    """At the most singular of many random poses, the kernel matches an exact Gramian to 1e-14."""
    raw = sample_poses(2, 1500)
    index, status = index_with_status(robot, raw)
    index = np.where(status == kernels.STATUS_OK, index, np.inf)
    pose = raw[np.argmin(index)]
    wrenches = literal_wrenches(robot, pose)
    assert wrenches is not None
    M = wrenches.T @ wrenches
    assert np.linalg.cond(M) > 1e10, "the pose must be ill-conditioned for this test to mean anything"
    exact = _exact_schur_lambdas(wrenches)
    kernel = index_detail(robot, pose).lambdas[0]
    assert np.abs(kernel - exact).max() <= 1e-14
    assert abs(math.sqrt(exact[0]) - index.min()) <= 1e-11


def test_index_equals_literal_where_two_lambdas_coincide(robot: Robot) -> None:
    """On the z axis (any yaw) the 3-fold symmetry makes lambda_1 = lambda_2 exactly.

    These are common poses (the home column). M is well conditioned there (cond ~ 1e3), so
    the literal form is a 1e-16 reference; the kernel must meet the same 1e-10 as elsewhere.
    """
    column = np.zeros((3 * 17, 6))
    column[:, 2] = np.tile(np.linspace(0.28, 0.55, 17), 3)
    column[:, 5] = np.repeat([0.0, 0.3, -0.2], 17)
    d = index_detail(robot, column)
    assert np.all(d.status == kernels.STATUS_OK)
    literal = np.array([literal_lambdas(robot, pose) for pose in column])
    assert np.abs(literal[:, 1] - literal[:, 0]).max() <= 1e-14, "the test needs a double root"
    index_error = np.abs(d.index - np.sqrt(literal[:, 0])).max()
    lambda_error = np.abs(d.lambdas - literal).max()
    assert index_error <= INDEX_ATOL, f"max |I_schur - I_literal| = {index_error:.3g} m at a double root"
    assert lambda_error <= LAMBDA_ATOL, f"max |lambda_schur - lambda_literal| = {lambda_error:.3g} m^2"


# --- least-constrained twist (paper eq. 17) -----------------------------------------------------


def test_least_constrained_twist_attains_lambda_min(detail, literal) -> None:
    twist = detail.least_constrained_twist
    lam = detail.lambdas[:, 0]
    M = literal["M"]
    assert twist.shape == (lam.shape[0], 6)
    np.testing.assert_allclose(np.linalg.norm(twist[:, :3], axis=1), 1.0, rtol=0, atol=1e-12)
    F = np.einsum("ni,nij,nj->n", twist, M, twist)
    assert np.abs(F - lam).max() <= TWIST_ATOL
    residual = np.einsum("nij,nj->ni", M - lam[:, None, None] * D, twist)
    assert np.abs(residual).max() <= TWIST_ATOL


def test_least_constrained_twist_minimises_power_form(detail, literal) -> None:
    """F(S) = S^T M S over twists with |omega| = 1 is never below F(S_min) (paper eq. 17)."""
    rng = np.random.default_rng(SEED + 1)
    M = literal["M"][:200]
    omega = rng.normal(size=(200, 50, 3))
    omega /= np.linalg.norm(omega, axis=-1, keepdims=True)
    twists = np.concatenate([omega, rng.normal(scale=0.5, size=(200, 50, 3))], axis=-1)
    F = np.einsum("nki,nij,nkj->nk", twists, M, twists)
    F_min = detail.lambdas[:200, 0]
    assert np.all(F_min[:, None] - 1e-15 <= F)


# --- gradient (paper eq. 18; docs/domain.md, "Gradient") -------------------------------------------


def _central_differences(robot: Robot, poses: np.ndarray) -> np.ndarray:
    out = np.empty((poses.shape[0], 6))
    for k in range(6):
        step = np.zeros(6)
        step[k] = FD_STEP
        plus = hexa_check.singularity_index(robot, poses + step)
        minus = hexa_check.singularity_index(robot, poses - step)
        out[:, k] = (plus - minus) / (2.0 * FD_STEP)
    return out


def test_gradient_equals_central_differences(robot: Robot, poses: np.ndarray, detail) -> None:
    smooth = (detail.lambdas[:, 0] / detail.lambdas[:, 1] < REPEATED_RATIO) & (detail.index > MIN_INDEX_FOR_FD)
    chosen = poses[smooth][:400]
    assert chosen.shape[0] >= MIN_GRADIENT_POSES
    analytic = index_detail(robot, chosen).gradient
    numeric = _central_differences(robot, chosen)
    rel = np.linalg.norm(analytic - numeric, axis=1) / np.linalg.norm(numeric, axis=1)
    assert rel.max() <= FD_RTOL, f"max relative gradient error {rel.max():.3g}"


def test_gradient_per_component_at_tilted_pose(robot: Robot) -> None:
    d = index_detail(robot, TILTED_POSE)
    assert d.status[0] == kernels.STATUS_OK
    assert d.lambdas[0, 0] / d.lambdas[0, 1] < REPEATED_RATIO
    analytic = d.gradient[0]
    numeric = _central_differences(robot, TILTED_POSE[None, :])[0]
    assert np.all(np.abs(numeric) > 1e-3), "every component must be non-trivial for a relative check"
    np.testing.assert_allclose(analytic, numeric, rtol=FD_RTOL, atol=0)


def test_gradient_not_requested_stays_nan(robot: Robot) -> None:
    d = index_detail(robot, TILTED_POSE, gradient=False)
    assert d.status[0] == kernels.STATUS_OK
    assert np.isnan(d.gradient).all()
    assert d.index[0] > 0.0


# --- symmetry and invariance --------------------------------------------------------------------


@pytest.mark.parametrize("turns", [1, 2, -1])
def test_three_fold_symmetry_of_builtin_hexa(robot: Robot, poses: np.ndarray, detail, turns: int) -> None:
    other = index_detail(robot, _rotated_about_z(poses, turns * 2.0 * math.pi / 3.0))
    assert np.all(other.status == kernels.STATUS_OK)
    _assert_same_index(other, detail)


def test_symmetry_test_is_not_vacuous(robot: Robot) -> None:
    """60 deg is not a symmetry of the paired layout, nor is turning only the platform's yaw by 120 deg."""
    turned_60 = _rotated_about_z(TILTED_POSE[None, :], math.pi / 3.0)[0]
    yaw_only = TILTED_POSE + np.array([0, 0, 0, 0, 0, 2.0 * math.pi / 3.0])
    index, status = index_with_status(robot, np.array([TILTED_POSE, turned_60, yaw_only]))
    np.testing.assert_array_equal(status, kernels.STATUS_OK)
    assert abs(index[0] - index[1]) > 1e-3
    assert abs(index[0] - index[2]) > 1e-3


@pytest.fixture(scope="module")
def moved_frame() -> tuple[np.ndarray, np.ndarray]:
    """A base frame rotated (Rz 37 deg . Rx 20 deg) and shifted: (Q, t)."""
    c, s = math.cos(math.radians(20)), math.sin(math.radians(20))
    Rx = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    return _rotz(math.radians(37)) @ Rx, np.array([0.05, -0.02, 0.1])


@pytest.fixture(scope="module")
def moved_robot(robot: Robot, hexa_text: str, moved_frame, tmp_path_factory, write_robot) -> Robot:
    """The built-in robot as explicit legs in a rotated and shifted base frame."""
    import yaml

    Q, t = moved_frame
    g = robot.geometry
    doc = yaml.safe_load(hexa_text)
    doc["geometry"] = {
        "legs": [
            {
                "base_joint": (Q @ g.base_joints[i] + t).tolist(),
                "drive_axis": (Q @ g.drive_axes[i]).tolist(),
                "arm_zero": (Q @ g.arm_zero[i]).tolist(),
                "arm_length": float(g.arm_lengths[i]),
                "rod_length": float(g.rod_lengths[i]),
                "platform_joint": g.platform_joints[i].tolist(),
            }
            for i in range(6)
        ]
    }
    home = robot.home_pose
    doc["home"] = [*(Q @ home[:3] + t).tolist(), *np.degrees(matrix_to_rpy(Q @ rpy_to_matrix(home[3:]))).tolist()]
    return load_robot(write_robot(tmp_path_factory.mktemp("moved"), doc, "moved.yaml"))


def test_index_invariant_under_rotation_and_shift_of_the_whole_robot(
    moved_robot: Robot, moved_frame, poses: np.ndarray, detail
) -> None:
    Q, t = moved_frame
    moved = np.empty_like(poses)
    moved[:, :3] = poses[:, :3] @ Q.T + t
    moved[:, 3:] = matrix_to_rpy(Q @ rpy_to_matrix(poses[:, 3:]))
    other = index_detail(moved_robot, moved)
    assert np.all(other.status == kernels.STATUS_OK)
    _assert_same_index(other, detail)


# --- units ----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def mm_robot(hexa_text: str, tmp_path_factory, write_robot) -> Robot:
    """hexa.yaml with every length in mm (``units: {length: mm}``)."""
    import yaml

    doc = yaml.safe_load(hexa_text)
    doc["units"]["length"] = "mm"
    layout = doc["geometry"]["paired_layout"]
    for key in ("base_radius", "base_pair_spacing", "platform_radius", "platform_pair_spacing"):
        layout[key] *= 1000
    doc["geometry"]["arm_length"] *= 1000
    doc["geometry"]["rod_length"] *= 1000
    doc["home"] = [v * 1000 for v in doc["home"][:3]] + doc["home"][3:]
    sup = doc["supervision"]
    sup["stop_threshold"] *= 1000
    sup["release_threshold"] *= 1000
    sup["escape"]["linear_speed"] *= 1000
    return load_robot(write_robot(tmp_path_factory.mktemp("mm"), doc, "hexa_mm.yaml"))


def test_mm_robot_file_gives_the_same_index_in_metres(mm_robot: Robot, robot: Robot, poses, detail) -> None:
    assert mm_robot.stop_threshold_m == pytest.approx(0.029, abs=1e-15)
    np.testing.assert_allclose(mm_robot.geometry.arm_lengths, 0.3, rtol=0, atol=1e-15)
    other = index_detail(mm_robot, poses)
    assert np.all(other.status == kernels.STATUS_OK)
    _assert_same_index(other, detail)
    assert 0.05 < other.index.max() < 1.0, "I must come out in metres, not millimetres"


# --- a robot with a translational singularity -----------------------------------------------------

TRANS_HOME_Z = 0.25  # [m]
TRANS_Q_DEG = (50.0, 62.0, 55.0, 45.0, 58.0, 66.0)  # active joints at home, inside [-30, 100]
TRANS_ROD_AZIMUTH_DEG = (20.0, -30.0, 35.0, -15.0, 25.0, -40.0)  # rod direction in the base plane


@pytest.fixture(scope="module")
def translational_robot_file(robot: Robot, hexa_text: str, tmp_path_factory, write_robot) -> Path:
    """Explicit legs on the hexa base whose six rods are horizontal at home: C = sum s s^T singular.

    Each elbow B_i = A_i + a (cos q_i e1_i + sin q_i e2_i) at a chosen q_i; the rod leaves it
    in the base plane, s_i = -cos(alpha_i) e1_i + sin(alpha_i) u_i; the platform joint is
    C_i = B_i + l s_i, so the home pose closes every leg on the chosen (elbow_branch -1) branch.
    """
    import yaml

    g = robot.geometry
    arm, rod = 0.3, 0.4
    home = np.array([0.0, 0.0, TRANS_HOME_Z])
    legs = []
    for i in range(6):
        A, u, e1, e2 = g.base_joints[i], g.drive_axes[i], g.arm_zero[i], g.arm_normal[i]
        q, alpha = math.radians(TRANS_Q_DEG[i]), math.radians(TRANS_ROD_AZIMUTH_DEG[i])
        B = A + arm * (math.cos(q) * e1 + math.sin(q) * e2)
        s = -math.cos(alpha) * e1 + math.sin(alpha) * u
        legs.append(
            {
                "base_joint": A.tolist(),
                "drive_axis": u.tolist(),
                "arm_zero": e1.tolist(),
                "arm_length": arm,
                "rod_length": rod,
                "platform_joint": (B + rod * s - home).tolist(),
            }
        )
    doc = yaml.safe_load(hexa_text)
    doc["geometry"] = {"legs": legs}
    doc["home"] = [0.0, 0.0, TRANS_HOME_Z, 0.0, 0.0, 0.0]
    return write_robot(tmp_path_factory.mktemp("translational"), doc, "translational.yaml")


@pytest.fixture(scope="module")
def translational_robot(translational_robot_file: Path) -> Robot:
    return load_robot(translational_robot_file)


def test_translational_robot_fixture_is_what_it_claims(translational_robot: Robot) -> None:
    legs = solve_legs(translational_robot, translational_robot.home_pose)
    assert legs.status[0] == kernels.STATUS_OK
    assert bool(legs.within_limits[0])
    np.testing.assert_allclose(np.degrees(legs.joints[0]), TRANS_Q_DEG, atol=1e-9)
    assert np.abs(legs.rods[0, :, 2]).max() < 1e-12, "every rod horizontal at home"
    # not singular everywhere: 1 cm higher the index is an ordinary positive number
    higher = translational_robot.home_pose + np.array([0, 0, 0.01, 0, 0, 0])
    index, status = index_with_status(translational_robot, higher)
    assert status[0] == kernels.STATUS_OK
    assert index[0] > 1e-3


def test_translational_singularity_fails_closed(translational_robot: Robot) -> None:
    index, status = index_with_status(translational_robot, translational_robot.home_pose)
    assert status[0] == kernels.STATUS_TRANSLATIONAL
    assert index[0] == 0.0
    d = index_detail(translational_robot, translational_robot.home_pose)
    assert d.status[0] == kernels.STATUS_TRANSLATIONAL
    assert d.index[0] == 0.0
    np.testing.assert_array_equal(d.lambdas[0], 0.0)
    assert np.isnan(d.gradient[0]).all()
    assert hexa_check.singularity_index(translational_robot, translational_robot.home_pose)[0] == 0.0


def test_inspect_translational_singularity_is_not_safe(translational_robot_file: Path, capsys) -> None:
    import json

    pose = ["0", "0", str(TRANS_HOME_Z), "0", "0", "0"]
    code = run(["inspect", "--robot", str(translational_robot_file), "--pose", *pose, "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 1
    assert out["index"] == 0.0
    assert out["safe"] is False
    assert out["status"].startswith("translational singularity")


# --- poses the index cannot be evaluated at -------------------------------------------------------


@pytest.mark.parametrize(
    "pose",
    [
        [np.nan, 0, 0.4, 0, 0, 0],
        [0, 0, 0.4, 0, 0, np.nan],
        [0, 0, np.inf, 0, 0, 0],
        [0, -np.inf, 0.4, 0, 0, 0],
        [0, 0, 0.4, 0, np.inf, 0],
    ],
    ids=["nan-x", "nan-yaw", "inf-z", "-inf-y", "inf-pitch"],
)
def test_not_finite_pose(robot: Robot, pose: list[float]) -> None:
    index, status = index_with_status(robot, pose)
    assert status[0] == kernels.STATUS_NOT_FINITE
    assert np.isnan(index[0])
    d = index_detail(robot, pose)
    assert d.status[0] == kernels.STATUS_NOT_FINITE
    assert np.isnan(d.index[0]) and np.isnan(d.lambdas[0]).all() and np.isnan(d.gradient[0]).all()


def test_unreachable_pose(robot: Robot) -> None:
    pose = [0.0, 0.0, 0.9, 0.0, 0.0, 0.0]
    index, status = index_with_status(robot, pose)
    assert status[0] == kernels.STATUS_UNREACHABLE
    assert np.isnan(index[0])
    d = index_detail(robot, pose)
    assert d.status[0] == kernels.STATUS_UNREACHABLE
    assert np.isnan(d.index[0]) and np.isnan(d.gradient[0]).all()
    assert np.isnan(hexa_check.singularity_index(robot, pose)[0])


def test_bad_poses_do_not_spoil_their_neighbours(robot: Robot) -> None:
    good = TILTED_POSE.tolist()
    batch = [good, [np.nan] * 6, [0, 0, 0.9, 0, 0, 0], good]
    d = index_detail(robot, batch)
    np.testing.assert_array_equal(
        d.status, [kernels.STATUS_OK, kernels.STATUS_NOT_FINITE, kernels.STATUS_UNREACHABLE, kernels.STATUS_OK]
    )
    single = index_detail(robot, TILTED_POSE)
    assert d.index[3] == single.index[0] and d.index[0] == single.index[0]
    np.testing.assert_array_equal(d.gradient[3], single.gradient[0])
