"""The SIMD lane-block path of the kernel (trajectories in lockstep, RK4 vectorised across
them) gives the scalar kernel's bits: every output, with contact loss and dead-zone
crossings (split steps), the tangent equations, trajectory records and divergence."""
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from geardyn.dynamics import kernel
from geardyn.dynamics.simulate import Integrator

SOLVER = {"steps_per_period": 256, "locate_crossings": True, "divergence_bound": 1.0e5,
          "batch_threads": 1}
N_T, N_R = 20, 5


def _outputs(fn, y0, prepared, lyapunov, record, *extra, n_t=N_T, start=0):
    _, tab, h, par = prepared
    y = y0.copy()
    out = kernel.allocate_outputs(len(y0), N_R, h.shape[1], record, lyapunov)
    fn(y, tab, h, par, n_t, N_R, start, True, SOLVER["divergence_bound"], *out, *extra)
    return (y,) + out


def _assert_same(a, b):
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)   # NaN == NaN; bit for bit otherwise


@pytest.fixture(scope="module")
def batch(model):
    """11 Ω values, most with contact loss (every step crossing a dead-zone boundary
    is split), one with a static equilibrium start."""
    ms = [model.with_scalar("omega", w) for w in np.linspace(0.9, 2.9, 11)]
    y0 = np.array([m.static_equilibrium() for m in ms])
    return ms, y0, Integrator(SOLVER).prepare(ms)


@pytest.mark.parametrize("lyapunov, record", [(False, False), (True, True)])
def test_simd_lanes_equal_scalar_kernel(batch, lyapunov, record):
    ms, y0, prep = batch
    n = len(ms)
    ref = _outputs(kernel.integrate_block, y0, prep, lyapunov, record, 0, n)
    stats = ref[2]
    sep = stats[:, kernel.S_T_SEP] / stats[:, kernel.S_T_TOTAL]
    assert np.sum(sep > 0.1) >= 5            # contact loss (crossings) on several lanes
    assert len(set(np.round(sep, 6))) >= 5  # and different dynamics per lane
    for lanes in (0, 4, 8, 16):  # auto (a group of 8, then 4 lanes for the last 3), each width padded
        _assert_same(ref, _outputs(kernel.integrate_simd_block, y0, prep, lyapunov, record,
                                   0, n, lanes))
    # a block boundary inside the batch, as in the threaded path
    _assert_same(ref, _outputs(kernel.integrate_simd_parallel, y0, prep, lyapunov, record, 8))


def test_simd_integrator_equals_scalar_one_by_one(batch):
    ms, y0, prep = batch
    integ = Integrator(SOLVER)  # batches > 1 take the SIMD path by default
    both = integ.run(ms, y0, N_T, N_R, prepared=prep, lyapunov=True)
    two = Integrator(dict(SOLVER, batch_threads=2), simd=True).run(ms, y0, N_T, N_R, prepared=prep,
                                                                   lyapunov=True)
    forced_scalar = Integrator(SOLVER, simd=False).run(ms, y0, N_T, N_R, prepared=prep,
                                                       lyapunov=True)
    for res in (two, forced_scalar):
        for name in ("state", "poincare", "stats", "status", "lle"):
            np.testing.assert_array_equal(getattr(res, name), getattr(both, name))
    for b in (0, 4, 10):
        one = integ.run([ms[b]], y0[b:b + 1], N_T, N_R, lyapunov=True)
        np.testing.assert_array_equal(one.poincare[0], both.poincare[b])
        np.testing.assert_array_equal(one.lle[0], both.lle[b])


def test_tangent_window(batch):
    """The tangent started at period s of the transient: the states and every output but λ1
    are those of the whole-transient tangent (the state arithmetic does not use it), and λ1
    is exactly that of a run whose transient begins at period s (a fresh unit tangent
    vector there), for the scalar and the SIMD drivers alike."""
    ms, y0, prep = batch
    n, s = len(ms), 13
    whole = _outputs(kernel.integrate_block, y0, prep, True, True, 0, n)
    window = _outputs(kernel.integrate_block, y0, prep, True, True, 0, n, start=s)
    for k in (0, 1, 2, 3, 4, 5):  # state, Poincaré, statistics, status, trajectory, force
        np.testing.assert_array_equal(window[k], whole[k])
    assert np.any(window[6] != whole[6])  # λ1 does see the shorter alignment
    head = _outputs(kernel.integrate_block, y0, prep, False, False, 0, n, n_t=s - N_R)  # s periods
    tail = _outputs(kernel.integrate_block, head[0], prep, True, True, 0, n, n_t=N_T - s)
    _assert_same(window, tail)
    for lanes in (0, 4, 8, 16):
        _assert_same(window, _outputs(kernel.integrate_simd_block, y0, prep, True, True,
                                      0, n, lanes, start=s))
    _assert_same(window, _outputs(kernel.integrate_simd_parallel, y0, prep, True, True, 8,
                                  start=s))


def test_integrator_alignment_setting(batch):
    """solver.lyapunov_alignment_periods: the tangent starts that many periods before the
    record, at period 0 if the transient is shorter (so a record extension, transient 0,
    and an alignment ≥ the transient are the whole-transient tangent)."""
    ms, y0, prep = batch
    n = len(ms)
    for align, start in ((7, N_T - 7), (N_T, 0), (10 * N_T, 0)):
        res = Integrator(dict(SOLVER, lyapunov_alignment_periods=align)).run(
            ms, y0, N_T, N_R, record_trajectory=True, prepared=prep, lyapunov=True)
        ref = _outputs(kernel.integrate_block, y0, prep, True, True, 0, n, start=start)
        for k, name in enumerate(("state", "poincare", "stats", "status", "trajectory",
                                  "force", "lle")):
            np.testing.assert_array_equal(getattr(res, name), ref[k])


def test_simd_divergence_equals_scalar(model):
    """A diverging lane is frozen as in the scalar kernel; its neighbours are untouched."""
    bad = replace(model, mesh_damping=-0.5)
    ms = [model.with_scalar("omega", 1.0), bad, model.with_scalar("omega", 2.3),
          replace(bad, omega=1.7), model.with_scalar("omega", 1.8)]
    y0 = np.array([m.static_equilibrium() for m in ms])
    prep = Integrator(SOLVER).prepare(ms)
    ref = _outputs(kernel.integrate_block, y0, prep, True, True, 0, len(ms))
    assert ref[3][1] != kernel.STATUS_OK and ref[3][3] != kernel.STATUS_OK
    assert np.all(ref[3][[0, 2, 4]] == kernel.STATUS_OK)
    for lanes in (0, 4, 8):
        _assert_same(ref, _outputs(kernel.integrate_simd_block, y0, prep, True, True,
                                   0, len(ms), lanes))


@pytest.mark.parametrize("record", [False, True])
def test_statistics_off_changes_no_other_output(batch, model, record):
    """Without statistics (``stats`` of width 0, what the record extension asks for) the
    scalar, SIMD and threaded drivers give the states, Poincaré points, status, λ1 and
    trajectory records that they give with them, diverging trajectories included."""
    ms, y0, _ = batch
    bad = replace(model, mesh_damping=-0.5)
    ms = [*ms, bad, replace(bad, omega=1.7)]
    y0 = np.vstack([y0, [m.static_equilibrium() for m in ms[-2:]]])
    prep = Integrator(SOLVER).prepare(ms)
    for integ in (Integrator(SOLVER), Integrator(SOLVER, simd=False),
                  Integrator(dict(SOLVER, batch_threads=2), simd=True)):
        on, off = (integ.run(ms, y0, N_T, N_R, record_trajectory=record, prepared=prep,
                             lyapunov=True, statistics=s) for s in (True, False))
        assert on.stats.shape == (len(ms), kernel.N_STATS) and off.stats.shape == (len(ms), 0)
        assert np.sum(on.status != kernel.STATUS_OK) == 2
        for name in ("state", "poincare", "status", "trajectory", "force", "lle"):
            np.testing.assert_array_equal(getattr(off, name), getattr(on, name))


def test_cached_kernel_code_goes_stale_with_any_kernel_source():
    # the drivers inline the right-hand side from other files; numba alone would keep
    # their cached code after an edit of rhs.py
    from geardyn.continuation import gear
    from geardyn.dynamics import friction_models as variants, jit

    for fn in (kernel.integrate_simd_block, variants._step, gear.poincare_monodromy):
        stamp = fn._cache._impl.locator.get_source_stamp()
        assert stamp[1] == jit.sources_digest()


def test_cache_entries_of_tree_copies_share_a_folder(tmp_path):
    # under NUMBA_CACHE_DIR (scripts/test.sh) the suite's repository copies reuse one
    # compilation; numba alone files entries by absolute path
    from geardyn.dynamics import jit

    paths = [tmp_path / tree / "src/geardyn/dynamics/simd.py" for tree in ("a", "b")]
    folders = {jit._UserDirLocator.get_suitable_cache_subpath(str(p)) for p in paths}
    assert folders == {"geardyn.dynamics"}
    other = tmp_path / "a/src/geardyn/continuation/gear.py"
    assert jit._UserDirLocator.get_suitable_cache_subpath(str(other)) == "geardyn.continuation"


def test_cache_stamps_are_the_sources_not_their_file_times(tmp_path):
    # a fresh clone (new mtimes) of the same sources finds the entries; edited ones miss
    import os

    from geardyn.dynamics import jit, simd

    text = Path(simd.__file__).read_bytes()
    same, touched, edited = (tmp_path / f"{n}.py" for n in ("same", "touched", "edited"))
    for path, body in ((same, text), (touched, text), (edited, text + b"# edited\n")):
        path.write_bytes(body)
    os.utime(touched, (0, 0))

    def locator(path):
        return jit._UserDirLocator(simd.integrate_simd_block.py_func, str(path))

    def stamp(path):
        return locator(path).get_source_stamp()

    assert stamp(same) == stamp(touched)
    assert stamp(same) != stamp(edited)
    # ... and their entries' file names: another version of the sources never overwrites
    # this one's index (numba keeps one stamp per index and drops the others' entries)
    names = {p: locator(p).get_disambiguator() for p in (same, touched, edited)}
    assert names[same] == names[touched] != names[edited]
    line = str(simd.integrate_simd_block.py_func.__code__.co_firstlineno)
    assert names[same].startswith(line + "-")
    # the kernel's own functions: their file's content and the digest of geardyn/dynamics
    own = simd.integrate_simd_block._cache._impl.locator.get_source_stamp()
    assert own == (jit._content_digest(str(Path(simd.__file__).resolve())), jit.sources_digest())


def test_a_tree_imported_as_another_package_keeps_its_own_cache_folder(tmp_path):
    # benchmarks import a --before tree as package geardyn_before beside geardyn; sharing
    # an index with it once left entries (their types pickled as geardyn_before.*) that
    # this tree's processes could not load (ModuleNotFoundError at the first kernel call)
    from numba.core import config

    from geardyn.dynamics import jit, simd

    fn = simd.integrate_simd_block.py_func
    scope = {}
    exec(compile("def f(x):\n    return x\n", simd.__file__, "exec"), scope)
    other = scope["f"]
    other.__module__ = "geardyn_before.dynamics.simd"
    here = jit._UserDirLocator(fn, simd.__file__).get_cache_path()
    there = jit._UserDirLocator(other, simd.__file__).get_cache_path()
    assert Path(here) == Path(config.CACHE_DIR).resolve() / "geardyn.dynamics"
    assert Path(there) == Path(config.CACHE_DIR).resolve() / "geardyn_before.dynamics"
