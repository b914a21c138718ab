"""findings.py: findings built from hand-set index, status and stop arrays on a real sampled programme.

Pinned by exact values for mutation testing (``make mutation``, docs/mutation.md); moved from
test_mutation_targets.py. Quick, also with NUMBA_DISABLE_JIT=1.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.check import STOP_CLEAR, STOP_INDEX, check_braking
from hexa_check.findings import CAUSE_TEXT, CAUSES, find_segments, responsible_step
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import LegLimits
from hexa_check.motion_limits import motion_excess
from hexa_check.robot.model import Robot
from hexa_check.sampling import LimitNote, sample_trajectory
from hexa_check.trajectory import load_trajectory

THRESHOLD_M = 0.029
CLOSE = 1e-12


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
        limits=_with_margin(replace(samples.limits, within_limits=np.ones(n, dtype=bool)), np.full((n, 6), 0.5)),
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


def _with_margin(limits: LegLimits, margin: np.ndarray) -> LegLimits:
    """``limits`` whose joint_margin is ``margin`` (to rounding; NaN kept): per-row joint limits
    around the joints (0.5 rad below, ``margin`` above), the joints themselves unchanged."""
    return replace(limits, joint_lower=limits.joints - 0.5, joint_upper=limits.joints + margin)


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
    changed = replace(samples, limits=_with_margin(replace(samples.limits, within_limits=within), margin))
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
    skipped = np.zeros(samples.times.size, dtype=bool)
    motion = motion_excess(samples.robot.motion_limits, samples.times, velocity, samples.joint_acceleration, skipped)
    (finding,) = find_segments(replace(samples, joint_velocity=velocity, motion=motion), braking, THRESHOLD_M)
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
    changed = replace(samples, limits=_with_margin(replace(samples.limits, within_limits=within), margin))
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


@pytest.mark.parametrize(
    ("bound", "says"), [(0.0281, "I is proven only above I = 0.0281 m"), (-np.inf, "no lower bound of I")]
)
def test_findings_uncertified_period_says_what_is_proven(base, bound: float, says: str) -> None:  # type: ignore[no-untyped-def]
    """An uncertified stretch of path names its proven bound, or says there is none (it read
    "proven only above no bound" when the bound was -inf)."""
    from hexa_check.path_certificate import PathCertificate

    samples, braking = base
    n = samples.times.size
    index_bound = np.full(n - 1, 0.05)
    index_bound[5:8] = bound
    uncertified = np.zeros(n, dtype=np.bool_)
    uncertified[5:9] = True
    certificate = PathCertificate(index_bound, np.full(n - 1, 0.1), np.full(n - 1, 0.1), uncertified)
    (finding,) = find_segments(samples, braking, THRESHOLD_M, certificate)
    assert finding.cause == "uncertified"
    assert says in finding.message
    assert "no bound" not in finding.message
