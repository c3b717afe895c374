"""Compiled fixed-step RK4 kernel of eq. (37), batched over trajectories.

Design (docs/dynamics.md, "The kernel"), one module per concept:

* :mod:`.rhs` — the right-hand side, its tangent-linear equations and the RK4 step.  The
  step grid repeats every mesh period and contains every time-scheduled breakpoint, so
  the coefficients are smooth inside every step; their values at the three RK4 nodes come
  precomputed in ``tab`` (:mod:`.tables`).  The dead zones (3) are branch-free.
* :mod:`.crossing` — the dead-zone switches, the only state-dependent non-smoothness: a
  step that straddles one is redone in pieces split at the crossing, located on the cubic
  Hermite interpolant of the switching function.
* :mod:`.scalar_driver` — the time loop of one trajectory (``integrate_block``, the
  reference; ``integrate_parallel`` over blocks in threads): statistics ``S_*`` and status
  ``STATUS_*`` (their layout in :mod:`.outputs`), Poincaré samples (φ = 0), Benettin λ1,
  divergence freeze.
* :mod:`.simd` — the same loop for groups of 16, 8 or 4 trajectories in lockstep, the
  RK4 vectorised across them (``integrate_simd_block``, ``integrate_simd_parallel``),
  bit-identical to the scalar driver; its module docstring says why the layout vectorises.

Strict IEEE arithmetic (no fastmath): a trajectory's bits do not depend on its batch
position, batch size, thread count or driver.  This module is the public face: callers
import the kernel from here.
"""

from __future__ import annotations

from .crossing import (_MAX_SPLITS, _first_crossing, _hermite_root, _regions_changed,
                       _split_step, _step)
from .rhs import (_JIT, P_2ZETA, P_BPX, P_BPY, P_BSX, P_BSY, P_CPX, P_CPY, P_CSX, P_CSY,
                  P_FM, P_KPX, P_KPY, P_KSX, P_KSY, P_RP, P_RS, _axpy6, _axpy10, _deriv,
                  _force, _jv, _node, _params, _quad, _rk4, _rk4_sum, _rk4_tangent, dead_zone)
from .outputs import (N_STATS, S_F_INT, S_F_MAX, S_F_MIN, S_T_BACK, S_T_SEP, S_T_TOTAL,
                      S_X_MAX, S_X_MIN, S_X_SQ, STATUS_BOUND, STATUS_MEANINGS,
                      STATUS_NONFINITE, STATUS_OK)
from .scalar_driver import (_divergence, _freeze, allocate_outputs, integrate_block,
                            integrate_parallel)
from .simd import integrate_simd_block, integrate_simd_parallel

__all__ = [
    "N_STATS", "S_F_INT", "S_F_MAX", "S_F_MIN", "S_T_BACK", "S_T_SEP", "S_T_TOTAL",
    "S_X_MAX", "S_X_MIN", "S_X_SQ", "STATUS_BOUND", "STATUS_MEANINGS", "STATUS_NONFINITE",
    "STATUS_OK", "P_2ZETA", "P_BPX", "P_BPY", "P_BSX", "P_BSY", "P_CPX", "P_CPY", "P_CSX",
    "P_CSY", "P_FM", "P_KPX", "P_KPY", "P_KSX", "P_KSY", "P_RP", "P_RS", "allocate_outputs",
    "dead_zone", "integrate_block", "integrate_parallel", "integrate_simd_block",
    "integrate_simd_parallel",
    # the building blocks the friction-model kernel and the continuation map reuse
    "_JIT", "_MAX_SPLITS", "_axpy6", "_axpy10", "_deriv", "_divergence", "_first_crossing",
    "_force", "_freeze", "_hermite_root", "_jv", "_node", "_params",
    "_quad", "_regions_changed", "_rk4", "_rk4_sum", "_rk4_tangent", "_split_step", "_step",
]
