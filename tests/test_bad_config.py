"""Bad configurations fail before any job runs, with a message naming the key, the value
and what is allowed.

The table goes through :func:`geardyn.config.validate_config`, the function the
Snakefile calls before scheduling; three cases also go through ``snakemake -n`` in a
temporary copy of the repository, proving the workflow path (non-zero exit, the message
on the console, ``results/`` untouched).
"""

from __future__ import annotations

import copy
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from geardyn.config import validate_config
from geardyn.errors import ConfigError

REPO = Path(__file__).resolve().parents[1]
DELETE = object()

# A valid base: the CI config plus one small sweep and one case, so that every section
# the table mutates exists.
SWEEP = {"parameter": "omega", "start": 0.5, "stop": 3.5, "points": 4, "chunks": 2}
CASE = {"set": {"omega": 1.2}, "figure": "fig10", "panel": "a"}


def base_config() -> dict:
    config = yaml.safe_load((REPO / "config" / "test.yaml").read_text()) or {}
    config.setdefault("sweeps", {})["bad_test"] = copy.deepcopy(SWEEP)
    config.setdefault("cases", {})["bad_case"] = copy.deepcopy(CASE)
    return config


def mutate(config: dict, changes: dict) -> dict:
    for dotted, value in changes.items():
        *parents, leaf = dotted.split(".")
        node = config
        for p in parents:
            node = node.setdefault(p, {})
        if value is DELETE:
            node.pop(leaf, None)
        else:
            node[leaf] = value
    return config


S = "sweeps.bad_test"
SUP = "dynamics.supports"
# (id, changes, fragments that must all appear in the message).  The fragments name the
# key (dotted path), the offending value as written, and what is allowed; the allowed
# ranges come from src/geardyn/schemas/*.schema.yaml and geardyn.geometry.GearPair.check.
CASES = [
    # -- non-positive stiffness, masses (density), damping ---------------------------------
    ("youngs_modulus_zero", {"material.youngs_modulus": 0.0},
     ["material.youngs_modulus", "0.0", "> 0"]),
    ("youngs_modulus_negative", {"material.youngs_modulus": -2.06e11},
     ["material.youngs_modulus", "-206000000000.0", "> 0"]),
    ("density_zero_massless_gears", {"material.density": 0.0},
     ["material.density", "0.0", "> 0"]),
    ("poisson_ratio_half", {"material.poisson_ratio": 0.5},
     ["material.poisson_ratio", "0.5", "< 0.5"]),
    ("mesh_stiffness_negative", {"dynamics.mesh_stiffness.mean": -6.0e8},
     ["dynamics.mesh_stiffness.mean", "-600000000.0", "> 0"]),
    ("stiffness_ratio_below_one", {"dynamics.mesh_stiffness.double_to_single_ratio": 0.5},
     ["dynamics.mesh_stiffness.double_to_single_ratio", "0.5", ">= 1"]),
    ("support_stiffness_zero", {f"{SUP}.pinion.stiffness_x": 0.0},
     ["dynamics.supports.pinion.stiffness_x", "0.0", "> 0"]),
    ("support_stiffness_negative", {f"{SUP}.gear.stiffness_y": -5.0e8},
     ["dynamics.supports.gear.stiffness_y", "-500000000.0", "> 0"]),
    ("mesh_damping_negative", {"dynamics.mesh_damping_ratio": -0.01},
     ["dynamics.mesh_damping_ratio", "-0.01", ">= 0"]),
    ("support_damping_negative", {f"{SUP}.pinion.damping_ratio_y": -0.05},
     ["dynamics.supports.pinion.damping_ratio_y", "-0.05", ">= 0"]),
    # -- fractal dimension D outside (1, 2), gamma <= 1 -------------------------------------
    ("fractal_dimension_above_2", {"backlash.fractal.dimension": 2.3},
     ["backlash.fractal.dimension", "2.3", "< 2"]),
    ("fractal_dimension_equal_1", {"backlash.fractal.dimension": 1.0},
     ["backlash.fractal.dimension", "1.0", "> 1"]),
    ("fractal_dimensions_list_entry", {"backlash.fractal.dimensions": [1.1, 2.0]},
     ["backlash.fractal.dimensions.1", "2.0", "< 2"]),
    ("fractal_gamma_one", {"backlash.fractal.gamma": 1.0},
     ["backlash.fractal.gamma", "1.0", "> 1"]),
    ("fractal_index_range_empty", {"backlash.fractal.n_low": 10, "backlash.fractal.n_high": 2},
     ["backlash.fractal.n_low", "10", "<= ", "backlash.fractal.n_high"]),
    # -- clearances < 0 ----------------------------------------------------------------------
    ("half_backlash_negative", {"backlash.half_backlash": -4.0e-5},
     ["backlash.half_backlash", "-4e-05", ">= 0"]),
    ("support_clearance_negative", {f"{SUP}.gear.clearance_y": -1.0e-5},
     ["dynamics.supports.gear.clearance_y", "-1e-05", ">= 0"]),
    # -- Ω <= 0 ------------------------------------------------------------------------------
    ("omega_zero", {"dynamics.omega": 0.0}, ["dynamics.omega", "0.0", "> 0"]),
    ("omega_negative_in_case", {"cases.bad_case.set.omega": -1.2},
     ["cases.bad_case.set.omega", "-1.2", "> 0"]),
    # -- sweep ranges --------------------------------------------------------------------------
    ("sweep_start_after_stop", {f"{S}.start": 3.5, f"{S}.stop": 0.5},
     [f"{S}.start", "3.5", "< ", f"{S}.stop"]),
    ("sweep_start_equals_stop", {f"{S}.start": 1.0, f"{S}.stop": 1.0},
     [f"{S}.start", "1.0", "< ", f"{S}.stop"]),
    ("sweep_no_points", {f"{S}.points": 0}, [f"{S}.points", "0", ">= 2"]),
    ("sweep_one_point", {f"{S}.points": 1}, [f"{S}.points", "1", ">= 2"]),
    ("sweep_chunks_exceed_points", {f"{S}.chunks": 5},
     [f"{S}.chunks", "5", "<= ", f"{S}.points"]),
    ("sweep_zero_chunks", {f"{S}.chunks": 0}, [f"{S}.chunks", "0", ">= 1"]),
    ("sweep_no_direction", {f"{S}.directions": []},
     [f"{S}.directions", "[]", "at least 1"]),
    ("sweep_unknown_parameter", {f"{S}.parameter": "speed"},
     [f"{S}.parameter", "'speed'", "one of", "'omega'"]),
    ("swept_parameter_also_fixed", {f"{S}.set": {"omega": 1.0}},
     [f"{S}.set.omega", "swept parameter", "cannot"]),
    # -- 1e-6 written as a string (YAML reads exponent-only floats as str) -------------------
    ("exponent_float_as_string", {"dynamics.displacement_scale": "1e-6"},
     ["dynamics.displacement_scale", "'1e-6'", "a number", "1.0e-6"]),
    ("exponent_float_as_string_lubricant", {"lubricant.pressure_viscosity_coefficient": "2.2e-8"},
     ["lubricant.pressure_viscosity_coefficient", "'2.2e-8'", "a number", "decimal point"]),
    # -- unknown keys ------------------------------------------------------------------------
    ("unknown_key_typo", {"gear.modul": 0.003}, ["'modul'", "'gear'", "allowed keys", "module"]),
    ("unknown_section", {"dynamic": {"omega": 1.0}},
     ["'dynamic'", "<top level>", "allowed keys", "dynamics"]),
    ("unknown_support", {f"{SUP}.idler": {}}, ["'idler'", "dynamics.supports", "pinion"]),
    # -- wrong types ---------------------------------------------------------------------------
    ("teeth_not_integer", {"gear.teeth_pinion": 30.5},
     ["gear.teeth_pinion", "30.5", "an integer"]),
    ("steps_as_string", {"solver.steps_per_period": "256"},
     ["solver.steps_per_period", "'256'", "an integer"]),
    ("boolean_as_string", {"solver.locate_crossings": "yes"},
     ["solver.locate_crossings", "'yes'", "true or false"]),
    ("directions_not_a_list", {f"{S}.directions": "up"},
     [f"{S}.directions", "'up'", "a list"]),
    ("section_not_a_mapping", {"gear": 3}, ["'gear'", "3", "a mapping"]),
    ("run_name_with_space", {"run": "my run"}, ["'run'", "'my run'", "matching"]),
    # -- missing required keys -----------------------------------------------------------------
    ("sweep_without_stop", {f"{S}.stop": DELETE}, [S, "'stop'"]),
    ("ste_harmonic_without_amplitude", {"dynamics.transmission_error": [{"phase": 0.0}]},
     ["dynamics.transmission_error.0", "'amplitude'"]),
    # -- impossible gear geometry (geardyn.geometry.GearPair.check) ---------------------------
    ("pinion_undercut", {"gear.teeth_pinion": 8},
     ["gear.teeth_pinion", "value 8", "undercut", "allowed: at least 18 teeth"]),
    ("pointed_tooth_tip", {"gear.teeth_pinion": 12, "gear.profile_shift_pinion": 1.0},
     ["gear.profile_shift_pinion", "pointed", "allowed: a tip thickness > 0"]),
    ("contact_ratio_below_one", {"gear.addendum_coefficient": 0.3},
     ["gear.addendum_coefficient", "0.3", "contact ratio", "ε ≥ 1"]),
    ("pressure_angle_above_45", {"gear.pressure_angle": 50.0},
     ["gear.pressure_angle", "50.0", "< 45"]),
    # -- other ranges ---------------------------------------------------------------------------
    ("friction_negative", {"friction.coefficient": -0.1},
     ["friction.coefficient", "-0.1", ">= 0"]),
    ("figure_dpi_too_low", {"figures.dpi": 10}, ["figures.dpi", "10", ">= 50"]),
    # -- record extension (docs/analysis.md, "Record extension") ----------------------------------------------
    ("extend_record_not_increasing", {"analysis.extend_record": [200, 100]},
     ["analysis.extend_record", "[200, 100]", "strictly increasing"]),
    ("extend_record_not_longer_than_record",
     {"analysis.extend_record": [100], "solver.recorded_periods": 200},
     ["analysis.extend_record", "[100]", "solver.recorded_periods", "200"]),
    ("extend_record_too_short", {"analysis.extend_record": [10]},
     ["analysis.extend_record", "10", ">= 30"]),
]

def _params():
    out = []
    for case_id, changes, fragments in CASES:
        out.append(pytest.param(changes, fragments, id=case_id))
    return out


def test_the_table_is_large_enough():
    assert len(CASES) >= 30 and len({c[0] for c in CASES}) == len(CASES)


def test_base_config_is_valid():
    validate_config(base_config())


@pytest.mark.parametrize(("changes", "fragments"), _params())
def test_bad_config_is_rejected_with_a_clear_message(changes, fragments):
    config = mutate(base_config(), changes)
    with pytest.raises(ConfigError) as info:
        validate_config(config)
    message = str(info.value)
    missing = [f for f in fragments if f not in message]
    assert not missing, f"message lacks {missing}:\n{message}"
    # Every message says what is allowed (or what it expected).
    assert any(w in message for w in ("allowed", "expected", "must", "cannot", "missing")), message


# ---- the workflow path: snakemake -n in a temporary copy of the repository ---------------

SNAKEMAKE = Path(sys.executable).parent / "snakemake"


@pytest.fixture(scope="module")
def repo_copy(tmp_path_factory, repo_copier) -> Path:
    """Tracked and untracked-but-not-ignored files of the working tree (no results/)."""
    return repo_copier(tmp_path_factory.mktemp("repo") / "repo")


# Raw YAML text, so that `1e-6` goes through YAML exactly as a user would write it.
WORKFLOW_CASES = [
    ("exponent_as_string", "dynamics:\n  displacement_scale: 1e-6\n",
     ["dynamics.displacement_scale", "'1e-6'", "1.0e-6"]),
    ("negative_mesh_stiffness", "dynamics:\n  mesh_stiffness:\n    mean: -6.0e+8\n",
     ["dynamics.mesh_stiffness.mean", "-600000000.0", "> 0"]),
    ("sweep_start_after_stop",
     "sweeps:\n  wf_bad:\n    parameter: omega\n    start: 3.0\n    stop: 1.0\n    points: 4\n",
     ["sweeps.wf_bad.start", "3.0", "sweeps.wf_bad.stop"]),
]


def _tree(path: Path) -> list[str]:
    return sorted(str(p.relative_to(path)) for p in path.rglob("*")) if path.exists() else []


@pytest.mark.workflow
@pytest.mark.parametrize(("case_id", "text", "fragments"), WORKFLOW_CASES,
                         ids=[c[0] for c in WORKFLOW_CASES])
def test_snakemake_dry_run_refuses_bad_config(repo_copy, tmp_path, case_id, text, fragments):
    configfile = tmp_path / f"{case_id}.yaml"
    configfile.write_text("run: badcfg\n" + text)
    results_before = _tree(repo_copy / "results")
    env = {**os.environ, "PYTHONPATH": str(repo_copy / "src")}  # the copy's code
    proc = subprocess.run([str(SNAKEMAKE), "-n", "--cores", "1", "--configfile", str(configfile)],
                          cwd=repo_copy, capture_output=True, text=True, timeout=300, env=env)
    output = proc.stdout + proc.stderr
    assert proc.returncode != 0, output
    missing = [f for f in fragments if f not in output]
    assert not missing, f"snakemake output lacks {missing}:\n{output[-3000:]}"
    assert "invalid configuration" in output
    assert _tree(repo_copy / "results") == results_before
    assert not (repo_copy / "results" / "badcfg").exists()
