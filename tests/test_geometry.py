"""Involute pair geometry (docs/model.md#geometry): hand formulas, mesh phases, feasibility errors."""

import math

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.errors import ConfigError
from geardyn.geometry import GearPair, involute


@pytest.fixture(scope="module")
def pair():
    return GearPair.from_config(load_config())


def test_default_radii_and_contact_ratio(pair):
    # Textbook formulas for m = 3 mm, z = 30/45, α = 20°, h_a* = 1, h_f* = 1.25 (docs/model.md#geometry).
    m, a = 3e-3, math.radians(20.0)
    assert pair.base_radius_pinion == pytest.approx(45e-3 * math.cos(a), rel=1e-12)
    assert pair.tip_radius_gear == pytest.approx(67.5e-3 + m, rel=1e-12)
    assert pair.root_radius_pinion == pytest.approx(45e-3 - 1.25 * m, rel=1e-12)
    # ε = [√(r_as² − r_bs²) + √(r_ap² − r_bp²) − a sin α] / (π m cos α), standard closed form
    rbs, rbp = 45e-3 * math.cos(a), 67.5e-3 * math.cos(a)
    eps = (math.sqrt(48e-3 ** 2 - rbs ** 2) + math.sqrt(70.5e-3 ** 2 - rbp ** 2)
           - 112.5e-3 * math.sin(a)) / (math.pi * m * math.cos(a))
    assert pair.contact_ratio == pytest.approx(eps, rel=1e-12)
    assert pair.contact_ratio == pytest.approx(1.6947, abs=1e-4)  # value quoted in docs/stiffness.md
    assert pair.max_pairs == 2


def test_profile_shift_centre_distance():
    # x_s + x_p = 0.5, z = 20/40: inv α_w = inv α + 2 tan α · 0.5/60 (zero backlash);
    # a = (r_s + r_p) cos α / cos α_w.  Reference α_w solved here by bisection.
    g = GearPair.from_config(load_config(None, ["gear.teeth_pinion=20", "gear.teeth_gear=40",
                                                "gear.profile_shift_pinion=0.3",
                                                "gear.profile_shift_gear=0.2"]))
    a = math.radians(20.0)
    target = involute(a) + 2.0 * math.tan(a) * 0.5 / 60.0
    lo, hi = a, 0.8
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if involute(mid) < target else (lo, mid)
    assert g.working_pressure_angle == pytest.approx(lo, abs=1e-12)
    assert g.centre_distance == pytest.approx(90e-3 * math.cos(a) / math.cos(lo), rel=1e-12)


def test_mesh_phase_functions(pair):
    phi = np.linspace(0.0, 0.999, 50)
    ls, lp = pair.friction_arms(phi, 0)
    assert np.allclose(ls + lp, pair.xy, rtol=0, atol=1e-15)        # eq. (8): L_s + L_p = XY
    assert np.allclose(ls[0], pair.xa, rtol=1e-14)                  # entry at A
    # pair 1 leaves at φ = ε − 1 (docs/model.md#geometry)
    eps1 = pair.contact_ratio - 1.0
    assert pair.in_contact(eps1 - 1e-9, 1) and not pair.in_contact(eps1 + 1e-9, 1)
    # λ flips at the pitch point XP
    pp = pair.pitch_phase(0)
    assert pair.direction(pp - 1e-6, 0) == -1 and pair.direction(pp + 1e-6, 0) == 1
    assert np.allclose(pair.breakpoint_phases(), sorted({0.0, eps1, pp}), atol=1e-14)


def test_tooth_geometry(pair):
    t = pair.tooth("pinion")
    # θ at the pitch circle = s / (2 r) with s = π m / 2 (x = 0)
    assert float(t.half_angle(t.pitch_radius)) == pytest.approx(math.pi / 60.0, rel=1e-12)
    # load angle at the pitch point: β = tan α − θ_b = tan α − π/(2z) − inv α = α − π/(2z)
    assert float(t.load_angle(pair.xp)) == pytest.approx(math.radians(20) - math.pi / 60, rel=1e-12)
    # root half angle: rack tip flat half width (hand value 0.99131 − 0.79824 = 0.19307 mm for m = 3 mm)
    a = math.radians(20)
    flat = 0.5 * (0.5 * math.pi * 3e-3 - 2 * 3.75e-3 * math.tan(a)) - 0.38 * 3e-3 * math.tan(math.pi / 4 - a / 2)
    assert flat == pytest.approx(0.19307e-3, rel=1e-4)
    assert t.root_half_angle == pytest.approx(math.pi / 30 - flat / 45e-3, rel=1e-12)
    torque, force = pair.operating_load(1e5, 5000.0)
    assert torque == pytest.approx(1e5 / (5000 * 2 * math.pi / 60), rel=1e-12)
    assert force == pytest.approx(torque / pair.base_radius_pinion, rel=1e-12)


@pytest.mark.parametrize("overrides, key", [
    (["gear.teeth_pinion=12"], "gear.teeth_pinion"),                              # undercut
    (["gear.teeth_pinion=20", "gear.profile_shift_pinion=0.9",
      "gear.addendum_coefficient=1.3"], "gear.profile_shift_pinion"),             # pointed tip
    (["gear.dedendum_coefficient=0.9"], "gear.dedendum_coefficient"),             # tip/root interference
    (["gear.addendum_coefficient=0.5"], "gear.addendum_coefficient"),             # ε < 1
    # z = 18, m = 3 mm: root radius 23.25 mm = 0.861 of the pitch radius < bore 0.88
    (["gear.teeth_pinion=18", "gear.bore_ratio=0.88"], "gear.bore_ratio"),      # bore outside root
])
def test_infeasible_geometry_names_the_key(overrides, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config(None, overrides)
