"""scripts/compare_datasets.py: identical trees pass, a one-ulp change or a CSV byte fails."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from geardyn.io import write_dataset

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "compare_datasets.py"


def _tree(root: Path, value: float, csv: str = "a,b\n1,2\n") -> Path:
    (root / "datasets").mkdir(parents=True)
    ds = xr.Dataset({"x": ("i", np.array([1.0, value]), {"units": "m", "long_name": "x"})},
                    coords={"i": ("i", np.arange(2), {"units": "1", "long_name": "index"})})
    write_dataset(ds, root / "datasets" / "d.nc", title="t", config={"k": 1})
    (root / "t.csv").write_text(csv, encoding="utf-8")
    return root


def _compare(a, b):
    return subprocess.run([sys.executable, str(SCRIPT), str(a), str(b)], capture_output=True,
                          text=True, timeout=120)


def test_identical_trees_have_the_same_data(tmp_path):
    res = _compare(_tree(tmp_path / "a", 2.0), _tree(tmp_path / "b", 2.0))
    assert res.returncode == 0, res.stdout
    assert "SAME DATA: 2 of 2 files" in res.stdout


def test_one_ulp_and_one_csv_byte_are_found(tmp_path):
    res = _compare(_tree(tmp_path / "a", 2.0),
                   _tree(tmp_path / "b", float(np.nextafter(2.0, 3.0)), csv="a,b\n1,3\n"))
    assert res.returncode == 1
    assert "DATA DIFFERS  datasets/d.nc" in res.stdout and "x: values differ" in res.stdout
    assert "DATA DIFFERS  t.csv" in res.stdout
