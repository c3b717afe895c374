"""Rule model_variant: one variant's study sweeps (geardyn.model_variants.stage)."""
from geardyn.model_variants.stage import MODEL_VARIANT
from geardyn.jobs import run_rule

run_rule(MODEL_VARIANT, snakemake)  # noqa: F821 - injected by Snakemake
