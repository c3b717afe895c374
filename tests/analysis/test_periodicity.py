"""Period detection on constructed period-n sequences (expected periods by construction), and
the compiled functions against plain-numpy definitions written here."""

import numpy as np
import pytest

from geardyn.analysis.periodicity import (attractor_size, band_period, count_distinct,
                                          detect_period)
from geardyn.analysis.reference_systems import logistic_orbit

REL_TOL = 1.0e-3


def periodic_points(n, n_points=200, n_states=4, seed=0):
    """Period-n sequence of random points spanning [0, 1] in every state (so the
    attractor size is 1 up to the noise added later)."""
    rng = np.random.default_rng(seed)
    cycle = rng.uniform(0.0, 1.0, size=(n, n_states))
    if n >= 2:
        cycle[0], cycle[1] = 0.0, 1.0          # range exactly 1 in every state
    reps = -(-n_points // n)
    return np.tile(cycle, (reps, 1))[:n_points]


@pytest.mark.parametrize("n", [2, 3, 5, 7, 16, 32])
def test_exact_period_n_is_found(n):
    # By construction the sequence repeats after n and after no smaller shift.
    assert detect_period(periodic_points(n), REL_TOL) == n
    assert count_distinct(periodic_points(n), REL_TOL) == n


@pytest.mark.parametrize("n", [1, 2, 3, 6, 13, 32])
def test_period_with_noise_inside_the_tolerance(n):
    # Uniform noise of half-width 0.45 tol: any two copies of a point differ by at most
    # 0.9 tol (< tol), so period n must still be found.  Scale 1 = the constructed size.
    x = periodic_points(n)
    rng = np.random.default_rng(1)
    tol = REL_TOL * 1.0
    noisy = x + rng.uniform(-0.45 * tol, 0.45 * tol, size=x.shape)
    assert detect_period(noisy, REL_TOL, scale=1.0) == n
    if n >= 2:   # attractor_size from the points themselves: range 1 ± 0.9 tol
        assert detect_period(noisy, REL_TOL) == n


def test_noise_beyond_the_tolerance_is_not_periodic():
    # Noise of half-width 1.5 tol: over 200 points some pair of copies differs by more
    # than tol (probability of the contrary is negligible), so no period is claimed.
    x = periodic_points(4)
    rng = np.random.default_rng(2)
    noisy = x + rng.uniform(-1.5e-3, 1.5e-3, size=x.shape)
    assert detect_period(noisy, REL_TOL, scale=1.0) == 0


def test_near_period_doubling_is_period_two():
    # Two points 3 tol apart alternate: period 2, not 1 (a just-born period doubling).
    x = np.repeat([[0.5, 0.5]], 200, axis=0)
    x[1::2, 0] += 3.0e-3
    assert detect_period(x, REL_TOL, scale=1.0) == 2
    assert count_distinct(x, REL_TOL, scale=1.0) == 2


def test_fixed_point_uses_the_magnitude_floor():
    # A fixed point (range ~ round-off) gets size = 1e-2 × |x| (the floor), so jitter of
    # 1e-9 relative is inside rel_tol × size = 1e-5 × |x|.
    rng = np.random.default_rng(3)
    x = np.array([4.5, -0.2, 0.01]) * (1.0 + 1.0e-9 * rng.standard_normal((200, 3)))
    assert attractor_size(x) == pytest.approx(1.0e-2 * 4.5, rel=1e-6)
    assert detect_period(x, REL_TOL) == 1
    assert count_distinct(x, REL_TOL) == 1


def test_chaotic_sequence_has_no_period():
    # Logistic map r = 4 (chaotic, Ott 2002 §2.3): no recurrence within 1e-3 for all k.
    x = np.empty(300)
    x[0] = 0.3
    for i in range(1, 300):
        x[i] = 4.0 * x[i - 1] * (1.0 - x[i - 1])
    assert detect_period(x, REL_TOL) == 0
    assert count_distinct(x, REL_TOL) > 200


def test_period_above_max_period_is_zero():
    assert detect_period(periodic_points(40, n_points=400), REL_TOL, max_period=32) == 0
    assert detect_period(periodic_points(40, n_points=400), REL_TOL, max_period=40) == 40


def test_too_few_points_for_the_period():
    # Period 8 needs at least 16 points to be tested (each point compared once).
    assert detect_period(periodic_points(8, n_points=15), REL_TOL) == 0
    assert detect_period(periodic_points(8, n_points=16), REL_TOL) == 8


def test_non_finite_points_and_bad_arguments():
    x = periodic_points(2)
    x[10, 0] = np.nan
    assert detect_period(x, REL_TOL) == 0
    with pytest.raises(ValueError, match="rel_tol"):
        detect_period(periodic_points(2), -1.0)
    with pytest.raises(ValueError, match="max_period"):
        detect_period(periodic_points(2), REL_TOL, max_period=0)


# --- the compiled functions against the plain-numpy definitions --------------------------
# The references below are the obvious O(N²) definitions of docs/analysis.md, "Period-n
# detection", in numpy; the compiled functions must give the same integers (and the same
# size, to the bit: the same floating-point operations), not close ones.

def ref_size(x):
    x = x[np.all(np.isfinite(x), axis=1)]
    if x.size == 0:
        return float("nan")
    return max(float(np.max(np.ptp(x, axis=0))), 1.0e-2 * float(np.max(np.abs(x))), 1.0e-12)


def ref_period(x, rel_tol=REL_TOL, max_period=32):
    if not np.all(np.isfinite(x)):
        return 0
    tol = rel_tol * ref_size(x)
    for n in range(1, min(max_period, len(x) // 2) + 1):
        if np.all(np.abs(x[n:] - x[:-n]) <= tol):
            return n
    return 0


def ref_distinct(x, rel_tol=REL_TOL):
    x = x[np.all(np.isfinite(x), axis=1)]
    if len(x) == 0:
        return 0
    tol = rel_tol * ref_size(x)
    same = np.ones((len(x), len(x)), dtype=bool)
    for k in range(x.shape[1]):    # per state, to keep the table N² (not N² × states)
        same &= np.abs(x[:, None, k] - x[None, :, k]) <= tol
    left, count = np.ones(len(x), dtype=bool), 0
    for i in range(len(x)):        # greedy: the first point left leads the next cluster
        if left[i]:
            left &= ~same[i]
            count += 1
    return count


def ref_bands(x, rel_tol=REL_TOL, max_period=32):
    if not np.all(np.isfinite(x)) or ref_period(x, rel_tol, max_period):
        return 0
    for n in range(2, min(max_period, len(x) // 2) + 1):
        lo = np.array([x[i::n].min(axis=0) for i in range(n)])
        hi = np.array([x[i::n].max(axis=0) for i in range(n)])
        if all(np.any((hi[a] < lo[b]) | (hi[b] < lo[a]))
               for a in range(n) for b in range(a + 1, n)):
            return n
    return 0


def same_as_reference(x):
    x = np.asarray(x, dtype=float).reshape(len(x), -1)
    size, ref = attractor_size(x), ref_size(x)
    assert size == ref or (np.isnan(size) and np.isnan(ref))
    assert detect_period(x, REL_TOL) == ref_period(x)
    assert count_distinct(x, REL_TOL) == ref_distinct(x)
    assert band_period(x, rel_tol=REL_TOL) == ref_bands(x)
    return detect_period(x, REL_TOL), count_distinct(x, REL_TOL), band_period(x)


def random_cases():
    rng = np.random.default_rng(11)
    for n_points, n_states in [(1, 1), (2, 3), (7, 1), (200, 6), (200, 2), (1500, 6)]:
        yield rng.uniform(-1.0, 1.0, (n_points, n_states))
    # widest state not the first, and a constant state (one bucket in it)
    x = rng.standard_normal((300, 3)) * [1e-3, 5.0, 0.0]
    yield x
    # clusters of width ~ tol: many pairs near the tolerance, shuffled
    centres = rng.uniform(-1, 1, (40, 2))
    yield centres[rng.integers(0, 40, 600)] + 1e-3 * rng.uniform(-1, 1, (600, 2))
    # a lattice of spacing exactly tol (rel_tol 2^-10 of size 1, all exact in binary):
    # differences equal to tol must count as equal, one ulp more as different
    yield rng.integers(0, 1025, (800, 2)) * 2.0**-10


@pytest.mark.parametrize("x", list(random_cases()), ids=lambda x: f"{x.shape}")
def test_random_points_as_the_reference(x):
    same_as_reference(x)


def test_tolerance_edge_is_the_reference_comparison():
    # rel_tol 2^-10, size 1: |difference| = tol exactly is "the same" (≤), tol + ulp is not
    rel_tol = 2.0**-10
    base = np.tile([[0.0], [1.0]], (50, 1))
    on_edge = base + np.where(np.arange(100)[:, None] % 4 < 2, 0.0, rel_tol)
    assert detect_period(on_edge, rel_tol, scale=1.0) == 2
    assert count_distinct(on_edge, rel_tol, scale=1.0) == 2
    beyond = np.where(np.arange(100)[:, None] % 4 < 2, base, np.nextafter(on_edge, 2.0))
    assert detect_period(beyond, rel_tol, scale=1.0) == 4
    assert count_distinct(beyond, rel_tol, scale=1.0) == 4


@pytest.mark.parametrize("n", [2, 3, 5, 16, 31, 32])
@pytest.mark.parametrize("n_points", [200, 2000])
def test_periodic_points_as_the_reference(n, n_points):
    rng = np.random.default_rng(n)
    x = periodic_points(n, n_points, 6, seed=n)
    x = x + rng.uniform(-0.45e-3, 0.45e-3, x.shape)   # inside the tolerance (size 1, above)
    assert same_as_reference(x)[:2] == (n, n)


@pytest.mark.parametrize("r, bands", [(3.59, 2), (3.6, 2), (3.7, 0), (4.0, 0)])
def test_banded_logistic_chaos_as_the_reference(r, bands):
    # two bands below the band-merging point r = 3.67857 (Ott 2002, Fig. 2.11), one above
    for n_points in (200, 2000):
        x = logistic_orbit(r, 0.3, n_points)
        assert same_as_reference(x[:, None])[::2] == (0, bands)


def test_banded_skeleton_as_the_reference():
    # 7 disjoint band centres visited in turn, chaotic motion of width 0.2 inside each
    # (test_band_zero_one.py); plus a second state, and 5 bands of a 3-state skeleton
    j = np.arange(700)
    skeleton = np.array([0.0, 3.0, 1.0, 4.0, 1.5, 5.0, 2.0])
    x = skeleton[j % 7] + 0.2 * (logistic_orbit(4.0, 0.3, len(j)) - 0.5)
    y = np.column_stack([x, np.cos(j * np.sqrt(2.0))])
    assert same_as_reference(x[:, None])[::2] == (0, 7)
    assert same_as_reference(y)[::2] == (0, 7)
    rng = np.random.default_rng(4)
    z = rng.uniform(0, 10, (5, 3))[j[:600] % 5] + 1e-2 * rng.standard_normal((600, 3))
    same_as_reference(z)


def test_non_finite_points_as_the_reference():
    rng = np.random.default_rng(6)
    x = periodic_points(3, 200, 4, seed=6)
    x[[5, 77], 1] = np.nan
    x[120, 3] = np.inf
    assert same_as_reference(x) == (0, 3, 0)        # the finite rows still form 3 points
    y = rng.uniform(-1, 1, (300, 2))
    y[::7, 0] = -np.inf
    same_as_reference(y)
    assert np.isnan(attractor_size(np.full((10, 2), np.nan)))
    assert (detect_period(np.full((10, 2), np.nan)), count_distinct(np.full((10, 2), np.nan)),
            band_period(np.full((10, 2), np.nan))) == (0, 0, 0)


def test_degenerate_points_as_the_reference():
    # all at zero (the absolute floor), one point, a fixed point in 1-D input
    assert same_as_reference(np.zeros((50, 3))) == (1, 1, 0)
    assert same_as_reference(np.ones((1, 2)))[1] == 1
    assert detect_period(np.full(40, 2.5), REL_TOL) == 1
