"""Phase tables of a sweep job: ``Integrator.prepare`` for the batches of one 1000-value Ω sweep.

    python benchmarks/bench_tables.py [--before OLD_SRC] [--repeat 2]

Sweep fig09b of config/config.yaml (μ0 = 0.05, LTCA stiffness and load sharing from the
stiffness stage), 256 steps: 135 batches of 16 models (8 chains per direction), as
``geardyn sweep`` prepares them.  CPU seconds (``time.process_time``) of the first table
(scipy.interpolate's import and the segment splines) and of the other 135 × 16, in a
fresh process per tree; with ``--before`` the tree at OLD_SRC too, alternating.  Both
print a SHA-256 of every grid, table, step and parameter array: equal digests mean the
tables are the same to the bit.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

CHILD = r"""
import hashlib, json, sys, time
import numpy as np
from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.phase_tables import build_tables
from geardyn.io import read_dataset

config = load_config(sys.argv[1])
base = GearModel.from_config(config, read_dataset(sys.argv[2])).with_scalars(
    config["sweeps"]["fig09b"]["set"])
omegas = np.linspace(0.5, 3.5, 135 * 16)
t0 = time.process_time()
build_tables(base.with_scalar("omega", 1.0), 256)
t1 = time.process_time()
integ, digest = Integrator(config["solver"]), hashlib.sha256()
for k in range(135):
    prepared = integ.prepare([base.with_scalar("omega", w) for w in omegas[16 * k:16 * k + 16]])
    for a in prepared:
        digest.update(np.ascontiguousarray(a).tobytes())
t2 = time.process_time()
print(json.dumps({"first_s": t1 - t0, "batches_s": t2 - t1, "digest": digest.hexdigest()}))
"""


def _run(src: Path, config: Path, stiffness: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(src), "OMP_NUM_THREADS": "1",
           "OPENBLAS_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", CHILD, str(config), str(stiffness)], env=env,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> int:
    sys.path.insert(0, str(REPO / "benchmarks"))
    from bench_sweep import _mesh_stiffness

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, help="src/ of the previous implementation")
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    trees = [("this tree", REPO / "src")] + ([("before", args.before)] if args.before else [])
    with tempfile.TemporaryDirectory() as tmp:
        stiffness = Path(tmp) / "mesh_stiffness.nc"
        _mesh_stiffness(stiffness)
        runs = {name: [] for name, _ in trees}
        for _ in range(args.repeat):
            for name, src in trees:
                runs[name].append(_run(src, REPO / "config" / "config.yaml", stiffness))
    print(f"phase tables of a 1000-value sweep job (135 batches x 16 models, 256 steps); "
          f"CPU, best of {args.repeat} (load {os.getloadavg()[0]:.1f})")
    for name, rs in runs.items():
        first = min(r["first_s"] for r in rs)
        rest = min(r["batches_s"] for r in rs)
        print(f"  {name:10s} first table {first:.3f} s, 135 batches {rest:.3f} s "
              f"({rest / 2160 * 1e3:.3f} ms per table)  digest {rs[0]['digest'][:16]}")
    digests = {r["digest"] for rs in runs.values() for r in rs}
    print(f"  identical tables in every run: {len(digests) == 1}")
    return 0 if len(digests) == 1 else 1


if __name__ == "__main__":
    raise SystemExit(main())
