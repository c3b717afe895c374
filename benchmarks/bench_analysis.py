"""Benchmark of rule ``analyse_chunk`` (geardyn.analysis.record_extension, docs/analysis.md,
"Record extension"): CPU time per chunk on the chunk files of a finished study run, and
the labels compared value by value with that run's own indicator files.

Each chunk ``RUN/sweeps/<sweep>/chunk<k>.nc`` is analysed in this process as the rule
does (``ANALYSE_CHUNK.run``, no output written); CPU is ``time.process_time`` of that call
(no start-up).  Beside it: the run's own ``analyse_chunk`` CPU (Snakemake's
``benchmarks/sweeps/<sweep>/indicators<k>.tsv``, start-up included) and, against the run's
``indicators<k>.nc``, how many values change regime, ``record_periods`` or agreement.

    .venv/bin/python benchmarks/bench_analysis.py --run results/paper [--chunks fig13b_000 ...]

``--save DIR`` writes each chunk's new indicator dataset to ``DIR/<chunk>.nc``, so two
trees (``PYTHONPATH=OTHER/src``) on the same chunk files compare value by value with
``scripts/compare_datasets.py DIR_A DIR_B``.

Prints a table and appends it to benchmarks/results/analysis.{json,md}.
"""

from __future__ import annotations

import argparse
import csv
import time
from pathlib import Path

import xarray as xr

from geardyn.analysis.regimes import DIVERGED
from geardyn.analysis.stage import ANALYSE_CHUNK
from geardyn.config import load_config

from harness import append_results  # noqa: E402

COLUMNS = [("chunk", "chunk", "s"), ("cpu_run", "run's CPU s", ".1f"),
           ("cpu", "this tree's CPU s", ".1f"), ("regime", "regime changes", "d"),
           ("periods", "record_periods changes", "d"), ("agree_run", "run's agree", ".4f"),
           ("agree", "this tree's agree", ".4f"), ("extended", "extended", "d"),
           ("longest", "at longest", "d")]


def run_cpu(run: Path, sweep: str, chunk: str) -> float:
    """The run's own CPU seconds of one analyse_chunk job (Snakemake benchmark file)."""
    path = run / "benchmarks" / "sweeps" / sweep / f"indicators{chunk}.tsv"
    if not path.is_file():
        return float("nan")
    with open(path, encoding="utf-8") as fh:
        return float(list(csv.DictReader(fh, delimiter="\t"))[-1]["cpu_time"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", default="results/paper", help="a finished study run")
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--chunks", nargs="*", help="sweep_chunk names, e.g. fig13b_000 "
                    "(default: every chunk file of the run)")
    ap.add_argument("--save", help="directory for the new indicator datasets (<chunk>.nc)")
    args = ap.parse_args()
    run, config = Path(args.run), load_config(args.config)
    chunks = args.chunks or sorted(f"{p.parent.name}_{p.stem[5:]}"
                                   for p in run.glob("sweeps/*/chunk*.nc"))
    rows = []
    for item in chunks:
        sweep, chunk = item.rsplit("_", 1)
        cfg = ANALYSE_CHUNK.config(config, sweep=sweep)
        inputs = {n: str(run / "intermediate" / f"{n}.nc")
                  for n in ANALYSE_CHUNK.inputs(cfg) if n != "chunk"}
        inputs["chunk"] = str(run / "sweeps" / sweep / f"chunk{chunk}.nc")
        t0 = time.process_time()
        new = ANALYSE_CHUNK.run(cfg, inputs, {}, sweep=sweep, chunk=chunk)["indicators"]
        cpu = time.process_time() - t0
        if args.save:
            Path(args.save).mkdir(parents=True, exist_ok=True)
            new.to_netcdf(Path(args.save) / f"{item}.nc")
        old = xr.open_dataset(run / "sweeps" / sweep / f"indicators{chunk}.nc")
        keep = old.regime.values != DIVERGED
        periods = new.record_periods.values
        lengths = cfg["analysis"]["extend_record"]
        rows.append({
            "chunk": item, "cpu_run": run_cpu(run, sweep, chunk), "cpu": cpu,
            "regime": int((old.regime.values != new.regime.values).sum()),
            "periods": int((old.record_periods.values != periods).sum()),
            "agree_run": float(old.indicators_agree.values[keep].mean()),
            "agree": float(new.indicators_agree.values[keep].mean()),
            "n": int(keep.sum()),
            "extended": int((periods > cfg["solver"]["recorded_periods"]).sum()),
            "longest": int((periods == lengths[-1]).sum()) if lengths else 0})
        print(" | ".join(format(rows[-1][k], f) for k, _, f in COLUMNS), flush=True)
    n = sum(r["n"] for r in rows)
    total = {k: sum(r[k] for r in rows) for k in ("cpu_run", "cpu", "regime", "periods", "n",
                                                   "extended", "longest")}
    total.update(chunk="total", agree_run=sum(r["agree_run"] * r["n"] for r in rows) / n,
                 agree=sum(r["agree"] * r["n"] for r in rows) / n)
    rows.append(total)
    print(" | ".join(format(total[k], f) for k, _, f in COLUMNS))
    append_results("analysis", rows, COLUMNS, f"analyse_chunk on {run}", run=str(run))


if __name__ == "__main__":
    main()
