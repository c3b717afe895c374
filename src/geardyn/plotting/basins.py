"""Basin of attraction figure (docs/basins.md): the label image of a basin study with a
fixed colour per attractor id (diverged black, undetermined grey), the attractors'
representative Poincaré points, and a legend with the basin fractions.  Reads the basins
dataset only."""

from __future__ import annotations

from typing import Iterable, Mapping

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from .common import figure_style, save_figure

# colour of attractor id j: PALETTE[j % len(PALETTE)] (fixed, independent of the picture)
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#bcbd22", "#17becf", "#aec7e8", "#ffbb78", "#98df8a")
KIND_COLOURS = {"diverged": "#000000", "undetermined": "#9e9e9e"}
STATE_SYMBOLS = {"x_sp": r"$\bar X_{sp}$", "x_sp_velocity": r"$\bar X_{sp}'$",
                 "y_s": r"$\bar Y_s$", "y_s_velocity": r"$\bar Y_s'$",
                 "y_p": r"$\bar Y_p$", "y_p_velocity": r"$\bar Y_p'$"}


def attractor_colours(ds: xr.Dataset) -> list[str]:
    """Colour of each attractor of the dataset (by id; kinds diverged/undetermined fixed)."""
    kinds = ds["attractor_kind"].attrs["flag_meanings"].split()
    out = []
    for j, code in enumerate(ds["attractor_kind"].values):
        out.append(KIND_COLOURS.get(kinds[int(code)], PALETTE[j % len(PALETTE)]))
    return out


def _edges(x: np.ndarray) -> np.ndarray:
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]])


def plot_basins(ds: xr.Dataset, figures: Mapping | None, paths: Iterable[str]) -> None:
    """The basin image over the plane's two coordinates (edges at grid midpoints), the
    representative Poincaré points (×) of the attractors and the fractions in the legend."""
    figures = figures or {}
    cx, cy = ds.attrs["x_coordinate"], ds.attrs["y_coordinate"]
    colours = attractor_colours(ds)
    names = ds["basin"].attrs["flag_meanings"].split()
    k = ds.sizes["attractor"]
    width = figures.get("column_width", 7.0)
    with figure_style(figures):
        fig, ax = plt.subplots(figsize=(0.7 * width, 0.6 * width), constrained_layout=True)
        ax.pcolormesh(_edges(ds[cx].values), _edges(ds[cy].values), ds["basin"].values,
                      cmap=ListedColormap(colours), norm=BoundaryNorm(np.arange(k + 1) - 0.5, k),
                      rasterized=True)
        states = [str(s) for s in ds["state"].values]
        pts = ds["attractor_point"].values
        ax.plot(pts[:, states.index(cx)], pts[:, states.index(cy)], "wx", ms=6, mew=1.5)
        err = "sample_fraction" if "sample_fraction" in ds else "grid_fraction"
        handles = [Patch(color=colours[j], label=f"{names[j]}: "
                         f"{ds[err].values[j]:.3f} ± {ds[err + '_error'].values[j]:.3f}")
                   for j in range(k)]
        ax.legend(handles=handles, fontsize="small", loc="upper left",
                  bbox_to_anchor=(1.02, 1.0), title="sample" if err.startswith("sample")
                  else "grid", title_fontsize="small")
        ax.set_xlabel(STATE_SYMBOLS[cx])
        ax.set_ylabel(STATE_SYMBOLS[cy])
        ax.set_title(f"{ds.attrs['basin']}: $S_b$ = {float(ds['basin_entropy']):.3f}, "
                     f"$S_{{bb}}$ = {float(ds['boundary_basin_entropy']):.3f}", loc="right",
                     fontsize="small")
        save_figure(fig, paths)
