"""``geardyn orbit`` (one periodic orbit and its multipliers) and ``geardyn continue``
(the continuation dataset of a sweep)."""

from __future__ import annotations

from ..commands import (cli_config, named_entry, positive, print_json, stage_command,
                        upstream_datasets)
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
    """The ``geardyn orbit`` payload: :func:`geardyn.api.orbit` at the config's values."""
    from ..api import orbit

    return orbit(config, period, mesh_stiffness=mesh_stiffness,
                 friction_table=friction_table).as_json()


def run_orbit(args) -> int:
    config = cli_config(args)
    up = _inputs(args, config)
    print_json(orbit_payload(config, args.period, up.get("mesh_stiffness"),
                             up.get("friction_table")))
    return 0


def run_continue(args) -> int:
    config = cli_config(args)
    named_entry(config, "sweeps", args.sweep, "--sweep")
    CONTINUATION.run(CONTINUATION.config(config, sweep=args.sweep), _inputs(args, config),
                     {"continuation": args.out}, sweep=args.sweep, max_period=args.max_period)
    return 0
