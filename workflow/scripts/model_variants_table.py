"""Rule model_variants_table: the variants against the paper (geardyn.model_variants.stage)."""
from geardyn.model_variants.stage import MODEL_VARIANTS_TABLE
from geardyn.jobs import run_rule

run_rule(MODEL_VARIANTS_TABLE, snakemake)  # noqa: F821 - injected by Snakemake
