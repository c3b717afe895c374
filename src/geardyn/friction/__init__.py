"""Tooth friction (docs/model.md#friction, paper eq. (9)-(27)).

* :mod:`.empirical` — Benedict–Kelley, eq. (13), and Xu et al. (2007), eq. (22)-(23);
* :mod:`.hertz` — Hertz line contact, eq. (24)-(25);
* :mod:`.rheology` — Roelands/Barus/Cameron viscosity, Dowson–Higginson density,
  Ree–Eyring shear;
* :mod:`.film_fits` — Moes/Venner and Dowson–Toyoda film-thickness fits (checks);
* :mod:`.ehl` — the isothermal line-contact EHL Newton solver and its traction;
* :mod:`.stage` — the friction-table stage; :mod:`.cli` its commands;
* :mod:`.table` — the friction table over (S_r, u_sp, w, R), the μ(φ) curves and the
  interpolator :func:`mu_along_path` used by the dynamics.
"""

from .ehl import EHLSettings, EHLSolution, solve_line_contact
from .empirical import benedict_kelley_friction, xu_friction
from .hertz import half_width, max_pressure, reduced_modulus
from .rheology import Lubricant, eyring_shear_stress

__all__ = ["EHLSettings", "EHLSolution", "Lubricant", "benedict_kelley_friction",
           "eyring_shear_stress", "half_width",
           "max_pressure", "reduced_modulus", "solve_line_contact", "xu_friction"]
