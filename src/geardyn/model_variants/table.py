"""The model variants against the paper: ``tables/model_variants_vs_paper.csv`` (the
paper's numbers from :func:`geardyn.analysis.tables.paper_rows`, ours beside them with a
signed error), from every variant's study sweeps."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Sequence

from ..analysis.tables import paper_rows
from ..jobs import open_inputs, write_csv
from ..schema import declared_order

if TYPE_CHECKING:
    import xarray as xr

# (figure, regime, statement kind, bound) of the paper's statements the table compares
QUANTITIES = {
    "chaos_onset": ("fig09", "chaos", "interval", "low"),
    "chaos_exit": ("fig09", "chaos", "interval", "high"),
    "p2_onset": ("fig09", "P2", "onset", "low"),
    "p1_end": ("fig11", "P1", "interval", "high"),
}



def comparison(variant: str, datasets: Sequence[xr.Dataset]) -> list[dict]:
    """Rows of ``tables/model_variants_vs_paper.csv`` for one variant's study sweeps."""
    rows = []
    for ds in datasets:
        friction_coefficient = json.loads(ds.attrs["dimensionless_groups_json"])[
            "friction_coefficient"]
        for r in paper_rows(ds):
            for quantity, (fig, regime, kind, bound) in QUANTITIES.items():
                if r["figure"] != fig or r["regime"] != regime or r["kind"] != kind:
                    continue
                paper = r[f"paper_{bound}"]
                ours = r[f"ours_{bound}"]
                rows.append({
                    "variant": variant, "sweep": r["sweep"], "figure": fig,
                    "panel": r["panel"], "friction_coefficient": friction_coefficient,
                    "quantity": quantity,
                    "unit": r["unit"], "paper": paper, "ours": ours,
                    "error": (ours - paper) if ours != "" and paper != "" else "",
                    "ours_description": r["ours"]})
    return rows


def run_model_variants_table(config, inputs, outputs, *, log=None, **_):
    """Entry point of the ``model_variants_table`` stage: the table from every variant's
    study sweeps (variant-major order; its figure is its own rule:
    :func:`geardyn.plotting.model_variants.chaos_window_figure`)."""
    (datasets,) = open_inputs(inputs, "variant_sweeps")
    datasets = datasets if isinstance(datasets, list) else [datasets]
    variants = declared_order(config["model_variants"]["variants"], "model_variants.variants")
    n = len(config["model_variants"]["sweeps"])
    rows = [r for k, v in enumerate(variants) for r in comparison(v, datasets[k * n:(k + 1) * n])]
    if outputs.get("variants_table"):
        write_csv(rows, outputs["variants_table"])
    if log:
        log.info("%d rows for %d variants", len(rows), len(variants))
    return {"variants_table": rows}
