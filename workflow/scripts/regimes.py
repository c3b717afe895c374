"""Rule regimes: the regime tables (geardyn.analysis.stage)."""
from geardyn.analysis.stage import REGIMES
from geardyn.jobs import run_rule

run_rule(REGIMES, snakemake)  # noqa: F821 - injected by Snakemake
