"""Batched integration of many :class:`GearModel` variants with the compiled kernel."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import friction_models, kernel
from .parameters import GearModel
from .phase_tables import batch_tables


@dataclass
class BatchResult:
    """Kernel outputs of one batch (index b = trajectory)."""

    state: np.ndarray        # (B, 10) final state
    poincare: np.ndarray     # (B, n_record, 10)
    stats: np.ndarray        # (B, N_STATS), or (B, 0) if not asked for
    status: np.ndarray       # (B,) int8
    trajectory: np.ndarray   # (B, T, 10) or (B, 0, 10)
    force: np.ndarray        # (B, T)
    lle: np.ndarray          # (B,) largest Lyapunov exponent per mesh period (NaN: off)
    grid: np.ndarray         # (N+1,) step grid phases (shared by the batch)


class Integrator:
    """Prepare tables for a batch of models and advance them with the kernel.

    Parameters
    ----------
    solver : the ``solver`` config section (steps_per_period, locate_crossings,
        divergence_bound, batch_threads, lyapunov_alignment_periods; a key left out takes
        its schema default).
    simd : kernel path.  None (default): the SIMD lane blocks
        (:func:`kernel.integrate_simd_block`) for batches of more than one trajectory, the
        scalar kernel for a single one; True / False force one path.  Both give the same
        bits.
    """

    def __init__(self, solver: dict, simd: bool | None = None):
        self.simd = simd
        self.steps = int(solver["steps_per_period"])
        self.locate = bool(solver["locate_crossings"])
        self.bound = float(solver["divergence_bound"])
        self.threads = int(solver.get("batch_threads", 1))
        self.alignment = int(solver.get("lyapunov_alignment_periods",
                                        _solver_default("lyapunov_alignment_periods")))

    def prepare(self, models: Sequence[GearModel]):
        """Tables (B, N, 3, Q), steps (B, N) and parameters (B, 16) of the batch."""
        if len({m.uses_variant_kernel for m in models}) > 1:
            raise ValueError("a batch mixes eq. (37) models with friction-model variants")
        grid, h, tab = batch_tables(models, self.steps)
        par = np.ascontiguousarray(np.stack([
            friction_models.parameter_vector(m) if m.uses_variant_kernel else m.parameter_vector()
            for m in models]))
        return grid, tab, h, par

    def run(self, models: Sequence[GearModel], initial: np.ndarray, n_transient: int,
            n_record: int, record_trajectory: bool = False, prepared=None,
            lyapunov: bool = False, statistics: bool = True) -> BatchResult:
        """Integrate every model from ``initial`` (B, 10) over the given mesh periods.

        With ``lyapunov`` the tangent vector starts ``lyapunov_alignment_periods`` before
        the record (at period 0 if the transient is shorter).  Without ``statistics`` the
        record's statistics (``stats``, docs/dynamics.md) are not accumulated: the same
        states, Poincaré points and λ1, a few ns per recorded step less."""
        grid, tab, h, par = prepared if prepared is not None else self.prepare(models)
        n_batch = len(models)
        y = np.ascontiguousarray(np.asarray(initial, dtype=np.float64).reshape(n_batch, 10).copy())
        poincare, stats, status, traj, force, lle = kernel.allocate_outputs(
            n_batch, n_record, h.shape[1], record_trajectory, lyapunov, statistics)
        simd = n_batch > 1 if self.simd is None else self.simd
        start = max(0, n_transient - self.alignment)
        if par.shape[1] == friction_models.N_PARAMS:
            if self.threads > 1 and n_batch > 1:
                import numba

                numba.set_num_threads(min(self.threads, numba.config.NUMBA_NUM_THREADS))
                friction_models.integrate_parallel(y, tab, h, par, n_transient, n_record, start,
                                            self.locate, self.bound, poincare, stats, status,
                                            traj, force, lle,
                                            max(1, -(-n_batch // self.threads)))
            else:
                friction_models.integrate_block(y, tab, h, par, n_transient, n_record, start,
                                         self.locate, self.bound, poincare, stats, status, traj,
                                         force, lle, 0, n_batch)
        elif self.threads > 1 and n_batch > 1:
            import numba

            numba.set_num_threads(min(self.threads, numba.config.NUMBA_NUM_THREADS))
            block = max(1, -(-n_batch // self.threads))
            if simd:  # whole 8-lane groups per thread
                block = -(-block // 8) * 8
            run = kernel.integrate_simd_parallel if simd else kernel.integrate_parallel
            run(y, tab, h, par, n_transient, n_record, start, self.locate, self.bound,
                poincare, stats, status, traj, force, lle, block)
        else:
            run = kernel.integrate_simd_block if simd else kernel.integrate_block
            # lanes = 0 (auto) given, as the tests give widths: one specialisation for both
            lanes = (0,) if simd else ()
            run(y, tab, h, par, n_transient, n_record, start, self.locate, self.bound,
                poincare, stats, status, traj, force, lle, 0, n_batch, *lanes)
        lle_out = lle if lyapunov else np.full(n_batch, np.nan)
        return BatchResult(y, poincare, stats, status, traj, force, lle_out, grid)


@functools.cache
def _solver_default(key: str):
    """The schema default of ``solver.<key>`` (for solver mappings built by hand)."""
    from ..config import schema_leaves

    return next(leaf["default"] for leaf in schema_leaves() if leaf["key"] == f"solver.{key}")
