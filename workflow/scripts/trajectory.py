"""Integrate one case and write its time history (rule trajectory)."""
from geardyn.dynamics.cli import solver_settings
from geardyn.dynamics.sweep import point, trajectory_dataset
from geardyn.io import read_named, write_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    config, case = dict(snakemake.params.model), snakemake.params.case
    log.info("case %s: %s", snakemake.wildcards.case, case["set"])
    stiffness, friction = read_named(snakemake.input, "mesh_stiffness", "friction_table")
    model, res = point(config, case["set"], stiffness, record_trajectory=True,
                       friction_table=friction)
    ds = trajectory_dataset(model, res, snakemake.wildcards.case)
    write_dataset(ds, snakemake.output[0], title=f"Trajectory of case {snakemake.wildcards.case}",
                  config={**config, "case": case}, solver=solver_settings(config))
