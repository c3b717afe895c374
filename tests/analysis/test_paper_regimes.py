"""The paper's reported intervals (docs/model.md#paper-results) and the comparison rows."""

import numpy as np
import pytest

from geardyn.analysis.regimes import CHAOTIC, QUASI_PERIODIC
from geardyn.analysis.paper_regimes import (PAPER_STATEMENTS, coexistence_intervals,
                                            comparison_rows, paper_regimes, paper_statements)


def test_every_figure_panel_is_encoded():
    # docs/model.md#paper-results lists panels a–c of Figs. 9, 11, 13.
    keys = {(s.figure, s.panel) for s in PAPER_STATEMENTS}
    assert keys == {(f, p) for f in ("fig09", "fig11", "fig13") for p in "abc"}
    chaos9a = [s for s in paper_statements("fig09", "a") if s.regime == "chaos"][0]
    assert (chaos9a.low, chaos9a.high) == (1.81, 2.84)     # paper: chaos [1.81, 2.84]


def synthetic_fig09a():
    # Our regimes on a grid of Ω: P1 to 1.62, P2 to 1.70, P3 to 1.80, chaos to 2.80, P1.
    v = np.round(np.arange(0.50, 3.501, 0.01), 2)
    codes = np.select([v <= 1.62, v <= 1.70, v <= 1.80, v <= 2.80], [1, 2, 3, CHAOTIC], 1)
    return v, codes


def test_comparison_rows_fig09a():
    v, codes = synthetic_fig09a()
    rows = {r["paper_statement"]: r for r in comparison_rows("fig09", "a", v, codes, sweep="f9a")}
    chaos = rows["chaos in [1.81, 2.84]"]
    # ours: chaos [1.81, 2.80] → differences 0 and −0.04, all values inside are chaotic
    # except 2.81–2.84 (4 of 104)
    assert chaos["ours_low"] == pytest.approx(1.81) and chaos["ours_high"] == pytest.approx(2.80)
    assert chaos["diff_low"] == pytest.approx(0.0, abs=1e-9)
    assert chaos["diff_high"] == pytest.approx(-0.04, abs=1e-9)
    assert chaos["coverage"] == pytest.approx(100 / 104)
    p1 = rows["1P for Omega in [0.58, 0.79]"]
    assert p1["ours_low"] == pytest.approx(0.50) and p1["coverage"] == 1.0
    p2 = rows["bifurcates into 2P at 1.63"]
    assert p2["ours_low"] == pytest.approx(1.63) and p2["diff_low"] == pytest.approx(0, abs=1e-9)
    multi = rows["3P and multi-periodic at 1.72"]
    assert multi["ours_low"] == pytest.approx(1.71)
    assert rows["jumping phenomenon in [0.79, 0.88]"]["ours"].startswith("not evaluated")
    assert rows["periodic again after 2.84"]["ours"].startswith("P1 [2.84, 3.5]")


def test_backlash_units_and_missing_regime():
    # Fig. 11 parameter in SI metres, paper in µm.
    v = np.linspace(0.0, 16e-6, 161)
    codes = np.where(v <= 3.7e-6, 1, 2)
    rows = comparison_rows("fig11", "a", v, codes)
    onset = [r for r in rows if r["kind"] == "onset"][0]
    assert onset["ours_low"] == pytest.approx(3.8) and onset["diff_low"] == pytest.approx(0.07)
    chaos = [r for r in rows if r["regime"] == "chaos"][0]
    assert chaos["ours"] == "no chaos in the sweep"


def test_mixed_and_jumps():
    v = np.linspace(0.0, 1.0, 101)
    codes = np.where((v > 0.5) & (v < 0.6), 2, CHAOTIC)
    codes[(v > 0.6) & (v < 0.65)] = QUASI_PERIODIC
    mixed = [r for r in comparison_rows("fig13", "a", v, codes) if r["kind"] == "mixed"][0]
    # in [0.43, 0.69]: 27 values; 9 P2 + 4 QP regular, 14 chaotic
    assert mixed["ours"] == "chaos 52%, periodic 33%, QP 15%"
    up = np.where(v < 0.3, 1.0, 2.0)
    down = np.where(v < 0.2, 1.0, 2.0)
    jumps = coexistence_intervals(v, up, down)
    assert jumps == [(pytest.approx(0.2), pytest.approx(0.29))]
    row = [r for r in comparison_rows("fig09", "b", v * 3, codes, jumps=[(0.7, 0.85)])
           if r["kind"] == "jump"][0]
    assert row["ours_low"] == 0.7 and row["diff_low"] == pytest.approx(0.7 - 0.81)


def test_paper_regimes_rows_name_the_source():
    rows = paper_regimes("fig11", "a")
    assert rows[0]["unit"] == "um" and rows[0]["high"] == 3.72      # paper: 1P [0, 3.72] µm
    # the paper (its DOI) and where this project tabulates its statements
    assert all("doi:10.1177/1687814020937500" in r["source"]
               and "docs/model.md#paper-results" in r["source"] for r in rows)
