"""The calibration's tables, figure and calibrated config (rule calibration_report)."""
from geardyn.calibration.stage import CALIBRATION
from geardyn.jobs import run_rule

run_rule(CALIBRATION, snakemake)  # noqa: F821 - injected by Snakemake
