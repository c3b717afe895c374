"""``geardyn sweep``, ``geardyn point`` and ``geardyn trajectory``: the dynamics (and, for
sweeps, the analysis) stages without Snakemake, through the same entry points."""

from __future__ import annotations

from ..errors import ConfigError
from ..commands import (cli_config, non_negative, positive, print_json, stage_command,
                        upstream_datasets)
from .chunks import chunk_range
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


def _named(config, key: str, name: str, option: str) -> None:
    if name not in config[key]:
        raise ConfigError(f"{option} {name!r}: not in '{key}'; allowed: "
                          f"{', '.join(config[key]) or 'none (the config has no ' + key + ')'}")


def run_sweep(args) -> int:
    from ..analysis.stage import ANALYSE_CHUNK, ASSEMBLE_SWEEP

    config = cli_config(args)
    _named(config, "sweeps", args.sweep, "--sweep")
    sweep = config["sweeps"][args.sweep]
    n = args.of or sweep["chunks"]
    if n > sweep["points"]:
        raise ConfigError(f"--of {n}: more chunks than the {sweep['points']} points of sweep "
                          f"{args.sweep!r}; allowed: 1 to {sweep['points']}")
    if args.chunk is not None and args.chunk >= n:
        raise ConfigError(f"--chunk {args.chunk}: allowed: 0 to {n - 1} (--of {n})")
    ks = [args.chunk] if args.chunk is not None else range(n)
    up = _inputs(args, config)
    chunks, indicators = [], []
    for k in ks:   # as the workflow: sweep_chunk, analyse_chunk per chunk, then assemble
        c = SWEEP_CHUNK.run(SWEEP_CHUNK.config(config, sweep=args.sweep), up, {},
                            sweep=args.sweep, chunk=k, chunks=n)["chunk"]
        chunks.append(c)
        indicators.append(ANALYSE_CHUNK.run(ANALYSE_CHUNK.config(config, sweep=args.sweep),
                                            {**up, "chunk": c}, {}, sweep=args.sweep,
                                            chunk=f"{k:03d}")["indicators"])
    ds = ASSEMBLE_SWEEP.run(ASSEMBLE_SWEEP.config(config, sweep=args.sweep),
                            {"chunks": chunks, "indicators": indicators},
                            {"bifurcation": args.out}, sweep=args.sweep,
                            first_value=chunk_range(sweep["points"], n, ks[0])[0])["bifurcation"]
    agree = 100 * float(ds["indicators_agree"].mean())
    n_values = ds.sizes[ds.attrs["parameter"]]
    print(f"sweep {args.sweep}: {n_values} values x {ds.sizes['direction']} "
          f"directions in {len(ks)} chunk(s), indicators agree on {agree:.1f} % -> {args.out}")
    return 0


def point_payload(config, mesh_stiffness=None, friction_table=None) -> dict:
    """The ``geardyn point`` summary (also used by tests)."""
    from ..analysis.indicators import AnalysisSettings
    from ..analysis.record_extension import analyse_point
    from .trajectory import point, point_summary

    model, res = point(config, mesh_stiffness=mesh_stiffness, friction_table=friction_table)
    out = point_summary(model, res)
    ind, periods = analyse_point(model, res, config["solver"],
                                 AnalysisSettings.from_mapping(config.get("analysis")))
    out.update(ind.as_json())
    out["n_poincare_distinct"] = ind.n_distinct
    out["record_periods"] = periods
    return out


def run_point(args) -> int:
    config = cli_config(args)
    print_json(point_payload(config, **_inputs(args, config)))
    return 0


def run_trajectory(args) -> int:
    config = cli_config(args)
    _named(config, "cases", args.case, "--case")
    TRAJECTORY.run(TRAJECTORY.config(config, case=args.case), _inputs(args, config),
                   {"trajectory": args.out}, case=args.case)
    print(args.out)
    return 0
