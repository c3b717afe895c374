"""The `basins` target on config/test.yaml in the session's repository copy (run `basins`,
independent of the reference run): every study's dataset (CF coordinates, flags,
fractions) and figure, the same dataset as `geardyn basins`, and `basins` not in `all`."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from geardyn.io import read_dataset

pytestmark = pytest.mark.workflow
RUN = "basins"


@pytest.fixture(scope="module")
def basins_run(workflow_repo, snakemake_run):
    snakemake_run(workflow_repo, "basins", run=RUN, cores=2)
    return workflow_repo / "results" / RUN


def test_basins_target_writes_every_study_and_figure(basins_run, study):
    assert study.config["basins"], "config/test.yaml has no basin study"
    for name, spec in study.config["basins"].items():
        ds = read_dataset(basins_run / "datasets" / f"basins_{name}.nc")
        cx, cy = spec["x"]["coordinate"], spec["y"]["coordinate"]
        assert ds["basin"].dims == (cy, cx)
        assert ds.sizes[cx] == spec["x"]["points"] and ds.sizes[cy] == spec["y"]["points"]
        for c in (cx, cy):
            assert ds[c].attrs["units"] == "1" and ds[c].attrs["long_name"]
        flags = ds["basin"].attrs
        assert list(flags["flag_values"]) == list(range(ds.sizes["attractor"]))
        assert len(flags["flag_meanings"].split()) == ds.sizes["attractor"]
        np.testing.assert_allclose(ds["grid_fraction"].sum(), 1.0, atol=1e-12)
        assert json.loads(ds.attrs["config_json"])["basins"][name] == spec
        for ext in ("pdf", "png"):
            assert (basins_run / "figures" / f"basins_{name}.{ext}").stat().st_size > 0


def test_cli_writes_the_same_data(basins_run, workflow_repo, study, tmp_path):
    name = next(iter(study.config["basins"]))
    out = tmp_path / "cli.nc"
    env = {**os.environ, "PYTHONPATH": str(workflow_repo / "src")}   # the copy's code
    proc = subprocess.run([sys.executable, "-m", "geardyn.cli", "basins", "--config",
                           "config/test.yaml", "--basin", name, "--out", str(out)],
                          cwd=workflow_repo, capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0, proc.stderr
    rule = read_dataset(basins_run / "datasets" / f"basins_{name}.nc")
    cli = read_dataset(out)
    # the data digest covers every variable and coordinate (geardyn.io.data_digest)
    for var in rule.variables:
        np.testing.assert_array_equal(rule[var].values, cli[var].values, err_msg=var)


def test_basins_are_not_part_of_all(workflow_repo, snakemake_run):
    out = snakemake_run(workflow_repo, "all", "-n", run="basins_dry", cores=1).stdout
    assert "basins_study" not in out and "basins_figure" not in out
