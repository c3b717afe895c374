"""Join the chunks of one sweep and their indicators (rule assemble_sweep)."""
import json

from geardyn.dynamics.analyse import with_indicators
from geardyn.dynamics.sweep import assemble, by_parameter
from geardyn.io import read_dataset, write_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    parts = [read_dataset(p) for p in snakemake.input.chunks]
    analysed = [read_dataset(p) for p in snakemake.input.indicators]
    ds = by_parameter(with_indicators(assemble(parts), assemble(analysed)))
    log.info("assembled %d chunks, %d values; indicators agree on %.1f %%", len(parts),
             ds.sizes[ds.attrs["parameter"]], 100 * float(ds["indicators_agree"].mean()))
    write_dataset(ds, snakemake.output[0],
                  title=f"Bifurcation diagram data, sweep {snakemake.wildcards.sweep}",
                  config=json.loads(analysed[0].attrs["config_json"]),
                  solver=json.loads(parts[0].attrs["solver_json"]))
