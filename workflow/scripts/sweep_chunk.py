"""Rule sweep_chunk: one chunk of a sweep (geardyn.dynamics.stage)."""
from geardyn.dynamics.stage import SWEEP_CHUNK
from geardyn.jobs import run_rule

run_rule(SWEEP_CHUNK, snakemake)  # noqa: F821 - injected by Snakemake
