"""Indicator agreement of existing sweep datasets, recomputed (read-only; docs/analysis.md, "The 0–1 test").

``geardyn agreement results/paper/datasets/bifurcation_*.nc [--observable x_sp]`` recomputes the indicators of each sweep with
:func:`~geardyn.analysis.indicators.sweep_indicators` (no integration: the Poincaré points
and λ1 stored in the dataset are reused) and prints, per sweep, the fraction of
non-diverged values on which the indicators agree with the plain 0–1 test and with the
band-aware one, and the classes of the remaining disagreements.  Nothing is written.

The recomputation sees only the stored record (``solver.recorded_periods``); the column
``stored`` is the dataset's own ``indicators_agree``, which for the values listed under
``extended`` comes from a longer record (``record_periods``, docs/analysis.md, "Record extension").
"""

from __future__ import annotations

import numpy as np

from .indicators import AnalysisSettings, sweep_indicators
from .regimes import classify_many, disagreement_kind

CATEGORIES = (
    ("chaos_lowK_banded", "λ1 > tol, n = 0, K ≤ k01_high, banded"),
    ("chaos_lowK_unbanded", "λ1 > tol, n = 0, K ≤ k01_high, not banded"),
    ("qp_highK", "|λ1| ≤ tol, n = 0, K ≥ k01_low"),
    ("undetermined", "λ1 < −tol, n = 0 (rule 5)"),
    ("periodic", "n ≥ 1 with λ1 > tol or K not regular"),
    ("other", "anything else"),
)


def agreement_summary(ds, *, observable: str = "x_sp",
                      settings: AnalysisSettings = AnalysisSettings()) -> dict:
    """Agreement fractions (plain and band-aware K) and disagreement counts of one sweep.

    Returns a dict with ``n`` (non-diverged values), ``stored`` (fraction from the dataset's
    own ``indicators_agree``, if present), ``plain`` and ``band_aware`` (fractions, 0–1),
    ``banded`` (values with bands ≥ 2) and the counts of :data:`CATEGORIES` for the
    band-aware rule.
    """
    ind = sweep_indicators(ds, observable=observable, settings=settings)
    ok = ind["regime"].values != 35
    pn = ind["period_n"].values
    lle = ind["lle"].values
    k = ind["k01"].values
    kw = dict(lle_tol=settings.lle_tol, k01_low=settings.k01_low, k01_high=settings.k01_high)
    _, agree_plain = classify_many(pn, lle, ind["k01_plain"].values, ~ok, **kw)
    agree = ind["indicators_agree"].values.astype(bool)
    banded = ind["bands"].values > 0
    bad = ok & ~agree
    kind = np.array([disagreement_kind(int(n), float(lam), settings.lle_tol)
                     for n, lam in zip(pn.ravel(), lle.ravel())]).reshape(pn.shape)
    chaos_low = bad & (kind == "chaotic_lle") & (k <= settings.k01_high)
    masks = {
        "chaos_lowK_banded": chaos_low & banded,
        "chaos_lowK_unbanded": chaos_low & ~banded,
        "qp_highK": bad & (kind == "neutral_lle"),
        "undetermined": bad & (kind == "contracting_lle"),
        "periodic": bad & (kind == "periodic"),
    }
    masks["other"] = bad & ~np.logical_or.reduce(list(masks.values()))
    out = {"sweep": str(ds.attrs.get("sweep", "")), "observable": observable,
           "n": int(ok.sum()),
           "stored": (float(ds["indicators_agree"].values[ok].mean())
                      if "indicators_agree" in ds else float("nan")),
           "plain": float(agree_plain[ok].mean()), "band_aware": float(agree[ok].mean()),
           "banded": int((ok & banded).sum()),
           "extended": (int((ds["record_periods"].values > ds.sizes["period"]).sum())
                        if "record_periods" in ds else 0)}
    out.update({key: int(m.sum()) for key, m in masks.items()})
    return out


def print_agreement(datasets, observable: str = "x_sp") -> None:
    """Print the agreement summary of each sweep dataset as a table (``geardyn agreement``)."""
    from ..io import read_dataset

    print(f"{'sweep':8s} {'n':>5s} {'stored':>7s} {'plain':>7s} {'band':>7s} {'banded':>6s} {'extended':>8s} "
          + " ".join(f"{key:>19s}" for key, _ in CATEGORIES))
    for path in datasets:
        s = agreement_summary(read_dataset(path), observable=observable)
        print(f"{s['sweep']:8s} {s['n']:5d} {100 * s['stored']:6.1f}% {100 * s['plain']:6.1f}% "
              f"{100 * s['band_aware']:6.1f}% {s['banded']:6d} {s['extended']:8d} "
              + " ".join(f"{s[key]:19d}" for key, _ in CATEGORIES), flush=True)
