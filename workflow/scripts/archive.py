"""Rule archive: the archive of a run (geardyn.archive.stage)."""
from geardyn.archive.stage import STAGE
from geardyn.jobs import run_rule

run_rule(STAGE, snakemake)  # noqa: F821 - injected by Snakemake
