"""The whole study through Snakemake into a temporary directory: wall, CPU, split by rule.

    python benchmarks/bench_study.py [--config config/config.yaml] [--cores 2]
                                     [--before OLD_TREE] [--targets all archive]
                                     [--keep DIR]

Runs ``scripts/snakemake.sh TARGETS --cores N --configfile CONFIG`` (the launcher
``reproduce.sh`` uses, with its scheduler; plain ``snakemake`` for a tree without one)
with this tree's Snakefile and ``src/`` (so its warm numba cache is used) and the outputs
in a fresh temporary directory (``--directory``; ``config/`` and ``envs/`` linked in as
the archive reads them), then prints the wall time, the CPU time of all jobs (user + sys
of the Snakemake process and every job it waited for) and, from the rules' ``benchmark:``
files, the CPU seconds, wall seconds and job count per rule (rules without one are
"other": CPU total minus the rules measured).  Snakemake and job start-up are included, as in a real run.

With ``--before OLD_TREE`` (a whole tree of the previous implementation, e.g. ``git
archive 5982f0b | tar -x -C /tmp/prev``), the same study runs there too, one after the
other in this run; its numba cache is warmed first by a one-value sweep (untimed), as
this tree's is.  The config must be valid in both trees (``--config`` of OLD_TREE's own
config by default for it: the same file name under OLD_TREE).

Snakemake's ``benchmark:`` files sample a job's CPU once a second for its first 30 s and
every 30 s after that, so they miss up to that much of every job's last interval.  The
exact split is taken at process exit instead: a ``sitecustomize`` hook (on ``PYTHONPATH``
of the run only) appends each Python process's own CPU (user + sys, its waited children
included), its rule and whether it loaded numba to a file; Snakemake's own process is the
row ``snakemake``.

``--keep DIR`` keeps each run's ``results/<run>/`` as ``DIR/this_tree`` (and
``DIR/before``), so two runs' data can be compared (``scripts/compare_datasets.py``).

With ``--seed RUN_DIR`` (e.g. ``results/paper`` of a finished run) the intermediate,
sweep and dataset files of that run are copied in first, so only the tail runs: tables,
figures, report items and the archive.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import resource
import shutil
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
    (r"continuation_[^/]*\.tsv", "continuation_sweep"),
    (r"model_variants/[^/]*\.tsv", "model_variant"),
    (r"maps/[^/]+/tile[^/]*\.tsv", "map_tile"),
    (r"maps/assemble_[^/]*\.tsv", "assemble_map"),
    (r"calibration/point[^/]*\.tsv", "calibration_point"),
    (r"([^/]+)\.tsv", None),   # one-job rules: the file is named after the rule
]


def _rule(rel: str) -> str:
    for pattern, rule in RULES:
        m = re.fullmatch(pattern, rel)
        if m:
            return rule or m.group(1)
    return "other"


def _number(text: str) -> float:
    """A benchmark file's value; 0 where Snakemake took no sample ("NA": a job shorter
    than its first sampling interval)."""
    try:
        return float(text)
    except ValueError:
        return 0.0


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
        r["cpu_s"] += _number(rows[-1]["cpu_time"])
        r["wall_s"] += _number(rows[-1]["s"])
    return out


# The exit hook of every Python process of a run (see the module docstring): one JSON line
# per process with its rule (a job script's ``snakemake.rule``) and CPU seconds.
_HOOK = """
import atexit, json, os, resource, sys


def _geardyn_bench_cpu():
    smk = getattr(sys.modules.get("__main__"), "snakemake", None)
    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = me.ru_utime + me.ru_stime
    if smk is not None and hasattr(smk, "rule"):
        rule = smk.rule
        cpu += kids.ru_utime + kids.ru_stime
    else:   # Snakemake itself (its children are the jobs) or another Python process
        name = os.path.basename(sys.argv[0] or "python")
        rule = "snakemake" if name == "snakemake" else f"python {name}"
    with open(os.environ["GEARDYN_BENCH_CPU"], "a") as fh:
        fh.write(json.dumps({"rule": rule, "cpu_s": cpu,
                             "numba": "numba" in sys.modules}) + "\\n")


if os.environ.get("GEARDYN_BENCH_CPU"):
    atexit.register(_geardyn_bench_cpu)
"""


def _env(tree: Path, hook: Path | None = None) -> dict[str, str]:
    path = str(tree / "src") if hook is None else f"{hook}:{tree / 'src'}"
    env = {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}", "PYTHONPATH": path}
    if hook is not None:
        env["GEARDYN_BENCH_CPU"] = str(hook / "cpu.jsonl")
    return env


def _exact(records: Path) -> dict[str, dict]:
    """Per rule: processes, CPU s and the processes that loaded numba (~1 s of start-up
    each), from the exit hook's records."""
    out: dict[str, dict] = {}
    for line in records.read_text().splitlines() if records.is_file() else []:
        r = json.loads(line)
        row = out.setdefault(r["rule"], {"jobs": 0, "cpu_s": 0.0, "numba": 0})
        row["jobs"] += 1
        row["cpu_s"] += r["cpu_s"]
        row["numba"] += int(r.get("numba", False))
    return out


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


def run_study(tree: Path, config: Path, cores: int, targets: list[str],
              seed: Path | None = None, keep: Path | None = None) -> dict:
    run = yaml.safe_load(config.read_text())["run"]
    with tempfile.TemporaryDirectory(prefix="geardyn-study-") as tmp:
        work = Path(tmp)
        for name in ("config", "envs"):
            if (tree / name).exists():
                (work / name).symlink_to(tree / name)
        for name in ("intermediate", "sweeps", "datasets") if seed else ():
            if (seed / name).is_dir():   # copy2: the seed's modification times, no reruns
                shutil.copytree(seed / name, work / "results" / run / name,
                                copy_function=shutil.copy2)
        hook = work / ".bench-hook"
        hook.mkdir()
        (hook / "sitecustomize.py").write_text(_HOOK)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        # the tree's own launcher, as reproduce.sh runs it (its scheduler), if it has one
        launcher = tree / "scripts" / "snakemake.sh"
        command = ["bash", str(launcher)] if launcher.is_file() else [str(BIN / "snakemake")]
        proc = subprocess.run([*command, *targets, "--snakefile",
                               str(tree / "Snakefile"), "--directory", str(work), "--cores",
                               str(cores), "--configfile", str(config), "--quiet", "all",
                               # a seed is older than the tree's scripts: keep it by mtime
                               *(["--rerun-triggers", "mtime"] if seed else [])],
                              env=_env(tree, hook), cwd=work, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode != 0:
            sys.stderr.write(proc.stderr[-4000:])
            raise SystemExit(f"snakemake failed in {tree} (exit {proc.returncode})")
        split = _split(work / "results" / run / "benchmarks")
        exact = _exact(hook / "cpu.jsonl")
        if keep is not None:
            shutil.copytree(work / "results" / run, keep, symlinks=True)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    for rule, row in split.items():
        hooked = exact.pop(rule, {})
        row["exact_cpu_s"] = hooked.get("cpu_s", float("nan"))
        row["numba"] = hooked.get("numba", 0)
    for rule, row in exact.items():   # Snakemake itself, rules without a benchmark file
        split[rule] = {"jobs": row["jobs"], "cpu_s": float("nan"), "numba": row["numba"],
                       "exact_cpu_s": row["cpu_s"], "wall_s": float("nan")}
    measured = sum(r["cpu_s"] for r in split.values() if r["cpu_s"] == r["cpu_s"])
    split["other (CPU minus benchmark files)"] = {
        "jobs": 0, "cpu_s": max(0.0, cpu - measured), "wall_s": float("nan"),
        "exact_cpu_s": float("nan"), "numba": 0}
    hooked = sum(r["exact_cpu_s"] for r in split.values() if r["exact_cpu_s"] == r["exact_cpu_s"])
    split["unhooked (shells, interpreter teardown)"] = {
        "jobs": 0, "cpu_s": float("nan"), "wall_s": float("nan"),
        "exact_cpu_s": cpu - hooked, "numba": 0}
    return {"wall_s": wall, "cpu_s": cpu, "split": split}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--before", type=Path, help="a whole tree of the previous implementation")
    ap.add_argument("--targets", nargs="+", default=["all", "archive"])
    ap.add_argument("--seed", type=Path, help="a finished run directory (results/<run>) whose "
                    "intermediate/, sweeps/ and datasets/ are copied in: only the tail runs")
    ap.add_argument("--keep", type=Path, help="copy each run's results/<run>/ to KEEP/this_tree "
                    "(and KEEP/before), e.g. for scripts/compare_datasets.py")
    args = ap.parse_args()
    if args.keep is not None and args.keep.exists():
        ap.error(f"--keep {args.keep}: exists; give a new directory")
    trees = [("this tree", REPO)] + ([("before", args.before.resolve())] if args.before else [])
    results = {}
    for label, tree in trees:
        config = (tree / args.config).resolve()
        if args.seed is None:   # a seeded run integrates nothing
            _warm(tree, config)
        keep = args.keep / label.replace(" ", "_") if args.keep is not None else None
        results[label] = run_study(tree, config, args.cores, args.targets, args.seed, keep)
    load = os.getloadavg()[0]
    rows = []
    print(f"study {args.config}, targets {' '.join(args.targets)}, --cores {args.cores} "
          f"(load average at the end {load:.1f})")
    for label, r in results.items():
        print(f"\n{label}: wall {r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s")
        print(f"  {'rule':44s} {'jobs':>5s} {'numba':>5s} {'CPU s':>8s} {'bench s':>8s} "
              f"{'wall s':>8s}")
        for rule, s in sorted(r["split"].items(), key=lambda kv: -max(
                (v for v in (kv[1]["exact_cpu_s"], kv[1]["cpu_s"]) if v == v), default=0.0)):
            print(f"  {rule:44s} {s['jobs']:5d} {s['numba']:5d} {s['exact_cpu_s']:8.1f} "
                  f"{s['cpu_s']:8.1f} {s['wall_s']:8.1f}")
            rows.append({"tree": label, "rule": rule, **s})
        rows.append({"tree": label, "rule": "TOTAL", "jobs": sum(
            s["jobs"] for s in r["split"].values()), "cpu_s": r["cpu_s"],
            "exact_cpu_s": r["cpu_s"], "wall_s": r["wall_s"],
            "numba": sum(s["numba"] for s in r["split"].values())})
    append_results("bench_study", rows, [("tree", "tree", "s"), ("rule", "rule", "s"),
                                         ("jobs", "jobs", "d"),
                                         ("numba", "jobs loading numba", "d"),
                                         ("exact_cpu_s", "CPU at exit (s)", ".1f"),
                                         ("cpu_s", "CPU, benchmark file (s)", ".1f"),
                                         ("wall_s", "wall (s)", ".1f")],
                   f"{args.config}, --cores {args.cores}, load {load:.1f}"
                   + (f", seeded from {args.seed}" if args.seed else ""),
                   config=args.config, cores=args.cores, targets=args.targets,
                   load_average=load, seed=str(args.seed) if args.seed else None)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
