"""The regime tables of a run: ``tables/regimes.csv`` (our intervals per sweep and
direction), ``tables/regimes_vs_paper.csv`` (the paper's statements beside ours) and
``tables/indicator_disagreements.csv`` (every value whose indicators disagree).

Both read assembled sweep datasets (attributes ``sweep``, ``parameter``, ``figure``,
``panel``; coordinate ``parameter_value`` in SI; variable ``regime`` from
:func:`geardyn.analysis.indicators.sweep_indicators`), so a rule script only loads the
datasets and calls :func:`write_csv` on these rows.
"""

from __future__ import annotations

import csv
import os
import tempfile
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from ..sweepable import PARAMETERS
from .paper_regimes import coexistence_intervals, comparison_rows
from .regimes import intervals_rows


def _unit(parameter: str) -> tuple[str, float]:
    return PARAMETERS[parameter].ascii_unit, PARAMETERS[parameter].display_scale


def regimes_rows(ds) -> list[dict]:
    """Rows of ``regimes.csv`` for one sweep dataset, every direction (values in the
    paper's units: Ω and μ0 dimensionless, b_h in µm)."""
    param = ds.attrs["parameter"]
    unit, scale = _unit(param)
    values = ds["parameter_value"].values
    rows = []
    for d in [str(x) for x in ds["direction"].values]:
        codes = ds["regime"].sel(direction=d).values
        rows += intervals_rows(ds.attrs["sweep"], param, d, values, codes, unit=unit,
                               scale=scale, figure=ds.attrs.get("figure", ""),
                               panel=ds.attrs.get("panel", ""))
    return rows


DISAGREEMENT_COLUMNS = ("sweep", "direction", "index", "parameter", "value", "unit",
                        "regime", "period_n", "lle", "k01", "k01_plain", "bands",
                        "record_periods", "kind")


def disagreement_rows(ds, lle_tol: float | None = None) -> list[dict]:
    """Rows of ``indicator_disagreements.csv``: every non-diverged (direction, value) of
    one sweep dataset with ``indicators_agree`` = 0, with its indicators (value in the
    paper's units).  ``lle_tol`` (per mesh period) only sorts the rows into classes;
    default the tolerance recorded in the dataset's config, else 0.01."""
    from .regimes import DEFAULT_LLE_TOL, DISAGREEMENT_KINDS, DIVERGED, disagreement_kind, label

    if lle_tol is None:
        import json

        cfg = json.loads(ds.attrs.get("config_json", "{}"))
        lle_tol = float(cfg.get("analysis", {}).get("lle_tol", DEFAULT_LLE_TOL))
    param = ds.attrs["parameter"]
    unit, scale = _unit(param)
    values = ds["parameter_value"].values
    has_periods = "record_periods" in ds
    rows = []
    for d in [str(x) for x in ds["direction"].values]:
        sel = ds.sel(direction=d)
        agree = sel["indicators_agree"].values.astype(bool)
        regime = sel["regime"].values
        for i in np.flatnonzero(~agree & (regime != DIVERGED)):
            pn, lle = int(sel["period_n"].values[i]), float(sel["lle"].values[i])
            rows.append({
                "sweep": ds.attrs["sweep"], "direction": d, "index": int(ds["value"].values[i]),
                "parameter": param, "value": float(values[i]) * scale, "unit": unit,
                "regime": label(int(regime[i])), "period_n": pn, "lle": lle,
                "k01": float(sel["k01"].values[i]), "k01_plain": float(sel["k01_plain"].values[i]),
                "bands": int(sel["bands"].values[i]),
                "record_periods": int(sel["record_periods"].values[i]) if has_periods else "",
                "kind": DISAGREEMENT_KINDS[disagreement_kind(pn, lle, lle_tol)]})
    return rows


def jump_intervals(ds, response: str = "x_sp_max", rel_tol: float = 2.0e-2):
    """Coexistence (jump) intervals (SI) between the up and down sweeps, from a per-value
    response variable (default the maximum of X_sp); None without both directions."""
    dirs = [str(x) for x in ds["direction"].values]
    if not {"up", "down"} <= set(dirs) or response not in ds:
        return None
    return coexistence_intervals(ds["parameter_value"].values,
                                 ds[response].sel(direction="up").values,
                                 ds[response].sel(direction="down").values, rel_tol=rel_tol)


def paper_rows(ds, direction: str = "up") -> list[dict]:
    """Rows of ``regimes_vs_paper.csv`` for one sweep dataset (empty if the paper reports
    nothing for its figure/panel, or the direction is absent)."""
    if direction not in [str(x) for x in ds["direction"].values]:
        return []
    return comparison_rows(ds.attrs.get("figure", ""), ds.attrs.get("panel", ""),
                           ds["parameter_value"].values,
                           ds["regime"].sel(direction=direction).values,
                           direction=direction, sweep=ds.attrs["sweep"],
                           jumps=jump_intervals(ds))


def write_csv(rows: Sequence[dict], path: str | Path,
              columns: Iterable[str] | None = None) -> Path:
    """Write dict rows as CSV atomically (columns: given, else the union in first-seen
    order); floats with 6 significant digits so reruns give identical bytes."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if columns is None:
        columns = list(dict.fromkeys(k for r in rows for k in r))
    columns = list(columns)

    def fmt(v):
        if isinstance(v, (float, np.floating)):
            return "" if not np.isfinite(v) else f"{float(v):.6g}"
        if isinstance(v, (bool, np.bool_)):
            return str(int(v))
        return v

    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, "w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
            w.writeheader()
            for r in rows:
                w.writerow({k: fmt(r.get(k, "")) for k in columns})
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
