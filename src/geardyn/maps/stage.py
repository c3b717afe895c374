"""The map stages: one tile (outer block × inner chunk) integrated and labelled, and the
assembled map dataset (docs/maps.md)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.stage import model_inputs, solver_settings
from ..stage import Output, Stage, open_inputs, write_output


def map_config(config: Mapping, map: str, **_) -> dict:
    """Config of one map's jobs: the model slice, ``analysis`` and that map."""
    from ..config import subtree
    from ..dynamics.parameters import model_config

    return {**model_config(config), **subtree(config, "analysis"),
            "maps": {map: subtree(config, "maps")["maps"][map]}}


def run_map_tile(config, inputs, outputs, *, map, block, chunk, log=None, **_):
    """Integrate and label tile (``block``, ``chunk``) of map ``map``."""
    import numpy as np

    from .compute import map_tile

    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = map_tile(config, map, int(block), int(chunk), mesh_stiffness=stiffness,
                  friction_table=friction)
    if log:
        codes, counts = np.unique(ds.status.values, return_counts=True)
        log.info("map %s tile (%s, %s): %d rows x %d values x %d directions, indicators "
                 "agree on %.1f %%, %d extended, status counts %s", map, block, chunk,
                 ds.sizes["row"], ds.sizes["value"], ds.sizes["direction"],
                 100 * float(ds.indicators_agree.mean()),
                 int((ds.record_periods > config["solver"]["recorded_periods"]).sum()),
                 dict(zip(codes.tolist(), counts.tolist())))
    write_output(MAP_TILE, "tile", ds, outputs, config=config, solver=solver_settings(config),
                 map=map, block=int(block), chunk=int(chunk))
    return {"tile": ds}


def run_assemble_map(config, inputs, outputs, *, map, log=None, **_):
    """Join the tiles of one map into its dataset."""
    from .assemble import assemble_map

    (tiles,) = open_inputs(inputs, "tiles")
    ds = assemble_map(tiles)
    if log:
        log.info("map %s: %d tiles, %s; indicators agree on %.1f %%", map, len(tiles),
                 dict(ds.sizes), 100 * float(ds["indicators_agree"].mean()))
    write_output(ASSEMBLE_MAP, "map", ds, outputs, config=config,
                 solver=solver_settings(config), map=map)
    return {"map": ds}


_MAP_SECTIONS = ("gear", "material", "operating", "dynamics", "backlash", "friction",
                 "solver", "analysis", "maps")

MAP_TILE = Stage(
    "map_tile", sections=_MAP_SECTIONS, modules=("geardyn.maps.compute",),
    inputs=model_inputs, select=map_config,
    outputs={"tile": Output("maps/{map}/tile{block}_{chunk}.nc",
                            "Map {map}, outer block {block}, inner chunk {chunk}")},
    run=run_map_tile, help="integrate and label one tile (outer block x inner chunk) of a map")

ASSEMBLE_MAP = Stage(
    "assemble_map", sections=_MAP_SECTIONS, modules=("geardyn.maps.assemble",),
    inputs=lambda config: ("tiles",), select=map_config,
    outputs={"map": Output("datasets/map_{map}.nc", "Regime map {map}")},
    run=run_assemble_map, help="join the tiles of a map into its dataset")

STAGES = (MAP_TILE, ASSEMBLE_MAP)
