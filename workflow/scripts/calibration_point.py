"""One design point of the calibration on the coarse sweeps (rule calibration_point)."""
from geardyn.calibration.stage import CALIBRATION_POINT
from geardyn.jobs import run_rule

run_rule(CALIBRATION_POINT, snakemake)  # noqa: F821 - injected by Snakemake
