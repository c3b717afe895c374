"""A map row is the one-parameter sweep at its outer value, to the bit; tiles cover the
grid once; the map dataset carries both parameters as coordinates with units.

One small map of config/test.yaml (12 speeds x 4 friction coefficients, 2 blocks x 2
chunks; ~10 s with the in-process mesh-stiffness stage)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from geardyn.analysis.stage import ANALYSE_CHUNK, ASSEMBLE_SWEEP
from geardyn.config import load_config
from geardyn.dynamics.stage import SWEEP_CHUNK
from geardyn.io import read_dataset, write_dataset
from geardyn.maps.assemble import assemble_map
from geardyn.maps.compute import INDICATOR_VARIABLES, SWEEP_VARIABLES, map_tile
from geardyn.maps.grid import outer_values, row_sweep, tiles
from geardyn.maps.stage import MAP_TILE

REPO = Path(__file__).resolve().parents[2]
NAME = "speed_friction"


@pytest.fixture(scope="module")
def config():
    return load_config(REPO / "config" / "test.yaml")


@pytest.fixture(scope="module")
def upstream(config):
    from geardyn.commands import upstream_datasets

    return upstream_datasets(MAP_TILE, config, {})


@pytest.fixture(scope="module")
def the_map(config, upstream):
    spec = config["maps"][NAME]
    return assemble_map([map_tile(config, NAME, b, k, **upstream) for b, k in tiles(spec)])


def _same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind == "f":
        return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))
    return np.array_equal(a, b)


@pytest.mark.parametrize("row", [0, 2])
def test_a_map_row_is_the_sweep_at_its_outer_value_to_the_bit(config, upstream, the_map, row):
    spec = config["maps"][NAME]
    outer = spec["outer"]["parameter"]
    value = outer_values(spec)[row]
    cfg = {**config, "sweeps": {"row": {**row_sweep(spec, value), "figure": "fig09",
                                        "panel": "z"}},
           "analysis": {**config["analysis"], "extend_record": spec["extend_record"]}}
    chunks, inds = [], []
    for k in range(spec["inner"]["chunks"]):   # the workflow's sweep_chunk + analyse_chunk
        c = SWEEP_CHUNK.run(SWEEP_CHUNK.config(cfg, sweep="row"), upstream, {}, sweep="row",
                            chunk=k)["chunk"]
        chunks.append(c)
        inds.append(ANALYSE_CHUNK.run(ANALYSE_CHUNK.config(cfg, sweep="row"),
                                      {**upstream, "chunk": c}, {}, sweep="row",
                                      chunk=f"{k:03d}")["indicators"])
    sweep = ASSEMBLE_SWEEP.run(ASSEMBLE_SWEEP.config(cfg, sweep="row"),
                               {"chunks": chunks, "indicators": inds}, {}, sweep="row")["bifurcation"]
    got = the_map.isel({outer: row})
    assert float(got[outer]) == value
    assert _same_bits(got["omega"].values, sweep["omega"].values)
    for var in INDICATOR_VARIABLES + SWEEP_VARIABLES:
        for d in ("up", "down"):
            assert _same_bits(got[var].sel(direction=d).values, sweep[var].sel(direction=d).values), \
                (var, d)


def test_the_block_decomposition_does_not_change_a_bit(config, upstream, the_map):
    """One block (all rows in one batch) against two: a chain's bits do not depend on its
    batch mates (tests/dynamics/test_sweep.py), so the maps are identical."""
    spec = {**config["maps"][NAME], "outer": {**config["maps"][NAME]["outer"], "blocks": 1}}
    cfg = {**config, "maps": {NAME: spec}}
    one = assemble_map([map_tile(cfg, NAME, 0, k, **upstream) for k in range(2)])
    for var in the_map.data_vars:
        assert _same_bits(one[var].values, the_map[var].values), var


def test_tiles_must_cover_the_grid_once(config, upstream):
    spec = config["maps"][NAME]
    parts = [map_tile(config, NAME, b, k, **upstream) for b, k in tiles(spec)]
    with pytest.raises(ValueError, match="exactly once"):
        assemble_map(parts[:-1])
    with pytest.raises(ValueError, match="exactly once"):
        assemble_map(parts + parts[-1:])


def test_the_map_dataset_has_both_parameters_as_coordinates_with_units(the_map, config, tmp_path):
    spec = config["maps"][NAME]
    path = tmp_path / "map.nc"
    write_dataset(the_map, path, title="map", config=config)
    ds = read_dataset(path)
    assert ds["regime"].dims == ("direction", "friction_coefficient", "omega")
    assert ds["omega"].attrs["units"] == "1" and ds["friction_coefficient"].attrs["units"] == "1"
    # the grid of the config: 4 rows of mu0 = 0 ... 0.09, 12 speeds 0.5 ... 3.5
    np.testing.assert_allclose(ds["friction_coefficient"], np.linspace(0.0, 0.09, 4), rtol=0, atol=1e-15)
    np.testing.assert_allclose(ds["omega"], np.linspace(0.5, 3.5, 12), rtol=0, atol=1e-15)
    assert ds.sizes["direction"] == len(spec["inner"]["directions"])
    for var in ("regime", "period_n", "lle", "k01", "dynamic_factor", "separation_fraction",
                "hysteresis"):
        assert ds[var].attrs["units"] == "1" and ds[var].attrs["long_name"], var
