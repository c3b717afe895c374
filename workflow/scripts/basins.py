"""Rule basins: one basin study (geardyn.basins.stage)."""
from geardyn.basins.stage import STAGE
from geardyn.jobs import run_rule

run_rule(STAGE, snakemake)  # noqa: F821 - injected by Snakemake
