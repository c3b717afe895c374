"""The SIMD driver: groups of W trajectories (W = 4, 8, 16, a compile-time constant of
each specialisation) advanced in lockstep, the RK4 step vectorised across the lanes.

Layout: every lane loop touches one array only, the work array ``w`` (row r of lane l at
``w[r * W + l]``; W constant, so every offset is constant).  Why: numba gives array
arguments no ``noalias``, so a lane loop that reads tables and constants from some arrays
and stores states into another needs a runtime pointer check per pair of rows (their
strides are runtime values); LLVM allows none for a tiny fixed trip count (W < 16) and too
many for a runtime one, and the loop stays scalar.  With one array the dependence analysis
proves the lanes independent and the loops vectorise (``<4 x double>``, LLVM's preferred
width on this CPU).  The phase tables of a group are copied lane-major once
(``tabl[N, 16 · W]``, row 15 = step length) and each step's 16 rows into ``w``.

Bits: the lane loops are straight-line code (dead zones are min/max, region tests and
slopes are selects) doing the same IEEE operations in the same order as the scalar driver
(no fastmath, no FMA contraction), so every lane equals :mod:`.scalar_driver` bit for
bit.  A step that crosses a dead-zone boundary (a per-lane flag from a vector pass) is
redone for that lane alone by the split step of :mod:`.crossing` from its saved start.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .crossing import _first_crossing, _split_step
from .rhs import (_JIT, P_2ZETA, P_BPX, P_BPY, P_BSX, P_BSY, _node, _params, _rk4,
                  _rk4_tangent, dead_zone)
from .outputs import (N_STATS, S_F_INT, S_F_MAX, S_F_MIN, S_T_BACK, S_T_SEP, S_T_TOTAL,
                      S_X_MAX, S_X_MIN, S_X_SQ, STATUS_OK)
from .scalar_driver import DEFAULT, _divergence, _freeze, _integrate_one, _record_section
from .phase_tables import N_QUANTITIES

# rows of w: state, tangent, their step results, constants, the step's 3 × 5 node
# coefficients and its length, the crossing flag, the force and the statistics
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
def _integrate_lanes(Y, tab, h, par, n_transient, n_record, tangent_start, locate, bound,
                     poincare, stats, status, traj, traj_force, lle, b0, b1, W):
    """The whole time loop of trajectories b0 ≤ b < b1 ≤ b0 + W in lockstep (lanes
    past b1 are padding: copies of b1 − 1 whose results are discarded)."""
    n_steps = h.shape[1]
    tangent = lle.shape[0] > 0
    record_traj = traj.shape[1] > 0
    statistics = stats.shape[1] > 0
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
        tan = tangent and period >= tangent_start  # as the scalar driver
        if tan and period == tangent_start:  # rows V are stale after plain steps
            for j in range(6 * W):
                w[_R_V * W + j] = c
        if rec >= 0:
            for l in range(nl):
                if active[l]:
                    _record_section(_w10(w, _R_Y, l, W), b0 + l, rec, n_steps, record_traj,
                                    tab, _params(par, b0 + l), poincare, traj, traj_force)
        for i in range(n_steps):
            for j in range(16 * W):  # this step's node coefficients and step lengths
                w[_R_Q * W + j] = tabl[i, j]
            if tan:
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
                            yn, vn = _split_step(y, _w6(w, _R_V, l, W), tan, theta, tab, i,
                                                 h[b, i], p, b)
                            for k in range(10):
                                w[(_R_YN + k) * W + l] = yn[k]
                            for k in range(6):
                                w[(_R_VN + k) * W + l] = vn[k]
            _lanes_accept(w, rec >= 0 and (statistics or record_traj), W)
            if record_traj and rec >= 0:
                j = rec * n_steps + i + 1
                for l in range(nl):
                    if active[l]:
                        for k in range(10):
                            traj[b0 + l, j, k] = w[(_R_Y + k) * W + l]
                        traj_force[b0 + l, j] = w[_R_FORCE * W + l]
        any_active = False
        for l in range(W):
            if tan:  # renormalise once per period (Benettin)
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
            for col in range(stats.shape[1]):
                stats[b, col] = w[(_R_S + col) * W + l]
            if tangent:
                lle[b] = log_growth[l] / max(n_record, 1)


@nb.njit(**_JIT)
def integrate_simd_block(Y, tab, h, par, n_transient, n_record, tangent_start, locate, bound,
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
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                             bound, poincare, stats, status, traj, traj_force, lle, g, g + n, 16)
        elif lanes == 8 or (lanes == 0 and r >= 5):
            n = min(r, 8)
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                             bound, poincare, stats, status, traj, traj_force, lle, g, g + n, 8)
        elif lanes == 4 or (lanes == 0 and r >= 2):
            n = min(r, 4)
            _integrate_lanes(Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                             bound, poincare, stats, status, traj, traj_force, lle, g, g + n, 4)
        else:
            n = 1
            _integrate_one(DEFAULT, Y, tab, h, par, n_transient, n_record, tangent_start,
                           locate, bound, poincare, stats, status, traj, traj_force, lle, g)
        g += n


@nb.njit(parallel=True, **_JIT)
def integrate_simd_parallel(Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                            bound, poincare, stats, status, traj, traj_force, lle, block,
                            lanes=0):
    """:func:`integrate_simd_block` over blocks of ``block`` trajectories in parallel threads."""
    n = Y.shape[0]
    n_blocks = (n + block - 1) // block
    for k in nb.prange(n_blocks):
        integrate_simd_block(Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                             bound, poincare, stats, status, traj, traj_force, lle, k * block,
                             min(n, (k + 1) * block), lanes)
