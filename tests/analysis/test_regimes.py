"""Regime decision rule, intervals, CF flags and the per-value indicator bundle."""

import numpy as np
import pytest

from geardyn.analysis.regimes import CHAOTIC, DIVERGED, FLAG_MEANINGS, FLAG_VALUES, QUASI_PERIODIC, UNDETERMINED, agreement_fraction, classify, classify_many, intervals_rows, label, regime_intervals
from geardyn.analysis.indicators import AnalysisSettings, analyse_poincare, indicator_dataset
from geardyn.analysis.reference_systems import logistic_orbit


def test_flags_are_consistent():
    meanings = FLAG_MEANINGS.split()
    assert len(meanings) == FLAG_VALUES.size == DIVERGED + 1
    assert meanings[2] == "period_2" and meanings[CHAOTIC] == "chaotic"
    assert [label(c) for c in (1, 32, QUASI_PERIODIC, CHAOTIC, DIVERGED, UNDETERMINED)] == \
        ["P1", "P32", "QP", "chaos", "diverged", "?"]


@pytest.mark.parametrize("args,code,agree", [
    ((1, -0.2, 0.0, False), 1, True),            # stable period 1, all agree
    ((2, 0.0, 0.1, False), 2, True),             # period 2 at a bifurcation (λ = 0)
    ((3, 0.3, 0.9, False), 3, False),            # period found but λ > 0: disagree
    ((0, 0.2, 0.95, False), CHAOTIC, True),
    ((0, 0.2, 0.3, False), CHAOTIC, False),      # λ decides, K disagrees
    ((0, 0.001, 0.05, False), QUASI_PERIODIC, True),
    ((0, -0.3, 0.05, False), UNDETERMINED, False),   # period > 32 or transient
    ((0, np.nan, 0.95, False), CHAOTIC, True),   # no LLE: K decides
    ((0, np.nan, 0.6, False), UNDETERMINED, False),
    ((5, np.nan, np.nan, False), 5, True),
    ((0, np.nan, np.nan, True), DIVERGED, True),
])
def test_decision_rule(args, code, agree):
    r = classify(*args, lle_tol=0.01, k01_low=0.5, k01_high=0.8)
    assert (r.code, r.agree) == (code, agree)


def test_classify_many_and_agreement():
    codes, agree = classify_many([1, 0, 0, 0], [-0.1, 0.5, 0.5, np.nan], [0.0, 0.9, 0.1, 0.0],
                                 [False, False, False, True])
    assert codes.tolist() == [1, CHAOTIC, CHAOTIC, DIVERGED]
    assert agree.tolist() == [True, True, False, True]
    # diverged values are excluded: 2 of 3 agree
    assert agreement_fraction(codes, agree) == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="k01_low"):
        classify(1, 0.0, 0.0, k01_low=0.9, k01_high=0.5)


def test_regime_intervals_runs_in_sweep_order():
    v = np.linspace(0.5, 1.4, 10)
    codes = [1, 1, 1, 2, 2, CHAOTIC, CHAOTIC, CHAOTIC, 2, 1]
    ivs = regime_intervals(v, codes)
    assert [(iv.label, iv.n_values) for iv in ivs] == \
        [("P1", 3), ("P2", 2), ("chaos", 3), ("P2", 1), ("P1", 1)]
    assert ivs[2].low == pytest.approx(1.0) and ivs[2].high == pytest.approx(1.2)
    # a down sweep: same runs reversed, low/high still min/max
    down = regime_intervals(v[::-1], codes[::-1])
    assert [iv.label for iv in down] == ["P1", "P2", "chaos", "P2", "P1"]
    assert down[2].low == pytest.approx(1.0)
    rows = intervals_rows("fig11a", "half_backlash", "up", v * 1e-6, codes, unit="um",
                          scale=1e6, figure="fig11", panel="a")
    assert rows[0]["low"] == pytest.approx(0.5) and rows[0]["figure"] == "fig11"
    with pytest.raises(ValueError, match="length"):
        regime_intervals(v, codes[:-1])


def test_analyse_poincare_on_maps():
    settings = AnalysisSettings()
    # Period-2 sequence (logistic r = 3.2 after the transient), λ = −0.458/iterate
    # (closed form, see test_lyapunov), here fed as the exponent per period.
    p2 = logistic_orbit(3.2, 0.3, 200)
    ind = analyse_poincare(p2, lle=-0.458, settings=settings)
    assert (ind.period, ind.n_distinct, ind.regime_label, ind.agree) == (2, 2, "P2", True)
    chaos = logistic_orbit(4.0, 0.3, 200)
    ind = analyse_poincare(chaos, lle=np.log(2.0), settings=settings)
    assert (ind.period, ind.regime_label, ind.agree) == (0, "chaos", True)
    assert ind.k01 > 0.8
    ind = analyse_poincare(np.full((200, 2), np.inf))
    assert ind.regime == DIVERGED and ind.diverged
    ds = indicator_dataset([ind, ind])
    assert all("units" in ds[v].attrs and "long_name" in ds[v].attrs for v in ds.data_vars)
    assert ds["regime"].attrs["flag_meanings"] == FLAG_MEANINGS and "period_n" in ds
    with pytest.raises(ValueError, match="unknown analysis settings"):
        AnalysisSettings.from_mapping({"period_tol": 1e-3})
    with pytest.raises(ValueError, match="analysis.k01_high = 1.3"):
        AnalysisSettings(k01_high=1.3)
