"""Reliability of the pipeline: archive + verify-archive, CF compliance of the
real datasets, interruption (SIGKILL) and resume, determinism across runs and cores.

The workflow runs are shared through the session fixtures of ``conftest.py``; they run
in a temporary copy of the repository, never in the main tree's ``results/``.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from geardyn.archive import (SUMS, ArchiveError, build_archive, cf_compliance_failures,
                             read_sums, run_files, sha256, verify_archive)
from geardyn.cli import main as geardyn_main
from geardyn.io import read_dataset, write_dataset

GEARDYN = Path(sys.executable).parent / "geardyn"


# ---- archive building blocks (no workflow run) ------------------------------------------

def _small_run(tmp_path: Path) -> Path:
    run = tmp_path / "results" / "unit"
    ds = xr.Dataset({"k": ("phase", np.linspace(5e8, 7e8, 8),
                           {"units": "N m-1", "long_name": "mesh stiffness"})},
                    coords={"phase": ("phase", np.linspace(0, 1, 8, endpoint=False),
                                      {"units": "1", "long_name": "mesh phase"})})
    write_dataset(ds, run / "intermediate" / "mesh_stiffness.nc", title="k", command="unit")
    (run / "figures").mkdir(parents=True)
    (run / "figures" / "fig01_k.png").write_bytes(b"\x89PNG fake figure bytes")
    (run / "tables").mkdir()
    (run / "tables" / "table1.csv").write_text("D,mean\n1.5,4.0e-05\n")
    (run / "sweeps" / "s").mkdir(parents=True)
    (run / "sweeps" / "s" / "chunk000.nc").write_bytes(b"chunk, not archived")
    return run


def test_archive_round_trip_and_tamper_detection(tmp_path, capsys):
    run = _small_run(tmp_path)
    files = run_files(run)
    # Sweep chunks are not archived (the assembled datasets hold their data).
    assert sorted(files) == ["figures/fig01_k.png", "intermediate/mesh_stiffness.nc",
                             "tables/table1.csv"]
    req = tmp_path / "requirements.txt"
    req.write_text("numpy==2.4.6\n")
    arch = build_archive(run / "archive", files, config={"run": "unit", "gear": {"module": 0.003}},
                         requirements=req, command="pytest")
    sums, bad = read_sums(arch / SUMS)
    assert not bad
    assert set(sums) == {*files, "config.yaml", "environment.txt", "envs/requirements.txt",
                         "MANIFEST.json"}
    # sha256 of the copied bytes equals that of the source (copy is byte-exact).
    assert sums["tables/table1.csv"] == sha256(run / "tables" / "table1.csv")
    manifest = json.loads((arch / "MANIFEST.json").read_text())
    assert manifest["run"] == "unit" and manifest["files"]["tables/table1.csv"] == len("D,mean\n1.5,4.0e-05\n")
    assert verify_archive(arch).ok
    assert geardyn_main(["verify-archive", str(arch), "--cf"]) == 0
    assert "OK: 7 of 7" in capsys.readouterr().out

    # Change one byte, delete one file, add one file: each is named.
    p = arch / "figures" / "fig01_k.png"
    p.write_bytes(p.read_bytes()[:-1] + b"X")
    (arch / "tables" / "table1.csv").unlink()
    (arch / "notes.txt").write_text("added later")
    result = verify_archive(arch)
    assert (result.changed, result.missing, result.extra) == (
        ["figures/fig01_k.png"], ["tables/table1.csv"], ["notes.txt"])
    assert geardyn_main(["verify-archive", str(arch)]) == 1
    out = capsys.readouterr().out
    assert "CHANGED  figures/fig01_k.png" in out and "MISSING  tables/table1.csv" in out
    assert "EXTRA    notes.txt" in out and "FAILED" in out


def _flip_digit(line: str) -> str:
    return ("1" if line[0] != "1" else "2") + line[1:]


@pytest.mark.parametrize("member", ["tables/table1.csv", "MANIFEST.json"])
def test_a_changed_digit_in_sha256sums_blames_sha256sums(tmp_path, capsys, member):
    run = _small_run(tmp_path)
    arch = build_archive(run / "archive", run_files(run), config={"run": "unit"})
    lines = (arch / SUMS).read_text().splitlines(keepends=True)
    lines = [_flip_digit(x) if x.rstrip("\n").endswith(f"  {member}") else x for x in lines]
    (arch / SUMS).write_text("".join(lines))
    result = verify_archive(arch)
    assert (result.wrong_sums, result.changed) == ([member], [])
    assert geardyn_main(["verify-archive", str(arch)]) == 1
    out = capsys.readouterr().out
    assert f"CHANGED  {SUMS} (its line for {member}" in out and f"CHANGED  {member}\n" not in out


def test_an_edited_manifest_is_blamed_itself(tmp_path):
    run = _small_run(tmp_path)
    arch = build_archive(run / "archive", run_files(run), config={"run": "unit"})
    path = arch / "MANIFEST.json"
    path.write_text(path.read_text().replace('"run": "unit"', '"run": "unjt"'))
    result = verify_archive(arch)
    assert (result.changed, result.wrong_sums) == (["MANIFEST.json"], [])


def test_archive_is_sha256sum_compatible(tmp_path):
    """`sha256sum -c SHA256SUMS` (GNU coreutils) accepts the archive as written."""
    if shutil.which("sha256sum") is None:
        pytest.skip("sha256sum not installed")
    run = _small_run(tmp_path)
    arch = build_archive(run / "archive", run_files(run), config={"run": "unit"})
    proc = subprocess.run(["sha256sum", "--check", "--strict", SUMS], cwd=arch,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_archive_refuses_missing_inputs_and_leaves_nothing(tmp_path):
    with pytest.raises(ArchiveError, match="archive member figures/x.png .*: no such file"):
        build_archive(tmp_path / "archive", {"figures/x.png": tmp_path / "nope.png"},
                      config={"run": "u"})
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(ArchiveError, match="relative path"):
        build_archive(tmp_path / "archive", {"../escape": tmp_path}, config={"run": "u"})


def test_verify_without_sums_names_the_directory(tmp_path, capsys):
    assert geardyn_main(["verify-archive", str(tmp_path)]) == 2
    assert f"{tmp_path}: no {SUMS}" in capsys.readouterr().err


def test_archive_command_on_a_run_directory(tmp_path, capsys):
    # (a complete run of a config, archived by the command: tests/archive/)
    run = _small_run(tmp_path)
    assert geardyn_main(["archive", str(run), "--set", "run=other"]) == 2
    assert "does not belong to the config's run 'other'" in capsys.readouterr().err
    # the schema defaults' run needs the three intermediate datasets; one is here
    assert geardyn_main(["archive", str(run), "--set", "run=unit",
                         "--requirements", str(tmp_path / "absent.txt")]) == 2
    err = capsys.readouterr().err
    assert ("dataset(s) of the config missing: intermediate/fractal_backlash.nc, "
            "intermediate/friction_table.nc") in err and len(err.splitlines()) == 1
    assert not (run / "archive").exists()


def test_describe_dataset_lists_units_and_long_names(tmp_path, capsys):
    run = _small_run(tmp_path)
    assert geardyn_main(["describe-dataset", str(run / "intermediate" / "mesh_stiffness.nc")]) == 0
    out = capsys.readouterr().out
    assert "| `k` | phase | float64 | `N m-1` | mesh stiffness |" in out
    assert "| `phase` (coord) | phase | float64 | `1` | mesh phase |" in out


# ---- the real datasets of config/test.yaml -------------------------------------------------

INTERMEDIATES = ("mesh_stiffness", "friction_table", "fractal_backlash")


def _netcdf_files(run_dir: Path) -> list[Path]:
    return sorted(p for p in run_dir.rglob("*.nc")
                  if "archive" not in p.relative_to(run_dir).parts)


def _expected_datasets(run_dir: Path, study) -> list[Path]:
    run = run_dir.name
    root = run_dir.parents[1]
    return ([run_dir / "intermediate" / f"{n}.nc" for n in INTERMEDIATES]
            + [root / p for p in study.datasets(run)]
            + [root / c for files in study.chunks(run).values() for c in files])



@pytest.mark.workflow
def test_every_dataset_of_the_test_config_is_cf_compliant(reference_run, study, offline):
    files = _netcdf_files(reference_run)
    missing = [str(p) for p in _expected_datasets(reference_run, study) if not p.exists()]
    assert not missing, f"datasets of config/test.yaml not produced: {missing}"
    assert files, "the test config produced no NetCDF file"
    failures = {str(p.relative_to(reference_run)): cf_compliance_failures(p, criteria="strict")
                for p in files}
    # Expected: no failed CF-1.11 check at any priority (compliance-checker 6.1.0).
    assert {k: v for k, v in failures.items() if v} == {}
    assert offline == []  # the checker never tried to download a standard-name table
    for p in files:
        attrs = read_dataset(p).attrs
        for key in ("geardyn_version", "git_commit", "config_json", "solver_json",
                    "package_versions_json", "command", "history", "title"):
            assert attrs.get(key), (p, key)
        # Provenance names the rule, not Snakemake's random temporary script file.
        assert not re.search(r"\btmp\w+\.\w+\.py\b", attrs["command"]), (p, attrs["command"])


@pytest.mark.workflow
def test_archive_of_the_run_holds_everything_and_verifies(reference_run, study, tmp_path):
    arch = reference_run / "archive"
    result = verify_archive(arch)
    assert result.ok, result.lines()
    names = set(result.verified)
    datasets = {p.relative_to(reference_run).as_posix() for p in _netcdf_files(reference_run)
                if p.relative_to(reference_run).parts[0] in ("intermediate", "datasets")}
    figures = {p.relative_to(reference_run).as_posix()
               for p in (reference_run / "figures").glob("*")} if (reference_run / "figures").exists() else set()
    assert datasets and datasets <= names, sorted(datasets - names)
    assert figures <= names, sorted(figures - names)
    assert {"config.yaml", "environment.txt", "MANIFEST.json"} <= names
    import yaml

    archived = yaml.safe_load((arch / "config.yaml").read_text())
    assert archived["run"] == "ref" and archived["sweeps"] == study.config["sweeps"]
    # Byte-exact copies of the run's files.
    for name in datasets | figures:
        assert sha256(arch / name) == sha256(reference_run / name), name
    # The CLI names a file that changed, in a copy (the shared archive stays intact).
    copy = shutil.copytree(arch, tmp_path / "archive")
    victim = sorted(datasets)[0]
    with open(copy / victim, "r+b") as fh:
        fh.seek(-1, os.SEEK_END)
        last = fh.read(1)
        fh.seek(-1, os.SEEK_END)
        fh.write(bytes([last[0] ^ 0xFF]))
    proc = subprocess.run([str(GEARDYN), "verify-archive", str(copy)], capture_output=True,
                          text=True)
    assert proc.returncode == 1 and f"CHANGED  {victim}" in proc.stdout, proc.stdout
    ok = subprocess.run([str(GEARDYN), "verify-archive", str(arch)], capture_output=True,
                        text=True)
    assert ok.returncode == 0 and ok.stdout.startswith("OK: "), ok.stdout + ok.stderr


@pytest.mark.workflow
def test_archive_is_not_part_of_all(workflow_repo, reference_run, snakemake_run):
    """`snakemake` (= all) for a new run plans the products but no archive job."""
    dry = snakemake_run(workflow_repo, "-n", run="fresh_dry", cores=1).stdout
    jobs = _job_table(dry)
    assert "all" in jobs and "archive" not in jobs, dry[-3000:]
    dry = snakemake_run(workflow_repo, "-n", "archive", run="fresh_dry", cores=1).stdout
    assert _job_table(dry).get("archive") == 1, dry[-3000:]


def _job_table(dry_run: str) -> dict[str, int]:
    """The 'job count' table that snakemake -n prints."""
    table, inside = {}, False
    for line in dry_run.splitlines():
        cols = line.split()
        if cols[:2] == ["job", "count"]:
            inside, table = True, {}
        elif inside and len(cols) == 2 and cols[1].isdigit():
            table[cols[0]] = int(cols[1])
        elif inside and cols and not set(line.strip()) <= {"-", " "}:
            inside = False
    return table


# ---- interruption and determinism ----------------------------------------------------------

def _assert_same_data(a: Path, b: Path) -> None:
    """Data variables, coordinates and their attributes identical (NaN == NaN); global
    attributes (command, history) may differ between runs."""
    da, db = read_dataset(a), read_dataset(b)
    da.attrs, db.attrs = {}, {}
    xr.testing.assert_identical(da, db)


def _pairs(run_a: Path, run_b: Path, study, cases: bool = True) -> list[tuple[Path, Path]]:
    """(file of run a, same file of run b) for the subset datasets and their chunks."""
    root = run_a.parents[1]
    names = study.subset(run_a.name, cases=cases)
    if study.subset_sweep:
        names += study.chunks(run_a.name, [study.subset_sweep])[study.subset_sweep]
    return [(root / n, run_b / (root / n).relative_to(run_a)) for n in names]


@pytest.mark.workflow
def test_kill_leaves_no_partial_file_and_rerun_runs_only_unfinished_jobs(resumed_run, study):
    rec = resumed_run
    assert rec.finished_before, "no chunk had finished when the workflow was killed"
    assert rec.unfinished_before, "every chunk had finished when the workflow was killed"
    # Every file under its final name right after the kill is a complete dataset.
    assert rec.unreadable == []
    # Each finished chunk is still the very file written before the kill (same inode and
    # mtime: write_dataset replaces files, so a rerun would have changed the inode).
    root = rec.run_dir.parents[1]
    for rel, stamp in rec.finished_before.items():
        assert (os.stat(root / rel).st_ino, os.stat(root / rel).st_mtime_ns) == stamp, rel
    # The summary after the kill planned exactly the unfinished chunks among the chunks.
    for rel in rec.finished_before:
        assert _plan(rec.planned_after_kill, rel) == "no update", rel
    for rel in rec.unfinished_before:
        assert _plan(rec.planned_after_kill, rel) != "no update", rel
        assert (root / rel).exists(), rel
    # The rerun scheduled one integration job per unfinished chunk, and no more.
    assert _job_table(rec.rerun_log).get("sweep_chunk") == len(rec.unfinished_before), \
        rec.rerun_log[-3000:]
    # No temporary is left behind once the rerun has rewritten the targets.
    assert not list(rec.run_dir.rglob("*.part"))


def _plan(summary: str, rel: str) -> str:
    for line in summary.splitlines():
        cols = line.split("\t")
        if cols and cols[0] == rel:
            return cols[-1]
    raise AssertionError(f"{rel} not in the snakemake --summary:\n{summary[:3000]}")


@pytest.mark.workflow
def test_rerun_after_kill_equals_the_uninterrupted_run(resumed_run, reference_run, study):
    pairs = _pairs(reference_run, resumed_run.run_dir, study, cases=False)
    assert pairs
    for a, b in pairs:
        _assert_same_data(a, b)


@pytest.mark.workflow
def test_cores_1_and_cores_2_give_identical_data(serial_run, reference_run, study):
    pairs = _pairs(reference_run, serial_run, study)
    assert pairs
    for a, b in pairs:
        _assert_same_data(a, b)


@pytest.mark.workflow
def test_one_core_runs_the_integrations_then_their_analyses_then_the_rest(serial_run, study):
    """The scheduling order of workflow/rules/common.smk (PRIORITY_SWEEP > PRIORITY_ANALYSIS
    > the other integrations): on one core every chunk of the sweep is integrated before
    any is analysed, and every analysis ends before the trajectory job runs.  Without the
    priorities an analysis may start as soon as its own chunk exists, and the trajectory
    (ready from the start) anywhere in between."""
    def written(path: Path) -> int:
        return path.stat().st_mtime_ns

    folder = serial_run / "sweeps" / study.subset_sweep
    chunks, analyses = sorted(folder.glob("chunk*.nc")), sorted(folder.glob("indicators*.nc"))
    assert len(chunks) >= 2 and len(analyses) == len(chunks), (chunks, analyses)
    assert max(map(written, chunks)) < min(map(written, analyses))
    trajectory = serial_run / "datasets" / f"trajectory_{study.cases[0]}.nc"
    assert max(map(written, analyses)) < written(trajectory)
