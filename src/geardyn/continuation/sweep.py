"""Continuation of a configured sweep: the period-1 branch from the sweep's first value,
the period-2n branches switched onto at its period doublings, and their dataset.

Settings (fixed, in the scaled arclength metric of :mod:`.arclength`): first step 0.05,
steps 1e-5 … 0.5 and |Δλ| ≤ 1/100 of the sweep's range, at most 2000 points per branch,
Newton tolerance 1e-10.  A branch is
switched onto only at a period doubling where every other multiplier lies inside the unit
circle (the orbit is stable on one side, so a brute-force sweep can see the doubling).
"""

from __future__ import annotations

import json
import logging
from typing import Mapping

import numpy as np
import xarray as xr

from ..dynamics.parameters import STATE_NAMES, GearModel
from ..dynamics.slices import solver_settings
from ..errors import ConvergenceError
from ..jobs import open_inputs, write_output
from ..sweepable import PARAMETERS
from .arclength import ALL_KINDS, Branch, Continuation, switch_period_doubling
from .floquet import PERIOD_DOUBLING
from .gear import GRAZING_BOUNDARIES, N_COUPLED, GearPoincareMap
from .shooting import Orbit, shoot

log = logging.getLogger(__name__)

SETTINGS = {"ds": 0.05, "ds_min": 1e-5, "ds_max": 0.5, "max_points": 2000, "tol": 1e-10,
            "switch_amplitude": 0.01, "max_parameter_step_fraction": 0.01}
COUPLED_NAMES = STATE_NAMES[:N_COUPLED]
# grazing test functions (GearPoincareMap.grazing), "none" for the other kinds
BOUNDARY_FLAGS = ("none",) + tuple(f"{b}_{side}" for b in GRAZING_BOUNDARIES
                                   for side in ("min", "max"))


def branch_options(bounds) -> dict:
    """Keyword arguments of :meth:`Continuation.run` for a sweep over ``bounds``."""
    opts = {k: SETTINGS[k] for k in ("ds", "ds_min", "ds_max", "max_points")}
    opts["max_parameter_step"] = SETTINGS["max_parameter_step_fraction"] * abs(bounds[1] - bounds[0])
    return opts


def attracting_orbit(pmap: GearPoincareMap, value: float, transient: int,
                     period: int = 1, seeds: int = 20) -> Orbit:
    """The period-``period`` orbit reached from the static equilibrium after ``transient``
    mesh periods (as a sweep's first value), refined by Newton shooting.  If the motion
    there is not periodic, Newton starts from each of the next ``seeds`` section points
    in turn (it converges to an unstable orbit as well)."""
    x0 = pmap.model.with_scalar(pmap.parameter, value).static_equilibrium()[:N_COUPLED]
    x, _ = pmap(x0, value, transient)
    error = None
    for _ in range(seeds):
        try:
            return shoot(pmap, x, value, period, tol=SETTINGS["tol"])
        except (ConvergenceError, np.linalg.LinAlgError) as exc:
            error = exc
        x, _ = pmap(x, value, period)
    raise ConvergenceError(f"no period-{period} orbit found at {pmap.parameter} = {value!r} "
                           f"from {seeds} points of the attractor: {error}")


def continue_sweep(config: Mapping, name: str, mesh_stiffness=None, friction_table=None,
                   max_period: int = 2) -> xr.Dataset:
    """Continue sweep ``name`` of ``config``; returns the continuation dataset."""
    sweep = config["sweeps"][name]
    base = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        sweep.get("set", {}))
    pmap = GearPoincareMap(base, sweep["parameter"], config["solver"])
    scale = pmap.scale()
    start, stop = float(sweep["start"]), float(sweep["stop"])
    bounds = (min(start, stop), max(start, stop))
    opts = branch_options(bounds)
    first = attracting_orbit(pmap, start, int(config["solver"]["transient_periods"]))
    primary = Continuation(pmap, 1, scale, SETTINGS["tol"], monitors=pmap.grazing).run(
        first, bounds, direction=np.sign(stop - start), **opts)
    branches, parents = [primary], [-1]
    k = 0
    while k < len(branches):
        br = branches[k]
        for bif in br.bifurcations:
            if (bif.kind != PERIOD_DOUBLING or 2 * br.period > max_period
                    or np.abs(bif.multipliers[1]) >= 1.0 or _ends_at(branches, parents, k, bif)):
                continue
            try:
                orbit, orient = switch_period_doubling(pmap, bif, SETTINGS["switch_amplitude"],
                                                       scale, SETTINGS["tol"])
                child = Continuation(pmap, orbit.period, scale, SETTINGS["tol"],
                                     monitors=pmap.grazing).run(
                    orbit, bounds, orient=orient, collapse_period=br.period, **opts)
            except ConvergenceError as exc:
                log.warning("no period-%d branch at the doubling %s = %.6g: %s",
                            2 * br.period, sweep["parameter"], bif.parameter, exc)
                continue
            branches.append(child)
            parents.append(k)
        k += 1
    for b, br in enumerate(branches):
        log.info("branch %d: period %d, %d points, %s in [%.6g, %.6g], stop: %s; %s", b,
                 br.period, br.parameter.size, sweep["parameter"], br.parameter.min(),
                 br.parameter.max(), br.stop_reason,
                 ", ".join(f"{x.boundary or x.kind} at {x.parameter:.6g}" for x in br.bifurcations))
    return branches_dataset(branches, parents, sweep, name)


def _ends_at(branches, parents, k, bif) -> bool:
    """Whether a branch born on branch k already ended at the doubling ``bif`` (the two
    doublings that bound a period-2n bubble give the same branch): ``bif`` is the doubling
    of branch k nearest to where that branch collapsed."""
    pds = [x for x in branches[k].bifurcations if x.kind == PERIOD_DOUBLING]
    for b, p in zip(branches, parents):
        if p == k and b.stop_reason.startswith("collapsed"):
            end = np.append(b.points[-1], b.parameter[-1])
            nearest = min(pds, key=lambda x: np.linalg.norm(np.append(x.point, x.parameter) - end))
            if nearest is bif:
                return True
    return False


def branches_dataset(branches: list[Branch], parents: list[int], sweep: Mapping,
                     name: str) -> xr.Dataset:
    """Branches (points concatenated along ``point``) and bifurcation points as CF data."""
    param = sweep["parameter"]
    long_name, units = PARAMETERS[param].long_name, PARAMETERS[param].unit
    bidx = np.concatenate([np.full(b.parameter.size, i, np.int32) for i, b in enumerate(branches)])
    mu = np.concatenate([b.multipliers for b in branches])
    bifs = [(i, x) for i, b in enumerate(branches) for x in b.bifurcations]
    bmu = np.array([x.multipliers for _, x in bifs]).reshape(len(bifs), N_COUPLED)
    flags = {"flag_values": np.arange(len(ALL_KINDS), dtype=np.int8),
             "flag_meanings": " ".join(ALL_KINDS)}
    dimless = {"units": "1"}
    ds = xr.Dataset(coords={
        "state": ("state", list(COUPLED_NAMES),
                  {"long_name": "state variable of the coupled subsystem of eq. (37)", "units": "1"}),
        "multiplier": ("multiplier", np.arange(N_COUPLED, dtype=np.int32),
                       {"long_name": "Floquet multiplier rank (decreasing modulus)", "units": "1"}),
        "branch": ("branch", np.arange(len(branches), dtype=np.int32),
                   {"long_name": "continued branch index", "units": "1"}),
    })
    ds["branch_period"] = ("branch", np.array([b.period for b in branches], np.int32),
                           {"long_name": "period of the branch's orbits in mesh periods", **dimless})
    ds["branch_parent"] = ("branch", np.array(parents, np.int32),
                           {"long_name": "branch whose period doubling seeded this one (-1: "
                                         "started at the sweep's first value)", **dimless})
    ds["point_branch"] = ("point", bidx, {"long_name": "branch of the point", **dimless})
    # named after the parameter, as the swept coordinate of the bifurcation datasets
    ds[param] = ("point", np.concatenate([b.parameter for b in branches]),
                 {"long_name": long_name, "units": units})
    ds["poincare"] = (("point", "state"), np.concatenate([b.points for b in branches]),
                      {"long_name": "Poincare section point (phase 0) of the periodic orbit",
                       **dimless})
    _multiplier_vars(ds, "", ("point", "multiplier"), mu)
    ds["stable"] = ("point", np.concatenate([b.stable for b in branches]).astype(np.int8),
                    {"long_name": "orbit stability (all multipliers inside the unit circle)",
                     "flag_values": np.array([0, 1], np.int8),
                     "flag_meanings": "unstable stable", **dimless})
    ds["bifurcation_kind"] = ("bifurcation", np.array([ALL_KINDS.index(x.kind) for _, x in bifs],
                                                      np.int8),
                              {"long_name": "bifurcation type", **flags, **dimless})
    ds["bifurcation_boundary"] = (
        "bifurcation", np.array([BOUNDARY_FLAGS.index(x.boundary or "none") for _, x in bifs],
                                np.int8),
        {"long_name": "grazing: the dead-zone boundary the orbit touches and whether its "
                      "minimum or maximum of the switching function does",
         "flag_values": np.arange(len(BOUNDARY_FLAGS), dtype=np.int8),
         "flag_meanings": " ".join(BOUNDARY_FLAGS), **dimless})
    ds["bifurcation_index"] = ("bifurcation", np.array([x.index for _, x in bifs], np.int32),
                               {"long_name": "the bifurcation lies between points index-1 and "
                                             "index of its branch (counted from the branch's "
                                             "first point)", **dimless})
    ds["bifurcation_branch"] = ("bifurcation", np.array([i for i, _ in bifs], np.int32),
                                {"long_name": "branch on which the bifurcation lies", **dimless})
    ds["bifurcation_parameter"] = ("bifurcation", np.array([x.parameter for _, x in bifs], float),
                                   {"long_name": f"{long_name} at the bifurcation", "units": units})
    ds["bifurcation_poincare"] = (("bifurcation", "state"),
                                  np.array([x.point for _, x in bifs]).reshape(len(bifs), N_COUPLED),
                                  {"long_name": "Poincare section point at the bifurcation",
                                   **dimless})
    _multiplier_vars(ds, "bifurcation_", ("bifurcation", "multiplier"), bmu)
    ds.attrs.update({"sweep": name, "parameter": param, "parameter_long_name": long_name,
                     "parameter_units": units,
                     "settings_json": json.dumps(SETTINGS, sort_keys=True)})
    return ds


def _multiplier_vars(ds, prefix, dims, mu):
    what = "at the bifurcation" if prefix else "of the orbit"
    ds[f"{prefix}multiplier_real"] = (dims, mu.real, {
        "long_name": f"real part of the Floquet multipliers {what}", "units": "1"})
    ds[f"{prefix}multiplier_imag"] = (dims, mu.imag, {
        "long_name": f"imaginary part of the Floquet multipliers {what}", "units": "1"})


def run_continuation(config, inputs, outputs, *, sweep, max_period=2, log=None, **_):
    """Entry point of the ``continuation_sweep`` stage: continue the periodic orbits of
    ``sweep`` (docs/continuation.md)."""
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = continue_sweep(config, sweep, stiffness, friction, max_period)
    if log:
        log.info("%d branches, %d points, %d bifurcation points", ds.sizes["branch"],
                 ds.sizes["point"], ds.sizes["bifurcation"])
    write_output("continuation", ds, outputs, config=config,
                 solver={**solver_settings(config), "continuation": SETTINGS,
                         "max_period": max_period}, sweep=sweep)
    return {"continuation": ds}
