"""Line-contact EHL solver: Hertz limit, Moes fit, spike, grid convergence, traction trends."""

import math

import numpy as np
import pytest

from geardyn.errors import ConfigError, ConvergenceError
from geardyn.friction import hertz
from geardyn.friction.ehl import EHLSettings, solve_line_contact
from geardyn.friction.film_fits import moes_central_film
from geardyn.friction.rheology import Lubricant

E_RED = hertz.reduced_modulus(2.06e11, 0.3)
R_PITCH = 0.00923          # reduced radius at the pitch point of the paper's pair (m)
W_PAPER = 1.5e5            # 100 kW at 5000 r/min on one pair, 30 mm face (N/m)
MOES_LUB = Lubricant(viscosity_model="barus", density_model="incompressible")


def _point(m, l_, r=0.01, lub=MOES_LUB):
    """(w, u_sp) giving Moes (M, L) for the lubricant (inverse of film_fits.moes_parameters)."""
    two_u = (l_ / (lub.pressure_viscosity_coefficient * E_RED)) ** 4
    return m * E_RED * r * math.sqrt(two_u), two_u * E_RED * r / (2 * lub.viscosity)


def test_high_load_low_speed_approaches_hertz():
    # p_h = 2 GPa, u_sp = 0.1 m/s (M ≈ 300): the pressure is Hertzian but for the inlet and
    # outlet rounding (Venner & Lubrecht 2000, Fig. 8.3); expected within a few per cent.
    w = hertz.load_for_pressure(2.0e9, 0.01, E_RED)
    sol = solve_line_contact(w, 0.01, 0.1, Lubricant(), E_RED)
    ph_profile = hertz.pressure_profile(sol.x, sol.hertz_half_width, sol.hertz_pressure)
    assert np.linalg.norm(sol.pressure - ph_profile) / np.linalg.norm(ph_profile) < 0.02
    core = np.abs(sol.x) <= 0.9 * sol.hertz_half_width      # away from the edge rounding
    assert np.abs(sol.pressure - ph_profile)[core].max() < 0.01 * sol.hertz_pressure
    # load balance ∫ p dx = w (the H0 equation) to solver tolerance
    assert sol.pressure.sum() * (sol.x[1] - sol.x[0]) == pytest.approx(w, rel=1e-7)


# Every ratio h_c/h_c,Moes at the default grid (201 nodes), Barus + incompressible as the
# Moes/Venner fit assumes; measured 0.84-1.05 on this grid (docs/friction.md lists them).
@pytest.mark.parametrize("m", [10.0, 30.0, 100.0])
@pytest.mark.parametrize("l_", [5.0, 10.0, 15.0])
def test_central_film_within_20_percent_of_moes(m, l_):
    w, u = _point(m, l_)
    sol = solve_line_contact(w, 0.01, u, MOES_LUB, E_RED)
    ratio = sol.h_central / moes_central_film(w, 0.01, u, MOES_LUB.viscosity,
                                              MOES_LUB.pressure_viscosity_coefficient, E_RED)
    assert 0.8 < ratio < 1.2, f"M={m}, L={l_}: h_c/h_Moes = {ratio:.3f}"


def test_pressure_spike_near_outlet_at_moderate_load():
    # M = 10, L = 15: the Petrusevich spike (Venner & Lubrecht 2000, Fig. 8.4) sits just
    # upstream of the outlet constriction, between 0.6 b and 1.1 b, and exceeds p_h.
    w, u = _point(10.0, 15.0)
    sol = solve_line_contact(w, 0.01, u, MOES_LUB, E_RED)
    x_spike = sol.x[np.argmax(sol.pressure)] / sol.hertz_half_width
    assert sol.p_max > 1.2 * sol.hertz_pressure
    assert 0.6 < x_spike < 1.1
    # the minimum film is at the outlet, below the central film (≈ 3/4 h_c, Dowson 1966)
    assert sol.h_min < sol.h_central
    assert sol.x[np.argmin(sol.film)] > 0.6 * sol.hertz_half_width


def test_grid_convergence_at_the_paper_operating_point():
    lub = Lubricant()
    coarse = solve_line_contact(W_PAPER, R_PITCH, 2.0, lub, E_RED)
    d = EHLSettings()
    fine = solve_line_contact(W_PAPER, R_PITCH, 2.0, lub, E_RED,        # every spacing halved
                              EHLSettings(nodes=2 * d.nodes - 1, max_nodes=2 * d.max_nodes,
                                          inlet_cells=2 * d.inlet_cells))
    assert fine.x.size >= 2 * coarse.x.size - 1
    # h_c changes < 1 % from the default grid to twice as many nodes
    assert abs(fine.h_central / coarse.h_central - 1.0) < 0.01
    assert abs(fine.friction_coefficient(0.5) / coarse.friction_coefficient(0.5) - 1) < 0.01


@pytest.mark.parametrize("ph", [0.1e9, 2.5e9])
@pytest.mark.parametrize("u", [0.1, 30.0])
def test_converges_over_the_required_range(ph, u):
    # Hertz pressures 0.1-2.5 GPa, entrainment 0.1-30 m/s, |S_r| up to 2
    w = hertz.load_for_pressure(ph, R_PITCH, E_RED)
    sol = solve_line_contact(w, R_PITCH, u, Lubricant(), E_RED)
    mu = sol.friction_coefficient(np.array([0.0, 1.0, 2.0]))
    assert sol.converged and np.all(np.isfinite(mu)) and mu[0] == 0.0
    assert np.all(sol.film > 0.0)


def test_friction_rises_and_saturates_with_slide_roll():
    sol = solve_line_contact(W_PAPER, R_PITCH, 1.0, Lubricant(), E_RED)
    sr = np.array([0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6])
    mu = sol.friction_coefficient(sr)
    assert np.all(np.diff(mu) > 0.0)                 # rises with |S_r| ...
    slope = np.diff(mu) / np.diff(sr)
    assert np.all(np.diff(slope) < 0.0)              # ... ever more slowly (Eyring)
    assert mu[-1] / mu[-2] < 1.1                     # saturated: < 10 % for doubling S_r
    assert 0.02 < mu[-1] < 0.09                      # between the Xu and Coulomb levels


def test_friction_falls_with_entrainment_speed():
    lub = Lubricant()
    mus = [solve_line_contact(W_PAPER, R_PITCH, u, lub, E_RED).friction_coefficient(
        np.array([0.5, 1.0])) for u in (1.0, 3.0, 10.0)]
    # paper, Fig. 6: "the coefficient of sliding friction decreases with the increase in u_sp"
    assert np.all(np.diff(np.array(mus), axis=0) < 0.0)


def test_warm_start_reaches_the_same_solution():
    lub = Lubricant()
    first = solve_line_contact(W_PAPER, R_PITCH, 2.0, lub, E_RED)
    cold = solve_line_contact(W_PAPER, R_PITCH, 3.0, lub, E_RED)
    warm = solve_line_contact(W_PAPER, R_PITCH, 3.0, lub, E_RED, initial=first)
    assert warm.h_central == pytest.approx(cold.h_central, rel=1e-6)
    assert warm.iterations <= cold.iterations


def test_non_convergence_is_a_named_error():
    with pytest.raises(ConvergenceError, match=r"u_sp = 2 m/s"):
        solve_line_contact(W_PAPER, R_PITCH, 2.0, Lubricant(), E_RED,
                           EHLSettings(max_iterations=2, continuation_steps=1))


@pytest.mark.parametrize("kwargs,name", [({"load_per_width": 0.0}, "load_per_width"),
                                         ({"radius": -1e-3}, "radius"),
                                         ({"entrainment_speed": 0.0}, "entrainment_speed")])
def test_bad_operating_point_is_rejected(kwargs, name):
    args = {"load_per_width": W_PAPER, "radius": R_PITCH, "entrainment_speed": 2.0, **kwargs}
    with pytest.raises(ConfigError, match=name):
        solve_line_contact(lubricant=Lubricant(), reduced_modulus=E_RED, **args)
