"""Benchmarks of the dynamics kernel. Prints a table, appends to
benchmarks/results/dynamics.json. Run: .venv/bin/python benchmarks/bench_dynamics.py [--quick]

Measures, in one run on this machine:
  1. ns per RK4 step per trajectory: scalar (batch of 1) and batched, with the
     trajectory-major scalar kernel and with the SIMD lane blocks (4, 8 or 16
     trajectories in lockstep, RK4 vectorised across them; bit-identical), one thread and
     two, plain and with the tangent (Lyapunov) equations;
  2. scipy solve_ivp (RK45) on the same right-hand side at equal Poincaré accuracy, per
     mesh period, against the kernel;
  3. a 1000-value Ω sweep × (500 transient + 200 recorded) periods × 256 steps on one core
     (16 continuation chains of consecutive sub-ranges with a 10-value warm-up overlap,
     advanced in lockstep), with the SIMD path (the default for batches) and the scalar one;
  4. ``--variants``: the cost of each friction model (docs/model.md) against eq. (37);
  5. ``--alignment``: λ1 with the tangent started 10, 25, 50, 100 periods before the record
     against the whole transient, on fig09b- and fig13b-like sweeps (config/config.yaml),
     and the CPU time of the sweep of item 3 with the tangent over the whole transient and
     over the default alignment;
  6. ``--before SRC [--rounds N]``: the default model's kernel (batch 1 scalar, batch 64
     SIMD on 1 and 2 threads) of another source tree (e.g. the starting commit) and of
     this one, alternating in subprocesses of the same run (alone or after ``--variants``);
  7. ``--crossings``: what dead-zone crossing location costs (64 trajectories in 16 lanes,
     location on and off, plain and with the tangent, three Ω ranges and fig09's whole
     0.5–3.5) and how the split steps split (the scalar split replayed on recorded
     trajectories: how many split steps per period, and how many of them split a second
     time), hence the kernel's ns per split step; and what one split step is made of
     (:func:`split_anatomy`);
  8. ``--statistics``: the record's statistics on and off (off: what the record extension
     runs), 64 trajectories in 16 lanes with the tangent, half the periods recorded, three
     Ω ranges, the two alternating;
  9. ``--widths``: the SIMD kernel at group widths 16, 8 and 4 on the same 64 trajectories
     (fig09b's μ0 = 0.05, settled 100 periods, three Ω ranges, plain and with the tangent),
     the widths alternating in one process, CPU ns per lane-step (median and best of 7);
     the three widths must give the same bits.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import subprocess
from dataclasses import replace

import numba as nb
import numpy as np
from scipy.integrate import solve_ivp

from geardyn.config import load_config
from geardyn.dynamics import crossing as _cr
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.reference import ReferenceSolver
from geardyn.dynamics.rhs import _node, _params, _quad, _rk4
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.sweep import run_chains
from harness import best, simd_block_ns

OUT = Path(__file__).resolve().parent / "results" / "dynamics.json"


def kernel_ns_per_step(model, batch, periods, threads=1, lyapunov=False, simd=False,
                       cpu=False, omegas=(2.2, 2.5), locate=True, settle=0, statistics=True):
    """Best of 3: wall ns (with ``cpu``: process CPU ns, all threads summed) per RK4 step
    per trajectory, Ω spread over ``omegas``, ``locate_crossings`` = ``locate``, from the
    static equilibrium or (``settle`` > 0) from the state after ``settle`` periods."""
    solver = {"steps_per_period": 256, "locate_crossings": locate, "divergence_bound": 1e5,
              "batch_threads": threads}
    integ = Integrator(solver, simd=simd)
    models = [model.with_scalar("omega", w) for w in np.linspace(*omegas, batch)]
    prep = integ.prepare(models)
    y0 = np.array([m.static_equilibrium() for m in models])
    warm = integ.run(models, y0, max(settle, 1), 1, prepared=prep, lyapunov=lyapunov)
    if settle:
        y0 = warm.state
    run = lambda: integ.run(models, y0, periods // 2, periods // 2, prepared=prep,  # noqa: E731
                            lyapunov=lyapunov, statistics=statistics)
    dt = best(run, repeat=3) if not cpu else min(_cpu_seconds(run) for _ in range(3))
    return dt / (periods * 256 * batch) * 1e9


def _recorded(model, omegas, batch, periods):
    """(tab, h, par, trajectory) of ``batch`` trajectories over Ω ∈ ``omegas``, settled
    100 mesh periods, then ``periods`` recorded step by step (the scalar kernel)."""
    integ = Integrator({"steps_per_period": 256, "locate_crossings": True,
                        "divergence_bound": 1e5}, simd=False)
    models = [model.with_scalar("omega", w) for w in np.linspace(*omegas, batch)]
    prep = integ.prepare(models)
    _, tab, h, par = prep
    y0 = np.array([m.static_equilibrium() for m in models])
    state = integ.run(models, y0, 100, 1, prepared=prep).state
    traj = integ.run(models, state, 0, periods, prepared=prep, record_trajectory=True).trajectory
    return tab, h, par, traj


def _flagged_steps(tab, h, par, traj):
    """(trajectory, step, the step's unsplit RK4 result) of every recorded step that the
    kernel's region gate flags."""
    for b in range(traj.shape[0]):
        p = tuple(par[b])
        for s in range(traj.shape[1] - 1):
            i = s % h.shape[1]
            y = tuple(traj[b, s])
            q0, qm, q1 = _node(tab, i, 0, b), _node(tab, i, 1, b), _node(tab, i, 2, b)
            yn = _rk4(y, h[b, i], q0, qm, q1, p)
            if _cr._regions_changed(y, yn, q0[3], q1[3], p):
                yield b, s, yn


def split_statistics(model, omegas, batch=4, periods=10):
    """Split steps per period and trajectory, and the fraction that split more than once:
    the scalar kernel's crossing test and split loop (:mod:`geardyn.dynamics.crossing`)
    replayed step by step on recorded trajectories."""
    tab, h, par, traj = _recorded(model, omegas, batch, periods)
    splits, repeated = 0, 0
    for b, s, yn in _flagged_steps(tab, h, par, traj):
        p, i, y = tuple(par[b]), s % h.shape[1], tuple(traj[b, s])
        q0, q1 = _node(tab, i, 0, b), _node(tab, i, 2, b)
        theta = _cr._first_crossing(y, yn, q0, q1, h[b, i], p)
        if theta <= 0.0:
            continue
        split = _cr._split_step(y, y[:6], False, theta, tab, i, h[b, i], p, b)[0]
        s0, pieces = 0.0, 0
        for _ in range(_cr._MAX_SPLITS):        # as crossing._split_step, counting
            pieces += 1
            s1 = s0 + theta * (1.0 - s0)
            y = _rk4(y, (s1 - s0) * h[b, i], _quad(tab, i, b, s0),
                     _quad(tab, i, b, 0.5 * (s0 + s1)), _quad(tab, i, b, s1), p)
            s0, rem = s1, (1.0 - s1) * h[b, i]
            qa, qe = _quad(tab, i, b, s0), _node(tab, i, 2, b)
            yt = _rk4(y, rem, qa, _quad(tab, i, b, 0.5 * (s0 + 1.0)), qe, p)
            theta = _cr._first_crossing(y, yt, qa, qe, rem, p)
            if theta < 0.0:
                break
        if yt != split:
            raise RuntimeError("the replay no longer follows crossing._split_step")
        splits += 1
        repeated += pieces > 1
    return splits / (batch * periods), repeated / max(splits, 1)


def crossing_costs(model):
    """Item 7: per Ω range, the SIMD kernel with crossing location on and off (64
    trajectories, 1 thread, CPU) and :func:`split_statistics`."""
    out = {}
    for omegas in ((2.2, 2.5), (0.8, 1.0), (1.4, 1.6), (0.5, 3.5)):
        row = {f"{'on' if loc else 'off'}{' + tangent' if tan else ''}":
               kernel_ns_per_step(model, 64, 40, lyapunov=tan, simd=True, cpu=True,
                                  omegas=omegas, locate=loc, settle=50)
               for loc in (True, False) for tan in (False, True)}
        row["split_steps_per_period"], row["split_again"] = split_statistics(model, omegas)
        # what location adds to a step (the gate pass included), per split step
        for tan in ("", " + tangent"):
            row[f"ns per split{tan}"] = ((row[f"on{tan}"] - row[f"off{tan}"]) * 256
                                         / row["split_steps_per_period"])
        out[f"omega {omegas[0]}-{omegas[1]}"] = row
        print(f"Ω {omegas[0]}–{omegas[1]}: " + "  ".join(
            f"{k} {v:.2f}" if k.startswith("split") else f"{k} {v:.0f}" if "per split" in k
            else f"{k} {v:.1f}" for k, v in row.items()), flush=True)
    out["anatomy"] = split_anatomy(model)
    print("one split step, scalar, ns per call (chained): " + ", ".join(
        f"{k} {v:.0f}" for k, v in out["anatomy"].items()), flush=True)
    return out


@nb.njit
def _anatomy_loop(traj, tab, h, par, cases, what, reps):
    """``reps`` passes over the recorded steps ``cases`` (trajectory, step) that cross:
    what = 0 the RK4 step, 1 + the crossing's location, 2 + the split step, 3 one
    coefficient quadratic; each call's input depends on the previous result (latency)."""
    acc = 0.0
    for _ in range(reps):
        for c in range(cases.shape[0]):
            b, s = cases[c, 0], cases[c, 1]
            i = s % h.shape[1]
            p = _params(par, b)
            y = (traj[b, s, 0] + acc * 1e-300, traj[b, s, 1], traj[b, s, 2], traj[b, s, 3],
                 traj[b, s, 4], traj[b, s, 5], traj[b, s, 6], traj[b, s, 7], traj[b, s, 8],
                 traj[b, s, 9])
            q0, qm, q1 = _node(tab, i, 0, b), _node(tab, i, 1, b), _node(tab, i, 2, b)
            if what == 3:
                acc += _quad(tab, i, b, 0.3 + acc * 1e-300)[0]
                continue
            yn = _rk4(y, h[b, i], q0, qm, q1, p)
            if what >= 1:
                theta = _cr._first_crossing(y, yn, q0, q1, h[b, i], p)
                if what == 2 and theta > 0.0:
                    yn = _cr._split_step(y, y[:6], False, theta, tab, i, h[b, i], p, b)[0]
                acc += theta
            acc += yn[0]
    return acc


def split_anatomy(model, omegas=(0.5, 3.5), batch=16, periods=10, reps=50):
    """Scalar ns per call on the steps of recorded fig09-range trajectories that the gate
    flags: the RK4 step alone, with the crossing located (``crossing._first_crossing``),
    with the split step (``crossing._split_step``), and one coefficient quadratic
    (``rhs._quad``); the differences are what the location and the pieces cost."""
    tab, h, par, traj = _recorded(model, omegas, batch, periods)
    cases = np.array([(b, s) for b, s, _ in _flagged_steps(tab, h, par, traj)],
                     dtype=np.int64)
    out = {"flagged steps": float(len(cases))}
    for what, name in enumerate(("RK4 step", "+ location", "+ split step", "quadratic")):
        _anatomy_loop(traj, tab, h, par, cases, what, 1)
        dt = min(_cpu_seconds(lambda: _anatomy_loop(traj, tab, h, par, cases, what, reps))
                 for _ in range(5))
        out[name] = dt / (reps * len(cases)) * 1e9
    return out


def statistics_costs(model, rounds=2):
    """Item 8: CPU ns per step with the record's statistics and without, per Ω range."""
    out = {}
    for omegas in ((2.2, 2.5), (0.8, 1.0), (1.4, 1.6)):
        row = {"on": [], "off": []}
        for r in range(rounds):
            for stats in ((True, False) if r % 2 == 0 else (False, True)):
                row["on" if stats else "off"].append(kernel_ns_per_step(
                    model, 64, 80, lyapunov=True, simd=True, cpu=True, omegas=omegas,
                    settle=50, statistics=stats))
        out[f"omega {omegas[0]}-{omegas[1]}"] = row
        print(f"Ω {omegas[0]}–{omegas[1]}: statistics on " + " / ".join(
            f"{v:.1f}" for v in row["on"]) + "  off " + " / ".join(
            f"{v:.1f}" for v in row["off"]) + " ns per step", flush=True)
    return out


def width_costs(model, rounds=7, batch=64, periods=20):
    """Item 9: CPU ns per lane-step of ``kernel.integrate_simd_block`` at ``lanes`` = 16,
    8, 4 (runtime argument: one specialisation), alternating; raises if the widths'
    states differ (each lane equals the scalar kernel, so they must not)."""
    from geardyn.dynamics import kernel

    model = model.with_scalar("friction_coefficient", 0.05)
    integ = Integrator({"steps_per_period": 256, "locate_crossings": True,
                        "divergence_bound": 1e5}, simd=True)
    out = {}
    for omegas in ((2.2, 2.5), (0.8, 1.0), (0.5, 3.5)):
        models = [model.with_scalar("omega", w) for w in np.linspace(*omegas, batch)]
        prep = integ.prepare(models)
        _, tab, h, par = prep
        y0 = integ.run(models, np.array([m.static_equilibrium() for m in models]), 100, 1,
                       prepared=prep).state
        for tangent in (False, True):
            ns, states = {16: [], 8: [], 4: []}, {}
            for _ in range(rounds):
                for lanes in ns:
                    dt, (states[lanes], *_) = simd_block_ns(
                        kernel.integrate_simd_block, y0, tab, h, par, 0, periods, tangent, lanes)
                    ns[lanes].append(dt)
            if not all(np.array_equal(states[16], states[w]) for w in (8, 4)):
                raise RuntimeError("SIMD group widths gave different states")
            row = {f"W={w}": {"median": float(np.median(v)), "best": min(v)}
                   for w, v in ns.items()}
            key = f"omega {omegas[0]}-{omegas[1]}{' + tangent' if tangent else ''}"
            out[key] = row
            print(f"{key:28s} " + "  ".join(f"{w} {r['median']:5.1f} ({r['best']:5.1f})"
                                            for w, r in row.items()) + "  ns, median (best)",
                  flush=True)
    return out


def _cpu_seconds(fn):
    t = time.process_time()
    fn()
    return time.process_time() - t


def scipy_comparison(model, periods=3):
    """RK45 on the reference right-hand side, tolerance tightened until its Poincaré error
    (against DOP853 rtol 1e-11 with events) matches the kernel's at 256 steps."""
    m = model.with_scalar("omega", 1.8)
    integ = Integrator({"steps_per_period": 256, "locate_crossings": True,
                        "divergence_bound": 1e5})
    y0 = integ.run([m], m.static_equilibrium()[None], 300, 1).state[0]
    ref_solver = ReferenceSolver(m)
    ref = ref_solver.poincare(y0, periods)
    size = np.ptp(integ.run([m], y0[None], 0, 1, record_trajectory=True).trajectory[0][:, 0])
    prep = integ.prepare([m])  # tables: built once per parameter value, reused 700 periods
    t_kernel = best(lambda: integ.run([m], y0[None], 0, periods, prepared=prep), repeat=5) / periods
    err_kernel = np.max(np.abs(integ.run([m], y0[None], 0, periods + 1).poincare[0, 1:] - ref)) / size
    rows = []
    T = ref_solver.period
    for rtol in (1e-6, 1e-8, 1e-9, 1e-10):
        def run():
            y = y0.copy()
            out = []
            for n in range(periods):  # segment-wise so RK45 never steps over a breakpoint
                for seg, (a, b, _) in enumerate(ref_solver.fits):
                    sol = solve_ivp(ref_solver.rhs(seg, n * T), (n * T + a * T, n * T + b * T), y,
                                    method="RK45", rtol=rtol, atol=rtol * 1e-2)
                    y = sol.y[:, -1]
                out.append(y)
            return np.array(out)
        t0 = time.perf_counter()
        res = run()
        t = (time.perf_counter() - t0) / periods
        rows.append((rtol, np.max(np.abs(res - ref)) / size, t))
    return t_kernel, err_kernel, rows


def sweep_benchmark(model, points=1000, chains=16, overlap=10, transient=500, record=200,
                    lyapunov=False, simd=None, alignment=None, parameter="omega",
                    span=(0.5, 3.5), cpu=False):
    """Wall (or with ``cpu`` process CPU) seconds of the sweep and the values integrated;
    ``alignment``: solver.lyapunov_alignment_periods (None: the schema default)."""
    values = np.linspace(*span, points)
    edges = np.linspace(0, points, chains + 1).round().astype(int)
    plans = [list(values[max(0, a - overlap):b]) for a, b in zip(edges[:-1], edges[1:])]
    solver = {"steps_per_period": 256, "locate_crossings": True, "divergence_bound": 1e5,
              "transient_periods": transient, "recorded_periods": record,
              "batch_threads": 1, "lyapunov": lyapunov}
    if alignment is not None:
        solver["lyapunov_alignment_periods"] = alignment
    run_chains(model, parameter, [p[:2] for p in plans], dict(solver, transient_periods=1,
                                                               recorded_periods=1), simd=simd)
    clock = time.process_time if cpu else time.perf_counter
    t = clock()
    out = run_chains(model, parameter, plans, solver, simd=simd)
    dt = clock() - t
    lle = np.concatenate([[v[3] for v in chain[min(overlap, a):]]
                          for chain, a in zip(out, edges[:-1])])
    return dt, sum(len(p) for p in plans), lle


ALIGNMENT_SWEEPS = {  # config/config.yaml: fig09b (Ω, μ0 = 0.05), fig13b (μ0 at Ω = 2.4, ζ = 0.07)
    "fig09b": ("omega", (0.5, 3.5), {"friction_coefficient": 0.05}),
    "fig13b": ("friction_coefficient", (0.0, 1.0), {"omega": 2.4, "mesh_damping_ratio": 0.07}),
}


def alignment_study(model, points, alignments=(10, 25, 50, 100), tol=1e-2, transient=500):
    """max |Δλ1| against the tangent over the whole transient and the values whose regime
    reading |λ1| ≤ ``tol`` (analysis.lle_tol) changes, per sweep and alignment."""
    rows = []
    for name, (param, span, scalars) in ALIGNMENT_SWEEPS.items():
        m = model.with_scalars(scalars)
        _, _, ref = sweep_benchmark(m, points=points, lyapunov=True, alignment=transient,
                                    parameter=param, span=span)
        for a in alignments:
            _, _, lle = sweep_benchmark(m, points=points, lyapunov=True, alignment=a,
                                        parameter=param, span=span)
            d = np.abs(lle - ref)
            rows.append({"sweep": name, "alignment": a, "values": len(ref),
                         "max_abs_dlle": float(np.nanmax(d)),
                         "median_abs_dlle": float(np.nanmedian(d)),
                         "neutral_flips": int(np.sum((np.abs(lle) <= tol) != (np.abs(ref) <= tol))),
                         "sign_flips": int(np.sum((lle > tol) != (ref > tol))),
                         "nan_mismatch": int(np.sum(np.isnan(lle) != np.isnan(ref)))})
            print(rows[-1])
    return rows


FRICTION_MODELS = {
    "eq. (37), rigid friction sign": {},
    "dynamic sliding": {"friction_sliding": "dynamic"},
    "support axes at 20°": {"support_axis_angle": 0.349066},
    "dynamic sliding + support axes": {"friction_sliding": "dynamic",
                                       "support_axis_angle": 0.349066},
}

_TREE_SNIPPET = """
import json, sys
sys.path.insert(0, {bench!r})
from bench_dynamics import kernel_ns_per_step
from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel
m = GearModel.from_config(load_config()).with_scalar("friction_coefficient", 0.05)
print(json.dumps({{"batch 1": kernel_ns_per_step(m, batch=1, periods={periods}, cpu=True),
                  "batch 1 + tangent": kernel_ns_per_step(m, batch=1, periods={periods},
                                                          lyapunov=True, cpu=True),
                  "batch 64": kernel_ns_per_step(m, batch=64, periods={periods}, simd=True,
                                                 cpu=True),
                  "batch 64, 2 threads": kernel_ns_per_step(m, batch=64, periods={periods},
                                                            threads=2, simd=True, cpu=True)}}))
"""


def friction_model_costs(model, periods):
    """ns per RK4 step per trajectory of each friction model (batch 1 and 64, one thread)."""
    out = {}
    for name, changes in FRICTION_MODELS.items():
        m = replace(model.with_scalar("friction_coefficient", 0.05), **changes)
        out[name] = {f"batch {b}{' + tangent' if ly else ''}":
                     kernel_ns_per_step(m, batch=b, periods=periods, simd=b > 1, lyapunov=ly)
                     for b in (1, 64) for ly in (False, True)}
    return out


def before_after(src_before: str, periods: int, rounds: int = 2):
    """The default model's kernel (batch 1 scalar, plain and with the tangent; batch 64
    SIMD on 1 and 2 threads) of ``src_before`` and of this tree, alternating (A B A B) so
    that machine load hits both alike; process CPU ns per step per trajectory (2 threads:
    both threads' CPU summed, so twice the wall time on an idle machine)."""
    here = str(Path(__file__).resolve().parents[1] / "src")
    bench = str(Path(__file__).resolve().parent)
    code = _TREE_SNIPPET.format(bench=bench, periods=periods)
    out = {"before": [], "after": []}
    for _ in range(rounds):
        for key, src in (("before", src_before), ("after", here)):
            # the other tree is read, never written: numba and bytecode caches go to /tmp
            env = {**os.environ, "PYTHONPATH": src, "PYTHONDONTWRITEBYTECODE": "1",
                   "NUMBA_CACHE_DIR": f"/tmp/geardyn_bench_cache_{key}"}
            proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                                  text=True, check=True)
            out[key].append(json.loads(proc.stdout.strip().splitlines()[-1]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer periods (smoke run)")
    ap.add_argument("--variants", action="store_true",
                    help="only the friction models' cost (item 4)")
    ap.add_argument("--before", metavar="SRC",
                    help="the default kernel of the tree SRC (its src/) against this one "
                         "(alone: only that; with --variants: after the friction models)")
    ap.add_argument("--rounds", type=int, default=2, help="A/B rounds of --before")
    ap.add_argument("--alignment", action="store_true",
                    help="only the Lyapunov alignment study and its saving (item 5)")
    ap.add_argument("--points", type=int, default=1000, help="values per sweep of --alignment")
    ap.add_argument("--crossings", action="store_true",
                    help="only the cost of crossing location and the split statistics (item 7)")
    ap.add_argument("--statistics", action="store_true",
                    help="only the cost of the record's statistics (item 8)")
    ap.add_argument("--widths", action="store_true",
                    help="only the SIMD kernel at group widths 16, 8, 4 (item 9)")
    args = ap.parse_args()
    for item, fn in (("crossings", crossing_costs), ("statistics", statistics_costs),
                     ("widths", width_costs)):
        if getattr(args, item):
            res = {"date": time.strftime("%Y-%m-%d %H:%M"), "load_average": os.getloadavg(),
                   item: fn(GearModel.from_config(load_config())),
                   "load_average_end": os.getloadavg()}
            _append(res)
            return
    if args.alignment:
        model = GearModel.from_config(load_config())
        res = {"date": time.strftime("%Y-%m-%d %H:%M"), "load_average": os.getloadavg(),
               "alignment": alignment_study(model, args.points)}
        for label, a in (("whole transient", 500), ("default alignment", None)):
            dt, n, _ = sweep_benchmark(model, lyapunov=True, alignment=a, cpu=True)
            res[f"sweep_cpu_seconds_{label.replace(' ', '_')}"] = dt
            print(f"1000-value Ω sweep + Lyapunov, 16 lanes, one core, tangent over the "
                  f"{label}: {dt:.1f} s CPU ({n} values)")
        res["load_average_end"] = os.getloadavg()
        _append(res)
        return
    if args.before and not args.variants:
        periods = 20 if args.quick else 200
        res = {"date": time.strftime("%Y-%m-%d %H:%M"), "load_average": os.getloadavg(),
               "before_src": args.before,
               "before_after": before_after(args.before, periods, args.rounds),
               "load_average_end": os.getloadavg()}
        _print_before_after(res["before_after"])
        _append(res)
        return
    if args.variants:
        periods = 20 if args.quick else 200
        model = GearModel.from_config(load_config())
        res = {"date": time.strftime("%Y-%m-%d %H:%M"), "load_average": os.getloadavg(),
               "friction_models": friction_model_costs(model, periods)}
        for name, ns in res["friction_models"].items():
            print(f"{name:34s} " + "  ".join(f"{k} {v:6.1f}" for k, v in ns.items()))
        if args.before:
            res["before_src"] = args.before
            res["before_after"] = before_after(args.before, periods, args.rounds)
            _print_before_after(res["before_after"])
        res["load_average_end"] = os.getloadavg()
        _append(res)
        return
    cfg = load_config()
    model = GearModel.from_config(cfg)
    periods = 20 if args.quick else 200
    res = {"machine": {"cpu": platform.processor() or platform.machine(),
                       "cores": os.cpu_count(), "python": sys.version.split()[0],
                       "load_average": os.getloadavg()},
           "date": time.strftime("%Y-%m-%d %H:%M")}
    print(f"{'case':44s} {'scalar kernel':>14s} {'SIMD lanes':>11s}   ns/step/traj")
    for label, kw in [("batch 1", dict(batch=1)),
                      ("batch 1 + tangent (Lyapunov)", dict(batch=1, lyapunov=True)),
                      ("batch 4, 1 thread", dict(batch=4)),
                      ("batch 16, 1 thread", dict(batch=16)),
                      ("batch 64, 1 thread", dict(batch=64)),
                      ("batch 64, 1 thread + tangent", dict(batch=64, lyapunov=True)),
                      ("batch 64, 2 threads", dict(batch=64, threads=2)),
                      ("batch 64, 2 threads + tangent", dict(batch=64, threads=2, lyapunov=True))]:
        ns = {path: kernel_ns_per_step(model, periods=periods, simd=path == "simd", **kw)
              for path in ("scalar", "simd")}
        res[label] = ns
        print(f"{label:44s} {ns['scalar']:14.1f} {ns['simd']:11.1f}")
    t_k, e_k, rows = scipy_comparison(model)
    res["kernel_s_per_period"] = t_k
    res["kernel_poincare_rel_error"] = e_k
    print(f"\nkernel: {t_k * 1e6:.1f} µs per mesh period, Poincaré error {e_k:.1e} of attractor size")
    print(f"{'solve_ivp RK45 rtol':>20s} {'rel. error':>11s} {'s/period':>10s} {'kernel faster':>14s}")
    res["solve_ivp"] = []
    for rtol, err, t in rows:
        print(f"{rtol:20.0e} {err:11.1e} {t:10.4f} {t / t_k:13.0f}x")
        res["solve_ivp"].append({"rtol": rtol, "rel_error": err, "s_per_period": t,
                                 "speedup": t / t_k})
    if not args.quick:
        for simd in (True, False):
            for lyap in (False, True):
                dt, n, _ = sweep_benchmark(model, lyapunov=lyap, simd=simd)
                key = ("sweep_1000x700x256_one_core" + ("_with_lyapunov" if lyap else "")
                       + ("" if simd else "_scalar_kernel"))
                res[key] = {"seconds": dt, "integrated_values": n}
                print(f"\n1000-value Ω sweep, 700 periods x 256 steps, one core"
                      f"{' + Lyapunov' if lyap else ''}, {'SIMD' if simd else 'scalar'} kernel: "
                      f"{dt:.1f} s ({n} values incl. warm-up overlap)")
    _append(res)


def _print_before_after(runs_by_tree):
    for key, runs in runs_by_tree.items():
        print(f"default model, {key:6s}: " + "; ".join(
            ", ".join(f"{k} {v:.1f}" for k, v in r.items()) for r in runs) + "  ns/step/traj")


def _append(res):
    """Append one result record to benchmarks/results/dynamics.json."""
    OUT.parent.mkdir(exist_ok=True)
    history = json.loads(OUT.read_text()) if OUT.exists() else []
    history.append(res)
    OUT.write_text(json.dumps(history, indent=1))


if __name__ == "__main__":
    main()
