"""``geardyn ehl`` (one line-contact EHL solve), ``geardyn friction-table`` (the stage)
and ``geardyn ehl-verification`` (the solver's verification tables)."""

from __future__ import annotations

import argparse

from ..commands import add_command, add_config_arguments, cli_config, positive, print_json
from .stage import STAGE


def _slide_roll(text: str) -> float:
    value = float(text)
    if not -2.0 <= value <= 2.0:   # |u_s - u_p| <= u_s + u_p for rolling contact
        raise argparse.ArgumentTypeError(f"value {text}: allowed: -2 <= S_r <= 2")
    return value


def register(sub) -> None:
    p = add_command(sub, "ehl", "solve one isothermal line-contact EHL point (SI units)")
    p.add_argument("--load-per-width", type=float, required=True, metavar="W",
                   help="normal load per unit face width w (N/m)")
    p.add_argument("--radius", type=float, required=True, metavar="R",
                   help="reduced radius of curvature R (m)")
    p.add_argument("--u-mean", type=float, required=True, metavar="U",
                   help="entrainment speed u_sp = (u_s + u_p)/2 (m/s)")
    p.add_argument("--slide-roll", type=_slide_roll, default=0.0, metavar="S",
                   help="slide-to-roll ratio S_r = (u_s - u_p)/u_sp, -2 to 2 (1)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    add_config_arguments(p)
    p.set_defaults(func=_run_ehl)

    t = add_command(sub, "friction-table", STAGE.help)
    add_config_arguments(t)
    t.add_argument("--out", required=True, help="output file (.nc)")
    t.add_argument("--workers", type=positive, default=None, help="worker processes")
    t.set_defaults(func=_run_table)

    v = add_command(sub, "ehl-verification", "print the verification tables of the EHL solver")
    v.add_argument("--nodes", type=positive, default=201, help="grid nodes of the first grid")
    v.set_defaults(func=lambda args: _run_verification(args.nodes))


def solve_point(config, load_per_width: float, radius: float, u_mean: float,
                slide_roll: float) -> dict:
    """The ``geardyn ehl`` result as a dict (SI units)."""
    from . import hertz
    from .ehl import EHLSettings, solve_line_contact
    from .film_fits import dowson_toyoda_central_film, moes_central_film
    from .rheology import Lubricant

    mat = config["material"]
    lub = Lubricant.from_config(config)
    e_red = hertz.reduced_modulus(mat["youngs_modulus"], mat["poisson_ratio"])
    sol = solve_line_contact(load_per_width, radius, u_mean, lub, e_red,
                             EHLSettings.from_config(config))
    out = sol.summary()
    alpha = lub.pressure_viscosity_coefficient
    out.update({
        "friction_coefficient": sol.friction_coefficient(slide_roll),
        "slide_roll": slide_roll, "load_per_width_N_per_m": load_per_width,
        "radius_m": radius, "u_mean_m_per_s": u_mean, "reduced_modulus_Pa": e_red,
        "moes_M": sol.extra["moes_M"], "moes_L": sol.extra["moes_L"],
        "moes_h_central_m": moes_central_film(load_per_width, radius, u_mean, lub.viscosity,
                                              alpha, e_red),
        "dowson_toyoda_h_central_m": dowson_toyoda_central_film(
            load_per_width, radius, u_mean, lub.viscosity, alpha, e_red),
        "viscosity_model": lub.viscosity_model, "density_model": lub.density_model,
    })
    return out


def _run_ehl(args: argparse.Namespace) -> int:
    config = cli_config(args)
    out = solve_point(config, args.load_per_width, args.radius, args.u_mean, args.slide_roll)
    if args.json:
        print_json(out)
    else:
        for k in sorted(out):
            print(f"{k:28s} {out[k]}")
    return 0


def _run_table(args: argparse.Namespace) -> int:
    config = cli_config(args)
    STAGE.run(STAGE.config(config), {}, {"friction_table": args.out}, threads=args.workers)
    print(args.out)
    return 0


def _run_verification(nodes: int) -> int:
    from .verification import print_verification

    print_verification(nodes)
    return 0
