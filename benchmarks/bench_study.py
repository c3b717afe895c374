"""The whole study through Snakemake into a temporary directory: wall, CPU, split by rule.

    python benchmarks/bench_study.py [--config config/config.yaml] [--cores 2]
                                     [--before OLD_TREE] [--targets all archive]

Runs ``snakemake TARGETS --cores N --configfile CONFIG`` with this tree's Snakefile and
``src/`` (so its warm numba cache is used) and the outputs in a fresh temporary
directory (``--directory``; ``config/`` and ``envs/`` linked in as the archive reads
them), then prints the wall time, the CPU time of all jobs (user + sys of the Snakemake
process and every job it waited for) and, from the rules' ``benchmark:`` files, the CPU
seconds, wall seconds and job count per rule (rules without one are "other": CPU total
minus the rules measured).  Snakemake and job start-up are included, as in a real run.

With ``--before OLD_TREE`` (a whole tree of the previous implementation, e.g. ``git
archive 5982f0b | tar -x -C /tmp/prev``), the same study runs there too, one after the
other in this run; its numba cache is warmed first by a one-value sweep (untimed), as
this tree's is.  The config must be valid in both trees (``--config`` of OLD_TREE's own
config by default for it: the same file name under OLD_TREE).
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from harness import append_results  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
RULES = [  # benchmark file (relative to results/<run>/benchmarks/) -> rule
    (r"sweeps/[^/]+/chunk[^/]*\.tsv", "sweep_chunk"),
    (r"sweeps/[^/]+/indicators[^/]*\.tsv", "analyse_chunk"),
    (r"assemble_[^/]*\.tsv", "assemble_sweep"),
    (r"trajectory_[^/]*\.tsv", "trajectory"),
    (r"continuation_[^/]*\.tsv", "continuation"),
    (r"model_variants/[^/]*\.tsv", "model_variant_sweeps"),
    (r"([^/]+)\.tsv", None),   # one-job rules: the file is named after the rule
]


def _rule(rel: str) -> str:
    for pattern, rule in RULES:
        m = re.fullmatch(pattern, rel)
        if m:
            return rule or m.group(1)
    return "other"


def _split(bench_dir: Path) -> dict[str, dict]:
    """Per rule: jobs, CPU s and wall s summed over its benchmark files."""
    out: dict[str, dict] = {}
    for f in sorted(bench_dir.rglob("*.tsv")):
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        if not rows:
            continue
        r = out.setdefault(_rule(f.relative_to(bench_dir).as_posix()),
                           {"jobs": 0, "cpu_s": 0.0, "wall_s": 0.0})
        r["jobs"] += 1
        r["cpu_s"] += float(rows[-1]["cpu_time"])
        r["wall_s"] += float(rows[-1]["s"])
    return out


def _env(tree: Path) -> dict[str, str]:
    return {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}", "PYTHONPATH": str(tree / "src")}


def _warm(tree: Path, config: Path) -> None:
    """Load (or compile, the first time) the tree's numba cache: a one-value sweep."""
    sweeps = yaml.safe_load(config.read_text()).get("sweeps") or {}
    if not sweeps:
        return
    name = next(iter(sweeps))
    # one chain: a config's chains per chunk need that many values (older trees lack the key)
    chains = ["--set", f"sweeps.{name}.chains=1"] if "chains" in sweeps[name] else []
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "geardyn.cli", "sweep", "--config", str(config),
                        "--sweep", name, "--set", f"sweeps.{name}.points=2", *chains,
                        "--set", f"sweeps.{name}.chunks=1", "--set", "solver.transient_periods=1",
                        "--set", "solver.recorded_periods=30", "--out", f"{tmp}/warm.nc"],
                       env=_env(tree), check=True, stdout=subprocess.DEVNULL, cwd=tree)


def run_study(tree: Path, config: Path, cores: int, targets: list[str]) -> dict:
    run = yaml.safe_load(config.read_text())["run"]
    with tempfile.TemporaryDirectory(prefix="geardyn-study-") as tmp:
        work = Path(tmp)
        for name in ("config", "envs"):
            if (tree / name).exists():
                (work / name).symlink_to(tree / name)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run([str(BIN / "snakemake"), *targets, "--snakefile",
                               str(tree / "Snakefile"), "--directory", str(work), "--cores",
                               str(cores), "--configfile", str(config), "--quiet", "all"],
                              env=_env(tree), cwd=work, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode != 0:
            sys.stderr.write(proc.stderr[-4000:])
            raise SystemExit(f"snakemake failed in {tree} (exit {proc.returncode})")
        split = _split(work / "results" / run / "benchmarks")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    split["other (no benchmark file: snakemake, figures, tables, archive)"] = {
        "jobs": 0, "cpu_s": max(0.0, cpu - sum(r["cpu_s"] for r in split.values())),
        "wall_s": float("nan")}
    return {"wall_s": wall, "cpu_s": cpu, "split": split}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--before", type=Path, help="a whole tree of the previous implementation")
    ap.add_argument("--targets", nargs="+", default=["all", "archive"])
    args = ap.parse_args()
    trees = [("this tree", REPO)] + ([("before", args.before.resolve())] if args.before else [])
    results = {}
    for label, tree in trees:
        config = (tree / args.config).resolve()
        _warm(tree, config)
        results[label] = run_study(tree, config, args.cores, args.targets)
    load = os.getloadavg()[0]
    rows = []
    print(f"study {args.config}, targets {' '.join(args.targets)}, --cores {args.cores} "
          f"(load average at the end {load:.1f})")
    for label, r in results.items():
        print(f"\n{label}: wall {r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s")
        print(f"  {'rule':62s} {'jobs':>5s} {'CPU s':>8s} {'wall s':>8s}")
        for rule, s in sorted(r["split"].items(), key=lambda kv: -kv[1]["cpu_s"]):
            print(f"  {rule:62s} {s['jobs']:5d} {s['cpu_s']:8.1f} {s['wall_s']:8.1f}")
            rows.append({"tree": label, "rule": rule, **s})
        rows.append({"tree": label, "rule": "TOTAL", "jobs": sum(
            s["jobs"] for s in r["split"].values()), "cpu_s": r["cpu_s"], "wall_s": r["wall_s"]})
    append_results("bench_study", rows, [("tree", "tree", "s"), ("rule", "rule", "s"),
                                         ("jobs", "jobs", "d"), ("cpu_s", "CPU (s)", ".1f"),
                                         ("wall_s", "wall (s)", ".1f")],
                   f"{args.config}, --cores {args.cores}, load {load:.1f}",
                   config=args.config, cores=args.cores, targets=args.targets,
                   load_average=load)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
