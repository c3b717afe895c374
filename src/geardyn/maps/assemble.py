"""The map dataset: the tiles of a map joined on the grid, and where its up and down
runs disagree (docs/maps.md, "Dataset")."""

from __future__ import annotations

from typing import Sequence

import numpy as np
import xarray as xr

from ..analysis.periodicity import MAX_PERIOD
from ..dynamics.slices import solver_settings
from ..jobs import open_inputs, write_output
from .compute import DIMS

HYSTERESIS_RTOL = 1.0e-2
"""Relative difference of the dynamic factor above which equal periods of the two
directions count as different attractors: the same periodic attractor reached from both
sides agrees to the integration error (< 1e-6), distinct ones (jumps) differ by percents."""
HYSTERESIS_MEANINGS = "same_response same_period_other_response other_regime"


def assemble_map(tiles: Sequence[xr.Dataset]) -> xr.Dataset:
    """Join the tiles of one map (checking that they tile the grid once) into the map
    dataset: both parameters, named as in the config (SI), are dimension coordinates."""
    first = tiles[0]
    n_rows = sum(t.sizes["row"] for t in tiles if int(t["value"][0]) == 0)
    n_values = sum(t.sizes["value"] for t in tiles if int(t["row"][0]) == 0)
    n_dir = first.sizes["direction"]
    seen = np.zeros((n_rows, n_values), dtype=int)
    data = {k: np.zeros((n_dir, n_rows, n_values), dtype=first[k].dtype) for k in first.data_vars}
    outer, inner = np.full(n_rows, np.nan), np.full(n_values, np.nan)
    for t in tiles:
        rows, vals = t["row"].values, t["value"].values
        if rows.max() >= n_rows or vals.max() >= n_values:
            raise ValueError(f"map {first.attrs['map']}: tile ({t.attrs['block']}, "
                             f"{t.attrs['chunk']}) lies outside the grid of the first row/column")
        seen[np.ix_(rows, vals)] += 1
        for k in data:
            data[k][:, rows[:, None], vals[None, :]] = t[k].transpose(*DIMS).values
        outer[rows], inner[vals] = t["outer_value"].values, t["inner_value"].values
    if not np.all(seen == 1):
        raise ValueError(f"map {first.attrs['map']}: tiles do not cover every (row, value) "
                         "exactly once")
    a = first.attrs
    op, ip = a["outer_parameter"], a["inner_parameter"]
    ds = xr.Dataset(
        {k: (("direction", op, ip), v, dict(first[k].attrs)) for k, v in data.items()},
        coords={"direction": first["direction"],
                op: (op, outer, dict(first["outer_value"].attrs)),
                ip: (ip, inner, dict(first["inner_value"].attrs))})
    ds.attrs.update({k: v for k, v in a.items() if k not in ("block", "chunk")})
    if set(ds["direction"].values) == {"up", "down"}:
        ds["hysteresis"] = hysteresis(ds)
    return ds


def hysteresis(ds: xr.Dataset) -> xr.DataArray:
    """Where the up and down runs disagree: 0 same response, 1 the same period but a
    dynamic factor differing by more than :data:`HYSTERESIS_RTOL` (another periodic
    attractor, e.g. across a jump), 2 different regimes.  Two chaotic or quasi-periodic
    runs count as the same response: their dynamic factors are finite-record statistics."""
    up, down = ds.sel(direction="up"), ds.sel(direction="down")
    other_regime = (up["regime"] != down["regime"]).values
    periodic = ((up["regime"] >= 1) & (up["regime"] <= MAX_PERIOD)).values
    f_up, f_down = up["dynamic_factor"].values, down["dynamic_factor"].values
    scale = np.maximum(np.abs(f_up), np.abs(f_down))
    other_response = periodic & (np.abs(f_up - f_down) > HYSTERESIS_RTOL * scale)
    code = np.where(other_regime, 2, np.where(other_response, 1, 0)).astype(np.int8)
    return xr.DataArray(code, dims=up["regime"].dims, attrs={
        "long_name": "disagreement of the up and down runs (coexisting attractors)",
        "units": "1", "flag_values": np.array([0, 1, 2], dtype=np.int8),
        "flag_meanings": HYSTERESIS_MEANINGS,
        "comment": f"1: equal periods, dynamic factors differ by > {HYSTERESIS_RTOL:g} relative"})


def run_assemble_map(config, inputs, outputs, *, map, log=None, **_):
    """Entry point of the ``assemble_map`` stage: join the tiles of one map into its dataset."""
    (tiles,) = open_inputs(inputs, "tiles")
    ds = assemble_map(tiles)
    if log:
        log.info("map %s: %d tiles, %s; indicators agree on %.1f %%", map, len(tiles),
                 dict(ds.sizes), 100 * float(ds["indicators_agree"].mean()))
    write_output("map", ds, outputs, config=config, solver=solver_settings(config), map=map)
    return {"map": ds}
