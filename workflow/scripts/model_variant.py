"""Rule model_variant: one variant's study sweeps (geardyn.dynamics.stage)."""
from geardyn.dynamics.stage import MODEL_VARIANT
from geardyn.stage import run_rule

run_rule(MODEL_VARIANT, snakemake)  # noqa: F821 - injected by Snakemake
