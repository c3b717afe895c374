"""Rule analyse_chunk: regime indicators of one sweep chunk (geardyn.analysis.stage)."""
from geardyn.analysis.stage import ANALYSE_CHUNK
from geardyn.jobs import run_rule

run_rule(ANALYSE_CHUNK, snakemake)  # noqa: F821 - injected by Snakemake
