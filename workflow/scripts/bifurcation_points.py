"""Rule bifurcation_points: tables/bifurcation_points.csv (geardyn.continuation.stage)."""
from geardyn.continuation.stage import BIFURCATION_POINTS
from geardyn.jobs import run_rule

run_rule(BIFURCATION_POINTS, snakemake)  # noqa: F821 - injected by Snakemake
