"""The public API (geardyn.api, re-exported by ``geardyn``): the four tasks of a new user
in a dozen lines, equal to the bit to what the CLI and the workflow compute."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import geardyn as gd

REPO = Path(__file__).resolve().parents[2]
TEST = str(REPO / "config" / "test.yaml")


def test_the_four_tasks_in_a_dozen_lines():
    # what a user types: only names of the top-level package
    k = gd.mesh_stiffness(TEST)
    p = gd.point(TEST, mesh_stiffness=k, dynamics__omega=2.0)
    ds = gd.sweep(TEST, parameter="omega", values=(1.0, 3.0, 20), directions=["up"],
                  fixed={"friction_coefficient": 0.05}, mesh_stiffness=k)
    o = gd.orbit(TEST, mesh_stiffness=k, dynamics__omega=1.0)
    assert float(k["stiffness_mean"].sel(friction_coefficient=0.0)) > 1e8   # N/m
    assert p["omega"] == pytest.approx(2.0) and p["status"] == 0
    assert ds.sizes["omega"] == 20 and list(ds["direction"].values) == ["up"]
    assert "regime" in ds and ds["poincare"].dims[-1] == "state"
    assert o.period == 1 and len(o.multipliers) == len(o.poincare) == 6 and o.stable == (
        max(abs(m) for m in o.multipliers) < 1.0)


def test_a_named_sweep_equals_the_cli_dataset(tmp_path):
    """`geardyn.sweep(config, name)` is the `geardyn sweep` dataset (and so the
    workflow's bifurcation dataset, tests/workflow/test_pipeline.py) to the bit."""
    from geardyn.io import read_dataset

    out = tmp_path / "b.nc"
    subprocess.run([sys.executable, "-m", "geardyn.cli", "sweep", "--config", TEST,
                    "--sweep", "fig11a", "--out", str(out)], check=True, capture_output=True)
    on_disk = read_dataset(out)
    in_memory = gd.sweep(TEST, "fig11a")
    for name in in_memory.data_vars:
        np.testing.assert_array_equal(in_memory[name].values, on_disk[name].values, err_msg=name)
    assert set(in_memory.dims) == set(on_disk.dims)


def test_point_and_orbit_equal_the_cli_payloads():
    from geardyn.commands import _json_safe   # the CLI's printer: NaN as null

    cli = subprocess.run([sys.executable, "-m", "geardyn.cli", "orbit", "--config", TEST,
                          "--set", "dynamics.omega=1.0", "--json"], check=True,
                         capture_output=True, text=True)
    assert json.loads(cli.stdout) == _json_safe(gd.orbit(TEST, dynamics__omega=1.0).as_json())
    cli = subprocess.run([sys.executable, "-m", "geardyn.cli", "point", "--config", TEST,
                          "--set", "dynamics.omega=2.0", "--json"], check=True,
                         capture_output=True, text=True)
    assert json.loads(cli.stdout) == _json_safe(gd.point(TEST, dynamics__omega=2.0))


def test_plotting_draws_a_dataset_as_plain_xarray_opens_it(tmp_path):
    """Plain ``xarray.open_dataset`` shows string labels on ``<name>_index`` dimensions;
    the plotting helpers take that layout as they take the in-memory one."""
    import matplotlib

    matplotlib.use("Agg")
    from geardyn.io import write_dataset

    ds = gd.sweep(TEST, parameter="omega", values=(1.5, 2.5, 8), directions=["up", "down"])
    path = tmp_path / "s.nc"
    write_dataset(ds, path, title="ad-hoc sweep", config={})
    with xr.open_dataset(path) as plain:
        assert "direction_index" in plain.dims
        ax = gd.plot_bifurcation(plain.load())
    assert len(ax.lines) >= 2


def test_config_values_are_validated_with_the_key_named():
    from geardyn.errors import ConfigError

    with pytest.raises(ConfigError, match="dynamics.omega"):
        gd.load_config(TEST, dynamics__omega=-1.0)
    assert gd.load_config({"solver": {"steps_per_period": 64}})["solver"]["steps_per_period"] == 64


def test_the_package_imports_nothing_until_a_function_is_used():
    """Every stage's code digest includes geardyn/__init__.py (the digest rule): the
    facade is resolved on first use, so importing geardyn loads no science."""
    code = ("import sys, geardyn; assert 'geardyn.api' not in sys.modules; geardyn.sweep; "
            "assert 'geardyn.api' in sys.modules; print(sorted(set(dir(geardyn)) & {'sweep', "
            "'orbit'}))")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True).stdout
    assert out.strip() == "['orbit', 'sweep']"
