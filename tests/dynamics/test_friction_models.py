"""Checks of the friction models beyond eq. (37) (docs/model.md#friction-models).

* μ0 → 0: the dynamic-sliding model on its own kernel equals eq. (37) on the default
  kernel to the bit (states, Poincaré points, statistics, λ1), scalar and SIMD paths;
* the tangent-linear equations of every new term (tanh friction sign, rotated support
  axes) against central finite differences of the right-hand side;
* energy balance over a mesh period (DOP853, rtol 1e-11): the change of energy equals the
  input work minus the damping losses plus the friction work, with the friction force
  from the dynamic sliding velocity evaluated here independently of the kernel; the
  fixed-step kernel reproduces the energy change;
* bad values of the new keys are rejected naming the key.
"""
import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from geardyn.config import load_config
from geardyn.dynamics import friction_models as variants
from geardyn.dynamics.reference import dead_zone
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.phase_tables import (PAIR_ARM, PAIR_LOAD_FRICTION, PAIR_SLIDING, Q_ERROR_RATE,
                                     Q_PAIR, variant_quantities)
from geardyn.errors import ConfigError

SOLVER = {"steps_per_period": 256, "locate_crossings": True, "divergence_bound": 1e5}


def _variant(model, mu0=0.09, beta_deg=20.0):
    """Dynamic sliding (v_ε = 0.05 m/s), supports at β with K_x = K_y/5 (anisotropic, so
    the angle couples X into δ)."""
    m = model.with_scalars({"omega": 2.3, "friction_coefficient": mu0})
    soft = lambda s: replace(s, stiffness=s.stiffness / 5.0, damping=s.damping / math.sqrt(5.0))
    v_scale = 0.05 / (m.displacement_scale * m.natural_frequency)
    return replace(m, friction_sliding="dynamic", sliding_velocity_scale=v_scale,
                   support_axis_angle=math.radians(beta_deg),
                   support_pinion_x=soft(m.support_pinion_x), support_gear_x=soft(m.support_gear_x))


@pytest.mark.parametrize("omega", [1.8, 2.3])
def test_zero_friction_limit_is_bit_identical(model, omega):
    m = model.with_scalars({"omega": omega, "friction_coefficient": 0.0})
    dyn = replace(m, friction_sliding="dynamic")
    assert dyn.uses_variant_kernel and not m.uses_variant_kernel
    integ = Integrator(SOLVER)
    for batch in (1, 4):  # batch of 1: scalar kernel; 4: SIMD lanes against scalar variants
        y0 = np.repeat(m.static_equilibrium()[None], batch, axis=0)
        a = integ.run([m] * batch, y0, 40, 10, lyapunov=True)
        b = integ.run([dyn] * batch, y0, 40, 10, lyapunov=True)
        for name in ("state", "poincare", "stats", "status", "lle"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), name


def _row(model, phi):
    q = variant_quantities(model, np.array([phi]))[0]
    return np.ascontiguousarray(np.tile(q, (3, 1)))


def test_tangent_equations_match_finite_differences(model):
    m = _variant(model)
    par = variants.parameter_vector(m)
    rng = np.random.default_rng(7)
    pitch = m.pair.pitch_phase(1) % 1.0
    for phi in (pitch - 0.002, pitch + 0.001, 0.3):  # near the reversal σ′ is large
        row = _row(m, phi)
        for _ in range(5):
            # outside every dead zone and away from its kinks (b̄ = 40, clearances 10)
            y = rng.normal(0.0, 2.0, 10) + np.array([70, 0, -25, 0, 15, 0, -20, 0, 20, 0.0])
            v = rng.normal(size=10)
            jv = variants.tangent_product(y, v, row, 0.5, par)
            eps = 1e-6
            fd = (variants.right_hand_side(y + eps * v, row, 0.5, par)
                  - variants.right_hand_side(y - eps * v, row, 0.5, par)) / (2 * eps)
            # central differences: error O(ε²·f‴) + rounding O(1e-16·|f|/ε)
            assert np.allclose(jv, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())


def _friction_factors(q, y, inv_v):
    """Γ and S from the dynamic sliding velocity of each pair (written out here)."""
    u, rel = y[1] + q[Q_ERROR_RATE], y[7] - y[9]
    gam = s = 0.0
    for j in range(2):
        c = Q_PAIR + 4 * j
        sig = math.tanh((q[c + PAIR_SLIDING] + q[c + PAIR_ARM] * u + rel) * inv_v)
        gam += q[c + PAIR_LOAD_FRICTION] * sig * q[c + PAIR_ARM]
        s += q[c + PAIR_LOAD_FRICTION] * sig
    return gam, s


def _supports(y, p, beta):
    """(u_s, w_s, u_p, w_p) and their velocities: support-axis coordinates."""
    c, s = math.cos(beta), math.sin(beta)
    rot = lambda a, b: (c * a + s * b, -s * a + c * b)
    return rot(y[2], y[6]) + rot(y[4], y[8]), rot(y[3], y[7]) + rot(y[5], y[9])


def _energy(y, p, bh, beta):
    (us, ws, up, wp), (vus, vws, vup, vwp) = _supports(y, p, beta)
    rs, rp = p[2], p[3]
    e = 0.5 * y[1] ** 2 + 0.5 * (vus ** 2 + vws ** 2) / rs + 0.5 * (vup ** 2 + vwp ** 2) / rp
    e += 0.5 * dead_zone(y[0] + y[2] - y[4], bh) ** 2
    e += 0.5 * p[4] / rs * dead_zone(us, p[6]) ** 2 + 0.5 * p[10] / rs * dead_zone(ws, p[12]) ** 2
    e += 0.5 * p[7] / rp * dead_zone(up, p[9]) ** 2 + 0.5 * p[13] / rp * dead_zone(wp, p[15]) ** 2
    return e


def test_energy_balance_over_a_period(model):
    # constant stiffness: the energy has no parametric term
    m = replace(_variant(replace(model, double_to_single_ratio=1.0)))
    integ = Integrator(SOLVER)
    y0 = integ.run([m], m.static_equilibrium()[None], 100, 1).state[0]
    par = variants.parameter_vector(m)
    p, bh, beta, inv_v = par[:16], m.half_backlash, m.support_axis_angle, par[variants.P_INV_VSCALE]
    period = 2.0 * math.pi / m.omega
    edges = np.unique(np.concatenate([m.pair.breakpoint_phases(), [0.0, 1.0]]))
    z = np.concatenate([y0, np.zeros(3)])
    for a, b in zip(edges[:-1], edges[1:]):
        def f(tau, z, a=a, b=b):
            phi = min(max(tau / period, a + 1e-13), b - 1e-13)
            row = _row(m, phi)
            q, y = row[0], z[:10]
            dy = variants.right_hand_side(y, row, 0.0, par)
            ddelta = y[1] + y[3] - y[5]
            force = q[0] * dead_zone(y[0] + y[2] - y[4], bh) + p[1] * ddelta
            gam, s = _friction_factors(q, y, inv_v)
            _, (vus, vws, vup, vwp) = _supports(y, p, beta)
            p_in = (p[0] - q[4]) * y[1]
            p_d = (p[1] * ddelta ** 2 + (p[5] * vus ** 2 + p[11] * vws ** 2) / p[2]
                   + (p[8] * vup ** 2 + p[14] * vwp ** 2) / p[3])
            p_f = -force * (gam * y[1] + s * (y[7] - y[9]))
            return np.concatenate([dy, [p_in, p_d, p_f]])
        z = solve_ivp(f, (a * period, b * period), z, method="DOP853", rtol=1e-11,
                      atol=1e-11).y[:, -1]
    w_in, w_d, w_f = z[10:]
    de = _energy(z[:10], p, bh, beta) - _energy(y0, p, bh, beta)
    assert abs(de - (w_in - w_d + w_f)) < 1e-7 * max(abs(w_in), abs(w_d))
    assert w_d > 0 and abs(w_f) > 0
    # the kernel (256 steps, quadratic coefficients inside each step) reproduces the change
    res = integ.run([m], y0[None], 0, 1)
    de_kernel = _energy(res.state[0], p, bh, beta) - _energy(y0, p, bh, beta)
    assert abs(de_kernel - de) < 1e-4 * abs(w_in)
    assert np.allclose(res.state[0], z[:10], rtol=0, atol=1e-4 * np.abs(z[:10]).max())


@pytest.mark.parametrize("override, key", [
    ("friction.sliding=sticky", "friction.sliding"),
    ("friction.sliding_velocity_scale=0.0", "friction.sliding_velocity_scale"),
    ("dynamics.support_axis_angle=120.0", "dynamics.support_axis_angle"),
])
def test_bad_values_are_rejected_naming_the_key(override, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config(overrides=[override])
