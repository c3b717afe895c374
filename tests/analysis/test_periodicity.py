"""Period detection on constructed period-n sequences (expected periods by construction)."""

import numpy as np
import pytest

from geardyn.analysis.periodicity import attractor_size, count_distinct, detect_period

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


def test_distinct_count_is_the_same_greedy_clustering_on_both_paths(monkeypatch):
    """The pairwise table (stored records) and the per-cluster pass (long records) give
    the same count: here 3 tight clusters plus 40 scattered points, shuffled."""
    from geardyn.analysis import periodicity

    rng = np.random.default_rng(5)
    centres = np.array([[0.0, 0.0], [1.0, 0.5], [-0.7, 0.9]])
    tight = centres[rng.integers(0, 3, 160)] + 1e-6 * rng.standard_normal((160, 2))
    x = rng.permutation(np.vstack([tight, rng.uniform(-1, 1, (40, 2))]))
    pairwise = periodicity.count_distinct(x)
    monkeypatch.setattr(periodicity, "_PAIRWISE_MAX", 10)
    assert periodicity.count_distinct(x) == pairwise
    assert 3 < pairwise <= 43      # the 3 clusters, plus scattered points not within tol
