"""``geardyn sweep``, ``geardyn point`` and ``geardyn trajectory``: the dynamics (and, for
sweeps, the analysis) stages without Snakemake, through the same entry points."""

from __future__ import annotations

from ..errors import ConfigError
from ..commands import (cli_config, named_entry, non_negative, positive, print_json,
                        stage_command, upstream_datasets)
from .stage import SWEEP_CHUNK, TRAJECTORY

UPSTREAM = ("mesh_stiffness", "friction_table")


def register(sub) -> None:
    p = stage_command(sub, "sweep", "integrate a bifurcation sweep (or one chunk of it), "
                      "analyse it and write its bifurcation dataset", inputs=UPSTREAM,
                      out="output NetCDF file")
    p.add_argument("--sweep", required=True, help="sweep name (config key under 'sweeps')")
    p.add_argument("--chunk", type=non_negative, help="chunk index K (0-based); default: all")
    p.add_argument("--of", type=positive,
                   help="number of chunks N (default: the sweep's 'chunks')")
    p.set_defaults(func=run_sweep)

    p = stage_command(sub, "point", "integrate one parameter point and print its summary",
                      inputs=UPSTREAM, json="print JSON (the only format)")
    p.set_defaults(func=run_point)

    p = stage_command(sub, "trajectory", TRAJECTORY.help, inputs=UPSTREAM,
                      out="output NetCDF file")
    p.add_argument("--case", required=True, help="case name (config key under 'cases')")
    p.set_defaults(func=run_trajectory)


def _inputs(args, config) -> dict:
    """The upstream datasets this config needs: from the command line, else computed."""
    return upstream_datasets(SWEEP_CHUNK, config, vars(args))


def run_sweep(args) -> int:
    from ..api import sweep

    config = cli_config(args)
    spec = named_entry(config, "sweeps", args.sweep, "--sweep")
    n = args.of or spec["chunks"]
    if n > spec["points"]:
        raise ConfigError(f"--of {n}: more chunks than the {spec['points']} points of sweep "
                          f"{args.sweep!r}; allowed: 1 to {spec['points']}")
    if args.chunk is not None and args.chunk >= n:
        raise ConfigError(f"--chunk {args.chunk}: allowed: 0 to {n - 1} (--of {n})")
    ks = [args.chunk] if args.chunk is not None else list(range(n))
    up = _inputs(args, config)
    ds = sweep(config, args.sweep, chunks=ks, of=n, out=args.out,
               mesh_stiffness=up.get("mesh_stiffness"), friction_table=up.get("friction_table"))
    agree = 100 * float(ds["indicators_agree"].mean())
    n_values = ds.sizes[ds.attrs["parameter"]]
    print(f"sweep {args.sweep}: {n_values} values x {ds.sizes['direction']} "
          f"directions in {len(ks)} chunk(s), indicators agree on {agree:.1f} % -> {args.out}")
    return 0


def point_payload(config, mesh_stiffness=None, friction_table=None) -> dict:
    """The ``geardyn point`` summary: :func:`geardyn.api.point`."""
    from ..api import point

    return point(config, mesh_stiffness=mesh_stiffness, friction_table=friction_table)


def run_point(args) -> int:
    config = cli_config(args)
    print_json(point_payload(config, **_inputs(args, config)))
    return 0


def run_trajectory(args) -> int:
    config = cli_config(args)
    named_entry(config, "cases", args.case, "--case")
    TRAJECTORY.run(TRAJECTORY.config(config, case=args.case), _inputs(args, config),
                   {"trajectory": args.out}, case=args.case)
    print(args.out)
    return 0
