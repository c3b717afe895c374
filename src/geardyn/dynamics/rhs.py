"""Right-hand side of eq. (37), its tangent-linear equations and the RK4 step.

Everything here is inlined into the drivers (:mod:`.scalar_driver`, :mod:`.simd`): the
10 states, 16 constants and 5 coefficients are tuples (registers), no allocation.  The
coefficients at the three RK4 nodes of a step come from the phase tables
(:mod:`.tables`); inside a step (split steps) from the quadratic through them.
"""

from __future__ import annotations

import numba as nb

from .jit import _JIT
from .phase_tables import N_QUANTITIES, Q_BACKLASH, Q_ERROR_ACCEL, Q_FRICTION, Q_GAMMA, Q_STIFFNESS

# parameter rows of ``par`` (GearModel.parameter_vector)
(P_FM, P_2ZETA, P_RS, P_RP, P_KSY, P_CSY, P_BSY, P_KPY, P_CPY, P_BPY,
 P_KSX, P_CSX, P_BSX, P_KPX, P_CPX, P_BPX) = range(16)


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
def _slopes(y0, y2, y4, bh, p):
    """Slopes (0 inside, 1 outside) of the coupled dead zones δ, Y_s, Y_p at a state."""
    delta = y0 + y2 - y4
    return (1.0 if abs(delta) > bh else 0.0, 1.0 if abs(y2) > p[P_BSY] else 0.0,
            1.0 if abs(y4) > p[P_BPY] else 0.0)


@nb.njit(inline="always", **_JIT)
def _jv(v0, v1, v2, v3, v4, v5, k, gam, sl, p):
    """Tangent-linear eq. (37) of the coupled δ-subsystem (X_sp, Y_s, Y_p): J·v, with the
    dead-zone slopes ``sl`` of :func:`_slopes`.

    The force is continuous across the switches and the friction reversal is
    time-scheduled, so no saltation term arises."""
    df = k * sl[0] * (v0 + v2 - v4) + p[P_2ZETA] * (v1 + v3 - v5)
    return (v1, -(1.0 + gam) * df,
            v3, -p[P_CSY] * v3 - p[P_KSY] * sl[1] * v2 - p[P_RS] * df,
            v5, -p[P_CPY] * v5 - p[P_KPY] * sl[2] * v4 + p[P_RP] * df)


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
def _tangent_stage(y, v, q, sl, piece, p):
    """(J·v at state y, the slopes taken there unless ``piece``, then ``sl``)."""
    if not piece:
        sl = _slopes(y[0], y[2], y[4], q[3], p)
    return _jv(v[0], v[1], v[2], v[3], v[4], v[5], q[0], q[1], sl, p)


@nb.njit(inline="always", **_JIT)
def _rk4_tangent(y, v, h, q0, qm, q1, p, piece=False):
    """One RK4 step of the state y and, along the same stages, of the tangent vector v.

    The state part is the same arithmetic as :func:`_rk4` (bit for bit), so the state
    derivatives are evaluated once for both.  The tangent's dead-zone slopes are those of
    each stage's state; with ``piece`` (a piece of a step split at dead-zone crossings,
    no switch inside it) those of the piece's midpoint stage for all four stages: its
    ends lie on a boundary, on either side by the crossing's location error, and the
    slope of the wrong side there would cost O(h) in the tangent."""
    c = 0.5 * h
    k1y = _deriv(y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7], y[8], y[9],
                 q0[0], q0[1], q0[2], q0[3], q0[4], p)
    y2 = _axpy10(y, c, k1y)
    sl = _slopes(y2[0], y2[2], y2[4], qm[3], p)
    k1 = _tangent_stage(y, v, q0, sl, piece, p)
    v2 = _axpy6(v, c, k1)
    k2y = _deriv(y2[0], y2[1], y2[2], y2[3], y2[4], y2[5], y2[6], y2[7], y2[8], y2[9],
                 qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k2 = _tangent_stage(y2, v2, qm, sl, piece, p)
    y3 = _axpy10(y, c, k2y)
    v3 = _axpy6(v, c, k2)
    k3y = _deriv(y3[0], y3[1], y3[2], y3[3], y3[4], y3[5], y3[6], y3[7], y3[8], y3[9],
                 qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k3 = _tangent_stage(y3, v3, qm, sl, piece, p)
    y4 = _axpy10(y, h, k3y)
    v4 = _axpy6(v, h, k3)
    k4y = _deriv(y4[0], y4[1], y4[2], y4[3], y4[4], y4[5], y4[6], y4[7], y4[8], y4[9],
                 q1[0], q1[1], q1[2], q1[3], q1[4], p)
    k4 = _tangent_stage(y4, v4, q1, sl, piece, p)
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


assert N_QUANTITIES == 5 and (Q_STIFFNESS, Q_GAMMA, Q_FRICTION, Q_BACKLASH, Q_ERROR_ACCEL) == (0, 1, 2, 3, 4)
