"""Continue the periodic orbits of one sweep (rule continuation_sweep)."""
from geardyn.continuation.sweep import continue_sweep, write_continuation
from geardyn.io import read_named
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    name = snakemake.wildcards.sweep
    config = {**snakemake.params.model, "sweeps": {name: snakemake.params.sweep}}
    stiffness, friction = read_named(snakemake.input, "mesh_stiffness", "friction_table")
    ds = continue_sweep(config, name, mesh_stiffness=stiffness, friction_table=friction)
    log.info("%d branches, %d points, %d bifurcation points", ds.sizes["branch"],
             ds.sizes["point"], ds.sizes["bifurcation"])
    write_continuation(ds, snakemake.output[0], config, name)
