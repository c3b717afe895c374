"""`snakemake --cores 1 model_variants` on config/test.yaml (docs/model.md#friction-models).

One run (results/variants of the session's repository copy; about 1.5 min on two shared
cores: the stiffness stage and 6 variants x 4 tiny sweeps): the table has every variant
of the config (at least 5), the four compared quantities of each study sweep with the
paper's number beside ours and a signed error, and the figure exists.
"""
from __future__ import annotations

import csv

import pytest

from geardyn.analysis.paper_regimes import paper_regimes
from geardyn.io import config_of, read_dataset

pytestmark = pytest.mark.workflow


def test_model_variants_target_writes_table_and_figure(workflow_repo, study, snakemake_run):
    snakemake_run(workflow_repo, "model_variants", run="variants", cores=1)
    out = workflow_repo / "results" / "variants"
    with open(out / "tables" / "model_variants_vs_paper.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    variants = study.config["model_variants"]["variants"]
    assert len(variants) >= 5 and {r["variant"] for r in rows} == set(variants)
    for r in rows:
        assert r["paper"] != ""
        if r["ours"] != "":
            assert abs(float(r["error"]) - (float(r["ours"]) - float(r["paper"]))) < 1e-5
    # the paper's chaos onset at μ0 = 0, 0.05, 0.09 (Fig. 9) is in every variant's rows
    onset = {(r["variant"], r["panel"]): float(r["paper"]) for r in rows
             if r["quantity"] == "chaos_onset"}
    for panel in "abc":
        paper = [s["low"] for s in paper_regimes("fig09", panel) if s["regime"] == "chaos"][0]
        assert all(onset[(v, panel)] == paper for v in variants)
    assert {r["quantity"] for r in rows if r["figure"] == "fig11"} == {"p1_end"}
    for ext in ("pdf", "png"):
        assert (out / "figures" / f"model_variants_chaos.{ext}").stat().st_size > 10_000
    # a variant's dataset carries the stage's title and, as provenance, that variant's
    # slice only (editing another variant reruns nothing of it)
    ds = read_dataset(out / "model_variants" / "dynamic_sliding" / "fig09b.nc")
    assert ds.attrs["title"] == "Model variant dynamic_sliding: labelled sweep fig09b"
    config = config_of(ds)
    assert list(config["model_variants"]["variants"]) == ["dynamic_sliding"]
    assert config["model_variant"] == "dynamic_sliding"
    assert config["friction"]["sliding"] == "dynamic"   # the variant's override applied


def test_cli_model_variant_equals_the_workflow_datasets(workflow_repo, study, snakemake_run,
                                                        tmp_path):
    """`geardyn model-variant` (no Snakemake) writes the rule's datasets, bit for bit in
    every variable and with the same config slice as provenance."""
    import subprocess
    import sys
    from pathlib import Path

    snakemake_run(workflow_repo, "model_variants", run="variants", cores=1)   # up to date if run
    proc = subprocess.run([str(Path(sys.executable).parent / "geardyn"), "model-variant",
                           "--config", "config/test.yaml", "--variant", "current", "--out",
                           str(tmp_path)], cwd=workflow_repo, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    for sweep in study.config["model_variants"]["sweeps"]:
        cli = read_dataset(tmp_path / f"{sweep}.nc")
        wf = read_dataset(workflow_repo / "results" / "variants" / "model_variants" / "current"
                          / f"{sweep}.nc")
        assert config_of(cli) == config_of(wf), sweep
        assert set(cli.variables) == set(wf.variables), sweep
        for name in cli.variables:
            assert cli[name].variable.equals(wf[name].variable), name   # NaN = NaN
