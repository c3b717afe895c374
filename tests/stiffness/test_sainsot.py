"""The Sainsot, Velex & Duverger (2004) fillet-foundation term: its definitions checked
against independent closed forms and an independent implementation (docs/stiffness-checks.md#the-sainsot-foundation-term)."""

import math

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.stiffness.potential_energy import (ToothProfile, load_line_arm,
                                                sainsot_polynomial, tooth_compliance)
from geardyn.stiffness.mesh import compute_mesh_stiffness, summary


def _pair(*overrides):
    return GearPair.from_config(load_config(None, list(overrides)))


@pytest.mark.parametrize("z", [17, 30, 100])
def test_root_half_angle_matches_trochoid_end(z):
    # Independent closed form: the fillet (trochoid of the rack-tip rounding, radius
    # ρ = c* m/(1 − sin α)) meets the root circle at the angle b1/r from the centre line,
    # b1 = π m/4 + h_a* m tan α + ρ cos α (the rounding centre's offset from the space
    # centre line: rack flank at h_a* m, then ρ cos α; the same constant b1 parametrises the
    # transition curve in ROSS's GearElementTVMS).  Sainsot's θ_f is that angle.
    alpha, c_star = math.radians(20.0), 0.25
    rho = c_star / (1.0 - math.sin(alpha))
    p = _pair(f"gear.teeth_pinion={z}", "gear.profile_shift_pinion=0.1" if z == 17 else
              "gear.profile_shift_pinion=0.0", "gear.dedendum_coefficient=1.25",
              f"gear.rack_tip_radius_coefficient={rho}")
    t = p.tooth("pinion")
    m = t.module
    b1 = math.pi * m / 4 + 1.0 * m * math.tan(alpha) + rho * m * math.cos(alpha)
    assert t.root_half_angle == pytest.approx(b1 / t.pitch_radius, rel=1e-12)


def test_rim_radius_is_the_bore_radius():
    # gear.bore_ratio = bore diameter / pitch diameter, so r_int = bore_ratio · r_pitch and
    # h_f = r_f / r_int = 3.06 for the default 30-tooth pinion (m = 3 mm, bore 27 mm).
    t = _pair().tooth("pinion")
    assert t.rim_radius == pytest.approx(0.5 * 0.3 * 90e-3, rel=1e-12)
    assert t.root_radius / t.rim_radius == pytest.approx(41.25 / 13.5, rel=1e-12)


def test_u_f_is_the_root_moment_arm():
    # u_f (to where the load line crosses the centre line) makes F cos β · u_f the moment of
    # (F_b, F_a) = F (cos β, sin β) about the centre-line point on the root circle: this is
    # what the cos²β (u_f/S_f)² form of Sainsot's formula requires.  It lies below the
    # radial contact height x_c − r_f wherever β > 0.
    pair = _pair()
    t = pair.tooth("pinion")
    rho = np.linspace(pair.xa, pair.xa + pair.ad, 7)
    beta = t.load_angle(rho)
    xc, hc = ToothProfile.of(t).contact_point(rho)
    u = load_line_arm(xc, hc, beta, t.root_radius)
    moment = np.cos(beta) * (xc - t.root_radius) - np.sin(beta) * hc
    assert np.allclose(np.cos(beta) * u, moment, rtol=1e-12)
    assert np.all(u[beta > 0] < (xc - t.root_radius)[beta > 0])


def test_polynomials_inside_their_fitted_ranges():
    # Ranges of L*, M*, P*, Q* over Sainsot's fitted data as quoted (with the 2004 paper as
    # source) in ROSS's GearElementTVMS, which warns outside them: L* 6.82-6.94,
    # M* 1.08-3.29, P* 2.56-13.47, Q* 0.141-0.62.  The default bore (h_f ≈ 2.9-3.3) is
    # inside for all seven ISO gear sets; L* exceeds 6.94 by < 0.1 % for z ≥ 80.
    ranges = {"L": (6.82, 6.94 * 1.001), "M": (1.08, 3.29), "P": (2.56, 13.47),
              "Q": (0.141, 0.62)}
    for z, x in ((17, 0.1), (20, 0.0), (30, 0.0), (45, 0.0), (100, 0.0)):
        t = _pair(f"gear.teeth_pinion={z}", f"gear.profile_shift_pinion={x}",
                  "gear.teeth_gear=101").tooth("pinion")
        h_f = t.root_radius / t.rim_radius
        for name, (lo, hi) in ranges.items():
            assert lo <= sainsot_polynomial(name, h_f, t.root_half_angle) <= hi, (z, name)


def test_larger_bore_is_stiffer_as_in_the_fit():
    # The fit makes the body compliance grow with h_f = r_f/r_int for every θ_f (P*'s
    # B h_f² + E h_f terms dominate): Sainsot's body is clamped on its bore (rigid shaft),
    # so a larger bore brings the clamp closer to the teeth.  A free thin rim would do the
    # opposite; the formula does not model it.  Measured at the pitch point, default gear:
    # E B/k_f = 10.99 (bore 0.15), 5.07 (0.3), 3.83 (0.45), 3.35 (0.6), 3.10 (0.75).
    vals = []
    for bore in (0.15, 0.3, 0.45, 0.6, 0.75):
        pair = _pair(f"gear.bore_ratio={bore}")
        t = pair.tooth("pinion")
        f = tooth_compliance(t, np.array([pair.xp]), face_width=pair.face_width,
                             youngs_modulus=pair.youngs_modulus,
                             poisson_ratio=pair.poisson_ratio)["foundation"][0]
        vals.append(f * pair.youngs_modulus * pair.face_width)
    assert np.all(np.diff(vals) < 0)
    assert vals[1] == pytest.approx(5.07, abs=0.01)
    for theta in (0.03, 0.1, 0.18):
        p = [float(sainsot_polynomial("P", h, theta)) for h in (1.5, 2.0, 3.0, 4.0)]
        assert np.all(np.diff(p) > 0)


def test_against_ross_gear_element_tvms():
    # Independent implementation: ROSS (petrobras/ross) GearElementTVMS/Mesh doctest, two
    # 62-tooth gears, m = 2 mm, B = 20 mm, bore diameter 35 mm, α = 20°, E = 211 GPa,
    # G = 81.2 GPa, linear Hertz contact: maximum mesh stiffness 4.29787e8 N/m.  ROSS
    # integrates the trochoid fillet and uses the radial u_f = x_c − r_f (more compliant);
    # we omit the fillet (r_f > r_b here) and use the load-line u_f.  Measured: ours
    # 4.459e8 (+3.7 %); with ROSS's radial u_f 4.236e8 (−1.5 %).
    nu = 211e9 / (2 * 81.2e9) - 1.0
    cfg = load_config(None, ["gear.teeth_pinion=62", "gear.teeth_gear=62", "gear.module=0.002",
                             "gear.face_width=0.02", f"gear.bore_ratio={35 / 124}",
                             "material.youngs_modulus=2.11e+11", f"material.poisson_ratio={nu}",
                             "stiffness.contact_model=hertz_linear",
                             "stiffness.friction_coefficients=[]", "stiffness.positions=256"])
    k_max = summary(compute_mesh_stiffness(cfg))["k_double_max_N_per_m"]
    assert k_max == pytest.approx(4.29787e8, rel=0.06)
    assert k_max > 4.29787e8   # the load-line arm is shorter than the radial one


@pytest.mark.parametrize("z", [20, 30, 60, 100])
def test_bore_dependence_is_the_clamped_disc_torsion(z):
    # Independent closed form for a body clamped on its bore: an annulus r_int < r < r_f
    # twisted by T = F r_b has τ = T/(2π r² B) and r dψ/dr = τ/G, so the rim turns by
    # ψ = T (1/r_int² − 1/r_f²)/(4π G B) and the load point moves r_b ψ along the line of
    # action:  E B δ/F = 2(1+ν)/(4π) · r_b² (1/r_int² − 1/r_f²).
    # Sainsot's term changes with the bore as this wind-up does (measured: ratio of the
    # changes 0.95-1.06 for bore 0.2 → 0.3, 1.07-1.18 for 0.3 → 0.6; the remainder is the
    # local rim flexibility), which confirms the clamped-bore reading of the fit and makes
    # "larger bore = stiffer" its physics, not a bug.
    def both(bore):
        pair = _pair(f"gear.bore_ratio={bore}", f"gear.teeth_pinion={z}")
        t = pair.tooth("pinion")
        eb = pair.youngs_modulus * pair.face_width
        f = tooth_compliance(t, np.array([pair.xp]), face_width=pair.face_width,
                             youngs_modulus=eb / pair.face_width,
                             poisson_ratio=pair.poisson_ratio)["foundation"][0] * eb
        torsion = (2 * (1 + pair.poisson_ratio) / (4 * math.pi) * t.base_radius ** 2
                   * (1 / t.rim_radius ** 2 - 1 / t.root_radius ** 2))
        return f, torsion
    for small, large, lo, hi in ((0.2, 0.3, 0.9, 1.1), (0.3, 0.6, 1.0, 1.25)):
        (f1, t1), (f2, t2) = both(small), both(large)
        assert lo < (f1 - f2) / (t1 - t2) < hi
