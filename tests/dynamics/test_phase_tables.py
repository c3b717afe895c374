"""Phase tables: the splines kept by content between models serve the same bits and never
a stale table."""
import dataclasses

import numpy as np

from geardyn.dynamics import phase_tables as tables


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


def _fresh(model, steps):
    """build_tables of one model without the memoised grid: expected values."""
    grid = tables.step_grid(model.pair.breakpoint_phases(), steps)
    tab = tables.phase_quantities(model, tables.node_phases(grid))
    return grid, np.diff(grid) * (2.0 * np.pi / model.omega), tab


def _assert_batch_is_per_model(models, steps=64):
    grid, h, tab = tables.batch_tables(models, steps)
    assert tab.shape == (len(models), steps, 3, tables.N_QUANTITIES)
    for b, m in enumerate(models):
        g, hb, tb = _fresh(m, steps)
        assert np.array_equal(grid, g) and np.array_equal(h[b], hb)
        assert np.array_equal(tab[b], tb), f"model {b}"


def test_a_batch_of_speeds_shares_all_but_the_speed_columns(model):
    # Ω values share the ω-free columns; a μ0 change in between forces a full build
    models = [model.with_scalar("omega", w) for w in (0.7, 1.3, 2.9)]
    models += [models[0].with_scalar("friction_coefficient", 0.08),
               models[1].with_scalar("omega", 3.1)]
    _assert_batch_is_per_model(models)
    _, _, tab = tables.batch_tables(models, 64)
    # ē″ ∝ Ω² (eq. (33)): the shared table's column was recomputed per value
    np.testing.assert_allclose(tab[1, ..., tables.Q_ERROR_ACCEL],
                               tab[0, ..., tables.Q_ERROR_ACCEL] * (1.3 / 0.7) ** 2, rtol=1e-12)


def test_a_batch_of_speeds_with_ehl_friction_reads_the_table_per_speed():
    from geardyn.config import load_config
    from geardyn.dynamics.parameters import GearModel
    from geardyn.friction.table import build_friction_table

    from support.refusals import SMALL_EHL

    config = load_config(None, SMALL_EHL)
    base = GearModel.from_config(config, friction_table=build_friction_table(config, workers=1))
    models = [base.with_scalar("omega", w) for w in (0.6, 1.9, 3.2)]
    _assert_batch_is_per_model(models)
    _, _, tab = tables.batch_tables(models, 64)
    # the EHL μ depends on the entrainment speed, so S differs between speeds
    assert not np.array_equal(tab[0, ..., tables.Q_FRICTION], tab[2, ..., tables.Q_FRICTION])


def test_a_batch_of_other_swept_scalars_equals_per_model_builds(model):
    # each sweepable scalar (geardyn.sweepable) and a fractal backlash, mixed in one batch
    sweeps = {"half_backlash": (2e-5, 4e-5, 6e-5), "friction_coefficient": (0.0, 0.05, 0.09),
              "mesh_damping_ratio": (0.03, 0.08), "ste_amplitude": (2e-6, 8e-6)}
    for name, values in sweeps.items():
        _assert_batch_is_per_model([model.with_scalar(name, v) for v in values])
    from geardyn.config import load_config
    from geardyn.dynamics.parameters import GearModel

    fractal = GearModel.from_config(load_config(overrides=[
        "dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=linear",
        "backlash.model=fractal"]))
    _assert_batch_is_per_model([fractal.with_scalar("half_backlash", v) for v in (2e-5, 5e-5)]
                               + [fractal.with_scalar("omega", 1.7)])
