"""Rule paper_accounting_figure: the figure from tables/paper_accounting.csv."""
from geardyn.jobs import workflow_job
from geardyn.plotting.accounting import accounting_figure, read_accounting

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    accounting_figure(read_accounting(snakemake.input.table),  # noqa: F821
                      snakemake.params.fits, [snakemake.output.pdf,  # noqa: F821
                                              snakemake.output.png],  # noqa: F821
                      snakemake.params.figures)  # noqa: F821
