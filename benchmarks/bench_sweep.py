"""A 1000-value Ω sweep through the job path: ``geardyn sweep`` in a fresh process.

    python benchmarks/bench_sweep.py [--before OLD_SRC] [--repeat 2] [--points 1000]
                                     [--floor] [--phases]

Sweep fig09b of config/config.yaml (Ω = 0.5 … 3.5, μ0 = 0.05), both directions, 500
transient + 200 recorded mesh periods, 256 steps, λ1 on, record extension off
(``analysis.extend_record=[]``), one thread, from process start to the written dataset
(imports, numba cache load, tables, integration, indicators, assembly, NetCDF).  Wall
and CPU (user + sys of the child) per run; the best of ``--repeat``.

Rows: this tree with one chunk of ``chains`` = 8 sub-chains per direction (16 lanes);
with ``--before``, the tree at OLD_SRC (e.g. ``git archive 5982f0b src | tar -x -C
/tmp/prev``, then ``--before /tmp/prev/src``) with one chunk (2 chains: the two
directions) and with 8 chunks of one chain (the same chains as this tree's run: the data
must agree to the bit but for the 0-1 test's K, whose FFT length changed: the script
checks and prints the largest |ΔK|).  The runs alternate (A B C A B C) so
load changes on a shared machine hit them alike.  A first untimed run per tree warms
its numba cache.

``--floor`` adds this tree with ``solver.locate_crossings=false``: no split steps at
dead-zone crossings (nor their gate), the least any change of the crossing location
could cost (its results are less accurate: docs/dynamics.md, "Accuracy").  ``--phases``
adds one more run of this tree through a wrapper that times, inside the job, the phase
tables, the kernel calls (the first one includes the numba cache load), the indicators,
the NetCDF write and the rest of the CLI's ``main`` (config, assembly, Python around the
kernel); the process's wall time outside ``main`` is start-up and exit (interpreter,
imports, teardown).
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from harness import append_results  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SWEEP = "fig09b"
MODEL_SECTIONS = ("run", "gear", "material", "operating", "stiffness", "lubricant", "friction",
                  "backlash", "dynamics", "solver", "analysis", "sweeps")


def _mesh_stiffness(path: Path) -> None:
    """The mesh stiffness dataset of the paper config (what the sweep job reads)."""
    from geardyn.config import load_config
    from geardyn.stiffness.stage import STAGE as MESH_STIFFNESS

    config = load_config(REPO / "config" / "config.yaml")
    MESH_STIFFNESS.run(MESH_STIFFNESS.config(config), {}, {"mesh_stiffness": str(path)})


def _config(path: Path) -> None:
    """config/config.yaml with sweep fig09b alone and the model sections, without keys the
    previous tree lacks (``chains``: each run sets its own decomposition; later studies)."""
    import yaml

    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config = {k: v for k, v in config.items() if k in MODEL_SECTIONS}
    config["sweeps"] = {SWEEP: {k: v for k, v in config["sweeps"][SWEEP].items()
                                if k != "chains"}}
    path.write_text(yaml.safe_dump(config))


# (phase, module, function) timed by --phases; the Integrator looks the kernel functions
# up on the kernel module at every call, so wrapping them there catches every call
PHASES = (("tables", "geardyn.dynamics.simulate", "Integrator.prepare"),
          ("kernel", "geardyn.dynamics.kernel", "integrate_simd_block"),
          ("kernel", "geardyn.dynamics.kernel", "integrate_block"),
          ("indicators", "geardyn.analysis.record_extension", "analyse_chunk"),
          ("NetCDF write", "geardyn.io", "write_dataset"))


def _phases_child(argv: list[str]) -> int:
    """Run ``geardyn <argv>`` in this process with the functions of PHASES timed; print
    the seconds per phase and in ``main`` as one JSON line on stderr (the parent counts
    the rest of its wall time as start-up and exit)."""
    import functools
    import importlib
    import json

    from geardyn import cli

    spent: dict[str, float] = {}
    for phase, module, name in PHASES:
        owner = importlib.import_module(module)
        *path, attr = name.split(".")
        for part in path:
            owner = getattr(owner, part)
        fn = getattr(owner, attr)

        @functools.wraps(fn)
        def timed(*a, _fn=fn, _phase=phase, **k):
            t = time.perf_counter()
            try:
                return _fn(*a, **k)
            finally:
                spent[_phase] = spent.get(_phase, 0.0) + time.perf_counter() - t
        setattr(owner, attr, timed)
    t = time.perf_counter()
    sys.argv = ["geardyn", *argv]
    try:
        code = cli.run()   # as the job: main, then the end without shutdown collections
    except SystemExit as exc:
        code = exc.code
    main = time.perf_counter() - t
    print(json.dumps({**spent, "rest": main - sum(spent.values()), "main": main}),
          file=sys.stderr)
    return int(code or 0)


def _run(src: Path, out: Path, stiffness: Path, points: int, sets: list[str],
         phases: bool = False) -> tuple:
    """(wall, CPU) seconds of one ``geardyn sweep`` process (with ``phases``: also the
    phase split of :func:`_phases_child`)."""
    env = {**os.environ, "PYTHONPATH": str(src), "NUMBA_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
    entry = [str(Path(__file__).resolve()), "--phases-child"] if phases else ["-m", "geardyn.cli"]
    args = [sys.executable, *entry, "sweep", "--config",
            str(out.parent / "config.yaml"), "--sweep", SWEEP,
            "--set", f"sweeps.{SWEEP}.points={points}", "--set", "analysis.extend_record=[]",
            "--mesh-stiffness", str(stiffness), "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(args, env=env, check=True, stdout=subprocess.DEVNULL, cwd=REPO,
                          stderr=subprocess.PIPE if phases else None, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if not phases:
        return wall, cpu
    import json

    split = json.loads(done.stderr.strip().splitlines()[-1])
    return wall, cpu, {"start-up and exit": wall - split.pop("main"), **split}


ROUND_OFF = ("k01", "k01_plain")
"""Variables that the 0-1 test's new FFT length moves by round-off: |ΔK| ≤ 1e-13 on
non-periodic values, up to a few 1e-6 on periodic ones, whose near-constant D_c(n) makes
K_c a ratio of round-off (measured; the period test labels those)."""


def _compare(a: Path, b: Path) -> tuple[bool, float]:
    """(every variable but K equal to the bit, largest |ΔK|)."""
    import xarray as xr

    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        if set(x.data_vars) != set(y.data_vars):
            return False, float("nan")
        same = all(np.array_equal(x[v].values, y[v].values, equal_nan=True)
                   for v in x.data_vars if v not in ROUND_OFF)
        dk = max(float(np.nanmax(np.abs(x[v].values - y[v].values))) for v in ROUND_OFF)
        return same, dk


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "--phases-child":   # the job of --phases
        return _phases_child(sys.argv[2:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, help="src/ of the previous implementation")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--floor", action="store_true",
                    help="also this tree with crossing location off (no split steps)")
    ap.add_argument("--phases", action="store_true",
                    help="also one run of this tree split by phase inside the job")
    args = ap.parse_args()
    here = REPO / "src"
    this = [f"sweeps.{SWEEP}.chunks=1", f"sweeps.{SWEEP}.chains=8"]
    cases = [("this tree: 1 chunk x 8 chains (16 lanes)", here, this)]
    if args.floor:
        cases.append(("this tree, crossing location off (floor of the split steps)", here,
                      [*this, "solver.locate_crossings=false"]))
    if args.before:
        cases += [("before: 1 chunk (2 chains)", args.before, [f"sweeps.{SWEEP}.chunks=1"]),
                  ("before: 8 chunks of 1 chain (same chains as this tree)", args.before,
                   [f"sweeps.{SWEEP}.chunks=8"])]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        stiffness = tmp / "mesh_stiffness.nc"
        _mesh_stiffness(stiffness)
        _config(tmp / "config.yaml")
        for src in {c[1] for c in cases}:   # warm each tree's numba cache (not timed)
            _run(src, tmp / "warm.nc", stiffness, 20, [f"sweeps.{SWEEP}.chunks=1"])
        times = {name: [] for name, _, _ in cases}
        for _ in range(args.repeat):
            for k, (name, src, sets) in enumerate(cases):
                times[name].append(_run(src, tmp / f"out{k}.nc", stiffness, args.points, sets))
        same, dk = (_compare(tmp / "out0.nc", tmp / f"out{len(cases) - 1}.nc") if args.before
                    else (None, float("nan")))
        split = (_run(here, tmp / "phases.nc", stiffness, args.points, this, phases=True)
                 if args.phases else None)
    load = os.getloadavg()[0]
    rows = []
    print(f"{args.points}-value sweep {SWEEP}, 2 directions, 700 periods x 256 steps, λ1 on, "
          f"no record extension, one thread; best of {args.repeat} (load {load:.1f})")
    for name, _, _ in cases:
        wall = min(t[0] for t in times[name])
        cpu = min(t[1] for t in times[name])
        rows.append({"case": name, "wall_s": wall, "cpu_s": cpu,
                     "all_wall_s": [round(t[0], 2) for t in times[name]]})
        print(f"  {name:55s} wall {wall:6.1f} s  CPU {cpu:6.1f} s  (runs: "
              f"{', '.join(f'{t[0]:.1f}' for t in times[name])})")
    if same is not None:
        print(f"  this tree's run and the 8-chunk previous run: every variable but K "
              f"identical: {same}; largest |ΔK| {dk:.1e}")
    if split is not None:
        wall, cpu, phases = split
        print(f"  this tree, one run split by phase (wall {wall:.1f} s, CPU {cpu:.1f} s): "
              + ", ".join(f"{k} {v:.2f} s" for k, v in phases.items()))
        rows += [{"case": f"phase: {k}", "wall_s": v, "cpu_s": float("nan"),
                  "all_wall_s": []} for k, v in phases.items()]
    append_results("bench_sweep", rows, [("case", "case", "s"), ("wall_s", "wall (s)", ".1f"),
                                         ("cpu_s", "CPU (s)", ".1f")],
                   f"{args.points} values, load {load:.1f}", points=args.points,
                   load_average=load, identical_to_before=same, max_k01_change=dk,
                   phases=split[2] if split else None)
    return 0 if same in (None, True) else 1


if __name__ == "__main__":
    raise SystemExit(main())
