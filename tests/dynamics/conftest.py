import pytest

from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel


@pytest.fixture(scope="module")
def config():
    """Schema defaults: the docs/model.md#dynamics default gear (30/45 teeth, m = 3 mm, b_h = 40 µm,
    supports 10 µm, ζ = 0.05), with docs/model.md#dynamics's quick reconstruction: one 5 µm STE harmonic, the analytic rectangular
    stiffness wave (k_d/k_s = 1.8, K_m = 6e8 N/m) and the paper's linear load sharing, so
    the kernel checks do not depend on the stiffness stage."""
    return load_config(overrides=["dynamics.mesh_stiffness.source=rectangular",
                                  "dynamics.load_sharing=linear",
                                  "dynamics.transmission_error=[{amplitude: 5.0e-6}]"])


@pytest.fixture(scope="module")
def model(config):
    return GearModel.from_config(config)
