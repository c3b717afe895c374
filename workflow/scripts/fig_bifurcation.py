"""Draw one bifurcation figure (rules fig09, fig11, fig13)."""
from geardyn.io import read_dataset
from geardyn.logs import log_to
from geardyn.plotting.bifurcation import plot_bifurcation

with log_to(snakemake.log[0]):
    plot_bifurcation([read_dataset(p) for p in snakemake.input.sweeps], snakemake.params.panels,
                     snakemake.params.figures, [snakemake.output.pdf, snakemake.output.png],
                     continuations=[read_dataset(p) for p in snakemake.input.continuations])
