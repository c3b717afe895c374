"""The SIMD driver's step, pass by pass: what each pass over a 16-lane group costs, and
whether fused multiply-adds make the RK4 pass faster; with ``--before`` the whole SIMD
kernel against another tree's in the same process.

    .venv/bin/python benchmarks/bench_lane_pass.py [--rounds 40] [--steps 20000]
                                                   [--before OLD_SRC] [--periods 10]
                                                   [--pairs 200]

One 16-lane group of the default model (as bench_dynamics.py: Ω = 2.2 … 2.5, the
states after 50 mesh periods) is stepped through its own phase tables by a loop that runs
the passes of ``simd._integrate_lanes`` (the kernel's own jitted functions) cumulatively:

1. the RK4 pass (``_lanes_rk4``) alone;
2. + the step's node coefficients copied into the work array;
3. + the crossing gate (``_lanes_gate``) and the scan of its flags (no split steps: the
   flagged lanes are only counted);
4. + the accept pass (rows Y ← YN);
5. + the accept pass with the statistics (a recorded period's step);

beside them the tangent RK4 pass (``_lanes_rk4_tangent``) alone, passes 1–4 with the RK4,
gate and accept passes folded into one loop (the same bits), and the RK4 pass with
every multiply-add pair of eq. (37) and of the RK4 stages fused (``llvm.fma``, exactly
rounded on every CPU, so the bits would not depend on the machine; FMA results differ
from the kernel's by rounding).  ns per step per trajectory, best of ``--rounds`` rounds
of ``--steps`` steps, the cases interleaved in every round.

A pass measured alone is not the kernel: a folded pass 20 % faster here was no faster in
the kernel (benchmarks/RESULTS.md).  So ``--before OLD_SRC`` (e.g. ``git archive HEAD |
tar -x -C /tmp/old``, then ``--before /tmp/old/src``, with the change in this tree) times
``kernel.integrate_simd_block`` of OLD_SRC (imported as a second package) and of this
tree on the same tables and states: 64 trajectories in 16 lanes, ``--periods`` mesh
periods (half recorded, statistics kept), crossing location on, plain and with the
tangent, in ``--pairs`` pairs of calls, the order alternating (ABBA).  It prints the best
of each and the median of the paired ratios (this tree / before) with its quartiles, as
this VM's speed drifts by up to 2× between runs, and checks that the two give the same
bits (exit status 1 otherwise).  Appends to results/lane_pass.{json,md}.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numba as nb
import numpy as np
from numba.core import types
from numba.core.extending import intrinsic

from geardyn.config import load_config
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.rhs import (P_2ZETA, P_BPX, P_BPY, P_BSX, P_BSY, P_CPX, P_CPY,
                                  P_CSX, P_CSY, P_FM, P_KPX, P_KPY, P_KSX, P_KSY, P_RP,
                                  P_RS, _rk4, dead_zone)
from geardyn.dynamics.simd import (_N_ROWS, _R_FLAG, _R_H, _R_P, _R_Q, _R_S, _R_Y, _R_YN,
                                   _lanes_accept, _lanes_gate, _lanes_rk4,
                                   _lanes_rk4_tangent, _regionf, _w5, _w10, _wp)
from geardyn.dynamics import kernel
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.outputs import S_F_MAX, S_F_MIN, S_X_MAX, S_X_MIN
from harness import append_results, module_of_tree, simd_block_ns

W = 16
_BENCH = dict(nogil=True, error_model="numpy")   # compiled per run (not cached)


@intrinsic
def _fma(typingctx, a, b, c):
    """a · b + c with one rounding (llvm.fma.f64)."""
    sig = types.float64(types.float64, types.float64, types.float64)
    return sig, lambda context, builder, signature, args: builder.fma(*args)


@nb.njit(inline="always", **_BENCH)
def _deriv_fma(y, k, gam, s, bh, edd, p):
    """:func:`geardyn.dynamics.rhs._deriv` with its multiply-add pairs fused."""
    f = _fma(k, dead_zone(y[0] + y[2] - y[4], bh), p[P_2ZETA] * (y[1] + y[3] - y[5]))
    rf, pf = p[P_RS] * f, p[P_RP] * f
    return (y[1], _fma(-(1.0 + gam), f, p[P_FM] - edd),
            y[3], _fma(-p[P_CSY], y[3], _fma(-p[P_KSY], dead_zone(y[2], p[P_BSY]), -rf)),
            y[5], _fma(-p[P_CPY], y[5], _fma(-p[P_KPY], dead_zone(y[4], p[P_BPY]), pf)),
            y[7], _fma(-p[P_CSX], y[7], _fma(-p[P_KSX], dead_zone(y[6], p[P_BSX]), -rf * s)),
            y[9], _fma(-p[P_CPX], y[9], _fma(-p[P_KPX], dead_zone(y[8], p[P_BPX]), pf * s)))


@nb.njit(inline="always", **_BENCH)
def _axpy_fma(y, c, k):
    return (_fma(c, k[0], y[0]), _fma(c, k[1], y[1]), _fma(c, k[2], y[2]),
            _fma(c, k[3], y[3]), _fma(c, k[4], y[4]), _fma(c, k[5], y[5]),
            _fma(c, k[6], y[6]), _fma(c, k[7], y[7]), _fma(c, k[8], y[8]),
            _fma(c, k[9], y[9]))


@nb.njit(inline="always", **_BENCH)
def _rk4_fma(y, h, q0, qm, q1, p):
    c = 0.5 * h
    k1 = _deriv_fma(y, q0[0], q0[1], q0[2], q0[3], q0[4], p)
    k2 = _deriv_fma(_axpy_fma(y, c, k1), qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k3 = _deriv_fma(_axpy_fma(y, c, k2), qm[0], qm[1], qm[2], qm[3], qm[4], p)
    k4 = _deriv_fma(_axpy_fma(y, h, k3), q1[0], q1[1], q1[2], q1[3], q1[4], p)
    s = (k1[0] + 2.0 * (k2[0] + k3[0]) + k4[0], k1[1] + 2.0 * (k2[1] + k3[1]) + k4[1],
         k1[2] + 2.0 * (k2[2] + k3[2]) + k4[2], k1[3] + 2.0 * (k2[3] + k3[3]) + k4[3],
         k1[4] + 2.0 * (k2[4] + k3[4]) + k4[4], k1[5] + 2.0 * (k2[5] + k3[5]) + k4[5],
         k1[6] + 2.0 * (k2[6] + k3[6]) + k4[6], k1[7] + 2.0 * (k2[7] + k3[7]) + k4[7],
         k1[8] + 2.0 * (k2[8] + k3[8]) + k4[8], k1[9] + 2.0 * (k2[9] + k3[9]) + k4[9])
    return _axpy_fma(y, h / 6.0, s)


@nb.njit(**_BENCH)
def _lanes_rk4_fma(w, W):
    """``simd._lanes_rk4`` with :func:`_rk4_fma`."""
    for l in range(W):
        yn = _rk4_fma(_w10(w, _R_Y, l, W), w[_R_H * W + l], _w5(w, _R_Q, l, W),
                      _w5(w, _R_Q + 5, l, W), _w5(w, _R_Q + 10, l, W), _wp(w, l, W))
        for k in range(10):
            w[(_R_YN + k) * W + l] = yn[k]


@nb.njit(**_BENCH)
def _lanes_rk4_gate_accept(w, W):
    """The RK4, gate and accept passes folded into one (same bits): rows YN = the step,
    a lane's rows Y = YN unless the gate flags it; returns the flagged lanes."""
    flagged = 0
    for l in range(W):
        y, p = _w10(w, _R_Y, l, W), _wp(w, l, W)
        yn = _rk4(y, w[_R_H * W + l], _w5(w, _R_Q, l, W), _w5(w, _R_Q + 5, l, W),
                  _w5(w, _R_Q + 10, l, W), p)
        bh_a, bh_b = w[(_R_Q + 3) * W + l], w[(_R_Q + 13) * W + l]
        c = ((_regionf(y[0] + y[2] - y[4], bh_a) != _regionf(yn[0] + yn[2] - yn[4], bh_b))
             | (_regionf(y[2], p[P_BSY]) != _regionf(yn[2], p[P_BSY]))
             | (_regionf(y[4], p[P_BPY]) != _regionf(yn[4], p[P_BPY]))
             | (_regionf(y[6], p[P_BSX]) != _regionf(yn[6], p[P_BSX]))
             | (_regionf(y[8], p[P_BPX]) != _regionf(yn[8], p[P_BPX])))
        for k in range(10):
            w[(_R_YN + k) * W + l] = yn[k]
            w[(_R_Y + k) * W + l] = y[k] if c else yn[k]
        w[_R_FLAG * W + l] = 1.0 if c else 0.0
        flagged += 1 if c else 0
    return flagged


# the cases: (name, pass), pass 0-4 cumulative as in the module docstring
CASES = (("RK4 pass", 0), ("+ node coefficients copied in", 1),
         ("+ crossing gate and flag scan", 2), ("+ accept (Y <- YN)", 3),
         ("+ accept with statistics (a recorded step)", 4), ("tangent RK4 pass alone", 5),
         ("RK4 pass with FMA alone", 6),
         ("row 4 as one folded pass", 7))


@nb.njit(**_BENCH)
def _steps(w, tabl, n, case):
    """``n`` steps of the passes of ``case``; returns the number of flagged lane-steps."""
    flagged = 0
    for j in range(n):
        i = j % tabl.shape[0]
        if 1 <= case <= 4:
            for r in range(16 * W):
                w[_R_Q * W + r] = tabl[i, r]
        if case == 7:
            for r in range(16 * W):
                w[_R_Q * W + r] = tabl[i, r]
            if _lanes_rk4_gate_accept(w, W) > 0:
                for l in range(W):
                    if w[_R_FLAG * W + l] != 0.0:   # accepted unsplit, as in row 4
                        flagged += 1
                        for k in range(10):
                            w[(_R_Y + k) * W + l] = w[(_R_YN + k) * W + l]
            continue
        if case == 5:
            _lanes_rk4_tangent(w, W)
        elif case == 6:
            _lanes_rk4_fma(w, W)
        else:
            _lanes_rk4(w, W)
        if 2 <= case <= 4:
            _lanes_gate(w, W)
            for l in range(W):
                if w[_R_FLAG * W + l] != 0.0:
                    flagged += 1
        if case >= 3 and case <= 4:
            _lanes_accept(w, case == 4, W)
    return flagged


def group(settle: int = 50, batch: int = W):
    """(models, tab, h, par, states) of ``batch`` trajectories of the default model
    (as ``bench_dynamics``), the states after ``settle`` mesh periods."""
    base = GearModel.from_config(load_config())
    models = [base.with_scalar("omega", om) for om in np.linspace(2.2, 2.5, batch)]
    integ = Integrator({"steps_per_period": 256, "locate_crossings": True,
                        "divergence_bound": 1e5})
    y0 = np.array([m.static_equilibrium() for m in models])
    y = integ.run(models, y0, settle, 1).state
    _, tab, h, par = integ.prepare(models)
    return models, tab, h, par, y


def work_array(settle: int = 50):
    """(w, tabl) of one 16-lane group, laid out as ``_integrate_lanes`` lays them out."""
    _, tab, h, par, y = group(settle)
    n_steps = h.shape[1]
    tabl = np.empty((n_steps, 16 * W))
    w = np.zeros(_N_ROWS * W)
    for l in range(W):
        for node in range(3):
            for q in range(5):
                tabl[:, (node * 5 + q) * W + l] = tab[l, :, node, q]
        tabl[:, 15 * W + l] = h[l]
        w[_R_Y * W + l:(_R_Y + 10) * W:W] = y[l]
        w[(_R_Y + 10) * W + l:(_R_Y + 16) * W:W] = 1.0 / np.sqrt(6.0)
        w[_R_P * W + l:(_R_P + 16) * W:W] = par[l]
        for col, v0 in ((S_X_MIN, np.inf), (S_X_MAX, -np.inf), (S_F_MIN, np.inf),
                        (S_F_MAX, -np.inf)):
            w[(_R_S + col) * W + l] = v0
    w[_R_Q * W:(_R_Q + 16) * W] = tabl[0]
    return w, tabl


def kernel_rows(before: Path, rounds: int, periods: int):
    """Whole-kernel rows: OLD_SRC's ``integrate_simd_block`` against this tree's, in
    ``rounds`` pairs (order alternating, ABBA), so that the machine's drift cancels in the
    paired ratios; best of each side and the median ratio with its quartiles."""
    old = module_of_tree(before, "dynamics.kernel")
    _, tab, h, par, y0 = group(50, 64)
    n_t, n_r = periods // 2, periods - periods // 2
    rows, same = [], True
    for tangent in (False, True):
        def run(k):
            return simd_block_ns(k.integrate_simd_block, y0, tab, h, par, n_t, n_r, tangent)
        run(old), run(kernel)             # compile or load (not timed)
        ns = {"before": [], "this tree": []}
        for r in range(rounds):
            pair = (("before", old), ("this tree", kernel))
            res = {}
            for name, k in (pair if r % 2 == 0 else pair[::-1]):
                dt, res[name] = run(k)
                ns[name].append(dt)
            same &= all(np.array_equal(a, b, equal_nan=True)
                        for a, b in zip(res["before"], res["this tree"]))
        ratio = np.array(ns["this tree"]) / np.array(ns["before"])
        q1, med, q3 = np.percentile(ratio, [25, 50, 75])
        label = f"kernel, 64 in 16 lanes{' + tangent' if tangent else ''}"
        rows.append({"case": f"{label}: before (best)", "ns": min(ns["before"]), "share": 1.0})
        rows.append({"case": f"{label}: this tree (best; ratio: median of pairs)",
                     "ns": min(ns["this tree"]), "share": med, "q1": q1, "q3": q3})
    return same, rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--before", type=Path, help="src/ of the tree to compare the kernel with")
    ap.add_argument("--periods", type=int, default=10, help="mesh periods per kernel call")
    ap.add_argument("--pairs", type=int, default=200, help="before/this-tree kernel pairs")
    args = ap.parse_args()
    if args.rounds < 1 or args.steps < 1 or args.pairs < 1 or args.periods < 2:
        raise SystemExit("bench_lane_pass: --rounds, --steps, --pairs must be >= 1, "
                         "--periods >= 2")
    if args.before is not None and not (args.before / "geardyn" / "dynamics").is_dir():
        raise SystemExit(f"bench_lane_pass: --before {args.before}: no geardyn/dynamics there "
                         "(give the src/ directory of a tree)")

    w, tabl = work_array()
    for _, case in CASES:                 # compile every case (not timed)
        _steps(w.copy(), tabl, 2, case)
    best = {case: np.inf for _, case in CASES}
    flagged = 0
    for _ in range(args.rounds):
        for _, case in CASES:
            ww = w.copy()
            t0 = time.perf_counter()
            f = _steps(ww, tabl, args.steps, case)
            best[case] = min(best[case], (time.perf_counter() - t0) / args.steps / W * 1e9)
            flagged = f if case == 4 else flagged
    states = [w.copy(), w.copy()]         # row 4 and its folded pass: the same states?
    for ww, case in zip(states, (4, 7)):
        _steps(ww, tabl, 4 * tabl.shape[0], case)
    same = bool(np.array_equal(states[0][:10 * W], states[1][:10 * W]))
    full = best[4]
    rows = [{"case": name, "ns": best[case], "share": best[case] / full} for name, case in CASES]
    kernel_same = True
    if args.before is not None:
        kernel_same, more = kernel_rows(args.before, args.pairs, args.periods)
        rows += more
    load = os.getloadavg()[0]
    print(f"16-lane group, {args.steps} steps, best of {args.rounds} rounds (load {load:.1f}); "
          f"{flagged} of {args.steps * W} lane-steps flagged by the gate; the folded pass "
          f"gives row 4's states to the bit: {same}"
          + (f"; the kernel of --before gives the same bits: {kernel_same}"
             if args.before else ""))
    print(f"  {'case':60s} {'ns/step/traj':>12s} {'ratio':>7s}")
    for r in rows:
        spread = f"  (quartiles {r['q1']:.3f}-{r['q3']:.3f})" if "q1" in r else ""
        print(f"  {r['case']:60s} {r['ns']:12.2f} {r['share']:7.3f}{spread}")
    columns = [("case", "case", "s"), ("ns", "ns per step per trajectory", ".2f"),
               ("share", "ratio (pass rows: to a recorded step; kernel rows: to before)",
                ".3f")]
    append_results("lane_pass", rows, columns,
                   f"{args.steps} steps, best of {args.rounds}, load {load:.1f}",
                   steps=args.steps, rounds=args.rounds, flagged=flagged,
                   folded_same_states=same, load_average=load,
                   before=str(args.before) if args.before else None,
                   kernel_same_bits=kernel_same if args.before else None)
    return 0 if same and kernel_same else 1


if __name__ == "__main__":
    raise SystemExit(main())
