"""A corrupt numba cache entry recovers itself (geardyn.dynamics.jit): a truncated index
and a bit-flipped data file are each removed with one notice on stderr and compiled
afresh; the next run loads the fresh entries without a notice.

Runs in subprocesses on a private ``NUMBA_CACHE_DIR`` (never the suite's shared cache),
with the smallest cached functions of the package (two loops of
``geardyn.analysis.periodicity_loops``: seconds to compile).  Without the SHA-256 that
entries carry, the flipped byte in the middle of an ``.nbc`` (in its object code) loaded
and ran without any error (measured with numba 0.68), and the truncated index failed every
run with ``UnpicklingError: pickle data was truncated``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ("import numpy as np\n"
          "from geardyn.analysis.periodicity_loops import all_finite, finite_rows\n"
          "x = np.array([[0.0, 1.0], [np.nan, 2.0]])\n"
          "print(all_finite(x), finite_rows(x).tolist())\n")
EXPECTED = "False [True, False]"   # row 1 holds a NaN


def run(cache: Path, debug: bool = False) -> subprocess.CompletedProcess:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache),
           "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")])}
    env.pop("NUMBA_DEBUG_CACHE", None)
    if debug:
        env["NUMBA_DEBUG_CACHE"] = "1"
    proc = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                          env=env, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-1] == EXPECTED, proc.stdout
    return proc


def notices(proc) -> list[str]:
    return [line for line in proc.stderr.splitlines() if line.startswith("geardyn: ")]


def test_a_truncated_index_and_a_flipped_data_byte_are_removed_and_recompiled(tmp_path):
    cache = tmp_path / "numba"
    first = run(cache)
    assert notices(first) == [] and "Traceback" not in first.stderr
    folder = cache / "geardyn.analysis"
    index = next(folder.glob("periodicity_loops.all_finite-*.nbi"))
    data = next(folder.glob("periodicity_loops.finite_rows-*.1.nbc"))
    index.write_bytes(index.read_bytes()[:20])            # a write cut short
    flipped = bytearray(data.read_bytes())
    flipped[len(flipped) // 2] ^= 0x10                    # one bit, inside the object code
    data.write_bytes(bytes(flipped))

    second = run(cache)
    assert "Traceback" not in second.stderr, second.stderr
    lines = notices(second)
    assert len(lines) == 2, second.stderr
    by_function = {f: next(line for line in lines if f"periodicity_loops.{f} " in line)
                   for f in ("all_finite", "finite_rows")}
    assert "UnpicklingError" in by_function["all_finite"]
    assert f"{data.name} is truncated or altered" in by_function["finite_rows"]
    for line in lines:
        assert str(folder) in line and "compiling it afresh" in line, line

    # the fresh entries were saved: loaded by the next run, without a notice
    third = run(cache, debug=True)
    assert notices(third) == [], third.stderr
    for name in ("all_finite", "finite_rows"):
        assert any("[cache] data loaded from" in line and f".{name}-" in line
                   for line in third.stdout.splitlines()), third.stdout
