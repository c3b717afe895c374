"""Bifurcation diagrams (paper Figs. 9, 11, 13): Poincaré samples of X̄_sp against the
swept parameter, both continuation directions, regime bands behind the points.

Input: the assembled sweep datasets ``datasets/bifurcation_{sweep}.nc`` with dims
``direction`` ("up", "down"), the swept parameter (named by attr ``parameter``, SI
values), ``period``, ``state``; variable ``poincare(direction, <parameter>, period,
state)`` (NaN where the integration diverged); optional ``regime`` (int codes with CF
``flag_values`` / ``flag_meanings``, along the parameter or (direction, parameter)); attrs
``parameter_long_name``, ``parameter_units``.  Optionally the continuation dataset of
the same sweep (``datasets/continuation_{sweep}.nc``, docs/continuation.md) is drawn on
top: each continued branch's section point X̄_sp against the parameter, solid where the
orbit is stable, dashed where it is unstable, and a marker at each located bifurcation.
Figures never recompute physics.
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

from ..io import sweep_dim
from ..sweepable import PARAMETERS
from .common import figure_style, panel_label, save_figure
from .labels import scalars_label

Y_LABEL = r"$\bar{X}_{sp}$ (–)"
UP_COLOR = "k"
# Okabe-Ito blue: distinct from black and dark on every (light) regime band, the pink
# chaos band included, also in grey-scale print.
DOWN_COLOR = "#0072B2"
# Marker diameters (pt): at 300 dpi the up points are 3.8 px, the down points beneath them
# 5.4 px, so a down point hidden by an up point still shows as a blue rim; larger ones
# merge the 200 samples per value of a chaotic band into a solid blot.
UP_MARKERSIZE = 0.9
DOWN_MARKERSIZE = 1.3
# Continued orbits: vermilion (Okabe-Ito), distinct from both sweeps and every band.
BRANCH_COLOR = "#D55E00"
BIFURCATION_MARKERSIZE = 3.5
LEGEND_MARKERSCALE = 3
# Bifurcation markers by kind (the continuation dataset's flag meanings).
BIFURCATION_STYLE = {
    "fold": ("v", "fold"),
    "period_doubling": ("s", "period doubling"),
    "neimark_sacker": ("D", "Neimark–Sacker"),
    "grazing": ("x", "grazing"),
}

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
    return scalars_label(sweep.get("set", {}), skip=ds.attrs.get("parameter"))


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
        codes = da.transpose(sweep_dim(ds)).values[order]
        groups = [regime_group(code_to_meaning.get(int(c), "undetermined")) for c in codes]
        for a, b, g in regime_runs(groups, x):
            ax.axvspan(a, b, ymin=y0, ymax=y1, color=REGIME_STYLE[g][1], lw=0, zorder=0)
            used.add(g)
    return used


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges [i, j] (inclusive) of equal consecutive flags; neighbouring runs share
    their boundary point so the drawn branch has no gap where stability changes."""
    cuts = np.flatnonzero(flags[1:] != flags[:-1]) + 1
    starts = np.concatenate([[0], cuts])
    ends = np.concatenate([cuts, [flags.size - 1]])
    return list(zip(starts.tolist(), ends.tolist()))


def plot_continuation_axes(ax, cont: xr.Dataset, factor: float) -> list:
    """Draw the continued branches and bifurcation points of ``cont`` on ``ax`` (parameter
    values times ``factor``, as the sweep's axis); returns the legend handles."""
    handles = {}
    x_all = cont[cont.attrs["parameter"]].values.astype(float) * factor
    y_all = cont["poincare"].sel(state="x_sp").values
    stable_all = cont["stable"].values.astype(bool)
    for branch in cont["branch"].values:
        sel = np.flatnonzero(cont["point_branch"].values == branch)
        x, y, stable = x_all[sel], y_all[sel], stable_all[sel]
        for i, j in _runs(stable):
            ls, label = ("-", "continued orbit, stable") if stable[i] else \
                ("--", "continued orbit, unstable")
            line, = ax.plot(x[i:j + 1], y[i:j + 1], ls=ls, lw=0.8, color=BRANCH_COLOR,
                            zorder=4, label=label)
            handles.setdefault(label, line)
    kinds = cont["bifurcation_kind"].attrs["flag_meanings"].split()
    values = list(cont["bifurcation_kind"].attrs["flag_values"])
    for code, kind in zip(values, kinds):
        at = cont["bifurcation_kind"].values == code
        if not at.any() or kind not in BIFURCATION_STYLE:
            continue
        marker, label = BIFURCATION_STYLE[kind]
        style = dict(ls="none", marker=marker, mfc="none", mec="k", mew=0.7, label=label)
        ax.plot(cont["bifurcation_parameter"].values[at] * factor,
                cont["bifurcation_poincare"].sel(state="x_sp").values[at],
                ms=BIFURCATION_MARKERSIZE, zorder=5, **style)
        # the figure legend enlarges markers LEGEND_MARKERSCALE times (for the sweep dots)
        handles.setdefault(label, Line2D([], [], ms=BIFURCATION_MARKERSIZE / LEGEND_MARKERSCALE,
                                         **style))
    return list(handles.values())


def plot_bifurcation_axes(ax, ds: xr.Dataset, continuation: xr.Dataset | None = None) -> list:
    """Draw one bifurcation panel on ``ax`` (with the continued branches of
    ``continuation`` on top, if given); returns the legend handles."""
    x_label, factor = parameter_axis(ds)
    dim = sweep_dim(ds)
    x_all = ds[dim].values.astype(float) * factor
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
    style = {"up": (UP_COLOR, UP_MARKERSIZE, 3, "up sweep"),
             "down": (DOWN_COLOR, DOWN_MARKERSIZE, 2, "down sweep")}
    point_handles = {}
    for d in sorted(dirs, key=lambda s: s != "down"):   # down first, up on top
        color, ms, z, label = style.get(d, ("tab:green", DOWN_MARKERSIZE, 2, f"{d} sweep"))
        y = (xsp.sel(direction=d) if "direction" in xsp.dims else xsp).transpose(dim, "period").values[order]
        xx = np.broadcast_to(x[:, None], y.shape)
        ok = np.isfinite(y)
        line, = ax.plot(xx[ok], y[ok], ls="none", marker="o", ms=ms, mew=0, color=color,
                        zorder=z, rasterized=True, label=label)
        point_handles[d] = line
    branch_handles = []
    if continuation is not None:
        ylim = ax.get_ylim()   # the sweep's attractors set the scale, not unstable orbits
        branch_handles = plot_continuation_axes(ax, continuation, factor)
        ax.set_ylim(ylim)
    ax.set_xlim(x[0] - 0.5 * _spacing(x), x[-1] + 0.5 * _spacing(x))
    ax.set_xlabel(x_label)
    ax.set_ylabel(Y_LABEL)
    return [point_handles[d] for d in dirs] + branch_handles + band_handles


def _spacing(x: np.ndarray) -> float:
    return float(np.median(np.diff(x))) if x.size > 1 else 1.0


def plot_bifurcation(datasets: list[xr.Dataset], panels: list[str], figures_cfg: Mapping | None,
                     paths: Iterable[str | Path],
                     continuations: Sequence[xr.Dataset | None] | None = None) -> None:
    """One bifurcation panel per dataset, stacked vertically, labelled ``panels``; each
    with its sweep's continuation dataset on top where ``continuations`` gives one.

    Up-sweep points black, down-sweep points blue beneath them, regime bands (if a
    ``regime`` variable exists) behind; one legend for the figure, below the panels,
    listing every entry any panel uses.  Writes every path (PDF, PNG at
    ``figures.dpi``) with fixed metadata.
    """
    if len(datasets) != len(panels):
        raise ValueError(f"plot_bifurcation: {len(datasets)} datasets but {len(panels)} panel labels")
    figures_cfg = figures_cfg or {}
    width = figures_cfg.get("column_width", 7.0)
    with figure_style(figures_cfg):
        fig, axes = plt.subplots(len(datasets), 1, figsize=(width, 0.3 * width * len(datasets) + 0.5),
                                 squeeze=False, layout="constrained")
        handles: dict[str, object] = {}
        conts = list(continuations) if continuations is not None else [None] * len(datasets)
        if len(conts) != len(datasets):
            raise ValueError(f"plot_bifurcation: {len(datasets)} datasets but {len(conts)} "
                             f"continuation datasets")
        for ax, ds, cont, letter in zip(axes[:, 0], datasets, conts, panels):
            for h in plot_bifurcation_axes(ax, ds, cont):
                handles.setdefault(h.get_label(), h)
            panel_label(ax, letter)
            title = str(ds.attrs.get("panel_title", fixed_parameters_label(ds)))
            if title:
                ax.set_title(title, loc="right")
        for ax in axes[:-1, 0]:   # one x label when the panels share the swept parameter
            if ax.get_xlabel() == axes[-1, 0].get_xlabel():
                ax.set_xlabel("")
        # sweeps first, then the bands in REGIME_STYLE order, the strip note last
        order = ([f"{d} sweep" for d in ("up", "down")]
                 + ["continued orbit, stable", "continued orbit, unstable"]
                 + [v[1] for v in BIFURCATION_STYLE.values()]
                 + [v[0] for v in REGIME_STYLE.values()])
        ranked = sorted(handles.values(), key=lambda h: order.index(h.get_label())
                        if h.get_label() in order else len(order))
        fig.legend(handles=ranked, loc="outside lower center",
                   ncol=min(len(handles), 6), markerscale=LEGEND_MARKERSCALE, handlelength=1.2,
                   columnspacing=1.2)
        save_figure(fig, paths, dpi=figures_cfg.get("dpi", 300))
