"""Fig. 8: time-varying mesh stiffness (paper Fig. 8, docs/model.md#mesh-stiffness).

(a) LTCA K(φ) at μ = 0 against the Ishikawa method, with the ISO 6336-1 mean c_γα B;
(b) K(φ) for every friction coefficient of the dataset (μ = 0, 0.05, 0.09 by default).
Reads ``intermediate/mesh_stiffness.nc``; never recomputes the physics.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

import matplotlib.pyplot as plt
import xarray as xr

from .common import figure_style, panel_label, save_figure


def plot_fig08(ds: xr.Dataset, figures_cfg: Mapping | None, paths: Iterable[str | Path]) -> None:
    """Two panels, stiffness in 10⁸ N/m against the mesh phase φ (mesh periods)."""
    figures_cfg = figures_cfg or {}
    width = figures_cfg.get("column_width", 7.0)
    phi = ds["phase"].values
    scale = 1e-8
    with figure_style(figures_cfg):
        fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(width, 0.38 * width), sharey=True)
        k0 = ds["mesh_stiffness"].sel(friction_coefficient=0.0)
        ax_a.plot(phi, k0 * scale, color="k", lw=1.0, label="LTCA")
        ax_a.plot(phi, ds["ishikawa_stiffness"] * scale, color="tab:blue", lw=1.0, ls="--",
                  label="Ishikawa")
        ax_a.axhline(float(ds["iso_k_mesh"]) * scale, color="0.5", lw=0.7, ls=":",
                     label=r"ISO 6336-1 $c_{\gamma\alpha}B$")
        ax_a.set_xlabel(r"mesh phase $\varphi$ (–)")
        ax_a.set_ylabel(r"mesh stiffness $K$ / $10^8$ N m$^{-1}$")
        ax_a.legend(loc="best")
        panel_label(ax_a, "a")
        styles = ["-", "--", "-.", ":"]
        for i, mu in enumerate(ds["friction_coefficient"].values):
            ax_b.plot(phi, ds["mesh_stiffness"].sel(friction_coefficient=mu) * scale,
                      lw=1.0, ls=styles[i % len(styles)], label=rf"$\mu$ = {mu:g}")
        ax_b.set_xlabel(r"mesh phase $\varphi$ (–)")
        ax_b.legend(loc="best")
        panel_label(ax_b, "b")
        for ax in (ax_a, ax_b):
            ax.set_xlim(0.0, 1.0)
        fig.tight_layout()
        save_figure(fig, paths, dpi=int(figures_cfg.get("dpi", 300)))
