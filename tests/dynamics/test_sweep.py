"""Sweeps: chunk tiling, warm-up continuation across chunks, the Ω-sweep shape."""
import numpy as np
import pytest

from geardyn.analysis.periodicity import count_distinct
from geardyn.config import load_config
from geardyn.dynamics.sweep import assemble, chain_indices, chunk_range, sweep_chunk


def test_chunks_tile_the_index_range():
    ranges = [chunk_range(1000, 7, k) for k in range(7)]
    assert ranges[0][0] == 0 and ranges[-1][1] == 1000
    assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:]))
    assert max(r[1] - r[0] for r in ranges) - min(r[1] - r[0] for r in ranges) <= 1


def test_chain_warm_up_indices():
    assert chain_indices(10, 20, 40, "up", 3) == (list(range(7, 20)), 3)
    assert chain_indices(10, 20, 40, "down", 3) == (list(range(22, 9, -1)), 3)
    assert chain_indices(0, 5, 40, "up", 3) == (list(range(0, 5)), 0)


def _cfg(chunks, overlap):
    return load_config(overrides=[
        "sweeps.s.parameter=omega", "sweeps.s.start=0.7", "sweeps.s.stop=1.1",
        "sweeps.s.points=9", f"sweeps.s.chunks={chunks}", f"sweeps.s.overlap={overlap}",
        "solver.transient_periods=400", "solver.recorded_periods=4"])


def test_chunked_sweep_matches_unchunked_on_periodic_branch():
    one = sweep_chunk(_cfg(1, 0), "s", 0)
    parts = assemble([sweep_chunk(_cfg(3, 3), "s", k) for k in range(3)])
    assert parts.sizes["value"] == 9
    np.testing.assert_allclose(parts.parameter_value, one.parameter_value)
    # 1P branch everywhere here: continuation history is forgotten after the transient in
    # the mesh and line-of-action states.  X_s, X_p (states 6-9) sit inside their support
    # clearance with damping but no stiffness: neutrally stable, their offset keeps the
    # history, so they are not compared (docs/dynamics.md).
    np.testing.assert_allclose(parts.poincare.values[..., :6], one.poincare.values[..., :6],
                               rtol=0, atol=1e-4)  # residual transient ~1e-5


def test_speed_sweep_shape():
    """docs/model.md#dynamics: with ē_1 = 5 µm the speed sweep goes 1P → ... → chaos → ... → 1P."""
    cfg = load_config(overrides=[
        "sweeps.s.parameter=omega", "sweeps.s.start=1.0", "sweeps.s.stop=3.2",
        "sweeps.s.points=12", "sweeps.s.directions=[up]", "solver.transient_periods=300",
        "solver.recorded_periods=60", "sweeps.s.set={friction_coefficient: 0.0}"])
    ds = sweep_chunk(cfg, "s", 0)
    n = [count_distinct(ds.poincare.isel(direction=0, value=i).values)
         for i in range(ds.sizes["value"])]
    assert n[0] == 1 and n[-1] == 1          # period-1 at both ends
    assert max(n) >= 30                      # a chaotic (or long-period) window between
