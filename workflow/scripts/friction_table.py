"""Rule friction_table: the friction table (geardyn.friction.stage)."""
from geardyn.friction.stage import STAGE
from geardyn.jobs import run_rule

run_rule(STAGE, snakemake)  # noqa: F821 - injected by Snakemake
