"""Rule trajectory: the time history of one case (geardyn.dynamics.stage)."""
from geardyn.dynamics.stage import TRAJECTORY
from geardyn.jobs import run_rule

run_rule(TRAJECTORY, snakemake)  # noqa: F821 - injected by Snakemake
