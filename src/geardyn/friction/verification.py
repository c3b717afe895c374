"""Verification tables of the EHL solver (docs/friction.md), printed by

    geardyn ehl-verification [--nodes 201]

* h_c / h_c,Moes over a grid of Moes parameters (M, L) (Barus, incompressible: the fit's
  assumptions), on the given grid and on twice as many nodes (grid convergence);
* the pressure-spike height p_max/p_h on the same grid;
* the three friction models at the paper's operating point (100 kW, 5000 r/min).
"""

from __future__ import annotations

import math

from ..schema import validate_schema
from . import hertz
from .ehl import EHLSettings, solve_line_contact
from .empirical import benedict_kelley_friction, xu_friction
from .film_fits import moes_central_film
from .rheology import Lubricant

M_GRID = (5.0, 10.0, 20.0, 50.0, 100.0, 200.0)
L_GRID = (5.0, 10.0, 15.0, 20.0)


def moes_rows(nodes: int = 201, radius: float = 0.01):
    """Rows (M, L, p_h, ratio, ratio_fine, change, spike) of the Moes comparison."""
    lub = Lubricant(viscosity_model="barus", density_model="incompressible")
    e_red = hertz.reduced_modulus(2.06e11, 0.3)
    a = lub.pressure_viscosity_coefficient
    rows = []
    for l_ in L_GRID:
        for m in M_GRID:
            two_u = (l_ / (a * e_red)) ** 4
            u = two_u * e_red * radius / (2 * lub.viscosity)
            w = m * e_red * radius * math.sqrt(two_u)
            hm = moes_central_film(w, radius, u, lub.viscosity, a, e_red)
            base = EHLSettings(nodes=nodes)
            fine = EHLSettings(nodes=2 * nodes - 1, max_nodes=2 * base.max_nodes,
                               inlet_cells=2 * base.inlet_cells)      # every spacing halved
            s1 = solve_line_contact(w, radius, u, lub, e_red, base)
            s2 = solve_line_contact(w, radius, u, lub, e_red, fine)
            rows.append((m, l_, s1.hertz_pressure, s1.h_central / hm, s2.h_central / hm,
                         s2.h_central / s1.h_central - 1.0, s1.p_max / s1.hertz_pressure))
    return rows


def paper_point_rows(slide_roll=(0.1, 0.2, 0.5, 1.0, 2.0), speeds=(1.0, 2.0, 3.0)):
    """μ_EHL, μ_Xu, μ_BK at the paper's operating point (pitch-point radius, one pair)."""
    from ..geometry import GearPair
    from .table import nominal_load_per_width

    config = validate_schema({})   # the schema defaults: the paper's operating point
    gear = GearPair.from_config(config)
    lub = Lubricant.from_config(config)
    e_red = hertz.reduced_modulus(gear.youngs_modulus, gear.poisson_ratio)
    w = nominal_load_per_width(config, gear)
    r = float(gear.equivalent_radius((gear.xp - gear.xa) / gear.base_pitch, 0))
    ph = hertz.max_pressure(w, r, e_red)
    rows = []
    for u in speeds:
        sol = solve_line_contact(w, r, u, lub, e_red, EHLSettings.from_config(config))
        for sr in slide_roll:
            rows.append((u, sr, sol.friction_coefficient(sr),
                         float(xu_friction(sr, ph, u, lub.viscosity, r)),
                         float(benedict_kelley_friction(w, sr * u, 2 * u, lub.viscosity))))
    return w, r, ph, rows


def print_verification(nodes: int = 201) -> None:
    """Print the verification tables (``geardyn ehl-verification``)."""
    print(f"| M | L | p_h [GPa] | h_c/h_Moes ({nodes}) | h_c/h_Moes ({2 * nodes - 1})"
          " | change | p_max/p_h |\n|---|---|---|---|---|---|---|")
    for m, l_, ph, r1, r2, ch, sp in moes_rows(nodes):
        print(f"| {m:g} | {l_:g} | {ph / 1e9:.2f} | {r1:.3f} | {r2:.3f} | {100 * ch:+.2f} % | {sp:.2f} |")
    w, r, ph, rows = paper_point_rows()
    print(f"\nPaper operating point: w = {w:.4g} N/m, R = {r * 1e3:.3f} mm, p_h = {ph / 1e9:.3f} GPa")
    print("| u_sp [m/s] | S_r | EHL | Xu | Benedict-Kelley |\n|---|---|---|---|---|")
    for u, sr, a, b, c in rows:
        print(f"| {u:g} | {sr:g} | {a:.4f} | {b:.4f} | {c:.4f} |")

