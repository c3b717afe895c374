"""Regime indicators of one sweep chunk, extending records where they disagree (rule analyse_chunk)."""
import json

from geardyn.dynamics.analyse import analyse_chunk
from geardyn.io import read_dataset, read_named, write_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    name = snakemake.wildcards.sweep
    config = {**snakemake.params.model, "sweeps": {name: snakemake.params.sweep},
              "analysis": snakemake.params.analysis}
    stiffness, friction = read_named(snakemake.input, "mesh_stiffness", "friction_table")
    chunk = read_dataset(snakemake.input.chunk)
    ds = analyse_chunk(chunk, config, mesh_stiffness=stiffness, friction_table=friction)
    extended = int((ds.record_periods > chunk.sizes["period"]).sum())
    log.info("chunk %s: indicators agree on %.1f %% of %d values; %d extended",
             snakemake.wildcards.chunk, 100 * float(ds.indicators_agree.mean()),
             ds.indicators_agree.size, extended)
    write_dataset(ds, snakemake.output[0], title=f"Sweep {name}, chunk "
                  f"{snakemake.wildcards.chunk}: regime indicators",
                  config=config, solver=json.loads(chunk.attrs["solver_json"]))
