"""Fail closed: nothing that cannot be evaluated ever passes (hypothesis property tests).

- any pose (NaN, infinities, huge, tiny, out of reach) given to the index and the leg limits:
  a status OK comes only with a finite pose, a finite index and legs that close (the literal
  textbook IK of index/literal.py is the independent reference for "legs close");
- any programme that the loader accepts (random poses, speeds, durations, dwells, samples):
  ``validate_file`` says ``unsafe`` or ``error`` whenever a sample is not evaluable or its index
  is below the stop threshold; an exception other than HexaCheckError counts as ``error``
  (``main()`` turns it into an internal error, exit 2; those crashes are reported as bugs in
  tests/test_bad_input.py);
- robot files with degenerate geometry (all platform joints at one point; all rods vertical at
  home, i.e. parallel to a plane): poses where I is 0 or NaN are never ``safe``.

Example counts are bounded (``settings``) so that this file runs in well under a minute.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from hexa_check.errors import HexaCheckError
from hexa_check.index.literal import literal_wrenches
from hexa_check.index.measure import index_detail, index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot
from hexa_check.validation import validate_file

POSE_SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PROGRAMME_SETTINGS = settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture]
)

ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True, width=64)
NEAR = st.floats(-0.6, 0.6, allow_nan=False)  #: around the workspace [m] or [rad]
NO_OVERFLOW = st.floats(-1e150, 1e150, allow_nan=False)  #: squares stay finite (see the overflow test)


def _component(scale: st.SearchStrategy[float]) -> st.SearchStrategy[float]:
    return st.one_of(
        scale, ANY_FLOAT, st.sampled_from([0.0, -0.0, 5e-324, 1e-300, 1e300, math.nan, math.inf, -math.inf])
    )


ANY_POSE = st.lists(_component(NEAR), min_size=6, max_size=6)


@pytest.fixture(scope="module")
def robot() -> Robot:
    return load_robot("hexa")


def _legs_close(robot: Robot, pose: list[float]) -> bool:
    with np.errstate(all="ignore"):
        return literal_wrenches(robot, pose) is not None


@POSE_SETTINGS
@given(pose=ANY_POSE)
@example(pose=[0.0, 0.0, 1e200, 0.0, 0.0, 0.0])
@example(pose=[0.0, 0.0, 0.9, 0.0, 0.0, 0.0])
@example(pose=[math.nan, 0.0, 0.4, 0.0, 0.0, 0.0])
def test_index_status_ok_only_where_it_is_trustworthy(robot: Robot, pose: list[float]) -> None:
    index, status = index_with_status(robot, pose)
    detail = index_detail(robot, pose)
    np.testing.assert_array_equal(detail.status, status)
    finite = bool(np.isfinite(pose).all())
    if not finite:
        assert status[0] == kernels.STATUS_NOT_FINITE
        assert np.isnan(index[0]) and np.isnan(detail.index[0])
    if status[0] == kernels.STATUS_OK:
        assert finite
        assert np.isfinite(index[0]) and index[0] >= 0.0
        assert detail.evaluable[0]
        assert _legs_close(robot, pose), "status OK at a pose whose legs do not close"
    elif status[0] != kernels.STATUS_TRANSLATIONAL:
        assert np.isnan(index[0]), "a pose that is not evaluable carries a number"
    else:
        assert index[0] == 0.0  # fails closed: a translational singularity is I = 0
    if finite and not _legs_close(robot, pose):
        assert status[0] != kernels.STATUS_OK


@POSE_SETTINGS
@given(
    pose=st.lists(
        st.one_of(NEAR, NO_OVERFLOW, st.sampled_from([math.nan, math.inf, -math.inf])), min_size=6, max_size=6
    )
)
@example(pose=[0.0, 0.0, 0.9, 0.0, 0.0, 0.0])
def test_leg_limits_status_ok_only_where_the_legs_close(robot: Robot, pose: list[float]) -> None:
    limits = leg_limits(robot, pose)
    finite = bool(np.isfinite(pose).all())
    if limits.status[0] == kernels.STATUS_OK:
        assert finite and _legs_close(robot, pose)
        assert np.isfinite(limits.joints[0]).all()
    else:
        assert not limits.within_limits[0], "a pose whose legs do not close is never inside the limits"
    if limits.within_limits[0]:
        assert limits.status[0] == kernels.STATUS_OK
        assert (limits.joint_margin[0] >= 0).all()


@pytest.mark.parametrize("z", [1e155, 1e200, 1e300])
def test_overflowing_pose_is_unreachable(robot: Robot, z: float) -> None:
    pose = [0.0, 0.0, z, 0.0, 0.0, 0.0]
    assert not _legs_close(robot, pose)
    assert leg_limits(robot, pose).status[0] == kernels.STATUS_UNREACHABLE
    assert index_with_status(robot, pose)[1][0] == kernels.STATUS_UNREACHABLE


# --- programmes --------------------------------------------------------------------------------


def _pose(draw: st.DrawFn, spread_mm: float, spread_deg: float, wild: bool) -> list[float]:
    """A pose in mm and deg near the workspace, or (``wild``) anywhere finite the loader accepts."""
    if wild:
        big = st.floats(-1e6, 1e6, allow_nan=False)
        return [draw(big), draw(big), draw(st.floats(5.0, 1e6)), draw(big), draw(big), draw(big)]
    x = draw(st.floats(-spread_mm, spread_mm))
    y = draw(st.floats(-spread_mm, spread_mm))
    z = draw(st.floats(300.0 - spread_mm, 500.0 + spread_mm))
    angles = [draw(st.floats(-spread_deg, spread_deg)) for _ in range(3)]
    return [round(v, 3) for v in (x, y, z, *angles)]


@st.composite
def programmes(draw: st.DrawFn) -> str:
    """YAML text of a trajectory the loader accepts (mostly), with absurd but finite values."""
    wild = draw(st.booleans()) and draw(st.booleans())  # a quarter of them: far outside the workspace
    spread_mm, spread_deg = draw(st.sampled_from([(20.0, 5.0), (150.0, 40.0), (400.0, 120.0)]))
    start = _pose(draw, spread_mm, spread_deg, wild)
    segments: list[object] = []
    current = start
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["linear", "linear", "dwell", "samples"]))
        if kind == "dwell":
            segments.append({"dwell": draw(st.floats(1e-3, 0.3))})
        elif kind == "linear":
            target = _pose(draw, spread_mm, spread_deg, wild)
            timing = draw(st.sampled_from(["duration", "speed"]))
            body: dict[str, object] = {"to": target}
            if timing == "duration" or target[:3] == current[:3]:
                body["duration"] = draw(st.floats(1e-3, 0.8))
            else:
                body["speed"] = draw(st.floats(1.0, 5000.0))
                if target[3:] != current[3:]:
                    body["angular_speed"] = draw(st.floats(1.0, 2000.0))
            segments.append({"linear": body})
            current = target
        else:
            count = draw(st.integers(2, 4))
            steps = sorted(draw(st.lists(st.floats(1e-3, 0.3), min_size=count - 1, max_size=count - 1)))
            times = [0.0, *np.cumsum(steps).round(6).tolist()]
            times = [t for i, t in enumerate(times) if i == 0 or t > times[i - 1]]
            poses = [current] + [_pose(draw, spread_mm, spread_deg, wild) for _ in times[1:]]
            if len(times) >= 2:
                segments.append({"samples": {"times": times, "poses": poses}})
                current = poses[-1]
    if not segments:
        segments.append({"dwell": 0.1})
    doc = {
        "version": 1,
        "robot": "hexa",
        "units": {"length": "mm", "angle": "deg"},
        "rate": draw(st.sampled_from([50, 200, 1000])),
        "start": start,
        "segments": segments,
    }
    return yaml.safe_dump(doc, sort_keys=False)


def _verdict(path: Path) -> tuple[str, object | None]:
    """(status, result) of validating ``path``; any crash counts as an error (exit 2 in main())."""
    try:
        result = validate_file(str(path))
    except HexaCheckError:
        return "error", None
    except Exception:  # an internal error: main() exits 2 (crashes are reported in test_bad_input.py)
        return "error", None
    return result.status, result


def _unsafe_reasons(result: object, threshold_m: float) -> list[str]:
    samples = result.sampled  # type: ignore[attr-defined]
    reasons = []
    if samples is None:
        return reasons
    if (samples.index_status != kernels.STATUS_OK).any():
        reasons.append("a sample is not evaluable")
    with np.errstate(invalid="ignore"):
        if (~(samples.index >= threshold_m)).any():
            reasons.append("a sample is below the stop threshold")
    return reasons


@PROGRAMME_SETTINGS
@given(text=programmes())
def test_programme_with_an_unevaluable_or_low_sample_is_never_safe(tmp_path: Path, text: str) -> None:
    path = tmp_path / "programme.yaml"
    path.write_text(text)
    status, result = _verdict(path)
    assert status in ("safe", "unsafe", "error")
    if status == "safe":
        assert result is not None
        reasons = _unsafe_reasons(result, result.stop_threshold_m)  # type: ignore[attr-defined]
        assert not reasons, f"safe although {reasons}:\n{text}"
        assert not result.findings  # type: ignore[attr-defined]


def test_samples_faster_than_the_controller_are_not_safe(tmp_path: Path) -> None:
    path = tmp_path / "jump.yaml"
    path.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"
        "  - samples: {times: [0, 1.0e-9, 2.0e-9],\n"
        "              poses: [[0, 0, 420, 0, 0, 0], [10, 0, 420, 0, 0, 0], [0, 0, 420, 0, 0, 0]]}\n"
    )
    status, _ = _verdict(path)
    assert status != "safe"


def test_nan_joint_rates_never_count_as_standing_still(robot: Robot, tmp_path: Path) -> None:
    """NaN joint rates injected into the shared sampled form: the stop from there either cannot be
    computed (today: RuckigError, an internal error) or is a finding; never clear."""
    from dataclasses import replace

    from hexa_check.braking.check import check_braking
    from hexa_check.findings import find_segments
    from hexa_check.sampling import sample_trajectory
    from hexa_check.trajectory import load_trajectory

    path = tmp_path / "slow.yaml"
    path.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nrate: 50\nstart: [0, 0, 420, 0, 0, 0]\n"
        "segments:\n  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 1}\n"
    )
    samples = sample_trajectory(robot, load_trajectory(path))
    assert find_segments(samples, check_braking(samples), robot.stop_threshold_m) == []
    velocity = samples.joint_velocity.copy()
    velocity[10] = np.nan
    broken = replace(samples, joint_velocity=velocity)
    try:
        braking = check_braking(broken)
    except Exception:  # RuckigError on a NaN state: an internal error, exit 2 (fails closed, a bug all the same)
        return
    findings = find_segments(broken, braking, robot.stop_threshold_m)
    assert any(f.start_sample <= 10 <= f.end_sample for f in findings), "NaN joint rates validated clear"


# --- degenerate robots ---------------------------------------------------------------------------


def _legs_robot_doc(robot: Robot, platform_joints: np.ndarray, name: str) -> dict[str, object]:
    """The built-in robot written leg by leg, with other platform joints [m]."""
    g = robot.geometry
    text = Path(__file__).resolve().parents[1] / "hexa_check" / "robot" / "builtin" / "hexa.yaml"
    doc = yaml.safe_load(text.read_text("utf-8"))
    doc["name"] = name
    doc["geometry"] = {
        "legs": [
            {
                "base_joint": g.base_joints[i].tolist(),
                "drive_axis": g.drive_axes[i].tolist(),
                "arm_zero": g.arm_zero[i].tolist(),
                "arm_length": float(g.arm_lengths[i]),
                "rod_length": float(g.rod_lengths[i]),
                "platform_joint": platform_joints[i].tolist(),
            }
            for i in range(6)
        ]
    }
    return doc


@pytest.fixture(scope="module")
def degenerate_robots(tmp_path_factory: pytest.TempPathFactory, robot: Robot) -> dict[str, Path]:
    """Robot files: every platform joint at the platform centre; every rod vertical at home."""
    folder = tmp_path_factory.mktemp("degenerate")
    g = robot.geometry
    home = robot.home_pose
    vertical = g.base_joints + g.arm_lengths[:, None] * g.arm_zero + np.array([0, 0, 0.4]) - home[:3]
    docs = {"one_point": np.zeros((6, 3)), "vertical_rods": vertical}
    paths = {}
    for name, platform in docs.items():
        path = folder / f"{name}.yaml"
        path.write_text(yaml.safe_dump(_legs_robot_doc(robot, platform, name), sort_keys=False))
        paths[name] = path
    return paths


@pytest.mark.parametrize("name", ["one_point", "vertical_rods"])
def test_degenerate_robot_index_is_zero_or_not_ok_at_home(degenerate_robots: dict[str, Path], name: str) -> None:
    robot = load_robot(str(degenerate_robots[name]))
    index, status = index_with_status(robot, robot.home_pose)
    assert index[0] < 1e-6 or status[0] != kernels.STATUS_OK
    if name == "vertical_rods":
        assert status[0] == kernels.STATUS_TRANSLATIONAL and index[0] == 0.0


@settings(
    max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture]
)
@given(
    name=st.sampled_from(["one_point", "vertical_rods"]),
    offset=st.lists(st.floats(-0.02, 0.02), min_size=6, max_size=6),
    duration=st.floats(0.05, 0.5),
)
def test_degenerate_robot_programme_is_never_safe(
    degenerate_robots: dict[str, Path], tmp_path: Path, name: str, offset: list[float], duration: float
) -> None:
    home_mm = [0.0, 0.0, 400.0, 0.0, 0.0, 0.0]
    target = [
        round(h + 1000 * o if i < 3 else h + 20 * o, 4) for i, (h, o) in enumerate(zip(home_mm, offset, strict=True))
    ]
    path = tmp_path / "programme.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "version": 1,
                "robot": str(degenerate_robots[name]),
                "units": {"length": "mm", "angle": "deg"},
                "start": home_mm,  # sampled at the robot's 1 kHz (a programme cannot ask for less)
                "segments": [{"linear": {"to": target, "duration": duration}}],
            },
            sort_keys=False,
        )
    )
    status, result = _verdict(path)
    assert status != "safe"
    if result is not None and result.sampled is not None:  # type: ignore[attr-defined]
        samples = result.sampled  # type: ignore[attr-defined]
        low = (samples.index < 1e-6) | ~np.isfinite(samples.index)
        assert low[0]  # the programme starts at home, where I = 0
