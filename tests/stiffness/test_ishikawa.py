"""Ishikawa method (docs/model.md#mesh-stiffness) against its closed forms."""

import math

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.stiffness import ishikawa
from geardyn.stiffness.potential_energy import ToothProfile


@pytest.fixture(scope="module")
def pair():
    return GearPair.from_config(load_config())


def test_dangerous_section_iso_example(pair):
    # ISO 6336-3 30° tangent chord for z = 30, x = 0, h_fP = 1.25 m, ρ_fP = 0.38 m:
    # s_Fn/m ≈ 2.07 (the usual range 2.0-2.2 for z ≈ 30; YFa tables); the section lies
    # between root and pitch circles.
    t = pair.tooth("pinion")
    sec = ishikawa.dangerous_section(t)
    assert sec.chord / t.module == pytest.approx(2.066, abs=0.01)
    assert t.root_radius < sec.radius < t.pitch_radius
    # the fixed point solves θ = 2G/z tan θ − H
    m, z, a = t.module, t.teeth, t.pressure_angle
    g = 0.38 - 1.25
    e = math.pi * m / 4 - 1.25 * m * math.tan(a) - (1 - math.sin(a)) * 0.38 * m / math.cos(a)
    h = 2 / z * (math.pi / 2 - e / m) - math.pi / 3
    assert sec.theta == pytest.approx(2 * g / z * math.tan(sec.theta) - h, abs=1e-12)


def test_deflection_matches_closed_forms(pair):
    # Rectangle (0, h_r) of thickness S_f + trapezoid tapering to zero at h_i:
    #   bending  12 cos²β/(E B S_f³) [h_x h_r (h_x − h_r) + h_r³/3]
    #          + 12 cos²β U³/(E B S_f³) [2t − t²/2 − ln t − 3/2],  U = h_i − h_r, t = (h_i − h_x)/U
    #   shear    1.2 cos²β/(G B S_f) [h_r + U ln(1/t)]
    #   root     24 h_x² cos²β/(π E B S_f²)
    # (Ishikawa's formulas, as reproduced by Cai 1995; shear factor 1.2 here.)
    t_ = pair.tooth("pinion")
    E, nu, B = pair.youngs_modulus, pair.poisson_ratio, pair.face_width
    G = E / (2 * (1 + nu))
    sec = ishikawa.dangerous_section(t_)
    rf = t_.root_radius
    h_r, h_t = sec.radius - rf, t_.tip_radius - rf
    s_f, s_a = sec.chord, ishikawa.tip_thickness(t_)
    h_i = h_r + (h_t - h_r) * s_f / (s_f - s_a)
    rho = np.linspace(pair.xa, pair.xa + pair.ad, 7)
    beta = t_.load_angle(rho)
    xc, hc = ToothProfile.of(t_).contact_point(rho)
    h_x = xc - hc * np.tan(beta) - rf
    assert np.all(h_x > h_r)
    U = h_i - h_r
    tt = (h_i - h_x) / U
    c2 = np.cos(beta) ** 2
    bend = 12 * c2 / (E * B * s_f ** 3) * (h_x * h_r * (h_x - h_r) + h_r ** 3 / 3) \
        + 12 * c2 * U ** 3 / (E * B * s_f ** 3) * (2 * tt - tt ** 2 / 2 - np.log(tt) - 1.5)
    shear = 1.2 * c2 / (G * B * s_f) * (h_r + U * np.log(1 / tt))
    root = 24 * h_x ** 2 * c2 / (math.pi * E * B * s_f ** 2)
    num = ishikawa.tooth_deflection(t_, rho, face_width=B, youngs_modulus=E, poisson_ratio=nu)
    assert np.allclose(num, bend + shear + root, rtol=1e-10)


def test_mesh_curve_is_sum_of_pairs(pair):
    phi = np.array([0.1, 0.9])
    k = ishikawa.mesh_stiffness(pair, phi)
    k00 = ishikawa.pair_stiffness(pair, *pair.friction_arms(phi[:1], 0))
    k01 = ishikawa.pair_stiffness(pair, *pair.friction_arms(phi[:1], 1))
    assert k[0] == pytest.approx((k00 + k01)[0], rel=1e-12)      # double contact at 0.1
    assert k[1] == pytest.approx(ishikawa.pair_stiffness(pair, *pair.friction_arms(phi[1:], 0))[0], rel=1e-12)
