"""The chaos onset's shift per friction gain (rule friction_gain_table)."""
from geardyn.accounting.stage import FRICTION_GAIN_TABLE
from geardyn.jobs import run_rule

run_rule(FRICTION_GAIN_TABLE, snakemake)  # noqa: F821 - injected by Snakemake
