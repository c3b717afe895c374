"""Two runs of the study in one directory: scripts/snakemake.sh refuses the second with one
line while the first is in progress, however the directory is spelled (here through a
symlink), and the first finishes with its data intact.

Before, the wrapper compared the symlinked spelling with /proc/PID/cwd (always resolved),
took the running study's lock for a stale one, unlocked it and ran beside it: one run's
write_dataset removed the other's temporary, snakemake then removed the other's finished
output, and both failed.  Small targets of config/test.yaml (the intermediate datasets,
seconds each), under run names of their own.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from geardyn.io import read_dataset

INTERMEDIATES = ("friction_table", "mesh_stiffness", "fractal_backlash")
TIMEOUT = 600   # s, per run: generous, the two cores are shared


def snakemake_cmd(*targets: str, run: str) -> list[str]:
    return [str(Path(sys.executable).parent / "snakemake"), *targets, "--cores", "1",
            "--configfile", "config/test.yaml", "--config", f"run={run}"]


def _targets(run: str, names) -> list[str]:
    return [f"results/{run}/intermediate/{n}.nc" for n in names]


def _start_until_locked(cmd, repo: Path, env) -> subprocess.Popen:
    """Start ``cmd`` in ``repo`` and return once snakemake has locked the directory (its
    lock files exist), i.e. while its jobs run."""
    proc = subprocess.Popen(cmd, cwd=repo, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env, start_new_session=True)
    locks = repo / ".snakemake" / "locks"
    deadline = time.monotonic() + TIMEOUT
    while proc.poll() is None and time.monotonic() < deadline:
        if locks.is_dir() and any(locks.iterdir()):
            return proc
        time.sleep(0.01)
    out = proc.communicate(timeout=60)[0] if proc.poll() is None else proc.stdout.read()
    pytest.fail(f"the first run ended (status {proc.returncode}) before it was seen "
                f"running:\n{out[-3000:]}")


def _refused(second: subprocess.CompletedProcess, repo: Path, *words) -> str:
    assert second.returncode != 0, second.stdout[-2000:] + second.stderr[-2000:]
    lines = second.stderr.strip().splitlines()
    assert len(lines) == 1, second.stderr
    assert "refused: a run of the workflow is in progress in " + str(repo.resolve()) in lines[0]
    for w in words:
        assert w in lines[0], lines[0]
    assert second.stdout == "", second.stdout   # snakemake never started
    return lines[0]


def _finished_intact(first: subprocess.Popen, repo: Path, targets) -> None:
    out = first.communicate(timeout=TIMEOUT)[0]
    assert first.returncode == 0, out[-4000:]
    assert "removing the stale lock" not in out
    for target in targets:
        read_dataset(repo / target)   # complete, and its data match their checksum
    run_dir = repo / Path(targets[0]).parts[0] / Path(targets[0]).parts[1]
    assert not list(run_dir.rglob("*.part"))


@pytest.mark.workflow
def test_a_second_wrapper_run_through_a_symlink_is_refused(workflow_repo, workflow_env,
                                                           tmp_path):
    link = tmp_path / "link"
    link.symlink_to(workflow_repo)
    targets = _targets("twice", INTERMEDIATES)
    args = snakemake_cmd(*targets, run="twice")[1:]
    first = _start_until_locked(["bash", "scripts/snakemake.sh", *args], workflow_repo,
                                workflow_env)
    try:
        second = subprocess.run(["bash", str(link / "scripts" / "snakemake.sh"), *args],
                                cwd=link, capture_output=True, text=True, env=workflow_env,
                                timeout=120)
        _refused(second, workflow_repo, f"pid {first.pid} since ")
    finally:
        _finished_intact(first, workflow_repo, targets)


@pytest.mark.workflow
def test_a_snakemake_started_without_the_wrapper_is_seen_through_a_symlink(
        workflow_repo, workflow_env, tmp_path):
    # the check that was broken by the path's spelling: a snakemake process whose working
    # directory (resolved) is this one
    link = tmp_path / "link"
    link.symlink_to(workflow_repo)
    targets = _targets("twice_plain", INTERMEDIATES[:1])
    cmd = snakemake_cmd(*targets, run="twice_plain")
    first = _start_until_locked(cmd, workflow_repo, workflow_env)
    try:
        second = subprocess.run(["bash", str(link / "scripts" / "snakemake.sh"), *cmd[1:]],
                                cwd=link, capture_output=True, text=True, env=workflow_env,
                                timeout=120)
        _refused(second, workflow_repo, "snakemake pid ")
    finally:
        _finished_intact(first, workflow_repo, targets)
