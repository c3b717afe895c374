"""The grid of a map and its decomposition into jobs (docs/maps.md, "Grid and jobs").

A map row at outer value o is the one-parameter sweep :func:`row_sweep` (the map's
``inner`` sweep with ``set: {outer: o, ...}``); its chains are the sweep's
(:func:`geardyn.dynamics.chunks.chunk_plans`), so a row equals that sweep to the bit.  Jobs
own (outer block, inner chunk) tiles: a block's rows are integrated in one batch.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from ..dynamics.chunks import chunk_range


def outer_values(spec: Mapping) -> np.ndarray:
    """The rows' outer values (SI): ``points`` evenly spaced from ``start`` to ``stop``."""
    outer = spec["outer"]
    return np.linspace(outer["start"], outer["stop"], outer["points"])


def row_sweep(spec: Mapping, outer_value: float) -> dict:
    """The one-parameter sweep that is the map's row at ``outer_value``."""
    return {**spec["inner"],
            "set": {**spec.get("set", {}), spec["outer"]["parameter"]: float(outer_value)}}


def block_range(spec: Mapping, block: int) -> tuple[int, int]:
    """Outer index range [j0, j1) of ``block`` (sizes differ by at most 1)."""
    return chunk_range(spec["outer"]["points"], spec["outer"]["blocks"], block)


def tiles(spec: Mapping) -> list[tuple[int, int]]:
    """Every (block, chunk) job of a map."""
    return [(b, k) for b in range(spec["outer"]["blocks"]) for k in range(spec["inner"]["chunks"])]


def scalar_value(config: Mapping, name: str, fixed: Mapping) -> float:
    """Value of sweepable scalar ``name`` in a sweep or map: ``fixed[name]`` (its ``set``)
    or the config's own value (``PARAMETERS[name].config_key``)."""
    import re

    from ..sweepable import PARAMETERS

    if name in fixed:
        return float(fixed[name])
    node = config
    for part in PARAMETERS[name].config_key.split("."):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        node = node[m.group(1)][int(m.group(2))] if m else node[part]
    return float(node)


def sweeps_in_plane(config: Mapping, name: str) -> list[dict]:
    """The config's sweeps that lie in the plane of map ``name``: they sweep one of its two
    parameters and every other scalar has the map's value.  Each as {sweep, parameter,
    start, stop, at} (``at``: the sweep's value of the map's other parameter)."""
    from ..sweepable import PARAMETERS

    spec = config["maps"][name]
    axes = (spec["inner"]["parameter"], spec["outer"]["parameter"])
    fixed = spec.get("set", {})
    out = []
    for sname, sweep in config.get("sweeps", {}).items():
        if sweep["parameter"] not in axes:
            continue
        other = axes[1] if sweep["parameter"] == axes[0] else axes[0]
        if all(scalar_value(config, p, sweep.get("set", {})) == scalar_value(config, p, fixed)
               for p in PARAMETERS if p not in axes):
            out.append({"sweep": sname, "parameter": sweep["parameter"],
                        "start": float(sweep["start"]), "stop": float(sweep["stop"]),
                        "at": scalar_value(config, other, sweep.get("set", {}))})
    return out
