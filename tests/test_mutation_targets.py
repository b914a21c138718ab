"""Focused tests of the modules under mutation testing (``make mutation``, docs/mutation.md).

gate.py, findings.py, braking/screen.py and index/measure.py, each pinned by exact values: a
table of statuses to exit codes, findings built from hand-set index, status and stop arrays on
a real sampled programme, the Hermite screen against a dense evaluation of the same cubic, and
the index against the literal 6x6 form (paper eq. 16). Small and quick: each module's tests run
in a few seconds, also with NUMBA_DISABLE_JIT=1. braking/closed_form.py is covered by the
closed-form tests of tests/test_braking.py (against Ruckig and docs/domain.md's formula).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.check import STOP_CLEAR, STOP_INDEX, check_braking
from hexa_check.braking.screen import SCREEN_MARGIN_M, SCREEN_RELATIVE, hermite_minimum, needs_full_stop
from hexa_check.exit_codes import ExitCode
from hexa_check.findings import CAUSE_TEXT, CAUSES, find_segments, responsible_step
from hexa_check.gate import exit_code
from hexa_check.index.literal import literal_lambdas
from hexa_check.index.measure import STATUS_TEXT, index_detail, index_with_status, singularity_index
from hexa_check.kinematics import kernels
from hexa_check.robot.model import Robot
from hexa_check.sampling import LimitNote, sample_trajectory
from hexa_check.trajectory import load_trajectory

THRESHOLD_M = 0.029
CLOSE = 1e-12

# --- gate.py -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("statuses", "expected"),
    [
        ([], ExitCode.ERROR),
        (["safe"], ExitCode.SAFE),
        (["safe", "safe"], ExitCode.SAFE),
        (["unsafe"], ExitCode.FINDINGS),
        (["safe", "unsafe"], ExitCode.FINDINGS),
        (["unsafe", "safe"], ExitCode.FINDINGS),
        (["error"], ExitCode.ERROR),
        (["safe", "error"], ExitCode.ERROR),
        (["unsafe", "error", "safe"], ExitCode.ERROR),
        (["safe", "unknown"], ExitCode.ERROR),  # an unknown verdict never passes
        (["skipped"], ExitCode.ERROR),
    ],
)
def test_gate_table(statuses: list[str], expected: ExitCode) -> None:
    assert exit_code(statuses) == expected
    assert exit_code(iter(statuses)) == expected  # a generator is read once
    assert int(exit_code(statuses)) == int(expected)


# --- findings.py ---------------------------------------------------------------------------------

PROGRAMME = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
rate: 20
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 0.5}
  - dwell: 0.3
  - linear: {to: [0, 0, 420, 0, 0, 0], duration: 0.5}
"""
LINES = (7, 8, 9)  #: file lines of the three segments


@pytest.fixture(scope="module")
def base(tmp_path_factory: pytest.TempPathFactory, hexa: Robot):  # type: ignore[no-untyped-def]
    """A real sampled programme (27 samples at 20 Hz) with a clear index, no motion and clear stops."""
    path = tmp_path_factory.mktemp("findings") / "prog.yaml"
    path.write_text(PROGRAMME)
    samples = sample_trajectory(hexa, load_trajectory(path))
    braking = check_braking(samples)
    n = samples.times.size
    samples = replace(
        samples,
        index=np.full(n, 0.05),
        index_status=np.zeros(n, dtype=np.int8),
        joint_velocity=np.zeros((n, 6)),
        joint_acceleration=np.zeros((n, 6)),
        limits=replace(samples.limits, within_limits=np.ones(n, dtype=bool), joint_margin=np.full((n, 6), 0.5)),
        limit_notes=(),
    )
    braking = replace(
        braking,
        reason=np.full(n, STOP_CLEAR, dtype=np.int8),
        index_min=np.full(n, 0.05),
        duration_s=0.01 * np.arange(n),
        distance_m=0.001 * np.arange(n),
        end_poses=samples.poses + np.arange(n)[:, None] * 1e-4,
    )
    return samples, braking


def _with(base, index=None, status=None, within=None, reason=None, stop_index=None, notes=None):  # type: ignore[no-untyped-def]
    samples, braking = base
    changes = {}
    if index is not None:
        changes["index"] = index
    if status is not None:
        changes["index_status"] = status
    if within is not None:
        changes["limits"] = replace(samples.limits, within_limits=within)
    if notes is not None:
        changes["limit_notes"] = notes
    stop = {}
    if reason is not None:
        stop["reason"] = reason
    if stop_index is not None:
        stop["index_min"] = stop_index
    return replace(samples, **changes), replace(braking, **stop)


def test_findings_base_programme_shape(base) -> None:  # type: ignore[no-untyped-def]
    samples, braking = base
    assert samples.times.size == 27
    assert samples.times[-1] == pytest.approx(1.3, abs=CLOSE)
    assert [s.line for s in samples.trajectory.steps] == list(LINES)
    assert samples.step_of_sample.tolist() == [0] * 10 + [1] * 6 + [2] * 11
    assert find_segments(samples, braking, THRESHOLD_M) == []


def test_findings_index_run_figures(base) -> None:  # type: ignore[no-untyped-def]
    samples, braking = base
    index = samples.index.copy()
    index[5:9] = [0.028, 0.02, 0.015, 0.0289]
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    t = samples.times
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("index", 5, 8)
    assert (finding.start_s, finding.end_s) == (t[5], t[8])
    assert finding.index_min == 0.015
    assert finding.index_min_s == t[7]
    assert finding.threshold_m == THRESHOLD_M
    assert finding.latest_safe_trip_s == t[4]
    assert finding.latest_safe_stop_time_s == braking.duration_s[4]
    assert finding.latest_safe_stop_distance_m == braking.distance_m[4]
    np.testing.assert_array_equal(finding.latest_safe_stop_pose, braking.end_poses[4])
    np.testing.assert_array_equal(finding.start_pose, samples.poses[5])
    assert finding.stop_index_min == 0.05
    assert finding.step_index == 0
    assert finding.line == LINES[0]
    assert finding.lines == (LINES[0],)
    assert finding.message == (
        f"I falls to 0.0150 m at t = {t[7]:.3f} s (stop threshold 0.029 m); "
        f"latest safe trip at t = {t[4]:.3f} s (stop 40 ms, 4.0 mm)"
    )


def test_findings_index_at_the_threshold_is_clear_just_below_is_not(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[3] = THRESHOLD_M
    assert find_segments(*_with(base, index=index), THRESHOLD_M) == []
    index[3] = np.nextafter(THRESHOLD_M, 0.0)
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert (finding.start_sample, finding.end_sample, finding.cause) == (3, 3, "index")


def test_findings_nan_index_with_ok_status_is_a_finding(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[12] = np.nan
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("index", 12, 12)
    assert finding.index_min is None and finding.index_min_s is None


@pytest.mark.parametrize(
    ("status", "cause"),
    [
        (kernels.STATUS_UNREACHABLE, "unreachable"),
        (kernels.STATUS_LEG_SINGULAR, "unreachable"),
        (kernels.STATUS_NOT_FINITE, "unreachable"),
        (kernels.STATUS_TRANSLATIONAL, "index"),
    ],
)
def test_findings_status_decides_the_cause(base, status: int, cause: str) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    n = samples.times.size
    statuses = np.zeros(n, dtype=np.int8)
    statuses[20:] = status
    index = samples.index.copy()
    index[20:] = 0.0 if status == kernels.STATUS_TRANSLATIONAL else np.nan
    within = np.ones(n, dtype=bool)
    within[20:] = False
    (finding,) = find_segments(*_with(base, index=index, status=statuses, within=within), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == (cause, 20, n - 1)
    assert finding.end_s == samples.times[-1]
    assert finding.step_index == 2
    if cause == "unreachable":
        assert finding.index_min is None
        why = {
            kernels.STATUS_UNREACHABLE: "a leg cannot close",  # the real pose closes: no leg to name
            kernels.STATUS_LEG_SINGULAR: "a leg on a leg (inverse) singularity",
            kernels.STATUS_NOT_FINITE: "the pose is not finite",
        }[status]
        assert finding.message == f"pose at t = {samples.times[20]:.3f} s cannot be reached by every leg: {why}"
    else:
        assert finding.index_min == 0.0


def test_findings_joint_limit_run_names_the_leg(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    within = np.ones(samples.times.size, dtype=bool)
    within[2:4] = False
    margin = np.full((samples.times.size, 6), 0.5)
    margin[2, 4] = -0.1
    changed = replace(samples, limits=replace(samples.limits, within_limits=within, joint_margin=margin))
    (finding,) = find_segments(changed, base[1], THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("joint_limit", 2, 3)
    assert finding.message == f"at t = {samples.times[2]:.3f} s a joint leaves its limits (leg 5)"


def test_findings_precedence_in_one_run(base) -> None:  # type: ignore[no-untyped-def]
    """A run holding several causes is named after the path cause (unreachable, joint_limit, index)
    that fails first in it, ties in CAUSES order; without one, after the first in CAUSES."""
    samples, _ = base
    n = samples.times.size
    reason = np.full(n, STOP_CLEAR, dtype=np.int8)
    reason[4:10] = STOP_INDEX
    index = samples.index.copy()
    index[8:12] = 0.02
    status = np.zeros(n, dtype=np.int8)
    (finding,) = find_segments(*_with(base, index=index, reason=reason), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("index", 4, 11)
    status[11] = kernels.STATUS_UNREACHABLE  # after the dip: the index fails first
    (finding,) = find_segments(*_with(base, index=index, reason=reason, status=status), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("index", 4, 11)
    status[8] = kernels.STATUS_UNREACHABLE  # with the dip: the pose judged as inspect would
    (finding,) = find_segments(*_with(base, index=index, reason=reason, status=status), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("unreachable", 4, 11)
    status[8] = 0
    status[6] = kernels.STATUS_UNREACHABLE  # before it
    (finding,) = find_segments(*_with(base, index=index, reason=reason, status=status), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("unreachable", 4, 11)
    assert CAUSES.index("unreachable") < CAUSES.index("joint_limit") < CAUSES.index("index") < CAUSES.index("braking")


def test_findings_braking_run_at_the_first_sample_has_no_safe_trip(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    n = samples.times.size
    reason = np.full(n, STOP_CLEAR, dtype=np.int8)
    reason[0:3] = STOP_INDEX
    stop_index = np.full(n, 0.05)
    stop_index[0:3] = [0.027, 0.021, 0.025]
    (finding,) = find_segments(*_with(base, reason=reason, stop_index=stop_index), THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("braking", 0, 2)
    assert finding.latest_safe_trip_s is None
    assert finding.latest_safe_stop_time_s is None
    assert finding.latest_safe_stop_distance_m is None
    assert finding.latest_safe_stop_pose is None
    assert finding.stop_index_min == 0.021
    assert finding.stop_index_min_from_s == samples.times[1]
    assert finding.index_min == 0.05
    assert (
        finding.message
        == f"path stays above 0.029 m, but a stop from t = {samples.times[1]:.3f} s reaches I = 0.0210 m"
    )


def test_findings_unresolved_stop_says_so(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    n = samples.times.size
    reason = np.full(n, STOP_CLEAR, dtype=np.int8)
    reason[6] = STOP_INDEX
    stop_index = np.full(n, 0.05)
    stop_index[6] = np.nan
    (finding,) = find_segments(*_with(base, reason=reason, stop_index=stop_index), THRESHOLD_M)
    assert finding.stop_index_min is None
    assert "a stop from t = 0.300 s cannot be resolved" in finding.message
    assert finding.latest_safe_trip_s == samples.times[5]


def test_findings_two_runs_in_time_order(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[[2, 3, 20]] = 0.01
    findings = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert [(f.start_sample, f.end_sample) for f in findings] == [(2, 3), (20, 20)]
    assert [f.step_index for f in findings] == [0, 2]
    assert [f.line for f in findings] == [LINES[0], LINES[2]]


def test_findings_dip_during_a_dwell_belongs_to_the_move_before(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[12] = 0.01  # t = 0.6 s, inside the dwell (0.5 .. 0.8 s)
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert samples.step_of_sample[12] == 1
    assert finding.step_index == 0
    assert finding.line == LINES[0]
    assert finding.lines == (LINES[1],)
    assert responsible_step(samples, 12) == 0
    assert responsible_step(samples, 16) == 0  # first sample of the last move: back past the dwell
    assert responsible_step(samples, 18) == 2
    assert responsible_step(samples, 3) == 0


def test_findings_run_across_steps_lists_every_line(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[8:19] = 0.02
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert finding.lines == LINES
    assert (finding.start_sample, finding.end_sample) == (8, 18)


def test_findings_timing_note_is_a_limits_finding_over_its_step(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    note = LimitNote(step_index=2, line=LINES[2], message="too fast")
    index = samples.index.copy()
    index[20] = 0.04
    (finding,) = find_segments(*_with(base, index=index, notes=(note,)), THRESHOLD_M)
    assert (finding.cause, finding.line, finding.message) == ("limits", LINES[2], "too fast")
    assert (finding.start_sample, finding.end_sample) == (16, 26)
    assert finding.index_min == 0.04
    assert finding.index_min_s == samples.times[20]


def test_findings_motion_limits_run(base) -> None:  # type: ignore[no-untyped-def]
    samples, braking = base
    velocity = samples.joint_velocity.copy()
    velocity[9, 2] = 2.0 * samples.robot.motion_limits.velocity[2]
    (finding,) = find_segments(replace(samples, joint_velocity=velocity), braking, THRESHOLD_M)
    assert (finding.cause, finding.start_sample, finding.end_sample) == ("limits", 9, 9)
    assert finding.message == f"leg 3 at 360 deg/s velocity (limit 180 deg/s) at t = {samples.times[9]:.3f} s"


def test_findings_run_from_the_second_sample_trips_at_the_first(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[1:3] = 0.02
    (finding,) = find_segments(*_with(base, index=index), THRESHOLD_M)
    assert finding.start_sample == 1
    assert finding.latest_safe_trip_s == samples.times[0] == 0.0
    assert finding.latest_safe_stop_time_s == base[1].duration_s[0]


def test_findings_braking_message_names_the_latest_safe_trip(base) -> None:  # type: ignore[no-untyped-def]
    samples, braking = base
    n = samples.times.size
    reason = np.full(n, STOP_CLEAR, dtype=np.int8)
    reason[10:13] = STOP_INDEX
    stop_index = np.full(n, 0.05)
    stop_index[11] = 0.022
    duration, distance = braking.duration_s.copy(), braking.distance_m.copy()
    duration[9], distance[9] = 0.9, 0.25  # 900 ms and 250.0 mm: rounding shows any change of scale
    changed = replace(braking, reason=reason, index_min=stop_index, duration_s=duration, distance_m=distance)
    (finding,) = find_segments(samples, changed, THRESHOLD_M)
    t = samples.times
    assert finding.message == (
        f"path stays above 0.029 m, but a stop from t = {t[11]:.3f} s reaches I = 0.0220 m; "
        f"latest safe trip at t = {t[9]:.3f} s (stop 900 ms, 250.0 mm)"
    )
    assert (finding.latest_safe_stop_time_s, finding.latest_safe_stop_distance_m) == (0.9, 0.25)


def test_findings_joint_limit_without_finite_margins(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    within = np.ones(samples.times.size, dtype=bool)
    within[5] = False
    margin = np.full((samples.times.size, 6), 0.5)
    margin[5] = np.nan
    changed = replace(samples, limits=replace(samples.limits, within_limits=within, joint_margin=margin))
    (finding,) = find_segments(changed, base[1], THRESHOLD_M)
    assert finding.cause == "joint_limit"
    assert finding.message == f"joint limits left at t = {samples.times[5]:.3f} s"


def test_findings_timing_note_looks_at_its_own_step_only(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    index = samples.index.copy()
    index[9] = 0.045  # the last sample of step 0
    index[10] = 0.031  # the first sample of step 1: lower, but outside the note's step
    note = LimitNote(step_index=0, line=LINES[0], message="too fast")
    findings = find_segments(*_with(base, index=index, notes=(note,)), THRESHOLD_M)
    (limits,) = [f for f in findings if f.cause == "limits"]
    assert (limits.start_sample, limits.end_sample) == (0, 9)
    assert limits.index_min == 0.045
    assert limits.index_min_s == samples.times[9]


def test_findings_cause_order_and_legend() -> None:
    """The precedence and the legend users read in every report (a contract, not an implementation detail)."""
    assert CAUSES == ("unreachable", "joint_limit", "index", "limits", "braking", "uncertified", "torque", "tracking")
    assert CAUSE_TEXT == {
        "unreachable": "pose not reachable (or a leg singularity)",
        "joint_limit": "joint outside its limits",
        "index": "index below the stop threshold on the path",
        "limits": "joint velocity, acceleration or jerk beyond the motion limits",
        "braking": "a stop started here would not end clear",
        "uncertified": "clear at the samples, but not proven clear between them",
        "torque": "actuator torque beyond the motor limit",
        "tracking": "the simulated robot does not follow the commanded motion within tolerance",
    }


def test_findings_responsible_step_at_the_first_sample(base) -> None:  # type: ignore[no-untyped-def]
    samples, _ = base
    assert responsible_step(samples, 0) == 0  # never walks back past the first step


EXACT = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
rate: 16
start: [0, 0, 420, 0, 0, 0]
segments:
  - dwell: 0.25
  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 0.5}
  - linear: {to: [0, 0, 420, 0, 0, 0], duration: 0.5}
"""


def test_findings_responsible_step_one_period_into_a_step(tmp_path: Path, hexa: Robot) -> None:
    """Times in binary fractions (16 Hz, 0.25 s and 0.5 s steps): a step's first sample belongs to the
    step before it, the sample one period later to the step itself; a first dwell stays step 0."""
    path = tmp_path / "exact.yaml"
    path.write_text(EXACT)
    samples = sample_trajectory(hexa, load_trajectory(path))
    assert samples.period_s == 0.0625
    assert samples.times[4] == 0.25 and samples.times[12] == 0.75 and samples.times[13] == 0.8125
    assert [responsible_step(samples, k) for k in (0, 2, 4, 5, 12, 13)] == [0, 0, 0, 1, 1, 2]


# --- braking/screen.py ---------------------------------------------------------------------------


def _dense_hermite_min(i0: float, slope0: float, i1: float, duration: float) -> float:
    x = np.linspace(0.0, 1.0, 200_001)
    m0 = slope0 * duration
    h = (2 * x**3 - 3 * x**2 + 1) * i0 + (x**3 - 2 * x**2 + x) * m0 + (-2 * x**3 + 3 * x**2) * i1
    return float(h.min())


def test_screen_hermite_minimum_against_dense_evaluation() -> None:
    rng = np.random.default_rng(7)
    i0 = rng.uniform(0.02, 0.08, 300)
    i1 = rng.uniform(0.02, 0.08, 300)
    slope0 = rng.uniform(-2.0, 2.0, 300)
    duration = rng.uniform(0.005, 0.2, 300)
    estimate = hermite_minimum(i0, slope0, i1, duration)
    dense = np.array([_dense_hermite_min(*row) for row in zip(i0, slope0, i1, duration, strict=True)])
    np.testing.assert_allclose(estimate, dense, rtol=0, atol=1e-11)
    assert (estimate < np.minimum(i0, i1) - 1e-6).sum() > 50  # many stops dip below both ends


@pytest.mark.parametrize(
    ("i0", "slope0", "i1", "duration", "expected"),
    [
        (0.05, 0.0, 0.04, 0.1, 0.04),  # no slope: monotone, the lower end
        (0.04, 0.0, 0.05, 0.1, 0.04),
        (0.05, -1.0, 0.05, 0.1, None),  # dips inside
        (0.05, 1.0, 0.03, 0.1, 0.03),  # rising first, ends lower
        (0.05, -0.2, 0.04, 0.1, 0.04),  # qa = 6 i0 + 3 m0 - 6 i1 = 0: the linear root, at x = 1
        (0.05, 0.0, 0.05, 0.1, 0.05),  # constant
    ],
)
def test_screen_hermite_minimum_cases(
    i0: float, slope0: float, i1: float, duration: float, expected: float | None
) -> None:
    value = float(hermite_minimum(np.array([i0]), np.array([slope0]), np.array([i1]), np.array([duration]))[0])
    reference = _dense_hermite_min(i0, slope0, i1, duration)
    assert value == pytest.approx(reference, abs=1e-11)
    if expected is not None:
        assert value == pytest.approx(expected, abs=CLOSE)
    else:
        assert value < min(i0, i1) - 1e-4


def test_screen_hermite_minimum_of_a_stop_that_does_not_move() -> None:
    value = hermite_minimum(np.array([0.05]), np.array([-1.0]), np.array([0.05]), np.array([0.0]))
    assert value.tolist() == [0.05]


def test_screen_hermite_minimum_keeps_nan_ends() -> None:
    value = hermite_minimum(
        np.array([np.nan, 0.05]), np.array([0.0, 0.0]), np.array([0.05, np.nan]), np.array([0.1, 0.1])
    )
    assert np.isnan(value).all()


def test_screen_needs_full_stop_margin_is_exact() -> None:
    i0, i1 = np.array([0.06]), np.array([0.04])
    margin = SCREEN_MARGIN_M + SCREEN_RELATIVE * np.abs(i0 - i1)  # as the screen computes it, to the last bit
    assert SCREEN_MARGIN_M == 2e-3 and SCREEN_RELATIVE == 0.5
    exactly = THRESHOLD_M + margin
    assert needs_full_stop(exactly, i0, i1, THRESHOLD_M).tolist() == [False]  # "comes within": strictly below
    just_inside = THRESHOLD_M + margin - 1e-9
    just_outside = THRESHOLD_M + margin + 1e-9
    assert needs_full_stop(just_inside, i0, i1, THRESHOLD_M).tolist() == [True]
    assert needs_full_stop(just_outside, i0, i1, THRESHOLD_M).tolist() == [False]
    assert needs_full_stop(just_outside, i1, i0, THRESHOLD_M).tolist() == [False]  # |i0 - i1| either way
    same = np.array([0.05])
    assert needs_full_stop(np.array([THRESHOLD_M + SCREEN_MARGIN_M - 1e-9]), same, same, THRESHOLD_M).tolist() == [True]
    assert needs_full_stop(np.array([THRESHOLD_M + SCREEN_MARGIN_M + 1e-9]), same, same, THRESHOLD_M).tolist() == [
        False
    ]


def test_screen_needs_full_stop_for_non_finite_estimates() -> None:
    estimate = np.array([np.nan, np.inf, -np.inf, 1.0])
    ends = np.full(4, 0.05)
    assert needs_full_stop(estimate, ends, ends, THRESHOLD_M).tolist() == [True, True, True, False]


# --- index/measure.py ----------------------------------------------------------------------------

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


# --- braking/closed_form.py: the constant-jerk phase helper ------------------------------------


@pytest.mark.parametrize(
    ("v", "a", "j", "t"),
    [
        (1.0, -2.0, 0.0, 1.0),  # constant deceleration through v = 0 at t = 0.5: a turning point
        (-1.0, 2.0, 0.0, 1.0),
        (1.0, -2.0, 0.0, 0.4),  # stops before the turning point
        (0.5, 0.0, 0.0, 1.0),  # constant velocity
        (0.3, 1.0, -8.0, 1.0),  # jerk phase with two turning points
        (-0.2, -0.5, 6.0, 0.9),
        (0.0, 0.0, 3.0, 0.5),
        (2.0, -1.0, 2.0, 0.2),  # no turning point inside
    ],
)
def test_closed_form_phase_tracks_the_farthest_points(v: float, a: float, j: float, t: float) -> None:
    from hexa_check.braking.closed_form import _phase

    tau = np.linspace(0.0, t, 400_001)
    x = 0.1 + v * tau + 0.5 * a * tau**2 + j * tau**3 / 6.0
    start_low, start_high = 0.1, 0.1
    x_end, v_end, a_end, low, high = _phase(0.1, v, a, j, t, start_low, start_high)
    assert x_end == pytest.approx(x[-1], abs=1e-12)
    assert v_end == pytest.approx(v + a * t + 0.5 * j * t * t, abs=1e-12)
    assert a_end == pytest.approx(a + j * t, abs=1e-12)
    assert low == pytest.approx(min(start_low, x.min()), abs=1e-9)
    assert high == pytest.approx(max(start_high, x.max()), abs=1e-9)


def test_closed_form_phase_keeps_earlier_extremes() -> None:
    from hexa_check.braking.closed_form import _phase

    _, _, _, low, high = _phase(0.0, 1.0, -2.0, 0.0, 1.0, -5.0, 7.0)
    assert (low, high) == (-5.0, 7.0)


def _ruckig_axis_stops(v0: np.ndarray, a0: np.ndarray, a_max: np.ndarray, j_max: np.ndarray) -> tuple[np.ndarray, ...]:
    """Ruckig's per-axis stop (velocity interface, Synchronization.No): durations, ends, extrema, each (N, 6)."""
    from hexa_check.braking.ruckig_stop import RuckigStopper
    from hexa_check.robot.model import AxisLimits

    stopper = RuckigStopper(AxisLimits(np.full(6, 1e3), a_max, j_max), "independent")
    rows = [stopper.calculate(np.zeros(6), v, a) for v, a in zip(v0, a0, strict=True)]
    return (
        np.array([t.independent_min_durations for t in rows]),
        np.array([t.at_time(t.duration)[0] for t in rows]),
        np.array([[e.min for e in t.position_extrema] for t in rows]),
        np.array([[e.max for e in t.position_extrema] for t in rows]),
    )


@pytest.mark.parametrize(
    ("a_max", "j_max", "states"),
    [
        # exact special states: at rest in velocity or acceleration, and unit values
        (62.8, 2094.0, [(1.0, 0.0), (0.0, 1.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (0.0, 0.0)]),
        # acceleration limits below 1 rad/s^2: a0 between a_max and 1 needs the brake pre-phase
        (0.5, 2.0, [(0.3, 0.7), (-0.3, 0.7), (0.3, -0.7), (0.0, 0.9), (2.0, 0.6), (-0.05, -0.55)]),
    ],
)
def test_closed_form_special_states_equal_ruckig(a_max: float, j_max: float, states: list[tuple[float, float]]) -> None:
    from hexa_check.braking.closed_form import independent_stops

    v0 = np.array([[v for v, _ in states]])
    a0 = np.array([[a for _, a in states]])
    limits = np.full(6, a_max), np.full(6, j_max)
    got = independent_stops(v0, a0, *limits)
    expected = _ruckig_axis_stops(v0, a0, *limits)
    for mine, reference in zip(got, expected, strict=True):
        np.testing.assert_allclose(mine, reference, rtol=0, atol=1e-10)
    assert got[0][0, 0] > 0.0 if states[0] != (0.0, 0.0) else got[0][0, 0] == 0.0
