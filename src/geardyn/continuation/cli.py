"""``geardyn orbit`` (one periodic orbit and its multipliers) and ``geardyn continue``
(the continuation dataset of a sweep)."""

from __future__ import annotations

import numpy as np

from ..cli import add_config_arguments, print_json
from ..config import load_config
from ..errors import ConfigError


def register(sub) -> None:
    p = sub.add_parser("orbit", help="find the periodic orbit reached from rest by shooting; "
                                     "print its Poincare point and Floquet multipliers")
    add_config_arguments(p)
    p.add_argument("--period", type=int, default=1, help="period N in mesh periods (default 1)")
    p.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed in-process)")
    p.add_argument("--friction-table", help="friction_table.nc (needed by friction.model ehl)")
    p.add_argument("--json", action="store_true", help="print JSON (the only format)")
    p.set_defaults(func=run_orbit)

    p = sub.add_parser("continue", help="continue the periodic orbits of a sweep "
                                        "(branches, multipliers, bifurcation points)")
    add_config_arguments(p)
    p.add_argument("--sweep", required=True, help="sweep name (config key under 'sweeps')")
    p.add_argument("--max-period", type=int, default=2,
                   help="longest period switched onto at period doublings (default 2)")
    p.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed in-process)")
    p.add_argument("--friction-table", help="friction_table.nc (needed by friction.model ehl)")
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=run_continue)


def _check_period(flag: str, value: int) -> None:
    if value < 1:
        raise ConfigError(f"{flag} {value}: allowed: an integer >= 1")


def orbit_payload(config, period: int = 1, mesh_stiffness=None, friction_table=None) -> dict:
    """The ``geardyn orbit`` payload: the orbit at the config's own parameter values."""
    from ..dynamics.parameters import GearModel
    from .gear import GearPoincareMap
    from .sweep import COUPLED_NAMES, attracting_orbit

    _check_period("--period", period)
    model = GearModel.from_config(config, mesh_stiffness, friction_table)
    pmap = GearPoincareMap(model, "omega", config["solver"])
    orbit = attracting_orbit(pmap, model.omega, int(config["solver"]["transient_periods"]),
                             period)
    # the smallest n dividing N with Pⁿ(x) = x (a period-1 orbit is also a period-2 one)
    minimal = next(n for n in range(1, period + 1) if period % n == 0 and np.max(np.abs(
        pmap(orbit.point, model.omega, n)[0] - orbit.point)) <= 1e-8 * (1 + np.max(np.abs(
            orbit.point))))
    mu = orbit.multipliers
    return {"omega": model.omega, "period": period, "minimal_period": minimal,
            "poincare": dict(zip(COUPLED_NAMES, orbit.point.tolist())),
            "multipliers": [[float(m.real), float(m.imag)] for m in mu],
            "multiplier_moduli": np.abs(mu).tolist(), "stable": orbit.stable,
            "newton_iterations": orbit.iterations, "residual": orbit.residual}


def run_orbit(args) -> int:
    from ..dynamics.cli import _upstream

    config = load_config(args.config, args.set)
    print_json(orbit_payload(config, args.period, _upstream(args.mesh_stiffness),
                             _upstream(args.friction_table)))
    return 0


def run_continue(args) -> int:
    from ..dynamics.cli import _upstream
    from .sweep import continue_sweep, write_continuation

    config = load_config(args.config, args.set)
    if args.sweep not in config["sweeps"]:
        raise ConfigError(f"--sweep {args.sweep!r}: not in 'sweeps' (have: "
                          f"{', '.join(config['sweeps']) or 'none'})")
    _check_period("--max-period", args.max_period)
    ds = continue_sweep(config, args.sweep, _upstream(args.mesh_stiffness),
                        _upstream(args.friction_table), args.max_period)
    write_continuation(ds, args.out, config, args.sweep, args.max_period)
    return 0
