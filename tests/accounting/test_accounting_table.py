"""The rows of tables/paper_accounting.csv from hand-made inputs (geardyn.accounting.table):
every paper statement has its rows, ours is read from the right place (the study's table,
each fit's evaluation, the intervals of regimes.csv), the verdicts follow, and the summary
counts add up."""
import numpy as np
import pytest
import xarray as xr

from geardyn.accounting import table as t
from geardyn.accounting.verdicts import VERDICTS, count_column
from geardyn.analysis.paper_regimes import CASE_STATEMENTS, PAPER_STATEMENTS
from geardyn.analysis.regimes import CHAOTIC, QUASI_PERIODIC
from geardyn.calibration.score import number_id
from geardyn.config import load_config


def _paper_row(figure, panel, kind, regime, low, high, ours_low, ours_high=""):
    """A row of regimes_vs_paper.csv as the CSV reader returns it (strings)."""
    return {"figure": figure, "panel": panel, "kind": kind, "regime": regime,
            "parameter": "omega", "unit": "1", "paper_low": str(low),
            "paper_high": "" if high is None else str(high), "ours_low": str(ours_low),
            "ours_high": str(ours_high)}


def _interval(figure, panel, low, high, code):
    return {"figure": figure, "panel": panel, "direction": "up", "low": str(low),
            "high": str(high), "code": str(code)}


def _mesh():
    """A stiffness dataset: two phases in single contact, K(0.09)/K(0) = 1.06, 0.93."""
    mus, phase = [0.0, 0.09], np.arange(4) / 4
    k = np.array([[5.0, 5.0, 3.0, 3.0], [5.0, 5.0, 3.18, 2.79]]) * 1e8
    contact = np.array([[1, 1, 1, 1], [1, 1, 0, 0]])
    return xr.Dataset({"mesh_stiffness": (("friction_coefficient", "phase"), k),
                       "in_contact": (("pair", "phase"), contact)},
                      coords={"friction_coefficient": mus, "phase": phase})


TABLE1 = [{"D": "1.1", "mean_backlash_um": "40.0000"}, {"D": "1.9", "mean_backlash_um": "38.5"}]


@pytest.fixture(scope="module")
def config():
    return load_config()   # schema defaults: fits fig09 and all, the project's tolerances


def _rows(config, **given):
    inputs = dict(paper=[], regimes=[], table1=TABLE1, mesh_stiffness=_mesh(), design_evals=[],
                  refinement={"default": {"rows": []}, "fits": {}, "evaluations": {}}, gains=[])
    inputs.update(given)
    return t.accounting_rows(config, **inputs)


def test_every_statement_has_its_numbers_and_the_summaries_add_up(config):
    rows = _rows(config)
    numbers = [r for r in rows if r["row_type"] == "number"]
    ids = [r["number"] for r in numbers]
    assert len(ids) == len(set(ids))
    for s in PAPER_STATEMENTS:   # one number per finite bound (mixed, sequence: one)
        bounds = {"interval": 2, "jump": 2, "onset": 1}.get(s.kind, 1)
        bounds -= int(s.kind == "interval" and s.high is None)
        mine = [r for r in numbers if r["figure"] == s.figure and r["panel"] == s.panel
                and r["statement"] == s.text]
        assert len(mine) == bounds, s.text
    assert len([r for r in numbers if r["kind"] == "case"]) == len(CASE_STATEMENTS)
    assert {r["figure"] for r in numbers} >= {"fig08", "table1"}
    summary = {r["figure"]: r for r in rows if r["row_type"] == "summary"}
    assert summary["all"]["n_total"] == len(numbers)
    for name, s in summary.items():
        mine = [r for r in numbers if name in ("all", r["figure"])]
        assert s["n_total"] == len(mine)
        for verdict in VERDICTS:
            assert s[count_column(verdict)] == sum(r["verdict"] == verdict for r in mine)
    derived = [r for r in rows if r["row_type"] == "derived"]
    assert [r["paper"] for r in derived] == pytest.approx([1.99 - 1.81, 2.42 - 1.81], abs=1e-12)


def test_ours_comes_from_the_study_the_fits_and_the_evaluated_points(config):
    # fig09b chaos [1.99, 2.62]: the study 2.30 (out), fit 'fig09' 2.03 (in), a design
    # point 1.96 (in); fig09a chaos low 1.81: the study 1.83 (in)
    study = [_paper_row("fig09", "a", "interval", "chaos", 1.81, 2.84, 1.83, 2.5),
             _paper_row("fig09", "b", "interval", "chaos", 1.99, 2.62, 2.30, 2.5)]
    fit = [_paper_row("fig09", "a", "interval", "chaos", 1.81, 2.84, 2.0, 2.5),
           _paper_row("fig09", "b", "interval", "chaos", 1.99, 2.62, 2.03, 2.5)]
    design = [_paper_row("fig09", "a", "interval", "chaos", 1.81, 2.84, 1.8, 2.5),
              _paper_row("fig09", "b", "interval", "chaos", 1.99, 2.62, 1.96, 2.9)]
    refinement = {"default": {"rows": study}, "evaluations": {"k": {"rows": fit}},
                  "fits": {"fig09": {"figures": ["fig09"], "best": {"key": "k"},
                                     "history": [{"key": "k"}]},
                           "all": {"figures": ["fig09", "fig11", "fig13"],
                                   "best": {"key": "k"}, "history": []}}}
    rows = {r["number"]: r for r in _rows(config, paper=study, refinement=refinement,
                                         design_evals=[{"point": 3, "rows": design}])
            if r["row_type"] != "summary"}
    a = rows["fig09a chaos interval low 1.81"]
    assert a["verdict"] == "reproduced" and a["default"] == pytest.approx(1.83)
    b = rows["fig09b chaos interval low 1.99"]
    assert b["verdict"] == "reproduced by fit" and b["fit_fig09"] == pytest.approx(2.03)
    assert (b["reach_low"], b["reach_high"]) == pytest.approx((1.96, 2.30))
    assert b["closest_point"] == "design 3" and b["evaluated"] == 4   # 2 default, design, fit
    high = rows["fig09b chaos interval high 2.62"]
    assert high["verdict"] == "out of reach"
    assert high["closest_error"] == pytest.approx(-0.12) and high["fit_fig09_held_out"] == 0
    # the shift 1.81 -> 1.99 (+0.18): study 0.47, fit 0.03, design 0.16 (within 0.05)
    shift = rows["fig09b chaos onset shift from fig09a 0.18"]
    assert shift["row_type"] == "derived" and shift["verdict"] == "reachable, not jointly"
    assert shift["default"] == pytest.approx(0.47) and shift["closest"] == pytest.approx(0.16)
    # the named conflict and a number whose sweep nothing evaluated
    assert rows["fig09c chaos interval low 2.42"]["verdict"] == "paper conflict"
    assert rows["fig11a P1 interval high 3.72"]["verdict"] == "not searched"


def test_sequence_mixed_and_case_numbers_read_the_intervals(config):
    regimes = [_interval("fig09", "b", 0.5, 1.9, 1), _interval("fig09", "b", 1.95, 2.0, QUASI_PERIODIC),
               _interval("fig09", "b", 2.02, 2.6, CHAOTIC), _interval("fig09", "b", 2.63, 2.8, 2),
               _interval("fig09", "b", 2.83, 3.5, 1),
               _interval("fig13", "a", 0.0, 0.40, CHAOTIC), _interval("fig13", "a", 0.41, 0.45, 3),
               _interval("fig13", "a", 0.46, 1.0, CHAOTIC)]
    rows = {r["number"]: r for r in _rows(config, regimes=regimes) if r["row_type"] != "summary"}
    assert rows["fig09b P2>P1 sequence low 2.62"]["default"] == pytest.approx(2.63)
    assert rows["fig09b P2>P1 sequence low 2.62"]["verdict"] == "reproduced"
    assert rows["fig13a chaos+periodic+QP mixed low 0.43"]["default"] == pytest.approx(0.41)
    assert rows["fig10d QP case 2"]["default"] == pytest.approx(2.0)     # inside [1.95, 2.0]
    assert rows["fig10d QP case 2"]["verdict"] == "reproduced"           # despite the conflict
    assert rows["fig10e chaos case 2.61"]["default"] == pytest.approx(2.6)
    assert rows["fig10a P1 case 1"]["default"] == pytest.approx(1.0)
    assert rows["fig10b QP+chaos case 1.79"]["default"] == pytest.approx(1.95)
    assert rows["fig10b QP+chaos case 1.79"]["verdict"] == "not searched"


def test_class_runs_merge_consecutive_intervals_of_the_class():
    ivs = [_interval("f", "a", 0.5, 1.0, 1), _interval("f", "a", 1.1, 1.4, 2),
           _interval("f", "a", 1.5, 1.6, CHAOTIC), _interval("f", "a", 1.7, 2.0, 4)]
    assert t.class_runs(ivs, "periodic") == [(0.5, 1.4), (1.7, 2.0)]
    assert t.class_runs(list(reversed(ivs)), "P2") == [(1.1, 1.4)]
    assert t.class_runs(ivs, "QP+chaos") == [(1.5, 1.6)]
    assert t.nearest_start(t.class_runs(ivs, "periodic"), 1.6) == 1.7
    assert t.nearest_member([(0.5, 1.4)], 1.0) == 1.0 and t.nearest_member([], 1.0) is None
    with pytest.raises(ValueError, match="unknown regime class 'aperiodic'"):
        t.class_mask([1], "aperiodic")


def test_figure_8_and_table_1_values(config):
    value, text = t.fig08_value(_mesh())
    assert value == pytest.approx(7.0)   # |2.79/3 - 1| = 7 %, larger than 3.18/3 - 1 = 6 %
    assert "+6.00 %" in text and "-7.00 %" in text
    assert t.table1_value(TABLE1)[0] == pytest.approx(-1.5)
    rows = {r["number"]: r for r in _rows(config) if r["row_type"] != "summary"}
    assert rows["fig08b stiffness change with friction 8 %"]["tolerance"] == 0.5
    assert rows["fig08b stiffness change with friction 8 %"]["verdict"] == "not searched"
    trend = rows["table1 mean backlash change from the smallest to the largest D 0"]
    assert trend["verdict"] == "reproduced" and trend["tolerance"] == pytest.approx(1.0)


def test_the_friction_gain_columns():
    def g(gain, shift, within, reached, ratio):
        return {"gain": str(gain), "shift": str(shift), "within_tolerance": str(within),
                "reached": str(reached), "friction_to_damping": str(ratio)}

    hit = t.friction_gain_detail([g(8, 0.6, 1, 1, 0.2), g(1, 0.0, 0, 0, 0.01), g(4, 0.3, 0, 0, 0.1)])
    assert hit["friction_gain"] == 8.0 and hit["friction_work_fraction"] == 0.2
    assert hit["friction_gain_detail"].startswith("shift within tolerance from g = 8")
    past = t.friction_gain_detail([g(1, 0.0, 0, 0, 0.01), g(4, 0.9, 0, 1, 0.1)])
    assert past["friction_gain"] is None and past["friction_work_fraction"] == 0.1
    assert "passes the paper's from g = 4" in past["friction_gain_detail"]
    none = t.friction_gain_detail([g(1, 0.0, 0, 0, 0.01), g(32, 0.1, 0, 0, 0.5)])
    assert none["friction_gain"] is None and none["friction_work_fraction"] is None
    assert none["friction_gain_detail"].startswith("no g up to 32 moves the onset")


def test_number_ids_are_the_calibrations():
    s = next(s for s in PAPER_STATEMENTS if s.figure == "fig09" and s.panel == "c"
             and s.regime == "chaos")
    row = {"figure": "fig09", "panel": "c", "regime": "chaos", "kind": "interval",
           "paper_low": s.low, "paper_high": s.high}
    assert number_id(row, "low") in {n["number"] for n in t.statement_numbers()}
