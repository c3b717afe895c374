"""Compiled loops of :mod:`geardyn.analysis.periodicity` (numba, cached, one thread).

Each loop is the definition of its test in :mod:`.periodicity` with the same
floating-point comparisons, so the integers are those of the plain definitions
(tests/analysis/test_periodicity.py).
"""

from __future__ import annotations

import numba as nb
import numpy as np

# as the kernel: no fastmath, so comparisons are exactly the definitions'; and the
# kernel's cache locator (content stamps), imported before any function is decorated
from ..dynamics.jit import _JIT


@nb.njit(**_JIT)
def finite_rows(x):
    """Mask of the rows whose every coordinate is finite."""
    ok = np.ones(x.shape[0], dtype=np.bool_)
    for k in range(x.shape[0]):
        for j in range(x.shape[1]):
            if not np.isfinite(x[k, j]):
                ok[k] = False
                break
    return ok


@nb.njit(**_JIT)
def all_finite(x):
    for k in range(x.shape[0]):
        for j in range(x.shape[1]):
            if not np.isfinite(x[k, j]):
                return False
    return True


@nb.njit(**_JIT)
def spread_magnitude(x, rows):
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


@nb.njit(**_JIT)
def smallest_period(x, tol, n_max):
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


@nb.njit(**_JIT)
def greedy_leaders(x, rows, tol):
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


@nb.njit(**_JIT)
def phase_boxes(x, n, n_rows, lo, hi):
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
def boxes_disjoint(lo, hi, n):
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
def smallest_band_period(x, n_max):
    """Smallest n in [2, n_max] whose phase boxes are pairwise disjoint; 0 if none."""
    lo = np.empty((max(n_max, 1), x.shape[1]))
    hi = np.empty_like(lo)
    for n in range(2, n_max + 1):
        # boxes only grow with more points: an overlap of the first 4 cycles' boxes rejects n
        head = min(4 * n, x.shape[0])
        phase_boxes(x, n, head, lo, hi)
        if not boxes_disjoint(lo, hi, n):
            continue
        phase_boxes(x, n, x.shape[0], lo, hi)
        if boxes_disjoint(lo, hi, n):
            return n
    return 0
