"""Gottwald–Melbourne 0–1 test on maps with known dynamics."""

import numpy as np
import pytest

from geardyn.analysis.reference_systems import logistic_orbit, standard_map_orbit
from geardyn.analysis.zero_one import frequencies, zero_one_test

N = 2000   # GM09 §3 recommend N of order 10^3 or more


@pytest.mark.parametrize("theta0,p0", [(0.5, 0.3), (2.0, 1.0)])
def test_standard_map_regular_orbit_k_near_zero(theta0, p0):
    # K = 0.5 < K_c ≈ 0.9716 (Chirikov 1979): these orbits lie on KAM tori, regular.
    orbit = standard_map_orbit(0.5, theta0, p0, N)
    assert zero_one_test(np.cos(orbit[:, 0])) < 0.1


@pytest.mark.parametrize("theta0,p0", [(0.5, 0.3), (1.0, 2.0)])
def test_standard_map_chaotic_orbit_k_near_one(theta0, p0):
    # K = 6: widespread chaos (Chirikov 1979); GM09 expect K ≈ 1.
    orbit = standard_map_orbit(6.0, theta0, p0, N)
    assert zero_one_test(np.cos(orbit[:, 0])) > 0.95


@pytest.mark.parametrize("r,chaotic", [(3.5, False), (3.83, False), (3.7, True), (4.0, True)])
def test_logistic_map(r, chaotic):
    # r = 3.5: period 4; r = 3.83: inside the period-3 window; r = 3.7, 4: chaotic
    # (positive Lyapunov exponent; e.g. Ott 2002 Fig. 2.11).
    k = zero_one_test(logistic_orbit(r, 0.3, N))
    assert (k > 0.95) if chaotic else (k < 0.1)


def test_quasi_periodic_signal_is_regular():
    # Two incommensurate frequencies: bounded translation variables, K ≈ 0 (GM09 §4).
    j = np.arange(N)
    k = zero_one_test(np.cos(j * np.sqrt(2.0)) + 0.5 * np.sin(j * (np.sqrt(5.0) - 1.0)))
    assert k < 0.1


def test_constant_series_is_regular_and_deterministic():
    # A period-1 Poincaré sequence (constant to round-off) is regular by definition.
    jitter = 1.0e-15 * (np.arange(200) % 3)          # round-off-sized wander
    assert zero_one_test(4.5 * (1.0 + jitter)) == 0.0
    x = logistic_orbit(4.0, 0.2, 300)
    assert zero_one_test(x, seed=3) == zero_one_test(x, seed=3)
    c = frequencies(100, 0)
    assert np.all((c > np.pi / 5) & (c < 4 * np.pi / 5)) and c.size == 100


def test_short_or_bad_series():
    with pytest.raises(ValueError, match="n_cut"):
        zero_one_test(np.arange(20.0))
    assert np.isnan(zero_one_test(np.array([1.0, np.nan] * 50)))


def _direct_k(phi, c, n_cut, dtype=np.float64):
    """K_c by the definitions (GM09 (2.1)–(3.1)): M_c(n) as the direct average over j,
    every sum in ``dtype`` (np.longdouble: the round-off reference)."""
    phi, c = phi.astype(dtype), c.astype(dtype)
    j = np.arange(1, phi.size + 1, dtype=dtype)
    z = np.cumsum(phi * np.exp(1j * j * c[:, None]), axis=1)
    lags = np.arange(1, n_cut + 1, dtype=dtype)
    msd = np.array([np.mean(np.abs(z[:, n:] - z[:, :-n]) ** 2, axis=1)
                    for n in range(1, n_cut + 1)]).T
    d = msd - phi.mean() ** 2 * (1 - np.cos(lags * c[:, None])) / (1 - np.cos(c[:, None]))
    dd, xx = d - d.mean(axis=1, keepdims=True), lags - lags.mean()
    return ((dd * xx).sum(axis=1) / np.sqrt((dd * dd).sum(axis=1) * (xx * xx).sum())).astype(float)


def test_k_statistics_equal_the_direct_definition_and_do_not_depend_on_the_batch():
    from geardyn.analysis.zero_one import k_statistics

    rng = np.random.default_rng(3)
    c = frequencies(20, 1)
    for phi in (rng.standard_normal(500), np.sin(0.7 * np.arange(500)) + 0.3,
                logistic_orbit(3.7, 0.3, 500)):
        k = k_statistics(phi, c)
        # autocorrelation and edge sums against the O(N n_cut) sums: round-off, also for
        # lags past N/2, where the windows' first and last deficits overlap
        np.testing.assert_allclose(k, _direct_k(phi, c, 50), rtol=0, atol=1e-10)
        for n_cut in (250, 499):
            np.testing.assert_allclose(k_statistics(phi, c, n_cut), _direct_k(phi, c, n_cut),
                                       rtol=0, atol=1e-10)
        # each K_c to the bit whatever other rows share its transforms (the early exit
        # and a later full test compute them in different batches)
        rows = np.array([17, 2, 9])
        assert np.array_equal(k_statistics(phi, c, rows=rows), k[rows])


@pytest.mark.parametrize("mean,n", [(0.0, 2000), (50.0, 2000), (0.0, 10000)])
def test_k_statistics_are_exact_to_round_off_on_long_and_mean_dominated_records(mean, n):
    # Quasi-periodic records (K_c ≈ 0, D_c bounded: the cancellation-prone case), plain and
    # on a mean 500x their amplitude (D_c = M_c − μ² (1 − cos nc)/(1 − cos c) removes
    # almost all of M_c): K_c within 1e-11 of the long-double definition (measured: 1e-12
    # at N = 10 000, 2e-13 with the mean; a transform of the uncentred translation
    # variables errs by 1e-10 with the mean, and np.exp(1j j c) phases by 2e-11 at 10 000)
    from geardyn.analysis.zero_one import k_statistics

    j = np.arange(n)
    phi = mean + 0.1 * (np.cos(j * np.sqrt(2.0)) + 0.5 * np.sin(j * (np.sqrt(5.0) - 1.0)))
    c = frequencies(100, 0)[::25]
    np.testing.assert_allclose(k_statistics(phi, c), _direct_k(phi, c, n // 10, np.longdouble),
                               rtol=0, atol=1e-11)


def test_median_bounds_hold_whatever_the_unknown_values():
    from geardyn.analysis.zero_one import median_bounds

    rng = np.random.default_rng(0)
    for n in (10, 11, 100):
        for _ in range(200):
            vals = rng.choice([0.2, 0.5, 0.6, 0.8, 0.9], size=n)    # ties at 0.5, 0.8
            s = rng.integers(0, n + 1)
            lo, hi = median_bounds(vals[:s], n)
            assert np.isfinite(lo) == np.isfinite(hi) == (s >= n // 2 + 1)
            assert lo <= np.median(vals) <= hi
            # attained: the unknowns all above (below) every known value
            above = np.concatenate([vals[:s], np.full(n - s, 2.0)])
            below = np.concatenate([vals[:s], np.full(n - s, -2.0)])
            if s >= n // 2 + 1:
                assert (np.median(below), np.median(above)) == (lo, hi)


@pytest.mark.parametrize("below,above", [(0.5, None), (None, 0.8), (0.5, 0.8), (0.6, 0.6)])
def test_the_early_exit_decides_as_the_full_median(monkeypatch, below, above):
    # K_c sets drawn from a few values with ties exactly at the thresholds (classify's
    # strict inequalities K < k01_low, K > k01_high), fed to zero_one_test in place of
    # k_statistics: whenever it stops early, its answer lies on the full median's side
    from geardyn.analysis import zero_one

    rng = np.random.default_rng(1)
    stopped = 0
    for trial in range(300):
        kc = rng.choice([0.1, 0.5, 0.55, 0.6, 0.8, 0.95], size=100,
                        p=rng.dirichlet(np.ones(6)))
        calls = []

        def fake(phi, c, n_cut=None, rows=None):
            calls.append(len(rows))
            return kc[rows]
        monkeypatch.setattr(zero_one, "k_statistics", fake)
        zero_one._RECENT.clear()
        series = np.sin(np.arange(200) + trial)         # distinct series: no cache hit
        k = zero_one.zero_one_test(series, below=below, above=above)
        full = float(np.median(kc))
        side = (lambda v: (below is None or v < below, above is None or v > above))
        assert side(k) == side(full)
        stopped += sum(calls) < 100
        # the full test then computes the remaining K_c only, and K is the median of all
        assert zero_one.zero_one_test(series) == full
        assert sum(calls) == 100
    assert stopped > 100                              # the exit is taken, not only safe
