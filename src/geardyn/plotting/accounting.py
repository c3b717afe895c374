"""Figure of the paper's numbers accounted for (rows of ``tables/paper_accounting.csv``):
per number, grouped by paper figure, the range the evaluated points reach (the
calibration's and the study's) as a bar and the number's label coloured by the verdict,
the paper's value with its tolerance band, the default model's and each fit's value."""

from __future__ import annotations

import csv
from typing import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt

from .common import figure_style, save_figure

# verdict -> bar colour (geardyn.accounting.verdicts.VERDICTS)
COLORS = {"reproduced": "#1b9e77", "reproduced by fit": "#66a61e",
          "reachable, not jointly": "#e6ab02", "out of reach": "#d95f02",
          "paper conflict": "#7570b3", "not searched": "#999999"}
FIT_MARKERS = "^vsDPX"
# panels: (title, row filter) in the two columns of the figure
COLUMNS = (
    (("Fig. 9 (Ω)", lambda r: r["figure"] == "fig09" and r["row_type"] == "number"),
     ("Fig. 9: onset shift from μ0 = 0 (Ω)", lambda r: r["row_type"] == "derived"),
     ("Fig. 10 cases (Ω)", lambda r: r["figure"] == "fig10")),
    (("Fig. 11 (b_h, µm)", lambda r: r["figure"] == "fig11"),
     ("Fig. 12 cases (b_h, µm)", lambda r: r["figure"] == "fig12"),
     ("Fig. 13 (μ0)", lambda r: r["figure"] == "fig13"),
     ("Fig. 14 cases (μ0)", lambda r: r["figure"] == "fig14"),
     ("Fig. 8(b) (%)", lambda r: r["figure"] == "fig08"),
     ("Table 1 (µm)", lambda r: r["figure"] == "table1")),
)


def read_accounting(path: str) -> list[dict]:
    """The number and derived rows of ``paper_accounting.csv``, numbers as floats (empty
    cells None)."""
    with open(path, newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh) if r["row_type"] in ("number", "derived")]
    numeric = ("paper", "tolerance", "default", "reach_low", "reach_high")

    def num(v):
        return None if v == "" else float(v)

    return [{**r, **{k: num(r[k]) for k in r if k in numeric or (k.startswith("fit_")
                                                                and not k.endswith("_held_out"))}}
            for r in rows]


def _label(r: Mapping) -> str:
    """The number's id without 'fig' and its trailing paper value, at most 40 characters."""
    head, _, rest = r["number"].partition(" ")
    head = head[3:] if head.startswith("fig") else head
    return f"{head} {rest.rsplit(' ', 1)[0]}"[:40]


def _panel(ax, title: str, rows: Sequence[Mapping], fits: Sequence[str]) -> None:
    for y, r in enumerate(rows):
        if r["paper"] is not None:
            # the values that count as the paper's: within the tolerance, or below it less
            # the tolerance for a number the paper states as "smaller" (kind 'below')
            low = r["paper"] - (3.0 if r["kind"] == "below" else 1.0) * r["tolerance"]
            ax.barh(y, 2 * r["tolerance"], left=low, height=0.9, color="0.88", zorder=0)
        if r["reach_low"] is not None:
            width = max(r["reach_high"] - r["reach_low"], 0.0)
            ax.barh(y, width, left=r["reach_low"], height=0.45, color=COLORS[r["verdict"]],
                    zorder=1)
            if width == 0.0:
                ax.plot(r["reach_low"], y, "|", color=COLORS[r["verdict"]], ms=7, mew=2.0,
                        zorder=1)
        if r["paper"] is not None:
            ax.plot(r["paper"], y, "k*", ms=5, zorder=3)
        if r["default"] is not None:
            ax.plot(r["default"], y, "o", mfc="none", mec="k", ms=4, mew=0.7, zorder=4)
        for k, f in enumerate(fits):
            v = r.get(f"fit_{f}")
            if v is not None:
                ax.plot(v, y, FIT_MARKERS[k % len(FIT_MARKERS)], color="C3", ms=3, zorder=5)
    ax.set_yticks(range(len(rows)), [_label(r) for r in rows], fontsize=4.5)
    for tick, r in zip(ax.get_yticklabels(), rows):   # the verdict, also without a bar
        tick.set_color(COLORS[r["verdict"]] if r["verdict"] != "not searched" else "0.35")
    ax.set_ylim(len(rows) - 0.5, -0.5)
    ax.margins(x=0.04)
    ax.tick_params(axis="x", labelsize=5)
    ax.set_title(title, fontsize=6, loc="left")


def accounting_figure(rows: Sequence[Mapping], fits: Sequence[str], paths: Iterable[str],
                      figures: Mapping | None = None) -> None:
    """Two columns of panels (:data:`COLUMNS`), one row per number; legend of the verdict
    colours and markers at the bottom."""
    with figure_style(figures):
        sizes = [[len([r for r in rows if keep(r)]) for _, keep in col] for col in COLUMNS]
        height = 0.6 + 0.115 * max(sum(s) + 1.2 * len(s) for s in sizes)
        fig = plt.figure(figsize=(7.5, height), layout="constrained")
        for sub, col, size in zip(fig.subfigures(1, 2), COLUMNS, sizes):
            kept = [(t, k, n) for (t, k), n in zip(col, size) if n]
            axes = sub.subplots(len(kept), 1, squeeze=False,
                                height_ratios=[n + 1.2 for _, _, n in kept])[:, 0]
            for ax, (title, keep, _) in zip(axes, kept):
                _panel(ax, title, [r for r in rows if keep(r)], fits)
        handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in COLORS.values()]
        handles += [plt.Line2D([], [], ls="none", marker="*", color="k"),
                    plt.Line2D([], [], ls="none", marker="o", mfc="none", mec="k"),
                    *[plt.Line2D([], [], ls="none", marker=FIT_MARKERS[k % len(FIT_MARKERS)],
                                 color="C3") for k in range(len(fits))],
                    plt.Rectangle((0, 0), 1, 1, color="0.88")]
        labels = [*COLORS, "paper", "default", *[f"fit {f}" for f in fits], "paper ± tolerance"]
        fig.legend(handles, labels, loc="outside lower center", ncol=6, fontsize=5,
                   frameon=False)
        save_figure(fig, paths)
