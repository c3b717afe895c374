"""Snakemake script of rule `fig03`: the W–M backlash for D = 1.1 … 1.9 (paper Fig. 3)."""

from geardyn.io import read_dataset
from geardyn.plotting.fig03 import plot_fig03
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    plot_fig03(read_dataset(snakemake.input[0]), snakemake.params.figures, snakemake.output)  # noqa: F821
