"""The generic labelling, fractions and entropies (geardyn.basins.labels) on the forced
Duffing oscillator x'' + δ x' + α x + β x³ = γ cos ωt, independent of the gear kernel.

Reference system: the double-well oscillator α = −1, β = 1 with δ = 0.25, γ = 0.1, ω = 1.2.
The forcing is far below the cross-well threshold, so the attractors are two period-1
orbits, one in each well (x > 0 and x < 0 at every Poincaré point), whose basins
interleave in spirals over [−2, 2]² (Ueda-type picture).  The "direct count" labels an
initial condition by the sign of x at its last Poincaré point, with no period detection or
matching: the pipeline's fractions must equal it within one binomial standard error.
Integration: scipy solve_ivp DOP853, rtol = atol = 1e-10 (all initial conditions as one
vectorised system), 40 transient + 32 recorded forcing periods (damping contracts by
exp(−δT/2) ≈ 0.52 per period, so ~1e-11 left after the transient)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.stats import qmc

from geardyn.basins.labels import (basin_entropy, basin_fractions, classify_sequences,
                                   match_attractors)

DELTA, ALPHA, BETA, GAMMA, OMEGA = 0.25, -1.0, 1.0, 0.1, 1.2
N_TRANSIENT, N_RECORD = 40, 32


def duffing_poincare(x0: np.ndarray, v0: np.ndarray) -> np.ndarray:
    """(M, N_RECORD, 2) stroboscopic points (x, x') at t = kT of M initial conditions."""
    def rhs(t, y):
        x, v = y[0::2], y[1::2]
        out = np.empty_like(y)
        out[0::2] = v
        out[1::2] = -DELTA * v - ALPHA * x - BETA * x ** 3 + GAMMA * np.cos(OMEGA * t)
        return out

    y0 = np.empty(2 * x0.size)
    y0[0::2], y0[1::2] = x0, v0
    period = 2 * np.pi / OMEGA
    times = np.arange(N_TRANSIENT, N_TRANSIENT + N_RECORD) * period
    sol = solve_ivp(rhs, (0.0, times[-1]), y0, method="DOP853", rtol=1e-10, atol=1e-10,
                    t_eval=times)
    assert sol.status == 0
    return sol.y.T.reshape(N_RECORD, x0.size, 2).transpose(1, 0, 2)


@pytest.fixture(scope="module")
def grid():
    n = 20
    xs = np.linspace(-2.0, 2.0, n)
    x, v = np.meshgrid(xs, xs)
    return n, duffing_poincare(x.ravel(), v.ravel())


@pytest.fixture(scope="module")
def samples():
    u = qmc.scale(qmc.Sobol(2, scramble=True, seed=3).random(256), [-2.0, -2.0], [2.0, 2.0])
    return duffing_poincare(u[:, 0], u[:, 1])


def _label(points):
    regimes = classify_sequences(points)
    return match_attractors(points, regimes, match_tolerance=0.02)


def test_two_period_one_attractors_one_per_well(grid):
    n, points = grid
    labels, table = _label(points)
    assert [a.name for a in table] == ["period_1", "period_1"]
    # each attractor's representative point lies in one well (x = ±1 at rest)
    assert sorted(np.sign(a.points[0, 0]) for a in table) == [-1.0, 1.0]


def test_grid_fractions_equal_the_direct_count(grid):
    n, points = grid
    labels, table = _label(points)
    f, err = basin_fractions(labels, len(table))
    for j, att in enumerate(table):
        direct = np.mean(np.sign(points[:, -1, 0]) == np.sign(att.points[0, 0]))
        assert abs(f[j] - direct) <= err[j], (j, f[j], direct, err[j])
    assert f.sum() == pytest.approx(1.0, abs=1e-12)
    assert 0.3 < f[0] < 0.7   # interleaved basins, neither dominant (the picture above)


def test_sobol_fractions_agree_with_the_grid_within_sampling_error(grid, samples):
    n, points = grid
    both = np.concatenate([points, samples])
    labels, table = _label(both)
    assert len(table) == 2   # the samples find no attractor the grid lacks
    f_grid, e_grid = basin_fractions(labels[:n * n], 2)
    f_s, e_s = basin_fractions(labels[n * n:], 2)
    # independent estimates of one area fraction: 3 combined binomial standard errors
    assert np.all(np.abs(f_grid - f_s) <= 3 * np.hypot(e_grid, e_s)), (f_grid, f_s)


def test_entropy_of_the_duffing_picture_is_that_of_a_smooth_boundary(grid):
    n, points = grid
    labels, _ = _label(points)
    s_b, s_bb, n_boxes, n_boundary = basin_entropy(labels.reshape(n, n), 5)
    assert n_boxes == 16 and 0 < n_boundary <= 16
    # two attractors: S_i <= ln 2 in every box, so S_b <= S_bb <= ln 2 (Daza et al. 2016)
    assert 0.0 < s_b <= s_bb <= np.log(2) + 1e-12
