"""The verdict on one paper number (geardyn.accounting.verdicts, docs/accounting.md#verdicts)
on hand-made numbers: every verdict reached, each tolerance at its edge, the order of
precedence, and the counts per verdict."""
import pytest

from geardyn.accounting import verdicts as v
from geardyn.accounting.table import tolerances
from geardyn.config import load_config

TOL = 0.05   # the project's tolerance in Omega (accounting.tolerances.omega)


def test_each_verdict_is_reached():
    paper = 1.99
    assert v.verdict(paper, 2.01, {"fig09": 2.3}, (2.01, "default"), TOL)[0] == v.REPRODUCED
    assert v.verdict(paper, 2.3, {"fig09": 1.96, "all": 2.5}, (1.96, "refine fig09 2"),
                     TOL)[0] == v.BY_FIT
    assert v.verdict(paper, 2.3, {"fig09": 2.4}, (1.97, "design 3"), TOL)[0] == v.REACHABLE
    out, detail = v.verdict(paper, 2.3, {"fig09": 2.4}, (2.2, "design 3"), TOL)
    assert out == v.OUT_OF_REACH
    assert detail.startswith("by 0.16 beyond the tolerance 0.05")   # |2.2 - 1.99| - 0.05
    assert v.verdict(paper, 2.3, {}, (2.3, "default (study)"), TOL,
                     conflict="fig13a chaos interval high 0.43: why")[0] == v.CONFLICT
    assert v.verdict(paper, 2.3, {}, (2.3, "default (study)"), TOL,
                     searched=False)[0] == v.NOT_SEARCHED
    assert v.verdict(paper, None, {"fig09": None}, None, TOL) == (
        v.OUT_OF_REACH, "no evaluated point finds this boundary")


@pytest.mark.parametrize("tolerance", [0.05, 1.0, 0.5])   # Omega, b_h (um), Fig. 8 (%)
def test_the_tolerance_edge_counts_and_beyond_it_does_not(tolerance):
    for paper in (1.99, 2.42, 3.72, 0.43, 8.0):
        for sign in (1, -1):
            edge = paper + sign * tolerance           # rounded once: still within
            assert v.within(edge, paper, tolerance)
            assert v.verdict(paper, edge, {}, (edge, "x"), tolerance)[0] == v.REPRODUCED
            beyond = paper + sign * tolerance * (1 + 1e-6)
            assert not v.within(beyond, paper, tolerance)
            assert v.verdict(paper, beyond, {}, (beyond, "x"), tolerance)[0] == v.OUT_OF_REACH
            assert v.verdict(paper, beyond, {"f": edge}, (edge, "f"), tolerance)[0] == v.BY_FIT


def test_a_smaller_than_statement_needs_a_fall_by_the_tolerance():
    # Table 1: "larger D, smaller backlash": ours (mean at D max - at D min) <= -1 um
    assert v.within(-1.0, 0.0, 1.0, "below") and v.within(-3.0, 0.0, 1.0, "below")
    assert not v.within(-0.999, 0.0, 1.0, "below") and not v.within(0.5, 0.0, 1.0, "below")
    assert v.verdict(0.0, 0.0, {}, (0.0, "default (study)"), 1.0, searched=False,
                     relation="below")[0] == v.NOT_SEARCHED
    out, detail = v.verdict(0.0, 0.0, {}, (-0.4, "design 1"), 1.0, relation="below")
    assert out == v.OUT_OF_REACH and detail.startswith("by 0.6 beyond")   # -0.4 + 1


def test_precedence_default_then_fit_then_conflict_then_search():
    conflict = "fig09c chaos interval low 2.42: why"
    # a conflicting number the default meets is reproduced; one a fit meets, by fit
    assert v.verdict(0.43, 0.45, {}, (0.45, "x"), TOL, conflict=conflict)[0] == v.REPRODUCED
    assert v.verdict(0.43, 1.0, {"all": 0.40}, (0.40, "x"), TOL,
                     conflict=conflict)[0] == v.BY_FIT
    # reachable by some point but conflicting: the conflict is why not jointly
    out, detail = v.verdict(0.43, 1.0, {"all": 1.0}, (0.44, "refine fig09 5"), TOL,
                            conflict=conflict)
    assert out == v.CONFLICT and conflict in detail and "refine fig09 5" in detail
    # not searched wins over out of reach, never over a fit
    assert v.verdict(0.43, 1.0, {"all": 0.43}, None, TOL, searched=False)[0] == v.BY_FIT


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="tolerance"):
        v.within(1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="relation"):
        v.within(1.0, 1.0, 0.05, "above")
    with pytest.raises(ValueError, match="unknown verdicts"):
        v.verdict_counts(["reproduced", "nearly"])


def test_summary_rows_count_every_verdict_per_figure_and_overall():
    rows = [{"figure": "fig09", "verdict": v.REPRODUCED}, {"figure": "fig09", "verdict": v.CONFLICT},
            {"figure": "fig11", "verdict": v.OUT_OF_REACH}, {"figure": "fig09", "verdict": v.CONFLICT}]
    out = {r["figure"]: r for r in v.summary_rows(rows)}
    assert list(out) == ["fig09", "fig11", "all"]
    assert out["fig09"]["n_total"] == 3 and out["fig09"]["n_paper_conflict"] == 2
    assert out["all"]["n_total"] == 4
    for r in out.values():
        assert sum(r[v.count_column(x)] for x in v.VERDICTS) == r["n_total"]


def test_the_tolerances_have_one_home_the_schema():
    # accounting.tolerances (SI) in the paper's units: 0.05 in Omega, 1 um in b_h, 0.05 in mu0
    assert tolerances(load_config()) == pytest.approx(
        {"omega": 0.05, "half_backlash": 1.0, "friction_coefficient": 0.05}, rel=1e-12)
