"""Figure of the model-variant study: chaos onset and exit against μ0 per variant, with
the paper's Fig. 9 values (rows of ``tables/model_variants_vs_paper.csv``)."""

from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt

from .common import figure_style, save_figure


def chaos_window_figure(rows: Sequence[Mapping], variants: Sequence[str],
                        paths: Iterable[str], figures: Mapping | None = None) -> None:
    """Two panels (onset, exit of the chaotic window in Ω) against μ0: one line per
    variant (missing where a variant shows no chaos), the paper's points in black."""
    with figure_style(figures):
        fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.0), sharey=True)
        for ax, quantity, title in zip(axes, ("chaos_onset", "chaos_exit"),
                                       ("chaos onset", "chaos exit")):
            sel = [r for r in rows if r["quantity"] == quantity]
            for k, v in enumerate(variants):
                pts = sorted((r["friction_coefficient"], r["ours"]) for r in sel
                             if r["variant"] == v and r["ours"] != "")
                if pts:
                    ax.plot(*zip(*pts), marker="os^vdx"[k % 6], lw=1.0, ms=4, label=v)
            paper = sorted({(r["friction_coefficient"], r["paper"]) for r in sel})
            if paper:
                ax.plot(*zip(*paper), "k*", ms=9, ls="none", label="paper (Fig. 9)")
            ax.set_xlabel("friction coefficient μ0")
            ax.set_title(title)
        axes[0].set_ylabel("Ω")
        axes[1].legend(fontsize="x-small", frameon=False)
        save_figure(fig, paths)


def read_comparison(path: str) -> list[dict]:
    """The rows of ``tables/model_variants_vs_paper.csv`` with their numbers as floats
    (empty cells stay ``""``: no value)."""
    import csv

    def number(v):
        return float(v) if v != "" else ""

    with open(path, newline="", encoding="utf-8") as fh:
        return [{**r, **{k: number(r[k]) for k in ("friction_coefficient", "paper", "ours")}}
                for r in csv.DictReader(fh)]
