"""Basin studies of the gear model (geardyn.basins.compute): a linear regime with a single
basin, the test study at Ω = 0.95 where fig09b's up and down sweeps end on different
attractors, determinism, and bad input refused before any integration."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from geardyn.basins.compute import basin_study
from geardyn.config import load_config
from geardyn.errors import ConfigError
from geardyn.io import write_dataset

REPO = Path(__file__).resolve().parents[2]
TEST_CONFIG = REPO / "config" / "test.yaml"


def study(name: str = "t", **spec) -> list[str]:
    """``--set`` overrides adding basin study ``name`` (flow YAML)."""
    return [f"basins.{name}={json.dumps(spec)}"]


SMALL = dict(x={"coordinate": "x_sp", "start": -0.5, "stop": 0.5, "points": 10},
             y={"coordinate": "x_sp_velocity", "start": -0.5, "stop": 0.5, "points": 10},
             transient_periods=300, recorded_periods=32)


def test_linear_regime_has_one_basin_of_fraction_one():
    """Reference: with a 0.1 µm transmission error (80 times below the study's), no friction
    and initial conditions within ±0.5 b_c of the static equilibrium, the teeth never
    separate (the mesh deflection X_sp − b_h ≈ 47 b_c stays positive), so the model is a
    linear damped system with mesh-periodic coefficients: a unique, stable period-1
    response attracts every initial condition (fraction exactly 1, entropy 0)."""
    cfg = load_config(TEST_CONFIG, study(**SMALL, set={"omega": 0.95, "friction_coefficient": 0.0,
                                                       "ste_amplitude": 1.0e-7}))
    ds = basin_study(cfg, "t")
    assert ds.sizes["attractor"] == 1
    assert int(ds.attractor_period[0]) == 1 and ds.basin.attrs["flag_meanings"] == "a0_period_1"
    assert float(ds.grid_fraction[0]) == 1.0 and float(ds.grid_fraction_error[0]) == 0.0
    assert float(ds.basin_entropy) == 0.0 and float(ds.boundary_basin_entropy) == 0.0
    assert np.all(ds.lle.values < -0.01)   # contracting: the analysis' lle_tol default


@pytest.fixture(scope="module")
def hysteresis_study():
    cfg = load_config(TEST_CONFIG)
    return basin_study(cfg, "fig09b_095")


def test_test_study_shows_coexisting_attractors(hysteresis_study):
    """At Ω = 0.95, μ0 = 0.05 the test config's up sweep ends on period 1 (rms X_sp 87.7)
    and the down sweep on another attractor (rms 76.5; measured with ``geardyn.api.sweep``
    of Ω over 0.8-1.2, 9 values, both directions):
    the basin picture must hold at least two attractors, each with a basin of more than one
    grid point, and the Sobol fractions must agree with the grid's within three combined
    binomial standard errors."""
    ds = hysteresis_study
    assert ds.sizes["attractor"] >= 2
    # the up sweep's period-1 attractor is one of them
    assert 1 in ds.attractor_period.values.tolist()
    counts = np.bincount(ds.basin.values.ravel(), minlength=ds.sizes["attractor"])
    assert (counts > 1).sum() >= 2, counts
    assert float(ds.grid_fraction.sum()) == pytest.approx(1.0, abs=1e-12)
    diff = np.abs(ds.grid_fraction - ds.sample_fraction)
    assert np.all(diff <= 3 * np.hypot(ds.grid_fraction_error, ds.sample_fraction_error))
    assert 0.0 < float(ds.basin_entropy) <= float(ds.boundary_basin_entropy) <= np.log(
        ds.sizes["attractor"])


def test_same_seed_same_bytes(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "0")
    spec = dict(SMALL, transient_periods=20, recorded_periods=8, set={"omega": 0.95},
                samples={"points": 16, "seed": 7})
    cfg = load_config(TEST_CONFIG, study(**spec))
    paths = []
    for k in range(2):
        paths.append(write_dataset(basin_study(cfg, "t"), tmp_path / f"b{k}.nc", title="t",
                                   config=cfg["basins"], command="test"))
    assert paths[0].read_bytes() == paths[1].read_bytes()
    other = basin_study(load_config(TEST_CONFIG, study(**{**spec, "samples": {"points": 16,
                                                                             "seed": 8}})), "t")
    first = basin_study(cfg, "t")
    assert not np.array_equal(first.sample_state.values, other.sample_state.values)
    assert np.array_equal(first.basin.values, other.basin.values)   # the grid is not random


AXIS = {"coordinate": "x_sp", "start": -1.0, "stop": 1.0, "points": 10}
VEL = {**AXIS, "coordinate": "x_sp_velocity"}
BAD = [
    ("unknown_coordinate", {"x": {**AXIS, "coordinate": "x_s"}, "y": VEL},
     ["basins.t.x.coordinate", "x_s"]),
    ("zero_width_axis", {"x": {**AXIS, "stop": -1.0}, "y": VEL},
     ["basins.t.x.start", "-1.0", "must be <"]),
    ("zero_width_sample_box", {"x": AXIS, "y": VEL,
                               "samples": {"points": 8,
                                           "box": {"y_s": {"start": 0.5, "stop": 0.5}}}},
     ["basins.t.samples.box.y_s.start", "0.5"]),
    ("non_finite", {"x": {**AXIS, "stop": float("inf")}, "y": VEL}, ["basins.t.x.stop"]),
    ("same_coordinates", {"x": AXIS, "y": AXIS}, ["basins.t.y.coordinate", "allowed"]),
    ("base_on_the_plane", {"x": AXIS, "y": VEL, "base": {"x_sp": 1.0}},
     ["basins.t.base.x_sp", "allowed"]),
    ("fewer_than_two_entropy_boxes", {"x": {**AXIS, "points": 9}, "y": VEL},
     ["basins.t.x.points", "9", ">= 10"]),
    ("unknown_scalar", {"x": AXIS, "y": VEL, "set": {"speed": 1.0}}, ["basins.t.set", "speed"]),
]


@pytest.mark.parametrize(("spec", "fragments"), [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_bad_input_is_refused_naming_the_key(spec, fragments):
    config = yaml.safe_load(TEST_CONFIG.read_text())
    config["basins"] = {"t": spec}
    with pytest.raises(ConfigError) as info:
        load_config(None, updates=config)
    message = str(info.value)
    assert all(f in message for f in fragments), message
    # one problem, one line (after the "invalid configuration:" header of several)
    assert len([ln for ln in message.splitlines() if "basins.t" in ln]) == 1, message


def test_cli_refuses_a_bad_study_or_name_in_one_line(tmp_path):
    config = yaml.safe_load(TEST_CONFIG.read_text())
    config["basins"] = {"t": {"x": {**AXIS, "stop": -1.0}, "y": VEL}}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(config))
    env = {**os.environ, "PYTHONPATH": str(REPO / "src")}
    for args in (["--config", str(path), "--basin", "t"],
                 ["--config", str(TEST_CONFIG), "--basin", "nope"]):
        proc = subprocess.run([sys.executable, "-m", "geardyn.cli", "basins", *args, "--out",
                               str(tmp_path / "o.nc")], capture_output=True, text=True,
                              env=env, timeout=120)
        assert proc.returncode == 2, proc.stderr
        # no traceback: the problem on one line (config problems under the project's
        # "invalid configuration:" header, as every config error of the CLI)
        lines = proc.stderr.strip().splitlines()
        assert "Traceback" not in proc.stderr and len(lines) <= 2, proc.stderr
        assert len([ln for ln in lines if "basins.t.x.start" in ln or "'nope'" in ln]) == 1
        assert not (tmp_path / "o.nc").exists()


def test_cost_estimate_counts_every_state_of_a_study():
    from geardyn.config import cost_estimate

    cfg = load_config(TEST_CONFIG)
    spec = cfg["basins"]["fig09b_095"]
    part = next(p for p in cost_estimate(cfg) if p["part"] == "basins.fig09b_095")
    states = 16 * 16 + 64   # config/test.yaml: the grid and the Sobol samples
    assert part["steps"] == states * (spec["transient_periods"] + spec["recorded_periods"]) \
        * cfg["solver"]["steps_per_period"]
    assert part["record_bytes"] == states * spec["recorded_periods"] * 6 * 8
