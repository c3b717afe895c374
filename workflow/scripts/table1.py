"""Rule table1: Table 1 (geardyn.backlash.stage)."""
from geardyn.backlash.stage import TABLE1
from geardyn.jobs import run_rule

run_rule(TABLE1, snakemake)  # noqa: F821 - injected by Snakemake
