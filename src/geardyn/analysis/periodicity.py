"""Period-n detection from Poincaré points (docs/model.md#analysis: "period-n (n ≤ 32) by distinct
Poincaré points within a tolerance").

The Poincaré section of the study is the mesh phase φ = 0, sampled once per mesh period
T_m, so a period-n response (period n T_m) shows n points.  Two points are "the same" when
every state coordinate differs by at most ``tol = rel_tol × size``, where ``size`` is the
attractor size (:func:`attractor_size`): the largest, over the states, of the range of
the recorded points, floored by a fraction of the points' magnitude so that a period-1
orbit (a fixed point of the Poincaré map, range ≈ 0) still gets a finite tolerance.

:func:`detect_period` asks for the smallest n with x[k + n] ≈ x[k] for *every* recorded k
(not only the first few): a chaotic orbit cannot pass this over a few hundred points,
which is what makes the test robust against false periodicity.  All quantities are in the
units of the points (the pipeline's are dimensionless, in units of b_c and b_c ω_n).

The loops are compiled with numba (:mod:`.periodicity_loops`: cached, single-threaded,
strict IEEE): every comparison is the floating-point operation of the definition
(|x_a − x_b| ≤ tol, box bounds), so the integers are those of the plain-numpy definitions
(tests/analysis/test_periodicity.py).
"""

from __future__ import annotations

import operator

import numpy as np

MAX_PERIOD = 32
"""Largest period the pipeline labels (docs/model.md#analysis: n ≤ 32)."""

_ABSOLUTE_FLOOR = 1.0e-12
"""Default last-resort floor of :func:`attractor_size` (units of the points)."""


def _loops():
    """The compiled loops, imported on first use: modules that only need ``MAX_PERIOD``
    (regime tables, figures) then import no numba."""
    from . import periodicity_loops
    return periodicity_loops


def _as_points(points) -> np.ndarray:
    x = np.asarray(points, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or x.shape[0] == 0:
        raise ValueError(f"points must be a non-empty (n_periods, n_states) array; got shape "
                         f"{np.shape(points)}")
    return np.ascontiguousarray(x)   # one compiled specialisation


def _size(x: np.ndarray, rows: np.ndarray, magnitude_floor: float,
          absolute_floor: float) -> float:
    spread, magnitude, count = _loops().spread_magnitude(x, rows)
    if count == 0:
        return float("nan")
    return max(spread, magnitude_floor * magnitude, absolute_floor)


def attractor_size(points, *, magnitude_floor: float = 1.0e-2,
                   absolute_floor: float = _ABSOLUTE_FLOOR) -> float:
    """Size of the recorded attractor, in the units of ``points``.

    ``size = max( max_j range_j, magnitude_floor × max_j max_k |x_kj|, absolute_floor )``:
    the largest range of any state coordinate over the recorded points, floored for a
    fixed point (range ≈ 0) by a fraction of the points' magnitude and an absolute floor.

    Parameters
    ----------
    points : (n_periods, n_states) or (n_periods,) array of Poincaré points.
    magnitude_floor : fraction (1) of the largest |coordinate| used as the floor.
    absolute_floor : last-resort floor (units of the points), for points all at zero.
    """
    x = _as_points(points)
    return _size(x, _loops().finite_rows(x), magnitude_floor, absolute_floor)


def _tolerance(x, rows, rel_tol, scale, magnitude_floor) -> float:
    if not (np.isfinite(rel_tol) and rel_tol > 0):
        raise ValueError(f"rel_tol must be a positive finite number; got {rel_tol!r}")
    if scale is not None and not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive finite number; got {scale!r}")
    size = scale if scale is not None else _size(x, rows, magnitude_floor, _ABSOLUTE_FLOOR)
    return rel_tol * size


def _period(x, rel_tol, max_period, scale, magnitude_floor) -> int:
    if max_period < 1:
        raise ValueError(f"max_period must be >= 1; got {max_period!r}")
    if not _loops().all_finite(x):
        return 0
    tol = _tolerance(x, np.ones(x.shape[0], dtype=bool), rel_tol, scale, magnitude_floor)
    n_max = operator.index(min(max_period, x.shape[0] // 2))
    return int(_loops().smallest_period(x, float(tol), n_max))


def detect_period(points, rel_tol: float = 1.0e-3, max_period: int = MAX_PERIOD, *,
                  scale: float | None = None, magnitude_floor: float = 1.0e-2) -> int:
    """Smallest period n ≤ ``max_period`` of a sequence of Poincaré points; 0 if none.

    n is accepted when ``|x[k + n, j] − x[k, j]| ≤ rel_tol × size`` for every recorded
    k = 0 … N − n − 1 and every state j; at least n such comparisons are required
    (N ≥ 2n), so n ≤ N // 2 is testable.  Non-finite points give 0 (a diverged run is
    labelled by the caller, see :mod:`geardyn.analysis.regimes`).

    Parameters
    ----------
    points : (N, n_states) or (N,) array, one Poincaré point per forcing period.
    rel_tol : tolerance relative to the attractor size (1).
    max_period : largest period tested (1), at most N // 2 are testable.
    scale : attractor size to use instead of :func:`attractor_size` (units of points).
    magnitude_floor : see :func:`attractor_size`.
    """
    return _period(_as_points(points), rel_tol, max_period, scale, magnitude_floor)


def count_distinct(points, rel_tol: float = 1.0e-3, *, scale: float | None = None,
                   magnitude_floor: float = 1.0e-2) -> int:
    """Number of distinct Poincaré points: greedy clusters of points that agree with the
    cluster's first point within ``rel_tol × size`` in every state (max-norm).

    For a period-n orbit this is n; for quasi-periodic or chaotic orbits it grows with
    the number of recorded points.  Non-finite points are ignored.
    """
    x = _as_points(points)
    rows = _loops().finite_rows(x)
    if not rows.any():
        return 0
    tol = _tolerance(x, rows, rel_tol, scale, magnitude_floor)
    return int(_loops().greedy_leaders(x, rows, float(tol)))


def band_period(points, max_period: int = MAX_PERIOD, *, rel_tol: float = 1.0e-3,
                scale: float | None = None, magnitude_floor: float = 1.0e-2) -> int:
    """Number p ≥ 2 of disjoint bands visited cyclically by a non-periodic Poincaré
    sequence; 0 if the strict period test (:func:`detect_period`, ``rel_tol``) finds a
    period or if there are no such bands.

    Banded ("noisy periodic", "semi-periodic") chaos: the attractor of the Poincaré map
    splits into p disjoint pieces that the orbit visits in a fixed cyclic order, so the p-th
    return map maps each band into itself (Lorenz 1980, Ann. N.Y. Acad. Sci. 357, 282:
    "noisy periodicity"; Grebogi, Ott & Yorke 1982, Phys. Rev. Lett. 48, 1507, band-merging
    crises; Ott, *Chaos in Dynamical Systems*, 2nd ed. 2002, §2.2).  The test is that
    definition, with no tolerance: p is the smallest n in [2, ``max_period``], n ≤ N/2, for
    which the bounding boxes of the n phases x[i], x[i + n], x[i + 2n], … (i = 0 … n − 1)
    are pairwise disjoint (every pair is separated in at least one state).  Sampled bands
    of a chaotic orbit that is not banded overlap after a few points per phase, so a
    mixing attractor gives 0 (logistic map r = 3.7, 4: tests/analysis/test_zero_one.py).

    Parameters
    ----------
    points : (N, n_states) or (N,) Poincaré points (units of the points).
    max_period : largest p tested (1).
    rel_tol, scale, magnitude_floor : the strict period test, see :func:`detect_period`.
    """
    x = _as_points(points)
    if not _loops().all_finite(x) or _period(x, rel_tol, max_period, scale, magnitude_floor):
        return 0
    n_max = operator.index(min(max_period, x.shape[0] // 2))
    return int(_loops().smallest_band_period(x, n_max))
