"""The diagnostic friction gain g (``friction.gain``, docs/model.md#friction-gain): g = 1 is
the model to the bit and leaves every integration's slice as it was; with Coulomb friction
g at μ0 is the model at μ0' = g μ0 exactly (μ0 enters the dynamics only through g μ_j,
:func:`geardyn.dynamics.phase_tables.friction_magnitudes`); the friction-dependent
stiffness stays at μ0; EHL friction is scaled by g."""
import dataclasses

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.dynamics import phase_tables as tables
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.slices import model_config
from geardyn.friction.stage import STAGE as FRICTION_TABLE

QUICK = ["dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=linear",
         "dynamics.transmission_error=[{amplitude: 8.0e-6}]"]
SOLVER = {**load_config()["solver"], "steps_per_period": 64, "transient_periods": 30,
          "recorded_periods": 16}


def _tables(model):
    return tables.build_tables(model, 64)[2]


def _assert_scaled(gained, plain, gain):
    """gained = gain x plain to the rounding of a product and of the two pairs' sum."""
    np.testing.assert_allclose(gained, gain * plain, rtol=1e-15,
                               atol=4e-15 * gain * np.abs(plain).max())


def test_gain_one_is_the_model_and_leaves_the_slices_as_they_were(model):
    config = load_config(overrides=QUICK)
    assert config["friction"]["gain"] == 1.0                       # the schema default
    assert "gain" not in model_config(config)["friction"]           # params, provenance
    assert "gain" not in FRICTION_TABLE.config(config)["friction"]  # the table's slice
    assert model_config(load_config(overrides=[*QUICK, "friction.gain=3"]))["friction"]["gain"] == 3.0
    gained = GearModel.from_config(load_config(overrides=[*QUICK, "friction.gain=1.0"]))
    assert gained.friction_gain == 1.0 and "friction_gain" not in gained.groups()
    assert np.array_equal(_tables(GearModel.from_config(config)), _tables(gained))
    # 1.0 x mu is mu in IEEE arithmetic: the model's own tables, whatever mu0 is
    for mu in (0.05, 0.09, 0.123456789):
        m = model.with_scalar("friction_coefficient", mu)
        assert np.array_equal(_tables(m), _tables(dataclasses.replace(m, friction_gain=1.0)))


@pytest.mark.parametrize("gain, mu0", [(2.0, 0.05), (4.0, 0.09), (3.0, 0.05)])
def test_coulomb_gain_is_the_model_at_the_scaled_coefficient(model, gain, mu0):
    # 2 x 0.05 and 4 x 0.09 are exact in binary; 3 x 0.05 is rounded once, and the model
    # at that rounded coefficient is the same computation
    gained = dataclasses.replace(model.with_scalar("friction_coefficient", mu0),
                                 friction_gain=gain)
    scaled = model.with_scalar("friction_coefficient", gain * mu0)
    assert np.array_equal(_tables(gained), _tables(scaled))
    assert not np.array_equal(_tables(gained), _tables(model.with_scalar("friction_coefficient", mu0)))
    integ = Integrator(SOLVER)
    a, b = (integ.run([m.with_scalar("omega", 2.4)], m.static_equilibrium()[None],
                      SOLVER["transient_periods"], SOLVER["recorded_periods"], lyapunov=True)
            for m in (gained, scaled))
    assert np.isfinite(a.lle).all()
    assert np.array_equal(a.poincare, b.poincare) and np.array_equal(a.lle, b.lle)
    assert gained.groups()["friction_gain"] == gain


def test_the_friction_dependent_stiffness_stays_at_mu0():
    config = load_config(overrides=["dynamics.mesh_stiffness.friction_dependent=true",
                                    "friction.coefficient=0.05"])
    plain = GearModel.from_config(config)
    gained = dataclasses.replace(plain, friction_gain=1.8)     # g mu0 = 0.09, in the table
    scaled = plain.with_scalar("friction_coefficient", 0.09)
    ta, tg, ts = _tables(plain), _tables(gained), _tables(scaled)
    k, s = tables.Q_STIFFNESS, tables.Q_FRICTION
    assert np.array_equal(tg[..., k], ta[..., k])          # the stiffness of mu0 = 0.05
    assert not np.array_equal(tg[..., k], ts[..., k])      # not that of 0.09 (Fig. 8b)
    _assert_scaled(tg[..., s], ta[..., s], 1.8)


def test_ehl_friction_is_scaled_by_the_gain():
    from geardyn.friction.table import build_friction_table

    from support.refusals import SMALL_EHL

    config = load_config(None, SMALL_EHL)
    base = GearModel.from_config(config, friction_table=build_friction_table(config, workers=1))
    ta, tg = _tables(base), _tables(dataclasses.replace(base, friction_gain=2.5))
    assert np.abs(ta[..., tables.Q_FRICTION]).max() > 0.01           # EHL mu ~ 0.04
    for q in (tables.Q_FRICTION, tables.Q_GAMMA):
        _assert_scaled(tg[..., q], ta[..., q], 2.5)
    for q in (tables.Q_STIFFNESS, tables.Q_BACKLASH, tables.Q_ERROR_ACCEL):
        assert np.array_equal(tg[..., q], ta[..., q])
