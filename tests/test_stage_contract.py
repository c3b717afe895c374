"""The stage contract (geardyn.stage): declarations, import-closure code digests of the
code that runs, canonical params, inputs."""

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
    # sweep.py imports the kernel, the model and the job helpers (and through them io);
    # the model imports geometry; every parent package an import executes is included
    assert {"dynamics/sweep.py", "dynamics/kernel.py", "dynamics/parameters.py", "io.py",
            "jobs.py", "geometry.py", "__init__.py", "dynamics/__init__.py"} <= dyn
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
            assert "geardyn.cli" not in st.module_imports(name, path), name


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


STAGES = st.all_stages()


def test_stages_are_found_by_walking_the_package():
    # every subpackage with a stage.py, each declaration reachable from all_stages()
    on_disk = {p.parent.name for p in PKG.glob("*/stage.py")}
    assert set(st.stage_packages()) == on_disk and len(on_disk) >= 10
    assert len(STAGES) >= 19 and len({s.name for s in STAGES}) == len(STAGES)


@pytest.mark.parametrize("stage", STAGES, ids=lambda s: s.name)
def test_the_digest_covers_the_module_that_runs(stage):
    """The entry point's own source file is in the stage's digest, and the entry is what
    :meth:`Stage.run` calls."""
    import inspect

    function = stage.function()
    source = Path(inspect.getsourcefile(function)).resolve()
    assert source in {f.resolve() for f in stage.code_files()}, stage.name
    assert function.__module__ == stage.module


@pytest.mark.parametrize("stage", STAGES, ids=lambda s: s.name)
def test_no_cli_helper_or_stage_declaration_is_in_a_digest(stage):
    """Editing how the command line parses or prints, or another stage's declaration,
    reruns nothing; figures are drawn by their own rules, so no integration's digest holds
    plotting code."""
    files = _rel(stage.code_files())
    assert not {"commands.py", "cli.py", "precompile.py"} & files, stage.name
    assert not any(f.endswith(("/cli.py", "/stage.py")) for f in files), stage.name
    assert not any(f.startswith("plotting/") for f in files), stage.name


def test_the_digest_follows_the_entry_module_not_a_sibling_stage(tmp_path):
    """A comment appended to the module of one stage's entry changes that stage's digest
    and those whose code imports it, and no other."""
    pkg = tmp_path / "geardyn"
    shutil.copytree(PKG, pkg, ignore=shutil.ignore_patterns("__pycache__"))
    before = {s.name: s.code_digest(pkg) for s in STAGES}
    regimes = next(s for s in STAGES if s.name == "regimes")
    path = pkg / Path(*regimes.module.split(".")[1:]).with_suffix(".py")
    path.write_text(path.read_text() + "\n# an edit\n")
    changed = {s.name for s in STAGES if s.code_digest(pkg) != before[s.name]}
    expected = {s.name for s in STAGES
                if path.resolve() in {f.resolve() for f in s.code_files(pkg)}}
    assert "regimes" in changed and changed == expected
    assert "sweep_chunk" not in changed and "analyse_chunk" not in changed


def test_a_title_edit_changes_the_digest():
    from dataclasses import replace

    other = replace(SWEEP_CHUNK, outputs={"chunk": st.Output(SWEEP_CHUNK.outputs["chunk"].path,
                                                             "Another title {sweep} {chunk}")})
    assert other.code_digest() != SWEEP_CHUNK.code_digest()


def test_an_entry_outside_the_package_is_refused():
    with pytest.raises(ValueError, match="entry"):
        st.Stage("x", sections=(), outputs={}, entry="os.path:join")
    with pytest.raises(ValueError, match="entry"):
        st.Stage("x", sections=(), outputs={}, entry="geardyn.dynamics.sweep")


def test_params_are_canonical_whatever_the_key_order_and_number_spelling():
    """Rule params compare by ``repr``: the same values in another key order, or ``2`` for
    ``2.0``, must be the same params (else every integration would rerun)."""
    config = load_config(TEST_CONFIG)
    reordered = load_config(TEST_CONFIG)
    reordered = {k: reordered[k] for k in reversed(list(reordered))}
    reordered["solver"] = {k: reordered["solver"][k] for k in reversed(list(reordered["solver"]))}
    for stage in STAGES:
        wildcards = {"sweep": next(iter(config["sweeps"])), "case": next(iter(config["cases"])),
                     "variant": next(iter(config["model_variants"]["variants"])),
                     "map": next(iter(config["maps"]), None), "point": 0,
                     "basin": next(iter(config["basins"]), None),
                     "gain": config["accounting"]["friction_gain"]["gains"][0]}
        if stage.name in ("map_tile", "assemble_map") and wildcards["map"] is None:
            continue
        if stage.name == "basins" and wildcards["basin"] is None:
            continue
        a = stage.config(config, **wildcards)
        b = stage.config(reordered, **wildcards)
        assert repr(a) == repr(b), stage.name
    ints = load_config(TEST_CONFIG, ["operating.power=2"])
    floats = load_config(TEST_CONFIG, ["operating.power=2.0"])
    assert repr(SWEEP_CHUNK.config(ints, sweep=wildcards["sweep"])) == repr(
        SWEEP_CHUNK.config(floats, sweep=wildcards["sweep"]))
    assert isinstance(ints["operating"]["power"], float)


def test_output_names_are_unique_across_stages():
    # common.smk maps each output name to one path: a name declared twice would hide one
    names = [k for s in st.all_stages() for k in s.outputs]
    assert len(names) == len(set(names))


def test_a_variant_slice_holds_that_variant_and_the_study_sweeps_only():
    from geardyn.model_variants.stage import MODEL_VARIANT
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
        "from geardyn.jobs import skip_exit_collection\n"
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
