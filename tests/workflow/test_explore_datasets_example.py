"""examples/explore_datasets.py on the datasets of the shared reference run."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_explore_datasets_example_runs(reference_run, tmp_path):
    proc = subprocess.run([sys.executable, str(REPO / "examples" / "explore_datasets.py"),
                           str(reference_run), str(tmp_path)], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "bifurcation datasets in" in proc.stdout and "regimes (values x directions)" in proc.stdout
    assert any(p.stat().st_size > 10_000 for p in tmp_path.glob("bifurcation_*.png"))
