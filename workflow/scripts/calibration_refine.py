"""The refinement of the calibration's best design points (rule calibration_refine)."""
from geardyn.calibration.stage import CALIBRATION_REFINE
from geardyn.jobs import run_rule

run_rule(CALIBRATION_REFINE, snakemake)  # noqa: F821 - injected by Snakemake
