"""The calibration target of the workflow on config/test.yaml, resumed as after a kill
during the design (one design evaluation, the refinement and the products missing): the
lost evaluation is the only one recomputed, the refinement reads every evaluation from
its cache, and the products come back byte for byte."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.workflow

BIN = Path(sys.executable).parent
# s, per snakemake call, as in tests/workflow/conftest.py: the run shares the two cores with
# the other xdist worker (scripts/test.sh)
TIMEOUT = 1200
PRODUCTS = ("tables/calibration.csv", "tables/calibration_vs_paper.csv",
            "tables/calibration_sensitivity.csv", "calibration/calibrated.yaml",
            "figures/calibration_landscape.png")


def _snakemake(repo: Path, workdir: Path) -> str:
    env = {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}",
           "PYTHONPATH": os.pathsep.join(filter(None, [str(repo / "src"),
                                                       os.environ.get("PYTHONPATH")]))}
    proc = subprocess.run(
        [str(BIN / "snakemake"), "calibration", "--cores", "2", "-s", str(repo / "Snakefile"),
         "--directory", str(workdir), "--configfile", str(repo / "config/test.yaml"),
         "--config", "run=calwf"], capture_output=True, text=True, timeout=TIMEOUT, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def test_a_lost_design_evaluation_is_the_only_one_recomputed(repo, tmp_path):
    out = tmp_path / "results/calwf"
    _snakemake(repo, tmp_path)
    before = {p: (out / p).read_bytes() for p in PRODUCTS}
    # what a kill while point 3 was running leaves: no point 3, nothing downstream
    for p in ("calibration/design/point0003.json", "calibration/refinement.json", *PRODUCTS):
        (out / p).unlink()
    text = _snakemake(repo, tmp_path)
    # one design job (the lost point), then the refinement and the report again
    assert set(re.findall(r"Calibration: design point (\d{4})", text)) == {"0003"}
    log = (out / "logs/calibration_refine.log").read_text()
    assert "refinement: 0 evaluations computed" in log  # every one read from its cache
    for p in PRODUCTS:
        assert (out / p).read_bytes() == before[p], p
