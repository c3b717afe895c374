"""SI → dimensionless groups (eq. (37)) against hand calculation from docs/model.md#dynamics."""
import math

import numpy as np
import pytest

from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.phase_tables import build_tables, friction_terms, load_shares, step_grid


def test_groups_match_hand_calculation(model):
    pair = model.pair
    # discs of the pitch diameter with a 0.3 bore (docs/model.md#dynamics: solid ~1.50 kg, bore -9 %)
    r = 0.045
    m_s = 7850 * math.pi * r ** 2 * (1 - 0.09) * 0.03
    assert pair.mass_pinion == pytest.approx(m_s, rel=1e-12)
    assert pair.mass_pinion == pytest.approx(1.50 * 0.91, rel=0.01)
    i_s = 0.5 * m_s * r ** 2 * (1 + 0.09)
    m_es = i_s / (r * math.cos(math.radians(20))) ** 2
    r_p = 0.0675
    m_p = 7850 * math.pi * r_p ** 2 * 0.91 * 0.03
    m_ep = 0.5 * m_p * r_p ** 2 * 1.09 / (r_p * math.cos(math.radians(20))) ** 2
    m_e = m_es * m_ep / (m_es + m_ep)
    assert model.equivalent_mass == pytest.approx(m_e, rel=1e-12)
    omega_n = math.sqrt(6.0e8 / m_e)
    assert model.natural_frequency == pytest.approx(omega_n, rel=1e-12)
    torque = 1.0e5 / (5000 * 2 * math.pi / 60)       # 100 kW at 5000 r/min
    f_m = torque / (r * math.cos(math.radians(20)) * 6.0e8 * 1.0e-6)
    assert model.static_force == pytest.approx(f_m, rel=1e-12)
    # docs/model.md#dynamics: F_m ≈ 4.5 kN  →  F̄_m = F_m / (K_m b_c)
    assert torque / (r * math.cos(math.radians(20))) == pytest.approx(4.5e3, rel=0.01)
    assert model.mass_ratio_pinion == pytest.approx(m_e / m_s, rel=1e-12)
    assert model.support_pinion_y.stiffness == pytest.approx(5e8 / (m_s * omega_n ** 2), rel=1e-12)
    c = 2 * 0.05 * math.sqrt(5e8 * m_s)
    assert model.support_pinion_y.damping == pytest.approx(c / (m_s * omega_n), rel=1e-12)
    assert model.half_backlash == pytest.approx(40.0)
    assert model.mesh_damping == pytest.approx(0.05, rel=1e-12)  # equivalent-mass form of eq. (5)


def test_translational_damping_option(config):
    cfg = {**config, "dynamics": {**config["dynamics"], "mesh_damping_mass": "translational"}}
    m = GearModel.from_config(cfg)
    ms, mp = m.pair.mass_pinion, m.pair.mass_gear
    mt = ms * mp / (ms + mp)
    assert m.mesh_damping == pytest.approx(0.05 * math.sqrt(mt / m.equivalent_mass), rel=1e-12)


def test_grid_contains_breakpoints(model):
    bp = model.pair.breakpoint_phases()
    grid = step_grid(bp, 256)
    assert grid.size == 257
    for b in bp:
        assert np.min(np.abs(grid - b)) < 1e-15
    assert np.all(np.diff(grid) > 0)


def test_load_shares_sum_to_one_and_switch_at_contact_ratio(model):
    phi = np.linspace(0, 1, 1001, endpoint=False)
    c = load_shares(model, phi)
    assert np.allclose(c.sum(axis=0), 1.0, atol=1e-14)
    eps1 = model.pair.contact_ratio - 1.0
    assert np.all(c[1][phi < eps1 - 1e-9] > 0) and np.all(c[1][phi > eps1 + 1e-9] == 0)
    # the paper's linear factor: entering pair 1/3 at entry, 2/3 at the end of double contact
    assert c[0][0] == pytest.approx(1 / 3, abs=1e-12)


def test_friction_opposes_sliding(model):
    """Friction only dissipates: λ_j u_e,j ≥ 0 for every pair in contact (docs/model.md#dynamics: the
    friction power −Σ c_j μ0 λ_j u_e,j F_N is ≤ 0 whenever F_N ≥ 0)."""
    pair = model.pair
    phi = np.linspace(0, 1, 2001, endpoint=False)
    w_s = 100.0
    for j in range(pair.max_pairs):
        us, up = pair.surface_speeds(phi, j, w_s)
        inside = pair.in_contact(phi, j)
        lam = pair.direction(phi, j)
        assert np.all(lam[inside] * (us - up)[inside] >= -1e-12)
    # and the torsional friction term Γ is ≈ ±3 % of the mesh force at μ0 = 0.09 (docs/model.md#dynamics)
    gamma, s = friction_terms(model.with_scalar("friction_coefficient", 0.09), phi)
    assert 0.01 < np.max(np.abs(gamma)) < 0.08


def test_build_tables_shapes(model):
    grid, h, tab = build_tables(model, 128)
    assert tab.shape == (128, 3, 5)
    assert h.sum() == pytest.approx(2 * math.pi / model.omega, rel=1e-14)


def test_friction_dependent_stiffness_option():
    """dynamics.mesh_stiffness.friction_dependent: the LTCA stiffness at μ0 (Fig. 8b),
    linear in μ between the stage's coefficients; friction-free at μ0 = 0."""
    from geardyn.config import load_config
    from geardyn.dynamics.phase_tables import stiffness
    from geardyn.errors import ConfigError

    base = GearModel.from_config(load_config())
    dep = GearModel.from_config(load_config(overrides=[
        "dynamics.mesh_stiffness.friction_dependent=true"]))
    phi = np.linspace(0.0, 1.0, 64, endpoint=False)
    np.testing.assert_allclose(stiffness(dep.with_scalar("friction_coefficient", 0.0), phi),
                               stiffness(base, phi), rtol=1e-12)
    k05, k07, k09 = (stiffness(dep.with_scalar("friction_coefficient", m), phi)
                     for m in (0.05, 0.07, 0.09))
    np.testing.assert_allclose(k07, 0.5 * (k05 + k09), rtol=1e-12)   # linear in μ
    eps1 = dep.pair.contact_ratio - 1.0
    single = phi > eps1 + 0.01
    approach = single & (phi < dep.pair.pitch_phase(0) - 0.01)
    recess = single & (phi > dep.pair.pitch_phase(0) + 0.01)
    k0 = stiffness(base, phi)
    assert np.all(k09[approach] > k0[approach]) and np.all(k09[recess] < k0[recess])  # Fig. 8b
    with pytest.raises(ConfigError, match="friction_coefficients"):
        stiffness(dep.with_scalar("friction_coefficient", 0.5), phi)
    with pytest.raises(ConfigError, match="stiffness.friction_coefficients"):
        load_config(overrides=["dynamics.mesh_stiffness.friction_dependent=true",
                               "sweeps.s.parameter=friction_coefficient", "sweeps.s.start=0.0",
                               "sweeps.s.stop=0.5", "sweeps.s.points=3"])
