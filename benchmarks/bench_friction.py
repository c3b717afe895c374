"""Benchmark of the friction stage (geardyn.friction, docs/model.md#friction).

* one converged EHL solve at the default resolution (cold start from Hertz) at the
  paper's operating point (w = 1.5e5 N/m, R = 9.23 mm, u_sp = 2 m/s) and at the corners
  of the required range (p_h 0.1 / 2.5 GPa, u_sp 0.1 / 30 m/s);
* the default friction table (16 S_r x 11 u_sp x 6 w x 3 R = 3168 points, 198 EHL
  solves + Fig. 6 curves + path curves) with 1 and 2 worker processes.

    .venv/bin/python benchmarks/bench_friction.py [--repeat 5] [--no-table]

Prints a table and appends the results to benchmarks/results/friction.{json,md}
(one JSON object per line).  The machine is shared: the numbers are upper bounds.
Targets: one solve <= 50 ms; the default table (>= 1000 points) <= 60 s on 2 cores.
"""

from __future__ import annotations

import argparse

from geardyn.config import load_config
from geardyn.friction import hertz
from geardyn.friction.ehl import EHLSettings, solve_line_contact
from geardyn.friction.rheology import Lubricant
from geardyn.friction.table import build_friction_table

from harness import append_results, timed  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-table", action="store_true")
    args = ap.parse_args()
    config = load_config(None)
    lub, settings = Lubricant.from_config(config), EHLSettings.from_config(config)
    e_red = hertz.reduced_modulus(config["material"]["youngs_modulus"],
                                  config["material"]["poisson_ratio"])
    r = 0.00923
    cases = [("paper point w=1.5e5 N/m, u=2 m/s", 1.5e5, 2.0)]
    for ph in (0.1e9, 2.5e9):
        for u in (0.1, 30.0):
            cases.append((f"p_h={ph / 1e9:g} GPa, u={u:g} m/s", hertz.load_for_pressure(ph, r, e_red), u))
    solve_line_contact(1.5e5, r, 2.0, lub, e_red, settings)      # warm caches (kernel)
    rows = []
    for label, w, u in cases:
        t, sol = timed(lambda: solve_line_contact(w, r, u, lub, e_red, settings), args.repeat)
        rows.append({"operation": f"EHL solve, {label}", "seconds": t,
                     "detail": f"{sol.x.size} nodes, {sol.iterations} Newton iterations"})
    if not args.no_table:
        for workers in (1, 2):
            t, ds = timed(lambda: build_friction_table(config, workers=workers), 1)
            rows.append({"operation": f"default friction table, {workers} worker(s)", "seconds": t,
                         "detail": f"{ds['mu_ehl'].size} points, {ds['h_central'].size} EHL solves"})
    print(f"{'operation':58s} {'time [s]':>10s}  detail")
    for row in rows:
        print(f"{row['operation']:58s} {row['seconds']:10.4f}  {row['detail']}")
    append_results("friction", rows, [("operation", "operation", "s"), ("seconds", "time [s]", ".4g"),
                                      ("detail", "detail", "s")],
                   "friction stage, shared machine", note="shared 2-core machine: upper bounds")

if __name__ == "__main__":
    main()
