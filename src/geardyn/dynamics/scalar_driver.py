"""The scalar (trajectory-major) driver: the time loop of one trajectory (statistics,
Poincaré samples, Benettin λ1, divergence freeze) and the block and threaded drivers.

Each trajectory's tables ``tab[b]`` (steps × 3 nodes × quantities, ~30 kB at 256 steps)
are contiguous and its constants and 10 states live in registers (tuples) for its whole
time loop.  It is the reference the SIMD driver (:mod:`.simd`) equals bit for bit.

The loop is shared by the kernel models (eq. (37) here, the friction models of
:mod:`.friction_models`): a model is a marker instance from :func:`kernel_model` whose type
carries its constants, initial tangent vector, grid step and tangent rescaling; numba
compiles (and caches) one specialisation of the loop per model type.
"""

from __future__ import annotations

import functools
from collections import namedtuple

import numba as nb
import numpy as np
from numba.core import types
from numba.extending import overload

from .crossing import _step
from .outputs import (N_STATS, S_F_INT, S_F_MAX, S_F_MIN, S_T_BACK, S_T_SEP, S_T_TOTAL,
                      S_X_MAX, S_X_MIN, S_X_SQ, STATUS_BOUND, STATUS_NONFINITE, STATUS_OK)
from .rhs import _JIT, _force, _node, _params


def kernel_model(name, module, params, tangent0, step, normalised):
    """The marker instance of a kernel model for :func:`drive_block` / :func:`drive_parallel`.

    Its class (``name`` in ``module``, where it must be bound to that name so cached
    specialisations find it) carries the model's jitted parts, with these signatures:
    ``params(kind, par, b)`` → constants of trajectory b; ``tangent0(kind)`` → the
    initial tangent vector (a tuple; its length is the model's); ``step(kind, y, v,
    tangent, locate, tab, i, h, p, b)`` → (y, v) after grid step i; ``normalised(kind,
    v)`` → (‖v‖, v/‖v‖), written out per component (a loop over a tuple would keep the
    loop-carried v in memory).  Tables hold k̄ and b̄_h in the columns of :mod:`.tables`."""
    cls = namedtuple(name, (), module=module)
    cls.params, cls.tangent0 = staticmethod(params), staticmethod(tangent0)
    cls.step, cls.normalised = staticmethod(step), staticmethod(normalised)
    return cls


def _model_params(kind, par, b):
    raise NotImplementedError  # typed by the overload below, inside jitted code only


def _model_tangent0(kind):
    raise NotImplementedError


def _model_step(kind, y, v, tangent, locate, tab, i, h, p, b):
    raise NotImplementedError


def _model_normalised(kind, v):
    raise NotImplementedError


def _is_model(kind):
    return isinstance(kind, types.BaseNamedTuple) and hasattr(kind.instance_class, "step")


@overload(_model_params, inline="always")
def _ov_params(kind, par, b):
    if _is_model(kind):
        return kind.instance_class.params


@overload(_model_tangent0, inline="always")
def _ov_tangent0(kind):
    if _is_model(kind):
        return kind.instance_class.tangent0


@overload(_model_step, inline="always")
def _ov_step(kind, y, v, tangent, locate, tab, i, h, p, b):
    if _is_model(kind):
        return kind.instance_class.step


@overload(_model_normalised, inline="always")
def _ov_normalised(kind, v):
    if _is_model(kind):
        return kind.instance_class.normalised


@nb.njit(inline="always", **_JIT)
def _divergence(y, bound):
    """Status of a state: non-finite (any entry), beyond ``bound`` (any |entry|), or ok."""
    status = STATUS_OK
    for k in range(10):
        if not np.isfinite(y[k]):
            return STATUS_NONFINITE
        if abs(y[k]) > bound:
            status = STATUS_BOUND
    return status


@nb.njit(inline="always", **_JIT)
def _freeze(b, rec, n_record, tangent, Y, poincare, stats, lle):
    """Outputs of a diverged trajectory b at record period ``rec`` (< 0: in the transient):
    state 0 (the caller restarts the chain), this and later Poincaré points, the
    statistics (if kept) and λ1 NaN."""
    for k in range(10):
        Y[b, k] = 0.0
    for r in range(max(rec, 0), n_record):
        for k in range(10):
            poincare[b, r, k] = np.nan
    for col in range(stats.shape[1]):
        stats[b, col] = np.nan
    if tangent:
        lle[b] = np.nan


@nb.njit(inline="always", **_JIT)
def _record_section(y, b, rec, n_steps, record_traj, tab, p, poincare, traj, traj_force):
    """Record period ``rec`` begins: its Poincaré point (φ = 0) and, with ``record_traj``,
    the first trajectory point of the period."""
    for k in range(10):
        poincare[b, rec, k] = y[k]
    if record_traj:
        j = rec * n_steps
        for k in range(10):
            traj[b, j, k] = y[k]
        traj_force[b, j] = _force(y, _node(tab, 0, 0, b), p)


@nb.njit(**_JIT)
def _integrate_one(kind, Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                   bound, poincare, stats, status, traj, traj_force, lle, b):
    """The whole time loop of trajectory b of model ``kind`` (see :func:`drive_block`)."""
    n_steps = h.shape[1]
    tangent = lle.shape[0] > 0
    record_traj = traj.shape[1] > 0
    statistics = stats.shape[1] > 0
    p = _model_params(kind, par, b)
    y = (Y[b, 0], Y[b, 1], Y[b, 2], Y[b, 3], Y[b, 4], Y[b, 5], Y[b, 6], Y[b, 7], Y[b, 8], Y[b, 9])
    v = _model_tangent0(kind)
    x_min, x_max, x_sq = np.inf, -np.inf, 0.0
    f_min, f_max, f_int = np.inf, -np.inf, 0.0
    t_sep, t_back, t_total, log_growth = 0.0, 0.0, 0.0, 0.0
    status[b] = STATUS_OK
    for period in range(n_transient + n_record):
        rec = period - n_transient
        # the tangent runs from period tangent_start on; the state never depends on it
        tan = tangent and period >= tangent_start
        if rec >= 0:
            _record_section(y, b, rec, n_steps, record_traj, tab, p, poincare, traj,
                            traj_force)
        for i in range(n_steps):
            hi = h[b, i]
            y, v = _model_step(kind, y, v, tan, locate, tab, i, hi, p, b)
            if rec >= 0 and (statistics or record_traj):
                q1 = _node(tab, i, 2, b)
                delta = y[0] + y[2] - y[4]
                f = _force(y, q1, p)
                x_min = min(x_min, y[0])
                x_max = max(x_max, y[0])
                x_sq += y[0] * y[0] * hi
                f_min = min(f_min, f)
                f_max = max(f_max, f)
                f_int += f * hi
                t_total += hi
                if delta < -q1[3]:
                    t_back += hi
                elif delta <= q1[3]:
                    t_sep += hi
                if record_traj:
                    j = rec * n_steps + i + 1
                    for k in range(10):
                        traj[b, j, k] = y[k]
                    traj_force[b, j] = f
        if tan:  # renormalise once per period (Benettin)
            norm, v = _model_normalised(kind, v)
            if rec >= 0:
                log_growth += np.log(norm)
        # divergence check once per period: non-finite or beyond the bound
        status[b] = _divergence(y, bound)
        if status[b] != STATUS_OK:  # freeze: records stay NaN, the caller restarts
            _freeze(b, rec, n_record, tangent, Y, poincare, stats, lle)
            return
    for k in range(10):
        Y[b, k] = y[k]
    if statistics:
        stats[b, S_X_MIN], stats[b, S_X_MAX], stats[b, S_X_SQ] = x_min, x_max, x_sq
        stats[b, S_F_MIN], stats[b, S_F_MAX], stats[b, S_F_INT] = f_min, f_max, f_int
        stats[b, S_T_SEP], stats[b, S_T_BACK], stats[b, S_T_TOTAL] = t_sep, t_back, t_total
    if tangent:
        lle[b] = log_growth / max(n_record, 1)


@nb.njit(**_JIT)
def drive_block(kind, Y, tab, h, par, n_transient, n_record, tangent_start, locate, bound,
                poincare, stats, status, traj, traj_force, lle, b0, b1):
    """Advance trajectories b0 ≤ b < b1 of model ``kind``, one after the other, in one
    thread.

    Y : (B, 10) state, updated in place.  tab : (B, N, 3, Q) phase tables.  h : (B, N)
    step lengths in τ.  par : (B, P) constants.  poincare : (B, n_record, 10) out.
    stats : (B, N_STATS) out, or (B, 0): no statistics (their per-step cost saved; the
    states do not depend on them).  status : (B,) int8 out.  traj : (B, T, 10) with
    T = n_record·N + 1, or T = 0; traj_force : (B, T).  lle : (B,) out, or size 0: the
    largest Lyapunov exponent of the coupled δ-subsystem per mesh period over the recorded
    periods, from a tangent vector renormalised every period (Benettin) that starts (unit,
    fresh per trajectory) at period ``tangent_start`` (0 ≤ tangent_start ≤ n_transient:
    the alignment before the record; the states do not depend on it).  A diverged
    trajectory is frozen (state zeroed, NaN records) at the end of the period it
    diverged in.
    """
    for b in range(b0, b1):
        _integrate_one(kind, Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                       bound, poincare, stats, status, traj, traj_force, lle, b)


@nb.njit(parallel=True, **_JIT)
def drive_parallel(kind, Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                   bound, poincare, stats, status, traj, traj_force, lle, block):
    """:func:`drive_block` over blocks of ``block`` trajectories in parallel threads."""
    n = Y.shape[0]
    for k in nb.prange((n + block - 1) // block):
        drive_block(kind, Y, tab, h, par, n_transient, n_record, tangent_start, locate,
                    bound, poincare, stats, status, traj, traj_force, lle, k * block,
                    min(n, (k + 1) * block))


# ---- eq. (37): the default model -----------------------------------------------------

def _default_params(kind, par, b):
    return _params(par, b)


def _default_tangent0(kind):
    c = 1.0 / np.sqrt(6.0)  # unit vector of the coupled δ-subsystem
    return (c, c, c, c, c, c)


def _default_step(kind, y, v, tangent, locate, tab, i, h, p, b):
    return _step(y, v, tangent, locate, tab, i, h, p, b)


def _default_normalised(kind, v):
    norm = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2 + v[3] ** 2 + v[4] ** 2 + v[5] ** 2)
    w = 1.0 / norm
    return norm, (v[0] * w, v[1] * w, v[2] * w, v[3] * w, v[4] * w, v[5] * w)


DefaultModel = kernel_model("DefaultModel", __name__, _default_params, _default_tangent0,
                            _default_step, _default_normalised)
DEFAULT = DefaultModel()


# eq. (37): (Y, tab, h, par (B, 16), ..., b0, b1) as drive_block, and (..., block)
integrate_block = functools.partial(drive_block, DEFAULT)
integrate_parallel = functools.partial(drive_parallel, DEFAULT)


def allocate_outputs(n_batch: int, n_record: int, n_steps: int, record_trajectory: bool,
                     lyapunov: bool = False, statistics: bool = True):
    """Output arrays for :func:`integrate_block` (poincare, stats, status, traj, force, lle)."""
    t = n_record * n_steps + 1 if record_trajectory else 0
    return (np.full((n_batch, n_record, 10), np.nan),
            np.zeros((n_batch, N_STATS if statistics else 0)),
            np.zeros(n_batch, dtype=np.int8), np.zeros((n_batch, t, 10)),
            np.zeros((n_batch, t)), np.full(n_batch if lyapunov else 0, np.nan))
