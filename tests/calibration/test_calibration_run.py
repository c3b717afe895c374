"""The calibration end to end on config/test.yaml (a tiny space): products, held-out
marks, the calibrated config, resuming after lost evaluations without recomputing the
finished ones, and byte-for-byte reproducibility."""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys

import pytest
import yaml

from geardyn.calibration.cli import calibrate
from geardyn.calibration.space import apply
from geardyn.config import load_config

PRODUCTS = ("tables/calibration.csv", "tables/calibration_vs_paper.csv",
            "tables/calibration_sensitivity.csv", "calibration/calibrated.yaml",
            "calibration/refinement.json", "figures/calibration_landscape.pdf",
            "figures/calibration_landscape.png")


@pytest.fixture(scope="module")
def config(repo):
    return load_config(repo / "config" / "test.yaml")


@pytest.fixture(scope="module")
def first(config, tmp_path_factory):
    out = tmp_path_factory.mktemp("calibration")
    result = calibrate(config, out)
    return out, result, {p: (out / p).read_bytes() for p in PRODUCTS}


def _csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_every_design_point_and_refinement_evaluation_is_tabulated(config, first):
    out, result, _ = first
    cal = config["calibration"]
    assert result["design_computed"] == cal["design_points"]
    rows = _csv(out / "tables/calibration.csv")
    stages = [r["stage"] for r in rows]
    assert stages.count("default") == 1 and stages.count("design") == cal["design_points"]
    fits = result["refinement"]["fits"]
    assert stages.count("refine") == sum(len(f["history"]) for f in fits.values())
    for name, fit in fits.items():
        # the reported best is the lowest score the refinement saw
        assert fit["best"]["score"] == min(h["score"] for h in fit["history"])
        assert 1 <= len(fit["history"]) <= cal["refine"]["max_evaluations"] + 2


def test_held_out_numbers_are_marked_per_fit(config, first):
    out, _, _ = first
    rows = _csv(out / "tables/calibration_vs_paper.csv")
    assert {r["figure"] for r in rows} == {"fig09", "fig11"}
    for r in rows:
        # fit 'fig09' is scored on Fig. 9 only; fit 'all' on every figure of the test config
        assert r["fig09_held_out"] == ("0" if r["figure"] == "fig09" else "1")
        assert r["all_held_out"] == "0"
        assert float(r["scale"]) == pytest.approx(0.1 if r["parameter"] == "omega" else 0.5)


def test_the_calibrated_config_is_the_config_with_the_best_overrides(config, first):
    out, result, _ = first
    path = out / "calibration/calibrated.yaml"
    loaded = load_config(path)  # a complete, valid study
    best = result["refinement"]["fits"][config["calibration"]["calibrated_fit"]]["best"]
    assert loaded["run"] == "calibrated"
    assert loaded == apply({**config, "run": "calibrated"}, best["overrides"])
    assert loaded["dynamics"]["transmission_error"][0]["amplitude"] == pytest.approx(
        best["values"]["transmission_error_1"], rel=1e-15)
    assert yaml.safe_load(path.read_text())["sweeps"] == config["sweeps"]


def test_a_rerun_resumes_recomputing_only_lost_evaluations_with_the_same_bytes(config, first,
                                                                             tmp_path):
    out, result, products = first
    again = tmp_path / "again"
    shutil.copytree(out, again)
    (again / "calibration/design/point0002.json").unlink()
    refined = json.loads((again / "calibration/refinement.json").read_text())
    lost = refined["fits"]["fig09"]["history"][-1]["key"]
    (again / f"calibration/cache/{lost}.json").unlink()
    for p in PRODUCTS:
        (again / p).unlink()
    resumed = calibrate(config, again)
    # exactly the deleted design point and the deleted refinement evaluation
    assert resumed["design_computed"] == 1
    assert resumed["refinement_computed"] == 1
    for p in PRODUCTS:
        assert (again / p).read_bytes() == products[p], p


def test_calibrate_command_reports_a_bad_section_in_one_line(repo, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "geardyn.cli", "calibrate", "--config",
                           str(repo / "config/test.yaml"), "--set",
                           "calibration.calibrated_fit=nosuch", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert "calibration.calibrated_fit" in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
