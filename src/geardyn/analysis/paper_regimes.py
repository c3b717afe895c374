"""The paper's reported regime intervals (docs/model.md#paper-results table, from the paper's prose on
Figs. 9, 11 and 13: paper.txt lines on "From Figure 9(a)" … "From Figure 13(c)"), encoded
as data, and their comparison with ours (``tables/regimes_vs_paper.csv``); the regimes the
paper reports at the single values of Figs. 10, 12 and 14 (:data:`CASE_STATEMENTS`, read
by the accounting, docs/accounting.md).

Each statement has a ``kind``:

* ``interval``  the regime class holds on [low, high] (high = None: to the sweep's end);
* ``onset``     the regime class begins at ``low`` ("bifurcates into 2P at 1.63");
* ``jump``      a jump (coexisting responses of the up and down sweeps) in [low, high];
* ``mixed``     [low, high] holds several classes (``regime`` names them, '+'-joined);
* ``sequence``  after ``low`` the classes follow in the order given ('>'-joined).

Regime classes (:data:`CLASSES`) map our codes onto the paper's words; "multi-periodic"
is read as period ≥ 3, "periodic" as any period 1–32.  Parameter values are in the
paper's units, the display units of :data:`geardyn.sweepable.PARAMETERS` (Ω: 1, b_h: µm,
μ0: 1), which also give the factor from our SI values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..sweepable import PARAMETERS
from .periodicity import MAX_PERIOD
from .regimes import CHAOTIC, QUASI_PERIODIC, regime_intervals, runs

SOURCE = ("Paper prose on Figs. 9, 11, 13 (doi:10.1177/1687814020937500), as tabulated in "
          "geardyn.analysis.paper_regimes (docs/model.md#paper-results)")

CLASSES = {
    "P1": lambda c: c == 1,
    "P2": lambda c: c == 2,
    "P3": lambda c: c == 3,
    "multi": lambda c: (c >= 3) & (c <= MAX_PERIOD),
    "P2+multi": lambda c: (c >= 2) & (c <= MAX_PERIOD),
    "periodic": lambda c: (c >= 1) & (c <= MAX_PERIOD),
    "QP": lambda c: c == QUASI_PERIODIC,
    "chaos": lambda c: c == CHAOTIC,
    "periodic+QP": lambda c: ((c >= 1) & (c <= MAX_PERIOD)) | (c == QUASI_PERIODIC),
}
"""Regime class name → predicate on an array of regime codes."""



@dataclass(frozen=True)
class Statement:
    figure: str
    panel: str
    case: str
    parameter: str
    kind: str
    regime: str
    low: float
    high: float | None
    text: str


def _s(fig, panel, case, parameter, rows):
    return [Statement(fig, panel, case, parameter, *r) for r in rows]


PAPER_STATEMENTS: tuple[Statement, ...] = tuple(
    _s("fig09", "a", "mu0 = 0, b_h = 40 um", "omega", [
        ("interval", "P1", 0.58, 0.79, "1P for Omega in [0.58, 0.79]"),
        ("jump", "", 0.79, 0.88, "jumping phenomenon in [0.79, 0.88]"),
        ("onset", "P2", 1.63, 1.63, "bifurcates into 2P at 1.63"),
        ("onset", "multi", 1.72, 1.72, "3P and multi-periodic at 1.72"),
        ("interval", "chaos", 1.81, 2.84, "chaos in [1.81, 2.84]"),
        ("sequence", "periodic", 2.84, None, "periodic again after 2.84"),
    ])
    + _s("fig09", "b", "mu0 = 0.05, b_h = 40 um", "omega", [
        ("interval", "P1", 0.58, 0.80, "1P for Omega in [0.58, 0.80]"),
        ("jump", "", 0.81, 0.81, "jumping phenomenon at 0.81"),
        ("onset", "P2", 1.63, 1.63, "bifurcates into 2P at 1.63"),
        ("onset", "P3", 1.83, 1.83, "bifurcates into 3P at 1.83"),
        ("interval", "chaos", 1.99, 2.62, "chaos in [1.99, 2.62]"),
        ("sequence", "P2>P1", 2.62, None, "then 2P, finally 1P"),
    ])
    + _s("fig09", "c", "mu0 = 0.09, b_h = 40 um", "omega", [
        ("interval", "P1", 0.58, 0.91, "1P for Omega in [0.58, 0.91]"),
        ("jump", "", 0.92, 0.92, "jumping phenomenon at 0.92"),
        ("onset", "P2", 1.68, 1.68, "bifurcates into 2P at 1.68"),
        ("jump", "", 1.91, 1.91, "2P shows a jump at 1.91"),
        ("onset", "P3", 2.12, 2.12, "2P enters 3P at 2.12"),
        ("interval", "chaos", 2.42, 2.69, "chaos in [2.42, 2.69]"),
        ("sequence", "P2>P1", 2.69, None, "then 2P, then 1P"),
        ("onset", "P1", 2.81, 2.81, "stabilises to 1P at 2.81"),
    ])
    + _s("fig11", "a", "mu0 = 0, Omega = 2.4", "half_backlash", [
        ("interval", "P1", 0.0, 3.72, "1P for b_h in [0, 3.72] um"),
        ("onset", "P2", 3.73, 3.73, "bifurcates into 2P at 3.73 um"),
        ("interval", "P2+multi", 12.8, 13.3, "multi-periodic and 2P in [12.8, 13.3] um"),
        ("interval", "chaos", 13.4, None, "chaos from 13.4 um"),
    ])
    + _s("fig11", "b", "mu0 = 0.05, Omega = 2.4", "half_backlash", [
        ("interval", "P1", 0.0, 3.61, "1P for b_h in [0, 3.61] um"),
        ("onset", "P2", 3.62, 3.62, "bifurcates into 2P at 3.62 um"),
        ("sequence", "multi>chaos", 3.62, None, "then multi-periodic, then chaos"),
    ])
    + _s("fig11", "c", "mu0 = 0.09, Omega = 2.4", "half_backlash", [
        ("interval", "P1", 0.0, 3.60, "1P for b_h in [0, 3.60] um"),
        ("onset", "P2", 3.61, 3.61, "bifurcates into 2P at 3.61 um"),
        ("sequence", "multi", 3.61, None, "then multi-periodic"),
    ])
    + _s("fig13", "a", "zeta = 0.05, Omega = 2.4", "friction_coefficient", [
        ("interval", "chaos", 0.0, 0.43, "chaos for mu0 in [0, 0.43]"),
        ("mixed", "chaos+periodic+QP", 0.43, 0.69,
         "two chaotic bands with periodic and quasi-periodic windows in [0.43, 0.69]"),
        ("interval", "chaos", 0.69, None, "chaos again after 0.69"),
    ])
    + _s("fig13", "b", "zeta = 0.07, Omega = 2.4", "friction_coefficient", [
        ("interval", "chaos", 0.0, 0.85, "mostly chaos below 0.85"),
        ("mixed", "chaos+periodic+QP", 0.85, None, "periodic/quasi-periodic windows from 0.85"),
    ])
    + _s("fig13", "c", "zeta = 0.09, Omega = 2.4", "friction_coefficient", [
        ("sequence", "multi>P3>P2", 0.55, None, "at mu0 = 0.55: multi-periodic, then 3P, then 2P"),
    ])
)


@dataclass(frozen=True)
class CaseStatement:
    """The regime the paper reports at one parameter value, a panel of Figs. 10, 12, 14
    (the config's ``cases``).  ``sweep`` names the Fig. 9/11/13 panel ('fig09b') whose
    sweep holds the case's other parameters, so ours is read from it; ``regime`` a class of
    :data:`CLASSES` or a '+'-joined union ('QP+chaos': aperiodic); ``value`` in the
    display unit of ``parameter``; ``conflicts_with`` the statement of another figure it
    contradicts, and why ('' = none)."""

    figure: str
    panel: str
    case: str
    parameter: str
    value: float
    regime: str
    text: str
    sweep: str
    conflicts_with: str = ""


def _c(fig, case, parameter, sweep, rows):
    return [CaseStatement(fig, panel, case, parameter, value, regime, text, sweep, *more)
            for panel, value, regime, text, *more in rows]


CASE_STATEMENTS: tuple[CaseStatement, ...] = tuple(
    _c("fig10", "mu0 = 0.05, b_h = 40 um", "omega", "fig09b", [
        ("a", 1.00, "P1", "one-periodic at Omega = 1.00"),
        ("b", 1.79, "QP+chaos", "aperiodic at Omega = 1.79"),
        ("c", 1.96, "QP+chaos", "aperiodic at Omega = 1.96"),
        ("d", 2.00, "QP", "quasi-periodic at Omega = 2.00",
         "fig09b chaos interval [1.99, 2.62]: Fig. 9b reports chaos at Omega = 2.00 for the "
         "same mu0 = 0.05"),
        ("e", 2.61, "chaos", "chaotic at Omega = 2.61, sidebands around the mesh frequency"),
        ("f", 2.82, "P1", "back to one-periodic at Omega = 2.82"),
    ])
    + _c("fig12", "mu0 = 0, Omega = 2.4", "half_backlash", "fig11a", [
        ("a", 2.0, "P1", "one-periodic at b_h = 2 um"),
        ("b", 11.0, "P2", "two-periodic at b_h = 11 um"),
        ("c", 16.0, "chaos", "chaos at b_h = 16 um"),
    ])
    + _c("fig14", "zeta = 0.05, Omega = 2.4", "friction_coefficient", "fig13a", [
        ("a", 0.46, "chaos", "chaotic at mu0 = 0.46"),
        ("b", 0.66, "periodic", "periodic at mu0 = 0.66"),
        ("c", 0.69, "chaos", "chaotic again at mu0 = 0.69"),
    ])
)
"""The paper's prose on the panels of Figs. 10, 12 and 14 (the captions of
workflow/report/fig10.rst, fig12.rst, fig14.rst), at the config's case values."""


def paper_statements(figure: str | None = None, panel: str | None = None) -> list[Statement]:
    """The paper's statements, optionally for one figure / panel."""
    return [s for s in PAPER_STATEMENTS
            if (figure is None or s.figure == figure) and (panel is None or s.panel == panel)]


def paper_regimes(figure: str | None = None, panel: str | None = None) -> list[dict]:
    """The paper's reported regimes (docs/model.md#paper-results) as plain rows: figure, panel, case,
    parameter, unit, kind, regime, low, high (None = to the end), statement, source."""
    return [{"figure": s.figure, "panel": s.panel, "case": s.case, "parameter": s.parameter,
             "unit": PARAMETERS[s.parameter].ascii_unit, "kind": s.kind, "regime": s.regime, "low": s.low,
             "high": s.high, "statement": s.text, "source": SOURCE}
            for s in paper_statements(figure, panel)]


def _mask(codes, regime: str) -> np.ndarray:
    if regime not in CLASSES:
        raise ValueError(f"unknown regime class {regime!r}; allowed: {sorted(CLASSES)}")
    return CLASSES[regime](np.asarray(codes))


def _fmt(x: float | None) -> str:
    return "" if x is None else f"{x:.6g}"


def _sequence_text(v, codes, start: float) -> str:
    after = v >= start
    if not np.any(after):
        return "no values after"
    order = np.argsort(v[after])
    ivs = regime_intervals(v[after][order], np.asarray(codes)[after][order])
    return "; ".join(f"{iv.label} [{_fmt(iv.low)}, {_fmt(iv.high)}]" for iv in ivs)


def compare(statement: Statement, parameter_values_si, codes, *,
            jumps: list[tuple[float, float]] | None = None) -> dict:
    """One row of ``regimes_vs_paper.csv``: the paper's statement beside ours.

    Parameters
    ----------
    statement : one :class:`Statement`.
    parameter_values_si : swept values (SI) of our sweep, one direction.
    codes : our regime codes at those values.
    jumps : our jump/coexistence intervals (SI) from
        :func:`coexistence_intervals`, if evaluated.

    Columns: ours_low/ours_high (paper units), diff_low/diff_high = ours − paper, coverage =
    fraction of our values inside the paper's interval that are in the regime class.
    """
    scale = PARAMETERS[statement.parameter].display_scale
    v = np.asarray(parameter_values_si, dtype=float) * scale
    c = np.asarray(codes)
    order = np.argsort(v)
    v, c = v[order], c[order]
    lo = statement.low
    hi = statement.high if statement.high is not None else float(v.max())
    row = {"figure": statement.figure, "panel": statement.panel, "case": statement.case,
           "parameter": statement.parameter, "unit": PARAMETERS[statement.parameter].ascii_unit,
           "kind": statement.kind, "regime": statement.regime, "paper_statement": statement.text,
           "paper_low": lo, "paper_high": statement.high if statement.high is not None else "",
           "ours_low": "", "ours_high": "", "diff_low": "", "diff_high": "", "coverage": "",
           "ours": ""}
    inside = (v >= lo - 1e-12) & (v <= hi + 1e-12)
    if statement.kind in ("interval", "onset"):
        mask = _mask(c, statement.regime)
        segs = [(v[i], v[j]) for i, j in runs(mask)]
        if not segs:
            row["ours"] = f"no {statement.regime} in the sweep"
            return row
        if statement.kind == "interval":
            overlap = [max(0.0, min(b, hi) - max(a, lo)) for a, b in segs]
            dist = [max(a - hi, lo - b, 0.0) for a, b in segs]
            best = (int(np.argmax(overlap)) if max(overlap) > 0 or any(
                a <= lo <= b for a, b in segs) else int(np.argmin(dist)))
            a, b = segs[best]
            row.update(ours_low=a, ours_high=b, diff_low=a - lo,
                       diff_high=(b - statement.high) if statement.high is not None else "")
            if np.any(inside):
                row["coverage"] = float(np.mean(mask[inside]))
            row["ours"] = f"{statement.regime} [{_fmt(a)}, {_fmt(b)}]"
        else:
            starts = np.array([a for a, _ in segs])
            a = float(starts[np.argmin(np.abs(starts - lo))])
            row.update(ours_low=a, diff_low=a - lo)
            row["ours"] = f"{statement.regime} begins at {_fmt(a)}"
    elif statement.kind == "jump":
        if jumps is None:
            row["ours"] = "not evaluated (needs up and down sweeps)"
            return row
        if not jumps:
            row["ours"] = "no jump found"
            return row
        segs = [(a * scale, b * scale) for a, b in jumps]
        dist = [max(a - hi, lo - b, 0.0) for a, b in segs]
        a, b = segs[int(np.argmin(dist))]
        row.update(ours_low=a, ours_high=b, diff_low=a - lo, diff_high=b - hi)
        row["ours"] = f"nearest jump [{_fmt(a)}, {_fmt(b)}]"
    elif statement.kind == "mixed":
        parts = statement.regime.split("+")
        if np.any(inside):
            fr = {p: float(np.mean(_mask(c[inside], p))) for p in parts}
            row["coverage"] = float(np.mean(np.any([_mask(c[inside], p) for p in parts], axis=0)))
            row["ours"] = ", ".join(f"{p} {100 * f:.0f}%" for p, f in fr.items())
        else:
            row["ours"] = "no values in the interval"
    elif statement.kind == "sequence":
        row["ours"] = _sequence_text(v, c, lo)
    else:
        raise ValueError(f"unknown statement kind {statement.kind!r}")
    return row


def comparison_rows(figure: str, panel: str, parameter_values_si, codes, *,
                    direction: str = "up", sweep: str = "",
                    jumps: list[tuple[float, float]] | None = None) -> list[dict]:
    """All rows of ``regimes_vs_paper.csv`` for one sweep (figure, panel) and direction.
    The paper describes increasing parameters, so 'up' is the direction to compare."""
    rows = []
    for st in paper_statements(figure, panel):
        row = compare(st, parameter_values_si, codes, jumps=jumps)
        rows.append({"sweep": sweep, "direction": direction, **row})
    return rows


def coexistence_intervals(parameter_values_si, response_up, response_down, *,
                          rel_tol: float = 1.0e-2) -> list[tuple[float, float]]:
    """Parameter intervals (SI) where the up and down sweeps settle on different
    responses: |r_up − r_down| > rel_tol × (range of r over both), the signature of the
    jump phenomenon (coexisting attractors, hysteresis).

    ``response_*`` is a per-value scalar of the attractor, e.g. the mean or peak-to-peak
    of the Poincaré X̄_sp, on the same parameter grid (both in increasing order).
    """
    v = np.asarray(parameter_values_si, dtype=float)
    up = np.asarray(response_up, dtype=float)
    down = np.asarray(response_down, dtype=float)
    if not (v.shape == up.shape == down.shape):
        raise ValueError(f"shapes differ: values {v.shape}, up {up.shape}, down {down.shape}")
    both = np.concatenate([up, down])
    span = float(np.nanmax(both) - np.nanmin(both)) if np.any(np.isfinite(both)) else 0.0
    if span == 0.0:
        return []
    differ = np.abs(up - down) > rel_tol * span
    return [(float(v[i]), float(v[j])) for i, j in runs(differ)]


__all__ = ["SOURCE", "CLASSES", "PAPER_STATEMENTS", "Statement", "CASE_STATEMENTS",
           "CaseStatement", "paper_statements",
           "compare", "comparison_rows", "coexistence_intervals", "paper_regimes"]
