"""The programmed motion against the motion limits: joint velocity, acceleration and jerk.

Every sample's joint velocity and acceleration (hexa_check.sampling) and the mean jerk of every
interval between check points, (q_ddot(t1) - q_ddot(t0)) / (t1 - t0), are compared with the
robot's motion limits. The mean jerk is at most the largest jerk over the interval, so a mean
beyond the limit is a real excess; it catches what each move's own timing cannot see, e.g. a
blend whose two moves' jerks add up in the overlap (hexa_check.timing.linear limits each move
alone).

The check points are at most ``MOTION_STEP_S`` apart whatever the controller rate: at 1 kHz
and above they are the samples themselves, on a slower robot every period is subdivided and the
programme evaluated there as well (hexa_check.sampling), so a velocity peak between two samples
0.5 s apart is not missed. Between two check points delta apart the velocity exceeds the larger
of its two values by at most J delta^2 / 8 while the jerk stays within its limit J (4e-5 of the
Hexa's velocity limit at 1 ms). ``samples`` steps have their own check between their rows
(hexa_check.timing.samples_motion); their points are left out here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.robot.model import AxisLimits

FloatArray = NDArray[np.float64]

MOTION_STEP_S = 1e-3  #: check points at most this far apart [s], whatever the controller rate
VELOCITY_TOL = 1e-6  #: relative tolerance on the velocity limit
RATE_TOL = 1e-3  #: relative tolerance on the acceleration and jerk limits (finite differences)
QUANTITIES = ("velocity", "acceleration", "jerk")  #: MotionExcess.kind indexes this


@dataclass(frozen=True)
class MotionExcess:
    """Which samples (N,) exceed a motion limit at the sample or at its check points up to the
    next sample (the mean jerk of an interval belongs to the point that starts it), and, for
    those samples only (``rows``, (M,), sorted), the worst excess: ``ratio`` |value| / limit
    divided by the quantity's tolerance (> 1; NaN where the joint rates cannot be evaluated, fail
    closed), ``kind`` indexing QUANTITIES, ``leg`` (0-based), the signed ``value`` [rad/s,
    rad/s^2, rad/s^3; m/s^k on prismatic legs] at ``time_s`` [s]. Only the samples over a limit
    keep their detail: a long programme within its limits holds one flag per sample."""

    over: NDArray[np.bool_]
    rows: NDArray[np.intp]
    ratio: FloatArray
    kind: NDArray[np.int8]
    leg: NDArray[np.int8]
    value: FloatArray
    time_s: FloatArray

    def _pick(self, start: int, end: int) -> int | None:
        """Index into ``rows`` of the worst excess of samples ``start`` .. ``end`` (inclusive), one
        whose rates cannot be evaluated first; None where none of them is over a limit."""
        a, b = np.searchsorted(self.rows, [start, end + 1])
        if a == b:
            return None
        unknown = np.isnan(self.ratio[a:b])
        return a + int(np.argmax(unknown) if unknown.any() else np.argmax(self.ratio[a:b]))

    def worst(self, start: int, end: int) -> int | None:
        """The sample of the worst excess among samples ``start`` .. ``end`` (inclusive), one whose
        rates cannot be evaluated first; None where none of them is over a limit."""
        k = self._pick(start, end)
        return None if k is None else int(self.rows[k])

    def text(self, start: int, end: int, limits: AxisLimits) -> str:
        """The worst excess of samples ``start`` .. ``end`` (inclusive), e.g. "leg 4 at -109530
        deg/s^3 jerk (limit 60000 deg/s^3) at t = 0.292 s"; rates that cannot be evaluated first."""
        k = self._pick(start, end)
        if k is None:
            return "joint rates beyond the motion limits"
        if np.isnan(self.ratio[k]):
            return f"joint rates cannot be evaluated at t = {self.time_s[k]:.3f} s (fail closed)"
        kind, leg = int(self.kind[k]), int(self.leg[k])
        limit = (limits.velocity, limits.acceleration, limits.jerk)[kind][leg]
        unit = limits.unit + ("/s", "/s^2", "/s^3")[kind]
        return (
            f"leg {leg + 1} at {figure(self.value[k] * limits.scale)} {unit} {QUANTITIES[kind]} "
            f"(limit {figure(limit * limits.scale)} {unit}) at t = {self.time_s[k]:.3f} s"
        )


def figure(value: float) -> str:
    """A rate or limit for a message: whole units from 100 up, else three significant digits
    (so 0.5 deg/s does not print as 0)."""
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.3g}"


def motion_excess(
    limits: AxisLimits,
    times: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    skipped: NDArray[np.bool_],
    owner: NDArray[np.intp] | None = None,
    jerk: bool = True,
) -> MotionExcess:
    """The worst motion-limit ratio per sample from check points at ``times`` (M,) [s] with joint
    ``velocity`` and ``acceleration`` (M, 6) [rad/s, rad/s^2]; ``skipped`` (M,): points checked elsewhere
    (samples steps); ``owner`` (M,), sorted, every sample present: the sample each point belongs
    to (None: the points are the samples); ``jerk``: check the mean jerks too (a joint log's
    rows: not; see hexa_check.log_certificate). Column by column: no (M, 6) temporaries."""
    m = times.size
    best = np.full(m, -np.inf)
    kind = np.zeros(m, dtype=np.int8)
    leg = np.zeros(m, dtype=np.int8)
    value = np.zeros(m)
    unknown = np.zeros(m, dtype=np.bool_)
    spans = np.diff(times)
    tolerance = (1.0 + VELOCITY_TOL, 1.0 + RATE_TOL, 1.0 + RATE_TOL)
    bounds = (limits.velocity, limits.acceleration, limits.jerk)
    with np.errstate(invalid="ignore", divide="ignore"):
        for i in range(velocity.shape[1]):
            mean_jerk = np.zeros(m)
            if m > 1 and jerk:
                mean_jerk[:-1] = np.diff(acceleration[:, i]) / spans
                mean_jerk[:-1][skipped[1:]] = 0.0  # an interval into a samples step: that step's own check
            for q, rate in enumerate((velocity[:, i], acceleration[:, i], mean_jerk)):
                ratio = np.abs(rate) / (bounds[q][i] * tolerance[q])
                unknown |= np.isnan(ratio)
                worse = ratio > best
                best[worse], kind[worse], leg[worse], value[worse] = ratio[worse], q, i, rate[worse]
    best[skipped], unknown[skipped] = 0.0, False
    best[unknown] = np.nan
    if owner is not None:  # per sample, its worst point
        worst = _worst_of_groups(best, np.searchsorted(owner, np.arange(int(owner[-1]) + 1)))
        best, kind, leg, value, times = best[worst], kind[worst], leg[worst], value[worst], times[worst]
    over = np.asarray(~(best <= 1.0), dtype=np.bool_)
    rows = np.flatnonzero(over)
    return MotionExcess(over, rows, best[rows], kind[rows], leg[rows], value[rows], times[rows])


def _worst_of_groups(ratio: FloatArray, starts: NDArray[np.intp]) -> NDArray[np.intp]:
    """Per group (points starts[g] .. starts[g + 1] - 1): the point of the largest ratio, a NaN first."""
    key = np.where(np.isnan(ratio), np.inf, ratio)
    ends = np.append(starts[1:], ratio.size)
    out = np.empty(starts.size, dtype=np.intp)
    for g, (a, b) in enumerate(zip(starts, ends, strict=True)):
        out[g] = a + int(np.argmax(key[a:b]))
    return out
