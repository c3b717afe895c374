"""Rule assemble_map: the tiles of a map joined into its dataset (geardyn.maps.stage)."""
from geardyn.maps.stage import ASSEMBLE_MAP
from geardyn.jobs import run_rule

run_rule(ASSEMBLE_MAP, snakemake)  # noqa: F821 - injected by Snakemake
