"""Rule continuation_sweep: one sweep's continued orbits (geardyn.continuation.stage)."""
from geardyn.continuation.stage import CONTINUATION
from geardyn.jobs import run_rule

run_rule(CONTINUATION, snakemake)  # noqa: F821 - injected by Snakemake
