"""Fig. 3: the fractal (W–M) half backlash b_h(φ) for D = 1.1 … 1.9, eq. (6), docs/model.md#fractal-backlash.

Reads the stage dataset ``intermediate/fractal_backlash.nc`` (variable ``backlash``,
dims ``dimension`` × ``phase``); it never recomputes the series.
"""

from __future__ import annotations

import math
import string
from pathlib import Path
from typing import Iterable, Mapping

import matplotlib.pyplot as plt
import xarray as xr

from .common import figure_style, panel_label, save_figure


def plot_fig03(ds: xr.Dataset, figures_cfg: Mapping | None, paths: Iterable[str | Path]) -> None:
    """One panel per fractal dimension, b_h in µm against the mesh phase φ (mesh periods).

    Nine dimensions give the paper's 3 × 3 layout (a)–(i); other counts fill rows of three.
    """
    figures_cfg = figures_cfg or {}
    dims = ds["dimension"].values
    ncols = min(3, dims.size)
    nrows = math.ceil(dims.size / ncols)
    width = figures_cfg.get("column_width", 7.0)
    with figure_style(figures_cfg):
        fig, axes = plt.subplots(nrows, ncols, figsize=(width, 0.3 * width * nrows),
                                 sharex=True, sharey=True, squeeze=False)
        phase = ds["phase"].values
        for i, d in enumerate(dims):
            ax = axes.flat[i]
            ax.plot(phase, ds["backlash"].isel(dimension=i).values * 1e6, color="k", lw=0.5)
            ax.axhline(float(ds["mean_backlash"][i]) * 1e6, color="0.5", lw=0.5, ls="--")
            ax.set_xlim(phase[0], phase[0] + ds.attrs.get("repeat_periods", 1))
            panel_label(ax, string.ascii_lowercase[i])
            ax.text(0.98, 0.95, f"D = {d:.1f}", transform=ax.transAxes, ha="right", va="top")
            if i % ncols == 0:
                ax.set_ylabel("$b_h$ (µm)")
            if i >= dims.size - ncols:
                ax.set_xlabel("mesh phase φ (mesh periods)")
        for ax in list(axes.flat)[dims.size:]:
            ax.set_visible(False)
        fig.tight_layout()
        save_figure(fig, paths, dpi=figures_cfg.get("dpi", 300))
