"""``geardyn orbit`` (one periodic orbit and its multipliers) and ``geardyn continue``
(the continuation dataset of a sweep)."""

from __future__ import annotations

import numpy as np

from ..commands import cli_config, positive, print_json, stage_command, upstream_datasets
from ..dynamics.cli import UPSTREAM
from .stage import CONTINUATION


def register(sub) -> None:
    p = stage_command(sub, "orbit", "find the periodic orbit reached from rest by shooting; "
                      "print its Poincare point and Floquet multipliers", inputs=UPSTREAM,
                      json="print JSON (the only format)")
    p.add_argument("--period", type=positive, default=1,
                   help="period N in mesh periods (default 1)")
    p.set_defaults(func=run_orbit)

    p = stage_command(sub, "continue", CONTINUATION.help, inputs=UPSTREAM,
                      out="output NetCDF file")
    p.add_argument("--sweep", required=True, help="sweep name (config key under 'sweeps')")
    p.add_argument("--max-period", type=positive, default=2,
                   help="longest period switched onto at period doublings (default 2)")
    p.set_defaults(func=run_continue)


def _inputs(args, config) -> dict:
    return upstream_datasets(CONTINUATION, config, vars(args))


def orbit_payload(config, period: int = 1, mesh_stiffness=None, friction_table=None) -> dict:
    """The ``geardyn orbit`` payload: the orbit at the config's own parameter values."""
    from ..dynamics.parameters import GearModel
    from .gear import GearPoincareMap
    from .sweep import COUPLED_NAMES, attracting_orbit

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
    config = cli_config(args)
    up = _inputs(args, config)
    print_json(orbit_payload(config, args.period, up.get("mesh_stiffness"),
                             up.get("friction_table")))
    return 0


def run_continue(args) -> int:
    from ..dynamics.cli import _named

    config = cli_config(args)
    _named(config, "sweeps", args.sweep, "--sweep")
    CONTINUATION.run(CONTINUATION.config(config, sweep=args.sweep), _inputs(args, config),
                     {"continuation": args.out}, sweep=args.sweep, max_period=args.max_period)
    return 0
