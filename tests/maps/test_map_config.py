"""Map checks without integrating: bad `maps` config and CLI arguments are one-line
errors naming the key or option; the hysteresis codes; the sweeps drawn on a map."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from geardyn.analysis.regimes import CHAOTIC
from geardyn.config import load_config
from geardyn.errors import ConfigError
from geardyn.maps.assemble import HYSTERESIS_RTOL, hysteresis
from geardyn.maps.grid import sweeps_in_plane

ROOT = Path(__file__).resolve().parents[2]
TEST_CONFIG = str(ROOT / "config" / "test.yaml")
M = "maps.speed_friction"


@pytest.mark.parametrize("sets, key", [
    ([f"{M}.inner.stop=0.4"], f"{M}.inner.start"),
    ([f"{M}.outer.start=-0.1"], f"{M}.outer.start"),
    ([f"{M}.outer.parameter=omega"], f"{M}.outer.parameter"),
    ([f"{M}.set={{friction_coefficient: 0.1}}"], f"{M}.set.friction_coefficient"),
    ([f"{M}.outer.blocks=9"], f"{M}.outer.blocks"),
    ([f"{M}.extend_record=[24]"], f"{M}.extend_record"),
    ([f"{M}.inner.parameter=stiffness"], f"{M}.inner.parameter"),
])
def test_bad_map_config_names_the_key(sets, key):
    with pytest.raises(ConfigError) as err:
        load_config(TEST_CONFIG, sets)
    assert key in str(err.value)


def test_a_single_row_map_is_allowed():
    cfg = load_config(TEST_CONFIG, [f"{M}.outer.points=1", f"{M}.outer.blocks=1",
                                    f"{M}.outer.stop=0.0"])
    assert cfg["maps"]["speed_friction"]["outer"]["points"] == 1


def _geardyn(*args):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                        os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-m", "geardyn.cli", *args], capture_output=True,
                          text=True, env=env, cwd=ROOT, timeout=300)


@pytest.mark.parametrize("args, words", [
    (["--map", "nosuch"], ["--map", "nosuch", "allowed: speed_friction"]),
    (["--map", "speed_friction", "--block", "2", "--chunk", "0"], ["--block 2", "allowed: 0 to 1"]),
    (["--map", "speed_friction", "--block", "0"], ["--block or --chunk alone"]),
])
def test_cli_errors_are_one_line(tmp_path, args, words):
    res = _geardyn("map", "--config", TEST_CONFIG, *args, "--out", str(tmp_path / "m.nc"))
    assert res.returncode == 2 and "Traceback" not in res.stderr, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert all(w in lines[0] for w in words), lines[0]


def test_hysteresis_codes():
    """Hand-made up/down labels: equal (0), period 1 with dynamic factors 2 % apart (1,
    above the 1 % threshold), 0.5 % apart (0), different regimes (2), both chaotic with
    factors 20 % apart (0: a chaotic record's maximum is a finite-sample statistic)."""
    assert HYSTERESIS_RTOL == pytest.approx(0.01)
    chaos = CHAOTIC
    regime = np.array([[[1, 1, 1, 1, chaos]], [[1, 1, 1, chaos, chaos]]])
    factor = np.array([[[2.0, 2.0, 2.0, 2.0, 3.0]], [[2.0, 2.04, 2.01, 2.0, 3.6]]])
    ds = xr.Dataset({"regime": (("direction", "a", "b"), regime),
                     "dynamic_factor": (("direction", "a", "b"), factor)},
                    coords={"direction": ["up", "down"]})
    assert hysteresis(ds).values.tolist() == [[0, 1, 0, 2, 0]]


def test_sweeps_in_the_plane_of_the_test_map():
    """config/test.yaml: the Fig. 9 speed sweeps (μ0 = 0, 0.05, 0.09) are rows of the
    Ω × μ0 map; Fig. 13a (ζ = 0.05, the default) its column Ω = 2.4; Figs. 13b, c (other
    ζ) and the backlash sweeps (another parameter) are not in the plane."""
    got = {s["sweep"]: s["at"] for s in sweeps_in_plane(load_config(TEST_CONFIG), "speed_friction")}
    assert got == {"fig09a": 0.0, "fig09b": 0.05, "fig09c": 0.09, "fig13a": 2.4}
