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

The loops are compiled with numba (cached, single-threaded, strict IEEE): every comparison
is the floating-point operation of the definition (|x_a − x_b| ≤ tol, box bounds), so the
integers are those of the plain-numpy definitions (tests/analysis/test_periodicity.py).
"""

from __future__ import annotations

import operator

import numba as nb
import numpy as np

MAX_PERIOD = 32
"""Largest period the pipeline labels (docs/model.md#analysis: n ≤ 32)."""

_ABSOLUTE_FLOOR = 1.0e-12
"""Default last-resort floor of :func:`attractor_size` (units of the points)."""

# as the kernel (dynamics/jit.py): no fastmath, so comparisons are exactly the definitions'
_JIT = dict(nogil=True, cache=True, error_model="numpy")


def _as_points(points) -> np.ndarray:
    x = np.asarray(points, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or x.shape[0] == 0:
        raise ValueError(f"points must be a non-empty (n_periods, n_states) array; got shape "
                         f"{np.shape(points)}")
    return np.ascontiguousarray(x)   # one compiled specialisation


@nb.njit(**_JIT)
def _finite_rows(x):
    """Mask of the rows whose every coordinate is finite."""
    ok = np.ones(x.shape[0], dtype=np.bool_)
    for k in range(x.shape[0]):
        for j in range(x.shape[1]):
            if not np.isfinite(x[k, j]):
                ok[k] = False
                break
    return ok


@nb.njit(**_JIT)
def _all_finite(x):
    for k in range(x.shape[0]):
        for j in range(x.shape[1]):
            if not np.isfinite(x[k, j]):
                return False
    return True


@nb.njit(**_JIT)
def _spread_magnitude(x, rows):
    """Over the rows with ``rows[k]``: (max_j range_j, max |x|, number of such rows)."""
    n_states = x.shape[1]
    lo = np.empty(n_states)
    hi = np.empty(n_states)
    count = 0
    magnitude = 0.0
    for k in range(x.shape[0]):
        if not rows[k]:
            continue
        for j in range(n_states):
            v = x[k, j]
            if count == 0 or v < lo[j]:
                lo[j] = v
            if count == 0 or v > hi[j]:
                hi[j] = v
            if abs(v) > magnitude:
                magnitude = abs(v)
        count += 1
    spread = 0.0
    for j in range(n_states):
        if count and hi[j] - lo[j] > spread:
            spread = hi[j] - lo[j]
    return spread, magnitude, count


def _size(x: np.ndarray, rows: np.ndarray, magnitude_floor: float,
          absolute_floor: float) -> float:
    spread, magnitude, count = _spread_magnitude(x, rows)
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
    return _size(x, _finite_rows(x), magnitude_floor, absolute_floor)


def _tolerance(x, rows, rel_tol, scale, magnitude_floor) -> float:
    if not (np.isfinite(rel_tol) and rel_tol > 0):
        raise ValueError(f"rel_tol must be a positive finite number; got {rel_tol!r}")
    if scale is not None and not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive finite number; got {scale!r}")
    size = scale if scale is not None else _size(x, rows, magnitude_floor, _ABSOLUTE_FLOOR)
    return rel_tol * size


def point_tolerance(points, rel_tol: float, *, scale: float | None = None,
                    magnitude_floor: float = 1.0e-2) -> float:
    """Absolute tolerance ``rel_tol × size`` (size from :func:`attractor_size` unless
    ``scale`` is given, e.g. the range of the continuous trajectory)."""
    x = _as_points(points)
    return _tolerance(x, _finite_rows(x), rel_tol, scale, magnitude_floor)


@nb.njit(**_JIT)
def _smallest_period(x, tol, n_max):
    """Smallest n ≤ n_max with |x[k + n, j] − x[k, j]| ≤ tol for all k, j; 0 if none."""
    n_points, n_states = x.shape
    for n in range(1, n_max + 1):
        periodic = True
        for k in range(n_points - n):     # k = 0 rejects most n of a non-periodic record
            for j in range(n_states):
                if not abs(x[k + n, j] - x[k, j]) <= tol:
                    periodic = False
                    break
            if not periodic:
                break
        if periodic:
            return n
    return 0


def _period(x, rel_tol, max_period, scale, magnitude_floor) -> int:
    if max_period < 1:
        raise ValueError(f"max_period must be >= 1; got {max_period!r}")
    if not _all_finite(x):
        return 0
    tol = _tolerance(x, np.ones(x.shape[0], dtype=bool), rel_tol, scale, magnitude_floor)
    n_max = operator.index(min(max_period, x.shape[0] // 2))
    return int(_smallest_period(x, float(tol), n_max))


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


@nb.njit(**_JIT)
def _greedy_leaders(x, rows, tol):
    """Number of greedy cluster leaders among the rows with ``rows[k]``: in record order, a
    point leads a new cluster unless it is within tol (every state) of an earlier leader.

    Whether a point leads depends only on *whether* some earlier leader is that close, so
    leaders are looked up in buckets of the widest state (width ≥ tol, at most N buckets):
    a leader within tol lies at most 2 buckets away (1 plus round-off), and each candidate
    gets the exact test.
    """
    n_states = x.shape[1]
    key, lo, hi = 0, 0.0, 0.0
    first = True
    for j in range(n_states):
        jlo, jhi, seen = 0.0, 0.0, False
        for k in range(x.shape[0]):
            if rows[k]:
                v = x[k, j]
                if not seen or v < jlo:
                    jlo = v
                if not seen or v > jhi:
                    jhi = v
                seen = True
        if first or jhi - jlo > hi - lo:
            key, lo, hi, first = j, jlo, jhi, False
    n_rows = 0
    for k in range(x.shape[0]):
        n_rows += rows[k]
    width = max(tol, (hi - lo) / max(n_rows, 1))
    n_buckets = int((hi - lo) / width) + 1 if 0.0 < width < np.inf else 1
    head = np.full(n_buckets, -1, dtype=np.int64)   # newest leader of each bucket
    link = np.full(x.shape[0], -1, dtype=np.int64)  # next (older) leader of the same bucket
    count = 0
    for i in range(x.shape[0]):
        if not rows[i]:
            continue
        b = min(int((x[i, key] - lo) / width), n_buckets - 1) if n_buckets > 1 else 0
        clustered = False
        for c in range(max(b - 2, 0), min(b + 3, n_buckets)):
            leader = head[c]
            while leader >= 0 and not clustered:
                same = True
                for j in range(n_states):
                    if not abs(x[i, j] - x[leader, j]) <= tol:
                        same = False
                        break
                clustered = same
                leader = link[leader]
            if clustered:
                break
        if not clustered:
            link[i] = head[b]
            head[b] = i
            count += 1
    return count


def count_distinct(points, rel_tol: float = 1.0e-3, *, scale: float | None = None,
                   magnitude_floor: float = 1.0e-2) -> int:
    """Number of distinct Poincaré points: greedy clusters of points that agree with the
    cluster's first point within ``rel_tol × size`` in every state (max-norm).

    For a period-n orbit this is n; for quasi-periodic or chaotic orbits it grows with
    the number of recorded points.  Non-finite points are ignored.
    """
    x = _as_points(points)
    rows = _finite_rows(x)
    if not rows.any():
        return 0
    tol = _tolerance(x, rows, rel_tol, scale, magnitude_floor)
    return int(_greedy_leaders(x, rows, float(tol)))


@nb.njit(**_JIT)
def _phase_boxes(x, n, n_rows, lo, hi):
    """Bounding boxes (min, max per state) of the phases i < n of x[:n_rows], i.e. of
    x[i], x[i + n], … , into lo[:n], hi[:n]."""
    for i in range(n):
        for j in range(x.shape[1]):
            lo[i, j] = x[i, j]
            hi[i, j] = x[i, j]
    for k in range(n, n_rows):
        i = k % n
        for j in range(x.shape[1]):
            v = x[k, j]
            if v < lo[i, j]:
                lo[i, j] = v
            if v > hi[i, j]:
                hi[i, j] = v


@nb.njit(**_JIT)
def _boxes_disjoint(lo, hi, n):
    """Every pair of the n boxes is separated in at least one state."""
    for a in range(n):
        for b in range(a + 1, n):
            separated = False
            for j in range(lo.shape[1]):
                if hi[a, j] < lo[b, j] or hi[b, j] < lo[a, j]:
                    separated = True
                    break
            if not separated:
                return False
    return True


@nb.njit(**_JIT)
def _smallest_band_period(x, n_max):
    """Smallest n in [2, n_max] whose phase boxes are pairwise disjoint; 0 if none."""
    lo = np.empty((max(n_max, 1), x.shape[1]))
    hi = np.empty_like(lo)
    for n in range(2, n_max + 1):
        # boxes only grow with more points: an overlap of the first 4 cycles' boxes rejects n
        head = min(4 * n, x.shape[0])
        _phase_boxes(x, n, head, lo, hi)
        if not _boxes_disjoint(lo, hi, n):
            continue
        _phase_boxes(x, n, x.shape[0], lo, hi)
        if _boxes_disjoint(lo, hi, n):
            return n
    return 0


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
    if not _all_finite(x) or _period(x, rel_tol, max_period, scale, magnitude_floor):
        return 0
    n_max = operator.index(min(max_period, x.shape[0] // 2))
    return int(_smallest_band_period(x, n_max))
