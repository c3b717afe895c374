"""The discrepancy score against the paper's numbers (geardyn.calibration.score) and the
sensitivity regression (geardyn.calibration.sensitivity)."""

from __future__ import annotations

import numpy as np
import pytest

from geardyn.analysis.paper_regimes import PAPER_STATEMENTS
from geardyn.calibration.score import CONFLICTS, number_id, numbers, score
from geardyn.calibration.sensitivity import effects, most_influential
from geardyn.calibration.space import Parameter

SCALES = {"omega": 0.1, "half_backlash": 5.0e-7, "friction_coefficient": 0.033}


def _row(figure, panel, parameter, unit, kind, regime, paper_low, paper_high, ours_low,
         ours_high):
    return {"figure": figure, "panel": panel, "parameter": parameter, "unit": unit,
            "kind": kind, "regime": regime, "paper_low": paper_low, "paper_high": paper_high,
            "ours_low": ours_low, "ours_high": ours_high}


ROWS = [
    # chaos window 1.81-2.84 against ours 2.01-2.54: errors +2 and -3 (scale 0.1)
    _row("fig09", "a", "omega", "1", "interval", "chaos", 1.81, 2.84, 2.01, 2.54),
    # an onset we do not find: counts the cap
    _row("fig09", "a", "omega", "1", "onset", "P2", 1.63, 1.63, "", ""),
    # b_h in µm against the SI scale 5e-7 m = 0.5 µm: (1.12 - 3.72)/0.5 = -5.2
    _row("fig11", "a", "half_backlash", "um", "interval", "P1", 0.0, 3.72, 0.0, 1.12),
    # open-ended interval: only its low bound is a number
    _row("fig11", "a", "half_backlash", "um", "interval", "chaos", 13.4, "", 10.28, 16.0),
    # no single number: left out
    _row("fig13", "a", "friction_coefficient", "1", "mixed", "chaos+periodic+QP", 0.43, 0.69, "", ""),
]


def test_numbers_are_signed_errors_normalised_by_the_axis_scale():
    got = {n["number"]: n["error"] for n in numbers(ROWS, SCALES, cap=3.0)}
    # hand-computed from ROWS (comments above)
    assert got == pytest.approx({
        "fig09a chaos interval low 1.81": 2.0, "fig09a chaos interval high 2.84": -3.0,
        "fig09a P2 onset low 1.63": 3.0,
        "fig11a P1 interval low 0": 0.0, "fig11a P1 interval high 3.72": -5.2,
        "fig11a chaos interval low 13.4": (10.28 - 13.4) / 0.5}, rel=1e-12)


def test_the_score_is_the_mean_squared_error_clipped_at_the_cap():
    # Fig. 9 numbers: 2², (-3)², 3² -> mean 22/3; Fig. 11: 0, min(5.2², 9), min(6.24², 9) -> 6
    assert score(ROWS, ["fig09"], SCALES, cap=3.0) == pytest.approx(22.0 / 3.0, rel=1e-12)
    assert score(ROWS, ["fig11"], SCALES, cap=3.0) == pytest.approx(6.0, rel=1e-12)
    assert score(ROWS, ["fig09", "fig11"], SCALES, cap=3.0) == pytest.approx(40.0 / 6.0, rel=1e-12)
    # a larger cap lets the large errors count in full: (0 + 27.04 + 38.9376)/3
    assert score(ROWS, ["fig11"], SCALES, cap=10.0) == pytest.approx((27.04 + 38.9376) / 3, rel=1e-12)
    assert np.isnan(score(ROWS, ["fig13"], SCALES, cap=3.0))


def test_every_number_of_the_paper_has_its_own_name_and_every_conflict_is_one():
    named = [number_id({**vars(s), "paper_low": s.low, "paper_high": s.high}, b)
             for s in PAPER_STATEMENTS for b in ("low", "high") if getattr(s, b) is not None]
    ids = set(named)
    # Fig. 13a states two chaos intervals: their numbers must not share a name
    assert len(ids) == len(named)
    for a, b, why in CONFLICTS:
        assert a in ids and b in ids and why


def test_the_regression_recovers_a_linear_dependence_and_its_choices():
    rng = np.random.default_rng(0)
    params = [Parameter("x", "", ("a",), 0.0, 1.0), Parameter("y", "", ("b",), 0.0, 1.0),
              Parameter("m", "", choices=(("p", ()), ("q", ("k=1",))))]
    units = rng.random((16, 3))
    q = (units[:, 2] >= 0.5).astype(float)
    # a known function of the unit coordinates: effect 2 of x, -0.5 of y, -3 of choice q
    y = 1.0 + 2.0 * units[:, 0] - 0.5 * units[:, 1] - 3.0 * q
    values = list(y)
    values[3] = None  # a missing boundary is left out, not fitted
    rows = effects(params, units, {"boundary": values})
    got = {r["term"]: r["effect"] for r in rows}
    assert got == pytest.approx({"x": 2.0, "y": -0.5, "m=q": -3.0}, abs=1e-10)
    assert all(r["points"] == 15 and r["r2"] == pytest.approx(1.0, abs=1e-12) for r in rows)
    assert most_influential(rows, "boundary", params) == ["x", "y"]
