"""The stage contract (geardyn.stage): declarations, import-closure code digests, inputs."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from geardyn import stage as st
from geardyn.config import load_config, schema_leaves
from geardyn.dynamics.stage import SWEEP_CHUNK, TRAJECTORY

PKG = Path(st.__file__).resolve().parent
ROOT = Path(__file__).resolve().parents[1]
TEST_CONFIG = ROOT / "config" / "test.yaml"


def _rel(files):
    return {f.relative_to(PKG).as_posix() for f in files}


def test_closure_follows_the_real_imports():
    dyn = _rel(st.import_closure(["geardyn.dynamics.sweep"]))
    # sweep.py imports the kernel, the model and io; the model imports geometry; every
    # parent package an import executes is part of the closure
    assert {"dynamics/sweep.py", "dynamics/kernel.py", "dynamics/parameters.py", "io.py",
            "geometry.py", "__init__.py", "dynamics/__init__.py"} <= dyn
    assert not any(f.startswith(("plotting/", "archive/")) for f in dyn)
    fig = _rel(st.import_closure(["geardyn.plotting.fig03"]))
    assert "plotting/fig03.py" in fig and "dynamics/kernel.py" not in fig


@pytest.mark.parametrize("name", ["dynamics", "geometry.py", "geardyn.no_such_module"])
def test_a_path_or_unknown_module_is_refused(name):
    with pytest.raises(ValueError, match="not a module"):
        st.import_closure([name])


def test_no_module_imports_back_from_the_cli():
    for path in PKG.rglob("*.py"):
        name = "geardyn." + ".".join(path.relative_to(PKG).with_suffix("").parts)
        name = name.removesuffix(".__init__")
        if name != "geardyn.cli":
            assert "geardyn.cli" not in st._imports(name, path), name


def test_digest_changes_with_code_in_the_closure_only(tmp_path):
    pkg = tmp_path / "geardyn"
    shutil.copytree(PKG, pkg, ignore=shutil.ignore_patterns("__pycache__"))
    before = SWEEP_CHUNK.code_digest(pkg)
    (pkg / "plotting" / "fig03.py").write_text((pkg / "plotting" / "fig03.py").read_text()
                                               + "\n# outside the closure\n")
    assert SWEEP_CHUNK.code_digest(pkg) == before
    (pkg / "geometry.py").write_text((pkg / "geometry.py").read_text() + "\n# inside\n")
    assert SWEEP_CHUNK.code_digest(pkg) != before


def test_every_declared_input_is_another_stage_output():
    stages = st.all_stages()
    outputs = {k for s in stages for k in s.outputs}
    # list inputs (all chunks of a sweep, every sweep) are named after the output they list
    plural = {"chunks": "chunk", "indicators": "indicators", "bifurcation": "bifurcation",
              "variant_sweeps": "variant_sweep", "tiles": "tile"}
    ehl = load_config(None, ["friction.model=ehl", "dynamics.load_sharing=ltca"])
    sections = {leaf["key"].split(".")[0] for leaf in schema_leaves()}
    for s in stages:
        assert set(s.sections) <= sections, s.name
        for name in s.inputs(ehl):
            assert plural.get(name, name) in outputs, (s.name, name)


@pytest.mark.parametrize("sets, expected", [
    (["dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=linear"], ()),
    (["dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=ltca"],
     ("mesh_stiffness",)),
    (["dynamics.mesh_stiffness.source=ltca_fourier", "friction.model=ehl"],
     ("mesh_stiffness", "friction_table")),
])
def test_integration_inputs_follow_the_model(sets, expected):
    assert SWEEP_CHUNK.inputs(load_config(None, sets)) == expected
    assert TRAJECTORY.inputs(load_config(None, sets)) == expected


def test_labels_are_not_part_of_an_integration_config():
    config = load_config(None, ["sweeps={s: {parameter: omega, start: 1.0, stop: 2.0, "
                                "points: 4, figure: fig09, panel: b}}"])
    sliced = SWEEP_CHUNK.config(config, sweep="s")
    assert "panel" not in sliced["sweeps"]["s"] and "figure" not in sliced["sweeps"]["s"]
    assert sliced["sweeps"]["s"]["points"] == 4


def test_command_line_code_is_in_no_integration_digest():
    # the helpers of the stages' cli.py (argument parsing, the JSON printer) live in
    # geardyn.commands: editing them must not rerun an integration
    for stage in (SWEEP_CHUNK, TRAJECTORY):
        files = _rel(st.import_closure(stage.modules))
        assert "stage.py" in files   # the contract itself is part of every stage
        assert not {"commands.py", "cli.py"} & files
        assert not any(f.endswith("/cli.py") for f in files)


def test_output_names_are_unique_across_stages():
    # common.smk maps each output name to one path: a name declared twice would hide one
    names = [k for s in st.all_stages() for k in s.outputs]
    assert len(names) == len(set(names))


def test_a_variant_slice_holds_that_variant_and_the_study_sweeps_only():
    from geardyn.dynamics.stage import MODEL_VARIANT
    from geardyn.errors import ConfigError

    config = load_config(TEST_CONFIG)
    sliced = MODEL_VARIANT.config(config, variant="dynamic_sliding")
    assert list(sliced["model_variants"]["variants"]) == ["dynamic_sliding"]
    assert sorted(sliced["sweeps"]) == sorted(config["model_variants"]["sweeps"])
    assert sliced["sweeps"]["fig09a"]["panel"] == "a"   # labels match the paper's statements
    assert "cases" not in sliced and "figures" not in sliced
    bad = load_config(TEST_CONFIG,
                      ["model_variants.variants.bad=[friction.model=nonsense]"])
    with pytest.raises(ConfigError, match="friction.model"):
        MODEL_VARIANT.config(bad, variant="bad")


def test_a_process_ended_without_shutdown_collections_still_runs_its_exit_handlers(tmp_path):
    """``skip_exit_collection`` (the last act of every job and of the ``geardyn`` process)
    freezes the heap so that interpreter shutdown does not traverse it; what a job needs
    at exit must still happen: atexit handlers run, buffered output reaches its file and
    the exit status is kept."""
    marker, out = tmp_path / "atexit.txt", tmp_path / "out.txt"
    code = (
        "import atexit, gc, sys\n"
        "from geardyn.stage import skip_exit_collection\n"
        f"atexit.register(lambda: open({str(marker)!r}, 'w').write('ran'))\n"
        f"fh = open({str(out)!r}, 'w'); fh.write('buffered')\n"
        "cycle = [[]]; cycle[0].append(cycle)\n"
        "skip_exit_collection()\n"
        "assert gc.get_freeze_count() > 1000 and len(gc.get_objects()) < 100\n"
        "print('done'); sys.exit(3)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 3, proc.stderr
    assert proc.stdout == "done\n"
    assert marker.read_text() == "ran"
    assert out.read_text() == "buffered"


def test_the_geardyn_command_is_the_process_entry_and_tests_call_main():
    import tomllib

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts == {"geardyn": "geardyn.cli:run"}
