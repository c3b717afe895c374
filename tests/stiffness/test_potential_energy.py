"""Potential-energy tooth compliance and contact laws (docs/model.md#mesh-stiffness)."""

import math

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.stiffness.contact import ContactLaw
from geardyn.stiffness.potential_energy import (ToothProfile, sainsot_polynomial,
                                                tooth_compliance)


@pytest.fixture(scope="module")
def pair():
    return GearPair.from_config(load_config())


def _kw(pair):
    return dict(face_width=pair.face_width, youngs_modulus=pair.youngs_modulus,
                poisson_ratio=pair.poisson_ratio)


def test_contact_point_matches_tian_closed_form(pair):
    # Tian (2004): with α1 the load angle and α2 the base half angle,
    # h = r_b[(α1+α2) cos α1 − sin α1], x = r_b[(α1+α2) sin α1 + cos α1].
    t = pair.tooth("pinion")
    rho = np.linspace(pair.xa, pair.xa + pair.ad, 9)
    a1, a2, rb = t.load_angle(rho), t.half_angle_base, t.base_radius
    x, h = ToothProfile.of(t).contact_point(rho)
    assert np.allclose(h, rb * ((a1 + a2) * np.cos(a1) - np.sin(a1)), rtol=1e-12)
    assert np.allclose(x, rb * ((a1 + a2) * np.sin(a1) + np.cos(a1)), rtol=1e-12)


def test_quadrature_converged(pair):
    # 40 Gauss nodes per segment against 400: the integrands are smooth.
    rho = np.linspace(pair.xa, pair.xa + pair.ad, 5)
    a = tooth_compliance(pair.tooth("gear"), rho, **_kw(pair), nodes=40)["total"]
    b = tooth_compliance(pair.tooth("gear"), rho, **_kw(pair), nodes=400)["total"]
    assert np.allclose(a, b, rtol=1e-8)


def test_rectangle_segment_closed_form(pair):
    # The straight part between root and base circle (r_f < r_b for z = 30 < 41.4): the
    # quadrature of that prismatic segment integrates (d − x)² exactly (closed form).
    t = pair.tooth("pinion")
    assert t.root_radius < t.base_radius
    prof = ToothProfile.of(t)
    x, h, w = prof.quadrature(np.array([0.0]), 40)
    seg = slice(0, 40)
    L = prof.base_x - prof.root_x
    assert w[0, seg].sum() == pytest.approx(L, rel=1e-12)
    # ∫_0^L (d − x)² dx with d measured from the segment end: (d³ − (d − L)³)/3
    d = prof.base_x + 1e-3 - prof.root_x
    num = np.sum(w[0, seg] * (prof.base_x + 1e-3 - x[0, seg]) ** 2)
    assert num == pytest.approx((d ** 3 - (d - L) ** 3) / 3.0, rel=1e-12)


def test_compliance_is_quadratic_in_friction(pair):
    # Every energy term is a quadratic form in (F_b, F_a), which are linear in μλ, so
    # 1/k(μ) is an exact quadratic: its third difference vanishes.
    rho = np.array([pair.xp - 2e-3, pair.xp + 2e-3])
    vals = [tooth_compliance(pair.tooth("pinion"), rho, **_kw(pair), friction=m,
                             fillet_foundation=False)["total"] for m in (0.0, 0.1, 0.2, 0.3)]
    third = vals[3] - 3 * vals[2] + 3 * vals[1] - vals[0]
    assert np.all(np.abs(third) < 1e-9 * vals[0])
    # friction towards the tip (μλ > 0, recess) adds bending compliance (docs/stiffness.md)
    assert np.all(vals[1] > vals[0])


def test_sainsot_polynomial_hand_value():
    # L*(h_f = 2, θ_f = 0.1) by hand: A/θ² + B h² + C h/θ + D/θ + E h + F
    hand = (-5.574e-5 / 0.01 - 1.9986e-3 * 4 - 2.3015e-4 * 20 + 4.7702e-3 * 10
            + 0.0271 * 2 + 6.8045)
    assert sainsot_polynomial("L", 2.0, 0.1) == pytest.approx(hand, rel=1e-14)


def test_single_pair_stiffness_order_of_magnitude(pair):
    # Maximum single-pair stiffness against ISO 6336-1 c' B = 13.41 · 30e6 = 4.02e8 N/m:
    # energy methods give the same order (within a factor 0.6 ... 1.2, docs/stiffness.md).
    rho_s = np.array([pair.xp])
    q = (tooth_compliance(pair.tooth("pinion"), rho_s, **_kw(pair))["total"]
         + tooth_compliance(pair.tooth("gear"), pair.xy - rho_s, **_kw(pair))["total"])
    k = 1.0 / (q[0] + 4 * (1 - 0.09) / (math.pi * pair.youngs_modulus * pair.face_width))
    assert 0.6 < k / 4.024e8 < 1.2


def test_contact_laws():
    e, nu, b = 2.06e11, 0.3, 0.03
    lin = ContactLaw("hertz_linear", youngs_modulus=e, poisson_ratio=nu, length=b)
    # k_h = π E B / (4 (1 − ν²)) (docs/model.md#mesh-stiffness)
    assert 1.0 / lin.derivative(1.0) == pytest.approx(math.pi * e * b / (4 * (1 - nu ** 2)), rel=1e-12)
    pal = ContactLaw("palmov", youngs_modulus=e, poisson_ratio=nu, length=b)
    f = 4500.0
    assert pal.approach(f) == pytest.approx(1.275 * f ** 0.9 / (e ** 0.9 * b ** 0.8), rel=1e-12)
    # non-linear: the tangent stiffness grows with load (exponent 0.9 < 1)
    assert 1 / pal.derivative(2 * f) > 1 / pal.derivative(f)


def test_weber_contact(pair):
    # Weber (1949) at the pitch point, by hand: C = 2(1−ν²)/(πEB), a_H² = 8FR(1−ν²)/(πEB),
    # δ = C F [ln(2h_s/a_H) + ln(2h_p/a_H) − ν/(1−ν)]; and the independent Palmov law
    # gives the same order (their K_m agree to 3 % for seven gear sets, docs/stiffness.md).
    from geardyn.stiffness.contact import WeberContact
    e, nu, b, f = pair.youngs_modulus, pair.poisson_ratio, pair.face_width, 4500.0
    rs, rp = pair.xp, pair.xy - pair.xp
    hs = ToothProfile.of(pair.tooth("pinion")).contact_point(np.array([rs]))[1][0]
    hp = ToothProfile.of(pair.tooth("gear")).contact_point(np.array([rp]))[1][0]
    r = rs * rp / (rs + rp)
    law = WeberContact(youngs_modulus=e, poisson_ratio=nu, length=b, h_pinion=hs, h_gear=hp,
                       radius=r)
    c = 2 * (1 - nu ** 2) / (math.pi * e * b)
    a_h = math.sqrt(8 * f * r * (1 - nu ** 2) / (math.pi * e * b))
    hand = c * f * (math.log(2 * hs / a_h) + math.log(2 * hp / a_h) - nu / (1 - nu))
    assert float(law.approach(f)) == pytest.approx(hand, rel=1e-12)
    # derivative by central difference
    d = (law.approach(f * (1 + 1e-6)) - law.approach(f * (1 - 1e-6))) / (2e-6 * f)
    assert float(law.derivative(f)) == pytest.approx(float(d), rel=1e-6)
    pal = ContactLaw("palmov", youngs_modulus=e, poisson_ratio=nu, length=b)
    assert 0.75 < float(law.derivative(f) / pal.derivative(f)) < 1.25
