"""Print the validation numbers of the analysis tools (the same checks as
tests/analysis, with their reference values) and the cost of tangent propagation:

    geardyn validation

Timings are wall-clock, best of 3, on whatever machine runs it (upper bounds on a
shared machine).
"""

from __future__ import annotations

import time

import numpy as np

from .lyapunov import largest_lyapunov, lyapunov_spectrum
from .periodicity import band_period
from .reference_systems import (LORENZ_SPECTRUM, LORENZ_SUM, DeadZoneOscillator,
                                dead_zone_oscillator_rk4, logistic_orbit, logistic_step,
                                lorenz_rk4, lorenz_step, standard_map_orbit)
from .zero_one import band_zero_one_test, zero_one_test


def _best(f, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def print_validation() -> int:
    """Print the validation table of the indicators (``geardyn validation``)."""
    x0 = np.array([1.0, 1.0, 20.0])
    lor = largest_lyapunov(lorenz_step(), x0, interval=1.0, n_intervals=20000, n_transient=50)
    spec = lyapunov_spectrum(lorenz_step(), x0, interval=1.0, n_intervals=4000, n_transient=50)
    log = largest_lyapunov(logistic_step(4.0), np.array([0.3]), interval=1.0,
                           n_intervals=50000, n_transient=100)
    print("| check | ours | reference |")
    print("|---|---|---|")
    print(f"| Lorenz λ1 (T = 20000) | {lor.largest:.4f} ± {lor.stderr[0]:.4f} | "
          f"{LORENZ_SPECTRUM[0]} (Sprott 2003) |")
    print(f"| Lorenz spectrum (T = 4000) | {', '.join(f'{v:.4f}' for v in spec.exponents)} | "
          f"{', '.join(str(v) for v in LORENZ_SPECTRUM)} |")
    print(f"| Lorenz sum | {spec.exponents.sum():.6f} | {LORENZ_SUM:.6f} (−(σ+1+β)) |")
    print(f"| logistic r = 4 λ | {log.largest:.5f} | {np.log(2):.5f} (ln 2) |")
    for k, (t0, p0) in ((0.5, (0.5, 0.3)), (6.0, (0.5, 0.3))):
        for n in (200, 2000):
            kk = zero_one_test(np.cos(standard_map_orbit(k, t0, p0, n)[:, 0]))
            print(f"| 0–1 K, standard map K = {k}, N = {n} | {kk:.3f} | "
                  f"{'≈ 0 (regular)' if k < 1 else '≈ 1 (chaotic)'} |")
    for r in (3.5, 4.0):
        kk = zero_one_test(logistic_orbit(r, 0.3, 200))
        print(f"| 0–1 K, logistic r = {r}, N = 200 | {kk:.3f} | {'0' if r < 3.57 else '1'} |")
    for r in (3.59, 3.6):     # two-band chaos (bands merge at r = 3.67857, Ott 2002 §2.2)
        x = logistic_orbit(r, 0.3, 200)
        p = band_period(x)
        print(f"| 0–1 K, logistic r = {r} (2 bands), N = 200, plain / band-aware | "
              f"{zero_one_test(x):.3f} / {band_zero_one_test(x, p):.3f} (bands = {p}) | 1 |")
    for om in (2.0, 1.5):
        osc = DeadZoneOscillator(om)
        res = largest_lyapunov(osc.step, np.array([0.5, 0.0]), interval=osc.period,
                               n_intervals=1000, n_transient=300)
        ref = f"{-0.05 * osc.period:.4f} (−ζT)" if om == 2.0 else "> 0 (chaotic)"
        print(f"| backlash oscillator Ω = {om}: λ1 per period | "
              f"{res.largest * osc.period:+.4f} | {ref} |")

    print("\n| cost: plain vs with tangent vectors (numba RK4) | time | ratio |")
    print("|---|---|---|")
    n = 1_000_000
    for m in (0, 1, 3):
        v = np.eye(3)[:, :m].copy()
        lorenz_rk4(x0, v, 0.01, 10, 10.0, 28.0, 8.0 / 3.0)
        t = _best(lambda: lorenz_rk4(x0, v, 0.01, n, 10.0, 28.0, 8.0 / 3.0))
        if m == 0:
            t0 = t
        print(f"| Lorenz, 1e6 steps, {m} tangent vectors | {t:.3f} s | {t / t0:.2f} |")
    osc = DeadZoneOscillator(1.5)
    for m in (0, 1):
        v = np.eye(2)[:, :m].copy()
        dead_zone_oscillator_rk4(0.0, np.array([0.5, 0.0]), v, 1, 256, osc.params)
        t = _best(lambda: dead_zone_oscillator_rk4(0.0, np.array([0.5, 0.0]), v, 4000, 256,
                                                   osc.params))
        if m == 0:
            t0 = t
        print(f"| backlash oscillator, 4000 periods × 256 steps, {m} tangent | {t:.3f} s | "
              f"{t / t0:.2f} |")
    return 0

