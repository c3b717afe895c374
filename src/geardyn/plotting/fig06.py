"""Fig. 6: friction coefficient against the slide-to-roll ratio (paper Fig. 6, docs/model.md#friction).

One panel per entrainment speed u_sp (1, 2, 3 m/s by default) at the paper's operating
point (100 kW, 5000 r/min, Mobil DTE 24): EHL (Newton solver + Ree–Eyring), Xu et al.
(2007), Benedict–Kelley and the Coulomb levels μ0.  Reads
``intermediate/friction_table.nc``; never recomputes the physics.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from .common import figure_style, panel_label, save_figure


def plot_fig06(ds: xr.Dataset, figures_cfg: Mapping | None, paths: Iterable[str | Path]) -> None:
    """μ against S_r, one panel per u_sp of the dataset's ``fig06_speed``."""
    figures_cfg = figures_cfg or {}
    width = figures_cfg.get("column_width", 7.0)
    speeds = ds["fig06_speed"].values
    sr = ds["fig06_slide_roll"].values
    with figure_style(figures_cfg):
        fig, axes = plt.subplots(1, len(speeds), figsize=(width, 0.4 * width), sharey=True,
                                 squeeze=False)
        for k, (ax, u) in enumerate(zip(axes[0], speeds)):
            ax.plot(sr, ds["fig06_mu_ehl"].sel(fig06_speed=u), color="k", lw=1.2, label="EHL")
            ax.plot(sr, ds["fig06_mu_xu"].sel(fig06_speed=u), color="tab:blue", lw=1.0,
                    ls="--", label="Xu et al. (2007)")
            bk = ds["fig06_mu_benedict_kelley"].sel(fig06_speed=u).values
            ok = np.isfinite(bk)
            ax.plot(sr[ok], bk[ok], color="tab:red", lw=1.0, ls="-.", label="Benedict–Kelley")
            for j, coefficient in enumerate(ds["coulomb_coefficient"].values):
                ax.axhline(coefficient, color="0.45", lw=0.8, ls=[":", (0, (5, 2))][j % 2],
                           label=rf"Coulomb $\mu_0$ = {coefficient:g}")
            ax.set_xlabel(r"slide-to-roll ratio $S_r$ (–)")
            ax.set_xlim(sr[0], sr[-1])
            ax.text(0.97, 0.04, rf"$u_{{sp}}$ = {u:g} m/s", transform=ax.transAxes,
                    ha="right", va="bottom")
            panel_label(ax, "abcdefgh"[k])
        axes[0][0].set_ylabel(r"friction coefficient $\mu$ (–)")
        top = max(float(np.nanmax(ds["fig06_mu_benedict_kelley"].values)),
                  float(ds["fig06_mu_ehl"].max()), float(ds["coulomb_coefficient"].max()))
        axes[0][0].set_ylim(0.0, 1.15 * min(top, 0.2))
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.tight_layout(rect=(0.0, 0.13, 1.0, 1.0))
        fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False,
                   fontsize="small")
    save_figure(fig, paths, dpi=int(figures_cfg.get("dpi", 300)))
