"""Shared plumbing of the benchmark scripts: best-of-N timing, appending results and
importing a module of another tree (the ``--before`` comparisons).

Every script prints its own table and appends one JSON object per run to
``results/<name>.json`` (one per line) and a Markdown table to ``results/<name>.md``;
benchmarks/RESULTS.md summarises them.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import platform
import sys
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable, Sequence

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"


def timed(fn: Callable, repeat: int) -> tuple[float, object]:
    """Best wall time of ``repeat`` calls (s) and the last call's result."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def module_of_tree(src: Path, name: str):
    """Module ``geardyn.<name>`` of another tree's sources ``src`` (its ``src/``), imported
    as package ``geardyn_before`` beside this tree's ``geardyn``: its relative imports (e.g.
    the compiled loops a module imports on first use) come from that tree too."""
    pkg = Path(src) / "geardyn"
    if "geardyn_before" not in sys.modules:
        spec = importlib.util.spec_from_file_location(
            "geardyn_before", pkg / "__init__.py", submodule_search_locations=[str(pkg)])
        module = importlib.util.module_from_spec(spec)
        sys.modules["geardyn_before"] = module
        spec.loader.exec_module(module)
    return importlib.import_module(f"geardyn_before.{name}")


def simd_block_ns(block: Callable, y0, tab, h, par, n_transient: int, n_record: int,
                  tangent: bool, lanes: int = 0) -> tuple[float, tuple]:
    """One call of ``block`` (an ``integrate_simd_block``: this tree's, or a ``--before``
    tree's) from states ``y0``, crossing location on, statistics kept: process CPU ns per
    step per trajectory, and its outputs (the final states first)."""
    from geardyn.dynamics.kernel import allocate_outputs

    y = y0.copy()
    out = allocate_outputs(len(y), n_record, h.shape[1], False, tangent, True)
    t0 = time.process_time()
    block(y, tab, h, par, n_transient, n_record, 0, True, 1e5, *out, 0, len(y), lanes)
    steps = (n_transient + n_record) * h.shape[1] * len(y)
    return (time.process_time() - t0) / steps * 1e9, (y, *out)


def best(fn: Callable, repeat: int) -> float:
    """Best wall time of ``repeat`` calls (s)."""
    return timed(fn, repeat)[0]


def append_results(name: str, rows: Sequence[dict], columns: Sequence[tuple[str, str, str]],
                   heading: str, **meta) -> None:
    """Append ``rows`` to results/<name>.json (a JSON line with ``meta``) and a Markdown
    table of ``columns`` = (key, header, format spec) to results/<name>.md."""
    stamp = datetime.now(timezone.utc).isoformat(timespec="seconds")
    record = {"date": stamp, "machine": platform.node(), "python": platform.python_version(),
              **meta, "rows": list(rows)}
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / f"{name}.json", "a", encoding="utf-8") as fh:
        fh.write(json.dumps(record) + "\n")
    with open(RESULTS / f"{name}.md", "a", encoding="utf-8") as fh:
        fh.write(f"\n### {stamp} ({heading})\n\n")
        fh.write("| " + " | ".join(h for _, h, _ in columns) + " |\n")
        fh.write("|" + "---|" * len(columns) + "\n")
        for r in rows:
            fh.write("| " + " | ".join(format(r[k], f) for k, _, f in columns) + " |\n")
