"""`snakemake paper_accounting` on config/test.yaml (docs/accounting.md), on a copy of the
session's reference run (the study is there; this adds the tiny calibration, two friction
gains of two tiny sweeps and the table, about a minute): a row and a verdict for every statement
of Figs. 9, 11 and 13 (geardyn.analysis.paper_regimes) and every case statement, summary
counts consistent with the rows, the friction-gain table with g = 1 equal to the study's
own onsets, the figure, and the report built for the target with both and their captions."""
from __future__ import annotations

import csv
import json
import re
import shutil

import pytest

from geardyn.accounting.verdicts import VERDICTS, count_column
from geardyn.analysis.paper_regimes import CASE_STATEMENTS, PAPER_STATEMENTS

pytestmark = pytest.mark.workflow


def _csv(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def accounting(workflow_repo, reference_run, snakemake_run):
    """results/accounting: the reference run's products copied (mtimes kept; without
    Snakemake metadata they count as up to date), then `snakemake paper_accounting`, so
    the reference run itself stays the products of `all archive`."""
    run = workflow_repo / "results" / "accounting"
    if not run.exists():
        shutil.copytree(reference_run, run, symlinks=True)
    snakemake_run(workflow_repo, "paper_accounting", run=run.name)
    return run


def test_every_statement_of_figures_9_11_13_has_a_row_and_a_verdict(accounting):
    rows = _csv(accounting / "tables/paper_accounting.csv")
    numbers = [r for r in rows if r["row_type"] == "number"]
    for s in PAPER_STATEMENTS:
        mine = [r for r in numbers if (r["figure"], r["panel"], r["statement"])
                == (s.figure, s.panel, s.text)]
        assert mine, f"no row for {s.figure}{s.panel} {s.text!r}"
        assert all(r["verdict"] in VERDICTS and r["detail"] for r in mine), s.text
        assert all(float(r["paper"]) in (s.low, s.high) for r in mine), s.text
    cases = {r["number"] for r in numbers if r["kind"] == "case"}
    assert len(cases) == len(CASE_STATEMENTS)
    # test.yaml calibrates fig09a, fig09b, fig11a only: the other panels are not searched
    # unless the default meets them or they conflict
    for r in numbers:
        if r["kind"] in ("interval", "onset", "jump") and r["figure"] + r["panel"] in (
                "fig09a", "fig09b", "fig11a"):
            assert int(r["evaluated"]) > 1 and r["verdict"] != "not searched", r["number"]
        if r["verdict"] == "reproduced":
            assert abs(float(r["default"]) - float(r["paper"])) <= float(r["tolerance"]) * (1 + 1e-6)
        if r["reach_low"] != "":
            assert float(r["reach_low"]) <= float(r["closest"]) <= float(r["reach_high"])


def test_the_counts_per_verdict_are_consistent(accounting):
    rows = _csv(accounting / "tables/paper_accounting.csv")
    numbers = [r for r in rows if r["row_type"] == "number"]
    summary = {r["figure"]: r for r in rows if r["row_type"] == "summary"}
    assert set(summary) == {r["figure"] for r in numbers} | {"all"}
    for name, s in summary.items():
        mine = [r for r in numbers if name in ("all", r["figure"])]
        assert int(s["n_total"]) == len(mine)
        assert sum(int(s[count_column(v)]) for v in VERDICTS) == len(mine)
        for v in VERDICTS:
            assert int(s[count_column(v)]) == sum(r["verdict"] == v for r in mine), (name, v)
    assert sum(int(s["n_total"]) for n, s in summary.items() if n != "all") == len(numbers)
    assert len([r for r in rows if r["row_type"] == "derived"]) == 2


def test_the_friction_gain_table_at_gain_one_is_the_study(accounting, study):
    gains = _csv(accounting / "tables/friction_gain.csv")
    fg = study.config["accounting"]["friction_gain"]
    assert {(float(r["gain"]), r["sweep"]) for r in gains} == {
        (float(g), s) for g in fg["gains"] for s in fg["sweeps"]}
    paper = {(r["figure"], r["panel"]): r for r in _csv(accounting / "tables/regimes_vs_paper.csv")
             if r["kind"] == "interval" and r["regime"] == "chaos"}
    for r in gains:
        assert float(r["effective_coefficient"]) == pytest.approx(
            float(r["gain"]) * float(r["friction_coefficient"]), rel=1e-12)
        assert 0.0 <= float(r["friction_to_damping"]) < 1.0   # |W_f| / W_d, measured ≤ 0.04
        if float(r["gain"]) == 1.0:   # the same sweep as the study's, integrated again
            assert r["onset"] == paper[(r["figure"], r["panel"])]["ours_low"]
    shifts = {r["panel"]: r for r in _csv(accounting / "tables/paper_accounting.csv")
              if r["row_type"] == "derived"}
    assert set(shifts) == {"b", "c"} and all(r["friction_gain_detail"] for r in shifts.values())


def test_the_figure_and_the_report_of_the_target(accounting, workflow_repo, snakemake_run):
    for ext in ("pdf", "png"):
        assert (accounting / f"figures/paper_accounting.{ext}").stat().st_size > 20_000
    report = accounting / "accounting_report.html"
    snakemake_run(workflow_repo, "paper_accounting", "--report",
                  str(report.relative_to(workflow_repo)), run=accounting.name)
    text = report.read_text(encoding="utf-8")
    results = json.loads(re.search(r"var results = (\{.*?\});\s*</script>", text, re.S).group(1))
    for name in ("tables/paper_accounting.csv", "figures/paper_accounting.png"):
        entry = results[f"results/{accounting.name}/{name}"]
        assert "reproduced by fit" in entry["caption"] and "not searched" in entry["caption"]
