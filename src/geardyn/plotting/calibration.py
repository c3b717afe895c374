"""The calibration's score landscape: the design points projected on the two most
influential continuous parameters, coloured by each fit's score, with the refined
calibrated point (rows of ``tables/calibration.csv``)."""

from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np

from .common import figure_style, panel_label, save_figure


def landscape_figure(rows: Sequence[Mapping], fits: Sequence[str], axes_names: Sequence[str],
                     paths: Iterable[str], figures: Mapping | None = None,
                     log_axes: Iterable[str] = ()) -> None:
    """One panel per fit: design points (circles, colour = log10 score) on the plane of
    ``axes_names`` (parameter values as in the config; with one name, against the score),
    refinement points (small dots) and the fit's best point (star)."""
    x_name = axes_names[0]
    with figure_style(figures):
        fig, axes = plt.subplots(1, len(fits), figsize=(3.8 * len(fits), 3.0), squeeze=False,
                                 layout="constrained")
        for k, (ax, fit) in enumerate(zip(axes[0], fits)):
            y_name = axes_names[1] if len(axes_names) > 1 else f"score_{fit}"
            design = [r for r in rows if r["stage"] == "design"]
            refined = [r for r in rows if r["stage"] == "refine" and r["fit"] == fit]
            s = np.log10(np.maximum([r[f"score_{fit}"] for r in design], 1e-6))
            sc = ax.scatter([r[x_name] for r in design], [r[y_name] for r in design], c=s,
                            s=18, cmap="viridis_r", edgecolors="k", linewidths=0.3)
            if refined:
                ax.plot([r[x_name] for r in refined], [r[y_name] for r in refined], ".",
                        color="0.5", ms=3)
                best = min(refined, key=lambda r: r[f"score_{fit}"])
                ax.plot(best[x_name], best[y_name], "r*", ms=10)
            if len(axes_names) > 1:
                fig.colorbar(sc, ax=ax, label=f"log10 score ({fit})")
            ax.set_xlabel(x_name)
            ax.set_ylabel(y_name)
            if x_name in log_axes:
                ax.set_xscale("log")
            if y_name in log_axes:
                ax.set_yscale("log")
            panel_label(ax, "abcdefgh"[k])
            ax.set_title(f"fit {fit}", loc="right")
        save_figure(fig, paths)


def calibration_landscape(config: Mapping, design_evals: Sequence[Mapping],
                          refinement: Mapping, paths: Iterable[str]) -> None:
    """The landscape figure of a calibration from its products (the design evaluations
    and the refinement): on the plane of the two parameters most influential for the
    calibrated fit."""
    from ..calibration.report import calibration_rows, sensitivity_rows
    from ..calibration.sensitivity import most_influential
    from ..calibration.space import parameters
    from ..schema import declared_order

    cal = config["calibration"]
    rows = calibration_rows(config, design_evals, refinement)
    sens = sensitivity_rows(config, design_evals)
    axes = most_influential(sens, f"score_{cal['calibrated_fit']}", parameters(config))
    landscape_figure(rows, declared_order(cal["fits"], "calibration.fits"), axes, list(paths), config.get("figures"),
                     log_axes={p.name for p in parameters(config) if p.log})
