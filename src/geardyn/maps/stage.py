"""The map stages: one tile (outer block × inner chunk) integrated and labelled, and the
assembled map dataset (docs/maps.md)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import MODEL_SECTIONS, model_config, model_inputs
from ..schema import subtree
from ..stage import Output, Stage


def map_config(config: Mapping, map: str, **_) -> dict:
    """Config of one map's jobs: the model slice, ``analysis`` and that map."""
    return {**model_config(config), **subtree(config, "analysis"),
            "maps": {map: subtree(config, "maps")["maps"][map]}}


_MAP_SECTIONS = (*MODEL_SECTIONS, "analysis", "maps")

MAP_TILE = Stage(
    "map_tile", sections=_MAP_SECTIONS, entry="geardyn.maps.compute:run_map_tile",
    inputs=model_inputs, select=map_config,
    outputs={"tile": Output("maps/{map}/tile{block}_{chunk}.nc",
                            "Map {map}, outer block {block}, inner chunk {chunk}")},
    help="integrate and label one tile (outer block x inner chunk) of a map")

ASSEMBLE_MAP = Stage(
    "assemble_map", sections=_MAP_SECTIONS, entry="geardyn.maps.assemble:run_assemble_map",
    inputs=lambda config: ("tiles",), select=map_config,
    outputs={"map": Output("datasets/map_{map}.nc", "Regime map {map}")},
    help="join the tiles of a map into its dataset")

STAGES = (MAP_TILE, ASSEMBLE_MAP)
