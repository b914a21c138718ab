"""Findings: maximal runs of unsafe samples, each with its cause, place in time and in the file."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.result import STOP_CLEAR, STOP_UNCERTIFIED, BrakingResult
from hexa_check.kinematics import kernels
from hexa_check.results import CAUSE_TEXT as CAUSE_TEXT  # re-exported: the result types live in results
from hexa_check.results import CAUSES, Cause, Finding, SafeTrip
from hexa_check.runs import true_runs
from hexa_check.sampling import SampledTrajectory

if TYPE_CHECKING:
    from hexa_check.path_certificate import PathCertificate

FloatArray = NDArray[np.float64]

MAX_EXPLAINED_STOPS = 32  #: stops of a braking run followed again to name the joint limit they leave


def find_segments(
    samples: SampledTrajectory,
    braking: BrakingResult,
    threshold_m: float,
    certificate: PathCertificate | None = None,
) -> list[Finding]:
    """All findings of a sampled trajectory, in time order.

    With ``certificate`` (hexa_check.certification), periods of the path that clear at their
    samples but whose proven bound does not are ``uncertified``, as are stops clear at every
    cycle but not proven clear between them.
    """
    status = samples.index_status
    evaluable = (status == kernels.STATUS_OK) | (status == kernels.STATUS_TRANSLATIONAL)
    with np.errstate(invalid="ignore"):
        flags: dict[str, NDArray[np.bool_]] = {
            "unreachable": ~evaluable,
            "joint_limit": evaluable & ~samples.limits.within_limits & (status == kernels.STATUS_OK),
            "index": evaluable & ~(samples.index >= threshold_m),
            # a programme's samples steps are left out of motion (their notes at the row: _timing_findings)
            "limits": samples.over_motion_limits,
            "braking": (braking.reason != STOP_CLEAR) & (braking.reason != STOP_UNCERTIFIED),
            "uncertified": braking.reason == STOP_UNCERTIFIED,
        }
    if certificate is not None:
        flags["uncertified"] = flags["uncertified"] | certificate.uncertified
    unsafe = np.zeros(samples.times.size, dtype=bool)
    for mask in flags.values():
        unsafe |= mask
    findings = [_finding(samples, braking, flags, threshold_m, a, b - 1, certificate) for a, b in true_runs(unsafe)]
    findings.extend(_timing_findings(samples, braking, threshold_m))
    return sorted(findings, key=lambda f: (f.start_s, CAUSES.index(f.cause)))


def responsible_step(samples: SampledTrajectory, sample: int) -> int:
    """The step whose motion led to ``sample``: a dip during a dwell, or at a step's very first
    sample, belongs to the move before it."""
    k = int(samples.step_of_sample[sample])
    pieces = samples.pieces
    while k > 0 and (pieces[k].step.kind == "dwell" or samples.times[sample] - pieces[k].start_s < samples.period_s):
        k -= 1
    return k


#: what fails on the path itself; a run is named after the one that fails first in it (ties: this
#: order, the order ``inspect`` judges one pose in), so a move that leaves its joint limits before
#: it leaves reach is a ``joint_limit`` finding
PATH_CAUSES = ("unreachable", "joint_limit", "index")


def run_cause(flags: dict[str, NDArray[np.bool_]], window: slice) -> str:
    """The cause of the run of unsafe samples ``window``: the path failure that comes first in it,
    else the first of CAUSES present (``limits`` before ``braking``)."""
    first = {c: int(np.argmax(flags[c][window])) for c in PATH_CAUSES if c in flags and flags[c][window].any()}
    if first:
        return min(first, key=lambda c: (first[c], PATH_CAUSES.index(c)))
    return next(c for c in CAUSES if c in flags and flags[c][window].any())


def _finding(
    samples: SampledTrajectory,
    braking: BrakingResult,
    flags: dict[str, NDArray[np.bool_]],
    threshold_m: float,
    start: int,
    end: int,
    certificate: PathCertificate | None = None,
) -> Finding:
    window = slice(start, end + 1)
    cause = run_cause(flags, window)
    index = samples.index[window]
    finite = np.isfinite(index)
    worst = start + int(np.nanargmin(index)) if finite.any() else start
    stop = braking.index_min[window]
    stop_finite = np.isfinite(stop)
    stop_worst = start + int(np.nanargmin(stop)) if stop_finite.any() else None
    steps = samples.step_of_sample[window]
    step_lines = [samples.trajectory.steps[s].line for s in np.unique(steps)]
    step_index = (
        responsible_step(samples, worst if cause == "index" else start)
        if cause in ("index", "uncertified")
        else int(samples.step_of_sample[start])
    )
    trip = start - 1 if start > 0 else None
    index_min = float(samples.index[worst]) if finite.any() else None
    message = _message(cause, samples, braking, flags, start, end, worst, stop_worst, trip, threshold_m)
    if cause == "uncertified":
        message = _uncertified_message(samples, braking, certificate, start, end, threshold_m)
    return Finding(
        cause=Cause(cause),
        start_s=float(samples.times[start]),
        end_s=float(samples.times[end]),
        start_sample=start,
        end_sample=end,
        start_pose=samples.poses[start].copy(),
        line=samples.trajectory.steps[step_index].line
        if samples.sample_lines is None
        else _log_line(samples, cause, start, end),
        step_index=step_index,
        lines=tuple(step_lines)
        if samples.sample_lines is None
        else (int(samples.sample_lines[start]), int(samples.sample_lines[end])),
        threshold_m=threshold_m,
        index_min=index_min,
        index_min_s=float(samples.times[worst]) if finite.any() else None,
        stop_index_min=float(braking.index_min[stop_worst]) if stop_worst is not None else None,
        stop_index_min_from_s=float(samples.times[stop_worst]) if stop_worst is not None else None,
        safe_trip=None
        if trip is None
        else SafeTrip(
            float(samples.times[trip]),
            float(braking.duration_s[trip]),
            float(braking.distance_m[trip]),
            braking.end_poses[trip].copy(),
        ),
        message=message,
        step_name=samples.trajectory.steps[step_index].name,
    )


def _message(
    cause: str,
    samples: SampledTrajectory,
    braking: BrakingResult,
    flags: dict[str, NDArray[np.bool_]],
    start: int,
    end: int,
    worst: int,
    stop_worst: int | None,
    trip: int | None,
    threshold_m: float,
) -> str:
    from hexa_check.limit_text import reach_text, worst_excess

    t = samples.times
    window = slice(start, end + 1)
    if cause == "index":
        text = f"I falls to {samples.index[worst]:.4f} m at t = {t[worst]:.3f} s (stop threshold {threshold_m:.3f} m)"
    elif cause == "braking":
        text = f"path stays above {threshold_m:.3f} m, but {_stop_text(samples, braking, start, end, stop_worst)}"
    elif cause == "unreachable":
        k = start + int(np.argmax(flags["unreachable"][window]))
        why = reach_text(samples.robot, samples.poses[k], int(samples.index_status[k]))
        text = f"pose at t = {t[k]:.3f} s cannot be reached by every leg: {why}"
    elif cause == "joint_limit":
        k = start + int(np.argmax(flags["joint_limit"][window]))
        excess = worst_excess(samples.robot, samples.limits, np.array([k]))
        margin = samples.limits.take(np.array([k])).joint_margin[0]
        if excess is not None:
            text = f"at t = {t[k]:.3f} s a joint leaves its limits (leg {excess.leg + 1}): {excess.text(leg=False)}"
        elif np.isfinite(margin).any():
            text = f"at t = {t[k]:.3f} s a joint leaves its limits (leg {int(np.nanargmin(margin)) + 1})"
        else:
            text = f"joint limits left at t = {t[k]:.3f} s"
        if flags["unreachable"][window].any():
            u = start + int(np.argmax(flags["unreachable"][window]))
            text += f"; from t = {t[u]:.3f} s the pose cannot be reached by every leg"
    else:
        text = _over_limits_text(samples, start, end)
    if trip is not None and cause in ("index", "braking"):
        stop_ms, stop_mm = braking.duration_s[trip] * 1e3, braking.distance_m[trip] * 1e3
        text += f"; latest safe trip at t = {t[trip]:.3f} s (stop {stop_ms:.0f} ms, {stop_mm:.1f} mm)"
    return text


def _uncertified_message(
    samples: SampledTrajectory,
    braking: BrakingResult,
    certificate: PathCertificate | None,
    start: int,
    end: int,
    threshold_m: float,
) -> str:
    """What is not proven in an ``uncertified`` run, with the proven bound."""
    t = samples.times
    from hexa_check.index.bounds import certifiable

    if not certifiable(samples.robot):
        return (
            f"every sample and every stop cycle from t = {t[start]:.3f} s to {t[end]:.3f} s clears the stop "
            f"threshold {threshold_m:.3f} m and the limits, but hexa-check has no proven bound between samples "
            f"for {samples.robot.architecture} robots yet (docs/certified_bounds.md): not certified, so not safe"
        )
    window = slice(start, end + 1)
    stops = np.flatnonzero(braking.reason[window] == STOP_UNCERTIFIED) + start
    if stops.size:
        k = int(stops[np.argmin(braking.index_bound[stops])])
        proven = braking.index_bound[k]
        what = f"proven only above I = {proven:.4f} m" if np.isfinite(proven) else "not proven clear"
        return (
            f"a stop from t = {t[k]:.3f} s clears the stop threshold {threshold_m:.3f} m at every cycle, "
            f"but between cycles it is {what} (or a passive cone is not proven clear)"
        )
    text = (
        f"every sample from t = {t[start]:.3f} s to {t[end]:.3f} s clears the stop threshold "
        f"{threshold_m:.3f} m and the joint limits, but between samples"
    )
    if certificate is None or certificate.index_bound.size == 0:
        return text + " they are not proven clear"
    first = min(start, certificate.index_bound.size - 1)
    periods = slice(first, max(end, first + 1))
    proven = float(np.min(certificate.index_bound[periods]))
    if proven < threshold_m:
        rate = f"(controller rate {samples.rate_hz:g} Hz)"
        if not np.isfinite(proven):
            return text + f" no lower bound of I could be proven {rate}"
        return text + f" I is proven only above I = {proven:.4f} m {rate}"
    return text + " a joint limit or passive cone is not proven clear"


def _stop_text(samples: SampledTrajectory, braking: BrakingResult, start: int, end: int, stop_worst: int | None) -> str:
    """What the failing stops of a braking run do: reach a low index, leave a joint limit (which
    joint, by how much), leave what direct kinematics can resolve, or cannot be built within the
    braking limits (path stops)."""
    from hexa_check.braking.result import STOP_INDEX, STOP_JOINT_LIMIT, STOP_NO_STOP

    t = samples.times
    reason = braking.reason[start : end + 1]
    if (reason == STOP_NO_STOP).any() and not (reason == STOP_INDEX).any():
        k = start + int(np.argmax(reason == STOP_NO_STOP))
        text = f"no path stop from t = {t[k]:.3f} s is proven within the braking limits (velocity, acceleration, jerk)"
        if samples.period_s > 1e-3 * (1 + 1e-9):  # the construction widens the joint rates by one period
            text += f"; its bounds widen the programme's joint rates by a {samples.period_s * 1e3:.3g} ms period"
        return text
    if (reason == STOP_INDEX).any() or not (reason == STOP_JOINT_LIMIT).any():
        low = np.where(reason == STOP_INDEX, braking.index_min[start : end + 1], np.nan)
        k = start + int(np.nanargmin(low)) if np.isfinite(low).any() else (start if stop_worst is None else stop_worst)
        reached = braking.index_min[k]
        what = f"reaches I = {reached:.4f} m" if np.isfinite(reached) else "cannot be resolved"
        return f"a stop from t = {t[k]:.3f} s {what}"
    from hexa_check.braking.explain import stop_excess

    failing = start + np.flatnonzero(reason == STOP_JOINT_LIMIT)
    if failing.size > MAX_EXPLAINED_STOPS:  # the furthest excursion among evenly spread stops
        failing = failing[np.linspace(0, failing.size - 1, MAX_EXPLAINED_STOPS).round().astype(np.intp)]
    begins = np.arange(samples.times.size) if braking.stop_start is None else braking.stop_start
    explained = [  # the stop tripped at k begins at begins[k] (reaction time); every model checked
        (int(k), stop_excess(samples, model, int(begins[k]))) for k in failing for model in braking.model.split("+")
    ]
    found = [(k, e) for k, e in explained if e is not None]
    if not found:
        return f"a stop from t = {t[failing[0]]:.3f} s leaves the joint limits"
    trip, (excess, into) = max(found, key=lambda item: item[1][0].excess_rad)
    return f"a stop from t = {t[trip]:.3f} s leaves the joint limits {into * 1e3:.0f} ms into it: {excess.text()}"


def _over_limits_text(samples: SampledTrajectory, start: int, end: int) -> str:
    """The worst joint rate of a ``limits`` run: which leg, velocity, acceleration or jerk, value
    and limit (hexa_check.motion_limits)."""
    return samples.motion.text(start, end, samples.robot.motion_limits)


def _log_line(samples: SampledTrajectory, cause: str, start: int, end: int) -> int:
    """A joint log's line for a run: the row of the worst rate of a ``limits`` run, else the first row."""
    assert samples.sample_lines is not None
    row = samples.motion.worst(start, end) if cause == "limits" else None
    return int(samples.sample_lines[start if row is None else row])


def plain_finding(
    cause: str,
    times: FloatArray,
    poses: FloatArray,
    start: int,
    end: int,
    line: int,
    step_index: int,
    threshold_m: float,
    message: str,
    index: FloatArray | None = None,
    file: str | None = None,
    step_name: str | None = None,
) -> Finding:
    """A finding that is not a braking-aware run (timing, torque): no trip or stop figures."""
    low, low_s = None, None
    if index is not None:
        window = index[start : end + 1]
        if np.isfinite(window).any():
            worst = start + int(np.nanargmin(window))
            low, low_s = float(index[worst]), float(times[worst])
    return Finding(
        cause=Cause(cause),
        start_s=float(times[start]),
        end_s=float(times[end]),
        start_sample=start,
        end_sample=end,
        start_pose=poses[start].copy(),
        line=line,
        step_index=step_index,
        lines=(line,),
        threshold_m=threshold_m,
        index_min=low,
        index_min_s=low_s,
        stop_index_min=None,
        stop_index_min_from_s=None,
        safe_trip=None,
        message=message,
        file=file,
        step_name=step_name,
    )


def _timing_findings(samples: SampledTrajectory, braking: BrakingResult, threshold_m: float) -> list[Finding]:
    """One ``limits`` finding per step the robot cannot follow as written (or per note's span);
    a samples path out of reach between rows is ``unreachable``."""
    out = []
    times = samples.times
    status = samples.index_status
    reported = (status != kernels.STATUS_OK) & (status != kernels.STATUS_TRANSLATIONAL)  # "unreachable" runs
    for note in samples.limit_notes:
        if note.from_s is not None and note.to_s is not None and times.size:
            first = min(int(np.searchsorted(times, note.from_s, side="left")), times.size - 1)
            last = max(first, int(np.searchsorted(times, note.to_s, side="right")) - 1)
            rows = np.arange(first, last + 1)
        else:
            rows = np.flatnonzero(samples.step_of_sample == note.step_index)
        if note.cause == "unreachable" and reported[rows].any():
            continue  # the sampled check reports these poses already
        if rows.size:
            out.append(
                plain_finding(
                    note.cause,
                    samples.times,
                    samples.poses,
                    int(rows[0]),
                    int(rows[-1]),
                    note.line,
                    note.step_index,
                    threshold_m,
                    note.message,
                    samples.index,
                    note.file,
                    samples.trajectory.steps[note.step_index].name,
                )
            )
    return out
