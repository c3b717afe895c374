"""Rule map_tile: one tile (outer block x inner chunk) of a map (geardyn.maps.stage)."""
from geardyn.maps.stage import MAP_TILE
from geardyn.jobs import run_rule

run_rule(MAP_TILE, snakemake)  # noqa: F821 - injected by Snakemake
