"""Regime indicators of integrated values, with record extension (docs/analysis.md, "Record extension").

The indicators (period, λ1, 0–1 K) are finite-sample estimates.  On the recorded periods
of a sweep (200 at paper resolution) they agree on most values, but weak or phase-coherent
chaos, slow quasi-periodicity and long transients need longer records: the 0–1 test's K
converges to 1 only slowly there (measured: docs/analysis.md, "Record extension": K = 0.45 → 0.95 from
1000 to 10 000 points at μ0 = 0.4, ζ = 0.07, while λ1 = 0.03 is stable).  So a value
whose indicators disagree is continued from its final state (no new transient: the record
so far is the transient) in one integration, and the record of that continuation is
analysed again at each length L of ``analysis.extend_record`` — its first L mesh periods —
until the indicators agree or the lengths are used up.  The label is that of the last
record analysed; ``record_periods`` says which.  Which record a value stops on depends only
on its own integration and the lengths, never on which values share a kernel batch.

The continuation chain itself is untouched (the next value is seeded from the state
after the sweep's own record), so the sweep data do not depend on the analysis settings,
and the extension is a separate Snakemake job (rule ``analyse_chunk``).  ``n_distinct``
always counts the stored (figure) record.
"""

from __future__ import annotations

from collections import deque
from typing import Mapping, Sequence

import numpy as np
import xarray as xr

from ..dynamics.parameters import STATE_NAMES, GearModel
from ..dynamics.slices import solver_settings
from ..jobs import open_inputs, write_output
from .indicators import COUPLED_STATES, AnalysisSettings, analyse_poincare, indicator_dataset

COUPLED = [STATE_NAMES.index(s) for s in COUPLED_STATES]
EXTENSION_LANES = 64
"""Values advanced by one kernel call (four 16-lane SIMD groups; a finished value's slot
is refilled at once; bounds the records held: 64 × 10 000 × 6 doubles = 31 MB)."""


class _Extension:
    """One value's continuation: its record so far and where the next piece starts (the
    Poincaré point ``transient`` periods before the end of the record so far).

    The kernel starts every call with a fresh tangent vector, so each piece starts
    ``align`` periods (``solver.lyapunov_alignment_periods``, the sweeps' alignment
    window) before the end of the record so far (the stored record for the first piece),
    whose states it repeats to the bit, and the tangent aligns there before its growth
    counts.  λ1 over the pieces is then that of one integration up to a misalignment
    decaying like exp(−(λ1 − λ2) · align) (benchmarks/RESULTS.md, "Record extension")."""

    def __init__(self, index: int, points, final_state, n_distinct: int, longest: int,
                 tables, align: int):
        self.index, self.n_distinct, self.final_state = index, n_distinct, final_state
        self.tables = tables           # the kernel's (tab, h, par) of this value
        self.transient = min(align, len(points))
        self.start = np.array(points[len(points) - self.transient], dtype=float)
        self.record = np.empty((longest, len(COUPLED)))
        self.periods, self.growth, self.lle, self.step, self.diverged = 0, 0.0, 0.0, 0, False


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

    A value whose indicators disagree on the N stored points is integrated on from its
    final state up to the longest of ``settings.extend_record``; at each of those lengths
    L its first L periods are analysed (λ1 over them), and the extension stops at the first
    L where the indicators agree (or the integration diverges).  Values at different
    lengths share kernel calls; the result of each value is independent of that.

    Returns (indicators list of length B, record_periods int array (B,)).
    """
    poincare = np.asarray(poincare, dtype=float)
    n_batch, n_rec = poincare.shape[:2]
    final_states = np.asarray(final_states, dtype=float).reshape(n_batch, 10)
    inds = [analyse_poincare(poincare[b][:, COUPLED], lle=float(lle[b]),
                             diverged=bool(status[b] != 0), settings=settings)
            for b in range(n_batch)]
    used = np.full(n_batch, n_rec, dtype=np.int32)
    lengths = settings.extend_record
    queue = deque(b for b in range(n_batch) if not inds[b].agree and not inds[b].diverged)
    if not lengths or not queue:
        return inds, used
    from ..dynamics.simulate import Integrator   # here: with_indicators needs no numba

    integ = Integrator(dict(solver))
    lyapunov = bool(solver.get("lyapunov", True))
    pieces = np.diff((0,) + lengths)
    # the kernel's tables of every value to extend, built once (shared by content) for all
    grid, *tables = integ.prepare([models[b] for b in queue])
    slot = {b: i for i, b in enumerate(queue)}
    pool: list[_Extension] = []
    while queue or pool:
        while queue and len(pool) < EXTENSION_LANES:
            b = queue.popleft()
            pool.append(_Extension(b, poincare[b], final_states[b], inds[b].n_distinct,
                                   lengths[-1], [a[slot[b]:slot[b] + 1] for a in tables],
                                   integ.alignment))
        # one kernel call advances the values whose next piece is the commonest
        keys = [(int(pieces[e.step]), e.transient) for e in pool]
        piece, n_align = max(sorted(set(keys)), key=keys.count)
        part = [e for e, k in zip(pool, keys) if k == (piece, n_align)]
        prepared = (grid, *(np.ascontiguousarray(np.concatenate([e.tables[k] for e in part]))
                            for k in range(3)))
        res = integ.run([models[e.index] for e in part], np.stack([e.start for e in part]),
                        n_align, piece, prepared=prepared, lyapunov=lyapunov,
                        statistics=False)   # the extension keeps only the Poincaré record
        for j, e in enumerate(part):
            _advance(e, res, j, piece, integ.alignment)
            record = e.record[:e.periods]
            if (e.step < len(lengths) and not e.diverged
                    and not analyse_poincare(record, lle=e.lle, settings=settings,
                                             decide_only=True)):
                continue               # on to the next length
            inds[e.index] = analyse_poincare(record, lle=e.lle, diverged=e.diverged,
                                             settings=settings, n_distinct=e.n_distinct)
            used[e.index] = e.periods
            pool.remove(e)
    return inds, used


def _advance(e: _Extension, res, j: int, piece: int, align: int) -> None:
    """Append kernel result ``j`` (a piece of ``piece`` periods) to extension ``e``; the
    next piece starts ``align`` periods before its end."""
    if e.periods == 0 and not np.array_equal(res.poincare[j][0], e.final_state):
        # the re-integrated end of the stored record must reach its final state exactly
        raise ValueError(f"value {e.index}: the stored Poincaré record does not continue to "
                         "the stored final_state (chunk from another kernel?); rerun its sweep")
    e.record[e.periods:e.periods + piece] = res.poincare[j][:, COUPLED]
    e.growth += float(res.lle[j]) * piece
    # one piece: the kernel's own λ1, to the bit
    e.lle = float(res.lle[j]) if e.periods == 0 else e.growth / (e.periods + piece)
    e.periods += piece
    e.step += 1
    e.diverged = bool(res.status[j] != 0)
    e.transient = min(align, piece)
    e.start = np.array(res.poincare[j][piece - e.transient], dtype=float)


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


def run_analyse_chunk(config, inputs, outputs, *, sweep, chunk, log=None, **_):
    """Entry point of the ``analyse_chunk`` stage: the indicators of one integrated chunk,
    extending records where they disagree."""
    stiffness, friction, data = open_inputs(inputs, "mesh_stiffness", "friction_table", "chunk")
    ds = analyse_chunk(data, config, mesh_stiffness=stiffness, friction_table=friction)
    if log:
        log.info("chunk %s: indicators agree on %.1f %% of %d values; %d extended", chunk,
                 100 * float(ds.indicators_agree.mean()), ds.indicators_agree.size,
                 int((ds.record_periods > data.sizes["period"]).sum()))
    write_output("indicators", ds, outputs, config=config, solver=solver_settings(config),
                 sweep=sweep, chunk=chunk)
    return {"indicators": ds}
