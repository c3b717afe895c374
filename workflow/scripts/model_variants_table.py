"""Rule model_variants_table: the variants against the paper (geardyn.dynamics.stage)."""
from geardyn.dynamics.stage import MODEL_VARIANTS_TABLE
from geardyn.stage import run_rule

run_rule(MODEL_VARIANTS_TABLE, snakemake)  # noqa: F821 - injected by Snakemake
