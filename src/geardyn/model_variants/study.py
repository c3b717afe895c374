"""One model variant's study: its config overrides applied, the study sweeps
(``model_variants.sweeps``, ``model_variants.points`` values, one unchunked continuation
chain per direction) integrated and labelled in-process
(:func:`geardyn.analysis.labelled.labelled_sweeps`, record extension included), one
dataset per sweep in the layout of the bifurcation datasets."""

from __future__ import annotations

from typing import Mapping

import numpy as np

from ..config import at_resolution, set_by_path, validate_config
from ..errors import ConfigError
from ..jobs import StageOutputs, open_inputs, write_output


def variant_config(config: Mapping, name: str) -> dict:
    """The study config of variant ``name``: only the study's sweeps at the study's
    resolution, its overrides applied, validated again (an invalid override is a one-line
    error naming the key)."""
    study = config["model_variants"]
    missing = [s for s in study["sweeps"] if s not in config["sweeps"]]
    if missing:
        raise ConfigError(f"key 'model_variants.sweeps': value {missing[0]!r} is not a sweep "
                          f"of the config; allowed: {', '.join(config['sweeps']) or 'none'}")
    if name not in study["variants"]:
        raise ConfigError(f"model variant {name!r} is not in 'model_variants.variants'; "
                          f"allowed: {', '.join(study['variants'])}")
    out = at_resolution(config, study["sweeps"], study)
    for item in study["variants"][name]:
        set_by_path(out, item)
    return validate_config(out)


def run_model_variant(config, inputs, outputs, *, variant, log=None, **_):
    """Entry point of the ``model_variant`` stage: the study sweeps of one variant,
    integrated and labelled, one dataset per sweep (``outputs['variant_sweep']``: their
    paths in the order of ``model_variants.sweeps``)."""
    from ..analysis.labelled import labelled_sweeps
    from ..dynamics.slices import solver_settings

    study = variant_config(config, variant)
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    paths = outputs.get("variant_sweep") or []
    paths = [paths] if isinstance(paths, str) else list(paths)   # one sweep: one path
    sweeps = labelled_sweeps(study, mesh_stiffness=stiffness, friction_table=friction)
    for k, (name, ds) in enumerate(zip(study["sweeps"], sweeps)):
        if log:
            log.info("variant %s, sweep %s: %d values x %d directions, indicators agree on "
                     "%.1f %%", variant, name, ds.sizes[ds.attrs["parameter"]],
                     ds.sizes["direction"], 100 * float(ds["indicators_agree"].mean()))
        if paths:
            write_output("variant_sweep", ds, StageOutputs({"variant_sweep": paths[k]}, outputs.titles),
                         config={**study, "model_variant": variant},
                         solver=solver_settings(study), variant=variant, sweep=name)
    return {"variant_sweep": sweeps}


def work_per_period(model, solver: Mapping, periods: int = 10) -> dict:
    """Mean work per mesh period on the vibration (dimensionless, units of K_m b_c²) after
    ``solver['transient_periods']`` periods from the static equilibrium: input
    (F̄_m − ē″) X′, damping losses (mesh and supports, along the support axes) and the work
    of friction −F̄_N (Γ X′ + S (X_s′ − X_p′)), trapezoidal on the kernel's step grid, with
    Γ, S of the model's friction sign (rigid λ_j or tanh of the dynamic sliding)."""
    from ..dynamics.phase_tables import (PAIR_ARM, PAIR_DIRECTION, PAIR_LOAD_FRICTION, PAIR_SLIDING,
                         Q_ERROR_ACCEL, Q_ERROR_RATE, Q_PAIR,
                                         variant_quantities)
    from ..dynamics.simulate import Integrator

    integ = Integrator(dict(solver))
    res = integ.run([model], model.static_equilibrium()[None], int(solver["transient_periods"]),
                    periods, record_trajectory=True)
    y, grid = res.trajectory[0], res.grid
    q = variant_quantities(model, np.concatenate([np.tile(grid[:-1], periods), [0.0]]))
    tau = np.concatenate([(np.arange(periods)[:, None] + grid[None, :-1]).ravel(), [periods]])
    tau *= 2.0 * np.pi / model.omega
    p = model.parameter_vector()
    co, si = np.cos(model.support_axis_angle), np.sin(model.support_axis_angle)
    d_vel = y[:, 1] + y[:, 3] - y[:, 5]
    u, rel = y[:, 1] + q[:, Q_ERROR_RATE], y[:, 7] - y[:, 9]
    gam = np.zeros(len(y))
    s = np.zeros(len(y))
    for j in range(2):
        c = Q_PAIR + 4 * j
        sig = (np.tanh((q[:, c + PAIR_SLIDING] + q[:, c + PAIR_ARM] * u + rel)
                       / model.sliding_velocity_scale)
               if model.friction_sliding == "dynamic" else q[:, c + PAIR_DIRECTION])
        gam += q[:, c + PAIR_LOAD_FRICTION] * sig * q[:, c + PAIR_ARM]
        s += q[:, c + PAIR_LOAD_FRICTION] * sig
    force = res.force[0]
    damp = p[1] * d_vel ** 2
    for iy, ix, cy, cx, r in ((3, 7, 5, 11, 2), (5, 9, 8, 14, 3)):
        vu, vw = co * y[:, iy] + si * y[:, ix], -si * y[:, iy] + co * y[:, ix]
        damp += (p[cy] * vu ** 2 + p[cx] * vw ** 2) / p[r]
    powers = {"input": (p[0] - q[:, Q_ERROR_ACCEL]) * y[:, 1], "damping": damp,
              "friction": -force * (gam * y[:, 1] + s * rel)}
    return {k: float(np.trapezoid(v, tau)) / periods for k, v in powers.items()}
