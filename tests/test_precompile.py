"""``geardyn compile`` fills numba's cache with every kernel the jobs call: after it, a
sweep chunk (with its analysis), a sweep of the friction-model variant kernel and the
continuation map's orbit write no cache entry of their own (numba's NUMBA_DEBUG_CACHE
log of each command names every entry it saves)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from geardyn.precompile import PARTS, compile_kernels

ROOT = Path(__file__).resolve().parents[1]
TEST_CONFIG = str(ROOT / "config" / "test.yaml")
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                    os.environ.get("PYTHONPATH", "")])}
# s: on an empty cache the compile takes minutes on the 2-core machine, beside the other
# xdist worker
TIMEOUT = 1800


def geardyn(*args, env=None):
    proc = subprocess.run([sys.executable, "-m", "geardyn.cli", *args], capture_output=True,
                          text=True, env={**ENV, **(env or {})}, cwd=ROOT, timeout=TIMEOUT)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout + proc.stderr


JOBS = {
    "sweep chunk": ["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a", "--chunk", "0",
                    "--out", "{tmp}/sweep.nc"],
    "variant sweep chunk": ["sweep", "--config", TEST_CONFIG, "--sweep", "fig09a",
                            "--chunk", "1", "--set", "friction.sliding=dynamic",
                            "--out", "{tmp}/variant.nc"],
    "orbit": ["orbit", "--config", TEST_CONFIG, "--json"],
}


@pytest.fixture(scope="module")
def compiled():
    out = geardyn("compile")
    assert out.count("compiled or loaded:") == 8, out


@pytest.mark.parametrize("job", JOBS)
def test_a_job_after_compile_saves_no_cache_entry(compiled, job, tmp_path):
    log = geardyn(*(a.format(tmp=tmp_path) for a in JOBS[job]), env={"NUMBA_DEBUG_CACHE": "1"})
    assert "[cache] data loaded from" in log  # the log is on: the job used the cache
    saved = [line for line in log.splitlines() if "[cache] data saved to" in line]
    assert not saved, "\n".join(saved)


def test_an_unknown_part_names_the_allowed_ones():
    with pytest.raises(ValueError, match="allowed: " + ", ".join(PARTS)):
        compile_kernels("vector")
