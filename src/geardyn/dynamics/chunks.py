"""The index arithmetic of sweeps: values, chunks and continuation chains.

Plain integers and NumPy, no kernel or dataset: the Snakefile's parse lays out map tiles
with :func:`chunk_range`, and importing :mod:`.sweep` would load numba and xarray.
The decomposition itself is described in :mod:`.sweep`.
"""

from __future__ import annotations

from typing import Mapping, NamedTuple

import numpy as np

DIRECTIONS = ("up", "down")


def sweep_values(sweep: Mapping) -> np.ndarray:
    """The swept values: ``points`` evenly spaced from ``start`` to ``stop`` inclusive."""
    return np.linspace(sweep["start"], sweep["stop"], sweep["points"])


def chunk_range(points: int, chunks: int, chunk: int) -> tuple[int, int]:
    """Index range [i0, i1) owned by ``chunk`` (0-based) of ``chunks`` (sizes differ ≤ 1)."""
    if not 0 <= chunk < chunks:
        raise ValueError(f"chunk {chunk} outside 0..{chunks - 1}")
    edges = np.linspace(0, points, chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1])


def chain_indices(i0: int, i1: int, points: int, direction: str, overlap: int) -> tuple[list, int]:
    """Value indices a chain visits (warm-up first) and how many leading ones are warm-up."""
    if direction == "up":
        start = max(0, i0 - overlap)
        return list(range(start, i1)), i0 - start
    stop = min(points - 1, i1 - 1 + overlap)
    return list(range(stop, i0 - 1, -1)), stop - (i1 - 1)


class ChainPlan(NamedTuple):
    """One continuation chain of a chunk: the walk ``direction``, the value ``indices`` it
    visits in order and how many leading ones are ``warm_up`` (integrated, not kept)."""
    direction: str
    indices: list
    warm_up: int


def chunk_plans(sweep: Mapping, chunk: int, chunks: int | None = None):
    """The continuation chains of one chunk of a sweep.

    Returns ``(i0, i1, directions, plans)``: the owned index range, the directions walked
    and the chains (:class:`ChainPlan`, per direction the ``chains`` sub-ranges of the
    chunk in index order, at most one per owned value; each kept value is owned by exactly
    one chain per direction).  The one definition of a chunk's chains, shared by sweeps
    and by anything that must reproduce a sweep's values to the bit.
    """
    chunks = sweep["chunks"] if chunks is None else chunks
    points = sweep["points"]
    i0, i1 = chunk_range(points, chunks, chunk)
    directions = [d for d in DIRECTIONS if d in sweep["directions"]]
    n_sub = min(int(sweep.get("chains", 1)), i1 - i0)
    subs = [chunk_range(i1 - i0, n_sub, s) for s in range(n_sub)]
    plans = [ChainPlan(d, *chain_indices(i0 + a, i0 + b, points, d, sweep["overlap"]))
             for d in directions for a, b in subs]
    return i0, i1, directions, plans
