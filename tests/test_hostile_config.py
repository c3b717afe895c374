"""Hostile configuration input: a config is data, read within stated bounds, and a study
too large to run is refused with its estimate (docs/threat_model.md, "Configuration
files").  Every case is refused by the ``geardyn`` command with one line and status 2,
in well under the bound of 2 s, and runs no code."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from geardyn import schema
from geardyn.config import MAX_PART_STEPS, cost_estimate, load_config
from geardyn.errors import ConfigError

REPO = Path(__file__).resolve().parents[1]
TEST_CONFIG = REPO / "config" / "test.yaml"


def _geardyn(*args, timeout=60):
    started = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "geardyn.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)
    return proc, time.monotonic() - started


def _bomb(levels: int = 9) -> str:
    """Ten aliases per level, ``levels`` levels: 10**levels strings from ~500 bytes."""
    lines = ['l0: &l0 ["x","x","x","x","x","x","x","x","x","x"]']
    lines += [f"l{k}: &l{k} [" + ",".join([f"*l{k - 1}"] * 10) + "]" for k in range(1, levels)]
    return "\n".join(lines) + "\n"


def _refused(path_or_args, *words):
    """Status 2, no traceback, one line per problem (the first names the file or says
    "invalid configuration:", the others are its "  - key ..." items), naming ``words``."""
    args = path_or_args if isinstance(path_or_args, list) else ["--config", path_or_args]
    proc, seconds = _geardyn("config", *args)
    assert proc.returncode == 2, proc.stderr[-2000:]
    lines = proc.stderr.strip().splitlines()
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert len(lines) == 1 or all(line.startswith("  - ") for line in lines[1:]), lines
    for w in words:
        assert w in proc.stderr, proc.stderr
    return proc.stderr.strip(), seconds


@pytest.mark.parametrize("name, text, words", [
    ("bomb", _bomb(), ["values once its aliases are expanded"]),
    ("recursive", "a: &a [1, *a]\n", ["inside its own anchor"]),
    ("deep", "a: " + "[" * 5000 + "]" * 5000 + "\n", ["nesting"]),
    ("deep_block", "".join(f"{'  ' * k}k{k}:\n" for k in range(60)) + "  " * 60 + "v: 1\n",
     [f"nesting deeper than {schema.MAX_CONFIG_DEPTH}"]),
    ("yte", "__use_yte__: true\nrun: ?open('MARKER', 'w').write('x') and 'paper'\n",
     ["'__use_yte__'", "is code"]),
    ("tag", "run: !!python/object/apply:os.system ['touch MARKER']\n", ["python/object"]),
    ("newline_run", 'run: "paper\\n"\n', ["'run'", "paper\\n"]),
    ("newline_sweep", 'sweeps: {"s\\n": {parameter: omega, start: 1.0, stop: 2.0, points: 4}}\n',
     ["key 'sweeps'", "'s\\n'"]),
])
def test_a_hostile_config_file_is_refused_quickly_in_one_line(tmp_path, name, text, words):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    os.chdir(tmp_path)   # a template or tag that ran would leave MARKER here
    line, seconds = _refused(path, *words)
    assert seconds < 10.0   # interpreter start included; the reading itself is checked below
    assert not (tmp_path / "MARKER").exists()


def test_the_bounded_reader_answers_an_alias_bomb_in_under_two_seconds():
    """The expansion is counted from the event stream, never built (10**9 values here)."""
    started = time.monotonic()
    with pytest.raises(ConfigError, match="aliases are expanded"):
        schema.read_yaml(_bomb(), "bomb")
    assert time.monotonic() - started < 2.0


def test_the_paper_study_is_well_inside_the_bounds():
    text = (REPO / "config" / "config.yaml").read_text()
    assert len(text.encode()) < schema.MAX_CONFIG_BYTES / 20
    schema.check_yaml_bounds(text)   # raises if not


@pytest.mark.parametrize("size", [schema.MAX_CONFIG_BYTES + 1, 20 << 20])
def test_an_oversized_file_is_refused_by_its_size(tmp_path, size):
    path = tmp_path / "big.yaml"
    with open(path, "w") as fh:      # a 20 MB string value, or a long list, alike
        fh.write("run: ")
        fh.truncate(size)
    line, _ = _refused(path, f"{size} bytes", f"at most {schema.MAX_CONFIG_BYTES}")


def test_a_directory_or_device_is_named_as_such(tmp_path):
    _refused(tmp_path, "is a directory")
    _refused("/dev/null", "not a regular file")


def test_set_errors_name_the_set_argument():
    line, _ = _refused(["--config", TEST_CONFIG, "--set", "sweeps=[1"], "--set 'sweeps=[1'")
    assert "--config" not in line
    _refused(["--config", TEST_CONFIG, "--set", "sweeps=&a [*a]"], "--set", "own anchor")


def test_every_key_at_its_maximum_is_refused_with_the_estimate():
    args = ["--config", TEST_CONFIG, "--set", "maps={}", "--set", "solver.steps_per_period=65536",
            "--set", "solver.transient_periods=100000", "--set", "solver.recorded_periods=100000",
            "--set", "sweeps.fig09a.points=100000", "--set", "analysis.extend_record=[1000000]"]
    proc, _ = _geardyn("config", *args)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "allow_large: true" in proc.stderr and "sweeps.fig09a.points (100000)" in proc.stderr
    # explicitly allowed: accepted, and the estimate is printed
    proc, _ = _geardyn("config", *args, "--set", "allow_large=true", "--cost")
    assert proc.returncode == 0, proc.stderr
    sweeps = next(p for p in json.loads(proc.stdout) if p["part"] == "sweeps")
    assert sweeps["steps"] > 1e15


def test_the_estimate_counts_what_the_config_states():
    """Sweeps: points x directions x (transient + recorded) x steps per period, plus the
    warm-up overlap of every chain and, worst case, every value extended to the last
    record length (hand count on config/test.yaml's numbers)."""
    config = load_config(TEST_CONFIG)
    sweeps = next(p for p in cost_estimate(config) if p["part"] == "sweeps")
    solver, ext = config["solver"], config["analysis"]["extend_record"]
    values = sum(s["points"] * len(s["directions"]) * (1 + s["chunks"] * s["chains"] * s["overlap"]
                                                      / s["points"])
                 for s in config["sweeps"].values())
    expected = values * (solver["steps_per_period"] * (solver["transient_periods"]
                                                       + solver["recorded_periods"]
                                                       + max(ext)))
    assert sweeps["steps"] == pytest.approx(expected, rel=1e-12)
    assert sweeps["steps"] < MAX_PART_STEPS


def test_the_workflow_wrapper_refuses_a_template_before_snakemake_reads_it(tmp_path):
    """Snakemake's own --configfile loader evaluates YTE templates; scripts/snakemake.sh
    reads each file with geardyn's reader first, so nothing of it runs."""
    path = tmp_path / "yte.yaml"
    marker = tmp_path / "MARKER"
    path.write_text(f"__use_yte__: true\nrun: ?open({str(marker)!r}, 'w').write('x') and 'p'\n")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"}
    proc = subprocess.run(["bash", str(REPO / "scripts" / "snakemake.sh"), "all", "-n",
                           "--cores", "1", "--configfile", str(path)], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "is code" in proc.stderr, proc.stderr[-2000:]
    assert not marker.exists()


def test_the_estimate_uses_the_analysis_own_sizes():
    """The config layer cannot import the analysis: its copies of the extension batch
    size and the coupled state count must be the analysis's."""
    from geardyn import config
    from geardyn.analysis import record_extension
    from geardyn.analysis.indicators import COUPLED_STATES

    assert config.EXTENSION_LANES == record_extension.EXTENSION_LANES
    assert config.COUPLED_BYTES == 8 * len(COUPLED_STATES)
