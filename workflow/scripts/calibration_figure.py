"""Rule calibration_figure: the score landscape from the design and the refinement."""
from geardyn.calibration.jobs import read_json, validated
from geardyn.jobs import workflow_job
from geardyn.plotting.calibration import calibration_landscape

with workflow_job(snakemake.log[0]):  # noqa: F821 - injected by Snakemake
    calibration_landscape(validated(snakemake.params.config),  # noqa: F821
                          [read_json(p) for p in snakemake.input.design],  # noqa: F821
                          read_json(snakemake.input.refinement),  # noqa: F821
                          [snakemake.output.pdf, snakemake.output.png])  # noqa: F821
