"""Draw one basin figure (rules basins_figure_<basin>)."""
from geardyn.io import read_dataset
from geardyn.plotting.basins import plot_basins
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    plot_basins(read_dataset(snakemake.input[0]), snakemake.params.figures,  # noqa: F821
                [snakemake.output.pdf, snakemake.output.png])  # noqa: F821
