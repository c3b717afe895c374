"""Draw one map figure (rules map_figure_<map>)."""
from geardyn.io import read_dataset
from geardyn.plotting.maps import plot_map
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    plot_map(read_dataset(snakemake.input[0]), snakemake.params.sweeps,  # noqa: F821
             snakemake.params.figures, [snakemake.output.pdf, snakemake.output.png])  # noqa: F821
