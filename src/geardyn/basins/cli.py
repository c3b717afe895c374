"""``geardyn basins``: one basin study without Snakemake, through the stage entry point
the workflow uses."""

from __future__ import annotations

from ..commands import (add_command, add_config_arguments, add_input_arguments, cli_config,
                        named_entry, upstream_datasets)
from .stage import STAGE

UPSTREAM = ("mesh_stiffness", "friction_table")


def register(sub) -> None:
    p = add_command(sub, "basins", "integrate and label the initial conditions of a basin "
                    "study and write its dataset")
    add_config_arguments(p)
    p.add_argument("--basin", required=True, help="study name (config key under 'basins')")
    add_input_arguments(p, *UPSTREAM)
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=run_basins)


def run_basins(args) -> int:
    config = cli_config(args)
    named_entry(config, "basins", args.basin, "--basin")
    up = upstream_datasets(STAGE, config, {n: getattr(args, n) for n in UPSTREAM})
    ds = STAGE.run(STAGE.config(config, basin=args.basin), up, {"basins": args.out},
                   basin=args.basin)["basins"]
    names = ds["basin"].attrs["flag_meanings"].split()
    frac = ", ".join(f"{n} {f:.3f}" for n, f in zip(names, ds["grid_fraction"].values))
    print(f"basins {args.basin}: {ds.sizes['attractor']} attractors (grid fractions {frac}), "
          f"S_b {float(ds['basin_entropy']):.3f}, S_bb "
          f"{float(ds['boundary_basin_entropy']):.3f} -> {args.out}")
    return 0
