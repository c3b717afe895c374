"""One basin study of the gear model: initial conditions, integration, labels, dataset
(docs/basins.md).

Initial states (dimensionless, eq. (37); units b_c for displacements, b_c ω_n for
velocities) are the static equilibrium (:meth:`GearModel.static_equilibrium`) plus the
study's ``base`` offsets, with the plane's two coordinates replaced by equilibrium +
offset on the ``x`` × ``y`` grid, and optionally scrambled Sobol samples over
``samples.box``.  Every state is integrated for a fixed ``transient_periods`` +
``recorded_periods`` mesh periods (no early decision in this version) by the batched kernel
(:class:`geardyn.dynamics.simulate.Integrator`, ``batch`` initial conditions per call, one
SIMD lane each, λ1 by the tangent-linear propagation) and labelled from the coupled
states of its Poincaré points (:mod:`geardyn.basins.labels`).
"""

from __future__ import annotations

import json
import logging
import time
from typing import Mapping

import numpy as np
import xarray as xr

from ..analysis.indicators import COUPLED_STATES, AnalysisSettings
from ..analysis.regimes import FLAG_MEANINGS, FLAG_VALUES
from ..dynamics import outputs as status_codes
from ..dynamics.parameters import STATE_LONG_NAMES, STATE_NAMES, GearModel
from ..dynamics.slices import solver_settings
from ..jobs import open_inputs, write_output
from .labels import KINDS, basin_entropy, basin_fractions, classify_sequences, match_attractors

_log = logging.getLogger(__name__)
COUPLED = [STATE_NAMES.index(s) for s in COUPLED_STATES]


def base_state(model: GearModel, spec: Mapping) -> np.ndarray:
    """The base state (10,): static equilibrium plus ``spec['base']`` offsets."""
    y = model.static_equilibrium()
    for name, offset in spec.get("base", {}).items():
        y[STATE_NAMES.index(name)] += float(offset)
    return y


def axis_offsets(axis: Mapping) -> np.ndarray:
    """Grid offsets of one axis from the base state: ``points`` evenly spaced values from
    ``start`` to ``stop`` (units of the state)."""
    return np.linspace(axis["start"], axis["stop"], axis["points"])


def grid_states(base: np.ndarray, spec: Mapping) -> np.ndarray:
    """Initial states (n_y · n_x, 10) of the grid, row-major (y outer, x inner)."""
    ix, iy = (STATE_NAMES.index(spec[a]["coordinate"]) for a in ("x", "y"))
    ox, oy = axis_offsets(spec["x"]), axis_offsets(spec["y"])
    states = np.tile(base, (oy.size * ox.size, 1))
    states[:, iy] += np.repeat(oy, ox.size)
    states[:, ix] += np.tile(ox, oy.size)
    return states


def sample_box(spec: Mapping) -> dict[str, tuple[float, float]]:
    """The sampled offset ranges by state: the grid's two axes unless ``samples.box``
    states them, plus every other state of ``samples.box`` (in COUPLED_STATES order)."""
    box = {spec[a]["coordinate"]: (spec[a]["start"], spec[a]["stop"]) for a in ("x", "y")}
    box.update({k: (v["start"], v["stop"]) for k, v in spec["samples"].get("box", {}).items()})
    return {k: box[k] for k in COUPLED_STATES if k in box}


def sample_states(base: np.ndarray, spec: Mapping) -> tuple[np.ndarray, list[str]]:
    """Scrambled Sobol samples (scipy.stats.qmc.Sobol, seed ``samples.seed``) of the
    initial state: (points, 10) states and the names of the sampled states."""
    from scipy.stats import qmc

    s = spec["samples"]
    box = sample_box(spec)
    names = list(box)
    states = np.tile(base, (s["points"], 1))
    if s["points"] == 0:
        return states, names
    u = qmc.Sobol(d=len(names), scramble=True, seed=s["seed"]).random(s["points"])
    lo, hi = np.array([box[n][0] for n in names]), np.array([box[n][1] for n in names])
    cols = [STATE_NAMES.index(n) for n in names]
    states[:, cols] += qmc.scale(u, lo, hi)
    return states, names


def integrate_states(model: GearModel, states: np.ndarray, solver: Mapping, spec: Mapping,
                     log=_log) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Integrate every initial state in batches of ``spec['batch']``.

    Returns the coupled Poincaré points (M, recorded_periods, 6), λ1 per mesh period (M,)
    and the divergence flags (M,)."""
    from ..dynamics.simulate import Integrator   # here: the dataset code needs no numba

    integ = Integrator(dict(solver))
    n_t, n_r, batch = spec["transient_periods"], spec["recorded_periods"], spec["batch"]
    m = len(states)
    points = np.empty((m, n_r, len(COUPLED)))
    lle, diverged = np.empty(m), np.empty(m, bool)
    started = time.monotonic()
    prepared = None
    for i0 in range(0, m, batch):
        i1 = min(m, i0 + batch)
        models = [model] * (i1 - i0)
        if prepared is None or i1 - i0 != batch:
            prepared = integ.prepare(models)
        res = integ.run(models, states[i0:i1], n_t, n_r, prepared=prepared, lyapunov=True,
                        statistics=False)
        points[i0:i1] = res.poincare[:, :, COUPLED]
        lle[i0:i1] = res.lle
        diverged[i0:i1] = res.status != status_codes.STATUS_OK
        log.info("initial conditions %d-%d of %d integrated, elapsed %.1f s", i0 + 1, i1, m,
                 time.monotonic() - started)
    return points, lle, diverged


def basin_study(config: Mapping, name: str, mesh_stiffness=None, friction_table=None,
                log=_log) -> xr.Dataset:
    """The basin picture of study ``name`` of ``config['basins']`` as a CF dataset."""
    spec = config["basins"][name]
    model = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        spec.get("set", {}))
    base = base_state(model, spec)
    grid = grid_states(base, spec)
    samples, sampled = sample_states(base, spec)
    states = np.concatenate([grid, samples])
    points, lle, diverged = integrate_states(model, states, config["solver"], spec, log)
    # the indicator thresholds; a record extension is never run here
    settings = AnalysisSettings.from_mapping(
        {k: v for k, v in config.get("analysis", {}).items() if k != "extend_record"})
    regimes = classify_sequences(points, lle=lle, diverged=diverged, settings=settings)
    labels, table = match_attractors(points, regimes, match_tolerance=spec["match_tolerance"])
    return basins_dataset(spec, name, base, grid.shape[0], samples, sampled, regimes, labels,
                          lle, table)


def basins_dataset(spec, name, base, n_grid, samples, sampled, regimes, labels, lle, table
                   ) -> xr.Dataset:
    """Package a labelled study (see :func:`basin_study`) as CF variables."""
    cx, cy = spec["x"]["coordinate"], spec["y"]["coordinate"]
    ix, iy = STATE_NAMES.index(cx), STATE_NAMES.index(cy)
    ox, oy = axis_offsets(spec["x"]), axis_offsets(spec["y"])
    shape = (oy.size, ox.size)
    image = labels[:n_grid].reshape(shape)
    k = len(table)
    ids = np.arange(k, dtype=np.int16)
    meanings = " ".join(f"a{j}_{a.name}" for j, a in enumerate(table))
    flags = {"flag_values": ids, "flag_meanings": meanings}
    f_grid, e_grid = basin_fractions(image, k)
    s_b, s_bb, n_boxes, n_boundary = basin_entropy(image, spec["entropy_box"])
    one = {"units": "1"}
    data = {
        "basin": ((cy, cx), image, {**one, **flags, "long_name": "attractor reached from "
                  "the initial condition (index into the attractor table)"}),
        "regime": ((cy, cx), regimes[:n_grid].reshape(shape),
                   {**one, "flag_values": FLAG_VALUES, "flag_meanings": FLAG_MEANINGS,
                    "long_name": "regime of the recorded Poincaré points"}),
        "lle": ((cy, cx), lle[:n_grid].reshape(shape),
                {**one, "long_name": "largest Lyapunov exponent per mesh period"}),
        "attractor_kind": ("attractor", np.array([KINDS.index(a.kind) for a in table],
                                                 dtype=np.int8),
                           {**one, "flag_values": np.arange(len(KINDS), dtype=np.int8),
                            "flag_meanings": " ".join(KINDS), "long_name": "attractor kind"}),
        "attractor_period": ("attractor", np.array([a.period for a in table], dtype=np.int16),
                             {**one, "long_name": "period of a periodic attractor in mesh "
                              "periods (0: not periodic)"}),
        "attractor_point": (("attractor", "state"), np.array([a.points[0] for a in table])
                            .reshape(k, len(COUPLED_STATES)),
                            {**one, "long_name": "representative Poincaré point of the "
                             "attractor (coupled states, units of the state)"}),
        "attractor_size": ("attractor", np.array([a.size for a in table]),
                           {**one, "long_name": "attractor size of the first sequence that "
                            "founded the attractor (units of the states)"}),
        "grid_fraction": ("attractor", f_grid,
                          {**one, "long_name": "fraction of the grid in the basin"}),
        "grid_fraction_error": ("attractor", e_grid,
                                {**one, "long_name": "binomial standard error of the grid "
                                 "fraction sqrt(f (1 - f) / n_grid)"}),
        "basin_entropy": ((), s_b, {**one, "long_name": "basin entropy S_b (natural "
                                    "logarithm, Daza et al. 2016)"}),
        "boundary_basin_entropy": ((), s_bb, {**one, "long_name": "boundary basin entropy "
                                              "S_bb (natural logarithm, Daza et al. 2016)"}),
    }
    coords = {
        cx: (cx, base[ix] + ox, {**one, "long_name": STATE_LONG_NAMES[ix]}),
        cy: (cy, base[iy] + oy, {**one, "long_name": STATE_LONG_NAMES[iy]}),
        "attractor": ("attractor", ids, {**one, "long_name": "attractor id"}),
        "state": ("state", list(COUPLED_STATES), {"long_name": "coupled state",
                                                  "units": "1"}),
    }
    if len(samples):
        f_s, e_s = basin_fractions(labels[n_grid:], k)
        data.update({
            "sample_fraction": ("attractor", f_s, {**one, "long_name": "fraction of the "
                                "Sobol samples in the basin"}),
            "sample_fraction_error": ("attractor", e_s, {**one, "long_name": "binomial "
                                      "standard error of the sample fraction sqrt(f (1 - f) "
                                      "/ n_samples)"}),
            "sample_basin": ("sample", labels[n_grid:], {**one, **flags, "long_name":
                             "attractor reached from the sample"}),
            "sample_state": (("sample", "state"), samples[:, COUPLED],
                             {**one, "long_name": "initial coupled state of the sample"}),
        })
        coords["sample"] = ("sample", np.arange(len(samples), dtype=np.int32),
                            {**one, "long_name": "sample index"})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({
        "basin": name, "x_coordinate": cx, "y_coordinate": cy,
        "fixed_scalars_json": json.dumps(spec.get("set", {}), sort_keys=True),
        "base_state_json": json.dumps(dict(zip(STATE_NAMES, base.tolist()))),
        "sampled_states": " ".join(sampled),
        "transient_periods": int(spec["transient_periods"]),
        "recorded_periods": int(spec["recorded_periods"]),
        "entropy_boxes": int(n_boxes), "entropy_boundary_boxes": int(n_boundary),
    })
    return ds


def run_basins(config, inputs, outputs, *, basin, log=None, **_):
    """Entry point of the ``basins`` stage: the basin picture of study ``basin``."""
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    started = time.monotonic()
    ds = basin_study(config, basin, stiffness, friction, log or _log)
    if log:
        log.info("basins %s: %d x %d grid, %d samples, %d attractors (%s), fractions %s, "
                 "S_b %.3f, S_bb %.3f, %.1f s", basin, ds.sizes[ds.attrs["y_coordinate"]],
                 ds.sizes[ds.attrs["x_coordinate"]], ds.sizes.get("sample", 0),
                 ds.sizes["attractor"], ds.basin.attrs["flag_meanings"],
                 np.round(ds.grid_fraction.values, 4).tolist(), float(ds.basin_entropy),
                 float(ds.boundary_basin_entropy), time.monotonic() - started)
    write_output("basins", ds, outputs, config=config, solver=solver_settings(config),
                 basin=basin)
    return {"basins": ds}
