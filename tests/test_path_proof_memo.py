"""The piecewise path stop's piece proof reuses the widened sample bounds of its last sample range
(a per-thread scratch, ``memo``): a proof with a memo left by earlier proofs must decide exactly
as one with a fresh memo and as the memo-free proof of stage 2, whichever ranges came before
(same start and another end, another start and the same end, a proof that stopped at its first
joint and left the others unbounded).
"""

from __future__ import annotations

import numpy as np

from hexa_check.braking.path_refine import MEMO, kept_piece_proof, piece_proof

RATE_HZ = 1000.0


def _arrays(seed: int, n: int = 400):  # type: ignore[no-untyped-def]
    """Random joint velocity, acceleration and period jerk of n samples, limits they straddle."""
    rng = np.random.default_rng(seed)
    times = np.arange(n) / RATE_HZ
    qd = np.cumsum(rng.normal(0.0, 0.05, (n, 6)), axis=0)
    qdd = np.cumsum(rng.normal(0.0, 2.0, (n, 6)), axis=0)
    jerk = np.ascontiguousarray(np.diff(qdd, axis=0) * RATE_HZ)
    a_lim = np.full(6, float(np.percentile(np.abs(qdd), 70)) * 1.5)
    j_lim = np.full(6, float(np.percentile(np.abs(jerk), 70)) * 4.0)
    v_lim = np.full(6, float(np.percentile(np.abs(qd), 90)))
    return times, np.ascontiguousarray(qd), np.ascontiguousarray(qdd), jerk, a_lim, j_lim, v_lim


def test_a_proof_with_an_earlier_memo_decides_as_one_with_a_fresh_memo() -> None:
    arrays = _arrays(7)
    times = arrays[0]
    rng = np.random.default_rng(11)
    shared = np.full(MEMO, -1.0)
    outcomes, hits, partial = [], 0, 0
    tau0, xa, xb = 0.1, 0.0, 0.003
    for _ in range(4000):
        move = rng.integers(0, 4)
        if move == 0:  # another range altogether
            tau0, xa, xb = rng.uniform(0.0, 0.35), 0.0, rng.uniform(0.0005, 0.01)
        elif move == 1:  # the same start, another end
            xb = xa + rng.uniform(0.0005, 0.01)
        elif move == 2:  # the same end, another start
            xa = max(0.0, xb - rng.uniform(0.0005, 0.01))
        s_hi = rng.uniform(0.05, 1.0)
        s_lo = s_hi * rng.uniform(0.5, 1.0)
        al_lo = -rng.uniform(0.0, 30.0)
        al_hi = al_lo * rng.uniform(0.0, 1.0)
        beta = rng.normal(0.0, 2000.0)
        args = (tau0, xa, xb, s_lo, s_hi, al_lo, al_hi, beta, 0, *arrays)
        before = shared[:3].copy()
        ok_shared, cursor_shared = kept_piece_proof(*args, shared)
        ok_fresh, cursor_fresh = kept_piece_proof(*args, np.full(MEMO, -1.0))
        assert (ok_shared, cursor_shared) == (ok_fresh, cursor_fresh) == piece_proof(*args), args
        lo = max(int(np.searchsorted(times, tau0 + xa, side="right")) - 2, 0)
        hi = min(int(np.searchsorted(times, tau0 + xb, side="right")) + 1, times.size - 1)
        if before[0] == lo and before[1] == hi:
            hits += 1
            partial += int(before[2] < 6)
        outcomes.append(ok_shared)
    # the sequence exercised what the memo must get right: both verdicts, reused ranges, and
    # ranges whose earlier proof had bounded only some joints
    assert 0.1 < np.mean(outcomes) < 0.9
    assert hits > 500
    assert partial > 100
