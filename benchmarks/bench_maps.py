"""Benchmark of the map stage (geardyn.maps, docs/maps.md): the cost of one map row and
what the shortened record extension of the maps costs in indicator agreement.

One row of a paper-config map (default: ``speed_friction`` at μ0 = 0.05, 200 speeds x 2
directions, 500 + 200 mesh periods x 256 steps), integrated once, labelled with the map's
``extend_record`` and with the sweeps' ``analysis.extend_record``; the labels are compared
value by value (same integration, so only the extension differs).

    .venv/bin/python benchmarks/bench_maps.py [--config config/config.yaml] [--map speed_friction] [--at 0.05]

Prints a table and appends the results to benchmarks/results/maps.{json,md}.
The machine is shared: the times are upper bounds.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from geardyn.analysis.record_extension import analyse_chunk
from geardyn.config import load_config
from geardyn.maps.compute import row_config
from geardyn.maps.stage import MAP_TILE
from geardyn.dynamics.sweep import sweep_chunk
from geardyn.commands import upstream_datasets

from harness import append_results  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--map", default="speed_friction")
    ap.add_argument("--at", type=float, default=0.05, help="outer value of the row (SI)")
    ap.add_argument("--mesh-stiffness", help="mesh_stiffness.nc (default: computed)")
    args = ap.parse_args()
    config = load_config(args.config)
    up = upstream_datasets(MAP_TILE, config, {"mesh_stiffness": args.mesh_stiffness})
    row = row_config(config, args.map, args.at)
    sweep = {**row["sweeps"][args.map], "chunks": 1}
    row["sweeps"][args.map] = sweep
    sweep_chunk(row, args.map, 0, **up)                      # warm-up: kernel compiled/loaded
    t0, c0 = time.perf_counter(), time.process_time()
    ds = sweep_chunk(row, args.map, 0, **up)
    t_int, c_int = time.perf_counter() - t0, time.process_time() - c0
    rows, labels = [], {}
    for name, ext in (("map", row["analysis"]["extend_record"]),
                      ("sweeps", config["analysis"]["extend_record"])):
        cfg = {**row, "analysis": {**row["analysis"], "extend_record": ext}}
        t0, c0 = time.perf_counter(), time.process_time()
        ind = analyse_chunk(ds, cfg, **up)
        labels[name] = ind
        rows.append({"labels": f"{name} extend_record {list(ext)}",
                     "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0,
                     "agree_pct": 100 * float(ind.indicators_agree.mean()),
                     "extended": int((ind.record_periods > config["solver"]["recorded_periods"]).sum())})
    a, b = labels["map"], labels["sweeps"]
    n = a.regime.size
    same = 100 * float((a.regime.values == b.regime.values).mean())
    n_values = ds.sizes["value"] * ds.sizes["direction"]
    for r in rows:
        r["same_regime_pct"] = same
    print(f"row {args.map} at {args.at}: {n_values} values; integration wall {t_int:.1f} s, "
          f"CPU {c_int:.1f} s ({1e3 * c_int / n_values:.2f} ms CPU per value)")
    for r in rows:
        print(f"  {r['labels']}: wall {r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s, indicators "
              f"agree on {r['agree_pct']:.1f} %, {r['extended']} extended")
    print(f"  same regime label on {same:.1f} % of the {n} values")
    diff = np.argwhere(a.regime.values != b.regime.values)
    print("  differing (direction, index):", [tuple(map(int, d)) for d in diff][:20])
    append_results("maps", rows,
                   [("labels", "labels", ""), ("wall_s", "wall (s)", ".1f"), ("cpu_s", "CPU (s)", ".1f"),
                    ("agree_pct", "agree (%)", ".1f"), ("extended", "extended", "d"),
                    ("same_regime_pct", "same regime (%)", ".1f")],
                   f"{args.map} row at {args.at}, {n_values} values, shared machine",
                   integration_wall_s=t_int, integration_cpu_s=c_int, values=n_values,
                   map=args.map, at=args.at)


if __name__ == "__main__":
    main()
