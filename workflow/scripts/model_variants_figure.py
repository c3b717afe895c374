"""Rule model_variants_figure: the chaos window per variant from the variants' table."""
from geardyn.jobs import workflow_job
from geardyn.plotting.model_variants import chaos_window_figure, read_comparison

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    chaos_window_figure(read_comparison(snakemake.input.table),  # noqa: F821
                        snakemake.params.variants, [snakemake.output.pdf,  # noqa: F821
                                                    snakemake.output.png],  # noqa: F821
                        snakemake.params.figures)  # noqa: F821
