"""Physics checks of the compiled kernel: equilibrium, linear closed form, friction-free
X motion, accuracy and order against the DOP853 reference, the tangent across split steps,
divergence handling."""
import math

import numba as nb
import numpy as np
import pytest

from geardyn.dynamics import kernel
from geardyn.dynamics.parameters import SupportGroups
from geardyn.dynamics.reference import ReferenceSolver
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.phase_tables import build_tables
from dataclasses import replace

SOLVER = {"steps_per_period": 256, "locate_crossings": True, "divergence_bound": 1.0e5,
          "batch_threads": 1}


def _linear(model, ste=5.0):
    """No clearance, no backlash, constant stiffness, no friction: a linear 5-DOF system."""
    zero = lambda s: SupportGroups(s.stiffness, s.damping, 0.0)  # noqa: E731
    return replace(model, half_backlash=0.0, double_to_single_ratio=1.0,
                   friction_coefficient=0.0, ste_amplitudes=(ste,), ste_phases=(0.3,),
                   support_pinion_x=zero(model.support_pinion_x),
                   support_pinion_y=zero(model.support_pinion_y),
                   support_gear_x=zero(model.support_gear_x),
                   support_gear_y=zero(model.support_gear_y))


def test_static_equilibrium_is_exact(model):
    m = replace(_linear(model, ste=0.0), half_backlash=40.0)
    m = replace(m, support_pinion_y=model.support_pinion_y, support_gear_y=model.support_gear_y)
    y0 = m.static_equilibrium()
    res = Integrator(SOLVER).run([m], y0[None], 20, 2)
    assert np.max(np.abs(res.state[0] - y0)) < 1e-10 * np.max(np.abs(y0))


def test_linear_response_equals_closed_form(model):
    """Steady state of the linear system = complex frequency response (harmonic balance)."""
    m = _linear(model).with_scalar("omega", 1.3)
    p = m.parameter_vector()
    om, z2, rs, rp = m.omega, p[1], p[2], p[3]
    kys, cys, kyp, cyp = p[4], p[5], p[7], p[8]
    # unknowns (X, Ys, Yp); F = δ + z2 δ', δ = X + Ys − Yp
    s = 1j * om
    fk = 1.0 + z2 * s
    A = np.array([[s * s + fk, fk, -fk],
                  [rs * fk, s * s + cys * s + kys + rs * fk, -rs * fk],
                  [-rp * fk, -rp * fk, s * s + cyp * s + kyp + rp * fk]])
    amp = m.ste_amplitudes[0] * om ** 2 * np.exp(1j * 0.3)   # −ē″ = ē Ω² cos(Ωτ + φ)
    Z = np.linalg.solve(A, np.array([amp, 0, 0]))
    # mean: F = F_m, Ys = −r_s F_m/k_sy, Yp = r_p F_m/k_py, δ = F_m
    ys0, yp0 = -rs * p[0] / kys, rp * p[0] / kyp
    mean = np.array([p[0] - ys0 + yp0, ys0, yp0])
    def exact(tau):
        z = mean + (Z * np.exp(s * tau)).real
        v = (s * Z * np.exp(s * tau)).real
        return np.array([z[0], v[0], z[1], v[1], z[2], v[2], 0, 0, 0, 0])
    res = Integrator(SOLVER).run([m], exact(0.0)[None], 0, 5)
    T = 2 * math.pi / om
    for n in range(5):
        err = np.max(np.abs(res.poincare[0, n] - exact(n * T)))
        assert err < 1e-7 * np.max(np.abs(Z))   # RK4 at 256 steps/period: ~1e-9 observed


def test_no_friction_leaves_x_at_rest(model):
    m = model.with_scalars({"friction_coefficient": 0.0, "omega": 2.3})
    res = Integrator(SOLVER).run([m], m.static_equilibrium()[None], 30, 10)
    assert np.all(res.poincare[0, :, 6:] == 0.0)
    m2 = model.with_scalars({"friction_coefficient": 0.09, "omega": 2.3})
    res2 = Integrator(SOLVER).run([m2], m2.static_equilibrium()[None], 30, 10)
    assert np.max(np.abs(res2.poincare[0, :, 6])) > 1e-3   # friction drives X_s


@pytest.mark.parametrize("omega", [1.0, 1.8])
def test_poincare_agrees_with_reference(model, omega):
    """Periodic cases with contact loss: fast kernel at the default 256 steps vs DOP853
    (rtol 1e-11, events at every dead-zone boundary) within 1e-6 of the attractor size."""
    m = model.with_scalar("omega", omega)
    integ = Integrator(SOLVER)
    settle = integ.run([m], m.static_equilibrium()[None], 300, 20)
    assert settle.stats[0, kernel.S_T_SEP] > 0.1 * settle.stats[0, kernel.S_T_TOTAL]  # contact loss
    size = settle.stats[0, kernel.S_X_MAX] - settle.stats[0, kernel.S_X_MIN]
    y0 = settle.state[0]
    ref = ReferenceSolver(m).poincare(y0, 3)
    fast = integ.run([m], y0[None], 0, 4).poincare[0, 1:4]
    assert np.max(np.abs(fast - ref)) / size < 1e-6


def _period_error(m, y0, ref, steps, locate):
    s = dict(SOLVER, steps_per_period=steps, locate_crossings=locate)
    return np.max(np.abs(Integrator(s).run([m], y0[None], 0, 2).poincare[0, 1] - ref))


def test_crossing_location_restores_fourth_order(model):
    m = model.with_scalar("omega", 1.0)
    y0 = Integrator(SOLVER).run([m], m.static_equilibrium()[None], 200, 1).state[0]
    ref = ReferenceSolver(m).poincare(y0, 1)[0]
    e = {(n, loc): _period_error(m, y0, ref, n, loc) for n in (64, 128, 256) for loc in (True, False)}
    order_loc = math.log2(e[(128, True)] / e[(256, True)])
    order_plain = math.log2(e[(128, False)] / e[(256, False)])
    assert order_loc > 3.5          # fourth order (observed ≈ 3.9)
    assert order_plain < 2.5        # the kink straddled: first/second order (docs/model.md#analysis)
    assert e[(256, True)] < 1e-2 * e[(256, False)]


def test_divergence_is_labelled_and_isolated(model):
    bad = replace(model, mesh_damping=-0.5)            # negative damping: grows without bound
    good = model.with_scalar("omega", 1.0)
    res = Integrator(dict(SOLVER, divergence_bound=1.0e4)).run(
        [bad, good], np.array([bad.static_equilibrium(), good.static_equilibrium()]), 200, 5)
    assert res.status[0] in (kernel.STATUS_BOUND, kernel.STATUS_NONFINITE)
    assert np.all(np.isnan(res.poincare[0]))
    assert res.status[1] == kernel.STATUS_OK and np.all(np.isfinite(res.poincare[1]))


def test_batched_equals_scalar(model):
    ms = [model.with_scalar("omega", w) for w in (0.9, 1.7, 2.3, 2.9)]
    y0 = np.array([m.static_equilibrium() for m in ms])
    integ = Integrator(SOLVER)
    batch = integ.run(ms, y0, 20, 5)
    for b, m in enumerate(ms):
        one = integ.run([m], y0[b:b + 1], 20, 5)
        np.testing.assert_array_equal(one.poincare[0], batch.poincare[b])
    par = Integrator(dict(SOLVER, batch_threads=2)).run(ms, y0, 20, 5)
    np.testing.assert_array_equal(par.poincare, batch.poincare)


@nb.njit
def _period_with_tangent(x, v6, tab, h, par):
    """One mesh period of the coupled state x (X_s, X_p at rest) and of a tangent vector,
    by the kernel's own grid step (split at dead-zone crossings)."""
    p = kernel._params(par, 0)
    y = (x[0], x[1], x[2], x[3], x[4], x[5], 0.0, 0.0, 0.0, 0.0)
    v = (v6[0], v6[1], v6[2], v6[3], v6[4], v6[5])
    for i in range(h.shape[1]):
        y, v = kernel._step(y, v, True, True, tab, i, h[0, i], p, 0)
    return np.array(y[:6]), np.array(v)


def test_tangent_across_split_steps_equals_flow_derivative(model):
    """The kernel's tangent over a period with contact loss (steps split at every entry
    into and exit from contact) = central differences of the DOP853 flow (rtol 1e-12)."""
    m = model.with_scalar("omega", 1.0)
    _, h, tab = build_tables(m, SOLVER["steps_per_period"])
    tab, h, par = tab[None].copy(), h[None].copy(), m.parameter_vector()[None].copy()
    x = m.static_equilibrium()[:6]
    for _ in range(300):
        x = _period_with_tangent(x, np.zeros(6), tab, h, par)[0]
    mono = np.column_stack([_period_with_tangent(x, e, tab, h, par)[1] for e in np.eye(6)])
    ref = ReferenceSolver(m, rtol=1e-12, atol=1e-12)

    def flow(x):
        return ref.poincare(np.concatenate([x, np.zeros(4)]), 1)[0, :6]

    eps = 1e-3  # states are O(1-30); smaller steps drown in the reference's tolerance
    fd = np.column_stack([(flow(x + eps * e) - flow(x - eps * e)) / (2 * eps)
                          for e in np.eye(6)])
    # measured 4.9e-6 (the differences' own error); the tangent taking the old side's
    # slope at the start of a piece was off by 1.2e-3
    assert np.max(np.abs(mono - fd)) <= 5e-5 * np.max(np.abs(fd))
    y = np.zeros((1, 10))
    y[0, :6] = x
    stats = Integrator(SOLVER).run([m], y, 0, 1).stats[0]
    assert stats[kernel.S_T_SEP] > 0.1 * stats[kernel.S_T_TOTAL]  # contact loss
