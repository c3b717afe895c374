"""The model variants against the paper: table and figure (rule model_variants_table)."""
from geardyn.analysis.tables import write_csv
from geardyn.dynamics.variant_study import comparison
from geardyn.io import read_dataset
from geardyn.logs import log_to
from geardyn.plotting.model_variants import chaos_window_figure

with log_to(snakemake.log[0]) as log:
    variants = snakemake.params.variants
    per_variant = len(snakemake.input) // max(len(variants), 1)
    rows = []
    for k, variant in enumerate(variants):
        files = snakemake.input[k * per_variant:(k + 1) * per_variant]
        rows += comparison(variant, [read_dataset(f) for f in files])
    write_csv(rows, snakemake.output.table)
    log.info("%d rows for %d variants", len(rows), len(variants))
    chaos_window_figure(rows, variants, [snakemake.output.pdf, snakemake.output.png],
                        snakemake.params.figures)
