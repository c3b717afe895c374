"""Draw one bifurcation figure (rules fig09, fig11, fig13)."""
from geardyn.io import read_dataset
from geardyn.plotting.bifurcation import plot_bifurcation
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):
    plot_bifurcation([read_dataset(p) for p in snakemake.input.sweeps], snakemake.params.panels,
                     snakemake.params.figures, [snakemake.output.pdf, snakemake.output.png],
                     continuations=[read_dataset(p) for p in snakemake.input.continuations])
