"""The continuation rules on config/test.yaml (part of the reference run, `all archive`):
one sweep's continuation dataset against its brute-force sweep, and the table."""

import numpy as np

from geardyn.io import read_dataset

SWEEP = "fig09b"


def test_continuation_dataset(reference_run):
    ds = read_dataset(reference_run / "datasets" / f"continuation_{SWEEP}.nc")
    sweep = read_dataset(reference_run / "datasets" / f"bifurcation_{SWEEP}.nc")
    assert ds.attrs["sweep"] == SWEEP and ds.attrs["parameter"] == "omega"
    assert int(ds["branch_period"][0]) == 1
    kinds = ds["bifurcation_kind"].attrs["flag_meanings"].split()
    got = {kinds[k] for k in ds["bifurcation_kind"].values}
    assert {"fold", "period_doubling"} <= got
    # a period-2 branch was switched onto at a period doubling of the period-1 branch
    assert np.any(ds["branch_period"].values == 2)
    # the first sweep value: the branch starts on the sweep's period-1 attractor (same
    # kernel arithmetic; the sweep's 60 transient periods converge there to ~1e-7 of the
    # orbit size, docs/continuation.md)
    first = ds["poincare"].values[0]
    ref = sweep["poincare"].sel(direction="up").values[0, -1, :6]
    size = float(sweep["x_sp_max"].sel(direction="up")[0] - sweep["x_sp_min"].sel(direction="up")[0])
    assert np.max(np.abs(first - ref)) <= 1e-5 * size
    assert "config_json" in ds.attrs and "continuation" in ds.attrs["solver_json"]


def test_bifurcation_points_table(reference_run):
    import csv

    with open(reference_run / "tables" / "bifurcation_points.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    from geardyn.continuation.tables import COLUMNS

    assert rows and list(rows[0]) == list(COLUMNS)
    # Fig. 9b's first flip (Ω = 1.8504, docs/continuation.md) is in the table, beside a
    # brute-force boundary of each direction
    flips = [r for r in rows if r["sweep"] == SWEEP and r["kind"] == "period_doubling"
             and abs(float(r["value"]) - 1.8504) < 1e-3]
    assert {r["direction"] for r in flips} == {"up", "down"}


def test_cli_continue_equals_the_workflow_dataset(reference_run, workflow_repo, tmp_path):
    """`geardyn continue` (no Snakemake) writes the rule's dataset, bit for bit in every
    variable (fig13a: the cheapest sweep of config/test.yaml)."""
    import subprocess
    import sys
    from pathlib import Path

    out = tmp_path / "c.nc"
    proc = subprocess.run([str(Path(sys.executable).parent / "geardyn"), "continue",
                           "--config", "config/test.yaml", "--sweep", "fig13a", "--out",
                           str(out)], cwd=workflow_repo, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    cli, wf = read_dataset(out), read_dataset(reference_run / "datasets/continuation_fig13a.nc")
    assert set(cli.variables) == set(wf.variables)
    for name in cli.variables:
        assert np.array_equal(cli[name].values, wf[name].values), name
