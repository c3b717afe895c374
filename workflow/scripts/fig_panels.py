"""Draw one panel figure (rules fig10, fig12, fig14)."""
from geardyn.io import read_dataset
from geardyn.plotting.panels import plot_panels
from geardyn.jobs import workflow_job

with workflow_job(snakemake.log[0]):
    plot_panels([read_dataset(p) for p in snakemake.input], snakemake.params.panels,
                snakemake.params.figures, [snakemake.output.pdf, snakemake.output.png])
