"""The regime tables of a run: ``tables/regimes.csv`` (our intervals per sweep and
direction), ``tables/regimes_vs_paper.csv`` (the paper's statements beside ours) and
``tables/indicator_disagreements.csv`` (every value whose indicators disagree).

Both read assembled sweep datasets (attributes ``sweep``, ``parameter``, ``figure``,
``panel``; the swept parameter as dimension coordinate, in SI; variable ``regime`` from
:func:`geardyn.analysis.indicators.sweep_indicators`), so a rule script only loads the
datasets and calls :func:`geardyn.jobs.write_csv` on these rows.
"""

from __future__ import annotations

import numpy as np

from ..jobs import open_inputs, write_csv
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
    values = ds[ds.attrs["parameter"]].values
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
    values = ds[ds.attrs["parameter"]].values
    has_periods = "record_periods" in ds
    rows = []
    for d in [str(x) for x in ds["direction"].values]:
        sel = ds.sel(direction=d)
        agree = sel["indicators_agree"].values.astype(bool)
        regime = sel["regime"].values
        for i in np.flatnonzero(~agree & (regime != DIVERGED)):
            pn, lle = int(sel["period_n"].values[i]), float(sel["lle"].values[i])
            rows.append({
                "sweep": ds.attrs["sweep"], "direction": d, "index": int(i),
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
    return coexistence_intervals(ds[ds.attrs["parameter"]].values,
                                 ds[response].sel(direction="up").values,
                                 ds[response].sel(direction="down").values, rel_tol=rel_tol)


def paper_rows(ds, direction: str = "up") -> list[dict]:
    """Rows of ``regimes_vs_paper.csv`` for one sweep dataset (empty if the paper reports
    nothing for its figure/panel, or the direction is absent)."""
    if direction not in [str(x) for x in ds["direction"].values]:
        return []
    return comparison_rows(ds.attrs.get("figure", ""), ds.attrs.get("panel", ""),
                           ds[ds.attrs["parameter"]].values,
                           ds["regime"].sel(direction=direction).values,
                           direction=direction, sweep=ds.attrs["sweep"],
                           jumps=jump_intervals(ds))


def run_regimes(config, inputs, outputs, *, log=None, **_):
    """Entry point of the regimes stage: the regime tables of every assembled sweep."""
    (sweeps,) = open_inputs(inputs, "bifurcation")
    write_csv([r for ds in sweeps for r in regimes_rows(ds)], outputs["regimes"])
    rows = [r for ds in sweeps for r in paper_rows(ds, "up")]
    write_csv(rows, outputs["paper"])
    bad = [r for ds in sweeps for r in disagreement_rows(ds)]
    write_csv(bad, outputs["disagreements"], columns=DISAGREEMENT_COLUMNS)
    if log:
        log.info("%d sweeps, %d comparison rows, %d values whose indicators disagree",
                 len(sweeps), len(rows), len(bad))
