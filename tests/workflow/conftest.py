"""Session-shared workflow runs for tests/workflow.

Every run of a pytest worker happens in ONE temporary copy of the repository (tracked
plus untracked, not-ignored files of the working tree; never ``results/`` of the main
tree), under different run names (``--config run=<name>``), so the runs share the copy
but not their outputs (the modules that use only runs of their own may run in another
worker's copy: ``OWN_RUNS`` in tests/conftest.py).  Runs are started lazily, at most once
per session:

* ``reference_run``  ``snakemake all archive --cores 2``: every product of
  ``config/test.yaml`` and its archive;
* ``serial_run``     one sweep's bifurcation dataset and one trajectory again, with
  ``--cores 1`` (determinism: a second run, and 1 core against 2);
* ``resumed_run``    that sweep with ``--cores 1``, SIGKILLed in the middle of the sweep
  (one chunk finished, the next one running), then resumed with the documented command
  (``scripts/snakemake.sh`` and the same arguments: stale lock, incomplete files).

The second and third runs are limited to one sweep (and one case) to keep the whole of
tests/workflow within a few minutes on two shared cores; ``Study.subset`` names them.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
CONFIG = "config/test.yaml"
# s, per snakemake call: a hang fails instead of blocking CI; generous, as the runs share
# the two cores with the other xdist worker (scripts/test.sh) and any other load.
TIMEOUT = 1200


def copy_env(repo: Path) -> dict[str, str]:
    """Environment of a workflow run in the copy: the copy's own ``src/`` comes first on
    the Python path, so the run uses the code as it was when the session started (the
    editable install points at the live tree, which others may be editing meanwhile)."""
    return {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}",
            "PYTHONPATH": os.pathsep.join(filter(None, [str(repo / "src"),
                                                        os.environ.get("PYTHONPATH")]))}


def snakemake_cmd(*args: str, run: str, cores: int) -> list[str]:
    return [str(BIN / "snakemake"), *args, "--cores", str(cores), "--configfile", CONFIG,
            "--config", f"run={run}"]


def run_snakemake(repo: Path, *args: str, run: str, cores: int = 2,
                  check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(snakemake_cmd(*args, run=run, cores=cores), cwd=repo,
                          capture_output=True, text=True, timeout=TIMEOUT,
                          env=copy_env(repo))
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} (run={run}) failed "
                             f"({proc.returncode}):\n{proc.stdout[-4000:]}\n{proc.stderr[-6000:]}")
    return proc


@dataclass
class Study:
    """What config/test.yaml asks for: its sweeps, cases and dataset paths."""

    config: dict
    sweeps: list[str]
    cases: list[str]

    def datasets(self, run: str) -> list[str]:
        out = [f"results/{run}/datasets/bifurcation_{s}.nc" for s in self.sweeps]
        out += [f"results/{run}/datasets/trajectory_{c}.nc" for c in self.cases]
        return out

    def chunks(self, run: str, sweeps: list[str] | None = None) -> dict[str, list[str]]:
        return {s: [f"results/{run}/sweeps/{s}/chunk{k:03d}.nc"
                    for k in range(self.config["sweeps"][s]["chunks"])]
                for s in (self.sweeps if sweeps is None else sweeps)}

    @property
    def subset_sweep(self) -> str | None:
        """The first sweep with at least two chunks (the one interrupted)."""
        return next((s for s in self.sweeps if self.config["sweeps"][s]["chunks"] >= 2), None)

    def subset(self, run: str, cases: bool = True) -> list[str]:
        """Datasets of the second and third runs: one sweep (+ one case)."""
        out = [f"results/{run}/datasets/bifurcation_{self.subset_sweep}.nc"] if self.subset_sweep else []
        if cases and self.cases:
            out.append(f"results/{run}/datasets/trajectory_{self.cases[0]}.nc")
        return out


@pytest.fixture(scope="session")
def repo_env():
    """:func:`copy_env`, for a test that runs its own command in the repository copy."""
    return copy_env


@pytest.fixture(scope="session")
def snakemake_run():
    """:func:`run_snakemake`, for tests that need one more (cheap) snakemake call."""
    return run_snakemake


@pytest.fixture(scope="session")
def workflow_env(workflow_repo) -> dict[str, str]:
    """:func:`copy_env` of the repository copy, for tests that start processes of their own."""
    return copy_env(workflow_repo)


@pytest.fixture(scope="session")
def workflow_repo(tmp_path_factory, repo_copier) -> Path:
    """The temporary repository copy.  For local iteration, GEARDYN_WORKFLOW_COPY=<dir>
    reuses a copy made earlier (its reference run is then up to date; the runs that
    must execute, ``serial`` and ``killed``, are deleted first)."""
    reuse = os.environ.get("GEARDYN_WORKFLOW_COPY")
    if reuse and (Path(reuse) / "Snakefile").is_file():
        for run in ("serial", "killed"):
            shutil.rmtree(Path(reuse) / "results" / run, ignore_errors=True)
        return Path(reuse)
    return repo_copier(tmp_path_factory.mktemp("geardyn_copy") / "repo")


@pytest.fixture(scope="session")
def study(workflow_repo) -> Study:
    from geardyn.config import load_config

    config = load_config(workflow_repo / CONFIG)
    return Study(config, sorted(config.get("sweeps", {})), sorted(config.get("cases", {})))


@pytest.fixture(scope="session")
def reference_run(workflow_repo, study) -> Path:
    """results/ref: `snakemake all archive --cores 2`; returns the run directory."""
    run_snakemake(workflow_repo, "all", "archive", run="ref", cores=2)
    return workflow_repo / "results" / "ref"


@pytest.fixture(scope="session")
def serial_run(workflow_repo, study, reference_run) -> Path:
    """results/serial: the subset datasets with `--cores 1` (after the reference run, so
    that the two never compete for the two cores)."""
    assert study.subset("serial"), "config/test.yaml must have a sweep and a case"
    run_snakemake(workflow_repo, *study.subset("serial"), run="serial", cores=1)
    return workflow_repo / "results" / "serial"


@dataclass
class Interruption:
    """Record of a SIGKILL in the middle of a sweep and of the rerun."""

    run_dir: Path
    finished_before: dict[str, tuple[int, int]] = field(default_factory=dict)  # path -> (inode, mtime_ns)
    unfinished_before: list[str] = field(default_factory=list)
    partial_names: list[str] = field(default_factory=list)
    unreadable: list[str] = field(default_factory=list)  # final-name files that do not open
    planned_after_kill: str = ""
    rerun_log: str = ""


def _stamp(path: Path) -> tuple[int, int]:
    st = path.stat()
    return st.st_ino, st.st_mtime_ns


@pytest.fixture(scope="session")
def resumed_run(workflow_repo, study, reference_run) -> Interruption:
    """results/killed: the datasets with `--cores 1`, killed (SIGKILL to the whole process
    group: snakemake and its running job) as soon as the first sweep chunk exists while
    others are still missing, then resumed by `bash scripts/snakemake.sh` with the same
    arguments (no manual --unlock or --rerun-incomplete)."""
    assert study.subset_sweep is not None, \
        "config/test.yaml must have a sweep with >= 2 chunks (the interruption test kills one)"
    run = "killed"
    run_dir = workflow_repo / "results" / run
    targets = study.subset(run, cases=False)
    chunks = [workflow_repo / c for c in study.chunks(run, [study.subset_sweep])[study.subset_sweep]]
    proc = subprocess.Popen(snakemake_cmd(*targets, run=run, cores=1),
                            cwd=workflow_repo, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True,
                            env=copy_env(workflow_repo))
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")),
                              daemon=True)
    reader.start()
    deadline = time.monotonic() + TIMEOUT
    seen_at = None  # number of "steps done" lines when the first chunk file appeared
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            done = sum(1 for line in list(lines) if "steps (" in line and "done" in line)
            if seen_at is None and any(c.exists() for c in chunks):
                seen_at = done
            # Kill once snakemake has *recorded* that chunk job as finished (its "done"
            # line), so the chunk is complete in snakemake's metadata, not only on disk.
            if seen_at is not None and done > seen_at:
                break
            time.sleep(0.02)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
        reader.join(timeout=10)
    out = "".join(lines)
    if all(c.exists() for c in chunks):
        pytest.fail("the workflow finished every chunk before it could be killed:\n" + out[-3000:])
    record = Interruption(run_dir)
    for c in chunks:
        rel = str(c.relative_to(workflow_repo))
        if c.exists():
            record.finished_before[rel] = _stamp(c)
        else:
            record.unfinished_before.append(rel)
    record.partial_names = sorted(str(p.relative_to(workflow_repo))
                                  for p in run_dir.rglob("*.part"))
    from geardyn.io import read_dataset

    for p in sorted(run_dir.rglob("*.nc")):
        try:
            read_dataset(p)
        except Exception as exc:  # noqa: BLE001 - any failure to open is the finding
            record.unreadable.append(f"{p.relative_to(workflow_repo)}: {exc}")
    # what a resume will do (--nolock: the killed run's lock is still there)
    summary = run_snakemake(workflow_repo, *targets, "--rerun-incomplete", "--summary",
                            "--nolock", run=run, cores=1)
    record.planned_after_kill = summary.stdout
    # the documented resume: the same command through scripts/snakemake.sh, nothing else
    rerun = subprocess.run(["bash", "scripts/snakemake.sh",
                            *snakemake_cmd(*targets, run=run, cores=1)[1:]],
                           cwd=workflow_repo, capture_output=True, text=True, timeout=TIMEOUT,
                           env=copy_env(workflow_repo))
    record.rerun_log = rerun.stdout + rerun.stderr
    assert rerun.returncode == 0, record.rerun_log[-4000:]
    return record
