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
"""

from __future__ import annotations

import numpy as np

MAX_PERIOD = 32
"""Largest period the pipeline labels (docs/model.md#analysis: n ≤ 32)."""


def _as_points(points) -> np.ndarray:
    x = np.asarray(points, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or x.shape[0] == 0:
        raise ValueError(f"points must be a non-empty (n_periods, n_states) array; got shape "
                         f"{np.shape(points)}")
    return x


def attractor_size(points, *, magnitude_floor: float = 1.0e-2,
                   absolute_floor: float = 1.0e-12) -> float:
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
    finite = x[np.all(np.isfinite(x), axis=1)]
    if finite.size == 0:
        return float("nan")
    spread = float(np.max(np.ptp(finite, axis=0)))
    magnitude = float(np.max(np.abs(finite)))
    return max(spread, magnitude_floor * magnitude, absolute_floor)


def point_tolerance(points, rel_tol: float, *, scale: float | None = None,
                    magnitude_floor: float = 1.0e-2) -> float:
    """Absolute tolerance ``rel_tol × size`` (size from :func:`attractor_size` unless
    ``scale`` is given, e.g. the range of the continuous trajectory)."""
    if not (np.isfinite(rel_tol) and rel_tol > 0):
        raise ValueError(f"rel_tol must be a positive finite number; got {rel_tol!r}")
    if scale is not None and not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive finite number; got {scale!r}")
    size = scale if scale is not None else attractor_size(points, magnitude_floor=magnitude_floor)
    return rel_tol * size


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
    x = _as_points(points)
    if max_period < 1:
        raise ValueError(f"max_period must be >= 1; got {max_period!r}")
    if not np.all(np.isfinite(x)):
        return 0
    tol = point_tolerance(x, rel_tol, scale=scale, magnitude_floor=magnitude_floor)
    n_points = x.shape[0]
    for n in range(1, min(max_period, n_points // 2) + 1):
        # the first pair rejects most n of a non-periodic record at once
        if np.all(np.abs(x[n] - x[0]) <= tol) and np.all(np.abs(x[n:] - x[:-n]) <= tol):
            return n
    return 0


def count_distinct(points, rel_tol: float = 1.0e-3, *, scale: float | None = None,
                   magnitude_floor: float = 1.0e-2) -> int:
    """Number of distinct Poincaré points: greedy clusters of points that agree with the
    cluster's first point within ``rel_tol × size`` in every state (max-norm).

    For a period-n orbit this is n; for quasi-periodic or chaotic orbits it grows with
    the number of recorded points.  Non-finite points are ignored.
    """
    x = _as_points(points)
    x = x[np.all(np.isfinite(x), axis=1)]
    if x.shape[0] == 0:
        return 0
    tol = point_tolerance(x, rel_tol, scale=scale, magnitude_floor=magnitude_floor)
    if x.shape[0] > _PAIRWISE_MAX:  # long records: one pass per cluster
        remaining = x
        count = 0
        while remaining.shape[0]:
            same = np.all(np.abs(remaining - remaining[0]) <= tol, axis=1)
            remaining = remaining[~same]
            count += 1
        return count
    # the same greedy clusters from the pairwise table (a stored record: ~10x faster)
    same = np.ones((x.shape[0], x.shape[0]), dtype=bool)
    for k in range(x.shape[1]):   # per state: a reduction over a short last axis is slow
        same &= np.abs(x[:, None, k] - x[None, :, k]) <= tol
    remaining = np.ones(x.shape[0], dtype=bool)
    count = 0
    for i in range(x.shape[0]):
        if remaining[i]:
            remaining &= ~same[i]
            count += 1
    return count


_PAIRWISE_MAX = 2000
"""Longest record whose distinct points are counted from the pairwise table (memory N²)."""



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
    if not np.all(np.isfinite(x)) or detect_period(x, rel_tol, max_period, scale=scale,
                                                   magnitude_floor=magnitude_floor):
        return 0
    for n in range(2, min(max_period, x.shape[0] // 2) + 1):
        lo, hi = _phase_boxes(x, n)
        separated = ((hi[:, None, :] < lo[None, :, :]) | (hi[None, :, :] < lo[:, None, :])).any(-1)
        np.fill_diagonal(separated, True)
        if separated.all():
            return n
    return 0


def _phase_boxes(x: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Per phase i < n, the bounding box (min, max per state) of x[i], x[i + n], …"""
    full = (x.shape[0] // n) * n
    blocks = x[:full].reshape(-1, n, x.shape[1])
    lo, hi = blocks.min(axis=0), blocks.max(axis=0)
    rest = x[full:]   # the first len(rest) phases have one more point
    lo[:len(rest)] = np.minimum(lo[:len(rest)], rest)
    hi[:len(rest)] = np.maximum(hi[:len(rest)], rest)
    return lo, hi
