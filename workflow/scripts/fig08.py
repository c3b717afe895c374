"""Snakemake script of rule `fig08`: LTCA vs Ishikawa, and K(φ) with friction (paper Fig. 8)."""

from geardyn.io import read_dataset
from geardyn.plotting.fig08 import plot_fig08
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    plot_fig08(read_dataset(snakemake.input[0]), snakemake.params.figures, snakemake.output)  # noqa: F821
