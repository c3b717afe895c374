"""Hertz line contact of two elastic cylinders (docs/model.md#friction, paper eq. (24)-(25)).

Closed forms (Johnson, *Contact Mechanics*, 1985, §4.2; Hamrock, *Fundamentals of Fluid
Film Lubrication*, ch. 17), with the reduced modulus E' of the EHL literature
(Dowson & Higginson; Venner & Lubrecht):

    E' = 2 / [(1 - ν_s²)/E_s + (1 - ν_p²)/E_p]           (24)
    b  = sqrt(8 w R / (π E')),   p_h = 2 w / (π b)         (25)
    p(x) = p_h sqrt(1 - (x/b)²),  |x| ≤ b,

w being the normal load per unit face width (N/m) and R the reduced radius of curvature
(m).  Everything is in SI units.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConfigError


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ConfigError(f"parameter '{name}': value {value!r} is not allowed; expected a "
                          "finite value > 0")
    return value


def reduced_modulus(youngs_pinion: float, poisson_pinion: float,
                    youngs_gear: float | None = None, poisson_gear: float | None = None) -> float:
    """E' (Pa), eq. (24); the gear defaults to the pinion's material."""
    e_s = _positive("youngs_modulus", youngs_pinion)
    e_p = e_s if youngs_gear is None else _positive("youngs_modulus_gear", youngs_gear)
    nu_p = poisson_pinion if poisson_gear is None else poisson_gear
    return 2.0 / ((1.0 - poisson_pinion ** 2) / e_s + (1.0 - nu_p ** 2) / e_p)


def half_width(load_per_width: float, radius: float, reduced_modulus: float) -> float:
    """Hertz half-width b = sqrt(8 w R / (π E')) (m), eq. (25)."""
    w = _positive("load_per_width", load_per_width)
    r = _positive("radius", radius)
    e = _positive("reduced_modulus", reduced_modulus)
    return math.sqrt(8.0 * w * r / (math.pi * e))


def max_pressure(load_per_width: float, radius: float, reduced_modulus: float) -> float:
    """Hertz maximum pressure p_h = 2 w / (π b) = sqrt(w E' / (2 π R)) (Pa), eq. (25)."""
    return 2.0 * load_per_width / (math.pi * half_width(load_per_width, radius, reduced_modulus))


def load_for_pressure(pressure: float, radius: float, reduced_modulus: float) -> float:
    """Inverse of :func:`max_pressure`: w = 2 π R p_h² / E' (N/m)."""
    p = _positive("hertz_pressure", pressure)
    return 2.0 * math.pi * _positive("radius", radius) * p * p / _positive("reduced_modulus",
                                                                          reduced_modulus)


def pressure_profile(x, half_width_m: float, max_pressure_pa: float):
    """Hertz pressure p(x) = p_h sqrt(1 - (x/b)²) inside |x| < b, 0 outside (Pa)."""
    xi = np.asarray(x, dtype=float) / half_width_m
    return max_pressure_pa * np.sqrt(np.clip(1.0 - xi * xi, 0.0, None))
