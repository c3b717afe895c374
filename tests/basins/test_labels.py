"""geardyn.basins.labels on constructed Poincaré sequences and label images, whose
attractors, fractions and entropies are known by construction (Daza et al., Sci. Rep. 6
(2016) 31416, eqs. (3)-(5), for the entropies)."""

from __future__ import annotations

import numpy as np
import pytest

from geardyn.analysis.regimes import CHAOTIC, DIVERGED
from geardyn.basins.labels import (basin_entropy, basin_fractions, classify_sequences,
                                   match_attractors)

N = 64


def _periodic(points, jitter=0.0, shift=0):
    """A sequence cycling through ``points`` (n, d), started ``shift`` points in."""
    p = np.asarray(points, float)
    seq = np.array([p[(k + shift) % len(p)] for k in range(N)])
    return seq + jitter


def test_period_two_orbits_match_whatever_their_phase_and_a_small_offset():
    a = [[1.0, 0.0], [-1.0, 0.5]]
    b = [[0.2, 0.2], [0.4, -0.3]]
    seqs = np.array([_periodic(a), _periodic(a, shift=1), _periodic(a, jitter=1e-4),
                     _periodic(b), _periodic([[3.0, 3.0]])])
    regimes = classify_sequences(seqs)
    assert regimes.tolist() == [2, 2, 2, 2, 1]
    labels, table = match_attractors(seqs, regimes, match_tolerance=0.02)
    # size of a: range 2 → tol 0.04 ≫ 1e-4; b differs from a by O(1)
    assert labels.tolist() == [0, 0, 0, 1, 2]
    assert [t.name for t in table] == ["period_2", "period_2", "period_1"]


def test_offset_beyond_the_tolerance_is_another_attractor():
    a = [[1.0, 0.0], [-1.0, 0.5]]
    seqs = np.array([_periodic(a), _periodic(a, jitter=0.1)])   # 0.1 > 0.02 × size 2
    labels, table = match_attractors(seqs, classify_sequences(seqs), match_tolerance=0.02)
    assert labels.tolist() == [0, 1]


def test_non_periodic_and_diverged_get_one_label_per_kind():
    rng = np.random.default_rng(0)
    chaos = rng.uniform(-1, 1, size=(2, N, 2))
    fixed = _periodic([[0.5, 0.5]])
    seqs = np.array([chaos[0], fixed, chaos[1], fixed])
    regimes = classify_sequences(seqs, lle=np.array([0.3, -0.5, 0.3, -0.5]),
                                 diverged=np.array([False, False, False, True]))
    assert regimes.tolist() == [CHAOTIC, 1, CHAOTIC, DIVERGED]
    labels, table = match_attractors(seqs, regimes)
    assert labels.tolist() == [0, 1, 0, 2]
    assert [t.kind for t in table] == ["chaotic", "periodic", "diverged"]
    assert np.all(np.isnan(table[2].points))


def test_fractions_and_binomial_errors():
    labels = np.array([0] * 30 + [1] * 10)
    f, e = basin_fractions(labels, 3)
    assert f.tolist() == [0.75, 0.25, 0.0]
    np.testing.assert_allclose(e, np.sqrt(f * (1 - f) / 40), rtol=1e-15)


def test_entropy_of_one_basin_is_zero_and_of_a_fine_checkerboard_ln2():
    assert basin_entropy(np.zeros((10, 10), int), 5) == (0.0, 0.0, 4, 0)
    checker = np.indices((10, 10)).sum(axis=0) % 2
    s_b, s_bb, n, n_b = basin_entropy(checker, 2)
    # every 2 × 2 box holds two pixels of each label: S_i = ln 2
    assert (n, n_b) == (25, 25)
    assert s_b == pytest.approx(np.log(2), rel=1e-14)
    assert s_bb == pytest.approx(np.log(2), rel=1e-14)


def test_entropy_of_a_straight_boundary():
    img = np.zeros((10, 10), int)
    img[:, 7:] = 1          # boundary inside the right column of 5 × 5 boxes (3 + 2 pixels)
    s_b, s_bb, n, n_b = basin_entropy(img, 5)
    s_i = -(0.4 * np.log(0.4) + 0.6 * np.log(0.6))
    assert (n, n_b) == (4, 2)
    assert s_bb == pytest.approx(s_i, rel=1e-14) and s_b == pytest.approx(s_i / 2, rel=1e-14)
