"""Two-parameter regime maps (docs/maps.md): the regime of each direction, λ1 and where
the up and down runs disagree, over (inner, outer); the paper's one-parameter sweeps in
the map's plane drawn as lines.  Reads the map dataset only."""

from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.colors import BoundaryNorm, ListedColormap, TwoSlopeNorm
from matplotlib.patches import Patch

from ..sweepable import PARAMETERS
from .bifurcation import REGIME_STYLE, axis_label, regime_group, regime_meanings
from .common import figure_style, panel_label, save_figure

# hysteresis codes (flag_meanings of the map's `hysteresis`): colour and legend label
HYSTERESIS_STYLE = (("#ffffff", "up = down"), ("#f4b183", "same period, other attractor"),
                    ("#b2182b", "other regime"))
SWEEP_LINE_COLOR = "k"
LLE_LIMIT = 0.2   # per mesh period: the colour scale saturates beyond ±0.2 (chaos ~0.05–0.3)


def _axis(ds: xr.Dataset, kind: str):
    name = ds.attrs[f"{kind}_parameter"]
    p = PARAMETERS[name]
    return ds[name].values * p.display_scale, axis_label(p.label, p.display_unit), p


def _edges(x: np.ndarray) -> np.ndarray:
    """Cell edges around centres x (midpoints; the ends by half a spacing)."""
    if x.size == 1:
        return np.array([x[0] - 0.5, x[0] + 0.5])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]])


def _regime_image(regime: xr.DataArray):
    """(group index image, groups): the regime codes mapped to the band groups."""
    groups = list(REGIME_STYLE)
    meanings = regime_meanings(regime)
    lut = {c: groups.index(regime_group(m)) for c, m in meanings.items()}
    img = np.vectorize(lambda c: lut.get(int(c), groups.index("undetermined")))(regime.values)
    return img, groups


def _draw_sweeps(ax, sweeps: Sequence[Mapping], inner, outer, xlim, ylim) -> None:
    for s in sweeps:
        scale = PARAMETERS[s["parameter"]].display_scale
        a, b = s["start"] * scale, s["stop"] * scale
        if s["parameter"] == inner.name:
            at = s["at"] * outer.display_scale
            if ylim[0] <= at <= ylim[1]:
                ax.plot([a, b], [at, at], color=SWEEP_LINE_COLOR, lw=0.7, ls="--")
                ax.annotate(s["sweep"], (max(a, xlim[0]), at), xytext=(2, 2),
                            textcoords="offset points", fontsize="x-small")
        else:
            at = s["at"] * inner.display_scale
            if xlim[0] <= at <= xlim[1]:
                ax.plot([at, at], [a, b], color=SWEEP_LINE_COLOR, lw=0.7, ls="--")
                ax.annotate(s["sweep"], (at, max(a, ylim[0])), xytext=(2, 2),
                            textcoords="offset points", fontsize="x-small", rotation=90)


def plot_map(ds: xr.Dataset, sweeps: Sequence[Mapping], figures: Mapping | None,
             paths: Iterable[str]) -> None:
    """The map figure: (a), (b) regime per direction, (c) λ1 of the up run, (d) hysteresis
    (when both directions exist); ``sweeps``: :func:`geardyn.maps.grid.sweeps_in_plane`."""
    figures = figures or {}
    x, xlabel, inner = _axis(ds, "inner")
    y, ylabel, outer = _axis(ds, "outer")
    xe, ye = _edges(x), _edges(y)
    xlim, ylim = (xe[0], xe[-1]), (ye[0], ye[-1])
    dirs = [str(d) for d in ds["direction"].values]
    panels = [("regime", d) for d in dirs] + [("lle", dirs[0])]
    if "hysteresis" in ds:
        panels.append(("hysteresis", None))
    width = figures.get("column_width", 7.0)
    with figure_style(figures):
        fig, axes = plt.subplots(2, 2, figsize=(width, 0.78 * width), sharex=True, sharey=True,
                                 constrained_layout=True)
        axes = axes.ravel()
        used = set()   # regime groups drawn, for the one legend of (a), (b)
        for ax, (kind, d), letter in zip(axes, panels, "abcd"):
            if kind == "regime":
                img, groups = _regime_image(ds["regime"].sel(direction=d))
                cmap = ListedColormap([REGIME_STYLE[g][1] for g in groups])
                ax.pcolormesh(xe, ye, img, cmap=cmap, norm=BoundaryNorm(
                    np.arange(len(groups) + 1) - 0.5, len(groups)), rasterized=True)
                ax.set_title(f"regime, {d} runs", loc="right")
                used |= set(np.unique(img).tolist())
            elif kind == "lle":
                lle = ds["lle"].sel(direction=d).values
                mesh = ax.pcolormesh(xe, ye, np.clip(lle, -LLE_LIMIT, LLE_LIMIT), cmap="RdBu_r",
                                     norm=TwoSlopeNorm(0.0, -LLE_LIMIT, LLE_LIMIT), rasterized=True)
                fig.colorbar(mesh, ax=ax, label=r"$\lambda_1$ per mesh period (–)", shrink=0.9)
                ax.set_title(rf"$\lambda_1$, {d} runs", loc="right")
            else:
                h = ds["hysteresis"].values
                ax.pcolormesh(xe, ye, h, cmap=ListedColormap([c for c, _ in HYSTERESIS_STYLE]),
                              norm=BoundaryNorm([-0.5, 0.5, 1.5, 2.5], 3), rasterized=True)
                ax.set_title("up and down runs differ", loc="right")
                ax.legend(handles=[Patch(facecolor=c, edgecolor="0.5", lw=0.3, label=lab)
                                   for c, lab in HYSTERESIS_STYLE],
                          fontsize="x-small", loc="upper left", bbox_to_anchor=(1.0, 1.0),
                          frameon=False)
            _draw_sweeps(ax, sweeps, inner, outer, xlim, ylim)
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            panel_label(ax, letter)
        groups = list(REGIME_STYLE)
        axes[len(dirs) - 1].legend(
            handles=[Patch(facecolor=REGIME_STYLE[groups[i]][1], edgecolor="0.5", lw=0.3,
                           label=REGIME_STYLE[groups[i]][0]) for i in sorted(used)],
            fontsize="x-small", loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
        for ax in axes[len(panels):]:
            ax.set_visible(False)
        for ax in axes[2:]:
            ax.set_xlabel(xlabel)
        for ax in axes[::2]:
            ax.set_ylabel(ylabel)
        save_figure(fig, paths, dpi=figures.get("dpi", 300))
