"""Sweep indicators and the regime tables on a synthetic sweep dataset laid out like the
bifurcation datasets' (direction, omega, period, state) Poincaré array."""

import csv

import numpy as np
import xarray as xr

from geardyn.analysis.regimes import CHAOTIC
from geardyn.analysis.tables import paper_rows, regimes_rows
from geardyn.jobs import write_csv
from geardyn.analysis.indicators import sweep_indicators
from geardyn.analysis.reference_systems import logistic_orbit
from geardyn.io import read_dataset, write_dataset

STATES = ("x_sp", "x_sp_velocity", "y_s", "y_s_velocity", "y_p", "y_p_velocity",
          "x_s", "x_s_velocity", "x_p", "x_p_velocity")


def synthetic_sweep():
    """Ω = 0.5 … 3.5 (31 values): P1 below 1.6, P2 to 1.8, chaos (logistic r = 4, a
    known chaotic sequence) to 2.8, P1 after; the down sweep stays P2 down to 1.0
    (a coexistence region 1.0–1.5, i.e. a jump)."""
    omega = np.round(np.linspace(0.5, 3.5, 31), 2)
    n_rec = 200
    pts = np.zeros((2, omega.size, n_rec, len(STATES)))
    xmax = np.zeros((2, omega.size))
    for d in range(2):
        for i, om in enumerate(omega):
            if om < 1.6 and not (d == 1 and om >= 1.0):
                seq = np.full(n_rec, 45.0)
            elif om < 1.8 or (d == 1 and om < 1.6):
                seq = 45.0 + np.tile([0.0, 3.0], n_rec // 2)
            elif om < 2.8:
                seq = 40.0 + 10.0 * logistic_orbit(4.0, 0.1 + 0.0137 * i, n_rec)
            else:
                seq = np.full(n_rec, 46.0)
            pts[d, i, :, 0] = seq
            pts[d, i, :, 2] = 0.5 * seq
            pts[d, i, :, 6] = 0.01 * np.arange(n_rec)   # X_s drift: not a coupled state
            xmax[d, i] = seq.max()
    ds = xr.Dataset(
        {"poincare": (("direction", "omega", "period", "state"), pts,
                      {"units": "1", "long_name": "Poincare points"}),
         "status": (("direction", "omega"), np.zeros((2, omega.size), np.int8),
                    {"units": "1", "long_name": "status"}),
         "x_sp_max": (("direction", "omega"), xmax, {"units": "1", "long_name": "max X_sp"})},
        coords={"direction": ("direction", ["up", "down"], {"units": "1", "long_name": "dir"}),
                "omega": ("omega", omega, {"units": "1", "long_name": "Omega"}),
                "period": ("period", np.arange(n_rec), {"units": "1", "long_name": "period"}),
                "state": ("state", list(STATES), {"units": "1", "long_name": "state"})},
        attrs={"sweep": "fig09a", "parameter": "omega", "figure": "fig09", "panel": "a"})
    return ds


def test_sweep_indicators_tables_and_cf(tmp_path):
    ds = synthetic_sweep()
    ind = sweep_indicators(ds)
    up = ind["regime"].sel(direction="up").values
    omega = ds["omega"].values
    # by construction (X_s drift ignored: only the coupled states are tested)
    assert np.all(up[omega < 1.6] == 1) and np.all(up[(omega >= 1.6) & (omega < 1.8)] == 2)
    assert np.all(up[(omega >= 1.8) & (omega < 2.8)] == CHAOTIC)   # no LLE: K01 decides
    assert np.all(ind["k01"].sel(direction="up").values[(omega >= 1.8) & (omega < 2.8)] > 0.8)
    full = ds.assign(ind.data_vars)
    path = write_dataset(full, tmp_path / "bifurcation_fig09a.nc", title="test")
    back = read_dataset(path)
    assert back["regime"].attrs["flag_meanings"].split()[CHAOTIC] == "chaotic"

    rows = regimes_rows(full)
    ups = [(r["regime"], r["low"], r["high"]) for r in rows if r["direction"] == "up"]
    assert ups == [("P1", 0.5, 1.5), ("P2", 1.6, 1.7), ("chaos", 1.8, 2.7), ("P1", 2.8, 3.5)]
    comp = paper_rows(full)
    chaos = [r for r in comp if r["paper_statement"] == "chaos in [1.81, 2.84]"][0]
    assert (chaos["ours_low"], chaos["ours_high"]) == (1.8, 2.7)
    jump = [r for r in comp if r["kind"] == "jump"][0]
    assert (jump["ours_low"], jump["ours_high"]) == (1.0, 1.5)      # the constructed jump

    out = write_csv(rows, tmp_path / "tables" / "regimes.csv")
    with open(out, newline="") as fh:
        table = list(csv.DictReader(fh))
    assert table[2]["regime"] == "chaos" and table[2]["low"] == "1.8"
    again = write_csv(rows, tmp_path / "tables" / "regimes2.csv")
    assert out.read_bytes() == again.read_bytes()


def test_disagreement_rows_list_every_disagreeing_value():
    from geardyn.analysis.tables import disagreement_rows

    ds = synthetic_sweep()
    # λ1 per value: contracting on the periodic values, expanding on the logistic chaos,
    # except two values made to contradict the other indicators: a "periodic" value with
    # λ1 > tol (P2 at Ω = 1.6) and a chaotic value with λ1 < −tol (Ω = 2.0)
    omega = ds["omega"].values
    lle = np.where((omega >= 1.8) & (omega < 2.8), np.log(2.0), -0.1)[None].repeat(2, 0)
    lle[0, omega == 1.6] = 0.2
    lle[0, omega == 2.0] = -0.2
    ds["lle"] = (("direction", "omega"), lle, {"units": "1", "long_name": "lle"})
    full = ds.assign(sweep_indicators(ds).data_vars)
    rows = disagreement_rows(full)
    bad = full["indicators_agree"].values == 0
    assert len(rows) == int(bad.sum()) >= 2
    got = {(r["direction"], round(r["value"], 2)): r["kind"] for r in rows}
    assert got[("up", 1.6)] == "periodic, lle or K not regular"
    assert got[("up", 2.0)] == "contracting lle, no period <= max_period"
    assert all(r["record_periods"] == "" for r in rows)   # no extension in this dataset
