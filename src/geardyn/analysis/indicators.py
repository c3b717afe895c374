"""Per-value indicators of a sweep or case: period, distinct points, 0–1 K, regime.

:func:`analyse_poincare` turns one parameter value's recorded Poincaré points (and the
largest Lyapunov exponent, which the dynamics kernel computes with its tangent-linear
propagation) into the numbers the sweep datasets carry and ``geardyn point --json``
prints; :func:`indicator_dataset` packages arrays of them as CF variables for
:func:`geardyn.io.write_dataset`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..errors import ConfigError
from ..io import sweep_dim
from .periodicity import MAX_PERIOD, band_period, count_distinct, detect_period
from .regimes import (DEFAULT_K01_HIGH, DEFAULT_K01_LOW, DEFAULT_LLE_TOL, FLAG_MEANINGS,
                      FLAG_VALUES, classify)
from .zero_one import MIN_RETURN_ITERATES, band_zero_one_test, zero_one_test


@dataclass(frozen=True)
class AnalysisSettings:
    """Thresholds of the indicators (defaults documented in docs/analysis.md).

    period_rel_tol : Poincaré point tolerance relative to the attractor size (1).
    max_period : largest period labelled (1).
    lle_tol : |λ1| counted as zero, per mesh period (1).
    k01_low, k01_high : 0–1 test thresholds (1).
    k01_n_c, k01_seed : number of c values and their seed (1).
    """

    period_rel_tol: float = 1.0e-3
    max_period: int = MAX_PERIOD
    lle_tol: float = DEFAULT_LLE_TOL
    k01_low: float = DEFAULT_K01_LOW
    k01_high: float = DEFAULT_K01_HIGH
    k01_n_c: int = 100
    k01_seed: int = 0
    extend_record: tuple = (2000, 4000, 6000, 8000, 10000)

    def __post_init__(self):
        object.__setattr__(self, "extend_record", tuple(int(n) for n in self.extend_record))
        ext = self.extend_record
        if any(n < 30 for n in ext) or any(b <= a for a, b in zip(ext, ext[1:])):
            raise ConfigError(f"analysis.extend_record = {list(ext)!r}: must be strictly "
                              "increasing record lengths of at least 30 mesh periods")
        checks = {
            "period_rel_tol": (self.period_rel_tol, 0 < self.period_rel_tol < 1, "in (0, 1)"),
            "max_period": (self.max_period, 1 <= self.max_period <= MAX_PERIOD,
                           f"an integer in [1, {MAX_PERIOD}]"),
            "lle_tol": (self.lle_tol, self.lle_tol >= 0, ">= 0"),
            "k01_low": (self.k01_low, 0 <= self.k01_low <= self.k01_high,
                        "in [0, k01_high]"),
            "k01_high": (self.k01_high, self.k01_low <= self.k01_high <= 1, "in [k01_low, 1]"),
            "k01_n_c": (self.k01_n_c, self.k01_n_c >= 1, ">= 1"),
        }
        for key, (value, ok, allowed) in checks.items():
            if not ok:
                raise ConfigError(f"analysis.{key} = {value!r}: must be {allowed}")

    @classmethod
    def from_mapping(cls, cfg: dict | None) -> "AnalysisSettings":
        """From a config section (unknown keys rejected, naming them)."""
        cfg = dict(cfg or {})
        unknown = set(cfg) - set(cls.__dataclass_fields__)
        if unknown:
            raise ConfigError(f"unknown analysis settings {sorted(unknown)}; allowed: "
                             f"{sorted(cls.__dataclass_fields__)}")
        return cls(**cfg)


@dataclass(frozen=True)
class Indicators:
    """Indicators of one parameter value (all dimensionless).

    ``k01`` is the band-aware K used by the regime rule (the plain K when ``bands`` = 0),
    ``k01_plain`` the 0–1 test on the Poincaré sequence itself, ``bands`` the number of
    bands visited cyclically (0: periodic or not banded).
    """

    period: int
    n_distinct: int
    lle: float
    k01: float
    k01_plain: float
    bands: int
    regime: int
    regime_label: str
    agree: bool
    diverged: bool

    def as_dict(self) -> dict:
        return asdict(self)

    def as_json(self) -> dict:
        """The ``geardyn point --json`` fields: period, lle, k01, regime (label), plus
        regime_code, n_distinct and indicators_agree."""
        return {"period": self.period, "lle": self.lle, "k01": self.k01,
                "regime": self.regime_label, "regime_code": self.regime,
                "n_distinct": self.n_distinct, "indicators_agree": self.agree,
                "bands": self.bands, "k01_plain": self.k01_plain}


def analyse_poincare(points, *, lle: float = float("nan"), observable: int = 0,
                     diverged: bool = False, settings: AnalysisSettings = AnalysisSettings(),
                     n_distinct: int | None = None, decide_only: bool = False):
    """Indicators of one value from its Poincaré points.

    Parameters
    ----------
    points : (n_periods, n_states) recorded Poincaré points (units of b_c, b_c ω_n).
    lle : largest Lyapunov exponent per mesh period (NaN: not computed).
    observable : state column used for the 0–1 test (default 0, X̄_sp).
    diverged : the integration diverged (or the points are non-finite).
    n_distinct : the distinct-point count to report instead of counting (the count is
        O(N²) on a chaotic record; an extended record reports the stored record's count).
    decide_only : return only ``agree`` (bool), computing only what decides it: no
        distinct-point count, no plain K beside the band-aware one, no 0–1 test where the
        rule ignores K (a period with λ1 > lle_tol, or no period with λ1 < −lle_tol), and
        the 0–1 test only until K's side of the thresholds that count is certain
        (:func:`zero_one_test`'s early exit).  The record extension asks this at every
        length before the last.

    The 0–1 test is band-aware (docs/analysis.md, "The 0–1 test"): when the strict period test fails
    but the points visit p ≥ 2 disjoint bands cyclically (:func:`band_period`) and there
    are N // p ≥ 30 iterates of the p-th return map, K is that of the within-band motion
    (:func:`band_zero_one_test`, residual method); otherwise the plain K.
    """
    x = np.asarray(points, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    diverged = bool(diverged or not np.all(np.isfinite(x)))
    bands, k, k_plain = 0, float("nan"), float("nan")
    rule = dict(lle_tol=settings.lle_tol, k01_low=settings.k01_low, k01_high=settings.k01_high)
    if diverged:
        period, n_distinct = 0, 0
    else:
        period = detect_period(x, settings.period_rel_tol, settings.max_period)
        if n_distinct is None and not decide_only:
            n_distinct = count_distinct(x, settings.period_rel_tol)
        # which of K < k01_low, K > k01_high the label depends on (None: K ignored)
        sides = _sides_that_count(period, lle, settings) if decide_only else {}
        if x.shape[0] >= 30 and sides is not None:
            phi = x[:, observable]
            test = dict(n_c=settings.k01_n_c, seed=settings.k01_seed)
            bands = (band_period(x, settings.max_period,
                                 rel_tol=settings.period_rel_tol) if period == 0 else 0)
            banded = bool(bands) and x.shape[0] // bands >= MIN_RETURN_ITERATES
            if not decide_only or not banded:
                k_plain = zero_one_test(phi, **test, **sides)
            k = band_zero_one_test(phi, bands, **test, **sides) if banded else k_plain
    reg = classify(period, lle, k, diverged, **rule)
    if decide_only:
        return reg.agree
    return Indicators(period, n_distinct, float(lle), float(k), float(k_plain), int(bands),
                      reg.code, reg.label, reg.agree, diverged)


def _sides_that_count(period: int, lle: float, settings: AnalysisSettings) -> dict | None:
    """The thresholds whose side of K decides ``agree`` under :func:`classify` (as
    :func:`zero_one_test`'s ``below``/``above``), or None where the rule ignores K.

    Read off :func:`classify` itself, so the rule has one home: K enters it only through
    K < k01_low and K > k01_high, so ``agree`` is asked at a K on each side of both
    (−2 and 3 lie outside K's range [−1, 1]; k01_low satisfies neither predicate)."""
    rule = dict(lle_tol=settings.lle_tol, k01_low=settings.k01_low, k01_high=settings.k01_high)

    def agree(k: float) -> bool:
        return classify(period, lle, k, False, **rule).agree

    between = agree(settings.k01_low)
    sides = {}
    if agree(-2.0) != between:
        sides["below"] = settings.k01_low
    if agree(3.0) != between:
        sides["above"] = settings.k01_high
    return sides or None


COUPLED_STATES = ("x_sp", "x_sp_velocity", "y_s", "y_s_velocity", "y_p", "y_p_velocity")
"""The states that feed the mesh deflection δ (docs/model.md#dynamics): X_s, X_p are driven by friction
only and never feed back, so their own (neutral inside the support clearance) directions
are left out of the period test and should be left out of the Lyapunov exponent."""


def indicator_dataset(indicators, dims=("value",), settings: AnalysisSettings | None = None):
    """CF-annotated variables ``period_n``, ``n_distinct``, ``lle``, ``k01``, ``k01_plain``,
    ``bands``, ``regime``
    (flag_values/flag_meanings) and ``indicators_agree`` on ``dims``; ``indicators`` is a
    nested list (or array of objects) of :class:`Indicators` of that shape.  (Named
    ``period_n`` because sweep datasets already have a ``period`` coordinate.)"""
    import xarray as xr

    objs = np.empty(np.shape(indicators)[:len(dims)], dtype=object)
    for idx in np.ndindex(objs.shape):
        item = indicators
        for i in idx:
            item = item[i]
        objs[idx] = item

    def arr(name):
        out = np.empty(objs.shape, dtype=object)
        for idx in np.ndindex(objs.shape):
            out[idx] = getattr(objs[idx], name)
        return out

    s = settings or AnalysisSettings()
    rule = (f"docs/analysis.md: period_rel_tol={s.period_rel_tol}, lle_tol={s.lle_tol} per "
            f"mesh period, k01_low={s.k01_low}, k01_high={s.k01_high}, band-aware 0-1 test "
            "(bands = disjoint phase boxes)")
    return xr.Dataset({
        "period_n": (dims, arr("period").astype(np.int16), {
            "units": "1", "long_name": "period of the response in mesh periods (0: none <= 32)"}),
        "n_distinct": (dims, arr("n_distinct").astype(np.int32), {
            "units": "1", "long_name": "number of distinct Poincare points within tolerance"}),
        "lle": (dims, arr("lle").astype(float), {
            "units": "1", "long_name": "largest Lyapunov exponent per mesh period"}),
        "k01": (dims, arr("k01").astype(float), {
            "units": "1", "long_name": "band-aware Gottwald-Melbourne 0-1 test K of the "
            "Poincare X_sp (within-band motion when bands > 0)"}),
        "k01_plain": (dims, arr("k01_plain").astype(float), {
            "units": "1", "long_name": "Gottwald-Melbourne 0-1 test K of the Poincare X_sp "
            "sequence itself"}),
        "bands": (dims, arr("bands").astype(np.int16), {
            "units": "1", "long_name": "number of bands visited cyclically by a non-periodic "
            "Poincare sequence (0: periodic or not banded)"}),
        "regime": (dims, arr("regime").astype(np.int16), {
            "units": "1", "long_name": "dynamic regime", "flag_values": FLAG_VALUES,
            "flag_meanings": FLAG_MEANINGS, "comment": rule}),
        "indicators_agree": (dims, arr("agree").astype(np.int8), {
            "units": "1", "long_name": "period, Lyapunov and 0-1 indicators agree (1) or not (0)",
            "flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "disagree agree"}),
    })


def sweep_indicators(ds, *, lle=None, states=COUPLED_STATES, observable: str = "x_sp",
                     settings: AnalysisSettings = AnalysisSettings()):
    """Indicators of every (direction, swept value) of a sweep chunk or bifurcation dataset
    (variables ``poincare`` (direction, value or parameter, period, state) and ``status``,
    0 = ok), as a dataset to merge.

    lle : (direction, swept value) largest exponents per mesh period, default the dataset's
        ``lle`` variable if present, else not computed (NaN).
    states : state names used for the period test (default the coupled δ-subsystem;
        all states if the dataset has no such names).
    observable : state name of the 0–1 test observable (default ``x_sp``, docs/model.md#analysis); it
        must be among ``states``; the first state if the dataset has no state names.
    """
    dim = sweep_dim(ds)
    poincare = ds["poincare"]
    names = [str(s) for s in poincare["state"].values] if "state" in poincare.coords else []
    if states is not None and names and all(s in names for s in states):
        poincare = poincare.sel(state=list(states))
    pts = poincare.transpose("direction", dim, "period", "state").values
    status = (ds["status"].transpose("direction", dim).values if "status" in ds
              else np.zeros(pts.shape[:2], dtype=np.int8))
    if lle is None and "lle" in ds:
        lle = ds["lle"].transpose("direction", dim).values
    lle = np.full(pts.shape[:2], np.nan) if lle is None else np.asarray(lle, dtype=float)
    used = [str(s) for s in poincare["state"].values] if "state" in poincare.coords else []
    if used and observable not in used:
        raise ValueError(f"observable {observable!r} is not among the analysed states {used}")
    obs = used.index(observable) if used else 0
    inds = [[analyse_poincare(pts[d, v], lle=float(lle[d, v]), observable=obs,
                              diverged=bool(status[d, v] != 0), settings=settings)
             for v in range(pts.shape[1])] for d in range(pts.shape[0])]
    out = indicator_dataset(inds, ("direction", dim), settings)
    return out.assign_coords({"direction": ds["direction"], dim: ds[dim]})
