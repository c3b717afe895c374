"""examples/own_gear.py runs on the test config and draws its figure (the other example,
on a finished run's datasets, is in tests/workflow/test_explore_datasets_example.py)."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_own_gear_example_runs(tmp_path):
    proc = subprocess.run([sys.executable, str(REPO / "examples" / "own_gear.py"),
                           str(REPO / "config" / "test.yaml"), str(tmp_path)], cwd=REPO,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "mean mesh stiffness" in proc.stdout and "orbit at Ω = 1: period" in proc.stdout
    assert (tmp_path / "own_gear_sweep.png").stat().st_size > 10_000
