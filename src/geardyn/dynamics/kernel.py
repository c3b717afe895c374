"""Compiled fixed-step RK4 kernel of eq. (37), batched over trajectories.

Design (docs/dynamics.md, "The kernel"):

* The step grid repeats every mesh period and contains every time-scheduled breakpoint,
  so the time-dependent coefficients are smooth inside every step; their values at the
  three RK4 nodes of each step come precomputed in ``tab`` (see :mod:`.tables`).
* The dead zones (3) are branchless: f(x, b) = x − min(max(x, −b), b).
* The dead-zone switches are the only state-dependent non-smoothness (the force is
  continuous, its slope jumps).  A step that straddles one is redone in pieces split at
  the crossing, located on the cubic Hermite interpolant of the switching function
  (coefficients inside the step from the quadratic through the three tabulated nodes).
  This restores fourth order (docs/dynamics.md has the step-halving table).
* Two batch paths, bit-identical to each other.  The scalar kernel (``integrate_block``,
  the reference, used for a single trajectory) is trajectory-major: each trajectory's
  tables ``tab[b]`` (steps × 3 nodes × quantities, ~30 kB at 256 steps) are contiguous
  and its 16 constants and 10 states live in registers (tuples) for its whole time loop.
  The SIMD path (``integrate_simd_block``, the default for batches) advances groups of 16,
  8 or 4 trajectories in lockstep with the RK4 vectorised across the group (lanes last
  and contiguous in one work array, so LLVM needs no runtime alias checks; see the
  section "SIMD lane blocks" below); steps that cross a dead-zone boundary are redone per
  lane by the scalar split-step code.  Blocks of trajectories run in parallel threads
  (``integrate_parallel``, ``integrate_simd_parallel``).  No allocation and no Python
  inside the time loop.

The kernel advances ``n_transient + n_record`` mesh periods.  During the recorded ones
it samples the Poincaré section (φ = 0, start of each period) and accumulates the
statistics ``S_*``; optionally it records every grid point (``traj``).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .tables import N_QUANTITIES, Q_BACKLASH, Q_ERROR_ACCEL, Q_FRICTION, Q_GAMMA, Q_STIFFNESS

# parameter rows of ``par`` (GearModel.parameter_vector)
(P_FM, P_2ZETA, P_RS, P_RP, P_KSY, P_CSY, P_BSY, P_KPY, P_CPY, P_BPY,
 P_KSX, P_CSX, P_BSX, P_KPX, P_CPX, P_BPX) = range(16)
# statistics columns
(S_X_MIN, S_X_MAX, S_X_SQ, S_F_MIN, S_F_MAX, S_F_INT, S_T_SEP, S_T_BACK, S_T_TOTAL) = range(9)
N_STATS = 9
# status codes (CF flag_values of the datasets)
STATUS_OK, STATUS_NONFINITE, STATUS_BOUND = 0, 1, 2
STATUS_MEANINGS = "ok diverged_non_finite diverged_bound_exceeded"

# Strict IEEE arithmetic (no fastmath): a trajectory's bits do not depend on its batch
# position, batch size or thread count, so any decomposition of a sweep gives the same data.
_JIT = dict(nogil=True, cache=True, error_model="numpy")
_MAX_SPLITS = 6


@nb.njit(inline="always", **_JIT)
def dead_zone(x, b):
    """Eq. (3): x − b (x > b), 0 (|x| ≤ b), x + b (x < −b), branch-free."""
    return x - min(max(x, -b), b)


@nb.njit(inline="always", **_JIT)
def _deriv(y0, y1, y2, y3, y4, y5, y6, y7, y8, y9, k, gam, s, bh, edd, p):
    """Right-hand side of eq. (37) for one trajectory; returns (dy, F̄_N)."""
    delta = y0 + y2 - y4
    f = k * dead_zone(delta, bh) + p[P_2ZETA] * (y1 + y3 - y5)
    a0 = p[P_FM] - edd - (1.0 + gam) * f
    a2 = -p[P_CSY] * y3 - p[P_KSY] * dead_zone(y2, p[P_BSY]) - p[P_RS] * f
    a4 = -p[P_CPY] * y5 - p[P_KPY] * dead_zone(y4, p[P_BPY]) + p[P_RP] * f
    a6 = -p[P_CSX] * y7 - p[P_KSX] * dead_zone(y6, p[P_BSX]) - p[P_RS] * f * s
    a8 = -p[P_CPX] * y9 - p[P_KPX] * dead_zone(y8, p[P_BPX]) + p[P_RP] * f * s
    return y1, a0, y3, a2, y5, a4, y7, a6, y9, a8


@nb.njit(inline="always", **_JIT)
def _rk4_sum(y, w, k1, k2, k3, k4):
    """The RK4 update y + w (k1 + 2 (k2 + k3) + k4) of a 10-state tuple, w = h/6."""
    return (y[0] + w * (k1[0] + 2.0 * (k2[0] + k3[0]) + k4[0]),
            y[1] + w * (k1[1] + 2.0 * (k2[1] + k3[1]) + k4[1]),
            y[2] + w * (k1[2] + 2.0 * (k2[2] + k3[2]) + k4[2]),
            y[3] + w * (k1[3] + 2.0 * (k2[3] + k3[3]) + k4[3]),
            y[4] + w * (k1[4] + 2.0 * (k2[4] + k3[4]) + k4[4]),
            y[5] + w * (k1[5] + 2.0 * (k2[5] + k3[5]) + k4[5]),
            y[6] + w * (k1[6] + 2.0 * (k2[6] + k3[6]) + k4[6]),
            y[7] + w * (k1[7] + 2.0 * (k2[7] + k3[7]) + k4[7]),
            y[8] + w * (k1[8] + 2.0 * (k2[8] + k3[8]) + k4[8]),
            y[9] + w * (k1[9] + 2.0 * (k2[9] + k3[9]) + k4[9]))


@nb.njit(inline="always", **_JIT)
def _rk4(y, h, q0, qm, q1, p):
    """One classical RK4 step of length h; q0/qm/q1 = coefficients at start/mid/end."""
    k1 = _deriv(y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7], y[8], y[9],
                q0[0], q0[1], q0[2], q0[3], q0[4], p)
    c = 0.5 * h
    k2 = _deriv(y[0] + c * k1[0], y[1] + c * k1[1], y[2] + c * k1[2], y[3] + c * k1[3],
                y[4] + c * k1[4], y[5] + c * k1[5], y[6] + c * k1[6], y[7] + c * k1[7],
                y[8] + c * k1[8], y[9] + c * k1[9], qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k3 = _deriv(y[0] + c * k2[0], y[1] + c * k2[1], y[2] + c * k2[2], y[3] + c * k2[3],
                y[4] + c * k2[4], y[5] + c * k2[5], y[6] + c * k2[6], y[7] + c * k2[7],
                y[8] + c * k2[8], y[9] + c * k2[9], qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k4 = _deriv(y[0] + h * k3[0], y[1] + h * k3[1], y[2] + h * k3[2], y[3] + h * k3[3],
                y[4] + h * k3[4], y[5] + h * k3[5], y[6] + h * k3[6], y[7] + h * k3[7],
                y[8] + h * k3[8], y[9] + h * k3[9], q1[0], q1[1], q1[2], q1[3], q1[4], p)
    return _rk4_sum(y, h / 6.0, k1, k2, k3, k4)


@nb.njit(inline="always", **_JIT)
def _jv(y0, y2, y4, v0, v1, v2, v3, v4, v5, k, gam, bh, p):
    """Tangent-linear eq. (37) of the coupled δ-subsystem (X_sp, Y_s, Y_p): J(y)·v.

    The dead-zone slopes are 0 inside and 1 outside; the force is continuous across the
    switch and the friction reversal is time-scheduled, so no saltation term arises."""
    delta = y0 + y2 - y4
    slope = 1.0 if abs(delta) > bh else 0.0
    df = k * slope * (v0 + v2 - v4) + p[P_2ZETA] * (v1 + v3 - v5)
    ss = 1.0 if abs(y2) > p[P_BSY] else 0.0
    sp = 1.0 if abs(y4) > p[P_BPY] else 0.0
    return (v1, -(1.0 + gam) * df,
            v3, -p[P_CSY] * v3 - p[P_KSY] * ss * v2 - p[P_RS] * df,
            v5, -p[P_CPY] * v5 - p[P_KPY] * sp * v4 + p[P_RP] * df)


@nb.njit(inline="always", **_JIT)
def _axpy6(v, c, k):
    return (v[0] + c * k[0], v[1] + c * k[1], v[2] + c * k[2], v[3] + c * k[3],
            v[4] + c * k[4], v[5] + c * k[5])


@nb.njit(inline="always", **_JIT)
def _axpy10(y, c, k):
    return (y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2], y[3] + c * k[3],
            y[4] + c * k[4], y[5] + c * k[5], y[6] + c * k[6], y[7] + c * k[7],
            y[8] + c * k[8], y[9] + c * k[9])


@nb.njit(inline="always", **_JIT)
def _rk4_tangent(y, v, h, q0, qm, q1, p):
    """One RK4 step of the state y and, along the same stages, of the tangent vector v.

    The state part is the same arithmetic as :func:`_rk4` (bit for bit), so the state
    derivatives are evaluated once for both."""
    c = 0.5 * h
    k1y = _deriv(y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7], y[8], y[9],
                 q0[0], q0[1], q0[2], q0[3], q0[4], p)
    k1 = _jv(y[0], y[2], y[4], v[0], v[1], v[2], v[3], v[4], v[5], q0[0], q0[1], q0[3], p)
    y2 = _axpy10(y, c, k1y)
    v2 = _axpy6(v, c, k1)
    k2y = _deriv(y2[0], y2[1], y2[2], y2[3], y2[4], y2[5], y2[6], y2[7], y2[8], y2[9],
                 qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k2 = _jv(y2[0], y2[2], y2[4], v2[0], v2[1], v2[2], v2[3], v2[4], v2[5], qm[0], qm[1], qm[3], p)
    y3 = _axpy10(y, c, k2y)
    v3 = _axpy6(v, c, k2)
    k3y = _deriv(y3[0], y3[1], y3[2], y3[3], y3[4], y3[5], y3[6], y3[7], y3[8], y3[9],
                 qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k3 = _jv(y3[0], y3[2], y3[4], v3[0], v3[1], v3[2], v3[3], v3[4], v3[5], qm[0], qm[1], qm[3], p)
    y4 = _axpy10(y, h, k3y)
    v4 = _axpy6(v, h, k3)
    k4y = _deriv(y4[0], y4[1], y4[2], y4[3], y4[4], y4[5], y4[6], y4[7], y4[8], y4[9],
                 q1[0], q1[1], q1[2], q1[3], q1[4], p)
    k4 = _jv(y4[0], y4[2], y4[4], v4[0], v4[1], v4[2], v4[3], v4[4], v4[5], q1[0], q1[1], q1[3], p)
    w = h / 6.0
    yn = _rk4_sum(y, w, k1y, k2y, k3y, k4y)
    vn = (v[0] + w * (k1[0] + 2.0 * (k2[0] + k3[0]) + k4[0]),
          v[1] + w * (k1[1] + 2.0 * (k2[1] + k3[1]) + k4[1]),
          v[2] + w * (k1[2] + 2.0 * (k2[2] + k3[2]) + k4[2]),
          v[3] + w * (k1[3] + 2.0 * (k2[3] + k3[3]) + k4[3]),
          v[4] + w * (k1[4] + 2.0 * (k2[4] + k3[4]) + k4[4]),
          v[5] + w * (k1[5] + 2.0 * (k2[5] + k3[5]) + k4[5]))
    return yn, vn


@nb.njit(inline="always", **_JIT)
def _node(tab, i, node, b):
    return (tab[b, i, node, 0], tab[b, i, node, 1], tab[b, i, node, 2],
            tab[b, i, node, 3], tab[b, i, node, 4])


@nb.njit(inline="always", **_JIT)
def _quad(tab, i, b, s):
    """Coefficients at fraction s ∈ [0, 1] of step i: quadratic through the 3 nodes."""
    l0 = 2.0 * (s - 0.5) * (s - 1.0)
    l1 = -4.0 * s * (s - 1.0)
    l2 = 2.0 * s * (s - 0.5)
    return (l0 * tab[b, i, 0, 0] + l1 * tab[b, i, 1, 0] + l2 * tab[b, i, 2, 0],
            l0 * tab[b, i, 0, 1] + l1 * tab[b, i, 1, 1] + l2 * tab[b, i, 2, 1],
            l0 * tab[b, i, 0, 2] + l1 * tab[b, i, 1, 2] + l2 * tab[b, i, 2, 2],
            l0 * tab[b, i, 0, 3] + l1 * tab[b, i, 1, 3] + l2 * tab[b, i, 2, 3],
            l0 * tab[b, i, 0, 4] + l1 * tab[b, i, 1, 4] + l2 * tab[b, i, 2, 4])


@nb.njit(**_JIT)
def _hermite_root(g0, g1, d0, d1):
    """Root in (0, 1) of the cubic Hermite p(0)=g0, p(1)=g1, p'(0)=d0, p'(1)=d1 (g0 g1 < 0).

    Newton from the secant guess, safeguarded by bisection of the bracket."""
    lo, hi = 0.0, 1.0
    s = g0 / (g0 - g1)
    tol = 1e-15 * (abs(g0) + abs(g1))
    for _ in range(40):
        s2 = s * s
        s3 = s2 * s
        p = ((2.0 * s3 - 3.0 * s2 + 1.0) * g0 + (s3 - 2.0 * s2 + s) * d0
             + (-2.0 * s3 + 3.0 * s2) * g1 + (s3 - s2) * d1)
        if abs(p) <= tol:
            break
        if (p < 0.0) == (g0 < 0.0):
            lo = s
        else:
            hi = s
        dp = ((6.0 * s2 - 6.0 * s) * g0 + (3.0 * s2 - 4.0 * s + 1.0) * d0
              + (-6.0 * s2 + 6.0 * s) * g1 + (3.0 * s2 - 2.0 * s) * d1)
        sn = s - p / dp if dp != 0.0 else -1.0
        if not (lo < sn < hi):
            sn = 0.5 * (lo + hi)
        if abs(sn - s) < 1e-14:
            s = sn
            break
        s = sn
    return s


@nb.njit(**_JIT)
def _first_crossing(ya, yb, qa, qb, h, p):
    """Fraction θ ∈ (0, 1) of the step [a, b] at which the first dead-zone boundary is
    crossed (−1 if none).  Switching functions: δ ∓ b̄_h and Y_s, Y_p, X_s, X_p ∓ their
    half clearances; derivatives from eq. (37) at both ends (dδ/dτ = X′ + Y_s′ − Y_p′)."""
    theta = 2.0
    bh_a, bh_b = qa[3], qb[3]
    dbh = (bh_b - bh_a)  # per unit fraction of the step
    da = ya[0] + ya[2] - ya[4]
    db = yb[0] + yb[2] - yb[4]
    vda = h * (ya[1] + ya[3] - ya[5])
    vdb = h * (yb[1] + yb[3] - yb[5])
    if bh_a > 0.0 or bh_b > 0.0:
        for sign in (-1.0, 1.0):
            g0 = da + sign * bh_a
            g1 = db + sign * bh_b
            if g0 * g1 < 0.0:
                t = _hermite_root(g0, g1, vda + sign * dbh, vdb + sign * dbh)
                if 1e-12 < t < theta:
                    theta = t
    for (ix, iv, ib) in ((2, 3, P_BSY), (4, 5, P_BPY), (6, 7, P_BSX), (8, 9, P_BPX)):
        clr = p[ib]
        if clr > 0.0:
            for sign in (-1.0, 1.0):
                g0 = ya[ix] + sign * clr
                g1 = yb[ix] + sign * clr
                if g0 * g1 < 0.0:
                    t = _hermite_root(g0, g1, h * ya[iv], h * yb[iv])
                    if 1e-12 < t < theta:
                        theta = t
    return theta if theta <= 1.0 else -1.0


@nb.njit(inline="always", **_JIT)
def _region(x, b):
    """−1, 0, +1: below, inside, above the dead zone [−b, b]."""
    return (x > b) - (x < -b)


@nb.njit(inline="always", **_JIT)
def _regions_changed(ya, yb, bh_a, bh_b, p):
    """Cheap gate: did any of the five dead zones change region over the step?"""
    return ((_region(ya[0] + ya[2] - ya[4], bh_a) != _region(yb[0] + yb[2] - yb[4], bh_b))
            | (_region(ya[2], p[P_BSY]) != _region(yb[2], p[P_BSY]))
            | (_region(ya[4], p[P_BPY]) != _region(yb[4], p[P_BPY]))
            | (_region(ya[6], p[P_BSX]) != _region(yb[6], p[P_BSX]))
            | (_region(ya[8], p[P_BPX]) != _region(yb[8], p[P_BPX])))


@nb.njit(**_JIT)
def _split_step(y, v, tangent, theta, tab, i, h, p, b):
    """Redo step i in pieces: first to the crossing at fraction ``theta`` (found on the
    full step), then on, splitting at each further crossing (at most _MAX_SPLITS).
    The tangent vector ``v`` (if ``tangent``) follows the same pieces."""
    s0 = 0.0
    yt, vt = y, v
    for _ in range(_MAX_SPLITS):
        s1 = s0 + theta * (1.0 - s0)
        hq = (s1 - s0) * h
        qa, qm, qb = _quad(tab, i, b, s0), _quad(tab, i, b, 0.5 * (s0 + s1)), _quad(tab, i, b, s1)
        if tangent:
            y, v = _rk4_tangent(y, v, hq, qa, qm, qb, p)
        else:
            y = _rk4(y, hq, qa, qm, qb, p)
        s0 = s1
        qa = _quad(tab, i, b, s0)
        qm = _quad(tab, i, b, 0.5 * (s0 + 1.0))
        q1 = _node(tab, i, 2, b)
        rem = (1.0 - s0) * h
        if tangent:
            yt, vt = _rk4_tangent(y, v, rem, qa, qm, q1, p)
        else:
            yt, vt = _rk4(y, rem, qa, qm, q1, p), v
        theta = _first_crossing(y, yt, qa, q1, rem, p)
        if theta < 0.0:
            break
    return yt, vt


@nb.njit(inline="always", **_JIT)
def _params(par, b):
    """The 16 constants of trajectory b as a tuple (kept in registers by the time loop)."""
    return (par[b, 0], par[b, 1], par[b, 2], par[b, 3], par[b, 4], par[b, 5], par[b, 6],
            par[b, 7], par[b, 8], par[b, 9], par[b, 10], par[b, 11], par[b, 12], par[b, 13],
            par[b, 14], par[b, 15])


@nb.njit(inline="always", **_JIT)
def _force(y, q, p):
    """Dimensionless mesh force F̄_N (eq. (4)) at state y with coefficients q."""
    return q[0] * dead_zone(y[0] + y[2] - y[4], q[3]) + p[P_2ZETA] * (y[1] + y[3] - y[5])


@nb.njit(inline="always", **_JIT)
def _divergence(y, bound):
    """Status of a state: non-finite (any entry), beyond ``bound`` (any |entry|), or ok."""
    status = STATUS_OK
    for k in range(10):
        if not np.isfinite(y[k]):
            return STATUS_NONFINITE
        if abs(y[k]) > bound:
            status = STATUS_BOUND
    return status


@nb.njit(inline="always", **_JIT)
def _freeze(b, rec, n_record, tangent, Y, poincare, stats, lle):
    """Outputs of a diverged trajectory b at record period ``rec`` (< 0: in the transient):
    state 0 (the caller restarts the chain), this and later Poincaré points, the
    statistics and λ1 NaN."""
    for k in range(10):
        Y[b, k] = 0.0
    for r in range(max(rec, 0), n_record):
        for k in range(10):
            poincare[b, r, k] = np.nan
    for col in range(N_STATS):
        stats[b, col] = np.nan
    if tangent:
        lle[b] = np.nan


@nb.njit(**_JIT)
def _integrate_one(Y, tab, h, par, n_transient, n_record, locate, bound,
                   poincare, stats, status, traj, traj_force, lle, b):
    """The whole time loop of trajectory b (see :func:`integrate_block`)."""
    n_steps = h.shape[1]
    tangent = lle.shape[0] > 0
    record_traj = traj.shape[1] > 0
    p = _params(par, b)
    y = (Y[b, 0], Y[b, 1], Y[b, 2], Y[b, 3], Y[b, 4], Y[b, 5], Y[b, 6], Y[b, 7], Y[b, 8], Y[b, 9])
    c = 1.0 / np.sqrt(6.0)
    v = (c, c, c, c, c, c)
    x_min, x_max, x_sq = np.inf, -np.inf, 0.0
    f_min, f_max, f_int = np.inf, -np.inf, 0.0
    t_sep, t_back, t_total, log_growth = 0.0, 0.0, 0.0, 0.0
    status[b] = STATUS_OK
    for period in range(n_transient + n_record):
        rec = period - n_transient
        if rec >= 0:
            for k in range(10):
                poincare[b, rec, k] = y[k]
            if record_traj:
                j = rec * n_steps
                for k in range(10):
                    traj[b, j, k] = y[k]
                traj_force[b, j] = _force(y, _node(tab, 0, 0, b), p)
        for i in range(n_steps):
            hi = h[b, i]
            q0, qm, q1 = _node(tab, i, 0, b), _node(tab, i, 1, b), _node(tab, i, 2, b)
            if tangent:
                yn, vn = _rk4_tangent(y, v, hi, q0, qm, q1, p)
            else:
                yn, vn = _rk4(y, hi, q0, qm, q1, p), v
            if locate and _regions_changed(y, yn, q0[3], q1[3], p):
                theta = _first_crossing(y, yn, q0, q1, hi, p)
                if theta > 0.0:
                    yn, vn = _split_step(y, v, tangent, theta, tab, i, hi, p, b)
            y, v = yn, vn
            if rec >= 0:
                delta = y[0] + y[2] - y[4]
                f = _force(y, q1, p)
                x_min = min(x_min, y[0])
                x_max = max(x_max, y[0])
                x_sq += y[0] * y[0] * hi
                f_min = min(f_min, f)
                f_max = max(f_max, f)
                f_int += f * hi
                t_total += hi
                if delta < -q1[3]:
                    t_back += hi
                elif delta <= q1[3]:
                    t_sep += hi
                if record_traj:
                    j = rec * n_steps + i + 1
                    for k in range(10):
                        traj[b, j, k] = y[k]
                    traj_force[b, j] = f
        if tangent:  # renormalise once per period (Benettin)
            norm = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2 + v[3] ** 2 + v[4] ** 2 + v[5] ** 2)
            if rec >= 0:
                log_growth += np.log(norm)
            w = 1.0 / norm
            v = (v[0] * w, v[1] * w, v[2] * w, v[3] * w, v[4] * w, v[5] * w)
        # divergence check once per period: non-finite or beyond the bound
        status[b] = _divergence(y, bound)
        if status[b] != STATUS_OK:  # freeze: records stay NaN, the caller restarts
            _freeze(b, rec, n_record, tangent, Y, poincare, stats, lle)
            return
    for k in range(10):
        Y[b, k] = y[k]
    stats[b, S_X_MIN], stats[b, S_X_MAX], stats[b, S_X_SQ] = x_min, x_max, x_sq
    stats[b, S_F_MIN], stats[b, S_F_MAX], stats[b, S_F_INT] = f_min, f_max, f_int
    stats[b, S_T_SEP], stats[b, S_T_BACK], stats[b, S_T_TOTAL] = t_sep, t_back, t_total
    if tangent:
        lle[b] = log_growth / max(n_record, 1)


@nb.njit(**_JIT)
def integrate_block(Y, tab, h, par, n_transient, n_record, locate, bound,
                    poincare, stats, status, traj, traj_force, lle, b0, b1):
    """Advance trajectories b0 ≤ b < b1, one after the other, in one thread.

    Y : (B, 10) state, updated in place.  tab : (B, N, 3, Q) phase tables.  h : (B, N)
    step lengths in τ.  par : (B, 16) constants.  poincare : (B, n_record, 10) out.
    stats : (B, N_STATS) out.  status : (B,) int8 out.  traj : (B, T, 10) with
    T = n_record·N + 1, or T = 0; traj_force : (B, T).  lle : (B,) out, or size 0: the
    largest Lyapunov exponent of the coupled δ-subsystem per mesh period over the recorded
    periods, from a tangent vector renormalised every period (Benettin).  A diverged
    trajectory is frozen (state zeroed, NaN records) at the end of the period it
    diverged in.
    """
    for b in range(b0, b1):
        _integrate_one(Y, tab, h, par, n_transient, n_record, locate, bound,
                       poincare, stats, status, traj, traj_force, lle, b)


@nb.njit(parallel=True, **_JIT)
def integrate_parallel(Y, tab, h, par, n_transient, n_record, locate, bound,
                       poincare, stats, status, traj, traj_force, lle, block):
    """:func:`integrate_block` over blocks of ``block`` trajectories in parallel threads."""
    n = Y.shape[0]
    n_blocks = (n + block - 1) // block
    for k in nb.prange(n_blocks):
        integrate_block(Y, tab, h, par, n_transient, n_record, locate, bound,
                        poincare, stats, status, traj, traj_force, lle, k * block,
                        min(n, (k + 1) * block))


# ---------------------------------------------------------------------------------------
# SIMD lane blocks: W trajectories (W = 4, 8, 16, a compile-time constant of each
# specialisation) advanced in lockstep, the RK4 vectorised across them.
#
# Why the earlier layouts stayed scalar (LLVM loop-vectoriser remarks, numba 0.68 /
# LLVM 22): numba gives array arguments no ``noalias``, so a lane loop that reads tables
# and parameters from some arrays and stores states into another needs runtime pointer
# checks, one per pair of rows (the row strides of 2-D arrays are runtime values).  Over
# the whole batch (a runtime trip count) that is "too many memory checks needed"; over a
# fixed block of 8 lanes (a trip count below 16, a "tiny" loop) LLVM allows no runtime
# checks at all ("runtime pointer checks needed ... -Os/-Oz").  Here every lane loop
# touches one array only, the work array ``w`` (row r of lane l at ``w[r * W + l]``, W a
# compile-time constant, so every offset is constant): the dependence analysis then
# proves the lanes independent without checks, and the loops vectorise (``<4 x double>``,
# ymm: LLVM prefers 256-bit vectors on this CPU).  The phase tables of a group are copied
# lane-major once (``tabl[N, 16 · W]``, row 15 = step length) and each step's 16 rows
# are copied into ``w``.  The lane loops are straight-line code (dead zones are min/max,
# region tests and slopes are selects): the same IEEE operations in the same order as the
# scalar kernel (no fastmath, no FMA contraction), so every lane is bit-identical to it.
# Steps that cross a dead-zone boundary (a per-lane flag from a vector pass) are redone
# for that lane alone by the scalar split-step code from the saved start state.
(_R_Y, _R_V, _R_YN, _R_VN, _R_P, _R_Q, _R_H, _R_FLAG, _R_FORCE, _R_S) = (
    0, 10, 16, 26, 32, 48, 63, 64, 65, 66)
_N_ROWS = _R_S + N_STATS


@nb.njit(inline="always", **_JIT)
def _w10(w, r, l, W):
    return (w[r * W + l], w[(r + 1) * W + l], w[(r + 2) * W + l],
            w[(r + 3) * W + l], w[(r + 4) * W + l], w[(r + 5) * W + l],
            w[(r + 6) * W + l], w[(r + 7) * W + l], w[(r + 8) * W + l],
            w[(r + 9) * W + l])


@nb.njit(inline="always", **_JIT)
def _w6(w, r, l, W):
    return (w[r * W + l], w[(r + 1) * W + l], w[(r + 2) * W + l],
            w[(r + 3) * W + l], w[(r + 4) * W + l], w[(r + 5) * W + l])


@nb.njit(inline="always", **_JIT)
def _w5(w, r, l, W):
    return (w[r * W + l], w[(r + 1) * W + l], w[(r + 2) * W + l],
            w[(r + 3) * W + l], w[(r + 4) * W + l])


@nb.njit(inline="always", **_JIT)
def _wp(w, l, W):
    r = _R_P
    return (w[r * W + l], w[(r + 1) * W + l], w[(r + 2) * W + l],
            w[(r + 3) * W + l], w[(r + 4) * W + l], w[(r + 5) * W + l],
            w[(r + 6) * W + l], w[(r + 7) * W + l], w[(r + 8) * W + l],
            w[(r + 9) * W + l], w[(r + 10) * W + l], w[(r + 11) * W + l],
            w[(r + 12) * W + l], w[(r + 13) * W + l], w[(r + 14) * W + l],
            w[(r + 15) * W + l])


@nb.njit(**_JIT)
def _lanes_rk4(w, W):
    """Vector pass: rows YN = RK4 step of rows Y for every lane."""
    for l in range(W):
        yn = _rk4(_w10(w, _R_Y, l, W), w[_R_H * W + l], _w5(w, _R_Q, l, W),
                  _w5(w, _R_Q + 5, l, W), _w5(w, _R_Q + 10, l, W), _wp(w, l, W))
        for k in range(10):
            w[(_R_YN + k) * W + l] = yn[k]


@nb.njit(**_JIT)
def _lanes_rk4_tangent(w, W):
    """Vector pass with the tangent: rows YN, VN from rows Y, V for every lane."""
    for l in range(W):
        yn, vn = _rk4_tangent(_w10(w, _R_Y, l, W), _w6(w, _R_V, l, W), w[_R_H * W + l],
                              _w5(w, _R_Q, l, W), _w5(w, _R_Q + 5, l, W), _w5(w, _R_Q + 10, l, W),
                              _wp(w, l, W))
        for k in range(10):
            w[(_R_YN + k) * W + l] = yn[k]
        for k in range(6):
            w[(_R_VN + k) * W + l] = vn[k]


@nb.njit(inline="always", **_JIT)
def _regionf(x, b):
    return (1.0 if x > b else 0.0) - (1.0 if x < -b else 0.0)


@nb.njit(**_JIT)
def _lanes_gate(w, W):
    """Row FLAG = 1 where :func:`_regions_changed` (same tests, as selects)."""
    for l in range(W):
        y, yn, p = _w10(w, _R_Y, l, W), _w10(w, _R_YN, l, W), _wp(w, l, W)
        bh_a, bh_b = w[(_R_Q + 3) * W + l], w[(_R_Q + 13) * W + l]
        c = ((_regionf(y[0] + y[2] - y[4], bh_a) != _regionf(yn[0] + yn[2] - yn[4], bh_b))
             | (_regionf(y[2], p[P_BSY]) != _regionf(yn[2], p[P_BSY]))
             | (_regionf(y[4], p[P_BPY]) != _regionf(yn[4], p[P_BPY]))
             | (_regionf(y[6], p[P_BSX]) != _regionf(yn[6], p[P_BSX]))
             | (_regionf(y[8], p[P_BPX]) != _regionf(yn[8], p[P_BPX])))
        w[_R_FLAG * W + l] = 1.0 if c else 0.0


@nb.njit(**_JIT)
def _lanes_accept(w, record, W):
    """Rows Y, V = YN, VN; with ``record`` also the statistics (as the scalar kernel)."""
    for l in range(W):
        if record:
            y, p = _w10(w, _R_YN, l, W), _wp(w, l, W)
            hi, bh1 = w[_R_H * W + l], w[(_R_Q + 13) * W + l]
            delta = y[0] + y[2] - y[4]
            f = w[(_R_Q + 10) * W + l] * dead_zone(delta, bh1) + p[P_2ZETA] * (y[1] + y[3] - y[5])
            w[_R_FORCE * W + l] = f
            s = _R_S * W + l
            w[s + S_X_MIN * W] = min(w[s + S_X_MIN * W], y[0])
            w[s + S_X_MAX * W] = max(w[s + S_X_MAX * W], y[0])
            w[s + S_X_SQ * W] = w[s + S_X_SQ * W] + y[0] * y[0] * hi
            w[s + S_F_MIN * W] = min(w[s + S_F_MIN * W], f)
            w[s + S_F_MAX * W] = max(w[s + S_F_MAX * W], f)
            w[s + S_F_INT * W] = w[s + S_F_INT * W] + f * hi
            w[s + S_T_TOTAL * W] = w[s + S_T_TOTAL * W] + hi
            # t_* start at +0 and only grow, so adding 0.0 is exact (= the scalar branches)
            w[s + S_T_BACK * W] = w[s + S_T_BACK * W] + (hi if delta < -bh1 else 0.0)
            w[s + S_T_SEP * W] = w[s + S_T_SEP * W] + (
                hi if (delta >= -bh1) & (delta <= bh1) else 0.0)
        for k in range(16):
            w[(_R_Y + k) * W + l] = w[(_R_YN + k) * W + l]


@nb.njit(**_JIT)
def _integrate_lanes(Y, tab, h, par, n_transient, n_record, locate, bound,
                     poincare, stats, status, traj, traj_force, lle, b0, b1, W):
    """The whole time loop of trajectories b0 ≤ b < b1 ≤ b0 + W in lockstep (lanes
    past b1 are padding: copies of b1 − 1 whose results are discarded)."""
    n_steps = h.shape[1]
    tangent = lle.shape[0] > 0
    record_traj = traj.shape[1] > 0
    nl = b1 - b0
    w = np.zeros(_N_ROWS * W)
    tabl = np.empty((n_steps, 16 * W))
    active = np.zeros(W, dtype=np.bool_)
    log_growth = np.zeros(W)
    c = 1.0 / np.sqrt(6.0)
    for l in range(W):
        b = b0 + min(l, nl - 1)
        active[l] = l < nl
        for i in range(n_steps):
            for node in range(3):
                for q in range(N_QUANTITIES):
                    tabl[i, (node * N_QUANTITIES + q) * W + l] = tab[b, i, node, q]
            tabl[i, 15 * W + l] = h[b, i]
        for k in range(10):
            w[(_R_Y + k) * W + l] = Y[b, k]
        for k in range(6):
            w[(_R_V + k) * W + l] = c
        for k in range(16):
            w[(_R_P + k) * W + l] = par[b, k]
        for col, v0 in ((S_X_MIN, np.inf), (S_X_MAX, -np.inf), (S_F_MIN, np.inf),
                        (S_F_MAX, -np.inf)):
            w[(_R_S + col) * W + l] = v0
        if active[l]:
            status[b] = STATUS_OK
    for period in range(n_transient + n_record):
        rec = period - n_transient
        if rec >= 0:
            for l in range(nl):
                if active[l]:
                    b = b0 + l
                    y = _w10(w, _R_Y, l, W)
                    for k in range(10):
                        poincare[b, rec, k] = y[k]
                    if record_traj:
                        j = rec * n_steps
                        for k in range(10):
                            traj[b, j, k] = y[k]
                        traj_force[b, j] = _force(y, _node(tab, 0, 0, b), _params(par, b))
        for i in range(n_steps):
            for j in range(16 * W):  # this step's node coefficients and step lengths
                w[_R_Q * W + j] = tabl[i, j]
            if tangent:
                _lanes_rk4_tangent(w, W)
            else:
                _lanes_rk4(w, W)
            if locate:
                _lanes_gate(w, W)
                for l in range(nl):
                    if w[_R_FLAG * W + l] != 0.0 and active[l]:
                        b = b0 + l
                        p = _params(par, b)
                        y, yn = _w10(w, _R_Y, l, W), _w10(w, _R_YN, l, W)
                        q0, q1 = _node(tab, i, 0, b), _node(tab, i, 2, b)
                        theta = _first_crossing(y, yn, q0, q1, h[b, i], p)
                        if theta > 0.0:
                            yn, vn = _split_step(y, _w6(w, _R_V, l, W), tangent, theta, tab, i,
                                                 h[b, i], p, b)
                            for k in range(10):
                                w[(_R_YN + k) * W + l] = yn[k]
                            for k in range(6):
                                w[(_R_VN + k) * W + l] = vn[k]
            _lanes_accept(w, rec >= 0, W)
            if record_traj and rec >= 0:
                j = rec * n_steps + i + 1
                for l in range(nl):
                    if active[l]:
                        for k in range(10):
                            traj[b0 + l, j, k] = w[(_R_Y + k) * W + l]
                        traj_force[b0 + l, j] = w[_R_FORCE * W + l]
        any_active = False
        for l in range(W):
            if tangent:  # renormalise once per period (Benettin)
                v = _w6(w, _R_V, l, W)
                norm = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2 + v[3] ** 2 + v[4] ** 2
                               + v[5] ** 2)
                if rec >= 0:
                    log_growth[l] += np.log(norm)
                wn = 1.0 / norm
                for k in range(6):
                    w[(_R_V + k) * W + l] = v[k] * wn
            if not active[l]:
                continue
            b = b0 + l
            status[b] = _divergence(_w10(w, _R_Y, l, W), bound)
            if status[b] != STATUS_OK:  # freeze, as the scalar kernel
                _freeze(b, rec, n_record, tangent, Y, poincare, stats, lle)
                active[l] = False
                for k in range(16):  # the lane runs on harmlessly from rest
                    w[(_R_Y + k) * W + l] = 0.0
                for k in range(6):
                    w[(_R_V + k) * W + l] = c
            any_active |= active[l]
        if not any_active:
            return
    for l in range(nl):
        if active[l]:
            b = b0 + l
            for k in range(10):
                Y[b, k] = w[(_R_Y + k) * W + l]
            for col in range(N_STATS):
                stats[b, col] = w[(_R_S + col) * W + l]
            if tangent:
                lle[b] = log_growth[l] / max(n_record, 1)


@nb.njit(**_JIT)
def integrate_simd_block(Y, tab, h, par, n_transient, n_record, locate, bound,
                         poincare, stats, status, traj, traj_force, lle, b0, b1, lanes=0):
    """As :func:`integrate_block` (same arguments, bit-identical results), with the
    trajectories advanced in lockstep groups of 16, 8 or 4 lanes, the RK4 vectorised
    across each group.  ``lanes`` = 0: groups of 16 while at least 16 remain, then one
    of 8 (5-15 left; padded below 8), then 4 (2-4 left, padded), a last single
    trajectory by the scalar kernel; 4, 8 or 16: that width only (padded; tests)."""
    g = b0
    while g < b1:
        r = b1 - g
        if lanes == 16 or (lanes == 0 and r >= 16):
            n = min(r, 16)
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, locate, bound,
                             poincare, stats, status, traj, traj_force, lle, g, g + n, 16)
        elif lanes == 8 or (lanes == 0 and r >= 5):
            n = min(r, 8)
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, locate, bound,
                             poincare, stats, status, traj, traj_force, lle, g, g + n, 8)
        elif lanes == 4 or (lanes == 0 and r >= 2):
            n = min(r, 4)
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, locate, bound,
                             poincare, stats, status, traj, traj_force, lle, g, g + n, 4)
        else:
            n = 1
            _integrate_one(Y, tab, h, par, n_transient, n_record, locate, bound,
                           poincare, stats, status, traj, traj_force, lle, g)
        g += n


@nb.njit(parallel=True, **_JIT)
def integrate_simd_parallel(Y, tab, h, par, n_transient, n_record, locate, bound,
                            poincare, stats, status, traj, traj_force, lle, block, lanes=0):
    """:func:`integrate_simd_block` over blocks of ``block`` trajectories in parallel threads."""
    n = Y.shape[0]
    n_blocks = (n + block - 1) // block
    for k in nb.prange(n_blocks):
        integrate_simd_block(Y, tab, h, par, n_transient, n_record, locate, bound,
                             poincare, stats, status, traj, traj_force, lle, k * block,
                             min(n, (k + 1) * block), lanes)


def allocate_outputs(n_batch: int, n_record: int, n_steps: int, record_trajectory: bool,
                     lyapunov: bool = False):
    """Output arrays for :func:`integrate_block` (poincare, stats, status, traj, force, lle)."""
    t = n_record * n_steps + 1 if record_trajectory else 0
    return (np.full((n_batch, n_record, 10), np.nan), np.zeros((n_batch, N_STATS)),
            np.zeros(n_batch, dtype=np.int8), np.zeros((n_batch, t, 10)),
            np.zeros((n_batch, t)), np.full(n_batch if lyapunov else 0, np.nan))


assert N_QUANTITIES == 5 and (Q_STIFFNESS, Q_GAMMA, Q_FRICTION, Q_BACKLASH, Q_ERROR_ACCEL) == (0, 1, 2, 3, 4)
