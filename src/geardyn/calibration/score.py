"""The discrepancy score: signed errors of our regime boundaries against the paper's
numbers (:mod:`geardyn.analysis.paper_regimes`), each normalised by the scale of its
axis (``calibration.scales``), squared and clipped at ``error_cap``².

A number is one finite bound of a paper statement of kind ``interval`` or ``onset``
(low; high where stated) or ``jump`` (low and high), compared as in
``regimes_vs_paper.csv`` (the up sweep). ``mixed`` and ``sequence`` statements carry no
single number and are left out. A boundary we do not find (no such regime in the sweep)
counts ``error_cap``. The clipping bounds what one unreachable or self-contradicting
paper number can cost, so the fit follows the numbers that some point can meet.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..sweepable import PARAMETERS

BOUNDS = {"interval": ("low", "high"), "onset": ("low",), "jump": ("low", "high")}

CONFLICTS = (
    ("fig09c chaos interval low 2.42", "fig13a chaos interval high 0.43",
     "Fig. 9c puts Omega = 2.4 at mu0 = 0.09 before the chaotic window (from 2.42); Fig. 13a "
     "reports chaos at Omega = 2.4 for mu0 up to 0.43 (zeta = 0.05 in both)"),
)
"""Pairs of paper numbers that no single model can meet together, and why."""


def number_id(row: Mapping, bound: str) -> str:
    """The name of one paper number, e.g. 'fig09c chaos interval low 2.42',
    'fig09a jump low 0.79' (with its value: Fig. 13a states two chaos intervals)."""
    regime = f"{row['regime']} " if row["regime"] else ""
    return f"{row['figure']}{row['panel']} {regime}{row['kind']} {bound} {float(row[f'paper_{bound}']):g}"


def numbers(rows: Sequence[Mapping], scales: Mapping[str, float], cap: float) -> list[dict]:
    """Every scored number of one evaluation's rows: paper and our value (paper units),
    the scale and the normalised signed error (ours − paper)/scale (``cap`` if ours is
    missing)."""
    out = []
    for r in rows:
        for bound in BOUNDS.get(r["kind"], ()):
            paper = r[f"paper_{bound}"]
            if paper in ("", None):
                continue
            ours = r[f"ours_{bound}"]
            ours = None if ours in ("", None) else float(ours)
            scale = scales[r["parameter"]] * PARAMETERS[r["parameter"]].display_scale
            err = cap if ours is None else (ours - float(paper)) / scale
            out.append({"number": number_id(r, bound), "figure": r["figure"],
                        "parameter": r["parameter"], "unit": r["unit"],
                        "paper": float(paper), "ours": ours, "scale": scale, "error": err})
    return out


def score(rows: Sequence[Mapping], figures: Sequence[str], scales: Mapping[str, float],
          cap: float) -> float:
    """Mean clipped squared normalised error over the numbers of ``figures``."""
    errs = [n["error"] for n in numbers(rows, scales, cap) if n["figure"] in figures]
    if not errs:
        return float("nan")
    return float(np.mean(np.minimum(np.square(errs), cap * cap)))


def fit_scores(evaluation: Mapping, config: Mapping) -> dict:
    """Score of one evaluation for every fit of ``calibration.fits`` and per figure."""
    cal = config["calibration"]
    figures = sorted({f for figs in cal["fits"].values() for f in figs})
    out = {f"score_{name}": score(evaluation["rows"], figs, cal["scales"], cal["error_cap"])
           for name, figs in cal["fits"].items()}
    out.update({f"score_{f}_only": score(evaluation["rows"], [f], cal["scales"], cal["error_cap"])
                for f in figures})
    return out
