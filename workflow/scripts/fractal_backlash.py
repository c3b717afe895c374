"""Rule fractal_backlash: the fractal backlash per D (geardyn.backlash.stage)."""
from geardyn.backlash.stage import FRACTAL_BACKLASH
from geardyn.jobs import run_rule

run_rule(FRACTAL_BACKLASH, snakemake)  # noqa: F821 - injected by Snakemake
