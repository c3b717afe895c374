"""Rule assemble_sweep: the bifurcation dataset of one sweep (geardyn.analysis.stage)."""
from geardyn.analysis.stage import ASSEMBLE_SWEEP
from geardyn.jobs import run_rule

run_rule(ASSEMBLE_SWEEP, snakemake)  # noqa: F821 - injected by Snakemake
