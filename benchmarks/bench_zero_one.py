"""Benchmark of the 0–1 test (geardyn.analysis.zero_one, docs/analysis.md, "The 0–1 test"):
CPU time per call of ``k_statistics`` (100 c) and ``zero_one_test`` (full, and with the
early exit on K < 0.5 or K > 0.8) on 200-, 2000- and 10 000-point series, and with
``--before SRC`` the same calls of another tree's ``zero_one.py`` with the largest |ΔK_c|.

    .venv/bin/python benchmarks/bench_zero_one.py [--before /path/to/old/src] [--rounds 5]

Series: the logistic map at r = 3.7 (chaos, K ≈ 1) and two incommensurate sines
(quasi-periodic, K ≈ 0).  CPU is ``time.process_time`` per call, best of ``--rounds``
rounds (the test caches K_c per series, so each call gets a fresh series).
Prints a table and appends it to benchmarks/results/zero_one.{json,md}.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from geardyn.analysis import zero_one
from geardyn.analysis.reference_systems import logistic_orbit

from harness import append_results, module_of_tree  # noqa: E402

COLUMNS = [("series", "series", "s"), ("n", "N", "d"), ("tree", "tree", "s"),
           ("k_statistics_ms", "k_statistics ms", ".2f"), ("test_ms", "zero_one_test ms", ".2f"),
           ("early_ms", "early exit ms", ".2f"), ("dk", "max abs ΔK_c vs before", ".1e")]


def series(name: str, n: int, shift: int) -> np.ndarray:
    """A fresh series (``shift`` varies the start, so no call hits the K_c cache)."""
    if name == "chaos":
        return logistic_orbit(3.7, 0.3 + 1e-3 * shift, n)
    j = np.arange(shift, shift + n)
    return np.cos(j * np.sqrt(2.0)) + 0.5 * np.sin(j * (np.sqrt(5.0) - 1.0))


def cpu_ms(fn, name, n, rounds) -> float:
    """Best CPU ms per call over ``rounds`` rounds of a few calls each."""
    calls = max(2, 4000 // n)
    fn(series(name, n, 0))                       # compile / warm up
    out = []
    for r in range(rounds):
        xs = [series(name, n, 1 + r * calls + i) for i in range(calls)]
        t0 = time.process_time()
        for x in xs:
            fn(x)
        out.append(1e3 * (time.process_time() - t0) / calls)
    return min(out)


def measure(module, tree: str, rounds: int, reference=None) -> list[dict]:
    c = zero_one.frequencies(100, 0)
    early = "below" in module.zero_one_test.__code__.co_varnames
    rows = []
    for name in ("chaos", "quasi-periodic"):
        for n in (200, 2000, 10000):
            kc = module.k_statistics(series(name, n, 0), c)
            rows.append({
                "series": name, "n": n, "tree": tree,
                "k_statistics_ms": cpu_ms(lambda x: module.k_statistics(x, c), name, n, rounds),
                "test_ms": cpu_ms(module.zero_one_test, name, n, rounds),
                "early_ms": (cpu_ms(lambda x: module.zero_one_test(x, below=0.5, above=0.8),
                                    name, n, rounds) if early else float("nan")),
                "dk": (float(np.abs(kc - reference.k_statistics(series(name, n, 0), c)).max())
                       if reference is not None else float("nan"))})
            print(" | ".join(format(rows[-1][k], f) for k, _, f in COLUMNS), flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", help="src directory of another tree (its zero_one.py)")
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    rows = []
    old = None
    if args.before:
        old = module_of_tree(Path(args.before), "analysis.zero_one")
        rows += measure(old, "before", args.rounds)
    rows += measure(zero_one, "this", args.rounds, reference=old)
    append_results("zero_one", rows, COLUMNS, "0-1 test per call, CPU",
                   before=args.before or "")


if __name__ == "__main__":
    main()
