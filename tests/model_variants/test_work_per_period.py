"""The work balance of the model-variant study (``model_variants.study.work_per_period``,
docs/model_variants.md "Why friction barely matters here"): closed-form limits of the
three terms on the quick kernel model of tests/dynamics (rectangular stiffness, linear
load sharing, one STE harmonic)."""

import pytest

from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel
from geardyn.model_variants.study import work_per_period

SETS = ["dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=linear",
        "dynamics.transmission_error=[{amplitude: 5.0e-6}]", "solver.steps_per_period=128",
        "solver.transient_periods=200"]


def _work(*extra, omega=1.0):
    config = load_config(overrides=[*SETS, *extra])
    model = GearModel.from_config(config).with_scalar("omega", omega)
    return work_per_period(model, config["solver"], periods=10)


def test_without_friction_its_work_is_zero_and_damping_only_removes():
    w = _work("friction.coefficient=0.0")
    assert w["friction"] == 0.0                      # μ0 = 0: no friction force at all
    assert w["damping"] > 0.0                        # a positive-definite quadratic form


@pytest.mark.parametrize("sliding", ["rigid", "dynamic"])
def test_friction_work_is_dissipative_and_linear_in_the_coefficient(sliding):
    """At small μ0 the friction force is μ0 times a μ-independent sign and arm, and the
    orbit barely moves (docs: ≤ 1 % of the damping), so its work is ∝ μ0 within a few
    per cent; it removes energy (negative work on the vibration)."""
    small = _work("friction.coefficient=0.05", f"friction.sliding={sliding}")
    large = _work("friction.coefficient=0.09", f"friction.sliding={sliding}")
    assert small["friction"] < 0.0 and large["friction"] < 0.0
    assert large["friction"] / small["friction"] == pytest.approx(0.09 / 0.05, rel=0.1)
    assert abs(large["friction"]) < 0.05 * large["damping"]
