"""One friction gain's Fig. 9 sweeps at mu0 > 0 (rule friction_gain_sweeps)."""
from geardyn.accounting.stage import FRICTION_GAIN
from geardyn.jobs import run_rule

run_rule(FRICTION_GAIN, snakemake)  # noqa: F821 - injected by Snakemake
