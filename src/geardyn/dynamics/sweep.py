"""Sweeps with continuation, chunked by integer index.

A sweep walks ``points`` evenly spaced values of one scalar parameter in each requested
direction; the final state at one value seeds the next (continuation), so coexisting
attractors and jumps show up as differences between the up and down branches.

Chunks (one Snakemake job each) own contiguous index ranges, and each chunk splits its
range into ``chains`` contiguous sub-ranges per direction (continuation chains).
Continuation crosses a chain boundary through a warm-up overlap: a chain in direction d
starts ``overlap`` values before its first owned value (in the walk direction) and
integrates them, continuing as an unchained sweep would, but keeps only its owned
values.  An unchained sweep and a chained one agree wherever the attractor reached after
``overlap`` continuation steps does not depend on the history before them (away from
hysteresis loops longer than the overlap); the decomposition is fixed by the config, so
the result is deterministic.  When ``chunks × chains`` divides ``points`` the chains are
the same for any split of that product (1 chunk of 8 chains and 8 chunks of 1 chain give
the same bits).

All chains of a job (directions × sub-chains) are advanced in lockstep by the batched
kernel, one SIMD lane per chain (never consecutive values of one chain), so ``chains``
sets how full the lanes are (16 lanes: 8 chains per direction for two directions).
"""

from __future__ import annotations

import json
import logging
import time
from typing import Mapping, NamedTuple, Sequence

import numpy as np
import xarray as xr

from . import outputs
from ..jobs import open_inputs, write_output
from ..sweepable import PARAMETERS
from .chunks import ChainPlan, chunk_plans, sweep_values
from .parameters import STATE_NAMES, GearModel
from .slices import solver_settings

log = logging.getLogger(__name__)


def run_chains(base: GearModel | Sequence[GearModel], parameter: str,
               chains: Sequence[Sequence[float]], solver: Mapping,
               record_trajectory: bool = False, simd: bool | None = None,
               warm_up: Sequence[int] | None = None):
    """Advance several continuation chains in lockstep.

    ``chains[c]`` is the sequence of parameter values (SI units) chain c visits.  Chains
    shorter than the longest are left-padded with their first value (extra transient).
    ``base``: the model the values are set on, one for all chains or one per chain (so
    chains of different fixed parameters share the SIMD lanes; the bits of a chain do not
    depend on its batch mates).
    Returns per chain a list of (poincare, stats, status, lle, final_state) per visited
    value (final_state: the state after the recorded periods, which seeds the next value).
    ``simd``: kernel path (:class:`Integrator`; default automatic, same bits).
    ``warm_up``: per chain, the leading values whose results are not kept; while every
    chain is in its warm-up (or padding) the tangent equations are skipped (their λ1 is
    NaN).  The states do not depend on it (the kernel's state arithmetic is the same with
    and without the tangent, and each value starts a fresh tangent vector).
    """
    bases = [base] * len(chains) if isinstance(base, GearModel) else list(base)
    if len(bases) != len(chains):
        raise ValueError(f"{len(bases)} base models for {len(chains)} chains")
    from .simulate import Integrator   # here: assembling datasets needs no numba

    integ = Integrator(dict(solver), simd=simd)
    n_t, n_r = int(solver["transient_periods"]), int(solver["recorded_periods"])
    length = max(len(c) for c in chains)
    padded = [[c[0]] * (length - len(c)) + list(c) for c in chains]
    pad = [length - len(c) for c in chains]
    lyapunov = bool(solver.get("lyapunov", True))
    # steps before the first kept value of any chain need no λ1
    first_kept = min(p + w for p, w in zip(pad, warm_up or [0] * len(chains)))
    state = None
    out = [[] for _ in chains]
    log.info("%d values of %s in %d chain(s), %d + %d mesh periods each; the first value "
             "compiles the numba kernel unless its cache is current (can take minutes)",
             length, parameter, len(chains), n_t, n_r)
    started = time.monotonic()
    for step in range(length):
        models = [bases[c].with_scalar(parameter, padded[c][step]) for c in range(len(chains))]
        if state is None:
            state = np.array([m.static_equilibrium() for m in models])
        res = integ.run(models, state, n_t, n_r, record_trajectory,
                        lyapunov=lyapunov and step >= first_kept)
        state = res.state
        elapsed = time.monotonic() - started
        if step == 0:
            first = elapsed
            log.info("value 1/%d done in %.1f s (kernel compiled or loaded from cache)",
                     length, elapsed)
        else:
            # the ETA leaves out the first value, which carries the compilation
            eta = (elapsed - first) / step * (length - step - 1)
            log.info("value %d/%d done (%s = %s), elapsed %.1f s, ETA %.0f s", step + 1,
                     length, parameter, ", ".join(f"{c[step]:.6g}" for c in padded), elapsed,
                     eta)
        for c in range(len(chains)):
            if res.status[c] != outputs.STATUS_OK:  # restart the chain after divergence
                state[c] = models[c].static_equilibrium()
            if step >= pad[c]:
                out[c].append((res.poincare[c], res.stats[c], int(res.status[c]),
                               float(res.lle[c]), res.state[c].copy()))
    return out


def _summaries(stats: np.ndarray) -> dict[str, np.ndarray]:
    s = stats
    t = s[..., outputs.S_T_TOTAL]
    mean_f = s[..., outputs.S_F_INT] / t
    return {
        "x_sp_min": s[..., outputs.S_X_MIN],
        "x_sp_max": s[..., outputs.S_X_MAX],
        "x_sp_rms": np.sqrt(s[..., outputs.S_X_SQ] / t),
        "mesh_force_min": s[..., outputs.S_F_MIN],
        "mesh_force_max": s[..., outputs.S_F_MAX],
        "mesh_force_mean": mean_f,
        "dynamic_factor": s[..., outputs.S_F_MAX] / mean_f,
        "separation_fraction": s[..., outputs.S_T_SEP] / t,
        "back_contact_fraction": s[..., outputs.S_T_BACK] / t,
    }


_SUMMARY_ATTRS = {
    "x_sp_min": ("minimum of X_sp over the recorded periods", "1"),
    "x_sp_max": ("maximum of X_sp over the recorded periods", "1"),
    "x_sp_rms": ("root mean square of X_sp over the recorded periods", "1"),
    "mesh_force_min": ("minimum dimensionless mesh force F_N/(K_m b_c) (eq. (4))", "1"),
    "mesh_force_max": ("maximum dimensionless mesh force F_N/(K_m b_c)", "1"),
    "mesh_force_mean": ("time mean of the dimensionless mesh force", "1"),
    "dynamic_factor": ("dynamic factor: maximum over mean mesh force", "1"),
    "separation_fraction": ("fraction of time in tooth separation (|delta| <= b_h)", "1"),
    "back_contact_fraction": ("fraction of time in back-side contact (delta < -b_h)", "1"),
}


def sweep_chunk(config: Mapping, name: str, chunk: int, chunks: int | None = None,
                mesh_stiffness=None, friction_table=None) -> xr.Dataset:
    """Integrate chunk ``chunk`` of sweep ``name``; returns the chunk dataset."""
    sweep = config["sweeps"][name]
    base = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        sweep.get("set", {}))
    return run_chunks([ChunkJob(base, name, sweep, chunk, chunks)], config["solver"])[0]


class ChunkJob(NamedTuple):
    """One chunk to integrate: chunk ``chunk`` (of ``chunks``, default the sweep's) of the
    sweep ``name`` (its config mapping ``sweep``), its values set on the model ``base``."""
    base: GearModel
    name: str
    sweep: Mapping
    chunk: int
    chunks: int | None = None


def run_chunks(jobs: Sequence[ChunkJob], solver: Mapping) -> list[xr.Dataset]:
    """The chunk datasets of several chunks of one swept parameter (sweeps, map rows,
    calibration sweeps), every chain of every chunk advanced in one :func:`run_chains`
    batch with its warm-up; a chunk's bits do not depend on its batch mates."""
    parameters = {job.sweep["parameter"] for job in jobs}
    if len(parameters) != 1:
        raise ValueError(f"chunks of one batch sweep one parameter, not {sorted(parameters)}")
    layouts, bases, chains, warm_up = [], [], [], []
    for job in jobs:
        values = sweep_values(job.sweep)
        i0, i1, directions, plans = chunk_plans(job.sweep, job.chunk, job.chunks)
        layouts.append(((i0, i1), directions, plans, len(chains)))
        for plan in plans:
            bases.append(job.base)
            chains.append([values[i] for i in plan.indices])
            warm_up.append(plan.warm_up)
    results = run_chains(bases, parameters.pop(), chains, solver, warm_up=warm_up)
    return [chunk_dataset(job.base, job.sweep, job.name, owned, directions, plans,
                          results[first:first + len(plans)])
            for job, (owned, directions, plans, first) in zip(jobs, layouts)]


def chunk_dataset(base: GearModel, sweep: Mapping, name: str, owned: tuple[int, int],
                  directions: Sequence[str], plans: Sequence[ChainPlan], results) -> xr.Dataset:
    """The dataset of the owned index range ``owned`` = (i0, i1) of a sweep from the
    :func:`run_chains` results of its chains (``plans``, warm-up values dropped)."""
    i0, i1 = owned
    n_dir, n_own, n_rec = len(directions), i1 - i0, results[0][0][0].shape[0]
    poincare = np.full((n_dir, n_own, n_rec, 10), np.nan)
    stats = np.full((n_dir, n_own, outputs.N_STATS), np.nan)
    status = np.zeros((n_dir, n_own), dtype=np.int8)
    lle = np.full((n_dir, n_own), np.nan)
    final = np.full((n_dir, n_own, 10), np.nan)
    for plan, res in zip(plans, results):
        d, warm = directions.index(plan.direction), plan.warm_up
        for (p, s, st, ly, y), i in zip(res[warm:], plan.indices[warm:]):
            poincare[d, i - i0], stats[d, i - i0], status[d, i - i0] = p, s, st
            lle[d, i - i0], final[d, i - i0] = ly, y
    return _sweep_dataset(base, sweep, name, sweep_values(sweep)[i0:i1], np.arange(i0, i1),
                          directions, poincare, stats, status, lle, final)


def _sweep_dataset(base, sweep, name, values, index, directions, poincare, stats, status, lle,
                   final_state):
    param = sweep["parameter"]
    long_name, units = PARAMETERS[param].long_name, PARAMETERS[param].unit
    ds = xr.Dataset(
        coords={
            "direction": ("direction", list(directions),
                          {"long_name": "continuation direction of the sweep"}),
            "value": ("value", index.astype(np.int32),
                      {"long_name": "index of the swept parameter value", "units": "1"}),
            "period": ("period", np.arange(poincare.shape[2], dtype=np.int32),
                       {"long_name": "recorded mesh period (Poincare sample index)", "units": "1"}),
            "state": ("state", list(STATE_NAMES),
                      {"long_name": "state variable of eq. (37)"}),
            "parameter_value": ("value", np.asarray(values, float),
                                {"long_name": long_name, "units": units}),
        })
    ds["poincare"] = (("direction", "value", "period", "state"), poincare,
                      {"long_name": "Poincare section (phase 0, once per mesh period) of the "
                                    "dimensionless states", "units": "1"})
    ds["final_state"] = (("direction", "value", "state"), final_state,
                         {"long_name": "state after the recorded periods (phase 0), which "
                                       "seeds the next value of the chain and restarts this "
                                       "one (record extension, docs/analysis.md)",
                          "units": "1"})
    for k, v in _summaries(stats).items():
        ln, u = _SUMMARY_ATTRS[k]
        ds[k] = (("direction", "value"), v, {"long_name": ln, "units": u})
    ds["lle"] = (("direction", "value"), lle,
                 {"long_name": "largest Lyapunov exponent of the coupled subsystem (X_sp, Y_s, "
                               "Y_p) per mesh period, from the tangent-linear equations",
                  "units": "1"})
    ds["status"] = (("direction", "value"), status,
                    {"long_name": "integration status", "units": "1",
                     "flag_values": np.array([0, 1, 2], dtype=np.int8),
                     "flag_meanings": outputs.STATUS_MEANINGS})
    if param == "omega":
        ds["pinion_speed"] = ("value", [base.pinion_speed_rpm(v) for v in values],
                              {"long_name": "pinion speed corresponding to Omega",
                               "units": "min-1"})
    ds.attrs.update({
        "sweep": name, "parameter": param, "parameter_long_name": long_name,
        "parameter_units": units, **_scale_attrs(base),
    })
    return ds


def _scale_attrs(model: GearModel) -> dict:
    """The scales of the dimensionless variables: b_c (with its unit) for plain readers,
    all groups as JSON."""
    return {"displacement_scale": model.displacement_scale, "displacement_scale_units": "m",
            "dimensionless_groups_json": json.dumps(model.groups(), sort_keys=True)}


def assemble(chunks: Sequence[xr.Dataset], first: int = 0) -> xr.Dataset:
    """Join chunk datasets of one sweep along ``value``; their indices must tile
    ``first``..``first + n - 1`` (0: the whole sweep)."""
    ds = xr.concat(list(chunks), dim="value", data_vars="minimal", coords="minimal",
                   compat="override", combine_attrs="override").sortby("value")
    idx = ds["value"].values
    if not np.array_equal(idx, np.arange(first, first + idx.size)):
        raise ValueError(f"sweep chunks do not tile the value index {first}..{first}+n-1")
    return ds


def by_parameter(ds: xr.Dataset) -> xr.Dataset:
    """The published layout of a sweep (or chunk) dataset: the swept parameter, named as
    in the config (``omega``, ``half_backlash``, ...; SI values), is the dimension
    coordinate in place of the integer ``value`` index that chunks are tiled by."""
    param = ds.attrs["parameter"]
    return ds.rename({"parameter_value": param}).swap_dims({"value": param}).drop_vars("value")


def run_sweep_chunk(config, inputs, outputs, *, sweep, chunk, chunks=None, log=None, **_):
    """Entry point of the ``sweep_chunk`` stage: integrate chunk ``chunk`` (of ``chunks``,
    default the sweep's) of ``sweep``."""
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = sweep_chunk(config, sweep, int(chunk), chunks, mesh_stiffness=stiffness,
                     friction_table=friction)
    if log:
        codes, counts = np.unique(ds.status.values, return_counts=True)
        log.info("chunk %d: %d values x %d directions, status counts %s", int(chunk),
                 ds.sizes["value"], ds.sizes["direction"],
                 dict(zip(codes.tolist(), counts.tolist())))
    write_output("chunk", ds, outputs, config=config, solver=solver_settings(config),
                 sweep=sweep, chunk=int(chunk))
    return {"chunk": ds}
