"""Hertz, Xu, Benedict–Kelley, rheology: closed forms and hand-computed values."""

import math

import numpy as np
import pytest

from geardyn.errors import ConfigError
from geardyn.friction import hertz
from geardyn.friction.empirical import benedict_kelley_friction, xu_friction
from geardyn.friction.ehl import elastic_kernel
from geardyn.friction.rheology import Lubricant, eyring_shear_stress

E, NU = 2.06e11, 0.3
E_RED = 2.0 / (2.0 * (1.0 - NU ** 2) / E)       # identical materials: E' = E/(1 − ν²)


def test_reduced_modulus_identical_materials():
    # eq. (24) with E_s = E_p, ν_s = ν_p reduces to E/(1 − ν²) exactly
    assert hertz.reduced_modulus(E, NU) == pytest.approx(E / (1 - NU ** 2), rel=1e-14)


def test_hertz_half_width_and_pressure_closed_forms():
    w, r = 1.5e5, 0.00923
    b = hertz.half_width(w, r, E_RED)
    ph = hertz.max_pressure(w, r, E_RED)
    # b = sqrt(8 w R/(π E')), p_h = sqrt(w E'/(2 π R)) (Johnson 1985, eq. 4.43 with E* = E'/2)
    assert b == pytest.approx(math.sqrt(8 * w * r / (math.pi * E_RED)), rel=1e-14)
    assert ph == pytest.approx(math.sqrt(w * E_RED / (2 * math.pi * r)), rel=1e-14)
    # the semi-elliptic profile carries the load: ∫ p dx = π b p_h / 2 = w
    x = np.linspace(-b, b, 200001)
    assert np.trapezoid(hertz.pressure_profile(x, b, ph), x) == pytest.approx(w, rel=1e-6)
    assert hertz.load_for_pressure(ph, r, E_RED) == pytest.approx(w, rel=1e-12)


@pytest.mark.parametrize("name,args", [("load_per_width", (-1.0, 0.01, E_RED)),
                                       ("radius", (1e5, 0.0, E_RED)),
                                       ("reduced_modulus", (1e5, 0.01, -2.0))])
def test_hertz_rejects_non_positive_input(name, args):
    with pytest.raises(ConfigError, match=name):
        hertz.half_width(*args)


def test_elastic_kernel_gives_flat_film_under_hertz_pressure():
    # (1/π) ∫ sqrt(1 − s²) ln|X − s| ds = X²/2 + const for |X| ≤ 1 (Johnson 1985, §2.8):
    # with the Hertz pressure the film H = H0 + X²/2 − (1/π) K P is flat in the contact.
    x = np.linspace(-2.0, 2.0, 801)
    p = np.sqrt(np.clip(1 - x ** 2, 0, None))
    h = 0.5 * x ** 2 - elastic_kernel(x) @ p / math.pi
    inside = np.abs(x) < 0.95
    assert np.ptp(h[inside]) < 2e-3            # vs the X²/2 = 0.45 variation it cancels


def test_xu_hand_computed_point():
    # By hand from docs/model.md#friction with P_h = 0.76 GPa, S_r = 0.5, u = 2 m/s, ν0 = 27 cP, R = 9.23 mm:
    # f = −8.916465 − 0.354068·0.5·0.76·log10 27 + 2.812084 e^(−0.5·0.76·log10 27) + 0.620305
    lg = math.log10(27.0)
    f = -8.916465 - 0.354068 * 0.5 * 0.76 * lg + 2.812084 * math.exp(-0.5 * 0.76 * lg) + 0.620305
    expected = (math.exp(f) * 0.76 ** 1.03303 * 0.5 ** 1.036077 * 2.0 ** -0.100601
                * 27.0 ** 0.752755 * 0.00923 ** -0.390958)
    got = xu_friction(0.5, 0.76e9, 2.0, 0.027, 0.00923)
    assert got == pytest.approx(expected, rel=1e-12)
    assert 0.02 < got < 0.04                     # the level Xu et al. report for gear oils
    assert xu_friction(0.0, 0.76e9, 2.0, 0.027, 0.00923) == 0.0   # b3 > 0: μ → 0


def test_benedict_kelley_hand_computed_point():
    # μ = 0.0127 log10(29.66 · 150 N/mm / (0.027 · 1 · 4²)) = 0.0127 · 4.0125 (docs/model.md#friction reading)
    expected = 0.0127 * math.log10(29.66 * 150.0 / (0.027 * 1.0 * 16.0))
    assert benedict_kelley_friction(1.5e5, 1.0, 4.0, 0.027) == pytest.approx(expected, rel=1e-12)
    assert np.isnan(benedict_kelley_friction(1.5e5, 0.0, 4.0, 0.027))   # outside its range


def test_roelands_index_and_low_pressure_slopes():
    lub = Lubricant()
    # z = α p_r/(ln η0 + 9.67) = 2.2e-8 · 1.96e8/(ln 0.027 + 9.67) = 0.7115
    assert lub.z == pytest.approx(2.2e-8 * 1.96e8 / (math.log(0.027) + 9.67), rel=1e-12)
    for model, slope in (("roelands", 2.2e-8), ("barus", 2.2e-8), ("cameron", 16 * 2.2e-8 / 15)):
        _, d = Lubricant(viscosity_model=model).log_viscosity_ratio(0.0)
        assert float(d) == pytest.approx(slope, rel=1e-12)       # d ln η/dp at p = 0


def test_viscosity_and_density_derivatives_match_finite_differences():
    p = np.array([1e7, 3e8, 1e9, 2.5e9])
    for model in ("roelands", "barus", "cameron"):
        lub = Lubricant(viscosity_model=model)
        f, d = lub.log_viscosity_ratio(p)
        fd = (lub.log_viscosity_ratio(p * (1 + 1e-7))[0] - f) / (p * 1e-7)
        assert np.allclose(d, fd, rtol=1e-5)
    rho, drho = Lubricant().density_ratio(p)
    fd = (Lubricant().density_ratio(p * (1 + 1e-7))[0] - rho) / (p * 1e-7)
    assert np.allclose(drho, fd, rtol=1e-5)
    # Dowson–Higginson tends to 1.34 ρ0 at infinite pressure; 1 at p = 0
    assert float(Lubricant().density_ratio(1e14)[0]) == pytest.approx(1.34, rel=1e-4)
    assert float(Lubricant().density_ratio(0.0)[0]) == 1.0


def test_eyring_isothermal_and_thermal():
    iso = Lubricant(temperature_viscosity_coefficient=0.0)
    eta, du, h = 1e4, 1.0, 3e-7
    # τ = τ0 asinh(η Δu/(h τ0)) (paper eq. (20))
    assert eyring_shear_stress(eta, du, h, iso) == pytest.approx(5e6 * math.asinh(eta * du / (h * 5e6)))
    hot = Lubricant()
    tau = float(eyring_shear_stress(eta, du, h, hot))
    # the root satisfies τ = τ0 asinh(η e^(−β τ Δu h/(12 k)) Δu/(h τ0)) and is below isothermal
    rhs = 5e6 * math.asinh(eta * math.exp(-0.0297 * tau * du * h / (12 * 0.13)) * du / (h * 5e6))
    assert tau == pytest.approx(rhs, rel=1e-9)
    assert tau < float(eyring_shear_stress(eta, du, h, iso))


def test_lubricant_rejects_impossible_data():
    with pytest.raises(ConfigError, match="lubricant.viscosity"):
        Lubricant(viscosity=-1.0)
    with pytest.raises(ConfigError, match="lubricant.viscosity_model"):
        Lubricant(viscosity_model="vogel")
