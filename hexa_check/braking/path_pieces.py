"""Stage 3 of the path stop: a path jerk that changes during the stop, every piece proven (issue 13).

Stages 1 and 2 (hexa_check.braking.path_stop, hexa_check.braking.path_refine) brake tau with one
constant pair (a, b) for the whole stop. Where a blend superposes two moves' jerk (|q'''| near
the braking jerk while a joint reverses) no constant pair is both fast and proven: at sigma = 1
the programme's own q''' leaves almost no jerk budget for the path jerk beta, and the budget
grows as sigma falls (q''' enters as q''' sigma^3). Here the stop is built **piece by piece**,
as the brute-force reference does (tests/path_reference.py), with path_refine's proof on every
piece:

- pieces of ``delta`` = max(speed-only stop, slowest axis's own stop) / ``PIECES`` [s], each
  with a constant beta, so (x, sigma, alpha) follow the exact cubic; alpha stays <= 0, so over
  a piece sigma falls monotonically and alpha is linear (both between their end values);
- a piece is **proven** (``_proven``: path_refine.kept_piece_proof, interval arithmetic on the
  signed sampled bounds of q', q'', q''' over the stretch of path it covers, widened as in
  stage 2) when every joint's braking velocity, acceleration (+-A) and jerk (+-J) hold over its
  whole continuous time;
- each piece takes the most negative beta (bisection) that is proven **and** from whose end
  alpha can still be brought back to 0 before sigma reverses (``_way_back``: pieces with the
  most positive proven beta); the first piece of that way back is known to be both, so the
  greedy never gets stuck: where nothing more negative passes, it follows the way back;
- the stop ends (``_ending``) as soon as a proven end takes at most ``END_WITHIN`` pieces: the
  constant jerk r = alpha^2 / (2 sigma) that brings alpha and sigma to 0 together, or from
  alpha = 0 the closed-form stop at b0 2^-i; or where tau reaches the point where the
  programme rests (``clip``), as in the other stages.

Only proven pieces are kept, so the stop keeps every joint's braking limits over its whole
continuous time like stage 2's; it replaces stage 2's only where it is shorter (the search
gives up once it cannot be). Which samples: those whose stage-2 stop is more than
``PIECES_ABOVE`` times the slowest axis's own time-optimal stop from the same state (no path
stop is shorter). Cost: candidates run in blocks of ``BLOCK`` (one thread each, so the result
does not depend on the thread count); within a block the stop of the sample after a stop
first tries that stop slowed or sped up in time (``WARM``: sigma(f t), beta f^2, lengths / f),
proven piece by piece again; it is searched when none passes or is shorter than stage 2's,
and every ``SEARCH_EVERY`` candidates.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hexa_check.braking.path_profile import stop_profile as _stop_profile
from hexa_check.braking.path_refine import MEMO, _sample_at, kept_piece_proof
from hexa_check.kinematics.kernels import _FAST

PIECES = 10  #: pieces per speed-only stop duration (the piece length)
WIDTH = 64  #: pieces per stop at most (its end's two included): beyond, stage 2's stop stays
PIECE_ROWS = 16_384  #: candidate stops rebuilt at once (bounds the working memory)
BISECTIONS = 7  #: halvings of the path-jerk interval per piece
EXTRA_BISECTIONS = 7  #: further halvings of the first piece's interval while none is proven
U_BISECTIONS = 3  #: halvings per piece of the way back that cannot bring alpha to 0 at once
WAY_BISECTIONS = 4  #: halvings towards beta_u where the way back is not proven
BETA_RANGE = 4.0  #: the most negative path jerk tried, in units of the speed-only stop's b0
REST_RUNGS = 4  #: path jerks tried for the closed-form end from alpha = 0 (b0, b0 / 2, ...)
TAIL_PARTS = 4  #: pieces of time the one-phase tail that ends a stop is proven in
END_WITHIN = 3.0  #: the stop ends (tail or closed form) once that end takes at most this many pieces
BLOCK = 64  #: candidate stops per block (one thread each; warm starts stay within a block)
SEARCH_EVERY = 32  #: every this many candidates the stop is searched afresh
WARM = (1.02, 1.0, 0.97, 0.93, 0.88, 0.8)  #: time factors f tried on the previous sample's stop
PIECES_ABOVE = 2.0  #: stage-2 stops longer than this times the slowest axis's own stop are rebuilt


@njit(cache=True, fastmath=_FAST, inline="always")
def step(x, s, al, beta, dt):
    """(x, sigma, alpha) after ``dt`` [s] at constant path jerk ``beta`` [1/s^2] (exact cubic)."""
    return (
        x + s * dt + al * dt * dt / 2.0 + beta * dt * dt * dt / 6.0,
        s + al * dt + beta * dt * dt / 2.0,
        al + beta * dt,
    )


@njit(cache=True, fastmath=_FAST)
def _proven(tau0, x, s, al, beta, length, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
    """Whether the piece (path jerk ``beta`` for ``length`` [s] from (x, sigma, alpha <= 0)) keeps
    alpha <= 0 and sigma >= 0 (to rounding) and every joint's braking limits (proven up to
    ``clip``); with alpha <= 0 sigma falls and alpha is linear, so both lie between their values
    at the piece's ends."""
    x1, s1, a1 = step(x, s, al, beta, length)
    if s1 < -1e-12 or a1 > 1e-12 * max(1.0, -al):  # (rounding where a stop's end lands on 0)
        return False
    if x >= clip:
        return True
    ok, _ = kept_piece_proof(
        tau0,
        x,
        min(x1, clip),
        max(s1, 0.0),
        s,
        min(al, a1),
        max(al, a1),
        beta,
        cursor,
        times,
        qd,
        qdd,
        jerk,
        a_lim,
        j_lim,
        v_lim,
        memo,
    )
    return ok


@njit(cache=True, fastmath=_FAST)
def _way_back(tau0, x, s, al, delta, budget, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
    """(ok, first path jerk [1/s^2]): whether alpha can be brought from ``al`` <= 0 back to 0 before
    sigma reverses, each piece with the most positive proven path jerk (the fastest way back;
    its first piece's jerk, 0 where alpha is 0 already); not ok either if it takes longer than
    ``budget`` [s] (the stop would be no shorter than the one it is to replace)."""
    first = 0.0
    pieces = 0
    while al < 0.0 and x < clip:
        if (pieces + 1) * delta > budget:
            return False, first
        cursor = _sample_at(times, tau0 + x, cursor)
        full = -al / delta  # alpha reaches 0 at the piece's end
        beta = full
        if not _proven(tau0, x, s, al, full, delta, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
            good, bad = 0.0, full
            for _ in range(U_BISECTIONS):
                mid = 0.5 * (good + bad)
                if _proven(tau0, x, s, al, mid, delta, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
                    good = mid
                else:
                    bad = mid
            if good <= 0.0:
                return False, first  # no positive path jerk is proven here
            beta = good
        if pieces == 0:
            first = beta
        pieces += 1
        x, s, al = step(x, s, al, beta, delta)
        if beta == full:
            al = 0.0
    return True, first


@njit(cache=True, fastmath=_FAST)
def _time_to(x, s, al, beta, length, target):
    """The time [s] within a piece at which the path advance reaches ``target`` (bisection)."""
    lo, hi = 0.0, length
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if step(x, s, al, beta, mid)[0] < target:
            lo = mid
        else:
            hi = mid
    return hi


@njit(cache=True, fastmath=_FAST)
def _ending(tau0, x, s, al, b0, limit, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
    """(beta1, t1, beta2, t2) of a proven end of the stop from (x, sigma, alpha <= 0) no longer
    than ``limit`` [s]: alpha < 0, the one-phase tail r = alpha^2 / (2 sigma) (t2 = 0); alpha = 0,
    the closed-form stop at path jerk bt = b0 2^-i (-bt for t1, +bt for t2). t1 = -1 where none."""
    if s <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
    if al < 0.0:
        total = -2.0 * s / al
        if total > limit:
            return 0.0, -1.0, 0.0, 0.0
        r = al * al / (2.0 * s)
        xp, sp, ap = x, s, al
        for _ in range(TAIL_PARTS):
            if not _proven(
                tau0, xp, sp, ap, r, total / TAIL_PARTS, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
            ):
                return 0.0, -1.0, 0.0, 0.0
            xp, sp, ap = step(xp, sp, ap, r, total / TAIL_PARTS)
        return r, total, 0.0, 0.0
    for i in range(REST_RUNGS):
        bt = b0 * 0.5**i
        half = np.sqrt(s / bt)
        if 2.0 * half > limit:
            break
        xp, sp, ap = x, s, 0.0
        ok = True
        for phase in range(2):
            beta = -bt if phase == 0 else bt
            for _ in range(2):
                ok = ok and _proven(
                    tau0, xp, sp, ap, beta, 0.5 * half, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
                )
                xp, sp, ap = step(xp, sp, ap, beta, 0.5 * half)
        if ok:
            return -bt, half, bt, half
    return 0.0, -1.0, 0.0, 0.0


@njit(cache=True, fastmath=_FAST)
def _search(k, times, qd, qdd, jerk, clip, before, lower, a_lim, j_lim, v_lim, memo, beta_row, length_row):
    """The piecewise stop from sample k, searched (see the module's docstring): its pieces into
    beta_row, length_row; returns their count, 0 where none is proven or none is shorter than
    ``before`` [s] (stage 2's stop: the search gives up once it cannot beat it); ``lower`` [s]:
    the slowest axis's own stop (with the speed-only stop, it sets the piece length)."""
    a0, b0 = np.inf, np.inf
    for i in range(6):
        if qd[k, i] != 0.0:
            a0 = min(a0, a_lim[i] / abs(qd[k, i]))
            b0 = min(b0, j_lim[i] / abs(qd[k, i]))
    if not (np.isfinite(a0) and np.isfinite(b0)):
        return 0
    t1, t2, t3, _ = _stop_profile(a0, b0)
    delta = max(t1 + t2 + t3, lower) / PIECES
    tau0 = times[k]
    cursor = max(k - 1, 0)
    big = BETA_RANGE * b0
    x, s, al, t = 0.0, 1.0, 0.0, 0.0
    beta_u = 0.0  # the first piece of the fastest way back to alpha = 0 (proven, recoverable)
    count = 0
    done = False
    while count < beta_row.shape[0] - 2 and t + delta < before:
        cursor = _sample_at(times, tau0 + x, cursor)
        if count > 0:
            e1, l1, e2, l2 = _ending(
                tau0, x, s, al, b0, END_WITHIN * delta, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
            )
            if l1 >= 0.0:
                if l1 > 0.0:
                    beta_row[count], length_row[count] = e1, l1
                    count += 1
                if l2 > 0.0:
                    beta_row[count], length_row[count] = e2, l2
                    count += 1
                done = True
                break
        # the most negative path jerk whose piece is proven (bisection), then, if alpha cannot be
        # brought back to 0 from its end before sigma reverses, the most negative one between it
        # and beta_u (known to be both) from which it can
        lo, hi = -big, beta_u
        for it in range(BISECTIONS + EXTRA_BISECTIONS):
            if it >= BISECTIONS and (hi != beta_u or count > 0):
                break  # more halvings on the first piece while none is proven (a blend's jerk)
            mid = 0.5 * (lo + hi)
            if _proven(tau0, x, s, al, mid, delta, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo):
                hi = mid
            else:
                lo = mid
        nu = 0.0
        if hi != beta_u:
            x1, s1, a1 = step(x, s, al, hi, delta)
            ok = True
            if x1 < clip:
                ok, nu = _way_back(
                    tau0,
                    x1,
                    s1,
                    a1,
                    delta,
                    before - t - delta,
                    clip,
                    cursor,
                    times,
                    qd,
                    qdd,
                    jerk,
                    a_lim,
                    j_lim,
                    v_lim,
                    memo,
                )
            if not ok:
                lo, hi = hi, beta_u
                for _ in range(WAY_BISECTIONS):
                    mid = 0.5 * (lo + hi)
                    x1, s1, a1 = step(x, s, al, mid, delta)
                    # the piece first: its way back (many pieces) only matters where it is proven
                    ok = _proven(
                        tau0, x, s, al, mid, delta, clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
                    )
                    next_u = 0.0
                    if ok:
                        ok, next_u = _way_back(
                            tau0,
                            x1,
                            s1,
                            a1,
                            delta,
                            before - t - delta,
                            clip,
                            cursor,
                            times,
                            qd,
                            qdd,
                            jerk,
                            a_lim,
                            j_lim,
                            v_lim,
                            memo,
                        )
                    if ok:
                        hi, nu = mid, next_u
                    else:
                        lo = mid
        beta = hi
        if beta == beta_u:  # no more negative one: go on along the known way back
            if count == 0 and beta_u == 0.0:
                break  # nothing proven from the trip
            x1, s1, a1 = step(x, s, al, beta, delta)
            nu = 0.0
            if x1 < clip:
                ok, nu = _way_back(
                    tau0,
                    x1,
                    s1,
                    a1,
                    delta,
                    before - t - delta,
                    clip,
                    cursor,
                    times,
                    qd,
                    qdd,
                    jerk,
                    a_lim,
                    j_lim,
                    v_lim,
                    memo,
                )
                if not ok:
                    break  # cannot happen (it is the rest of a proven way back): fail closed
        beta_row[count], length_row[count] = beta, delta
        count += 1
        x1, s1, a1 = step(x, s, al, beta, delta)
        if x1 >= clip:
            done = True
            break
        if abs(a1) <= 1e-12 * max(1.0, -al):
            a1 = 0.0
        x, s, al, t = x1, s1, a1, t + delta
        beta_u = nu
    return count if done else 0


@njit(cache=True, fastmath=_FAST)
def _replay(count, beta_row, length_row, clip):
    """(duration [s], path advance [s of tau]) of a piecewise stop, ended where tau reaches ``clip``."""
    x, s, al, t = 0.0, 1.0, 0.0, 0.0
    for i in range(count):
        x1, s1, a1 = step(x, s, al, beta_row[i], length_row[i])
        if x1 >= clip:
            return t + _time_to(x, s, al, beta_row[i], length_row[i], clip), clip
        x, s, al, t = x1, s1, a1, t + length_row[i]
    return t, x


@njit(cache=True, fastmath=_FAST)
def _verify(k, count, beta_row, length_row, times, qd, qdd, jerk, clip, a_lim, j_lim, v_lim, memo):
    """Whether the piecewise stop (count pieces) from sample k is proven piece by piece, ending
    with sigma = alpha = 0 (to rounding) or where tau reaches ``clip``."""
    tau0 = times[k]
    cursor = max(k - 1, 0)
    x, s, al = 0.0, 1.0, 0.0
    for i in range(count):
        if x >= clip:
            return True
        cursor = _sample_at(times, tau0 + x, cursor)
        if not _proven(
            tau0, x, s, al, beta_row[i], length_row[i], clip, cursor, times, qd, qdd, jerk, a_lim, j_lim, v_lim, memo
        ):
            return False
        x, s, al = step(x, s, al, beta_row[i], length_row[i])
    return x >= clip or (abs(s) <= 1e-12 and abs(al) <= 1e-9)


@njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)
def pieces_kernel(
    blocks,
    rows,
    times,
    qd,
    qdd,
    jerk,
    rest_after,
    a_lim,
    j_lim,
    v_lim,
    before,
    lower,
    out_count,
    out_beta,
    out_length,
    out_duration,
    out_advance,
):
    """Per block b of ``blocks``: the piecewise stops from samples rows[j], j in [b BLOCK, (b + 1)
    BLOCK): their pieces (out_count[j] path jerks out_beta[j] [1/s^2] held for out_length[j]
    [s]), duration [s] and path advance [s of tau]; out_count 0 and duration inf where none is
    proven. ``before`` (m,) [s]: stage 2's durations; ``lower`` (m,) [s]: the slowest axis's
    own stops. The first stop of a block is searched; each next one, from the sample after the
    previous one, first tries the previous stop slowed or sped up in time (WARM: sigma(t f),
    path jerks f^2, lengths / f), proven piece by piece and shorter than stage 2's, and is
    searched only if none is."""
    m = rows.shape[0]
    memo = np.full(MEMO, -1.0)  # kept_piece_proof's scratch, one per thread
    for blk in blocks:
        for j in range(blk * BLOCK, min((blk + 1) * BLOCK, m)):
            k = rows[j]
            clip = rest_after[k] - times[k]
            out_count[j], out_duration[j], out_advance[j] = 0, np.inf, np.inf
            count = 0
            if j > blk * BLOCK and rows[j - 1] == k - 1 and out_count[j - 1] > 0 and j % SEARCH_EVERY != 0:
                prev = out_count[j - 1]
                for f in WARM:
                    for i in range(prev):
                        out_beta[j, i], out_length[j, i] = out_beta[j - 1, i] * f * f, out_length[j - 1, i] / f
                    if _replay(prev, out_beta[j], out_length[j], clip)[0] >= before[j] * (1.0 - 1e-9):
                        break  # no shorter than stage 2's: search instead
                    if _verify(
                        k, prev, out_beta[j], out_length[j], times, qd, qdd, jerk, clip, a_lim, j_lim, v_lim, memo
                    ):
                        count = prev
                        break
            if count == 0:
                count = _search(
                    k,
                    times,
                    qd,
                    qdd,
                    jerk,
                    clip,
                    before[j],
                    lower[j],
                    a_lim,
                    j_lim,
                    v_lim,
                    memo,
                    out_beta[j],
                    out_length[j],
                )
            if count > 0:
                out_count[j] = count
                out_duration[j], out_advance[j] = _replay(count, out_beta[j], out_length[j], clip)


@njit(cache=True, fastmath=_FAST)
def pieces_advance_kernel(t, which, start, beta, length, advance, out_x, out_sigma, out_alpha):
    """Path advance, sigma, alpha at stop times ``t`` (M,) of the piecewise stops ``which`` (M,)
    (stop p: pieces start[p] .. start[p + 1] - 1 of ``beta``, ``length``), clipped at their
    ``advance`` (M,)."""
    for m in range(t.shape[0]):
        p = which[m]
        x, s, al = 0.0, 1.0, 0.0
        left = t[m]
        for i in range(start[p], start[p + 1]):
            dt = min(length[i], left)
            if dt > 0.0:
                x, s, al = step(x, s, al, beta[i], dt)
            left -= dt
            if left <= 0.0:
                break
        if x >= advance[m] or left > 0.0:
            x, s, al = advance[m], 0.0, 0.0
        out_x[m], out_sigma[m], out_alpha[m] = x, max(s, 0.0), al
