"""The pipeline backbone: lint, dry runs, end-to-end run, rerun granularity.

Rerun granularity is proven on the shared reference run (``reference_run``: everything of
config/test.yaml already built in a temporary repository copy): each test writes an
edited copy of config/test.yaml (or edits a source file of the copy), asks for a dry run
of ``all`` and asserts the exact set of jobs Snakemake schedules.
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

BIN = Path(sys.executable).parent
REPO = Path(__file__).resolve().parents[2]

FIGURES = {"fig03", "fig06", "fig08", "fig09", "fig10", "fig11", "fig12", "fig13", "fig14"}


def _jobs(stdout: str) -> dict[str, int]:
    """Job counts from a dry run's 'Job stats' table."""
    jobs = {}
    table = stdout.split("Job stats:")[-1] if "Job stats:" in stdout else ""
    for line in table.splitlines():
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s+(\d+)$", line.strip())
        if m and m.group(1) != "total":
            jobs[m.group(1)] = int(m.group(2))
    return jobs


def _dry(repo, configfile, run="ref"):
    proc = subprocess.run([str(BIN / "snakemake"), "-n", "all", "--cores", "2", "--configfile",
                           configfile, "--config", f"run={run}"], cwd=repo, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return _jobs(proc.stdout + proc.stderr)


def _edited(repo, edit) -> str:
    cfg = yaml.safe_load((repo / "config/test.yaml").read_text())
    edit(cfg)
    path = repo / "config" / "edited.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return "config/edited.yaml"


# pip (envs/requirements.txt) is the one software route, so no rule has a conda: or
# container: directive; that lint is expected, any other is a failure.
NO_CONDA_LINT = "Specify a conda environment or container for each rule."


def test_lint_passes():
    proc = subprocess.run([str(BIN / "snakemake"), "--lint"], cwd=REPO, capture_output=True,
                          text=True, timeout=300)
    output = proc.stdout + proc.stderr
    lints = set(re.findall(r"^\s+\* (.+?):$", output, flags=re.M))
    assert proc.returncode == 0 or lints == {NO_CONDA_LINT}, output[-4000:]


@pytest.mark.parametrize("configfile", ["config/config.yaml", "config/test.yaml"])
def test_dry_run_builds_the_dag(configfile):
    proc = subprocess.run([str(BIN / "snakemake"), "-n", "--cores", "2", "--configfile",
                           configfile, "--config", "run=dryrun_check"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    jobs = _jobs(proc.stdout + proc.stderr)
    cfg = yaml.safe_load((REPO / configfile).read_text())
    n_chunks = sum(s["chunks"] for s in cfg["sweeps"].values())
    assert jobs["sweep_chunk"] == jobs["analyse_chunk"] == n_chunks
    assert jobs["assemble_sweep"] == len(cfg["sweeps"])
    assert jobs["trajectory"] == len(cfg["cases"])
    assert FIGURES <= set(jobs)


def test_targets_before_configfile_are_kept():
    """The documented order (README): targets first, then --configfile."""
    proc = subprocess.run([str(BIN / "snakemake"), "-n", "archive", "--cores", "1",
                           "--configfile", "config/test.yaml", "--config", "run=dryrun_check"],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert _jobs(proc.stdout + proc.stderr).get("archive") == 1


def test_end_to_end_products_exist(reference_run):
    for fig in FIGURES:
        assert list((reference_run / "figures").glob(f"{fig}_*.png")), fig
        assert list((reference_run / "figures").glob(f"{fig}_*.pdf")), fig
    for name in ("regimes.csv", "regimes_vs_paper.csv", "indicator_disagreements.csv",
                 "table1_mean_backlash.csv", "bifurcation_points.csv"):
        assert (reference_run / "tables" / name).stat().st_size > 0
    for name in ("mesh_stiffness.nc", "friction_table.nc", "fractal_backlash.nc"):
        assert (reference_run / "intermediate" / name).is_file()


def test_nothing_to_do_after_a_full_run(reference_run, workflow_repo):
    assert _dry(workflow_repo, "config/test.yaml") == {}


def test_editing_one_sweep_reruns_only_that_sweep(reference_run, workflow_repo):
    def edit(cfg):
        cfg["sweeps"]["fig09b"]["stop"] = 3.4
    jobs = _dry(workflow_repo, _edited(workflow_repo, edit))
    chunks = yaml.safe_load((workflow_repo / "config/test.yaml").read_text())["sweeps"]["fig09b"]["chunks"]
    assert jobs == {"sweep_chunk": chunks, "analyse_chunk": chunks, "assemble_sweep": 1,
                    "regimes": 1, "fig09": 1, "continuation_sweep": 1, "bifurcation_points": 1,
                    "all": 1}


def test_editing_the_analysis_reruns_the_analyses_not_the_integrations(reference_run,
                                                                       workflow_repo, study):
    def edit(cfg):
        cfg.setdefault("analysis", {})["lle_tol"] = 0.02
    jobs = _dry(workflow_repo, _edited(workflow_repo, edit))
    n_chunks = sum(study.config["sweeps"][s]["chunks"] for s in study.sweeps)
    assert jobs == {"analyse_chunk": n_chunks, "assemble_sweep": len(study.sweeps),
                    "regimes": 1, **{f: 1 for f in ("fig09", "fig11", "fig13")},
                    "bifurcation_points": 1, "all": 1}


def test_relabelling_a_panel_reruns_no_integration(reference_run, workflow_repo):
    """Figure labels are not params of the integration rules: moving a sweep and a case
    to another panel letter reruns the assembly (which carries the labels), the tables
    and the two figures, never a chunk, an analysis or a trajectory."""
    def edit(cfg):
        cfg["sweeps"]["fig09b"]["panel"] = "z"
        cfg["cases"][next(iter(cfg["cases"]))]["panel"] = "z"
    cfg = yaml.safe_load((workflow_repo / "config/test.yaml").read_text())
    figure = cfg["cases"][next(iter(cfg["cases"]))]["figure"]
    jobs = _dry(workflow_repo, _edited(workflow_repo, edit))
    assert jobs == {"assemble_sweep": 1, "regimes": 1, "fig09": 1, figure: 1,
                    "bifurcation_points": 1, "all": 1}


def test_editing_the_lubricant_reruns_the_friction_table_and_fig06(reference_run, workflow_repo):
    def edit(cfg):
        cfg.setdefault("lubricant", {})["viscosity"] = 0.03
    assert _dry(workflow_repo, _edited(workflow_repo, edit)) == {
        "friction_table": 1, "fig06": 1, "all": 1}


def test_editing_figure_style_reruns_only_figures(reference_run, workflow_repo):
    def edit(cfg):
        cfg.setdefault("figures", {})["font_size"] = 9.0
    jobs = _dry(workflow_repo, _edited(workflow_repo, edit))
    assert set(jobs) - {"all"} == FIGURES and all(v == 1 for v in jobs.values())


def test_editing_the_kernel_reruns_the_integrations(reference_run, workflow_repo, study):
    kernel = workflow_repo / "src/geardyn/dynamics/kernel.py"
    original = kernel.read_text()
    try:
        kernel.write_text(original + "\n# an edit of the dynamics kernel\n")
        jobs = _dry(workflow_repo, "config/test.yaml")
    finally:
        kernel.write_text(original)
    n_chunks = sum(study.config["sweeps"][s]["chunks"] for s in study.sweeps)
    assert jobs == {"sweep_chunk": n_chunks, "analyse_chunk": n_chunks,
                    "trajectory": len(study.cases),
                    "assemble_sweep": len(study.sweeps), "regimes": 1,
                    **{f: 1 for f in ("fig09", "fig10", "fig11", "fig12", "fig13", "fig14")},
                    "continuation_sweep": len(study.sweeps), "bifurcation_points": 1,
                    "all": 1}


def test_cli_sweep_equals_the_workflow_dataset(reference_run, workflow_repo, tmp_path):
    """`geardyn sweep` (no Snakemake) gives the workflow's bifurcation dataset: the same
    chunks, indicators and record extension, bit for bit in every variable."""
    import numpy as np

    from geardyn.io import read_dataset

    out = tmp_path / "fig09a.nc"
    proc = subprocess.run([str(BIN / "geardyn"), "sweep", "--config", "config/test.yaml",
                           "--sweep", "fig09a", "--out", str(out)], cwd=workflow_repo,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    cli, wf = read_dataset(out), read_dataset(reference_run / "datasets/bifurcation_fig09a.nc")
    assert set(cli.data_vars) == set(wf.data_vars)
    assert "record_periods" in cli and int(cli["record_periods"].max()) > cli.sizes["period"]
    for name in cli.data_vars:
        a, b = cli[name].values, wf[name].values
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), name


# ---- the digest rule end to end: an edit reruns exactly the stages whose code it is ----
INTEGRATIONS = {"sweep_chunk", "analyse_chunk", "trajectory", "continuation_sweep", "map_tile",
                "model_variant", "calibration_point", "calibration_refine"}


def _reasons(repo, configfile="config/test.yaml") -> dict[str, set[str]]:
    """Rule -> the statuses (``params changed``, ``updated upstream``, ...) of its outputs
    that Snakemake would update for ``all`` (``snakemake --summary``)."""
    proc = subprocess.run([str(BIN / "snakemake"), "--summary", "all", "--cores", "1",
                           "--configfile", configfile, "--config", "run=ref"], cwd=repo,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    out = {}
    for line in proc.stdout.splitlines():
        cols = line.split("\t")
        if len(cols) >= 6 and cols[0] != "output_file" and cols[-1] != "no update":
            out.setdefault(cols[2], set()).add(cols[-2])
    return out


@pytest.fixture(scope="module")
def rules_of_all(reference_run, workflow_repo) -> set[str]:
    proc = subprocess.run([str(BIN / "snakemake"), "--summary", "all", "--cores", "1",
                           "--configfile", "config/test.yaml", "--config", "run=ref"],
                          cwd=workflow_repo, capture_output=True, text=True, timeout=300)
    return {line.split("\t")[2] for line in proc.stdout.splitlines()[1:]
            if len(line.split("\t")) >= 6}


def _appended(path: Path, text: str):
    original = path.read_text()
    path.write_text(original + text)
    return original


@pytest.mark.parametrize("module", ["geardyn/analysis/tables.py",
                                    "geardyn/continuation/tables.py",
                                    "geardyn/analysis/record_extension.py"])
def test_editing_a_stage_module_reruns_the_stages_that_run_it(reference_run, workflow_repo,
                                                              rules_of_all, module):
    """A comment appended to the file of a stage's entry point schedules, for changed
    params (the code digest), exactly the stages whose import closure holds that file, and
    besides them only what reads their products."""
    from geardyn.stage import all_stages

    path = workflow_repo / "src" / module
    pkg = workflow_repo / "src" / "geardyn"
    expected = {s.name for s in all_stages()
                if path.resolve() in {f.resolve() for f in s.code_files(pkg)}} & rules_of_all
    original = _appended(path, "\n# an edit of a stage's code\n")
    try:
        reasons = _reasons(workflow_repo)
    finally:
        path.write_text(original)
    assert expected and {r for r, why in reasons.items() if "params changed" in why} == expected
    downstream = {r for r in reasons if r not in expected}
    assert all("params changed" not in reasons[r] for r in downstream), reasons
    if module != "geardyn/analysis/record_extension.py":
        assert not INTEGRATIONS & set(reasons), reasons


@pytest.mark.parametrize("module", ["geardyn/commands.py", "geardyn/plotting/model_variants.py",
                                    "geardyn/plotting/calibration.py",
                                    "geardyn/plotting/bifurcation.py"])
def test_editing_cli_or_figure_code_reruns_no_integration(reference_run, workflow_repo, module):
    path = workflow_repo / "src" / module
    original = _appended(path, "\n# an edit outside every integration\n")
    try:
        reasons = _reasons(workflow_repo)
    finally:
        path.write_text(original)
    assert not INTEGRATIONS & set(reasons), reasons
    if module == "geardyn/commands.py":
        assert reasons == {}
    if module == "geardyn/plotting/bifurcation.py":
        assert set(reasons) == {"fig09", "fig11", "fig13"}


def test_a_reordered_or_rewritten_config_reruns_nothing(reference_run, workflow_repo):
    """Params are canonical: the solver keys in another order, and the whole config
    rewritten by a tool that sorts keys and spells 0.0 as 0, schedule nothing."""
    text = (workflow_repo / "config/test.yaml").read_text()
    lines = text.splitlines()
    start = lines.index("solver:")
    body = [k for k in range(start + 1, len(lines)) if lines[k].startswith("  ")
            and not lines[k].startswith("   ")]
    a, b = body[0], body[1]
    lines[a], lines[b] = lines[b], lines[a]
    (workflow_repo / "config/reordered.yaml").write_text("\n".join(lines) + "\n")
    assert _reasons(workflow_repo, "config/reordered.yaml") == {}

    def respelled(value):   # 0.0 -> 0, 1.0 -> 1: the same number
        if isinstance(value, dict):
            return {k: respelled(v) for k, v in value.items()}
        if isinstance(value, list):
            return [respelled(v) for v in value]
        return int(value) if isinstance(value, float) and value.is_integer() else value

    cfg = yaml.safe_load(text)
    (workflow_repo / "config/sorted.yaml").write_text(yaml.safe_dump(respelled(cfg), sort_keys=True))
    assert _reasons(workflow_repo, "config/sorted.yaml") == {}
