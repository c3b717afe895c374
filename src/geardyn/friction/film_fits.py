"""Closed-form film-thickness fits for line contact (docs/model.md#friction), the EHL solver's check.

* Moes (1992) / Venner (1991) central film thickness with the sum speed u_r = u_s + u_p:
  2U = η0 u_r / (E' R),  M = (w / (E' R)) (2U)^(-1/2),  L = α E' (2U)^(1/4),
  H_RI = 3/M, H_EI = 2.621 M^(-1/5), H_RP = 1.287 L^(2/3), H_EP = 1.311 M^(-1/8) L^(3/4),
  s = (7 + 8 exp(−2 H_EI/H_RI))/5,
  H_c = [(H_RI^(7/3) + H_EI^(7/3))^(3s/7) + (H_RP^(−7/2) + H_EP^(−7/2))^(−2s/7)]^(1/s),
  h_c = R H_c (2U)^(1/2).
  (Venner & Lubrecht, *Multilevel Methods in Lubrication*, 2000, eq. (8.1)-(8.6).)
* Dowson & Toyoda (1979): H_c = 3.06 U^0.69 G^0.56 W^−0.10 with the mean speed,
  U = η0 u_sp/(E' R), G = α E', W = w/(E' R); h_c = R H_c (Hamrock, *Fundamentals of
  Fluid Film Lubrication*, eq. (21.xx)).
Inputs SI: w (N/m), R (m), u (m/s), η0 (Pa s), α (m²/N), E' (Pa).
"""

from __future__ import annotations

import math


def moes_parameters(load_per_width, radius, entrainment_speed, viscosity, alpha, reduced_modulus):
    """(M, L) Moes dimensionless load and material parameters (1); u = mean speed u_sp."""
    two_u = viscosity * 2.0 * entrainment_speed / (reduced_modulus * radius)
    m = load_per_width / (reduced_modulus * radius) / math.sqrt(two_u)
    l_ = alpha * reduced_modulus * two_u ** 0.25
    return m, l_


def moes_central_dimensionless(m: float, l_: float) -> float:
    """Moes H_c(M, L) (1)."""
    h_ri = 3.0 / m
    h_ei = 2.621 * m ** -0.2
    h_rp = 1.287 * l_ ** (2.0 / 3.0) if l_ > 0 else 0.0
    h_ep = 1.311 * m ** -0.125 * l_ ** 0.75 if l_ > 0 else 0.0
    s = (7.0 + 8.0 * math.exp(-2.0 * h_ei / h_ri)) / 5.0
    iso = (h_ri ** (7.0 / 3.0) + h_ei ** (7.0 / 3.0)) ** (3.0 * s / 7.0)
    pv = (h_rp ** -3.5 + h_ep ** -3.5) ** (-2.0 * s / 7.0) if l_ > 0 else 0.0
    return (iso + pv) ** (1.0 / s)


def moes_central_film(load_per_width, radius, entrainment_speed, viscosity, alpha,
                      reduced_modulus) -> float:
    """Moes/Venner central film thickness h_c (m)."""
    m, l_ = moes_parameters(load_per_width, radius, entrainment_speed, viscosity, alpha,
                            reduced_modulus)
    two_u = viscosity * 2.0 * entrainment_speed / (reduced_modulus * radius)
    return radius * moes_central_dimensionless(m, l_) * math.sqrt(two_u)


def dowson_toyoda_central_film(load_per_width, radius, entrainment_speed, viscosity, alpha,
                               reduced_modulus) -> float:
    """Dowson–Toyoda (1979) central film thickness h_c (m)."""
    u = viscosity * entrainment_speed / (reduced_modulus * radius)
    g = alpha * reduced_modulus
    w = load_per_width / (reduced_modulus * radius)
    return radius * 3.06 * u ** 0.69 * g ** 0.56 * w ** -0.10
