"""``geardyn sweep``, ``geardyn point`` and ``geardyn trajectory``."""

from __future__ import annotations

import argparse

from ..cli import add_config_arguments, print_json
from ..config import load_config, subtree
from ..errors import ConfigError
from ..io import read_dataset, write_dataset

# The config sections an integration depends on (its provenance).
MODEL_SECTIONS = ("gear", "material", "operating", "dynamics", "backlash", "friction", "solver")


def register(sub) -> None:
    p = sub.add_parser("sweep", help="integrate a bifurcation sweep (or one chunk of it)")
    add_config_arguments(p)
    p.add_argument("--sweep", required=True, help="sweep name (config key under 'sweeps')")
    p.add_argument("--chunk", type=int, help="chunk index K (0-based); default: all chunks")
    p.add_argument("--of", type=int, help="number of chunks N (default: the sweep's 'chunks')")
    p.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed in-process)")
    p.add_argument("--friction-table", help="friction_table.nc (needed by friction.model ehl)")
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=run_sweep)

    p = sub.add_parser("point", help="integrate one parameter point and print its summary")
    add_config_arguments(p)
    p.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed in-process)")
    p.add_argument("--friction-table", help="friction_table.nc (needed by friction.model ehl)")
    p.add_argument("--json", action="store_true", help="print JSON (the only format)")
    p.set_defaults(func=run_point)

    p = sub.add_parser("trajectory", help="integrate one case and write its time history")
    add_config_arguments(p)
    p.add_argument("--case", required=True, help="case name (config key under 'cases')")
    p.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed in-process)")
    p.add_argument("--friction-table", help="friction_table.nc (needed by friction.model ehl)")
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=run_trajectory)


def _upstream(path):
    """An upstream stage dataset (mesh stiffness, friction table) if its path is given."""
    return read_dataset(path) if path else None


def solver_settings(config) -> dict:
    return {"method": "fixed-step classical RK4 on a mesh-synchronous grid with dead-zone "
                      "crossing location (geardyn.dynamics.kernel)", **config["solver"]}


def run_sweep(args) -> int:
    from .analyse import analyse_chunk, with_indicators
    from .sweep import assemble, by_parameter, sweep_chunk

    config = load_config(args.config, args.set)
    if args.sweep not in config["sweeps"]:
        raise ConfigError(f"--sweep {args.sweep!r}: not in 'sweeps' (have: "
                          f"{', '.join(config['sweeps']) or 'none'})")
    sweep = config["sweeps"][args.sweep]
    n = args.of or sweep["chunks"]
    ks = [args.chunk] if args.chunk is not None else range(n)
    up = _upstream(args.mesh_stiffness), _upstream(args.friction_table)
    parts = [sweep_chunk(config, args.sweep, k, n, *up) for k in ks]
    # as the workflow's analyse_chunk + assemble_sweep: indicators per chunk, then join
    parts = [with_indicators(p, analyse_chunk(p, config, *up)) for p in parts]
    ds = by_parameter(parts[0] if len(parts) == 1 else assemble(parts))
    write_dataset(ds, args.out, title=f"Bifurcation sweep {args.sweep}",
                  config={**subtree(config, *MODEL_SECTIONS, "analysis"), "sweep": sweep},
                  solver=solver_settings(config))
    return 0


def point_payload(config, mesh_stiffness=None, friction_table=None) -> dict:
    """The ``geardyn point`` summary (also used by tests)."""
    from .sweep import point, point_summary

    from ..analysis import AnalysisSettings
    from .analyse import analyse_point

    model, res = point(config, mesh_stiffness=mesh_stiffness, friction_table=friction_table)
    out = point_summary(model, res)
    ind, periods = analyse_point(model, res, config["solver"],
                                 AnalysisSettings.from_mapping(config.get("analysis")))
    out.update(ind.as_json())
    out["n_poincare_distinct"] = ind.n_distinct
    out["record_periods"] = periods
    return out


def run_point(args) -> int:
    config = load_config(args.config, args.set)
    print_json(point_payload(config, _upstream(args.mesh_stiffness),
                             _upstream(args.friction_table)))
    return 0


def run_trajectory(args) -> int:
    from .sweep import point, trajectory_dataset

    config = load_config(args.config, args.set)
    if args.case not in config["cases"]:
        raise ConfigError(f"--case {args.case!r}: not in 'cases'")
    case = config["cases"][args.case]
    model, res = point(config, case["set"], _upstream(args.mesh_stiffness),
                       record_trajectory=True, friction_table=_upstream(args.friction_table))
    ds = trajectory_dataset(model, res, args.case)
    write_dataset(ds, args.out, title=f"Trajectory of case {args.case}",
                  config={**subtree(config, *MODEL_SECTIONS), "case": case},
                  solver=solver_settings(config))
    return 0
