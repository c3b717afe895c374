"""Shooting, continuation and bifurcation location on reference systems with independent
answers: the linear damped oscillator (closed forms) and the forced Duffing oscillator
(a tight-tolerance scipy solution of the defining equations, not using geardyn)."""

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize

from geardyn.analysis.reference_systems import (dead_zone_oscillator_rk4, duffing_rk4,
                                                section_map)
from geardyn.continuation.arclength import (FOLD, PERIOD_DOUBLING, Continuation,
                                            switch_period_doubling)
from geardyn.continuation.floquet import multipliers
from geardyn.continuation.shooting import iterate, shoot

# Hardening Duffing x'' + 0.2 x' + x + x³ = 0.5 cos ωt: the primary resonance folds twice
# (the jump up and down).  Two-well Duffing x'' + 0.3 x' − x + x³ = γ cos 1.2t: the in-well
# period-1 orbit period-doubles as γ grows (Guckenheimer & Holmes 1983, §2.2 parameters).
HARDENING = (0.2, 1.0, 1.0, 0.5, 1.0)
TWO_WELL = (0.3, -1.0, 1.0, 0.1, 1.2)
STEPS = 400


def _duffing_flow(p, x0, period_count=1):
    """P(x) and ∂P/∂x of the Duffing oscillator by DOP853 at rtol 1e-12 (independent of
    the RK4 under test)."""
    d, a, b, g, w = p

    def f(t, z):
        x, v = z[0], z[1]
        m = z[2:].reshape(2, 2)
        jac = np.array([[0.0, 1.0], [-a - 3.0 * b * x * x, -d]])
        return np.concatenate([[v, g * np.cos(w * t) - d * v - a * x - b * x ** 3],
                               (jac @ m).ravel()])

    z0 = np.concatenate([x0, np.eye(2).ravel()])
    sol = scipy.integrate.solve_ivp(f, (0.0, period_count * 2 * np.pi / w), z0,
                                    method="DOP853", rtol=1e-12, atol=1e-13)
    return sol.y[:2, -1], sol.y[2:, -1].reshape(2, 2)


def _fixed_point(p, x0):
    return scipy.optimize.fsolve(lambda x: _duffing_flow(p, x)[0] - x, x0, xtol=1e-13)


def _with(p, index, value):
    q = list(p)
    q[index] = value
    return tuple(q)


def test_linear_oscillator_multipliers_and_orbit():
    # x'' + 2ζx' + x = F_m + F_a Ω² cos Ωτ (the backlash oscillator with b = 0, κ = 0):
    # multipliers exp((−ζ ± i sqrt(1 − ζ²)) T), T = 2π/Ω, and the forced response
    # x = F_m + Re(A e^{iΩτ}), A = F_a Ω² / (1 − Ω² + 2iζΩ), both closed forms.
    zeta, fm, fa, omega = 0.05, 0.1, 0.2, 1.3
    step = section_map(dead_zone_oscillator_rk4, (zeta, fm, fa, 0.0, 0.0, omega), 5, 2048)
    orbit = shoot(step, np.zeros(2), omega)
    period = 2 * np.pi / omega
    mu = np.exp((-zeta + np.array([1j, -1j]) * np.sqrt(1 - zeta ** 2)) * period)
    got = orbit.multipliers
    got, mu = got[np.argsort(got.imag)], mu[np.argsort(mu.imag)]
    np.testing.assert_allclose(got, mu, rtol=0, atol=1e-8)
    amp = fa * omega ** 2 / (1 - omega ** 2 + 2j * zeta * omega)
    np.testing.assert_allclose(orbit.point, [fm + amp.real, -omega * amp.imag], atol=1e-8)
    assert orbit.stable


def test_duffing_monodromy_against_finite_differences():
    # central differences of the RK4 Poincaré map itself, over two periods
    step = section_map(duffing_rk4, HARDENING, 4, STEPS)
    x0 = np.array([0.4, -0.3])
    _, m = iterate(step, x0, 1.5, 2)
    eps = 1e-5
    fd = np.column_stack([(iterate(step, x0 + eps * e, 1.5, 2)[0]
                           - iterate(step, x0 - eps * e, 1.5, 2)[0]) / (2 * eps)
                          for e in np.eye(2)])
    assert np.max(np.abs(m - fd)) <= 1e-6 * np.max(np.abs(m))


def test_duffing_folds_located():
    step = section_map(duffing_rk4, HARDENING, 4, STEPS)
    x = np.zeros(2)
    for _ in range(300):  # onto the attractor at ω = 0.5
        x, _ = step(x, 0.5)
    branch = Continuation(step).run(shoot(step, x, 0.5), (0.5, 3.0), ds=0.05, ds_max=0.2)
    folds = [b for b in branch.bifurcations if b.kind == FOLD]
    assert [b.kind for b in branch.bifurcations] == [FOLD, FOLD]
    assert branch.stop_reason == "parameter_bounds"
    for b in folds:
        assert abs(multipliers(b.monodromy)[0] - 1.0) < 1e-6

        # independent: the fold is a root of {P(x, ω) − x, det(∂P/∂x − I)} (DOP853)
        def fold_system(z):
            p = _with(HARDENING, 4, z[2])
            px, m = _duffing_flow(p, z[:2])
            return np.append(px - z[:2], np.linalg.det(m - np.eye(2)))

        guess = np.append(np.round(b.point, 2), round(b.parameter, 2))
        ref = scipy.optimize.fsolve(fold_system, guess, xtol=1e-12)
        assert np.max(np.abs(fold_system(ref))) < 1e-9
        assert abs(b.parameter - ref[2]) <= 1e-4 * abs(ref[2])
    # the unstable middle branch lies between the folds
    inside = (branch.parameter > min(b.parameter for b in folds) + 1e-3) & (
        branch.parameter < max(b.parameter for b in folds) - 1e-3)
    assert np.any(~branch.stable[inside])


def test_duffing_period_doubling_located_and_switched():
    step = section_map(duffing_rk4, TWO_WELL, 3, STEPS)
    x = np.array([1.0, 0.0])
    for _ in range(300):
        x, _ = step(x, 0.1)
    branch = Continuation(step).run(shoot(step, x, 0.1), (0.1, 0.4), ds=0.02, ds_max=0.05)
    pds = [b for b in branch.bifurcations if b.kind == PERIOD_DOUBLING]
    assert len(pds) >= 1
    pd = pds[0]
    assert abs(multipliers(pd.monodromy)[0] + 1.0) < 1e-6

    # independent: brute-force bracketing of det(∂P/∂x + I) on the DOP853 fixed point
    def psi(g):
        p = _with(TWO_WELL, 3, g)
        xs = _fixed_point(p, pd.point)
        return np.linalg.det(_duffing_flow(p, xs)[1] + np.eye(2))

    grid = np.linspace(0.2, 0.3, 11)
    vals = [psi(g) for g in grid]
    k = next(i for i in range(10) if vals[i] * vals[i + 1] < 0)
    ref = scipy.optimize.brentq(psi, grid[k], grid[k + 1], xtol=1e-12)
    assert abs(pd.parameter - ref) <= 1e-4 * ref
    assert np.all(branch.stable[branch.parameter < pd.parameter - 1e-3])
    assert not np.any(branch.stable[branch.parameter > pd.parameter + 1e-3])

    # the period-2 branch: born at the flip, a true period-2 orbit, stable just past it
    orbit2, orient = switch_period_doubling(step, pd, 0.01)
    assert abs(orbit2.parameter - pd.parameter) < 1e-3
    assert np.max(np.abs(step(orbit2.point, orbit2.parameter)[0] - orbit2.point)) > 1e-3
    assert orbit2.stable
    b2 = Continuation(step, 2).run(orbit2, (0.1, 0.4), orient=orient, ds=0.01, ds_max=0.05)
    assert b2.period == 2 and b2.parameter.size > 3
    # its own flip (period 4) comes later in γ
    assert any(b.kind == PERIOD_DOUBLING and b.parameter > pd.parameter + 1e-3
               for b in b2.bifurcations)


def test_shooting_failure_is_one_clear_error():
    from geardyn.errors import ConvergenceError

    step = section_map(duffing_rk4, HARDENING, 4, STEPS)
    with pytest.raises(ConvergenceError, match="period-1 orbit at parameter 1.5"):
        shoot(step, np.array([50.0, 50.0]), 1.5, max_iter=2)
