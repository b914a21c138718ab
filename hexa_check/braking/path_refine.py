"""A tighter path stop: the same jerk-limited profile of tau, proven phase by phase (issue 13).

``hexa_check.braking.path_stop`` bounds q', q'', q''' over the whole braking window and lets
sigma, alpha, beta take any value of their whole-stop ranges (sigma in [0, 1], alpha in [-a, 0],
|beta| <= b) together. That is loose where the programme itself accelerates hard or jerks
(the start of a move, a blend, a deceleration): its q'' and q''' enter at sigma = 1 for the
whole stop, though sigma falls as the stop goes on. Here a candidate profile (a, b) (the same
closed-form stop of tau: jerk -b, plateau -a, jerk +b) is **verified** instead: each phase is
split into ``PARTS`` equal pieces of time; over each piece

- tau runs over [tau0 + x(t_a), tau0 + x(t_b)]: the signed bounds [lo, hi] of q', q'', q'''
  are taken over the samples covering it, widened by one sample on each side and by the
  mean-value slack (h |q''|, h |q'''|), as path_stop.py does;
- sigma lies in [sigma(t_b), sigma(t_a)] and alpha between its values at the ends (alpha is
  monotone within a phase), beta is the phase's constant (-b, 0 or +b);
- interval arithmetic on qddot = q'' sigma^2 + q' alpha and qdddot = q''' sigma^3 +
  3 q'' sigma alpha + q' beta (docs/domain.md, "Path stop") must stay within the braking
  acceleration and jerk, and |q' sigma| within the braking velocity.

A verified profile keeps every joint's limits over the whole stop, on the same footing as the
whole-window rule (the same sampled bounds and widening, over shorter stretches, with the
sign and the size of sigma, alpha, beta on each piece). Which samples: those whose
whole-window stop is more than ``REFINE_ABOVE`` times the stop their own joint speeds alone
would allow (little to gain elsewhere). The search: coordinate steps in (log a, log b) from
the whole-window (a, b) (``SEARCH_STEPS`` verifications at most); then, if the best is still
``SCALE_ABOVE`` times the speed-only stop, that stop slowed down in time (a0 f, b0 f^2) down
a ladder of ``SCALE_STEPS`` rungs. A candidate replaces the stop only if it is shorter and
verified, so the search's choices never weaken the proof; the stop can only get shorter.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from hexa_check.braking.path_profile import advance as _advance
from hexa_check.braking.path_profile import stop_profile as _stop_profile
from hexa_check.kinematics.kernels import _FAST

FloatArray = NDArray[np.float64]

PARTS = 2  #: pieces of time each phase of a candidate is verified in
SEARCH_STEPS = 12  #: verifications per sample at most
FIRST_STEP = 4.0  #: first factor of the coordinate search; it halves (in log) down to MIN_STEP
MIN_STEP = 1.15
SCALE_ABOVE = 3.0  #: still this much longer than the speed-only stop: try it slowed down in time
SCALE_STEPS = 8  #: rungs of that ladder (f = 0.98, 0.96, 0.92, ... 0.07)
REFINE_ABOVE = 1.5  #: stops longer than this times the sample's speed-only stop are refined
MEMO = 39  #: kept_piece_proof's scratch: the sample range (2), the joints bounded so far, 6 bounds per joint


@njit(cache=True, fastmath=_FAST)
def _mul(a_lo, a_hi, b_lo, b_hi):
    """Interval product [a_lo, a_hi] * [b_lo, b_hi]."""
    p1, p2, p3, p4 = a_lo * b_lo, a_lo * b_hi, a_hi * b_lo, a_hi * b_hi
    return min(min(p1, p2), min(p3, p4)), max(max(p1, p2), max(p3, p4))


@njit(cache=True, fastmath=_FAST)
def _sample_at(times, t, start):
    """The last sample index at or before time t, searching forward from ``start``."""
    n = times.shape[0]
    i = start
    while i + 1 < n and times[i + 1] <= t:
        i += 1
    return i


@njit(cache=True, fastmath=_FAST, inline="always")
def _widened_bounds(lo, hi, i, n, h, qd, qdd, jerk):
    """Joint i's signed bounds (p_lo, p_hi, q_lo, q_hi, r_lo, r_hi) of its sampled rate,
    acceleration and mean period jerk over the samples lo .. hi of ``n``, widened over a sampling
    period ``h`` [s] (see the module's docstring)."""
    p_lo, p_hi = np.inf, -np.inf
    q_lo, q_hi = np.inf, -np.inf
    r_lo, r_hi = np.inf, -np.inf
    for m in range(lo, hi + 1):
        p_lo, p_hi = min(p_lo, qd[m, i]), max(p_hi, qd[m, i])
        q_lo, q_hi = min(q_lo, qdd[m, i]), max(q_hi, qdd[m, i])
    # the nominal jerk: the mean jerks of the periods next to these samples
    for m in range(max(lo - 1, 0), min(hi, n - 2) + 1):
        r_lo, r_hi = min(r_lo, jerk[m, i]), max(r_hi, jerk[m, i])
    if n < 2:
        r_lo, r_hi = 0.0, 0.0
    r_abs = max(abs(r_lo), abs(r_hi))
    q_abs = max(abs(q_lo), abs(q_hi)) + h * r_abs
    return p_lo - h * q_abs, p_hi + h * q_abs, q_lo - h * r_abs, q_hi + h * r_abs, r_lo, r_hi


@njit(cache=True, fastmath=_FAST, inline="always")
def _joint_keeps_limits(p_lo, p_hi, q_lo, q_hi, r_lo, r_hi, s_lo, s_hi, al_lo, al_hi, sa_lo, sa_hi, beta, a, j, v):
    """Whether a joint with those bounds keeps its braking velocity ``v``, acceleration ``a`` and
    jerk ``j`` while sigma, alpha and sigma alpha lie in their intervals and the path jerk is
    ``beta`` (interval arithmetic)."""
    if max(abs(p_lo), abs(p_hi)) * s_hi > v:
        return False
    c_lo, c_hi = _mul(q_lo, q_hi, s_lo * s_lo, s_hi * s_hi)
    d_lo, d_hi = _mul(p_lo, p_hi, al_lo, al_hi)
    if c_lo + d_lo < -a or c_hi + d_hi > a:
        return False
    e_lo, e_hi = _mul(r_lo, r_hi, s_lo**3, s_hi**3)
    f_lo, f_hi = _mul(3.0 * q_lo, 3.0 * q_hi, sa_lo, sa_hi)
    g_lo, g_hi = _mul(p_lo, p_hi, beta, beta)
    return not (e_lo + f_lo + g_lo < -j or e_hi + f_hi + g_hi > j)


@njit(cache=True, fastmath=_FAST)
def piece_proof(tau0, xa, xb, s_lo, s_hi, al_lo, al_hi, beta, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim):
    """(proven, cursor): whether every joint keeps its braking velocity, acceleration and jerk
    while tau runs over [tau0 + xa, tau0 + xb] [s] with sigma in [s_lo, s_hi], alpha in
    [al_lo, al_hi] [1/s] and path jerk ``beta`` [1/s^2] (interval arithmetic over the sampled
    bounds, see the module's docstring). ``cursor``: a sample index at or before tau0 + xa to
    search from; returned advanced to the piece's first sample (for the next, later piece)."""
    n = times.shape[0]
    h = times[1] - times[0] if n > 1 else 1.0
    lo = _sample_at(times, tau0 + xa, cursor)
    cursor = lo
    hi = _sample_at(times, tau0 + xb, lo)
    lo = max(lo - 1, 0)
    hi = min(hi + 2, n - 1)  # the sample at or after the piece's end, and one more
    sa_lo, sa_hi = _mul(s_lo, s_hi, al_lo, al_hi)
    for i in range(6):
        p_lo, p_hi, q_lo, q_hi, r_lo, r_hi = _widened_bounds(lo, hi, i, n, h, qd, qdd, jerk)
        if not _joint_keeps_limits(
            p_lo, p_hi, q_lo, q_hi, r_lo, r_hi, s_lo, s_hi, al_lo, al_hi, sa_lo, sa_hi, beta,
            a_lim[i], j_lim[i], v_lim[i],
        ):  # fmt: skip
            return False, cursor
    return True, cursor


@njit(cache=True, fastmath=_FAST, inline="always")
def kept_piece_proof(
    tau0, xa, xb, s_lo, s_hi, al_lo, al_hi, beta, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
):
    """piece_proof (the same bounds and interval arithmetic), keeping the joints' bounds over its
    sample range in ``memo`` (MEMO,), the calling thread's scratch: the piecewise search's
    bisections prove many pieces over the same samples and bound them once (joint by joint: a
    proof that fails at a joint leaves the later joints to the next proof over these samples);
    another sample range overwrites it. Inlined into its callers: a call with its seven array
    arguments costs more than the proof. tests/test_path_proof_memo.py checks both decide alike
    (stage 2 keeps piece_proof: its proofs are one-off, and the memo would only cost there)."""
    n = times.shape[0]
    h = times[1] - times[0] if n > 1 else 1.0
    lo = _sample_at(times, tau0 + xa, cursor)
    cursor = lo
    hi = _sample_at(times, tau0 + xb, lo)
    lo = max(lo - 1, 0)
    hi = min(hi + 2, n - 1)  # the sample at or after the piece's end, and one more
    if not (memo[0] == lo and memo[1] == hi):  # another sample range: no joint's bounds yet
        memo[0], memo[1], memo[2] = lo, hi, 0
    sa_lo, sa_hi = _mul(s_lo, s_hi, al_lo, al_hi)
    for i in range(6):
        at = 3 + 6 * i
        if i < memo[2]:  # this joint's bounds over these samples, from an earlier proof
            p_lo, p_hi, q_lo = memo[at], memo[at + 1], memo[at + 2]
            q_hi, r_lo, r_hi = memo[at + 3], memo[at + 4], memo[at + 5]
        else:  # the signed bounds over the samples, widened (joint by joint: a failing proof stops early)
            p_lo, p_hi, q_lo, q_hi, r_lo, r_hi = _widened_bounds(lo, hi, i, n, h, qd, qdd, jerk)
            memo[at], memo[at + 1], memo[at + 2] = p_lo, p_hi, q_lo
            memo[at + 3], memo[at + 4], memo[at + 5] = q_hi, r_lo, r_hi
            memo[2] = i + 1
        if not _joint_keeps_limits(
            p_lo, p_hi, q_lo, q_hi, r_lo, r_hi, s_lo, s_hi, al_lo, al_hi, sa_lo, sa_hi, beta,
            a_lim[i], j_lim[i], v_lim[i],
        ):  # fmt: skip
            return False, cursor
    return True, cursor


@njit(cache=True, fastmath=_FAST)
def verify_profile(k, a, b, clip, times, qd, qdd, jerk, a_lim, j_lim, v_lim):
    """Whether the stop of tau from sample k with path limits (a, b), ended at path advance
    ``clip`` [s of tau] at the latest, keeps every joint's braking limits (piecewise proof).
    ``jerk`` (N-1, 6) [rad/s^3]: the nominal mean jerk of each sampling period."""
    t1, t2, t3, _peak = _stop_profile(a, b)
    tau0 = times[k]
    cursor = max(k - 1, 0)
    start = 0.0
    for phase in range(3):
        length = t1 if phase == 0 else (t2 if phase == 1 else t3)
        beta = -b if phase == 0 else (0.0 if phase == 1 else b)
        if length <= 0.0:
            continue
        for part in range(PARTS):
            ta = start + length * part / PARTS
            tb = start + length * (part + 1) / PARTS
            xa, sa, aa = _advance(ta, a, b)
            if xa >= clip:
                return True  # the programme rests from here on: the stop has ended
            xb, sb, ab = _advance(tb, a, b)
            xb = min(xb, clip)
            ok, cursor = piece_proof(
                tau0, xa, xb, sb, sa, min(aa, ab), max(aa, ab), beta, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim
            )
            if not ok:
                return False
        start += length
    return True


@njit(cache=True, fastmath=_FAST)
def _clipped(a, b, clip):
    """(duration [s], advance [s of tau]) of the profile (a, b), ended where tau has advanced ``clip``."""
    t1, t2, t3, _ = _stop_profile(a, b)
    total = t1 + t2 + t3
    full = _advance(total, a, b)[0]
    if full <= clip:
        return total, full
    lo, hi = 0.0, total
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if _advance(mid, a, b)[0] < clip:
            lo = mid
        else:
            hi = mid
    return hi, clip


@njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)
def refine_kernel(rows, times, qd, qdd, jerk, rest_after, a_lim, j_lim, v_lim, io_a, io_b, io_duration, io_advance):
    """Per sample k of ``rows`` with a finite stop: a shorter verified profile, in place."""
    for k in rows:
        if not (np.isfinite(io_duration[k]) and io_duration[k] > 0.0):
            continue
        # the stop the sample's own joint speeds alone would allow (no q'', q'''): a stop within
        # REFINE_ABOVE of it is left as it is (little to gain, and most samples are so)
        a0, b0, t_speed = np.inf, np.inf, 0.0
        for i in range(6):
            if qd[k, i] != 0.0:
                a0 = min(a0, a_lim[i] / abs(qd[k, i]))
                b0 = min(b0, j_lim[i] / abs(qd[k, i]))
        if np.isfinite(a0) and np.isfinite(b0):
            t1, t2, t3, _ = _stop_profile(a0, b0)
            t_speed = t1 + t2 + t3
            if io_duration[k] <= REFINE_ABOVE * t_speed:
                continue
        clip = rest_after[k] - times[k]
        best_a, best_b, best_t = io_a[k], io_b[k], io_duration[k]
        best_x = io_advance[k]
        tries = 0
        # coordinate steps in (log a, log b) from the construction's (a, b)
        step = FIRST_STEP
        while step >= MIN_STEP and tries < SEARCH_STEPS:
            moved = False
            for move in range(3):
                if move == 0:  # the same shape, faster (time scaling)
                    ca, cb = best_a * step, best_b * step * step
                elif move == 1:
                    ca, cb = best_a * step, best_b
                else:
                    ca, cb = best_a, best_b * step
                duration, advance = _clipped(ca, cb, clip)
                if not duration < best_t * (1.0 - 1e-9):
                    continue
                tries += 1
                if verify_profile(k, ca, cb, clip, times, qd, qdd, jerk, a_lim, j_lim, v_lim):
                    best_a, best_b, best_t, best_x = ca, cb, duration, advance
                    moved = True
                    break
                if tries >= SEARCH_STEPS:
                    break
            if not moved:
                step = math.sqrt(step)
        if best_t > SCALE_ABOVE * t_speed:
            # still far from the speed-only stop (the construction's window ran on into a hard
            # stretch, e.g. a blend): the speed-only profile slowed down in time (a0 f, b0 f^2,
            # duration / f), from f = 0.98 down a geometric ladder; the first verified one
            f = 0.98
            for _ in range(SCALE_STEPS):
                ca, cb = a0 * f, b0 * f * f
                duration, advance = _clipped(ca, cb, clip)
                if not duration < best_t:
                    break
                if verify_profile(k, ca, cb, clip, times, qd, qdd, jerk, a_lim, j_lim, v_lim):
                    best_a, best_b, best_t, best_x = ca, cb, duration, advance
                    break
                f *= f
        io_a[k], io_b[k], io_duration[k], io_advance[k] = best_a, best_b, best_t, best_x


def period_jerks(times: FloatArray, qdd: FloatArray) -> FloatArray:
    """The nominal mean jerk of each sampling period (N-1, 6) [rad/s^3] (differences of the sampled
    joint acceleration); (1, 6) zeros for a single sample."""
    if times.size < 2:
        return np.zeros((1, qdd.shape[1]))
    return np.ascontiguousarray(np.diff(qdd, axis=0) / np.diff(times)[:, None])
