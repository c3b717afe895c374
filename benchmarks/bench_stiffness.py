"""Benchmark of the mesh-stiffness stage (geardyn.stiffness, docs/model.md#mesh-stiffness).

Times the whole stage (``compute_mesh_stiffness``: LTCA at 3 fit loads + the operating
load for μ = 0, 0.05, 0.09, Ishikawa, ISO, Fourier) for the default gear, at the default
128 positions and at 64/512 positions and with 5 face slices, plus its pieces (tooth
compliances of all positions, one LTCA solve).  The target is ≤ 5 s for the default gear
on one core; BLAS threads are pinned to 1.

    .venv/bin/python benchmarks/bench_stiffness.py [--repeat 3]

Prints a table and appends the results to benchmarks/results/stiffness.{json,md}
(one JSON object per line).  The machine is shared: the numbers are upper bounds.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402

import numpy as np  # noqa: E402

from geardyn.config import load_config  # noqa: E402
from geardyn.geometry import GearPair  # noqa: E402
from geardyn.stiffness.contact import ContactLaw  # noqa: E402
from geardyn.stiffness.ltca import MeshPositions, pair_compliance, solve_load_sharing  # noqa: E402
from geardyn.stiffness.mesh import compute_mesh_stiffness  # noqa: E402

from harness import append_results, best  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    rows = []
    for label, sets in (("stage, default (128 positions, 3 mu)", []),
                        ("stage, 64 positions", ["stiffness.positions=64"]),
                        ("stage, 512 positions", ["stiffness.positions=512"]),
                        ("stage, 128 positions, 5 slices", ["stiffness.slices=5"])):
        cfg = load_config(None, sets)
        rows.append({"operation": label, "seconds": best(lambda: compute_mesh_stiffness(cfg), args.repeat)})
    cfg = load_config()
    pair = GearPair.from_config(cfg)
    pos = MeshPositions.of(pair, np.arange(128) / 128)
    rows.append({"operation": "tooth compliances, 2 pairs x 128 positions",
                 "seconds": best(lambda: pair_compliance(pair, pos), args.repeat)})
    q = pair_compliance(pair, pos)[:, None, :]
    law = ContactLaw("palmov", youngs_modulus=pair.youngs_modulus,
                     poisson_ratio=pair.poisson_ratio, length=pair.face_width)
    rows.append({"operation": "one LTCA solve, 128 positions",
                 "seconds": best(lambda: solve_load_sharing(q, np.zeros_like(q), law, 4500.0), args.repeat)})
    print(f"{'operation':48s} {'time [s]':>10s}")
    for r in rows:
        print(f"{r['operation']:48s} {r['seconds']:10.3g}")
    append_results("stiffness", rows, [("operation", "operation", "s"), ("seconds", "time [s]", ".3g")],
                   "mesh-stiffness stage, one BLAS thread, shared machine",
                   target="stage <= 5 s for the default gear on one core",
                   note="shared 2-core machine: upper bounds")

if __name__ == "__main__":
    main()
