"""The gear model's Poincaré map and monodromy matrix against the kernel itself, and the
continued period-1 branch against the brute-force sweep (config/test.yaml, Fig. 9b)."""

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.continuation.arclength import Continuation
from geardyn.continuation.gear import GearPoincareMap
from geardyn.continuation.shooting import shoot
from geardyn.dynamics.parameters import GearModel
from geardyn.dynamics.simulate import Integrator
from geardyn.dynamics.sweep import sweep_chunk

CONFIG = "config/test.yaml"


@pytest.fixture(scope="module")
def config():
    return load_config(CONFIG)


@pytest.fixture(scope="module")
def model(config):
    return GearModel.from_config(config).with_scalars(config["sweeps"]["fig09b"]["set"])


@pytest.mark.parametrize("omega", [1.0, 2.0])
def test_monodromy_against_kernel_finite_differences(config, model, omega):
    # Ω = 1.0 and 2.0 lose contact every period (checked below), so split steps occur
    pmap = GearPoincareMap(model, "omega", config["solver"])
    m = model.with_scalar("omega", omega)
    integ = Integrator(config["solver"], simd=False)
    prepared = integ.prepare([m])

    def kernel_map(x, n=1):  # the kernel's own Poincaré map, X_s, X_p at rest
        y = np.zeros((1, 10))
        y[0, :6] = x
        return integ.run([m], y, n, 0, prepared=prepared).state[0, :6]

    x = kernel_map(m.static_equilibrium()[:6], 200)
    for n in (1, 2):
        px, mono = pmap(x, omega, n)
        assert np.array_equal(px, kernel_map(x, n))  # same bits as the kernel
        eps = 1e-5
        fd = np.column_stack([(kernel_map(x + eps * e, n) - kernel_map(x - eps * e, n))
                              / (2 * eps) for e in np.eye(6)])
        # measured 1.5e-6 (1 period), 8.0e-6 (2) at Ω = 1.0: the differences of the
        # kernel's map also see its split points move with the state, which the tangent
        # (the flow's derivative, tests/dynamics/test_kernel_physics.py) leaves out; a
        # tangent taking the old side's slope at the start of a split piece was off 2.4e-3
        err = np.max(np.abs(mono - fd)) / np.max(np.abs(mono))
        assert err <= 3e-5
    y = np.zeros((1, 10))
    y[0, :6] = x
    stats = integ.run([m], y, 0, 1, prepared=prepared).stats[0]
    from geardyn.dynamics import kernel

    assert stats[kernel.S_T_SEP] > 0.0  # contact loss: the dead zone is crossed


def test_stable_branch_equals_sweep_period1_points(config, model):
    # a converged brute-force sweep (long transient) over the period-1 range of Fig. 9b
    cfg = load_config(CONFIG, ["solver.transient_periods=1500", "sweeps.fig09b.start=0.5",
                               "sweeps.fig09b.stop=1.0", "sweeps.fig09b.points=5",
                               "sweeps.fig09b.chunks=1", "sweeps.fig09b.directions=[up]"])
    ds = sweep_chunk(cfg, "fig09b", 0)
    values = ds["parameter_value"].values
    points = ds["poincare"].values[0, :, -1, :6]
    size = (ds["x_sp_max"] - ds["x_sp_min"]).values[0]
    pmap = GearPoincareMap(model, "omega", config["solver"])
    start = shoot(pmap, points[0], values[0])
    branch = Continuation(pmap).run(start, (values[0], values[-1] + 0.01), ds=0.05,
                                    ds_max=0.5)
    assert branch.stop_reason == "parameter_bounds", branch.stop_reason
    lam_b = branch.parameter
    for lam, ref, s in zip(values, points, size):
        # every pass of the branch through the sweep value (it folds: several), corrected
        # at fixed λ from the interpolated branch; the stable one is the sweep's point
        passes = np.flatnonzero((lam_b[:-1] - lam) * (lam_b[1:] - lam) <= 0.0)
        orbits = []
        for k in passes:
            w = (lam - lam_b[k]) / (lam_b[k + 1] - lam_b[k]) if lam_b[k + 1] != lam_b[k] else 0.0
            orbits.append(shoot(pmap, branch.points[k] + w * (branch.points[k + 1]
                                                              - branch.points[k]), lam))
        stable = [o for o in orbits if o.stable]
        assert stable, f"no stable branch point at the sweep value {lam}"
        err = min(np.max(np.abs(o.point - ref)) for o in stable)
        assert err <= 1e-6 * s, (lam, err / s)


def test_grazing_onset_of_contact_loss(config, model):
    # on Fig. 9b's period-1 branch the orbit first loses tooth contact near Ω = 0.62
    from geardyn.continuation.arclength import GRAZING
    from geardyn.continuation.sweep import attracting_orbit
    from geardyn.dynamics import kernel

    pmap = GearPoincareMap(model, "omega", config["solver"])
    start = attracting_orbit(pmap, 0.55, 300)
    branch = Continuation(pmap, monitors=pmap.grazing).run(start, (0.55, 0.65), ds=0.05,
                                                           ds_max=0.5)
    [graze] = [b for b in branch.bifurcations if b.kind == GRAZING]
    assert graze.boundary == "drive_contact_min"
    # independent: the orbit at the located Ω, shot and recorded at 4096 steps per period
    # (32 x finer), touches δ = b_h: its minimum of δ − b_h is ~0 relative to its size
    fine = dict(config["solver"], steps_per_period=4096)
    fmap = GearPoincareMap(model, "omega", fine)
    integ = Integrator(fine, simd=False)
    sep = {}
    for dl in (-1e-3, 0.0, 1e-3):
        lam = graze.parameter + dl
        m = model.with_scalar("omega", lam)
        y = np.zeros((1, 10))
        y[0, :6] = shoot(fmap, graze.point, lam).point
        res = integ.run([m], y, 0, 1, record_trajectory=True)
        tr = res.trajectory[0]
        gap = tr[:, 0] + tr[:, 2] - tr[:, 4] - m.half_backlash
        if dl == 0.0:
            assert abs(gap.min()) <= 1e-4 * np.ptp(tr[:, 0])
        sep[dl] = res.stats[0, kernel.S_T_SEP]
    # the kernel's own separation time: none before the grazing point, some after it
    assert sep[-1e-3] == 0.0 and sep[1e-3] > 0.0


def test_coupled_subsystem_ignores_the_friction_direction(config, model):
    # the reduction to the 6-dim coupled map holds only while X_s, X_p do not feed back
    # into X_sp, Y_s, Y_p: the kernel's coupled state after two periods must not depend on
    # where X_s, X_p start (only split points of their dead zones may differ, ~1e-12)
    m = model.with_scalar("omega", 2.0)
    integ = Integrator(config["solver"], simd=False)
    y = np.tile(m.static_equilibrium(), (3, 1))
    y[1, 6:] = (0.5, 0.3, -0.4, 0.2)     # inside the clearances, moving
    y[2, 6:] = (30.0, -5.0, -30.0, 5.0)  # beyond them
    out = integ.run([m] * 3, y, 2, 0).state[:, :6]
    scale = np.max(np.abs(out[0]))
    assert np.max(np.abs(out[1:] - out[0])) <= 1e-10 * scale
