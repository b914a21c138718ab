"""A brute-force time-optimal path stop: the dense reference for the ``path`` stop model (tests only).

Independent of the product's construction (hexa_check.braking.path_stop): it reads only the
programmed path (``programme_poses``: the path's definition), the robot's IK and its braking
limits. The joint derivatives along the path q'(tau), q''(tau), q'''(tau) are central finite
differences of IK on a 10 kHz grid of programme time tau (not the sampled joint rates). The stop
is a time scaling tau(t) at ``DT`` = 1e-4 s (10 kHz): state (tau, sigma = dtau/dt, alpha =
dsigma/dt), path jerk beta constant over a step (exact cubic integration). Each step takes the
**most negative** beta such that

- every joint's braking jerk holds now: |q''' sigma^3 + 3 q'' sigma alpha + q' beta| <= J,
- the same jerk bound holds at the step's end with the same beta (q' can be tiny, beta then huge),
- every joint's braking acceleration holds at the next step: |q'' sigma^2 + q' alpha| <= A,
- the next state is still recoverable: ramping alpha back to 0 at the largest positive path
  jerk the joint jerk limits allow reaches alpha = 0 before sigma reaches 0 (no reversal),

found by bisection (``BISECTIONS`` halvings of the feasible jerk interval). That greedy
maximum deceleration is the time-optimal bang-bang stop (jerk down, ride the acceleration
limit, jerk back up) up to the grid. The stop ends when sigma and alpha reach 0 together, or
when tau reaches the next point where the programme rests anyway (the product's rule too).
Checked against the closed-form 1-DOF jerk-limited stop on a one-joint move (test_path_stop.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

DT = 1e-4  #: time step of the reference stop [s] (10 kHz)
GRID = 1e-4  #: finite-difference step along the path [s of tau]
BISECTIONS = 40  #: halvings of the feasible path-jerk interval per step
SPAN = 0.6  #: longest stretch of path a reference stop may cover [s of tau]
MAX_STEPS = 20_000  #: 2 s at 10 kHz: a stop that has not ended by then is a failure

OK, JERK_INFEASIBLE, STUCK, TABLE_OVERRUN, TOO_LONG, REVERSED = 0, 1, 2, 3, 4, 5


@njit(cache=True)
def _at(tau, grid0, h, table, out):  # type: ignore[no-untyped-def]
    """Linear interpolation of ``table`` (G, 18) = [q', q'', q'''] at tau into ``out``; False past the table."""
    x = (tau - grid0) / h
    i = int(math.floor(x))  # noqa: RUF046  (numba: an explicit integer)
    if i < 0 or i + 1 >= table.shape[0]:
        return False
    f = x - i
    for c in range(18):
        out[c] = (1.0 - f) * table[i, c] + f * table[i + 1, c]
    return True


@njit(cache=True)
def _beta_range(sigma, alpha, d, J):  # type: ignore[no-untyped-def]
    """(lowest, highest) path jerk the joints' jerk limits allow at this state (lowest > highest: none)."""
    lo, hi = -np.inf, np.inf
    for i in range(6):
        p, q2, q3 = d[i], d[6 + i], d[12 + i]
        c = q3 * sigma**3 + 3.0 * q2 * sigma * alpha
        if abs(p) < 1e-12:
            if abs(c) > J[i]:
                return np.inf, -np.inf
            continue
        b1, b2 = (-J[i] - c) / p, (J[i] - c) / p
        lo, hi = max(lo, min(b1, b2)), min(hi, max(b1, b2))
    return lo, hi


@njit(cache=True)
def _acc_ok(sigma, alpha, d, A):  # type: ignore[no-untyped-def]
    for i in range(6):  # noqa: SIM110  (numba: no generators)
        if abs(d[6 + i] * sigma * sigma + d[i] * alpha) > A[i] * (1.0 + 1e-12):
            return False
    return True


@njit(cache=True)
def _jerk_ok(sigma, alpha, beta, d, J):  # type: ignore[no-untyped-def]
    for i in range(6):
        if abs(d[12 + i] * sigma**3 + 3.0 * d[6 + i] * sigma * alpha + d[i] * beta) > J[i] * (1.0 + 1e-9):
            return False
    return True


@njit(cache=True)
def _step(tau, sigma, alpha, beta, dt):  # type: ignore[no-untyped-def]
    return (
        tau + sigma * dt + alpha * dt * dt / 2.0 + beta * dt**3 / 6.0,
        sigma + alpha * dt + beta * dt * dt / 2.0,
        alpha + beta * dt,
    )


@njit(cache=True)
def _narrow(tau, sigma, alpha, lo, hi, grid0, h, table, J, dt, scratch):  # type: ignore[no-untyped-def]
    """[lo, hi] narrowed to the path jerks whose end-of-step state keeps the same jerk bound."""
    for _ in range(8):
        nt, ns, na = _step(tau, sigma, alpha, lo, dt)
        if _at(nt, grid0, h, table, scratch):
            lo = max(lo, _beta_range(ns, na, scratch, J)[0])
        nt, ns, na = _step(tau, sigma, alpha, hi, dt)
        if _at(nt, grid0, h, table, scratch):
            hi = min(hi, _beta_range(ns, na, scratch, J)[1])
    return lo, hi


@njit(cache=True)
def _recoverable(tau, sigma, alpha, rest, grid0, h, table, J, dt, d):  # type: ignore[no-untyped-def]
    """Whether ramping alpha up to 0 at the largest allowed path jerk ends with sigma >= 0."""
    scratch = np.empty(18)
    for _ in range(MAX_STEPS):
        if alpha >= 0.0:
            return sigma >= 0.0
        if tau >= rest:
            return True
        if sigma < 0.0 or not _at(tau, grid0, h, table, d):
            return False
        lo, hi = _beta_range(sigma, alpha, d, J)
        lo, hi = _narrow(tau, sigma, alpha, lo, hi, grid0, h, table, J, dt, scratch)
        if lo > hi or hi <= 0.0:
            return False
        if alpha + hi * dt >= 0.0:  # alpha reaches 0 within this step
            f = -alpha / hi
            return sigma + alpha * f + hi * f * f / 2.0 >= 0.0
        tau, sigma, alpha = _step(tau, sigma, alpha, hi, dt)
    return False


@njit(cache=True)
def _reference_kernel(tau0, rest, grid0, h, table, A, J, dt, out_tau):  # type: ignore[no-untyped-def]
    """The greedy stop from (tau0, 1, 0): (duration [s], status, steps); tau at every step in out_tau."""
    d = np.empty(18)
    scratch = np.empty(18)
    tau, sigma, alpha, t = tau0, 1.0, 0.0, 0.0
    out_tau[0] = tau
    for n in range(1, MAX_STEPS):
        if not _at(tau, grid0, h, table, d):
            return t, TABLE_OVERRUN, n
        lo, hi = _beta_range(sigma, alpha, d, J)
        if lo > hi:
            return t, JERK_INFEASIBLE, n
        lo, hi = _narrow(tau, sigma, alpha, lo, hi, grid0, h, table, J, dt, scratch)
        if lo > hi:
            return t, JERK_INFEASIBLE, n
        # the most negative feasible jerk: bisection between lo (tried first) and hi
        beta = lo
        good = False
        for trial in range(2):
            b = lo if trial == 0 else hi
            nt, ns, na = _step(tau, sigma, alpha, b, dt)
            ok = _at(nt, grid0, h, table, scratch) and _acc_ok(ns, na, scratch, A) and _jerk_ok(ns, na, b, scratch, J)
            ok = ok and (nt >= rest or _recoverable(nt, ns, na, rest, grid0, h, table, J, dt, scratch))
            if ok:
                beta, good = b, True
                break
        if not good:
            return t, STUCK, n
        if beta != lo:
            bad = lo
            for _ in range(BISECTIONS):
                mid = 0.5 * (bad + beta)
                nt, ns, na = _step(tau, sigma, alpha, mid, dt)
                ok = (
                    _at(nt, grid0, h, table, scratch)
                    and _acc_ok(ns, na, scratch, A)
                    and _jerk_ok(ns, na, mid, scratch, J)
                )
                ok = ok and (nt >= rest or _recoverable(nt, ns, na, rest, grid0, h, table, J, dt, scratch))
                if ok:
                    beta = mid
                else:
                    bad = mid
        nt, ns, na = _step(tau, sigma, alpha, beta, dt)
        if alpha < 0.0 and alpha + beta * dt >= 0.0:  # alpha back to 0 within the step: the stop ends
            f = -alpha / beta
            s_end = sigma + alpha * f + beta * f * f / 2.0
            if s_end <= 1e-6:
                out_tau[n] = tau + sigma * f + alpha * f * f / 2.0 + beta * f**3 / 6.0
                return t + f, OK, n + 1
        if nt >= rest:  # the programme rests here anyway: the stop ends when tau gets there
            lo_f, hi_f = 0.0, dt
            for _ in range(60):
                m = 0.5 * (lo_f + hi_f)
                if _step(tau, sigma, alpha, beta, m)[0] < rest:
                    lo_f = m
                else:
                    hi_f = m
            out_tau[n] = rest
            return t + hi_f, OK, n + 1
        if ns < 0.0:
            return t, REVERSED, n
        tau, sigma, alpha, t = nt, ns, na, t + dt
        out_tau[n] = tau
    return t, TOO_LONG, MAX_STEPS


@dataclass(frozen=True)
class ReferenceStop:
    """A reference path stop: duration [s], tau at every 1e-4 s step [s], advance [s of tau],
    platform poses along it (M, 6) [m, rad], lowest I [m], straight-line distance [m], status."""

    duration_s: float
    tau: np.ndarray
    advance_s: float
    poses: np.ndarray
    index_min_m: float
    distance_m: float
    status: int


def derivative_table(samples, tau_from: float, tau_to: float, h: float = GRID):  # type: ignore[no-untyped-def]
    """(grid0, table (G, 18)): q', q'', q''' [rad/s, rad/s^2, rad/s^3] along the path by central
    differences of IK at programme times grid0 + g h; the grid covers [tau_from, tau_to]."""
    from hexa_check.braking.path_stop import programme_poses
    from hexa_check.kinematics.inverse import leg_limits

    g = int(math.ceil((tau_to - tau_from) / h)) + 1  # noqa: RUF046
    grid = tau_from + h * np.arange(-2, g + 2)
    q = leg_limits(samples.robot, programme_poses(samples, grid)).joints
    # the programme is at rest outside [0, duration]: programme_poses clamps there, as q does
    q1 = (q[3:-1] - q[1:-3]) / (2 * h)
    q2 = (q[3:-1] - 2 * q[2:-2] + q[1:-3]) / h**2
    q3 = (q[4:] - 2 * q[3:-1] + 2 * q[1:-3] - q[:-4]) / (2 * h**3)
    return float(grid[2]), np.ascontiguousarray(np.hstack([q1, q2, q3]))


def reference_stop(samples, k: int, rest: float) -> ReferenceStop:  # type: ignore[no-untyped-def]
    """The reference path stop from sample ``k`` (path speed 1, path acceleration 0), ending at the
    latest at programme time ``rest`` [s] where the programme rests."""
    from hexa_check.braking.path_stop import programme_poses
    from hexa_check.index.measure import index_with_status

    tau0 = float(samples.times[k])
    end = min(tau0 + SPAN, rest)
    grid0, table = derivative_table(samples, tau0, end + 2 * GRID)
    lim = samples.robot.braking_limits
    out_tau = np.empty(MAX_STEPS + 1)
    duration, status, steps = _reference_kernel(
        tau0, rest, grid0, GRID, table, np.asarray(lim.acceleration, float), np.asarray(lim.jerk, float), DT, out_tau
    )
    tau = out_tau[:steps].copy()
    poses = programme_poses(samples, tau)
    index, _ = index_with_status(samples.robot, poses)
    return ReferenceStop(
        duration_s=float(duration),
        tau=tau,
        advance_s=float(tau[-1] - tau0),
        poses=poses,
        index_min_m=float(np.min(index)),
        distance_m=float(np.linalg.norm(poses[-1, :3] - poses[0, :3])),
        status=int(status),
    )


def joint_limit_ratios(samples, tau: np.ndarray, dt: float = DT) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """Worst |qddot|/A and |qdddot|/J along joint setpoints IK(pose(tau_m)) every ``dt`` [s]
    (finite differences; the last, partial step left out)."""
    from hexa_check.braking.path_stop import programme_poses
    from hexa_check.kinematics.inverse import leg_limits

    if tau.size < 6:
        return 0.0, 0.0
    q = leg_limits(samples.robot, programme_poses(samples, tau[:-1])).joints
    lim = samples.robot.braking_limits
    acc = np.diff(q, 2, axis=0) / dt**2
    jerk = np.diff(q, 3, axis=0) / dt**3
    return float((np.abs(acc) / lim.acceleration).max()), float((np.abs(jerk) / lim.jerk).max())
