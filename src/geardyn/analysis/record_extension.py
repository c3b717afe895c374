"""Regime indicators of integrated values, with record extension (docs/analysis.md, "Record extension").

The indicators (period, λ1, 0–1 K) are finite-sample estimates.  On the recorded periods
of a sweep (200 at paper resolution) they agree on most values, but weak or phase-coherent
chaos, slow quasi-periodicity and long transients need longer records: the 0–1 test's K
converges to 1 only slowly there (measured: docs/analysis.md, "Record extension": K = 0.45 → 0.95 from
1000 to 10 000 points at μ0 = 0.4, ζ = 0.07, while λ1 = 0.03 is stable).  So a value
whose indicators disagree is continued from its final state (no new transient: the record
so far is the transient) for the next length of ``analysis.extend_record`` and analysed
again on that longer record alone; this repeats until they agree or the lengths are used
up.  The label is then that of the longest record analysed; ``record_periods`` says which.

The continuation chain itself is untouched (the next value is seeded from the state
after the sweep's own record), so the sweep data do not depend on the analysis settings,
and the extension is a separate Snakemake job (rule ``analyse_chunk``).  ``n_distinct``
always counts the stored (figure) record.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import xarray as xr

from ..dynamics.parameters import STATE_NAMES, GearModel
from ..dynamics.simulate import Integrator
from .indicators import COUPLED_STATES, AnalysisSettings, analyse_poincare, indicator_dataset

COUPLED = [STATE_NAMES.index(s) for s in COUPLED_STATES]
EXTENSION_BATCH = 32
"""Values extended together (bounds the memory of 10 000-period records)."""


def analyse_values(models: Sequence[GearModel], final_states, poincare, lle, status,
                   solver: Mapping, settings: AnalysisSettings):
    """Indicators of B integrated values, extending the record where they disagree.

    Parameters
    ----------
    models : the B models (one per value).
    final_states : (B, 10) states after the recorded periods (dimensionless).
    poincare : (B, N, 10) recorded Poincaré points; lle : (B,) λ1 per mesh period over
        them (NaN: not computed); status : (B,) kernel status (0 = ok).
    solver : the ``solver`` config section; settings : the analysis settings.

    Returns (indicators list of length B, record_periods int array (B,)).
    """
    poincare = np.asarray(poincare, dtype=float)
    n_batch, n_rec = poincare.shape[:2]
    inds = [analyse_poincare(poincare[b][:, COUPLED], lle=float(lle[b]),
                             diverged=bool(status[b] != 0), settings=settings)
            for b in range(n_batch)]
    used = np.full(n_batch, n_rec, dtype=np.int32)
    states = np.array(final_states, dtype=float).reshape(n_batch, 10)
    integ = Integrator(dict(solver))
    lyapunov = bool(solver.get("lyapunov", True))
    for length in settings.extend_record:
        todo = [b for b in range(n_batch) if not inds[b].agree and not inds[b].diverged]
        for start in range(0, len(todo), EXTENSION_BATCH):
            part = todo[start:start + EXTENSION_BATCH]
            res = integ.run([models[b] for b in part], states[part], 0, length,
                            lyapunov=lyapunov)
            for j, b in enumerate(part):
                inds[b] = analyse_poincare(res.poincare[j][:, COUPLED], lle=float(res.lle[j]),
                                           diverged=bool(res.status[j] != 0),
                                           settings=settings, n_distinct=inds[b].n_distinct)
                used[b] = length
                states[b] = res.state[j]
    return inds, used


def analyse_chunk(chunk: xr.Dataset, config: Mapping, mesh_stiffness=None,
                  friction_table=None) -> xr.Dataset:
    """Indicator dataset of one sweep chunk (variables of
    :func:`geardyn.analysis.indicator_dataset` plus ``record_periods``), on the chunk's
    (direction, value) grid.  ``config`` needs the model sections, ``solver``,
    ``analysis`` and ``sweeps.<name>`` of the chunk's sweep."""
    name = chunk.attrs["sweep"]
    sweep = config["sweeps"][name]
    settings = AnalysisSettings.from_mapping(config.get("analysis"))
    base = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        sweep.get("set", {}))
    values = chunk["parameter_value"].values
    dirs = list(chunk["direction"].values)
    models = [base.with_scalar(sweep["parameter"], v) for _ in dirs for v in values]
    pts = chunk["poincare"].transpose("direction", "value", "period", "state").values
    shape = pts.shape[:2]
    inds, used = analyse_values(
        models, chunk["final_state"].transpose("direction", "value", "state").values.reshape(-1, 10),
        pts.reshape(-1, *pts.shape[2:]), chunk["lle"].transpose("direction", "value").values.ravel(),
        chunk["status"].transpose("direction", "value").values.ravel(), config["solver"], settings)
    grid = [inds[d * shape[1]:(d + 1) * shape[1]] for d in range(shape[0])]
    out = indicator_dataset(grid, ("direction", "value"), settings)
    out["record_periods"] = (("direction", "value"), used.reshape(shape), {
        "units": "1", "long_name": "mesh periods of the record the indicators were computed "
        "on (the stored record, or an extension of it: docs/analysis.md#record-extension)"})
    out["lle"].attrs["long_name"] = ("largest Lyapunov exponent per mesh period of the coupled "
                                     "subsystem over record_periods")
    return out.assign_coords(direction=chunk["direction"], value=chunk["value"])


def with_indicators(sweep: xr.Dataset, indicators: xr.Dataset) -> xr.Dataset:
    """A sweep (or chunk) dataset joined with its indicators on (direction, value); the
    indicators' λ1 (over ``record_periods``) supersedes the integration's (stored record)."""
    return sweep.drop_vars("lle").assign(indicators.data_vars)


def analyse_point(model: GearModel, res, solver: Mapping, settings: AnalysisSettings):
    """Indicators of a single integrated point (``geardyn point``): (Indicators, periods)."""
    inds, used = analyse_values([model], res.state, res.poincare, res.lle, res.status,
                                solver, settings)
    return inds[0], int(used[0])
