"""Rule mesh_stiffness: the mesh-stiffness dataset (geardyn.stiffness.stage)."""
from geardyn.stiffness.stage import STAGE
from geardyn.jobs import run_rule

run_rule(STAGE, snakemake)  # noqa: F821 - injected by Snakemake
