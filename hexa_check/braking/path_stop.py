"""The ``path`` stop model: a controlled stop along the programmed path (IEC 60204-1 category 1/2).

The programmed path is parametrised by the programme's own time tau (the nominal timing): the
pose at tau is the programme's pose at time tau, and the nominal joint derivatives along tau
are the sampled joint velocity q' = dq/dtau and acceleration q'' (and q''' from their
differences). A path stop from the sample at tau0 is a time scaling tau(t), tau(0) = tau0, with
path speed sigma = dtau/dt from 1 to 0, alpha = dsigma/dt, beta = d2sigma/dt2. The joints move
as q(tau(t)), so the platform stays on the programmed path by construction:

    qdot  = q' sigma
    qddot = q'' sigma^2 + q' alpha
    qdddot = q''' sigma^3 + 3 q'' sigma alpha + q' beta

**Construction (conservative, proven).** tau runs the closed-form jerk-limited 1-DOF stop
(hexa_check.braking.closed_form) from velocity 1, acceleration 0, with path limits |alpha| <= a,
|beta| <= b. Over the braking window W = [tau0, tau0 + D] let P_i, Q_i, R_i bound |q'_i|, |q''_i|,
|q'''_i| (the sampled maxima over the samples covering W, widened by one sample on each side and
by the mean-value slack h Q_i, h R_i for P_i, Q_i). Along that stop 0 <= sigma <= 1 and
-a <= alpha <= 0, so each joint's braking acceleration and jerk hold when

    Q_i + P_i a <= A_i        and        R_i + 3 Q_i a + P_i b <= J_i.

``a`` is found by golden-section search below its cap min_i min((A_i - Q_i) / P_i, (J_i - R_i) / (3 Q_i)),
``b`` as the largest
the jerk rule allows, for the shortest stop; the stop's path advance (D = T / 2 for a stop from
acceleration 0) must lie within the window the bounds were taken over, else the window grows to
the new advance and the bounds are taken again (up to ``MAX_ITERATIONS``; a stop that never
becomes consistent is refused: fail closed). The stop is clipped at the next point where the
programme is at rest anyway (the end of a rest-to-rest linear move, a dwell, the programme's end):
there q' = q'' = 0 and the robot is at standstill; it runs on into the following steps
otherwise (blends, samples steps). Where this whole-window stop is much longer than the
sample's speed-only stop, ``path_stops`` shortens it with the phase-by-phase proof of
hexa_check.braking.path_refine (same profile family, each candidate verified piece by piece).

**Why a conservative stop is sound for the index.** Every pose of a path stop lies on the path
between tau0 and where it ends, whatever the speed profile; I and the joint and cone margins
along it are those of that stretch of the programmed path. A controller whose path stop is at
least as fast as this construction ends no further along the path, so its stop is covered. The
proven bound of a stop is therefore the path certificate's bound (hexa_check.certification) over
the controller periods the stretch spans: no direct kinematics, no per-stop proof. Stops whose
stretch is proven clear are not followed; the others are followed cycle by cycle through the
path's own poses (tau(t_k) every controller period, pose from the path, joints from IK).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from hexa_check.braking.path_profile import advance as _advance
from hexa_check.braking.path_profile import stop_profile as _stop_profile
from hexa_check.braking.ruckig_stop import StopPath
from hexa_check.errors import SolverError
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.kinematics.kernels import _FAST
from hexa_check.kinematics.threads import run_rows
from hexa_check.kinematics.tool import tcp_to_platform
from hexa_check.sampling import SampledTrajectory
from hexa_check.timing.joint import JointPath
from hexa_check.timing.path import HoldPath, LinearPath

FloatArray = NDArray[np.float64]

MAX_ITERATIONS = 48  #: window growths before a stop is refused (fail closed)
GROWTH = 1.25  #: a window that is too short grows at least by this factor
GOLDEN_STEPS = 14  #: golden-section steps of the path acceleration (0.618^14: 1e-3 of its cap)


@njit(cache=True, fastmath=_FAST, inline="always")
def _path_jerk(a, P, Q, R, h, j_lim):
    """The largest path jerk b [1/s^2] the joints' jerk limits allow with path acceleration a."""
    b = np.inf
    for i in range(6):
        Pi = P[i] + h * (Q[i] + h * R[i])
        if Pi > 0.0:
            b = min(b, (j_lim[i] - R[i] - 3.0 * (Q[i] + h * R[i]) * a) / Pi)
    return b


@njit(cache=True, fastmath=_FAST)
def _path_time(a, P, Q, R, h, j_lim):
    """(stop duration [s], path jerk b) with path acceleration a; duration inf where b <= 0."""
    b = _path_jerk(a, P, Q, R, h, j_lim)
    if not b > 0.0:
        return np.inf, b
    t1, t2, t3, _ = _stop_profile(a, b)
    return t1 + t2 + t3, b


@njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)
def path_stop_kernel(
    rows, times, qd, qdd, qddd, rest_after, a_lim, j_lim, v_lim, out_a, out_b, out_duration, out_advance, out_last
):
    """Per sample k of ``rows``: the path stop's path limits (a, b), duration [s], path advance
    [s of tau] and the last sample index its window covers (outputs indexed by k); duration NaN
    where no consistent stop exists."""
    n = times.shape[0]
    h = times[1] - times[0] if n > 1 else 1.0
    P = np.empty(6)
    Q = np.empty(6)
    R = np.empty(6)
    for k in rows:
        moving = False
        for i in range(6):
            if qd[k, i] != 0.0 or qdd[k, i] != 0.0:
                moving = True
        if not moving:
            out_a[k], out_b[k], out_duration[k], out_advance[k], out_last[k] = 0.0, 0.0, 0.0, 0.0, k
            continue
        rest = rest_after[k]  # tau of the next point the programme rests at (>= times[k])
        for i in range(6):
            P[i], Q[i], R[i] = 0.0, 0.0, 0.0
        lo = max(k - 1, 0)
        scanned = lo - 1  # samples lo .. scanned are in the running maxima
        # first window: the advance of the stop with the bounds at this sample alone (a stop from
        # acceleration 0 travels T / 2 of tau); it only sets where the iteration starts
        a0, b0 = np.inf, np.inf
        for i in range(6):
            if qd[k, i] != 0.0:
                a0 = min(a0, a_lim[i] / abs(qd[k, i]))
                b0 = min(b0, j_lim[i] / abs(qd[k, i]))
        window = 2.0 * h
        if np.isfinite(a0) and np.isfinite(b0):
            t1, t2, t3, _ = _stop_profile(a0, b0)
            window = max(window, 0.5 * (t1 + t2 + t3))
        done = False
        for _ in range(MAX_ITERATIONS):
            end_tau = min(times[k] + window, rest)
            last = k
            while last + 1 < n and times[last] < end_tau:
                last += 1
            last = min(last + 1, n - 1)  # one more sample past the window's end
            while scanned < last:
                scanned += 1
                for i in range(6):
                    P[i] = max(P[i], abs(qd[scanned, i]))
                    Q[i] = max(Q[i], abs(qdd[scanned, i]))
                    R[i] = max(R[i], abs(qddd[scanned, i]))
            cap = np.inf
            feasible = True
            for i in range(6):
                Pi = P[i] + h * (Q[i] + h * R[i])
                Qi = Q[i] + h * R[i]
                if Pi > v_lim[i] or Qi >= a_lim[i] or R[i] >= j_lim[i]:
                    feasible = False
                if Pi > 0.0:
                    cap = min(cap, (a_lim[i] - Qi) / Pi)
                    if Qi > 0.0:  # b > 0 needs 3 Q_i a < J_i - R_i
                        cap = min(cap, (j_lim[i] - R[i]) / (3.0 * Qi))
            if not feasible or not cap > 0.0 or not np.isfinite(cap):
                break
            # T(a) = 1/a + a/b(a) is convex where it has a plateau and grows with a where not:
            # golden-section search over (0, cap]
            g = 0.6180339887498949
            lo_a, hi_a = 0.0, cap
            m1, m2 = hi_a - g * hi_a, g * hi_a
            f1, b1 = _path_time(m1, P, Q, R, h, j_lim)
            f2, b2 = _path_time(m2, P, Q, R, h, j_lim)
            fc, bc = _path_time(cap, P, Q, R, h, j_lim)
            best_t, best_a, best_b = fc, cap, bc
            for _ in range(GOLDEN_STEPS):
                if f1 < best_t:
                    best_t, best_a, best_b = f1, m1, b1
                if f2 < best_t:
                    best_t, best_a, best_b = f2, m2, b2
                if f1 <= f2:
                    hi_a, m2, f2, b2 = m2, m1, f1, b1
                    m1 = hi_a - g * (hi_a - lo_a)
                    f1, b1 = _path_time(m1, P, Q, R, h, j_lim)
                else:
                    lo_a, m1, f1, b1 = m1, m2, f2, b2
                    m2 = lo_a + g * (hi_a - lo_a)
                    f2, b2 = _path_time(m2, P, Q, R, h, j_lim)
            if not np.isfinite(best_t):
                break  # cannot happen below the cap (kept: fail closed)
            advance = 0.5 * best_t  # a stop from acceleration 0 travels v0 T / 2
            if times[k] + advance <= end_tau * (1.0 + 1e-12) or end_tau >= rest:
                out_a[k], out_b[k] = best_a, best_b
                if times[k] + advance > rest:  # clipped where the programme rests: when tau gets there
                    tl, th = 0.0, best_t
                    for _ in range(60):
                        tm = 0.5 * (tl + th)
                        if _advance(tm, best_a, best_b)[0] < rest - times[k]:
                            tl = tm
                        else:
                            th = tm
                    out_duration[k], out_advance[k] = th, rest - times[k]
                else:
                    out_duration[k], out_advance[k] = best_t, advance
                out_last[k] = last
                done = True
                break
            window = max(advance, GROWTH * window)
        if not done:
            out_a[k], out_b[k], out_duration[k], out_advance[k], out_last[k] = np.nan, np.nan, np.nan, np.nan, k


@njit(cache=True, fastmath=_FAST)
def _stretch_bounds_kernel(times, advance, index, index_bound, cone_bound, joint_bound, out_index, out_cone, out_joint):
    """Per sample: the lowest path-certificate bounds over the periods its stop's stretch spans."""
    n = times.shape[0]
    for k in range(n):
        if not np.isfinite(advance[k]):
            out_index[k], out_cone[k], out_joint[k] = -np.inf, -np.inf, -np.inf
            continue
        lowest = index[k] if np.isfinite(index[k]) else -np.inf
        cone, joint = np.inf, np.inf
        end = times[k] + advance[k]
        j = k
        while j + 1 < n and times[j] < end:
            lowest = min(lowest, index_bound[j])
            cone = min(cone, cone_bound[j])
            joint = min(joint, joint_bound[j])
            j += 1
        if times[j] < end - 1e-12:  # the stretch runs past the last sample (cannot: fail closed)
            lowest = -np.inf
        out_index[k], out_cone[k], out_joint[k] = lowest, cone, joint


def rest_times(samples: SampledTrajectory) -> FloatArray:
    """Programme times [s] at which the programme is at rest: the end of each rest-to-rest linear
    or joint move, the start of each dwell, the programme's end (sorted)."""
    out = [samples.duration_s]
    for p in samples.pieces:
        if isinstance(p.path, (LinearPath, JointPath)) and p.profile is not None:
            out.append(p.start_s + p.duration_s)
        elif isinstance(p.path, HoldPath):
            out.append(p.start_s)
    return np.unique(np.asarray(out, dtype=np.float64))


def _jerk_bound(jerks: FloatArray, n: int) -> FloatArray:
    """The nominal jerk per sample (N, 6) [rad/s^3]: the larger magnitude of the mean jerks
    ``jerks`` (N-1, 6) (path_refine.period_jerks) of the two periods next to it."""
    out = np.zeros((n, jerks.shape[1]))
    if n < 2:
        return out
    mean = np.abs(jerks)
    out[:-1] = mean
    np.maximum(out[1:], mean, out=out[1:])
    return out


@dataclass(frozen=True)
class PathStops:
    """Path stops from the samples of a trajectory, each (N,) indexed by sample:

    - ``a`` [1/s], ``b`` [1/s^2]: the constant profile's path limits (stages 1-2; NaN where the
      stop is piecewise, stage 3);
    - ``duration`` [s], ``advance`` [s of tau]: NaN where no stop keeps the braking limits;
    - ``last``: the last sample of the whole-window construction's window;
    - the piecewise stops (hexa_check.braking.path_pieces): their samples ``piece_rows`` (m,)
      (sorted); stop i is the path jerks ``piece_beta`` [1/s^2] held for ``piece_length`` [s]
      over pieces piece_start[i] .. piece_start[i + 1] - 1 (flat, (P,); piece_start (m + 1,)).
    """

    a: FloatArray
    b: FloatArray
    duration: FloatArray
    advance: FloatArray
    last: NDArray[np.int64]
    piece_rows: NDArray[np.int64]
    piece_start: NDArray[np.int64]
    piece_beta: FloatArray
    piece_length: FloatArray

    def positions(self, rows: NDArray[np.intp], t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Path advance [s of tau], path speed sigma [1] and its rate alpha [1/s] at stop times
        ``t`` (M,) [s] of the stops from samples ``rows`` (M,)."""
        rows = np.asarray(rows, dtype=np.int64)
        x, sigma, alpha = stop_advance(t, self.a[rows], self.b[rows], self.advance[rows])
        if self.piece_rows.size:
            from hexa_check.braking.path_pieces import pieces_advance_kernel

            where = np.minimum(np.searchsorted(self.piece_rows, rows), self.piece_rows.size - 1)
            piecewise = np.flatnonzero(self.piece_rows[where] == rows)
            if piecewise.size:
                outs = [np.empty(piecewise.size) for _ in range(3)]
                pieces_advance_kernel(
                    np.ascontiguousarray(t[piecewise], dtype=np.float64),
                    where[piecewise],
                    self.piece_start,
                    self.piece_beta,
                    self.piece_length,
                    self.advance[rows[piecewise]],
                    *outs,
                )
                x[piecewise], sigma[piecewise], alpha[piecewise] = outs
        return x, sigma, alpha


def path_stops(
    samples: SampledTrajectory, rows: NDArray[np.intp] | None = None, refine: bool = True, pieces: bool = True
) -> PathStops:
    """Path stops from every sample (or the samples ``rows``; the other rows are left undefined).
    ``refine``: shorten each by the phase-wise proof (hexa_check.braking.path_refine); ``pieces``:
    then rebuild the ones still far from their speed-only stop piece by piece
    (hexa_check.braking.path_pieces); both off, the whole-window construction alone."""
    times = samples.times
    n = times.size
    qd, qdd = samples.joint_velocity, samples.joint_acceleration
    from hexa_check.braking.path_refine import period_jerks, refine_kernel

    jerks = period_jerks(times, qdd)  # signed, per period: stages 2 and 3; their magnitudes: stage 1
    qddd = _jerk_bound(jerks, n)
    rests = rest_times(samples)
    after = rests[np.minimum(np.searchsorted(rests, times - 1e-12, side="left"), rests.size - 1)]
    lim = samples.robot.braking_limits
    a_lim = np.ascontiguousarray(lim.acceleration, dtype=np.float64)
    j_lim = np.ascontiguousarray(lim.jerk, dtype=np.float64)
    v_lim = np.ascontiguousarray(lim.velocity, dtype=np.float64)
    todo = np.arange(n, dtype=np.int64) if rows is None else np.asarray(rows, dtype=np.int64)
    out = [np.empty(n) for _ in range(4)]
    last = np.empty(n, dtype=np.int64)
    qd, qdd, after = (np.ascontiguousarray(x) for x in (qd, qdd, after))  # once, for every stage's kernel
    limits = (a_lim, j_lim, v_lim)
    run_rows(
        path_stop_kernel,
        (todo,),
        (times, qd, qdd, np.ascontiguousarray(qddd), after, *limits, *out, last),
        (),  # each thread writes its own rows k of the outputs
    )
    motion = (times, qd, qdd, jerks, after, *limits)  # stages 2 and 3: the period jerks, signed
    piece_rows = np.zeros(0, dtype=np.int64)
    piece_start = np.zeros(1, dtype=np.int64)
    piece_beta, piece_length = np.zeros(0), np.zeros(0)
    if refine:
        run_rows(refine_kernel, (todo,), (*motion, *out), ())
    if refine and pieces:
        from hexa_check.braking.path_pieces import BLOCK, PIECE_ROWS, PIECES_ABOVE, WIDTH, pieces_kernel

        duration = out[2].copy()  # stage 2's
        from hexa_check.braking.closed_form import independent_stops

        # which: stage-2 stops more than PIECES_ABOVE times the slowest axis's own time-optimal
        # stop from the same state (no path stop is shorter); that stop only where stage 2 is
        # already that much longer than the stop the joint speeds alone allow (cheap)
        a0, b0 = np.full(todo.size, np.inf), np.full(todo.size, np.inf)
        with np.errstate(divide="ignore", invalid="ignore"):
            for i in range(qd.shape[1]):  # joint by joint: no (N, 6) temporaries (the memory peak)
                speed = np.abs(qd[todo, i])
                np.minimum(a0, a_lim[i] / speed, out=a0)
                np.minimum(b0, j_lim[i] / speed, out=b0)
            speed_only = np.where(b0 <= a0 * a0, 2.0 / np.sqrt(b0), 1.0 / a0 + a0 / b0)  # stop_profile
            maybe = np.flatnonzero((duration[todo] > PIECES_ABOVE * speed_only) & np.isfinite(duration[todo]))
        axis, _, _, _ = independent_stops(qd[todo[maybe]], qdd[todo[maybe]], a_lim, j_lim)
        lower = axis.max(axis=1)
        slow = duration[todo[maybe]] > PIECES_ABOVE * lower
        todo_slow = todo[maybe]
        candidates, lower = todo_slow[slow], lower[slow]
        kept_rows, kept_count, kept_beta, kept_length = [], [], [], []
        for first in range(0, candidates.size, PIECE_ROWS):  # in chunks: bounds the working memory
            rows_part = candidates[first : first + PIECE_ROWS]
            lower_part = np.ascontiguousarray(lower[first : first + PIECE_ROWS])
            m = rows_part.size
            count = np.zeros(m, dtype=np.int64)
            beta, length = np.zeros((m, WIDTH)), np.zeros((m, WIDTH))
            p_duration, p_advance = np.empty(m), np.empty(m)
            run_rows(
                pieces_kernel,
                (np.arange(-(-m // BLOCK), dtype=np.int64),),
                (
                    rows_part,
                    *motion,
                    np.ascontiguousarray(duration[rows_part]),
                    lower_part,
                    count,
                    beta,
                    length,
                    p_duration,
                    p_advance,
                ),
                (),
                min_rows=2,  # a block is up to BLOCK searched or verified stops
            )
            better = np.flatnonzero(p_duration < duration[rows_part] * (1.0 - 1e-9))
            rows_b = rows_part[better]
            out[0][rows_b], out[1][rows_b] = np.nan, np.nan
            out[2][rows_b], out[3][rows_b] = p_duration[better], p_advance[better]
            used = np.arange(WIDTH)[None, :] < count[better][:, None]
            kept_rows.append(rows_b)
            kept_count.append(count[better])
            kept_beta.append(beta[better][used])
            kept_length.append(length[better][used])
        if kept_rows:
            piece_rows = np.concatenate(kept_rows)
            piece_start = np.concatenate([[0], np.cumsum(np.concatenate(kept_count))]).astype(np.int64)
            piece_beta, piece_length = np.concatenate(kept_beta), np.concatenate(kept_length)
    return PathStops(out[0], out[1], out[2], out[3], last, piece_rows, piece_start, piece_beta, piece_length)


def path_stop_at(samples: SampledTrajectory, k: int, period_s: float) -> StopPath:
    """The path stop from sample ``k`` every ``period_s`` [s] and at its end, as joint setpoints
    (what the supervisor commands when it trips there). Raises SolverError where no path stop
    keeps the braking limits (fail closed)."""
    stops = path_stops(samples, np.array([k]))
    duration = float(stops.duration[k])
    if not np.isfinite(duration):
        raise SolverError(f"no path stop within the braking limits from t = {samples.times[k]:.6g} s")
    t = stop_times(duration, period_s)
    x, _sigma, _ = stops.positions(np.full(t.size, k), t)
    tau = samples.times[k] + x
    poses = programme_poses(samples, tau)
    joints = leg_limits(samples.robot, poses).joints
    return StopPath(t, joints, duration)


def stretch_bounds(
    samples: SampledTrajectory,
    advance: FloatArray,
    index_bound: FloatArray,
    cone_bound: FloatArray,
    joint_bound: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per sample: proven lowest I [m], cone and joint margins [rad] over its stop's stretch of
    path, from the path certificate's per-period bounds (N-1,). A NaN bound is no proof: it counts
    as -inf (the kernel's running minimum would skip it)."""
    n = samples.times.size
    outs = [np.empty(n) for _ in range(3)]
    pad = np.full(1, -np.inf)

    def closed(bound: FloatArray) -> FloatArray:
        return np.concatenate([np.where(np.isnan(bound), -np.inf, bound), pad])

    _stretch_bounds_kernel(
        samples.times,
        np.ascontiguousarray(advance),
        np.ascontiguousarray(samples.index),
        closed(index_bound),
        closed(cone_bound),
        closed(joint_bound),
        *outs,
    )
    return outs[0], outs[1], outs[2]


def programme_poses(samples: SampledTrajectory, times: FloatArray) -> FloatArray:
    """Platform poses (M, 6) [m, rad] of the programmed path at programme times ``times`` (M,) [s]."""
    pieces = samples.pieces
    starts = np.array([p.start_s for p in pieces])
    t = np.clip(np.asarray(times, dtype=np.float64), 0.0, samples.duration_s)
    order = np.argsort(t, kind="stable")
    ts = t[order]
    which = np.clip(np.searchsorted(starts, ts, side="right") - 1, 0, len(pieces) - 1)
    bounds = np.searchsorted(which, np.arange(len(pieces) + 1))
    sorted_poses = np.empty((t.size, 6))
    for k, piece in enumerate(pieces):
        rows = slice(bounds[k], bounds[k + 1])
        if bounds[k + 1] == bounds[k]:
            continue
        local = np.minimum(ts[rows] - piece.start_s, piece.duration_s)
        if isinstance(piece.path, JointPath):  # timed on s; poses by DK of the joint line
            assert piece.profile is not None
            sorted_poses[rows] = _joint_line_poses(samples, piece.path, piece.profile.evaluate(local)[0], ts[rows])
            continue
        if isinstance(piece.path, LinearPath):
            assert piece.profile is not None
            programmed = piece.path.poses(piece.profile.evaluate(local)[0])
        else:  # holds, samples splines and blends run on the piece's own time
            programmed = piece.path.poses(local)
        # the programme's poses are TCP poses with a tool; the stop moves the platform
        sorted_poses[rows] = programmed if samples.tool is None else tcp_to_platform(programmed, samples.tool)
    out = np.empty_like(sorted_poses)
    out[order] = sorted_poses
    return out


def _joint_line_poses(samples: SampledTrajectory, path: JointPath, s: FloatArray, times: FloatArray) -> FloatArray:
    """Poses (M, 6) of a joint move's line at path parameters ``s`` (M,), each solved by direct
    kinematics from the sampled pose nearest its programme time ``times`` [s], so that every row
    stays on the assembly mode the samples follow (one far guess could land on another mode with
    the same joints). A row that does not converge or jumps is NaN (fail closed)."""
    from hexa_check.kinematics.direct import DK_OK, direct_sequences

    nearest = np.clip(np.rint(np.asarray(times) * samples.rate_hz).astype(np.intp), 0, samples.times.size - 1)
    guesses = samples.poses[nearest]  # platform poses, as direct kinematics gives them
    solution = direct_sequences(samples.robot, path.joints(s), guesses, np.ones(s.size, dtype=np.bool_), jump_m=0.05)
    return np.where((solution.status == DK_OK)[:, None], solution.poses, np.nan)


def stop_times(duration: float, period_s: float) -> FloatArray:
    """Cycle times of a stop [s]: every controller period from 0 and its end."""
    steps = int(np.floor(duration / period_s + 1e-9))
    t = np.arange(steps + 1, dtype=np.float64) * period_s
    if duration - t[-1] > 1e-12:
        t = np.append(t, duration)
    return t


@njit(cache=True, fastmath=_FAST)
def _advance_kernel(t, a, b, advance, out_x, out_sigma, out_alpha):
    """``_advance`` at every row, clipped at ``advance`` (the programme rests there)."""
    for m in range(t.shape[0]):
        x, s, al = _advance(t[m], a[m], b[m])
        if x >= advance[m]:
            x, s, al = advance[m], 0.0, 0.0
        out_x[m], out_sigma[m], out_alpha[m] = x, s, al


def stop_advance(
    t: FloatArray, a: FloatArray, b: FloatArray, advance: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Path advance [s of tau], path speed sigma [1] and its rate alpha [1/s] at stop times ``t``
    (M,), per row path limits ``a``, ``b`` and end ``advance`` (M,)."""
    outs = [np.empty(t.size) for _ in range(3)]
    _advance_kernel(
        np.ascontiguousarray(t, dtype=np.float64),
        np.ascontiguousarray(a, dtype=np.float64),
        np.ascontiguousarray(b, dtype=np.float64),
        np.ascontiguousarray(advance, dtype=np.float64),
        *outs,
    )
    return outs[0], outs[1], outs[2]
