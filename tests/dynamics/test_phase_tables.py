"""Phase tables: the splines kept by content between models serve the same bits and never
a stale table."""
import dataclasses

import numpy as np

from geardyn.dynamics import tables


def _table_model(model, wave):
    """The conftest model with an interpolated (ltca_table) stiffness of samples ``wave``."""
    return dataclasses.replace(model, stiffness_source="ltca_table", stiffness_table=tuple(wave))


def test_cached_splines_give_the_bits_of_fresh_ones(model):
    phi = np.linspace(0.0, 1.0, 257)[:-1]
    wave = 1.0 + 0.2 * np.cos(2 * np.pi * np.arange(64) / 64)
    m = _table_model(model, wave)
    first = tables.stiffness(m, phi)
    again = tables.stiffness(m.with_scalar("omega", 2.3), phi)   # served from the cache
    fresh = tables.stiffness(m, phi, cache={})                    # built anew
    assert np.array_equal(first, again) and np.array_equal(first, fresh)
    # the interpolant reproduces its samples away from breakpoints (a cubic spline does)
    grid = np.arange(64) / 64
    inside = np.min(np.abs(grid[:, None] - m.pair.breakpoint_phases()[None, :]), axis=1) > 0.02
    np.testing.assert_allclose(tables.stiffness(m, grid[inside]), wave[inside], rtol=1e-12)


def test_a_changed_table_is_not_served_from_the_cache(model):
    phi = np.linspace(0.0, 1.0, 101)[:-1]
    wave = 1.0 + 0.2 * np.cos(2 * np.pi * np.arange(64) / 64)
    a = tables.stiffness(_table_model(model, wave), phi)
    b = tables.stiffness(_table_model(model, 2.0 * wave), phi)
    np.testing.assert_allclose(b, 2.0 * a, rtol=1e-12)   # linear in the samples
