"""Benchmark of the continuation stage (geardyn.continuation, docs/continuation.md).

The period-1 branch of the paper config's Fig. 9b sweep (μ0 = 0.05) across its whole
range Ω ∈ [0.5, 3.5] (256 steps per mesh period, with fold, period-doubling and
Neimark–Sacker location), then the whole sweep continuation (plus the period-2 branches
switched onto at its visible period doublings), each once after a warm-up that compiles.

    .venv/bin/python benchmarks/bench_continuation.py [--config config/config.yaml] [--sweep fig09b]

Prints a table and appends the results to benchmarks/results/continuation.{json,md}.
The machine is shared: the numbers are upper bounds.
"""

from __future__ import annotations

import argparse
import os

import numpy as np

from geardyn.config import load_config
from geardyn.continuation.arclength import Continuation
from geardyn.continuation.gear import GearPoincareMap
from geardyn.continuation.sweep import SETTINGS, attracting_orbit, branch_options, continue_sweep
from geardyn.dynamics.parameters import GearModel

from harness import append_results, timed  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--sweep", default="fig09b")
    args = ap.parse_args()
    config = load_config(args.config)
    sweep = config["sweeps"][args.sweep]
    model = GearModel.from_config(config).with_scalars(sweep.get("set", {}))
    pmap = GearPoincareMap(model, sweep["parameter"], config["solver"])
    bounds = (sweep["start"], sweep["stop"])
    opts = branch_options(bounds)

    def branch():
        start = attracting_orbit(pmap, sweep["start"], config["solver"]["transient_periods"])
        return Continuation(pmap, 1, pmap.scale(), SETTINGS["tol"], monitors=pmap.grazing).run(
            start, bounds, **opts)

    branch()  # compile
    t_branch, br = timed(branch, 1)
    t_sweep, ds = timed(lambda: continue_sweep(config, args.sweep), 1)
    rows = [{"case": f"period-1 branch, {args.sweep}", "seconds": t_branch,
             "points": int(br.parameter.size), "bifurcations": len(br.bifurcations)},
            {"case": f"sweep continuation, {args.sweep}", "seconds": t_sweep,
             "points": int(ds.sizes["point"]), "bifurcations": int(ds.sizes["bifurcation"])}]
    for r in rows:
        print(f"{r['case']:40s} {r['seconds']:8.1f} s  {r['points']:5d} points  "
              f"{r['bifurcations']:3d} bifurcation points")
    append_results("continuation", rows,
                   [("case", "case", "s"), ("seconds", "time (s)", ".1f"),
                    ("points", "points", "d"), ("bifurcations", "bifurcation points", "d")],
                   heading=f"{args.config}, steps_per_period {config['solver']['steps_per_period']}",
                   config=args.config, steps_per_period=config["solver"]["steps_per_period"],
                   load=float(np.round(os.getloadavg()[0], 2)))


if __name__ == "__main__":
    main()
