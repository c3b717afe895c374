"""The analysis tools on a 1-DOF gear pair with backlash (Kahraman & Singh 1990), the
gear-like case with a dead-zone (piecewise-linear, continuous) mesh force:

* a periodic case has a negative exponent, with the closed form below;
* a chaotic case has a positive one, confirmed by a two-trajectory estimate;
* sum rule λ1 + λ2 = −2ζ (constant divergence, also across the dead zone);
* no saltation correction: the variational equations with the piecewise Jacobian give
  the same monodromy matrix as finite differences of the accurately integrated flow,
  while a control case with a force *jump* does not (so the check can fail);
* the three regime indicators agree on a speed sweep.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from geardyn.analysis.regimes import agreement_fraction, regime_intervals
from geardyn.analysis.indicators import analyse_poincare
from geardyn.analysis.lyapunov import largest_lyapunov, lyapunov_spectrum
from geardyn.analysis.reference_systems import DeadZoneOscillator

ZETA = 0.05


def test_periodic_case_negative_exponent():
    # Ω = 2.0: period-1 orbit with contact loss.  Its two Floquet multipliers are complex
    # conjugates (checked), so |μ|² = det M = exp(−2ζT) (Liouville: tr J = −2ζ), hence
    # λ1 = −ζT per forcing period exactly (closed form, T = 2π/Ω).
    osc = DeadZoneOscillator(2.0, zeta=ZETA)
    res = largest_lyapunov(osc.step, np.array([0.5, 0.0]), interval=osc.period,
                           n_intervals=200, n_transient=500, record=True)
    lam_per_period = res.largest * osc.period
    assert lam_per_period == pytest.approx(-ZETA * osc.period, abs=2e-3)
    _, m = osc.step(res.state, np.eye(2))
    assert np.iscomplex(np.linalg.eigvals(m)).all()
    ind = analyse_poincare(res.states, lle=lam_per_period)
    assert (ind.regime_label, ind.agree) == ("P1", True)


@pytest.fixture(scope="module")
def chaotic():
    osc = DeadZoneOscillator(1.5, zeta=ZETA)
    res = largest_lyapunov(osc.step, np.array([0.5, 0.0]), interval=osc.period,
                           n_intervals=1000, n_transient=300, record=True)
    return osc, res


def test_chaotic_case_positive_exponent(chaotic):
    osc, res = chaotic
    lam = res.largest * osc.period
    assert lam > 0.2                       # clearly positive (≈ 0.35 per period)
    ind = analyse_poincare(res.states, lle=lam)
    assert (ind.regime_label, ind.agree) == ("chaos", True) and ind.k01 > 0.9

    # Independent estimate: two trajectories 1e-8 apart, renormalised every period
    # (Benettin's original finite-difference form; no variational equations involved).
    def fd_step(y, v, eps=1.0e-8):
        y1, _ = osc.step(y, np.zeros((2, 0)))
        y2, _ = osc.step(y + eps * v, np.zeros((2, 0)))
        return y1, (y2 - y1) / eps

    fd = largest_lyapunov(fd_step, res.state, interval=osc.period, n_intervals=1000)
    # same statistics from the same attractor: agree within ~3 standard errors
    assert fd.largest == pytest.approx(res.largest, abs=3 * (fd.stderr[0] + res.stderr[0]))


def test_sum_rule_across_the_dead_zone(chaotic):
    # λ1 + λ2 = ⟨tr J⟩ = −2ζ per unit τ (the dead zone only changes the stiffness entry).
    osc, res = chaotic
    spec = lyapunov_spectrum(osc.step, res.state, interval=osc.period, n_intervals=300)
    assert spec.exponents.sum() == pytest.approx(-2 * ZETA, abs=1e-6)
    assert spec.exponents[0] > 0 > spec.exponents[1]


def _monodromy_check(jump: float):
    """Max |M_variational − M_finite-difference| over one forcing period from a point of
    the Ω = 0.6 orbit (which loses contact), both with DOP853 at rtol = atol = 1e-12.
    ``jump`` adds a force step of that size at x = b (a state-dependent discontinuity)."""
    osc = DeadZoneOscillator(0.6, zeta=ZETA)
    zeta, fm, fa, kappa, b, om = osc.params
    y0 = osc.poincare(np.array([0.5, 0.0]), 400, 1)[-1]

    def rhs(t, z):
        x, xd = z[0], z[1]
        k = 1.0 + kappa * np.cos(om * t)
        f = x - b if x > b else (x + b if x < -b else 0.0)
        slope = 1.0 if abs(x) > b else 0.0
        step_force = jump if x > b else 0.0
        jac = np.array([[0.0, 1.0], [-k * slope, -2.0 * zeta]])
        acc = fm + fa * om * om * np.cos(om * t) - 2.0 * zeta * xd - k * f - step_force
        return np.concatenate([[xd, acc], (jac @ z[2:].reshape(2, 2)).ravel()])

    def flow(y):
        sol = solve_ivp(rhs, (0.0, osc.period), np.concatenate([y, np.eye(2).ravel()]),
                        method="DOP853", rtol=1e-12, atol=1e-12)
        return sol.y[:2, -1], sol.y[2:, -1].reshape(2, 2)

    _, m_var = flow(y0)
    eps = 1.0e-6
    m_fd = np.column_stack([(flow(y0 + eps * e)[0] - flow(y0 - eps * e)[0]) / (2 * eps)
                            for e in np.eye(2)])
    return float(np.max(np.abs(m_var - m_fd))), float(np.max(np.abs(m_fd)))


def test_no_saltation_needed_for_a_continuous_dead_zone_force():
    err, size = _monodromy_check(jump=0.0)
    # central differences (O(eps²) ~ 1e-12) and DOP853 at 1e-12: agreement to ~1e-8
    assert err < 1e-6 * size
    # Control: a force jump of 0.05 at x = b needs a saltation matrix
    # S = I + (f⁺ − f⁻) nᵀ / (nᵀ f⁻), so the plain variational equations go wrong.
    err_jump, size_jump = _monodromy_check(jump=0.05)
    assert err_jump > 1e-2 * size_jump


def test_indicators_agree_on_a_speed_sweep():
    # Up-sweep Ω ∈ [0.5, 3.0], 51 values, continuation, 500 transient and 200 recorded
    # periods (the pipeline's defaults): the brief asks for agreement on ≥ 95 % of values.
    y = np.array([0.5, 0.0])
    inds = []
    omegas = np.linspace(0.5, 3.0, 51)
    for om in omegas:
        osc = DeadZoneOscillator(om, zeta=ZETA)
        res = largest_lyapunov(osc.step, y, interval=osc.period, n_intervals=200,
                               n_transient=500, record=True)
        inds.append(analyse_poincare(res.states, lle=res.largest * osc.period))
        y = res.state
    codes = np.array([i.regime for i in inds])
    assert agreement_fraction(codes, [i.agree for i in inds]) >= 0.95
    labels = [iv.label for iv in regime_intervals(omegas, codes)]
    # the sweep passes from period 1 through chaos back to period 1 (scan of this model)
    assert labels[0] == "P1" and "chaos" in labels and labels[-1] == "P1"
