"""stiffness.fillet_foundation = sainsot_rim: Sainsot's fillet-foundation compliance minus
the closed-form torsional wind-up of the gear body (docs/stiffness.md#fillet-foundation, docs/stiffness-checks.md)."""

import json
import math

import numpy as np
import pytest

from geardyn.cli import main
from geardyn.config import load_config
from geardyn.errors import ConfigError
from geardyn.geometry import GearPair
from geardyn.stiffness.potential_energy import (ToothProfile, annulus_torsion_compliance,
                                                body_windup_compliance, load_line_arm,
                                                tooth_compliance)
from geardyn.stiffness.mesh import compute_mesh_stiffness, summary


def _pair(*overrides):
    return GearPair.from_config(load_config(None, list(overrides)))


def _kw(pair):
    return dict(face_width=pair.face_width, youngs_modulus=pair.youngs_modulus,
                poisson_ratio=pair.poisson_ratio)


@pytest.mark.parametrize("r_int, r_o", [(0.0135, 0.04125), (0.002, 0.05), (0.03, 0.031)])
def test_annulus_torsion_against_strain_energy_quadrature(r_int, r_o):
    # Independent computation: torque T on the annulus, τ(r) = T/(2π r² B); strain energy
    # U = ∫ τ²/(2G) 2π r B dr by Gauss-Legendre in log r (smooth integrand), and the rim
    # rotation ψ = ∫ τ/(G r) dr by the same rule.  Both must give 1/K_t = 2U/T² = ψ/T.
    G, B, T = 79.2e9, 0.03, 191.0
    g, w = np.polynomial.legendre.leggauss(60)
    s = np.log(r_int) + (np.log(r_o) - np.log(r_int)) * 0.5 * (g + 1.0)
    r = np.exp(s)
    jac = r * (np.log(r_o) - np.log(r_int)) * 0.5 * w       # dr = r ds
    tau = T / (2.0 * math.pi * r ** 2 * B)
    energy = np.sum(tau ** 2 / (2.0 * G) * 2.0 * math.pi * r * B * jac)
    psi = np.sum(tau / (G * r) * jac)
    closed = annulus_torsion_compliance(r_int, r_o, face_width=B, shear_modulus=G)
    assert 2.0 * energy / T ** 2 == pytest.approx(closed, rel=1e-12)
    assert psi / T == pytest.approx(closed, rel=1e-12)


def test_annulus_torsion_vanishing_ring_limit():
    # r_int → r_o: a ring of thickness t has 1/K_t → t/(2π G B r_o³) → 0.
    G, B, r_o = 79.2e9, 0.03, 0.04
    for t in (1e-3, 1e-5, 1e-7):
        c = annulus_torsion_compliance(r_o - t, r_o, face_width=B, shear_modulus=G)
        assert c == pytest.approx(t / (2.0 * math.pi * G * B * r_o ** 3), rel=2 * t / r_o)
    assert annulus_torsion_compliance(r_o, r_o, face_width=B, shear_modulus=G) == 0.0


@pytest.mark.parametrize("which", ["pinion", "gear"])
def test_windup_torque_is_the_moment_about_the_axis(which):
    # The resultant (F_b, F_a) = F(cos β + μλ sin β, sin β − μλ cos β) at β' crosses the
    # centre line at r_f + u_f(β'); its moment about the gear axis F'(r_f + u_f) cos β'
    # equals x_c F_b − h_c F_a = F (r_b + μλ ρ): the normal force has the arm r_b, the
    # friction force μλF along the profile the arm ρ (the friction arm of eq. (8)).
    pair = _pair()
    t = pair.tooth(which)
    prof = ToothProfile.of(t)
    lo = pair.xa if which == "pinion" else pair.xy - pair.xa - pair.ad
    rho = np.linspace(lo, lo + pair.ad, 9)
    beta = t.load_angle(rho)
    xc, hc = prof.contact_point(rho)
    for mu in (-0.3, -0.09, 0.0, 0.05, 0.3):
        cb, ca = np.cos(beta) + mu * np.sin(beta), np.sin(beta) - mu * np.cos(beta)
        beta_r = np.arctan2(ca, cb)
        arm = (t.root_radius + load_line_arm(xc, hc, beta_r, t.root_radius)) * np.cos(beta_r)
        assert np.allclose(np.sqrt(1 + mu ** 2) * arm, t.base_radius + mu * rho, rtol=1e-12)
        assert np.allclose(xc * cb - hc * ca, t.base_radius + mu * rho, rtol=1e-12)


def test_windup_default_pinion_pitch_point():
    # μ = 0: E B/k_w = 2(1+ν)/(4π) r_b² (1/r_int² − 1/r_f²) = 1.81 of Sainsot's 5.07
    # (docs/stiffness-checks.md#the-sainsot-foundation-term; 36 %).
    pair = _pair()
    t = pair.tooth("pinion")
    prof = ToothProfile.of(t)
    rho = np.array([pair.xp])
    beta = t.load_angle(rho)
    xc, hc = prof.contact_point(rho)
    eb = pair.youngs_modulus * pair.face_width
    w = body_windup_compliance(prof, beta, xc, hc, 0.0, **_kw(pair))[0] * eb
    assert w == pytest.approx(2 * 1.3 / (4 * math.pi) * t.base_radius ** 2
                              * (1 / t.rim_radius ** 2 - 1 / t.root_radius ** 2), rel=1e-12)
    assert w == pytest.approx(1.81, abs=0.005)


@pytest.mark.parametrize("which", ["pinion", "gear"])
@pytest.mark.parametrize("overrides", [[], ["gear.teeth_pinion=17", "gear.profile_shift_pinion=0.1",
                                            "gear.bore_ratio=0.45"], ["gear.teeth_gear=100"]])
def test_sainsot_rim_is_sainsot_minus_windup(which, overrides):
    # Independent closed form of the subtracted term: (r_b + μλρ)² (1/r_int² − 1/r_f²)
    # · 2(1+ν)/(4π E B); every other term unchanged.
    pair = _pair(*overrides)
    t = pair.tooth(which)
    lo = pair.xa if which == "pinion" else pair.xy - pair.xa - pair.ad
    rho = np.linspace(lo, lo + pair.ad, 7)
    mu = np.array([-0.09, -0.05, 0.0, 0.05, 0.09, 0.2, -0.2])
    full = tooth_compliance(t, rho, **_kw(pair), friction=mu, fillet_foundation="sainsot")
    rim = tooth_compliance(t, rho, **_kw(pair), friction=mu, fillet_foundation="sainsot_rim")
    flag = tooth_compliance(t, rho, **_kw(pair), friction=mu, fillet_foundation=True)
    nu = pair.poisson_ratio
    windup = ((t.base_radius + mu * rho) ** 2 * (1 / t.rim_radius ** 2 - 1 / t.root_radius ** 2)
              * 2 * (1 + nu) / (4 * math.pi * pair.youngs_modulus * pair.face_width))
    assert np.allclose(rim["foundation"], full["foundation"] - windup, rtol=1e-12, atol=0)
    assert np.allclose(rim["total"], full["total"] - windup, rtol=1e-12, atol=0)
    for key in ("bending", "shear", "axial"):
        assert np.array_equal(rim[key], full[key])
    assert np.array_equal(flag["total"], full["total"])
    assert np.all(rim["foundation"] > 0)


def test_guard_compliance_not_positive():
    # A small bore (h_f = 17.5, far above Sainsot's fitted range) makes the annulus wind-up
    # exceed the fit: with μ = 0 this happens below bore ratio ≈ 0.12 (z = 12), 0.096
    # (z = 17), 0.086 (z = 20), for 0.025-0.06 (z = 30); measured, docs/stiffness-checks.md#the-sainsot-foundation-term.
    cfg = ["gear.teeth_pinion=20", "gear.bore_ratio=0.05", "stiffness.positions=64",
           "stiffness.fillet_foundation=sainsot_rim"]
    with pytest.raises(ConfigError) as err:
        compute_mesh_stiffness(load_config(None, cfg))
    msg = str(err.value)
    assert "stiffness.fillet_foundation" in msg and "sainsot_rim" in msg and "0.05" in msg
    # the default Sainsot term is unaffected
    compute_mesh_stiffness(load_config(None, cfg[:-1]))


def test_guard_bore_outside_root_circle():
    # The schema admits bore ratios up to 0.9, which for z ≤ 22 puts the bore above the
    # root circle (r_f/r = 0.875 for z = 20): no annulus to wind up.  The geometry check
    # (GearPair.check, every foundation model) rejects it at load time; the stage's own
    # guard stays for pairs built without the check.
    with pytest.raises(ConfigError, match=r"gear\.bore_ratio.*0\.89"):
        load_config(None, ["gear.teeth_pinion=20", "gear.bore_ratio=0.89",
                           "stiffness.positions=64", "stiffness.fillet_foundation=sainsot_rim"])


def test_unknown_value_rejected():
    with pytest.raises(ConfigError, match="stiffness.fillet_foundation"):
        load_config(None, ["stiffness.fillet_foundation=rim"])
    with pytest.raises(ConfigError, match="stiffness.fillet_foundation"):
        tooth_compliance(_pair().tooth("pinion"), [0.02], face_width=0.03,
                         youngs_modulus=2.06e11, poisson_ratio=0.3, fillet_foundation="rim")


# docs/stiffness-checks.md#against-iso-6336-1 table: (set, ratio palmov sainsot, ratio palmov sainsot_rim), measured
ISO_SETS = [((17, 40, 0.001, 0.1, -0.1), 0.894, 1.088), ((20, 60, 0.002), 0.837, 1.016),
            ((30, 45, 0.003), 0.833, 1.014), ((25, 100, 0.005), 0.781, 0.944),
            ((40, 80, 0.008), 0.767, 0.930), ((60, 90, 0.004), 0.752, 0.913),
            ((100, 100, 0.002), 0.731, 0.887)]


@pytest.mark.parametrize("gear_set, sainsot, rim", ISO_SETS)
def test_mean_stiffness_against_iso_sainsot_rim(gear_set, sainsot, rim, iso_set_config):
    # K_m / (c_γα B) with Palmov contact: Sainsot 0.73-0.89 (3 of 7 sets within ±20 % of
    # ISO 6336-1), Sainsot minus the body wind-up 0.89-1.09 (all 7 within ±20 %; the
    # issue asks for ≥ 4).  The default's own ISO test is test_stage.py.
    a = summary(compute_mesh_stiffness(iso_set_config(*gear_set)))["k_mean_to_iso"]
    b = summary(compute_mesh_stiffness(iso_set_config(*gear_set, fillet_foundation="sainsot_rim")))["k_mean_to_iso"]
    assert a == pytest.approx(sainsot, abs=0.002)
    assert b == pytest.approx(rim, abs=0.002)
    assert 0.8 <= b <= 1.2
    assert b > a


def test_cli_json_sainsot_rim(capsys):
    # default gear, 64 positions: K_m/ISO 1.007 (128 positions: 1.003), sainsot 0.825
    assert main(["stiffness", "--set", "stiffness.fillet_foundation=sainsot_rim",
                 "--set", "stiffness.positions=64", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["k_mean_to_iso"] == pytest.approx(1.007, abs=0.002)
    assert out["k_single_min_N_per_m"] < out["k_mean_N_per_m"] < out["k_double_max_N_per_m"]
