"""Sweeps: chunk tiling, warm-up continuation across chunks, the Ω-sweep shape."""
import numpy as np
import pytest

from geardyn.analysis.periodicity import count_distinct
from geardyn.config import load_config
from geardyn.dynamics.chunks import chain_indices, chunk_plans, chunk_range
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.sweep import assemble, run_chains, sweep_chunk


def test_chunks_tile_the_index_range():
    ranges = [chunk_range(1000, 7, k) for k in range(7)]
    assert ranges[0][0] == 0 and ranges[-1][1] == 1000
    assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:]))
    assert max(r[1] - r[0] for r in ranges) - min(r[1] - r[0] for r in ranges) <= 1


def test_chain_warm_up_indices():
    assert chain_indices(10, 20, 40, "up", 3) == (list(range(7, 20)), 3)
    assert chain_indices(10, 20, 40, "down", 3) == (list(range(22, 9, -1)), 3)
    assert chain_indices(0, 5, 40, "up", 3) == (list(range(0, 5)), 0)


def test_chunk_plans_are_the_chain_indices_of_the_chunk():
    sweep = {"points": 40, "chunks": 4, "overlap": 3, "directions": ["down", "up"]}
    i0, i1, directions, plans = chunk_plans(sweep, 1)
    assert (i0, i1, directions) == (10, 20, ["up", "down"])  # DIRECTIONS order, not config's
    assert [(p.direction, p.indices, p.warm_up) for p in plans] == [
        (d, *chain_indices(10, 20, 40, d, 3)) for d in ("up", "down")]


def test_sub_chains_tile_the_chunk_each_with_its_warm_up():
    sweep = {"points": 40, "chunks": 2, "chains": 3, "overlap": 2, "directions": ["up", "down"]}
    i0, i1, directions, plans = chunk_plans(sweep, 1)
    assert (i0, i1) == (20, 40) and len(plans) == 6
    for d in directions:
        mine = [p for p in plans if p.direction == d]
        kept = sorted(i for p in mine for i in p.indices[p.warm_up:])
        assert kept == list(range(20, 40))            # each value owned once per direction
        assert [p.warm_up for p in mine] == ([2, 2, 2] if d == "up" else [2, 2, 0])
    # only chunks x chains matters when it divides the points: the same chains
    one = chunk_plans({**sweep, "chunks": 1, "chains": 4}, 0)[3]
    four = [p for k in range(4) for p in chunk_plans({**sweep, "chunks": 4, "chains": 1}, k)[3]]
    assert sorted(one) == sorted(four)
    # never more chains than owned values (``geardyn sweep --of`` may shrink a chunk)
    assert len(chunk_plans({**sweep, "chunks": 20}, 0)[3]) == 2 * 2   # 2 values per chunk


def test_sub_chained_chunk_has_the_bits_of_the_chunked_sweep():
    """1 chunk of 3 chains in one batch = 3 chunks of 1 chain each (the lanes are
    independent, and skipping the tangent during warm-up leaves states and kept λ1 alone)."""
    chained = _cfg(1, 2)
    chained["sweeps"]["s"]["chains"] = 3
    one = sweep_chunk(chained, "s", 0)
    parts = assemble([sweep_chunk(_cfg(3, 2), "s", k) for k in range(3)])
    for name in ("poincare", "final_state", "lle", "status", "x_sp_rms"):
        np.testing.assert_array_equal(one[name].values, parts[name].values, err_msg=name)
    assert np.isfinite(one["lle"].values).all()


def test_chains_on_different_base_models_keep_their_bits_in_one_batch():
    """A chain's values do not depend on its batch mates (the SIMD lanes are independent),
    so chains of different fixed parameters can share a batch."""
    cfg = _cfg(1, 0)
    cfg["solver"] = {**cfg["solver"], "transient_periods": 20, "recorded_periods": 3}
    bases = [GearModel.from_config(cfg).with_scalar("friction_coefficient", mu)
             for mu in (0.0, 0.05, 0.09)]
    chains = [[1.8, 1.9], [2.0, 2.1], [2.2, 2.3]]
    together = run_chains(bases, "omega", chains, cfg["solver"])
    for base, chain, res in zip(bases, chains, together):
        alone = run_chains(base, "omega", [chain], cfg["solver"])[0]
        for (p, s, st, ly, y), (p1, s1, st1, ly1, y1) in zip(res, alone):
            assert np.array_equal(p, p1) and np.array_equal(s, s1) and st == st1
            assert ly == ly1 or (np.isnan(ly) and np.isnan(ly1))
    with pytest.raises(ValueError, match="2 base models for 3 chains"):
        run_chains(bases[:2], "omega", [[1.8]] * 3, cfg["solver"])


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


def test_bifurcation_dataset_describes_itself_to_plain_xarray(tmp_path):
    """Written as the workflow writes it, a bifurcation dataset opened with plain xarray
    plots against the swept parameter, with the labels of the directions as legend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from geardyn.archive import cf_compliance_failures
    from geardyn.dynamics.sweep import by_parameter
    from geardyn.io import write_dataset

    cfg = _cfg(2, 1)
    ds = by_parameter(assemble([sweep_chunk(cfg, "s", k) for k in range(2)]))
    path = write_dataset(ds, tmp_path / "bifurcation_s.nc", title="sweep s")
    with xr.open_dataset(path) as plain:
        # the swept values of _cfg, in SI, as the dimension coordinate
        np.testing.assert_allclose(plain["omega"].values, np.linspace(0.7, 1.1, 9), rtol=1e-15)
        # b_c of the schema default (dynamics.displacement_scale = 1 µm), with its unit
        assert plain.attrs["displacement_scale"] == pytest.approx(1.0e-6, rel=1e-12)
        assert plain.attrs["displacement_scale_units"] == "m"
        lines = plain["x_sp_max"].plot(hue="direction")
        ax = plt.gca()
        # xarray's "long_name [units]" of the coordinate (it wraps long labels)
        assert " ".join(ax.get_xlabel().split()) == \
            "dimensionless mesh frequency Omega = omega_h/omega_n [1]"
        assert [t.get_text() for t in ax.get_legend().get_texts()] == ["up", "down"]
        assert len(lines) == 2 and lines[0].get_xdata().size == 9
        plt.close("all")
    # CF-1.11 at every priority (compliance-checker), as for every pipeline dataset
    assert cf_compliance_failures(path, criteria="strict") == []


def test_one_chunk_through_the_command_is_that_part_of_the_whole_sweep(tmp_path):
    """``geardyn sweep --chunk K`` writes the values of chunk K, as the whole sweep has them
    (a chunk after the first used to fail the whole-sweep tiling check)."""
    import xarray as xr

    from geardyn.cli import main

    cfg = tmp_path / "sweep.yaml"
    cfg.write_text("sweeps: {s: {parameter: omega, start: 0.7, stop: 1.1, points: 9, "
                   "chunks: 2, overlap: 2, directions: [up, down]}}\n"
                   "solver: {transient_periods: 30, recorded_periods: 12}\n")
    for name, extra in (("whole", []), ("chunk1", ["--chunk", "1"])):
        assert main(["sweep", "--config", str(cfg), "--sweep", "s",
                     "--out", str(tmp_path / f"{name}.nc"), *extra]) == 0
    i0, i1 = chunk_range(9, 2, 1)
    with xr.open_dataset(tmp_path / "whole.nc") as whole, \
            xr.open_dataset(tmp_path / "chunk1.nc") as part:
        assert part.sizes["omega"] == i1 - i0
        xr.testing.assert_identical(part.drop_attrs(), whole.isel(omega=slice(i0, i1)).drop_attrs())
