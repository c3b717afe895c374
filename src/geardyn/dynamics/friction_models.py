"""Scalar RK4 kernel of the friction models beyond eq. (37) (docs/model.md#friction-models).

The same integrator as :mod:`.kernel` (step grid, three-node tables, dead-zone crossing
location, statistics, Benettin λ1, divergence freeze) on a right-hand side with

* the friction sign of each pair from its dynamic sliding velocity,
  σ_j = tanh(v̄_j/v̄_ε) with v̄_j = v̄⁰_j(φ) + g_j (X̄_sp′ + ē′) + X̄_s′ − X̄_p′
  (``friction.sliding: dynamic``; else the rigid λ_j of the table), so that
  Γ = Σ_j c_j μ_j σ_j g_j and S = Σ_j c_j μ_j σ_j depend on the state;
* support axes at an angle β to the (line of action, friction direction) frame
  (``dynamics.support_axis_angle``): the support forces act along the rotated axes, with
  their dead zones there, so X_s, X_p feed back into the mesh deflection.

Tables ``tab[b, step, node, :]`` hold :data:`.tables.N_VARIANT_QUANTITIES` columns
(:func:`.phase_tables.variant_quantities`); every coefficient is read as the quadratic through
the three nodes at a fraction s of the step, which is the node value itself (bit for
bit) at s = 0, ½, 1.  The tangent vector has all 10 components (friction and the support
angle couple X_s, X_p into the δ-subsystem); it starts with the X part zero, so with
μ0 = 0 and β = 0 every output equals :mod:`.kernel`'s to the bit.  Only the scalar
(trajectory-major) path exists: batches run trajectory after trajectory, in the time
loop and drivers of :mod:`.scalar_driver` (this module supplies the grid step).
"""

from __future__ import annotations

import functools

import numba as nb
import numpy as np

from .crossing import _MAX_SPLITS, _first_crossing, _regions_changed
from .rhs import (_JIT, P_2ZETA, P_BPX, P_BPY, P_BSX, P_BSY, P_CPX, P_CPY, P_CSX, P_CSY,
                  P_FM, P_KPX, P_KPY, P_KSX, P_KSY, P_RP, P_RS, _axpy10, _rk4_sum, dead_zone)
from .scalar_driver import drive_block, drive_parallel, kernel_model
from .phase_tables import (PAIR_ARM, PAIR_DIRECTION, PAIR_LOAD_FRICTION, PAIR_SLIDING, Q_BACKLASH,
                     Q_ERROR_ACCEL, Q_ERROR_RATE, Q_PAIR, Q_STIFFNESS)

# extra constants after the 16 of GearModel.parameter_vector
P_INV_VSCALE, P_COS, P_SIN = 16, 17, 18
N_PARAMS = 19


def parameter_vector(model) -> np.ndarray:
    """The 16 constants of eq. (37), 1/v̄_ε (0: rigid friction sign), cos β, sin β."""
    inv = 1.0 / model.sliding_velocity_scale if model.friction_sliding == "dynamic" else 0.0
    beta = model.support_axis_angle
    return np.concatenate([model.parameter_vector(), [inv, np.cos(beta), np.sin(beta)]])


@nb.njit(inline="always", **_JIT)
def _c(row, s, k):
    """Coefficient k at fraction s of the step: the quadratic through the three nodes."""
    return ((2.0 * (s - 0.5) * (s - 1.0)) * row[0, k] + (-4.0 * s * (s - 1.0)) * row[1, k]
            + (2.0 * s * (s - 0.5)) * row[2, k])


@nb.njit(inline="always", **_JIT)
def _friction(y1, y7, y9, row, s, p):
    """(Γ, S, σ_0, σ_1): friction factors from the dynamic (or rigid) sign of each pair."""
    u = y1 + _c(row, s, Q_ERROR_RATE)
    rel = y7 - y9
    gam, fs = 0.0, 0.0
    sig0, sig1 = 0.0, 0.0
    for j in range(2):
        q = Q_PAIR + 4 * j
        cmu = _c(row, s, q + PAIR_LOAD_FRICTION)
        g = _c(row, s, q + PAIR_ARM)
        if p[P_INV_VSCALE] > 0.0:
            sig = np.tanh((_c(row, s, q + PAIR_SLIDING) + g * u + rel) * p[P_INV_VSCALE])
        else:
            sig = row[1, q + PAIR_DIRECTION]  # λ_j is constant inside a step
        gam += cmu * sig * g
        fs += cmu * sig
        if j == 0:
            sig0 = sig
        else:
            sig1 = sig
    return gam, fs, sig0, sig1


@nb.njit(inline="always", **_JIT)
def _support(yy, yv, yx, yxv, p, k_u, c_u, b_u, k_w, c_w, b_w):
    """Support force (along Y, along X) of one gear: rotated axes u = cY + sX, w = −sY + cX."""
    co, si = p[P_COS], p[P_SIN]
    fu = -p[c_u] * (co * yv + si * yxv) - p[k_u] * dead_zone(co * yy + si * yx, p[b_u])
    fw = -p[c_w] * (-si * yv + co * yxv) - p[k_w] * dead_zone(-si * yy + co * yx, p[b_w])
    return co * fu - si * fw, si * fu + co * fw


@nb.njit(inline="always", **_JIT)
def _deriv(y, row, s, p):
    """Right-hand side of the friction-model equations (docs/model.md) for one trajectory."""
    delta = y[0] + y[2] - y[4]
    f = _c(row, s, Q_STIFFNESS) * dead_zone(delta, _c(row, s, Q_BACKLASH)) \
        + p[P_2ZETA] * (y[1] + y[3] - y[5])
    gam, fs, _, _ = _friction(y[1], y[7], y[9], row, s, p)
    a0 = p[P_FM] - _c(row, s, Q_ERROR_ACCEL) - (1.0 + gam) * f
    sy, sx = _support(y[2], y[3], y[6], y[7], p, P_KSY, P_CSY, P_BSY, P_KSX, P_CSX, P_BSX)
    py, px = _support(y[4], y[5], y[8], y[9], p, P_KPY, P_CPY, P_BPY, P_KPX, P_CPX, P_BPX)
    return (y[1], a0, y[3], sy - p[P_RS] * f, y[5], py + p[P_RP] * f,
            y[7], sx - p[P_RS] * f * fs, y[9], px + p[P_RP] * f * fs)


@nb.njit(inline="always", **_JIT)
def _support_jv(yy, yx, vy, vyv, vx, vxv, p, k_u, c_u, b_u, k_w, c_w, b_w):
    co, si = p[P_COS], p[P_SIN]
    su = 1.0 if abs(co * yy + si * yx) > p[b_u] else 0.0
    sw = 1.0 if abs(-si * yy + co * yx) > p[b_w] else 0.0
    fu = -p[c_u] * (co * vyv + si * vxv) - p[k_u] * su * (co * vy + si * vx)
    fw = -p[c_w] * (-si * vyv + co * vxv) - p[k_w] * sw * (-si * vy + co * vx)
    return co * fu - si * fw, si * fu + co * fw


@nb.njit(inline="always", **_JIT)
def _jv(y, v, row, s, p, ys, ss):
    """Tangent-linear equations J(y)·v of :func:`_deriv` (all 10 states).  Dead-zone
    slopes 0/1 (the forces are continuous) taken at state ``ys``, fraction ``ss`` (= y, s
    but on a piece of a split step, see :func:`.rhs._rk4_tangent`); dσ_j = (1 − σ_j²)/v̄_ε
    dv̄_j."""
    delta = y[0] + y[2] - y[4]
    slope = 1.0 if abs(ys[0] + ys[2] - ys[4]) > _c(row, ss, Q_BACKLASH) else 0.0
    k = _c(row, s, Q_STIFFNESS)
    f = k * dead_zone(delta, _c(row, s, Q_BACKLASH)) + p[P_2ZETA] * (y[1] + y[3] - y[5])
    df = k * slope * (v[0] + v[2] - v[4]) + p[P_2ZETA] * (v[1] + v[3] - v[5])
    gam, fs, sig0, sig1 = _friction(y[1], y[7], y[9], row, s, p)
    dgam, dfs = 0.0, 0.0
    if p[P_INV_VSCALE] > 0.0:
        for j in range(2):
            q = Q_PAIR + 4 * j
            cmu = _c(row, s, q + PAIR_LOAD_FRICTION)
            g = _c(row, s, q + PAIR_ARM)
            sig = sig0 if j == 0 else sig1
            dsig = (1.0 - sig * sig) * p[P_INV_VSCALE] * (g * v[1] + v[7] - v[9])
            dgam += cmu * dsig * g
            dfs += cmu * dsig
    sy, sx = _support_jv(ys[2], ys[6], v[2], v[3], v[6], v[7], p,
                         P_KSY, P_CSY, P_BSY, P_KSX, P_CSX, P_BSX)
    py, px = _support_jv(ys[4], ys[8], v[4], v[5], v[8], v[9], p,
                         P_KPY, P_CPY, P_BPY, P_KPX, P_CPX, P_BPX)
    return (v[1], -(1.0 + gam) * df - dgam * f, v[3], sy - p[P_RS] * df, v[5],
            py + p[P_RP] * df, v[7], sx - p[P_RS] * (df * fs + f * dfs), v[9],
            px + p[P_RP] * (df * fs + f * dfs))


@nb.njit(**_JIT)
def _rk4(y, v, tangent, h, row, s0, s1, p, piece=False):
    """One RK4 step of length h from fraction s0 to s1 of the step (and of v if tangent;
    on a ``piece`` of a split step with the slopes of its midpoint stage throughout)."""
    c = 0.5 * h
    sm = 0.5 * (s0 + s1)
    k1 = _deriv(y, row, s0, p)
    y2 = _axpy10(y, c, k1)
    k2 = _deriv(y2, row, sm, p)
    y3 = _axpy10(y, c, k2)
    k3 = _deriv(y3, row, sm, p)
    y4 = _axpy10(y, h, k3)
    k4 = _deriv(y4, row, s1, p)
    w = h / 6.0
    yn = _rk4_sum(y, w, k1, k2, k3, k4)
    if not tangent:
        return yn, v
    j1 = _jv(y, v, row, s0, p, y2 if piece else y, sm if piece else s0)
    j2 = _jv(y2, _axpy10(v, c, j1), row, sm, p, y2, sm)
    j3 = _jv(y3, _axpy10(v, c, j2), row, sm, p, y2 if piece else y3, sm)
    j4 = _jv(y4, _axpy10(v, h, j3), row, s1, p, y2 if piece else y4, sm if piece else s1)
    return yn, _rk4_sum(v, w, j1, j2, j3, j4)


@nb.njit(inline="always", **_JIT)
def _crossing_frame(y, p):
    """The state with Y, X replaced by the support coordinates u, w (for the crossing
    location of :mod:`.kernel`), X_sp shifted so that X_sp + u_s − u_p = δ; = y at β = 0."""
    co, si = p[P_COS], p[P_SIN]
    us, ws = co * y[2] + si * y[6], -si * y[2] + co * y[6]
    up, wp = co * y[4] + si * y[8], -si * y[4] + co * y[8]
    usv, wsv = co * y[3] + si * y[7], -si * y[3] + co * y[7]
    upv, wpv = co * y[5] + si * y[9], -si * y[5] + co * y[9]
    return (y[0] + (y[2] - us) - (y[4] - up), y[1] + (y[3] - usv) - (y[5] - upv),
            us, usv, up, upv, ws, wsv, wp, wpv)


@nb.njit(inline="always", **_JIT)
def _ends(row, s):
    return (0.0, 0.0, 0.0, _c(row, s, Q_BACKLASH), 0.0)


@nb.njit(**_JIT)
def _step(y, v, tangent, locate, h, row, p):
    """One grid step, redone in pieces at every dead-zone crossing inside it."""
    yn, vn = _rk4(y, v, tangent, h, row, 0.0, 1.0, p)
    if not locate:
        return yn, vn
    ca, cb = _crossing_frame(y, p), _crossing_frame(yn, p)
    if not _regions_changed(ca, cb, row[0, Q_BACKLASH], row[2, Q_BACKLASH], p):
        return yn, vn
    theta = _first_crossing(ca, cb, _ends(row, 0.0), _ends(row, 1.0), h, p)
    s0 = 0.0
    for _ in range(_MAX_SPLITS):
        if theta < 0.0:
            break
        s1 = s0 + theta * (1.0 - s0)
        y, v = _rk4(y, v, tangent, (s1 - s0) * h, row, s0, s1, p, True)
        s0 = s1
        yn, vn = _rk4(y, v, tangent, (1.0 - s0) * h, row, s0, 1.0, p, True)
        theta = _first_crossing(_crossing_frame(y, p), _crossing_frame(yn, p),
                                _ends(row, s0), _ends(row, 1.0), (1.0 - s0) * h, p)
    return yn, vn


def _variant_params(kind, par, b):
    return par[b]


def _variant_tangent0(kind):
    c = 1.0 / np.sqrt(6.0)  # the default kernel's δ-subsystem vector, X part zero
    return (c, c, c, c, c, c, 0.0, 0.0, 0.0, 0.0)


def _variant_step(kind, y, v, tangent, locate, tab, i, h, p, b):
    return _step(y, v, tangent, locate, h, tab[b, i], p)


def _variant_normalised(kind, v):
    norm = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2 + v[3] ** 2 + v[4] ** 2 + v[5] ** 2
                   + v[6] ** 2 + v[7] ** 2 + v[8] ** 2 + v[9] ** 2)
    w = 1.0 / norm
    return norm, (v[0] * w, v[1] * w, v[2] * w, v[3] * w, v[4] * w, v[5] * w, v[6] * w,
                  v[7] * w, v[8] * w, v[9] * w)


# the time loop, block and threaded drivers are the default kernel's (scalar_driver)
VariantModel = kernel_model("VariantModel", __name__, _variant_params, _variant_tangent0,
                            _variant_step, _variant_normalised)
VARIANT = VariantModel()


# as kernel.integrate_block / integrate_parallel, with tab (B, N, 3, N_VARIANT_QUANTITIES)
# and par (B, N_PARAMS) of parameter_vector
integrate_block = functools.partial(drive_block, VARIANT)
integrate_parallel = functools.partial(drive_parallel, VARIANT)


def right_hand_side(y, row, s, par):
    """Python access to the right-hand side (tests, energy checks)."""
    return np.array(_deriv_py(tuple(float(x) for x in y), row, float(s), par))


def tangent_product(y, v, row, s, par):
    """Python access to J(y)·v (tests)."""
    return np.array(_jv_py(tuple(float(x) for x in y), tuple(float(x) for x in v), row,
                           float(s), par))


@nb.njit(**_JIT)
def _deriv_py(y, row, s, p):
    return _deriv(y, row, s, p)


@nb.njit(**_JIT)
def _jv_py(y, v, row, s, p):
    return _jv(y, v, row, s, p, y, s)
