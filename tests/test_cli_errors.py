"""Every error path of the geardyn command: exit status 2, one line on stderr naming the
option and what is allowed, no traceback; and output into a pipe that closes early."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from geardyn.io import write_dataset

ROOT = Path(__file__).resolve().parents[1]
TEST_CONFIG = str(ROOT / "config" / "test.yaml")
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                    os.environ.get("PYTHONPATH", "")])}
EHL = ["ehl", "--load-per-width", "2.0e5", "--radius", "0.01", "--u-mean", "2.0"]


def geardyn(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "geardyn.cli", *args], capture_output=True,
                          text=True, env=ENV, cwd=ROOT, timeout=300)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    (d / "bad.yaml").write_text("run: test\ndynamics: {omega: [1,\n", encoding="utf-8")
    (d / "text.nc").write_text("not a NetCDF file\n", encoding="utf-8")
    ds = xr.Dataset({f"v{i}": ("x", np.arange(3.0), {"units": "m", "long_name": f"v {i}"})
                     for i in range(40)},
                    coords={"x": ("x", np.arange(3), {"units": "1", "long_name": "index"})})
    write_dataset(ds, d / "small.nc", title="CLI test dataset", config={})
    return d


# (arguments, words the message must contain); {d} is the fixture's directory
CASES = [
    (["config", "--config", "{d}/missing.yaml"], ["--config", "missing.yaml", "no such file"]),
    (["config", "--config", "{d}/bad.yaml"], ["--config", "invalid YAML", "line"]),
    (["config", "--set", "dynamics.omega=[1,"], ["--set", "invalid YAML"]),
    (["point", "--config", TEST_CONFIG, "--mesh-stiffness", "{d}/missing.nc"],
     ["--mesh-stiffness", "missing.nc", "no such file"]),
    (["point", "--config", TEST_CONFIG, "--mesh-stiffness", "{d}/text.nc"],
     ["--mesh-stiffness", "text.nc", "not a readable NetCDF"]),
    (["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a", "--chunk", "5", "--of", "2",
      "--out", "{d}/o.nc"], ["--chunk 5", "allowed: 0 to 1"]),
    (["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a", "--chunk", "-1",
      "--out", "{d}/o.nc"], ["--chunk", "-1", ">= 0"]),
    (["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a", "--of", "0",
      "--out", "{d}/o.nc"], ["--of", "0", ">= 1"]),
    # config/test.yaml: fig09a has 12 points
    (["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a", "--of", "100",
      "--out", "{d}/o.nc"], ["--of 100", "12 points", "allowed: 1 to 12"]),
    (["sweep", "--config", TEST_CONFIG, "--sweep", "nosuch", "--out", "{d}/o.nc"],
     ["--sweep", "nosuch", "allowed"]),
    (["trajectory", "--config", TEST_CONFIG, "--case", "nosuch", "--out", "{d}/o.nc"],
     ["--case", "nosuch", "allowed"]),
    (["model-variant", "--config", TEST_CONFIG, "--variant", "nosuch", "--out", "{d}/v"],
     ["--variant", "nosuch", "model_variants.variants", "allowed: current"]),
    ([*EHL, "--slide-roll", "-5"], ["--slide-roll", "-5", "-2 <= S_r <= 2"]),
    ([*EHL[:2], "-1", *EHL[3:]], ["load_per_width", "-1"]),
    # config/test.yaml: accounting.friction_gain.gains [1.0, 4.0]
    (["friction-gain", "--config", TEST_CONFIG, "--gain", "3", "--out", "{d}/g"],
     ["friction gain 3.0", "accounting.friction_gain.gains", "allowed: 1, 4"]),
    (["paper-accounting", "--config", TEST_CONFIG, "--results", "{d}/norun", "--out",
      "{d}/a.csv"], ["--results", "norun", "regimes_vs_paper.csv is missing"]),
    (["describe-dataset", "{d}/missing.nc"], ["missing.nc", "no such file"]),
    (["verify-archive", "{d}"], ["SHA256SUMS"]),
]


@pytest.mark.parametrize("args, words", CASES, ids=[" ".join(c[0][:2]) + f" #{i}"
                                                     for i, c in enumerate(CASES)])
def test_error_is_one_line_with_status_2(files, args, words):
    res = geardyn(*[a.format(d=files) for a in args])
    assert res.returncode == 2, res.stderr
    assert "Traceback" not in res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    for w in words:
        assert w in lines[0], lines[0]


def test_output_into_a_closed_pipe_is_quiet(files):
    # 30 copies of a 40-variable table: more than a pipe buffer, so `head` closes early
    cmd = (f"{sys.executable} -m geardyn.cli describe-dataset "
           + " ".join([str(files / "small.nc")] * 30) + " | head -n 2")
    res = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True,
                         env=ENV, cwd=ROOT, timeout=300)
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    assert len(res.stdout.splitlines()) == 2


def test_help_describes_every_command():
    top = geardyn("--help").stdout
    assert "`" not in top
    for command in ("config", "sweep", "point", "trajectory", "model-variant", "stiffness", "ehl",
                    "friction-table", "backlash", "archive", "verify-archive",
                    "describe-dataset", "agreement", "validation", "ehl-verification",
                    "basins"):
        res = geardyn(command, "--help")
        assert res.returncode == 0, command
        # the line after the usage block is the command's description
        body = res.stdout.split("\n\n")
        assert len(body) > 2 and body[1].strip() and not body[1].startswith("options"), command


def test_json_output_is_strict_json():
    # at Ω = 2.0 of the test study the 0-1 statistic is not computed (NaN inside geardyn,
    # measured): it must print as null, since the bare NaN token is not JSON (RFC 8259)
    # and strict parsers reject it
    import json

    res = geardyn("point", "--config", TEST_CONFIG, "--set", "dynamics.omega=2.0", "--json")
    assert res.returncode == 0, res.stderr

    def refuse(token):
        raise ValueError(f"non-JSON token {token}")

    summary = json.loads(res.stdout, parse_constant=refuse)
    assert summary["k01"] is None
    assert isinstance(summary["lle"], float)
