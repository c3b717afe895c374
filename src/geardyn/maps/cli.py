"""``geardyn map``: a two-parameter regime map (or one tile of it) without Snakemake,
through the stage entry points the workflow uses."""

from __future__ import annotations

from ..errors import ConfigError
from ..commands import (add_command, add_config_arguments, add_input_arguments, cli_config,
                        named_entry, non_negative, upstream_datasets)
from .stage import ASSEMBLE_MAP, MAP_TILE

UPSTREAM = ("mesh_stiffness", "friction_table")


def register(sub) -> None:
    p = add_command(sub, "map", "integrate and label a two-parameter regime map (or one "
                    "tile of it) and write its dataset")
    add_config_arguments(p)
    p.add_argument("--map", required=True, help="map name (config key under 'maps')")
    p.add_argument("--block", type=non_negative, help="outer block B (0-based); default: all")
    p.add_argument("--chunk", type=non_negative, help="inner chunk K (0-based); default: all")
    add_input_arguments(p, *UPSTREAM)
    p.add_argument("--out", required=True, help="output NetCDF file (a tile dataset when "
                   "--block and --chunk are given, else the map dataset)")
    p.set_defaults(func=run_map)


def run_map(args) -> int:
    from .grid import tiles

    config = cli_config(args)
    spec = named_entry(config, "maps", args.map, "--map")
    for option, value, top in (("--block", args.block, spec["outer"]["blocks"]),
                               ("--chunk", args.chunk, spec["inner"]["chunks"])):
        if value is not None and value >= top:
            raise ConfigError(f"{option} {value}: allowed: 0 to {top - 1} (map {args.map!r})")
    one = args.block is not None and args.chunk is not None
    if not one and (args.block, args.chunk) != (None, None):
        raise ConfigError("--block or --chunk alone: give both (one tile) or neither (the map)")
    jobs = [(args.block, args.chunk)] if one else tiles(spec)
    up = upstream_datasets(MAP_TILE, config, {n: getattr(args, n) for n in UPSTREAM})
    cfg = MAP_TILE.config(config, map=args.map)
    done = [MAP_TILE.run(cfg, up, {"tile": args.out} if one else {}, map=args.map, block=b,
                         chunk=k)["tile"] for b, k in jobs]
    if one:
        print(f"map {args.map} tile ({args.block}, {args.chunk}) -> {args.out}")
        return 0
    ds = ASSEMBLE_MAP.run(cfg, {"tiles": done}, {"map": args.out}, map=args.map)["map"]
    print(f"map {args.map}: {dict(ds.sizes)}, indicators agree on "
          f"{100 * float(ds['indicators_agree'].mean()):.1f} % -> {args.out}")
    return 0
