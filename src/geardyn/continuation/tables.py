"""``tables/bifurcation_points.csv``: every located bifurcation and grazing point of a
sweep's continuation beside the brute-force sweep's boundary nearest to it.

A brute-force boundary is the grid cell [value_i, value_i+1] of one direction where the
sweep's regime changes (for folds, flips, Neimark–Sacker points) or where the time
fraction in separation (``drive_contact``) or back-side contact (``back_contact``) turns
from zero to positive or back (for grazing of those boundaries); support grazings have no
brute-force counterpart (no column in the sweep datasets) and get empty cells.
"""

from __future__ import annotations

import numpy as np

from ..analysis.regimes import label
from ..jobs import open_inputs, write_csv
from ..sweepable import PARAMETERS

COLUMNS = ("sweep", "parameter", "unit", "kind", "boundary", "branch", "period", "value",
           "stable_before", "direction", "cell_low", "cell_high", "sweep_change", "inside",
           "distance")
_FRACTIONS = {"drive_contact": "separation_fraction", "back_contact": "back_contact_fraction"}


def _changes(sweep, direction: str, kind: str, boundary: str):
    """(low, high, description) of every brute-force boundary of the matching kind."""
    values = sweep[sweep.attrs["parameter"]].values   # the swept parameter's dimension
    if kind != "grazing":
        codes = sweep["regime"].sel(direction=direction).values
        labels = [label(c) for c in codes]
        return [(values[i], values[i + 1], f"{labels[i]}->{labels[i + 1]}")
                for i in np.flatnonzero(codes[1:] != codes[:-1])]
    var = _FRACTIONS.get(boundary.rsplit("_", 1)[0])
    if var is None:
        return []
    touching = sweep[var].sel(direction=direction).values > 0.0
    return [(values[i], values[i + 1], f"{var} {'0->+' if touching[i + 1] else '+->0'}")
            for i in np.flatnonzero(touching[1:] != touching[:-1])]


def bifurcation_points_rows(cont, sweep) -> list[dict]:
    """Rows of ``bifurcation_points.csv`` for one continuation dataset and the assembled
    bifurcation dataset of the same sweep (published layout: the swept parameter is the
    coordinate named after it; values in the paper's units)."""
    param = cont.attrs["parameter"]
    unit, scale = PARAMETERS[param].ascii_unit, PARAMETERS[param].display_scale
    kinds = cont["bifurcation_kind"].attrs["flag_meanings"].split()
    bounds = cont["bifurcation_boundary"].attrs["flag_meanings"].split()
    periods = cont["branch_period"].values
    stable = cont["stable"].values
    first = {b: int(np.flatnonzero(cont["point_branch"].values == b)[0]) for b in
             cont["branch"].values}
    rows = []
    for i in range(cont.sizes["bifurcation"]):
        kind = kinds[int(cont["bifurcation_kind"][i])]
        boundary = bounds[int(cont["bifurcation_boundary"][i])]
        branch = int(cont["bifurcation_branch"][i])
        value = float(cont["bifurcation_parameter"][i])
        # bifurcation_index i of the dataset is between points index-1 and index of its
        # branch; the stability just before it on the branch
        before = int(stable[first[branch] + int(cont["bifurcation_index"][i]) - 1])
        base = {"sweep": cont.attrs["sweep"], "parameter": param, "unit": unit, "kind": kind,
                "boundary": "" if boundary == "none" else boundary, "branch": branch,
                "period": int(periods[branch]), "value": value * scale,
                "stable_before": before}
        for d in [str(x) for x in sweep["direction"].values]:
            cells = _changes(sweep, d, kind, boundary)
            row = {**base, "direction": d}
            if cells:
                lo, hi, what = min(cells, key=lambda c: _distance(value, c[0], c[1]))
                dist = _distance(value, lo, hi)
                row.update({"cell_low": lo * scale, "cell_high": hi * scale,
                            "sweep_change": what, "inside": int(dist == 0.0),
                            "distance": dist * scale})
            rows.append(row)
    return rows


def _distance(value: float, lo: float, hi: float) -> float:
    a, b = min(lo, hi), max(lo, hi)
    return 0.0 if a <= value <= b else min(abs(value - a), abs(value - b))


def run_bifurcation_points(config, inputs, outputs, *, log=None, **_):
    """Entry point of the ``bifurcation_points`` stage: ``tables/bifurcation_points.csv``
    of every sweep."""
    conts, sweeps = open_inputs(inputs, "continuation", "bifurcation")
    rows = [r for c, s in zip(conts, sweeps) for r in bifurcation_points_rows(c, s)]
    write_csv(rows, outputs["table"], columns=COLUMNS)
    if log:
        log.info("%d rows, %d inside their brute-force cell", len(rows),
                 sum(r.get("inside", 0) for r in rows))
    return {"table": rows}
