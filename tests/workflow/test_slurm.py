"""The workflow on a real SLURM cluster.

A single-node cluster (munged, slurmctld, slurmd from the Debian packages; no accounting
database) is started by ``scripts/slurm-cluster.sh`` in a private temp directory and the
study of ``config/test.yaml`` is run through ``--executor slurm`` with the repository's
profile ``workflow/profiles/slurm``, in the session's repository copy.

Scope (time budget < 4 min on 2 shared cores): one sweep (its chunks and assembly) and one
trajectory case of ``config/test.yaml``, plus whatever upstream stage datasets they need.
Those cover the dataset-producing rule kinds of the dynamics stage; the full test config
through SLURM took ~10 min here.

What is checked, in order, in one run:

1. a SLURM job that fails on the cluster (a running chunk job cancelled with ``scancel``,
   as a preemption or an administrator would) is reported by Snakemake with its SLURM log
   path, and that log exists (the plugin keeps the logs of failed jobs);
2. the other jobs still finish (profile: ``keep-going``), and a rerun of the same command
   plans and runs only what is missing (the chunks of the cancelled job and the assembly
   that needs them), leaving every finished output untouched (same inode and mtime);
3. every NetCDF file of the SLURM run is identical in data (variables, coordinates, their
   attributes, and the global attributes except the provenance ones that name the
   command and time) to the file of a local ``--cores 2`` run of the same targets.

The test skips, with the reason, only if SLURM is not installed and cannot be installed
(``scripts/install-system-deps.sh`` needs root and apt-get).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest
import xarray as xr

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
CLUSTER = REPO / "scripts" / "slurm-cluster.sh"
INSTALL = REPO / "scripts" / "install-system-deps.sh"
CONFIG = "config/test.yaml"
PROFILE = "workflow/profiles/slurm"
TIMEOUT = 600  # s per snakemake call: a hang fails instead of blocking CI
SLURM_TOOLS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "sinfo")
# Global attributes that record how and when a file was made, not what it holds
# (geardyn.io.write_dataset: provenance_attrs and the CF history line).
PROVENANCE_ATTRS = {"command", "history", "date_created"}

pytestmark = [pytest.mark.workflow, pytest.mark.slurm]


def _missing_tools() -> list[str]:
    return [t for t in SLURM_TOOLS if shutil.which(t, path=f"{os.environ.get('PATH', '')}:/usr/sbin:/sbin") is None]


def _ensure_slurm_installed() -> None:
    """Install slurm-wlm + munge if absent; skip (with the reason) if that is impossible."""
    if not _missing_tools():
        return
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        pytest.skip(f"SLURM not installed (missing {', '.join(_missing_tools())}) and not "
                    f"installable here (needs root and apt-get): run {INSTALL.relative_to(REPO)}")
    proc = subprocess.run(["bash", str(INSTALL)], capture_output=True, text=True, timeout=900)
    if proc.returncode != 0 or _missing_tools():
        pytest.skip(f"SLURM could not be installed by {INSTALL.relative_to(REPO)} "
                    f"(rc {proc.returncode}):\n{proc.stdout[-1500:]}\n{proc.stderr[-1500:]}")


@pytest.fixture(scope="module")
def slurm_env():
    """A running single-node cluster; yields the environment that points clients at it."""
    _ensure_slurm_installed()
    if os.geteuid() != 0:
        pytest.skip("the test cluster's daemons run as root (SlurmUser=root): run as root")
    # Short path: munged's socket path must stay below the 108-byte UNIX socket limit.
    cluster_dir = Path(tempfile.mkdtemp(prefix="geardyn-slurm-", dir="/tmp"))
    env = {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}:/usr/sbin:/sbin"}
    start = subprocess.run(["bash", str(CLUSTER), "start", str(cluster_dir)], env=env,
                           capture_output=True, text=True, timeout=180)
    try:
        assert start.returncode == 0, (f"slurm-cluster.sh start failed ({start.returncode}):\n"
                                       f"{start.stdout}\n{start.stderr}")
        env["SLURM_CONF"] = str(cluster_dir / "etc" / "slurm.conf")
        env["PATH"] = f"{cluster_dir / 'bin'}:{env['PATH']}"
        # Account and partition unset: the plugin uses the cluster's default partition.
        env.pop("GEARDYN_SLURM_ACCOUNT", None)
        env.pop("GEARDYN_SLURM_PARTITION", None)
        yield env
    finally:
        stop = subprocess.run(["bash", str(CLUSTER), "stop", str(cluster_dir)], env=env,
                              capture_output=True, text=True, timeout=180)
        shutil.rmtree(cluster_dir, ignore_errors=True)
        assert stop.returncode == 0, f"slurm-cluster.sh stop failed:\n{stop.stdout}\n{stop.stderr}"


def _targets(study, run: str) -> list[str]:
    assert study.sweeps and study.cases, "config/test.yaml must have a sweep and a case"
    sweep, case = study.sweeps[0], study.cases[0]
    return [f"results/{run}/datasets/bifurcation_{sweep}.nc",
            f"results/{run}/datasets/trajectory_{case}.nc"]


def _snakemake(*args: str, run: str) -> list[str]:
    return [str(BIN / "snakemake"), *args, "--configfile", CONFIG, "--config", f"run={run}"]


def _slurm_args() -> list[str]:
    # The test cluster has no accounting database: job states come from squeue (its
    # MinJobAge is 1 h). Its node has the machine's CPUs, so no job may ask for more.
    return ["--profile", PROFILE, "--slurm-status-command", "squeue",
            "--slurm-init-seconds-before-status-checks", "1", "--max-threads",
            str(os.cpu_count() or 1)]


def _hermetic(env: dict, repo: Path) -> dict:
    """The copy's own geardyn first on the path: the local and the SLURM run use the same
    snapshot of the code even while the working tree (the editable install) changes."""
    return {**env, "PYTHONPATH": os.pathsep.join(filter(None, [str(repo / "src"),
                                                               env.get("PYTHONPATH")]))}


def _run(cmd: list[str], cwd: Path, env: dict, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({proc.returncode}):\n"
                             f"{proc.stdout[-4000:]}\n{proc.stderr[-6000:]}")
    return proc


def _job_stats(output: str) -> dict[str, int]:
    """Rule -> job count from the 'Job stats' table of a (dry) run."""
    m = re.search(r"Job stats:\n.*?\n-+\s+-+\n(.*?)\n\s*\n", output, re.S)
    if not m:
        return {}
    rows = (line.split() for line in m.group(1).splitlines())
    return {r[0]: int(r[1]) for r in rows if len(r) == 2 and r[0] != "total"}


MISSING_REASONS = {"missing output files", "output files have to be generated",
                   "input files updated by another job"}


def _reasons(output: str) -> dict[str, list[str]]:
    """Reason -> rules from the 'Reasons:' summary of a dry run."""
    m = re.search(r"\nReasons:\n(.*?)(?:\n\S|\Z)", output, re.S)
    out: dict[str, list[str]] = {}
    if m:
        for reason, rules in re.findall(r"^ {4}(\w[^:\n]*):\n {8}(.*)$", m.group(1), re.M):
            out[reason] = [r.strip() for r in rules.split(",")]
    return out


def _cancel_first_running_chunk(env: dict, proc: subprocess.Popen, deadline: float):
    """scancel the first SLURM job seen RUNNING that holds sweep chunks; returns (jobid,
    comment) or None."""
    while time.monotonic() < deadline and proc.poll() is None:
        out = subprocess.run(["squeue", "--noheader", "--states=RUNNING", "--format=%i|%k"],
                             env=env, capture_output=True, text=True).stdout
        for line in out.splitlines():
            jobid, _, comment = line.strip().partition("|")
            # "rule_sweep_chunk_wildcards_<sweep>_<chunk>", or for a group job
            # "rule_<group>_sweep_chunk".
            if "sweep_chunk" in comment:
                subprocess.run(["scancel", jobid], env=env, check=True)
                return jobid, comment
        time.sleep(0.1)
    return None


def _stamps(run_dir: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(run_dir)): (p.stat().st_ino, p.stat().st_mtime_ns)
            for p in run_dir.rglob("*.nc")}


@pytest.fixture(scope="module")
def local_run(workflow_repo, study) -> Path:
    """The same targets, run locally with --cores 2 (the reference)."""
    run = "slurm_local"
    env = _hermetic({**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}"}, workflow_repo)
    _run(_snakemake(*_targets(study, run), "--cores", "2", run=run), workflow_repo, env)
    return workflow_repo / "results" / run


def test_slurm_run_failure_rerun_and_identical_data(workflow_repo, study, slurm_env, local_run):
    run = "slurm"
    run_dir = workflow_repo / "results" / run
    targets = _targets(study, run)
    cmd = _snakemake(*targets, *_slurm_args(), run=run)
    slurm_env = _hermetic(slurm_env, workflow_repo)

    # 1. First submission; one running chunk job is cancelled on the cluster.
    proc = subprocess.Popen(cmd, cwd=workflow_repo, env=slurm_env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")),
                              daemon=True)
    reader.start()
    try:
        cancelled = _cancel_first_running_chunk(slurm_env, proc, time.monotonic() + TIMEOUT)
        proc.wait(timeout=TIMEOUT)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        reader.join(timeout=30)
    first = "".join(lines)
    assert cancelled is not None, "no sweep_chunk job was seen running:\n" + first[-4000:]
    jobid, _ = cancelled
    assert proc.returncode != 0, "the run with a cancelled job must fail:\n" + first[-4000:]

    # The failure is reported with the job's SLURM log path; the log exists and records
    # the cancellation. (A single job's report also names the SLURM state; a group job's
    # report says "Error in group <name>" and lists the rules' own logs.)
    assert (re.search(rf"SLURM-job '{jobid}' failed, SLURM status is: 'CANCELLED'", first)
            or re.search(r"Error in group \w+", first)), first[-4000:]
    logs = set(re.findall(rf"log: (\S*/{jobid}\.log)", first))
    assert logs, f"no log path reported for SLURM job {jobid}:\n{first[-4000:]}"
    for log in logs:
        assert Path(log).is_file(), f"reported SLURM log {log} missing"
        assert f"JOB {jobid} ON" in Path(log).read_text() and "CANCELLED" in Path(log).read_text()

    # The independent trajectory finished regardless (profile: keep-going).
    assert (workflow_repo / targets[1]).is_file(), first[-4000:]

    # 2. The rerun plans only the chunks of the cancelled job (one chunk, or a group of
    # them: the profile bundles chunks into one SLURM job) and what needs them ...
    missing = sorted(c for c in study.chunks(run)[study.sweeps[0]]
                     if not (workflow_repo / c).exists())
    assert missing, "the cancelled job left no chunk missing"
    before = _stamps(run_dir)
    dry = _run(cmd + ["-n"], workflow_repo, slurm_env)
    planned = _job_stats(dry.stdout)
    planned.pop("all", None)
    reasons = _reasons(dry.stdout)
    # Every planned job is there because an output is missing or because its input is
    # being remade; nothing for changed params, code or mtimes.
    assert reasons and set(reasons) <= MISSING_REASONS, f"rerun reasons: {reasons}"
    assert all(c in dry.stdout for c in missing), dry.stdout[-3000:]
    # One sweep + one case: the missing chunks, their analyses and the sweep's assembly,
    # nothing else.
    assert planned == {"sweep_chunk": len(missing), "analyse_chunk": len(missing),
                       "assemble_sweep": 1}, dry.stdout[-3000:]

    # ... runs exactly those jobs, and leaves finished outputs untouched.
    rerun = _run(cmd, workflow_repo, slurm_env)
    ran = _job_stats(rerun.stdout + rerun.stderr)
    ran.pop("all", None)
    assert ran == planned, f"rerun ran {ran}, planned {planned}"
    after = _stamps(run_dir)
    changed = sorted(k for k, v in before.items() if after.get(k) != v)
    assert not changed, f"the rerun rewrote finished outputs: {changed}"

    # 3. Identical in data to the local run, file by file.
    slurm_files = sorted(p.relative_to(run_dir) for p in run_dir.rglob("*.nc"))
    local_files = sorted(p.relative_to(local_run) for p in local_run.rglob("*.nc"))
    assert slurm_files and slurm_files == local_files
    for rel in slurm_files:
        with xr.open_dataset(run_dir / rel) as a, xr.open_dataset(local_run / rel) as b:
            a_attrs = {k: v for k, v in a.attrs.items() if k not in PROVENANCE_ATTRS}
            b_attrs = {k: v for k, v in b.attrs.items() if k not in PROVENANCE_ATTRS}
            assert a_attrs == b_attrs, f"{rel}: global attributes differ"
            # Exact equality (no tolerance): same code, inputs and machine, so the SLURM
            # job must reproduce the local computation bit for bit.
            xr.testing.assert_identical(a.drop_attrs(deep=False), b.drop_attrs(deep=False))
