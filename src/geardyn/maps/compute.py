"""One map tile (outer block × inner chunk), integrated and labelled (docs/maps.md).

A tile runs, for every row of its block, the chains of its inner chunk of the row's
sweep in one :func:`geardyn.dynamics.sweep.run_chunks` batch (the bits of a chunk do not
depend on its batch mates, so a row equals that sweep's chunk) and labels each row with :func:`geardyn.analysis.record_extension.analyse_chunk` (record extension
``maps.<name>.extend_record``).  Only the per-value summaries are kept (no Poincaré points).
"""

from __future__ import annotations

import json
from typing import Mapping

import numpy as np
import xarray as xr

from ..analysis.record_extension import analyse_chunk
from ..dynamics.chunks import chunk_plans, sweep_values
from ..dynamics.parameters import GearModel
from ..dynamics.slices import solver_settings
from ..dynamics.sweep import ChunkJob, run_chunks
from ..jobs import open_inputs, write_output
from ..sweepable import PARAMETERS
from .grid import block_range, outer_values, row_sweep

# per-value variables of a map: from the row's indicators and from its sweep summaries
INDICATOR_VARIABLES = ("regime", "period_n", "lle", "k01", "indicators_agree", "record_periods")
SWEEP_VARIABLES = ("dynamic_factor", "separation_fraction", "status")
DIMS = ("direction", "row", "value")


def row_config(config: Mapping, name: str, outer_value: float) -> dict:
    """The config of the map row at ``outer_value`` as a one-parameter sweep named
    ``name``: the model sections, the row's sweep and the map's record extension."""
    spec = config["maps"][name]
    return {**config, "sweeps": {name: row_sweep(spec, outer_value)},
            "analysis": {**config.get("analysis", {}), "extend_record": spec["extend_record"]}}


def map_tile(config: Mapping, name: str, block: int, chunk: int, mesh_stiffness=None,
             friction_table=None) -> xr.Dataset:
    """Integrate and label tile (``block``, ``chunk``) of map ``name``."""
    spec = config["maps"][name]
    j0, j1 = block_range(spec, block)
    outer = outer_values(spec)[j0:j1]
    rows = [row_config(config, name, o) for o in outer]
    sweep = rows[0]["sweeps"][name]
    model = GearModel.from_config(config, mesh_stiffness, friction_table)
    bases = [model.with_scalars(r["sweeps"][name]["set"]) for r in rows]
    chunks = run_chunks([ChunkJob(base, name, r["sweeps"][name], chunk)
                         for r, base in zip(rows, bases)], config["solver"])
    out = {k: [] for k in INDICATOR_VARIABLES + SWEEP_VARIABLES}
    attrs = {}
    for cfg, ds in zip(rows, chunks):
        ind = analyse_chunk(ds, cfg, mesh_stiffness, friction_table)
        for k in out:
            src = ind if k in INDICATOR_VARIABLES else ds
            out[k].append(src[k].transpose("direction", "value").values)
            attrs[k] = dict(src[k].attrs)
    i0, i1, directions, _ = chunk_plans(sweep, chunk)
    values = sweep_values(sweep)
    inner, outer_p = PARAMETERS[sweep["parameter"]], PARAMETERS[spec["outer"]["parameter"]]
    tile = xr.Dataset(
        {k: (DIMS, np.stack(v, axis=1), attrs[k]) for k, v in out.items()},
        coords={
            "direction": ("direction", list(directions),
                          {"long_name": "continuation direction of the rows' sweeps"}),
            "row": ("row", np.arange(j0, j1, dtype=np.int32),
                    {"long_name": "index of the outer parameter value", "units": "1"}),
            "value": ("value", np.arange(i0, i1, dtype=np.int32),
                      {"long_name": "index of the inner (swept) parameter value", "units": "1"}),
            "outer_value": ("row", outer, {"long_name": outer_p.long_name, "units": outer_p.unit}),
            "inner_value": ("value", values[i0:i1],
                            {"long_name": inner.long_name, "units": inner.unit}),
        })
    tile.attrs.update({"map": name, "block": block, "chunk": chunk, **_map_attrs(spec)})
    return tile


def _map_attrs(spec: Mapping) -> dict:
    inner, outer = spec["inner"]["parameter"], spec["outer"]["parameter"]
    return {"inner_parameter": inner, "outer_parameter": outer,
            "inner_units": PARAMETERS[inner].unit, "outer_units": PARAMETERS[outer].unit,
            "fixed_scalars_json": json.dumps(spec.get("set", {}), sort_keys=True)}


def run_map_tile(config, inputs, outputs, *, map, block, chunk, log=None, **_):
    """Entry point of the ``map_tile`` stage: integrate and label tile (``block``,
    ``chunk``) of map ``map``."""
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = map_tile(config, map, int(block), int(chunk), mesh_stiffness=stiffness,
                  friction_table=friction)
    if log:
        codes, counts = np.unique(ds.status.values, return_counts=True)
        log.info("map %s tile (%s, %s): %d rows x %d values x %d directions, indicators "
                 "agree on %.1f %%, %d extended, status counts %s", map, block, chunk,
                 ds.sizes["row"], ds.sizes["value"], ds.sizes["direction"],
                 100 * float(ds.indicators_agree.mean()),
                 int((ds.record_periods > config["solver"]["recorded_periods"]).sum()),
                 dict(zip(codes.tolist(), counts.tolist())))
    write_output("tile", ds, outputs, config=config, solver=solver_settings(config),
                 map=map, block=int(block), chunk=int(chunk))
    return {"tile": ds}
