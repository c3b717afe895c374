"""Band-aware 0–1 test: banded chaos read through its within-band motion (docs/analysis.md, "The 0–1 test")."""

import numpy as np
import pytest

from geardyn.analysis.indicators import analyse_poincare
from geardyn.analysis.periodicity import band_period
from geardyn.analysis.reference_systems import logistic_orbit, standard_map_orbit
from geardyn.analysis.zero_one import band_residual, band_zero_one_test, zero_one_test

N = 200                       # paper resolution (recorded Poincaré points per value)
SKELETON = np.array([0.0, 3.0, 1.0, 4.0, 1.5, 5.0, 2.0])     # 7 band centres, spacing >= 0.5


@pytest.mark.parametrize("r", [3.59, 3.6])
def test_two_band_logistic_chaos(r):
    # r in (3.5925, 3.6786): chaos on 2 bands visited alternately; the 2 bands merge at the
    # Misiurewicz point r = 3.67857 (Grebogi, Ott & Yorke 1982; Ott 2002 Fig. 2.11), and
    # lambda > 0 there (e.g. lambda ~ 0.18 at r = 3.6, Ott 2002 Fig. 2.11b).
    x = logistic_orbit(r, 0.3, N)
    assert band_period(x) == 2
    assert zero_one_test(x) < 0.5                 # plain test reads it as regular (0.24, 0.35)
    assert band_zero_one_test(x, 2) > 0.9         # within-band motion: chaotic (0.92, 0.97)
    ind = analyse_poincare(x[:, None], lle=0.18)
    assert (ind.bands, ind.regime_label, ind.agree) == (2, "chaos", True)
    assert ind.k01_plain < 0.5 < 0.9 < ind.k01


@pytest.mark.parametrize("r", [3.7, 4.0])
def test_unbanded_chaos_is_left_alone(r):
    # r = 3.7 (past the band merging) and r = 4: one band, the plain test applies.
    x = logistic_orbit(r, 0.3, N)
    assert band_period(x) == 0
    ind = analyse_poincare(x[:, None], lle=0.3)
    assert ind.k01 == ind.k01_plain > 0.95


N7 = 210                      # 30 iterates of the 7th return map (the test's minimum)


def test_period_7_skeleton_with_chaotic_band_motion():
    # Constructed banded chaos: 7 band centres + logistic (r = 4, lambda = ln 2) motion of
    # amplitude 0.2 inside each band (bands disjoint: spacing 0.5 > width 0.2).
    j = np.arange(N7)
    x = SKELETON[j % 7] + 0.2 * (logistic_orbit(4.0, 0.3, N7) - 0.5)
    assert band_period(x) == 7
    assert zero_one_test(x) < 0.8                 # 0.63: the skeleton hides the diffusion
    assert band_zero_one_test(x, 7) > 0.95        # 0.997
    resid = band_residual(x, 7)                   # the band centres are removed exactly
    np.testing.assert_allclose([resid[i::7].mean() for i in range(7)], 0.0, atol=1e-12)


def test_period_7_skeleton_with_quasi_periodic_band_motion_stays_regular():
    # Same bands, but regular (quasi-periodic: irrational rotation) motion inside them:
    # the band-aware test must not call it chaotic.
    j = np.arange(N7)
    x = SKELETON[j % 7] + 0.2 * np.cos(j * 7.0 * np.sqrt(2.0))
    assert band_period(x) == 7
    assert band_zero_one_test(x, 7) < 0.1         # -0.06


def test_regular_orbit_near_an_island_chain_needs_enough_return_iterates():
    # Standard map K = 0.5 from (2, 1): a regular (KAM) orbit that comes back near itself
    # every 8 iterates with a slow drift, so its 8 phase boxes are disjoint at these N.
    # With 25 iterates of the 8th return map (N = 200) the residual's drift reads as chaos
    # (K = 0.97), so the band-aware test is not applied (fewer than 30 iterates); with
    # N = 2000 it is, and stays regular (0.05; plain 0.02).
    for n, applied in ((200, False), (2000, True)):
        orbit = standard_map_orbit(0.5, 2.0, 1.0, n)
        pts = np.column_stack([np.cos(orbit[:, 0]), np.sin(orbit[:, 0]), orbit[:, 1]])
        assert band_period(pts) == 8
        ind = analyse_poincare(pts, lle=0.0)
        assert (ind.bands, ind.k01 != ind.k01_plain) == (8, applied)
        if applied:
            assert ind.k01 < 0.2 and (ind.regime_label, ind.agree) == ("QP", True)
    with pytest.raises(ValueError, match="N // bands >= 30"):
        band_zero_one_test(np.cos(standard_map_orbit(0.5, 2.0, 1.0, 200)[:, 0]), 8)


def test_periodic_sequence_with_noise_below_tolerance_stays_regular():
    # Period 4 plus noise of 1e-5 (below the strict tolerance 1e-3 x size = 4e-3): the strict
    # period test decides, no bands are reported, K stays that of a periodic orbit (0.0,
    # like the noiseless orbit). (A period 7 reads K = 0.71 at N = 200 with or without
    # noise: the plain test's known limit for periods near n_cut = 20, docs/analysis.md#the-01-test.)
    rng = np.random.default_rng(0)
    x = SKELETON[np.arange(N) % 4] + 1.0e-5 * rng.standard_normal(N)
    assert band_period(x) == 0
    ind = analyse_poincare(x[:, None], lle=-0.1)
    assert (ind.period, ind.bands, ind.regime_label, ind.agree) == (4, 0, "P4", True)
    assert ind.k01 == ind.k01_plain < 0.1


def test_exactly_periodic_residual_is_regular_and_iterate_method():
    # Exact period 4 gives a zero residual at p = 4: regular by definition (K = 0).
    x = np.tile([1.0, 2.0, 3.0, 2.5], 50)
    assert band_zero_one_test(x, 4) == 0.0
    # The p-th iterate (every p-th point, all phases, median K) on 2-band logistic chaos,
    # N = 2000 (1000 points per phase): chaotic, like the residual method.
    y = logistic_orbit(3.6, 0.3, 2000)
    assert band_zero_one_test(y, 2, method="iterate") > 0.95      # 0.997
    with pytest.raises(ValueError, match="N // bands >= 30"):
        band_zero_one_test(y[:200], 7, method="iterate")
    with pytest.raises(ValueError, match="method"):
        band_zero_one_test(y, 2, method="bogus")


@pytest.mark.parametrize("r", [3.2, 3.59, 3.7, 4.0])       # period 2, two-band, mixing chaos
@pytest.mark.parametrize("lle", [-0.05, 0.0, 0.05, float("nan")])
@pytest.mark.parametrize("n", [20, 200, 2000])                 # no K (N < 30), short, long
def test_the_agreement_decision_equals_the_full_indicators(r, lle, n):
    # decide_only is what the record extension asks below its last length: it must decide
    # exactly as the full analysis, on every branch of the rule (period with lambda1 above,
    # within or below lle_tol, or none; two bands; chaos; no lambda1; no K)
    x = logistic_orbit(r, 0.3, n)
    full = analyse_poincare(x, lle=lle)
    assert analyse_poincare(x, lle=lle, decide_only=True) is full.agree


@pytest.mark.parametrize("low,high", [(0.5, 0.8), (0.3, 0.3), (0.0, 1.0)])
def test_the_decision_with_k_between_or_at_the_thresholds(low, high):
    # A period-7 skeleton at N = 200 reads K = 0.71 (test above): between the default
    # thresholds, at them with equal thresholds, and a diverged record (always agrees)
    from geardyn.analysis.indicators import AnalysisSettings

    x = SKELETON[np.arange(N) % 7] + 0.05 * (logistic_orbit(4.0, 0.3, N) - 0.5)
    settings = AnalysisSettings(k01_low=low, k01_high=high)
    for lle in (-0.05, 0.0, 0.05, float("nan")):
        full = analyse_poincare(x, lle=lle, settings=settings)
        assert analyse_poincare(x, lle=lle, settings=settings, decide_only=True) is full.agree
    bad = np.where(np.arange(N) == 5, np.nan, x)
    assert analyse_poincare(bad, lle=0.05, decide_only=True) is True
