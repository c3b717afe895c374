"""Regime labels per parameter value, regime intervals along a sweep (docs/model.md#analysis, docs/analysis.md).

Codes (CF ``flag_values`` / ``flag_meanings`` of the ``regime`` variable):

====  ==============  ===========================================================
code  meaning         label
====  ==============  ===========================================================
0     undetermined    "?"   the indicators do not allow a label (see below)
1–32  period_n        "Pn"  period n mesh periods (n distinct Poincaré points)
33    quasi_periodic  "QP"
34    chaotic         "chaos"
35    diverged        "diverged" (non-finite or |state| above the divergence bound)
====  ==============  ===========================================================

Decision rule (:func:`classify`), with the three indicators

* n   = :func:`geardyn.analysis.periodicity.detect_period` (0: no period ≤ 32),
* λ1  = the largest Lyapunov exponent, per mesh period (the Poincaré map's exponent),
  tolerance ``lle_tol``: "contracting" λ1 < −tol, "neutral" |λ1| ≤ tol, "expanding"
  λ1 > tol,
* K   = the 0–1 test: "regular" K < ``k01_low``, "chaotic" K > ``k01_high``, else
  ambiguous,

1. diverged → 35 (the indicators are not evaluated; excluded from agreement counts);
2. n ≥ 1 → period_n.  Exact recurrence of every recorded point within the tolerance
   cannot happen on a chaotic attractor, so the period test is decisive.
   The indicators agree when λ1 ≤ tol (a periodic attractor is contracting, or neutral
   at a bifurcation point) and K is regular;
3. n = 0 and λ1 expanding → chaotic; agree when K is chaotic;
4. n = 0 and λ1 neutral → quasi_periodic; agree when K is regular;
5. n = 0 and λ1 contracting → undetermined (a stable periodic orbit of period > 32, or an
   unfinished transient); never counted as agreement;
6. λ1 not available (NaN): n = 0 and K chaotic → chaotic, K regular → quasi_periodic,
   otherwise undetermined; agreement is then judged on the indicators available.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .periodicity import MAX_PERIOD

UNDETERMINED = 0
QUASI_PERIODIC = MAX_PERIOD + 1
CHAOTIC = MAX_PERIOD + 2
DIVERGED = MAX_PERIOD + 3

FLAG_VALUES = np.arange(0, DIVERGED + 1, dtype=np.int16)
"""CF ``flag_values`` of the regime variable."""
FLAG_MEANINGS = " ".join(["undetermined", *(f"period_{n}" for n in range(1, MAX_PERIOD + 1)),
                          "quasi_periodic", "chaotic", "diverged"])
"""CF ``flag_meanings`` (blank-separated, one per flag value)."""

DEFAULT_LLE_TOL = 1.0e-2
"""Default |λ1| tolerance, per mesh period: a finite-time estimate over ~200 periods of a
zero exponent is typically O(1/200) (bounded fluctuation of ln‖v‖ over the record)."""
DEFAULT_K01_LOW = 0.5
DEFAULT_K01_HIGH = 0.8


def label(code: int) -> str:
    """Short label of a regime code: 'P1' … 'P32', 'QP', 'chaos', 'diverged', '?'."""
    code = int(code)
    if 1 <= code <= MAX_PERIOD:
        return f"P{code}"
    return {UNDETERMINED: "?", QUASI_PERIODIC: "QP", CHAOTIC: "chaos",
            DIVERGED: "diverged"}.get(code, "?")


def meaning(code: int) -> str:
    """CF flag meaning of a code (e.g. 'period_2', 'chaotic')."""
    return FLAG_MEANINGS.split()[int(code)]


@dataclass(frozen=True)
class Regime:
    code: int
    agree: bool

    @property
    def label(self) -> str:
        return label(self.code)


def classify(period_n: int, lle: float, k01: float, diverged: bool = False, *,
             lle_tol: float = DEFAULT_LLE_TOL, k01_low: float = DEFAULT_K01_LOW,
             k01_high: float = DEFAULT_K01_HIGH) -> Regime:
    """Regime code and indicator agreement of one parameter value (rule in module doc).

    Parameters
    ----------
    period_n : detected period (1), 0 if none up to 32.
    lle : largest Lyapunov exponent per mesh period (1), NaN if not computed.
    k01 : 0–1 test K (1), NaN if not computed.
    diverged : the integration diverged.
    lle_tol : |λ1| band counted as zero (per mesh period).
    k01_low, k01_high : K below k01_low is regular, above k01_high chaotic.
    """
    if not (0 <= k01_low <= k01_high <= 1):
        raise ValueError(f"need 0 <= k01_low <= k01_high <= 1; got k01_low={k01_low}, "
                         f"k01_high={k01_high}")
    if not lle_tol >= 0:
        raise ValueError(f"lle_tol must be >= 0; got {lle_tol!r}")
    if diverged:
        return Regime(DIVERGED, True)
    n = int(period_n)
    if not 0 <= n <= MAX_PERIOD:
        raise ValueError(f"period_n must be in [0, {MAX_PERIOD}]; got {period_n!r}")
    has_lle = bool(np.isfinite(lle))
    has_k = bool(np.isfinite(k01))
    k_regular = has_k and k01 < k01_low
    k_chaotic = has_k and k01 > k01_high
    if n >= 1:
        agree = (not has_lle or lle <= lle_tol) and (not has_k or k_regular)
        return Regime(n, bool(agree))
    if has_lle:
        if lle > lle_tol:
            return Regime(CHAOTIC, bool(not has_k or k_chaotic))
        if lle >= -lle_tol:
            return Regime(QUASI_PERIODIC, bool(not has_k or k_regular))
        return Regime(UNDETERMINED, False)
    if k_chaotic:
        return Regime(CHAOTIC, True)
    if k_regular:
        return Regime(QUASI_PERIODIC, True)
    return Regime(UNDETERMINED, False)


DISAGREEMENT_KINDS = {
    "periodic": "periodic, lle or K not regular",
    "no_lle": "no lle, K ambiguous",
    "chaotic_lle": "chaos by lle, K not chaotic",
    "neutral_lle": "neutral lle, K not regular",
    "contracting_lle": "contracting lle, no period <= max_period",
}
"""Classes of a disagreement (keys) and their descriptions (the branch of the rule)."""


def disagreement_kind(period_n: int, lle: float, lle_tol: float = DEFAULT_LLE_TOL) -> str:
    """Class (a key of :data:`DISAGREEMENT_KINDS`) of a value whose indicators disagree:
    the branch of :func:`classify` it falls in, by the period test and λ1 alone (the 0–1
    test is then the indicator that does not fit, or λ1 in the periodic case)."""
    if period_n > 0:
        return "periodic"
    if not np.isfinite(lle):
        return "no_lle"
    if lle > lle_tol:
        return "chaotic_lle"
    if lle >= -lle_tol:
        return "neutral_lle"
    return "contracting_lle"


def classify_many(period_n, lle, k01, diverged, **kwargs) -> tuple[np.ndarray, np.ndarray]:
    """:func:`classify` over arrays of equal length → (codes int16, agree bool)."""
    p, l_, k, d = np.broadcast_arrays(np.asarray(period_n), np.asarray(lle, dtype=float),
                                      np.asarray(k01, dtype=float), np.asarray(diverged, dtype=bool))
    out = [classify(int(a), float(b), float(c), bool(e), **kwargs)
           for a, b, c, e in zip(p.ravel(), l_.ravel(), k.ravel(), d.ravel())]
    codes = np.array([r.code for r in out], dtype=np.int16).reshape(p.shape)
    agree = np.array([r.agree for r in out], dtype=bool).reshape(p.shape)
    return codes, agree


def agreement_fraction(codes, agree) -> float:
    """Fraction of non-diverged values on which the indicators agree (NaN if none)."""
    codes = np.asarray(codes)
    agree = np.asarray(agree, dtype=bool)
    keep = codes != DIVERGED
    return float(np.mean(agree[keep])) if np.any(keep) else float("nan")


@dataclass(frozen=True)
class Interval:
    """A run of consecutive parameter values (in sweep order) with one regime code;
    ``low``/``high`` are the smallest/largest parameter value of the run."""

    low: float
    high: float
    code: int
    n_values: int

    @property
    def label(self) -> str:
        return label(self.code)


def runs(mask) -> list[tuple[int, int]]:
    """Index ranges [i, j] (inclusive) of the consecutive True runs of a boolean mask."""
    m = np.asarray(mask, dtype=bool).ravel()
    if m.size == 0:
        return []
    edges = np.diff(np.concatenate([[0], m.astype(np.int8), [0]]))
    starts = np.flatnonzero(edges == 1)
    stops = np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), stops.tolist()))


def regime_intervals(parameter_values, codes) -> list[Interval]:
    """Runs of equal regime code along a sweep, in sweep order (values as given, either
    increasing or decreasing)."""
    v = np.asarray(parameter_values, dtype=float).ravel()
    c = np.asarray(codes).ravel()
    if v.shape != c.shape:
        raise ValueError(f"parameter_values and codes differ in length: {v.size} vs {c.size}")
    out = []
    start = 0
    for i in range(1, c.size + 1):
        if i == c.size or c[i] != c[start]:
            seg = v[start:i]
            out.append(Interval(float(seg.min()), float(seg.max()), int(c[start]), i - start))
            start = i
    return out


def intervals_rows(sweep: str, parameter: str, direction: str, parameter_values, codes, *,
                   unit: str, scale: float = 1.0, **extra) -> list[dict]:
    """Rows of ``tables/regimes.csv`` for one sweep and direction.

    ``scale`` converts the SI parameter to the unit written (e.g. 1e6 for m → µm);
    ``extra`` columns (figure, panel, ...) are repeated on every row.
    """
    rows = []
    for iv in regime_intervals(parameter_values, codes):
        rows.append({"sweep": sweep, **extra, "parameter": parameter, "unit": unit,
                     "direction": direction, "low": iv.low * scale, "high": iv.high * scale,
                     "n_values": iv.n_values, "code": iv.code, "regime": iv.label})
    return rows
