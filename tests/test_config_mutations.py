"""Hundreds of mutated config files through both interfaces: ``geardyn config`` and the
Snakefile's loader.

Every mutation is written to a YAML file (as a user would) and read by the CLI
(``geardyn config --config F``, in-process) and by :func:`geardyn.config.workflow_config`,
the function the Snakefile calls before scheduling.  Both must reject the same files with
a message naming the key, and accept the others with the same resolved configuration.
A representative subset also goes through a real ``snakemake -n`` in a repository copy.
"""

from __future__ import annotations

import contextlib
import copy
import functools
import io
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from geardyn import cli
from geardyn.config import StudyLoader, schema_leaves, validate_config, workflow_config
from geardyn.errors import ConfigError

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"
DELETE = object()

# config/test.yaml plus one sweep and one case with panel letters of their own, so every
# section and list the mutations touch exists.
EXTRA_SWEEP = {"parameter": "omega", "start": 0.5, "stop": 3.5, "points": 4, "chunks": 2,
               "panel": "z"}
EXTRA_CASE = {"set": {"omega": 1.2}, "figure": "fig10", "panel": "z"}
# Leaves whose meaning differs per item of a list of mappings (one harmonic is enough).
BASE_EXTRAS = {"dynamics": {"transmission_error": [{"amplitude": 8.0e-6, "phase": 0.5}]},
               "backlash": {"fractal": {"offset": 3.0e-5}}}


def base_config() -> dict:
    """Written out in full (every default filled), so every numeric key gets mutated."""
    config = yaml.safe_load((REPO / "config" / "test.yaml").read_text())
    config["sweeps"]["mut"] = copy.deepcopy(EXTRA_SWEEP)
    config["cases"]["mut"] = copy.deepcopy(EXTRA_CASE)
    for section, values in BASE_EXTRAS.items():
        config.setdefault(section, {}).update(copy.deepcopy(values))
    return json.loads(json.dumps(validate_config(config)))


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):
    """Quotes what the study reader would take for a number (a string '1e-05' stays one)."""

    yaml_implicit_resolvers = StudyLoader.yaml_implicit_resolvers


def _write(config: dict, path: Path) -> Path:
    path.write_text(yaml.dump(config, Dumper=_Dumper, sort_keys=False, allow_unicode=True))
    return path


# The sweeps and cases of config/test.yaml repeat the extra ones: only those are mutated.
MUTATED_MEMBERS = {"sweeps": ("mut",), "cases": ("mut",)}


def numeric_leaves(node, prefix=()):
    """(path tuple, value) of every int/float leaf; of a list, its first and last items."""
    if isinstance(node, dict):
        for k, v in node.items():
            if len(prefix) == 1 and prefix[0] in MUTATED_MEMBERS and k not in MUTATED_MEMBERS[prefix[0]]:
                continue
            yield from numeric_leaves(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            if i in (0, len(node) - 1):
                yield from numeric_leaves(v, (*prefix, i))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield prefix, node


def set_path(config: dict, path: tuple, value) -> dict:
    node = config
    for p in path[:-1]:
        node = node.setdefault(p, {}) if isinstance(node, dict) else node[p]
    if value is DELETE:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return config


def dotted(path: tuple) -> str:
    return ".".join(map(str, path))


# Values no numeric key may take: each must be rejected, naming the key.
ALWAYS_BAD = {"string": lambda v: str(v), "nan": lambda v: math.nan, "inf": lambda v: math.inf,
              "-inf": lambda v: -math.inf, "1e300": lambda v: 1.0e300}
# Values some keys take: both interfaces must agree (reject naming the key, or accept).
MAYBE_BAD = {"negative": lambda v: -abs(v) if v else -1, "zero": lambda v: type(v)(0)}

S, C, M = "sweeps.mut", "cases.mut", "maps.speed_friction"
# Cross-key rules: (id, {dotted key: value}, key the message must name).
CROSS_KEY = [
    ("start_after_stop", {f"{S}.start": 3.5, f"{S}.stop": 0.5}, f"{S}.start"),
    ("omega_start_zero", {f"{S}.start": 0.0}, f"{S}.start"),
    ("omega_stop_above_range", {f"{S}.stop": 80.0}, f"{S}.stop"),
    ("friction_stop_above_2", {f"{S}.parameter": "friction_coefficient", f"{S}.start": 0.0,
                               f"{S}.stop": 5.0, f"{S}.set": {"omega": 2.4}}, f"{S}.stop"),
    ("backlash_start_negative", {f"{S}.parameter": "half_backlash", f"{S}.start": -1.0e-5,
                                 f"{S}.stop": 1.0e-5, f"{S}.set": {"omega": 2.4}}, f"{S}.start"),
    ("damping_stop_above_2", {f"{S}.parameter": "mesh_damping_ratio", f"{S}.start": 0.0,
                              f"{S}.stop": 3.0}, f"{S}.stop"),
    ("chunks_above_points", {f"{S}.chunks": 5}, f"{S}.chunks"),
    ("chains_times_chunks_above_points", {f"{S}.chains": 3}, f"{S}.chains"),
    ("swept_also_set", {f"{S}.set": {"omega": 1.0}}, f"{S}.set.omega"),
    ("sweep_unknown_figure", {f"{S}.figure": "fig99"}, f"{S}.figure"),
    ("sweep_case_figure", {f"{S}.figure": "fig10"}, f"{S}.figure"),
    ("case_unknown_figure", {f"{C}.figure": "fig09"}, f"{C}.figure"),
    ("sweep_duplicate_panel", {f"{S}.panel": "a"}, f"{S}.panel"),
    ("case_duplicate_panel", {f"{C}.panel": "a"}, f"{C}.panel"),
    ("harmonics_above_half_positions", {"stiffness.harmonics": 100, "stiffness.positions": 128},
     "stiffness.harmonics"),
    ("tip_relief_too_long", {"stiffness.tip_relief.amplitude": 1.0e-5,
                             "stiffness.tip_relief.length": 0.05}, "stiffness.tip_relief.length"),
    ("tip_relief_without_length", {"stiffness.tip_relief.amplitude": 1.0e-5},
     "stiffness.tip_relief.length"),
    ("table_speed_decreasing", {"friction.table.entrainment_speed": [10.0, 3.0, 1.0]},
     "friction.table.entrainment_speed"),
    ("table_slide_roll_decreasing", {"friction.table.slide_roll": [0.5, 0.2, 1.0]},
     "friction.table.slide_roll"),
    ("table_load_decreasing", {"friction.table.load_per_width": [150000.0, 50000.0]},
     "friction.table.load_per_width"),
    ("fractal_index_range_empty", {"backlash.fractal.n_low": 10, "backlash.fractal.n_high": 2},
     "backlash.fractal.n_low"),
    ("extend_record_not_increasing", {"analysis.extend_record": [200, 100]},
     "analysis.extend_record"),
    ("extend_record_shorter_than_record", {"analysis.extend_record": [100],
                                           "solver.recorded_periods": 200},
     "analysis.extend_record"),
    ("ehl_with_friction_sweep", {"friction.model": "ehl"}, "sweeps.fig13a"),
    ("friction_stiffness_not_covering",
     {"dynamics.mesh_stiffness.friction_dependent": True,
      "stiffness.friction_coefficients": [0.0, 0.05]}, "stiffness.friction_coefficients"),
    ("friction_dependent_rectangular",
     {"dynamics.mesh_stiffness.friction_dependent": True,
      "dynamics.mesh_stiffness.source": "rectangular"},
     "dynamics.mesh_stiffness.friction_dependent"),
    ("hunting_backlash", {"backlash.model": "fractal", "backlash.fractal.variant": "hunting"},
     "backlash.fractal.variant"),
    ("map_inner_start_after_stop", {f"{M}.inner.start": 3.5, f"{M}.inner.stop": 0.5},
     f"{M}.inner.start"),
    ("map_outer_stop_above_range", {f"{M}.outer.stop": 3.0}, f"{M}.outer.stop"),
    ("map_outer_is_inner", {f"{M}.outer.parameter": "omega", f"{M}.outer.start": 1.0,
                            f"{M}.outer.stop": 2.0}, f"{M}.outer.parameter"),
    ("map_chunks_above_points", {f"{M}.inner.chunks": 20}, f"{M}.inner.chunks"),
    ("map_blocks_above_points", {f"{M}.outer.blocks": 5}, f"{M}.outer.blocks"),
    ("map_axis_also_set", {f"{M}.set": {"omega": 1.0}}, f"{M}.set.omega"),
    ("map_extension_shorter_than_record", {f"{M}.extend_record": [10]}, f"{M}.extend_record"),
    ("map_friction_with_ehl", {"friction.model": "ehl", "sweeps": {}}, M),
    ("undercut_pinion", {"gear.teeth_pinion": 8}, "gear.teeth_pinion"),
    ("contact_ratio_below_one", {"gear.addendum_coefficient": 0.3}, "gear.addendum_coefficient"),
]


def _mutations() -> list[tuple[str, dict, str | None, str]]:
    """(id, mutated config, key the message must name, expectation) with expectation
    'reject' (must fail), 'agree' (either, identically) or 'accept' (must pass)."""
    base = base_config()
    out = []
    for path, value in numeric_leaves(base):
        for kind, make in {**ALWAYS_BAD, **MAYBE_BAD}.items():
            expect = "reject" if kind in ALWAYS_BAD else "agree"
            out.append((f"{dotted(path)}={kind}", set_path(copy.deepcopy(base), path, make(value)),
                        dotted(path), expect))
    # missing keys: the required ones are errors, any other takes its schema default
    for key in ("parameter", "start", "stop", "points"):
        out.append((f"{S}.{key}=missing", set_path(copy.deepcopy(base), ("sweeps", "mut", key),
                                                   DELETE), S, "reject"))
    out.append(("dynamics.transmission_error.0.amplitude=missing",
                set_path(copy.deepcopy(base), ("dynamics", "transmission_error", 0, "amplitude"),
                         DELETE), "dynamics.transmission_error.0", "reject"))
    for path in (("solver", "transient_periods"), ("sweeps", "mut", "chunks"),
                 ("sweeps", "fig09a", "overlap"), ("cases", "mut", "figure"), ("run",),
                 ("friction", "table", "radius_points"), ("analysis", "extend_record")):
        out.append((f"{dotted(path)}=missing", set_path(copy.deepcopy(base), path, DELETE),
                    None, "accept"))
    # unknown keys, in every mapping of the file
    for section in list(base) + ["sweeps.mut", "cases.mut", "cases.mut.set", "friction.table",
                                 "dynamics.supports.pinion"]:
        parts = tuple(section.split("."))
        node = base
        for p in parts:
            node = node[p]
        if not isinstance(node, dict):
            continue
        out.append((f"{section}.typo=unknown", set_path(copy.deepcopy(base), (*parts, "typo"), 1.0),
                    "typo", "reject"))
    for case_id, changes, key in CROSS_KEY:
        config = copy.deepcopy(base)
        for k, v in changes.items():
            set_path(config, tuple(int(p) if p.isdigit() else p for p in k.split(".")), v)
        out.append((f"cross:{case_id}", config, key, "reject"))
    return out


MUTATIONS = _mutations()


def run_cli_config(path: Path) -> tuple[int, str, str]:
    """``geardyn config --config path`` in-process: (exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(["config", "--config", str(path)])
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
    return code, out.getvalue(), err.getvalue()


def run_snakefile_loader(path: Path) -> tuple[dict | None, str]:
    try:
        return json.loads(json.dumps(workflow_config([path]))), ""
    except ConfigError as exc:
        return None, str(exc)


def _names(key: str) -> list[str]:
    """The key, or for a list item the list too (uniqueItems names the list)."""
    head, _, last = key.rpartition(".")
    return [key, head] if last.isdigit() else [key]


@pytest.fixture
def cached_parser(monkeypatch):
    # the CLI's own parser, built once: argparse setup would dominate a thousand calls
    monkeypatch.setattr(cli, "build_parser", functools.lru_cache(cli.build_parser))


def test_there_are_enough_mutations():
    kinds = {m[0].rsplit("=", 1)[-1] for m in MUTATIONS}
    assert len(MUTATIONS) >= 200, len(MUTATIONS)
    assert {"string", "nan", "inf", "-inf", "1e300", "negative", "zero", "missing",
            "unknown"} <= kinds
    assert sum(m[0].startswith("cross:") for m in MUTATIONS) == len(CROSS_KEY)


def test_base_config_is_valid(tmp_path):
    config, message = run_snakefile_loader(_write(base_config(), tmp_path / "base.yaml"))
    assert config is not None, message


def test_both_interfaces_agree_on_every_mutation(tmp_path, cached_parser):
    failures = []
    defaults = {leaf["key"]: leaf["default"] for leaf in schema_leaves()}
    for case_id, config, key, expect in MUTATIONS:
        path = _write(config, tmp_path / "mutated.yaml")
        code, out, err = run_cli_config(path)
        resolved, message = run_snakefile_loader(path)
        cli_ok, wf_ok = code == 0, resolved is not None
        problem = None
        if cli_ok != wf_ok:
            problem = f"CLI exit {code}, Snakefile loader {'accepts' if wf_ok else 'rejects'}"
        elif not cli_ok:
            if expect == "accept":
                problem = f"rejected: {message}"
            elif key is not None and not any(k in message and k in err for k in _names(key)):
                problem = f"message does not name {key!r}: {message!r} / {err!r}"
            elif code != 2 or "Traceback" in err:
                problem = f"CLI exit {code} or a traceback: {err[-500:]}"
        elif expect == "reject":
            problem = "accepted by both"
        elif json.loads(out) != resolved:
            problem = "the two resolved configurations differ"
        elif case_id.endswith("=missing"):
            # a key left out takes the schema default (never another file's value)
            parts = case_id.rsplit("=", 1)[0].split(".")
            generic = ".".join("*" if i == 1 and parts[0] in ("sweeps", "cases") else p
                               for i, p in enumerate(parts))
            node = resolved
            for p in parts:
                node = node[p]
            if node != defaults[generic]:
                problem = f"filled with {node!r}, not the schema default {defaults[generic]!r}"
        if problem:
            failures.append(f"{case_id}: {problem}")
    assert not failures, f"{len(failures)} of {len(MUTATIONS)}:\n" + "\n".join(failures[:40])


# ---- YAML reading: the same reader for both ------------------------------------------

def test_exponent_floats_without_decimal_point_are_numbers(tmp_path):
    # YAML 1.1 reads 2.1e11 and 1e-6 as strings; the study reader resolves them as YAML 1.2
    path = tmp_path / "c.yaml"
    path.write_text("material:\n  youngs_modulus: 2.1e11\ndynamics:\n  displacement_scale: 1e-6\n")
    config = workflow_config([path])
    assert config["material"]["youngs_modulus"] == 2.1e11
    assert config["dynamics"]["displacement_scale"] == 1.0e-6
    code, out, _ = run_cli_config(path)
    assert code == 0 and json.loads(out)["material"]["youngs_modulus"] == 2.1e11


def test_duplicate_keys_are_rejected_but_merge_keys_may_override(tmp_path):
    path = tmp_path / "dup.yaml"
    path.write_text("solver:\n  recorded_periods: 24\n  recorded_periods: 30\n")
    with pytest.raises(ConfigError, match=r"duplicate key 'recorded_periods' at line 3"):
        workflow_config([path])
    code, _, err = run_cli_config(path)
    assert code == 2 and "duplicate key 'recorded_periods'" in err
    # config/test.yaml overrides `set` and `panel` of a `<<: *anchor` merge: allowed
    assert workflow_config([REPO / "config" / "test.yaml"])["sweeps"]["fig09b"]["panel"] == "b"


def test_more_than_one_configfile_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="one study config file"):
        workflow_config([REPO / "config" / "test.yaml", REPO / "config" / "config.yaml"])


def test_no_configfile_means_the_paper_study():
    # the Snakefile without --configfile runs config/config.yaml (relative to the repo)
    cwd = os.getcwd()
    try:
        os.chdir(REPO)
        assert workflow_config([])["run"] == "paper"
    finally:
        os.chdir(cwd)


# ---- the real workflow path: snakemake -n in a repository copy ------------------------

@pytest.fixture(scope="module")
def repo_copy(tmp_path_factory, repo_copier) -> Path:
    return repo_copier(tmp_path_factory.mktemp("mutrepo") / "repo")


def snakemake_dry_run(repo: Path, configfile: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}  # the copy's code
    return subprocess.run([str(SNAKEMAKE), "-n", "--cores", "1", "--configfile", str(configfile)],
                          cwd=repo, capture_output=True, text=True, timeout=300, env=env)


# One of each kind of rule, plus two valid files.
SUBSET = ["gear.module=string", "dynamics.omega=nan", "figures.font_size=1e300",
          "sweeps.mut.points=1e300", "dynamics.supports.gear.clearance_y=negative",
          "sweeps.mut.stop=missing", "gear.typo=unknown", "cross:omega_start_zero",
          "cross:friction_stop_above_2", "cross:sweep_unknown_figure",
          "cross:case_duplicate_panel", "cross:harmonics_above_half_positions",
          "cross:tip_relief_too_long", "cross:table_speed_decreasing",
          "solver.transient_periods=missing"]


@pytest.mark.workflow
def test_snakemake_dry_run_agrees_on_a_subset(repo_copy, tmp_path):
    by_id = {m[0]: m for m in MUTATIONS}
    assert set(SUBSET) <= set(by_id)
    failures = []
    for case_id in SUBSET:
        _, config, key, _ = by_id[case_id]
        path = _write(config, tmp_path / f"{case_id.replace(':', '_')}.yaml")
        resolved, message = run_snakefile_loader(path)
        proc = snakemake_dry_run(repo_copy, path)
        output = proc.stdout + proc.stderr
        if (proc.returncode == 0) != (resolved is not None):
            failures.append(f"{case_id}: snakemake exit {proc.returncode}, loader: {message!r}")
        elif resolved is None and (key not in output or "invalid configuration" not in output):
            failures.append(f"{case_id}: snakemake output does not name {key!r}:\n{output[-800:]}")
        elif resolved is None and ("Traceback" in output or 'File "' in output):
            failures.append(f"{case_id}: snakemake shows a traceback:\n{output[-800:]}")
    assert not failures, "\n".join(failures)


@pytest.mark.workflow
def test_a_user_config_with_one_sweep_and_no_cases_runs_exactly_that_sweep(repo_copy, tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("run: mine\nsweeps:\n  only: {parameter: omega, start: 1.0, stop: 2.0, "
                    "points: 4, chunks: 2, figure: fig09, panel: a}\ncases: {}\n")
    proc = snakemake_dry_run(repo_copy, path)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    out = proc.stdout
    stats = out[out.index("Job stats:"):].splitlines()
    counts = {parts[0]: int(parts[1]) for parts in (line.split() for line in stats[3:])
              if len(parts) == 2 and parts[1].isdigit()}
    # two chunks and their analyses, one assembly, one figure; no trajectory of any case
    assert counts["sweep_chunk"] == 2 and counts["analyse_chunk"] == 2, counts
    assert counts["assemble_sweep"] == 1 and counts["fig09"] == 1, counts
    assert not {"trajectory", "fig10", "fig11", "fig12", "fig13", "fig14"} & set(counts), counts
    assert "results/mine/datasets/bifurcation_only.nc" in out
    assert "bifurcation_fig09a" not in out and "results/paper" not in out
