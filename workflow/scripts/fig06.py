"""Snakemake script of rule `fig06`: μ against S_r for four friction models (paper Fig. 6)."""

from geardyn.io import read_dataset
from geardyn.plotting.fig06 import plot_fig06
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    plot_fig06(read_dataset(snakemake.input[0]), snakemake.params.figures, snakemake.output)  # noqa: F821
