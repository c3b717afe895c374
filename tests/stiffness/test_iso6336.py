"""ISO 6336-1 stiffness values against hand computation (docs/model.md#mesh-stiffness)."""

import math

import pytest

from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.stiffness.iso6336 import iso_stiffness


def _pair(*overrides):
    return GearPair.from_config(load_config(None, list(overrides)))


# Hand computation, C1..C9 of ISO 6336-1 Table 9:
#   q' = C1 + C2/z1 + C3/z2 + C4 x1 + C5 x1/z1 + C6 x2 + C7 x2/z2 + C8 x1² + C9 x2².
CASES = [
    # z1, z2, x1, x2, alpha, h_fP/m, q' written out term by term
    (30, 45, 0.0, 0.0, 20.0, 1.25, 0.04723 + 0.15551 / 30 + 0.25791 / 45),
    (17, 40, 0.1, -0.1, 20.0, 1.25,
     0.04723 + 0.15551 / 17 + 0.25791 / 40 - 0.00635 * 0.1 - 0.11654 * 0.1 / 17
     + 0.00193 * 0.1 + 0.24188 * 0.1 / 40 + 0.00529 * 0.01 + 0.00182 * 0.01),
    (25, 100, 0.3, 0.2, 22.5, 1.4,
     0.04723 + 0.15551 / 25 + 0.25791 / 100 - 0.00635 * 0.3 - 0.11654 * 0.3 / 25
     - 0.00193 * 0.2 - 0.24188 * 0.2 / 100 + 0.00529 * 0.09 + 0.00182 * 0.04),
]


@pytest.mark.parametrize("z1, z2, x1, x2, alpha, hf, q", CASES)
def test_iso_values_match_hand_computation(z1, z2, x1, x2, alpha, hf, q):
    p = _pair(f"gear.teeth_pinion={z1}", f"gear.teeth_gear={z2}",
              f"gear.profile_shift_pinion={x1}", f"gear.profile_shift_gear={x2}",
              f"gear.pressure_angle={alpha}", f"gear.dedendum_coefficient={hf}")
    iso = iso_stiffness(p)
    c_th = 1.0 / q
    c_b = (1.0 + 0.5 * (1.2 - hf)) * (1.0 - 0.02 * (20.0 - alpha))
    c_p = c_th * 0.8 * 1.0 * c_b                       # C_M = 0.8, C_R = 1, cos β = 1
    eps = p.contact_ratio
    c_ga = c_p * (0.75 * eps + 0.25) * (0.9 if eps < 1.2 else 1.0)
    assert iso.c_prime_th == pytest.approx(c_th, abs=1e-4)
    assert iso.c_prime == pytest.approx(c_p, abs=1e-4)
    assert iso.c_gamma_alpha == pytest.approx(c_ga, abs=1e-4)
    assert iso.k_mesh == pytest.approx(c_ga * 1e9 * p.face_width, rel=1e-12)  # 1 N/(mm µm) = 1e9 N/m²


def test_default_pair_numbers():
    # c'_th = 1/0.058145 = 17.1984; c' = 17.1984 · 0.8 · 0.975 = 13.4147; hand values.
    iso = iso_stiffness(_pair())
    assert iso.c_prime_th == pytest.approx(17.1984, abs=1e-4)
    assert iso.c_prime == pytest.approx(13.4147, abs=1e-4)


def test_low_load_correction():
    # ISO 6336-1: c' × (F_t K_A / b / 100)^0.25 below 100 N/mm; 50 N/mm on 30 mm -> 0.5^0.25
    p = _pair()
    low = iso_stiffness(p, tangential_load=50.0 * 30.0)
    high = iso_stiffness(p, tangential_load=200.0 * 30.0)
    assert low.c_prime == pytest.approx(high.c_prime * 0.5 ** 0.25, rel=1e-12)
    assert high.c_prime == pytest.approx(iso_stiffness(p).c_prime, rel=1e-12)
    assert math.isclose(high.load_factor, 1.0)
