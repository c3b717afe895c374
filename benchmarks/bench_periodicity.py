"""Benchmark of the period, distinct-point and band tests (geardyn.analysis.periodicity,
docs/analysis.md, "Period-n detection"): this tree's against another tree's, on the stored
records of a finished study run and on long continuations of some of its values.

Stored records: every value of every ``RUN/sweeps/*/chunk*.nc`` (its ``poincare`` on the
coupled states).  Long records: per chunk file, ``--sample`` values (two thirds with a
period ≥ 3 on the stored record, the rest with none and λ1 > 0.01) integrated on from
their stored final state for ``--periods`` mesh periods (``Integrator``, no new
transient).  On each record both trees' ``detect_period``, ``count_distinct``,
``band_period`` and ``attractor_size`` must agree exactly (mismatches are counted);
CPU (``time.process_time``) per record: the four functions alone, and the indicator path
of ``analyse_poincare`` (period, distinct count, band test when there is no period).

    .venv/bin/python benchmarks/bench_periodicity.py --before /path/to/other/tree

Prints a table and appends it to benchmarks/results/periodicity.{json,md}.
"""

from __future__ import annotations

import argparse
import glob
import time
from pathlib import Path

import numpy as np

from geardyn.analysis import periodicity
from geardyn.analysis.record_extension import COUPLED
from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.simulate import Integrator
from geardyn.io import read_dataset

from harness import append_results, module_of_tree  # noqa: E402

FUNCTIONS = ("detect_period", "count_distinct", "band_period", "attractor_size")
COLUMNS = [("records", "records", "s"), ("n", "n", "d"), ("points", "points", "d"),
           ("mismatches", "mismatches", "d"), ("path_before", "path before µs", ".1f"),
           ("path_after", "path after µs", ".1f")] + [
    (f"{f}_{w}", f"{f} {w} µs", ".1f") for f in FUNCTIONS for w in ("before", "after")]


def indicator_path(mod, x):
    """What analyse_poincare asks of the module (default settings)."""
    period = mod.detect_period(x, 1.0e-3, mod.MAX_PERIOD)
    mod.count_distinct(x, 1.0e-3)
    if period == 0:
        mod.band_period(x, mod.MAX_PERIOD, rel_tol=1.0e-3)


def cpu_per_record(fn, records) -> float:
    t = time.process_time()
    for x in records:
        fn(x)
    return 1e6 * (time.process_time() - t) / len(records)


def mismatches(before, records) -> int:
    count = 0
    for x in records:
        for f in FUNCTIONS:
            a, b = getattr(before, f)(x), getattr(periodicity, f)(x)
            count += not (a == b or (np.isnan(a) and np.isnan(b)))
    return count


def long_records(run: Path, config: dict, sample: int, periods: int, seed: int):
    ms = read_dataset(run / "intermediate" / "mesh_stiffness.nc")
    table = run / "intermediate" / "friction_table.nc"
    ft = read_dataset(table) if table.is_file() else None
    rng = np.random.default_rng(seed)
    models, starts = [], []
    for f in sorted(glob.glob(str(run / "sweeps" / "*" / "chunk*.nc"))):
        ds = read_dataset(f)
        sweep = config["sweeps"][ds.attrs["sweep"]]
        base = GearModel.from_config(config, ms, ft).with_scalars(sweep.get("set", {}))
        pts = ds["poincare"].transpose("direction", "value", "period", "state").values
        fin = ds["final_state"].transpose("direction", "value", "state").values
        lle = ds["lle"].transpose("direction", "value").values
        long_period, chaotic = [], []
        for idx in np.ndindex(pts.shape[:2]):
            n = periodicity.detect_period(pts[idx][:, COUPLED])
            if n >= 3:
                long_period.append(idx)
            elif n == 0 and lle[idx] > 0.01:
                chaotic.append(idx)
        n_long = -(-2 * sample // 3)
        pick = [long_period[i] for i in rng.permutation(len(long_period))[:n_long]] + \
               [chaotic[i] for i in rng.permutation(len(chaotic))[:sample - n_long]]
        for d, v in pick:
            models.append(base.with_scalar(sweep["parameter"],
                                           float(ds["parameter_value"].values[v])))
            starts.append(fin[d, v])
    res = Integrator(dict(config["solver"])).run(models, np.array(starts), 0, periods)
    return [np.ascontiguousarray(res.poincare[b][:, COUPLED]) for b in range(len(models))]


def row(name, before, records):
    out = {"records": name, "n": len(records), "points": len(records[0]),
           "mismatches": mismatches(before, records)}
    for label, mod in (("before", before), ("after", periodicity)):
        out[f"path_{label}"] = cpu_per_record(lambda x: indicator_path(mod, x), records)
        for f in FUNCTIONS:
            out[f"{f}_{label}"] = cpu_per_record(getattr(mod, f), records)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, required=True, help="the other tree")
    ap.add_argument("--run", type=Path, default=Path("results/paper"),
                    help="a finished study run")
    ap.add_argument("--config", default="config/config.yaml", help="the run's config")
    ap.add_argument("--sample", type=int, default=6, help="long records per chunk file")
    ap.add_argument("--periods", type=int, default=10000, help="length of the long records")
    args = ap.parse_args()
    before = module_of_tree(args.before / "src", "analysis.periodicity")
    stored = []
    for f in sorted(glob.glob(str(args.run / "sweeps" / "*" / "chunk*.nc"))):
        pts = read_dataset(f)["poincare"].transpose("direction", "value", "period",
                                                    "state").values
        stored += [np.ascontiguousarray(pts[idx][:, COUPLED]) for idx in np.ndindex(pts.shape[:2])]
    for f in FUNCTIONS:           # compile or load the cache outside the timing
        getattr(periodicity, f)(stored[0])
    rows = [row("stored", before, stored)]
    if args.sample:
        rows.append(row("continued", before,
                        long_records(args.run, load_config(args.config), args.sample,
                                     args.periods, seed=0)))
    for r in rows:
        print(", ".join(f"{k} {format(r[k], f)}" for k, _, f in COLUMNS))
    append_results("periodicity", rows, COLUMNS,
                   f"--before {args.before}, run {args.run}, CPU µs per record",
                   before=str(args.before))


if __name__ == "__main__":
    main()
