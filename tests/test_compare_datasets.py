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


def _sweep_tree(root: Path, published: bool, last: float = 3.0) -> Path:
    """One sweep dataset in the chunk layout (integer ``value`` index) or the published
    one (the swept parameter as the dimension), with the same values."""
    from geardyn.dynamics.sweep import by_parameter

    (root / "datasets").mkdir(parents=True)
    ds = xr.Dataset(
        {"x": (("direction", "value"), np.array([[1.0, 2.0], [1.5, last]]),
               {"units": "1", "long_name": "x"}),
         "parameter_value": ("value", np.array([0.5, 1.0]), {"units": "1", "long_name": "Ω"})},
        coords={"value": ("value", np.arange(2), {"units": "1", "long_name": "index"}),
                "direction": ("direction", ["up", "down"], {"long_name": "direction"})},
        attrs={"parameter": "omega"})
    write_dataset(by_parameter(ds) if published else ds, root / "datasets" / "s.nc",
                  title="t", config={"k": 1})
    return root


def test_decoded_compares_values_across_layouts(tmp_path):
    # same values in two layouts: raw comparison differs, --decoded finds the same data
    a, b = _sweep_tree(tmp_path / "a", False), _sweep_tree(tmp_path / "b", True)
    assert _compare(a, b).returncode == 1
    res = subprocess.run([sys.executable, str(SCRIPT), "--decoded", str(a), str(b)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "SAME DATA: 1 of 1 files" in res.stdout
    c = _sweep_tree(tmp_path / "c", True, last=float(np.nextafter(3.0, 4.0)))
    res = subprocess.run([sys.executable, str(SCRIPT), "--decoded", str(a), str(c)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 1 and "x: values differ" in res.stdout


def _regime_tree(root: Path, regime, agree) -> Path:
    """A result tree with one bifurcation dataset: regime flags (1 = period_1, 2 = period_2,
    3 = chaotic) and indicators_agree per value."""
    (root / "datasets").mkdir(parents=True)
    flags = {"units": "1", "long_name": "regime", "flag_values": np.array([1, 2, 3], np.int8),
             "flag_meanings": "period_1 period_2 chaotic"}
    ds = xr.Dataset({"regime": ("value", np.array(regime, np.int8), flags),
                     "indicators_agree": ("value", np.array(agree, np.int8),
                                          {"units": "1", "long_name": "indicators agree"})},
                    coords={"value": ("value", np.arange(len(regime)),
                                      {"units": "1", "long_name": "value index"})})
    write_dataset(ds, root / "datasets" / "bifurcation_s.nc", title="t", config={"k": 1})
    return root


def test_regimes_counts_changed_labels_by_kind(tmp_path):
    a = _regime_tree(tmp_path / "a", [1, 2, 3, 3], [1, 1, 1, 0])
    b = _regime_tree(tmp_path / "b", [1, 3, 3, 2], [1, 1, 1, 1])
    res = subprocess.run([sys.executable, str(SCRIPT), "--regimes", str(a), str(b)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 1, res.stdout + res.stderr
    # values 1 and 3 change (period 2 <-> chaos); only value 1 agrees in both runs
    assert "REGIMES  s: 2 of 4 values change label (1 where both runs' indicators agree)" \
        in res.stdout
    assert "chaotic <-> periodic 2" in res.stdout
    same = subprocess.run([sys.executable, str(SCRIPT), "--regimes", str(a), str(a)],
                          capture_output=True, text=True, timeout=120)
    assert same.returncode == 0 and "SAME LABELS: 0 of 4 values" in same.stdout
