"""tables/bifurcation_points.csv rows: the continuation's points beside the brute-force
sweep's boundaries (config/test.yaml, Fig. 9b, Ω ∈ [0.55, 0.7])."""

import pytest

from geardyn.cli import main
from geardyn.continuation.tables import COLUMNS, bifurcation_points_rows
from geardyn.io import read_dataset

CONFIG = "config/test.yaml"
RANGE = ["--set", "sweeps.fig09b.start=0.55", "--set", "sweeps.fig09b.stop=0.7",
         "--set", "sweeps.fig09b.points=31", "--set", "sweeps.fig09b.chunks=1",
         "--set", "solver.transient_periods=600"]


@pytest.fixture(scope="module")
def datasets(tmp_path_factory):
    d = tmp_path_factory.mktemp("bifurcation_points")
    assert main(["continue", "--config", CONFIG, "--sweep", "fig09b", *RANGE,
                 "--out", str(d / "c.nc")]) == 0
    assert main(["sweep", "--config", CONFIG, "--sweep", "fig09b", *RANGE,
                 "--out", str(d / "s.nc")]) == 0
    return read_dataset(d / "c.nc"), read_dataset(d / "s.nc")


def test_contact_loss_grazing_inside_the_sweeps_cell(datasets):
    cont, sweep = datasets
    rows = bifurcation_points_rows(cont, sweep)
    assert rows and all(set(r) <= set(COLUMNS) for r in rows)
    graze = [r for r in rows if r["boundary"] == "drive_contact_min"]
    assert {r["direction"] for r in graze} == {"up", "down"}
    for r in graze:
        # the orbit touches δ = b_h at Ω ≈ 0.6166 (test_gear.py); the brute-force sweep
        # (spacing 0.005) starts to separate in the same cell, in both directions
        assert r["sweep_change"] == "separation_fraction 0->+"
        assert r["inside"] == 1 and r["cell_low"] <= r["value"] <= r["cell_high"]
        assert r["cell_high"] - r["cell_low"] == pytest.approx(0.005, rel=1e-9)
        assert r["stable_before"] == 1 and r["period"] == 1
