"""Bifurcation diagrams (paper Figs. 9, 11, 13): Poincaré samples of X̄_sp against the
swept parameter, both continuation directions, regime bands behind the points.

Input: the assembled sweep datasets ``datasets/bifurcation_{sweep}.nc`` with dims
``direction`` ("up", "down"), ``value``, ``period``, ``state``; coordinate
``parameter_value(value)``; variable ``poincare(direction, value, period, state)`` (NaN
where the integration diverged); optional ``regime`` (int codes with CF ``flag_values`` /
``flag_meanings``, along ``value`` or ``(direction, value)``); attrs ``parameter``,
``parameter_long_name``, ``parameter_units``.  Figures never recompute physics.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..sweepable import PARAMETERS
from .common import figure_style, panel_label, save_figure

Y_LABEL = r"$\bar{X}_{sp}$ (–)"
UP_COLOR = "k"
DOWN_COLOR = "tab:orange"

# Regime groups drawn as bands: (label, colour).  Period-n for n >= 4 share one colour.
REGIME_STYLE = {
    "period_1": ("1P", "#ffffff"),
    "period_2": ("2P", "#d6e6f5"),
    "period_3": ("3P", "#d3eedc"),
    "multi_periodic": ("nP (n ≥ 4)", "#fbe3bd"),
    "quasi_periodic": ("quasi-periodic", "#e6d9ef"),
    "chaotic": ("chaos", "#f7cfcd"),
    "undetermined": ("undetermined", "#e9e9e9"),
    "diverged": ("diverged", "#b5b5b5"),
}


def parameter_axis(ds: xr.Dataset) -> tuple[str, float]:
    """x-axis label and display factor of a sweep dataset (SI value × factor is drawn)."""
    name = ds.attrs.get("parameter")
    if name in PARAMETERS:   # values are only rescaled for display (b_h in µm, as the paper)
        p = PARAMETERS[name]
        return axis_label(p.label, p.display_unit), p.display_scale
    return axis_label(ds.attrs.get("parameter_long_name", name or "parameter"),
                      ds.attrs.get("parameter_units", "1")), 1.0


def fixed_parameters_label(ds: xr.Dataset) -> str:
    """'μ0 = 0.05, ζ = 0.07': the sweep's fixed ``set`` values (attrs ``sweep`` and
    ``config_json`` written by the dynamics), '' when the dataset does not carry them."""
    try:
        sweep = json.loads(ds.attrs["config_json"])["sweeps"][ds.attrs["sweep"]]
    except (KeyError, TypeError, ValueError):
        return ""
    parts = []
    for key, value in sweep.get("set", {}).items():
        if key == ds.attrs.get("parameter"):
            continue
        if key in PARAMETERS:
            parts.append(f"{PARAMETERS[key].symbol} = {PARAMETERS[key].display(value)}")
        else:
            parts.append(f"{key} = {value:g}")
    return ", ".join(parts)


def axis_label(long_name: str, units: str) -> str:
    """'long name (units)' with the dimensionless unit '1' written as '–'."""
    units = "–" if units in ("1", "", None) else units
    return f"{long_name} ({units})"


def regime_group(meaning: str) -> str:
    """Band group of a CF flag meaning: period_1/2/3, multi_periodic, or the meaning."""
    m = re.fullmatch(r"period_(\d+)", meaning)
    if m:
        n = int(m.group(1))
        return meaning if n <= 3 else "multi_periodic"
    return meaning if meaning in REGIME_STYLE else "undetermined"


def regime_meanings(regime: xr.DataArray) -> dict[int, str]:
    """Map code → flag meaning from the CF ``flag_values`` / ``flag_meanings`` attributes."""
    values = np.atleast_1d(regime.attrs["flag_values"]).astype(int)
    meanings = str(regime.attrs["flag_meanings"]).split()
    if len(values) != len(meanings):
        raise ValueError(f"variable 'regime': {len(values)} flag_values but "
                         f"{len(meanings)} flag_meanings")
    return dict(zip(values.tolist(), meanings))


def regime_runs(groups: Sequence[str], x: np.ndarray) -> list[tuple[float, float, str]]:
    """Contiguous runs of equal group along sorted ``x`` as (x_start, x_end, group).

    Each value owns the interval between the midpoints to its neighbours (the ends extend
    by half the neighbouring spacing), so the bands tile [x_0 − Δ/2, x_last + Δ/2].
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return []
    if x.size == 1:
        edges = np.array([x[0] - 0.5, x[0] + 0.5])
    else:
        mid = 0.5 * (x[1:] + x[:-1])
        edges = np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])
    runs, start = [], 0
    for i in range(1, x.size + 1):
        if i == x.size or groups[i] != groups[start]:
            runs.append((float(edges[start]), float(edges[i]), groups[start]))
            start = i
    return runs


def _draw_regimes(ax, ds: xr.Dataset, x: np.ndarray, order: np.ndarray) -> set[str]:
    reg = ds["regime"]
    code_to_meaning = regime_meanings(reg)
    strips = []
    if "direction" in reg.dims:
        dirs = [str(d) for d in reg["direction"].values]
        # first direction (up) as full-height bands, the other as a strip along the top
        strips.append((reg.sel(direction=dirs[0]), 0.0, 1.0))
        for k, d in enumerate(dirs[1:]):
            strips.append((reg.sel(direction=d), 0.93 - 0.07 * k, 1.0 - 0.07 * k))
    else:
        strips.append((reg, 0.0, 1.0))
    used: set[str] = set()
    if len(strips) > 1:
        used.add("_strips")
    for da, y0, y1 in strips:
        codes = da.transpose("value").values[order]
        groups = [regime_group(code_to_meaning.get(int(c), "undetermined")) for c in codes]
        for a, b, g in regime_runs(groups, x):
            ax.axvspan(a, b, ymin=y0, ymax=y1, color=REGIME_STYLE[g][1], lw=0, zorder=0)
            used.add(g)
    return used


def plot_bifurcation_axes(ax, ds: xr.Dataset, *, markersize: float = 0.6) -> list:
    """Draw one bifurcation panel on ``ax``; returns the legend handles."""
    x_label, factor = parameter_axis(ds)
    x_all = ds["parameter_value"].values.astype(float) * factor
    order = np.argsort(x_all, kind="stable")
    x = x_all[order]
    band_handles = []
    if "regime" in ds:
        used = _draw_regimes(ax, ds, x, order)
        band_handles = [Patch(facecolor=REGIME_STYLE[g][1], edgecolor="0.6", lw=0.3,
                          label=REGIME_STYLE[g][0]) for g in REGIME_STYLE if g in used]
        if "_strips" in used:  # the down sweep's regimes are the strip along the top
            band_handles.append(Line2D([], [], ls="none", label="top strip: down sweep"))
    xsp = ds["poincare"].sel(state="x_sp")
    dirs = [str(d) for d in ds["direction"].values] if "direction" in ds.dims else ["up"]
    style = {"up": (UP_COLOR, markersize, 3, "up sweep"),
             "down": (DOWN_COLOR, 1.6 * markersize, 2, "down sweep")}
    point_handles = {}
    for d in sorted(dirs, key=lambda s: s != "down"):   # down first, up on top
        color, ms, z, label = style.get(d, ("tab:blue", markersize, 2, f"{d} sweep"))
        y = (xsp.sel(direction=d) if "direction" in xsp.dims else xsp).transpose("value", "period").values[order]
        xx = np.broadcast_to(x[:, None], y.shape)
        ok = np.isfinite(y)
        line, = ax.plot(xx[ok], y[ok], ls="none", marker=".", ms=ms, mew=0, color=color,
                        zorder=z, rasterized=True, label=label)
        point_handles[d] = line
    ax.set_xlim(x[0] - 0.5 * _spacing(x), x[-1] + 0.5 * _spacing(x))
    ax.set_xlabel(x_label)
    ax.set_ylabel(Y_LABEL)
    return [point_handles[d] for d in dirs] + band_handles


def _spacing(x: np.ndarray) -> float:
    return float(np.median(np.diff(x))) if x.size > 1 else 1.0


def plot_bifurcation(datasets: list[xr.Dataset], panels: list[str], figures_cfg: Mapping | None,
                     paths: Iterable[str | Path]) -> None:
    """One bifurcation panel per dataset, stacked vertically, labelled ``panels``.

    Up-sweep points dark and small, down-sweep points orange beneath them, regime bands
    (if a ``regime`` variable exists) behind; legend per panel.  Writes every path (PDF,
    PNG at ``figures.dpi``) with fixed metadata.
    """
    if len(datasets) != len(panels):
        raise ValueError(f"plot_bifurcation: {len(datasets)} datasets but {len(panels)} panel labels")
    figures_cfg = figures_cfg or {}
    width = figures_cfg.get("column_width", 7.0)
    with figure_style(figures_cfg):
        fig, axes = plt.subplots(len(datasets), 1, figsize=(width, 0.36 * width * len(datasets)),
                                 squeeze=False)
        for ax, ds, letter in zip(axes[:, 0], datasets, panels):
            handles = plot_bifurcation_axes(ax, ds)
            panel_label(ax, letter)
            title = str(ds.attrs.get("panel_title", fixed_parameters_label(ds)))
            if title:
                ax.set_title(title, loc="right")
            ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.005, 1.0),
                      markerscale=6, handlelength=1.2, borderaxespad=0.0)
        fig.tight_layout()
        save_figure(fig, paths, dpi=figures_cfg.get("dpi", 300))
