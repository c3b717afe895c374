"""The model-variant study: the paper's friction-sensitive sweeps for every friction model.

Per variant (config overrides of ``model_variants.variants``) and per study sweep (the
``sweeps`` named by ``model_variants.sweeps``, with ``model_variants.points`` values, one
unchunked continuation chain per direction), the sweep is integrated and labelled by the
same analysis as the workflow's bifurcation datasets (:mod:`.analyse`, record extension
included); :func:`comparison` reads the paper's numbers from
:func:`geardyn.analysis.paper_regimes` (through :func:`geardyn.analysis.tables.paper_rows`)
and puts ours beside them with a signed error.
"""

from __future__ import annotations

import copy
import json
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np

from ..analysis.tables import paper_rows
from ..config import set_by_path, validate_config
from ..errors import ConfigError
from .parameters import GearModel
from .stage import LABELS

if TYPE_CHECKING:
    import xarray as xr

# (figure, regime, statement kind, bound) of the paper's statements the table compares
QUANTITIES = {
    "chaos_onset": ("fig09", "chaos", "interval", "low"),
    "chaos_exit": ("fig09", "chaos", "interval", "high"),
    "p2_onset": ("fig09", "P2", "onset", "low"),
    "p1_end": ("fig11", "P1", "interval", "high"),
}


def variant_config(config: Mapping, name: str) -> dict:
    """The study config of variant ``name``: its overrides applied, validated again (an
    invalid override is a one-line error naming the key); only the study's sweeps."""
    missing = [s for s in config["model_variants"]["sweeps"] if s not in config["sweeps"]]
    if missing:
        raise ConfigError(f"key 'model_variants.sweeps': value {missing[0]!r} is not a sweep "
                          f"of the config; allowed: {', '.join(config['sweeps']) or 'none'}")
    if name not in config["model_variants"]["variants"]:
        raise ConfigError(f"model variant {name!r} is not in 'model_variants.variants'; "
                          f"allowed: {', '.join(config['model_variants']['variants'])}")
    out = copy.deepcopy(dict(config))
    out["sweeps"] = {s: out["sweeps"][s] for s in config["model_variants"]["sweeps"]}
    out["cases"] = {}
    out["maps"] = {}   # the variant study has no maps (their μ0 need not be in its tables)
    study = config["model_variants"]
    out["solver"] = {**out["solver"], "transient_periods": study["transient_periods"],
                     "recorded_periods": study["recorded_periods"]}
    out["analysis"] = {**out.get("analysis", {}), "extend_record": study["extend_record"]}
    for item in config["model_variants"]["variants"][name]:
        set_by_path(out, item)
    return validate_config(out)


def study_sweep(config: Mapping, name: str, mesh_stiffness=None,
                friction_table=None) -> xr.Dataset:
    """Sweep ``name`` at the study resolution, integrated and labelled (regime codes)."""
    # here, not at the top: the Snakefile's parse checks every variant with variant_config
    # and needs no kernel (numba, xarray: 0.6 CPU-s)
    from ..analysis.record_extension import analyse_chunk, with_indicators
    from .sweep import ChunkJob, by_parameter, run_chunks

    # one unchunked chain per direction
    sweep = {**config["sweeps"][name], "points": config["model_variants"]["points"],
             "chunks": 1, "chains": 1, "overlap": 0}
    base = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        sweep.get("set", {}))
    ds = run_chunks([ChunkJob(base, name, sweep, 0)], config["solver"])[0]
    ds.attrs.update({k: sweep[k] for k in LABELS})  # the paper statements it is matched to
    cfg = {**config, "sweeps": {name: sweep}}
    # the layout of a bifurcation dataset (the paper tables read it so)
    return by_parameter(with_indicators(ds, analyse_chunk(ds, cfg, mesh_stiffness,
                                                          friction_table)))


def comparison(variant: str, datasets: Sequence[xr.Dataset]) -> list[dict]:
    """Rows of ``tables/model_variants_vs_paper.csv`` for one variant's study sweeps."""
    rows = []
    for ds in datasets:
        friction_coefficient = json.loads(ds.attrs["dimensionless_groups_json"])[
            "friction_coefficient"]
        for r in paper_rows(ds):
            for quantity, (fig, regime, kind, bound) in QUANTITIES.items():
                if r["figure"] != fig or r["regime"] != regime or r["kind"] != kind:
                    continue
                paper = r[f"paper_{bound}"]
                ours = r[f"ours_{bound}"]
                rows.append({
                    "variant": variant, "sweep": r["sweep"], "figure": fig,
                    "panel": r["panel"], "friction_coefficient": friction_coefficient,
                    "quantity": quantity,
                    "unit": r["unit"], "paper": paper, "ours": ours,
                    "error": (ours - paper) if ours != "" and paper != "" else "",
                    "ours_description": r["ours"]})
    return rows


def work_per_period(model: GearModel, solver: Mapping, periods: int = 10) -> dict:
    """Mean work per mesh period on the vibration (dimensionless, units of K_m b_c²) after
    ``solver['transient_periods']`` periods from the static equilibrium: input
    (F̄_m − ē″) X′, damping losses (mesh and supports, along the support axes) and the work
    of friction −F̄_N (Γ X′ + S (X_s′ − X_p′)), trapezoidal on the kernel's step grid, with
    Γ, S of the model's friction sign (rigid λ_j or tanh of the dynamic sliding)."""
    from .simulate import Integrator
    from .tables import (PAIR_ARM, PAIR_DIRECTION, PAIR_LOAD_FRICTION, PAIR_SLIDING,
                         Q_ERROR_ACCEL, Q_ERROR_RATE, Q_PAIR, variant_quantities)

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
