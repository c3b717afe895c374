"""Lyapunov exponents from tangent vectors propagated with the flow (Benettin et al.).

References: G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, Meccanica 15 (1980)
9–20 and 21–30 (renormalised tangent vectors, Gram–Schmidt/QR for the spectrum);
A. Wolf et al., Physica D 16 (1985) 285–317; K. Geist, U. Parlitz, W. Lauterborn,
Prog. Theor. Phys. 83 (1990) 875–893 (QR method).

The routines are generic: the caller supplies ``step(x, v) -> (x_new, v_new)``, which
advances the state ``x`` over one renormalisation interval T *and* the tangent vector(s)
``v`` with the variational equations  v' = J(x(t), t) v  integrated by the same scheme
(for a fixed-step kernel: the exact tangent-linear of the discrete map, so the exponent
is that of the computed map).  ``v`` is a 1-D vector for :func:`largest_lyapunov` and an
(n_states, m) matrix of m vectors for :func:`lyapunov_spectrum`.

* Largest exponent (docs/model.md#analysis):  λ1 = (1 / (K T)) Σ_k ln ‖v_k‖, with v renormalised to 1
  after every interval.
* Spectrum: V_k = Q_k R_k (QR), λ_i = (1 / (K T)) Σ_k ln |R_k,ii|, V ← Q.  The sum of all
  n exponents is the time average of the divergence tr J (Liouville), the "sum rule"
  the tests check.

Units: 1/(unit of T).  For the gear model, with T one mesh period in dimensionless time
2π/Ω, λ is per unit τ; multiply by 2π/Ω for the exponent per mesh period (Poincaré map).
The gear flow needs no saltation correction; see docs/analysis.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import IntegrationError

Step = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class LyapunovResult:
    """Exponents (1/unit of time), running estimates, a batch-means standard error and
    the final state (on the attractor, for continuation)."""

    exponents: np.ndarray
    history: np.ndarray
    stderr: np.ndarray
    time: float
    state: np.ndarray
    states: np.ndarray | None = None

    @property
    def largest(self) -> float:
        return float(self.exponents[0])


def exponent_statistics(log_growth, interval: float, n_batches: int = 10):
    """Exponent(s), running estimates and batch-means standard error from the per-interval
    log growth factors ``ln ‖v_k‖`` (shape (K,) or (K, m)), T = ``interval``.

    The lead's kernel may accumulate ``ln ‖v_k‖`` itself (inside numba) and call this.
    The standard error is std(batch means)/sqrt(n_batches − 1) over ``n_batches`` equal
    consecutive batches (NaN if fewer than two batches fit).
    """
    g = np.asarray(log_growth, dtype=float)
    if g.ndim == 1:
        g = g[:, None]
    if not (interval > 0):
        raise ValueError(f"interval must be > 0; got {interval!r}")
    k = g.shape[0]
    if k == 0:
        raise ValueError("log_growth is empty: at least one interval is needed")
    history = np.cumsum(g, axis=0) / (interval * np.arange(1, k + 1)[:, None])
    exponents = history[-1].copy()
    nb = min(n_batches, k)
    if nb >= 2:
        size = k // nb
        batches = g[: nb * size].reshape(nb, size, -1).sum(axis=1) / (size * interval)
        stderr = batches.std(axis=0, ddof=1) / np.sqrt(nb)
    else:
        stderr = np.full(g.shape[1], np.nan)
    return exponents, history, stderr


def _check(x, v, k):
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(v))):
        raise IntegrationError(f"Lyapunov propagation produced non-finite state or tangent "
                               f"vector at interval {k}")


def largest_lyapunov(step: Step, x0, *, interval: float, n_intervals: int,
                     n_transient: int = 0, v0=None, seed: int = 0,
                     n_batches: int = 10, record: bool = False) -> LyapunovResult:
    """Largest Lyapunov exponent by Benettin's renormalised tangent vector.

    Parameters
    ----------
    step : ``(x, v) -> (x, v)`` over one interval T (state and variational equations).
    x0 : initial state (n,).
    interval : T, the renormalisation interval (unit of time of the flow; 1 for a map).
    n_intervals : K intervals averaged (1).
    n_transient : intervals propagated (with renormalisation) before averaging starts, to
        reach the attractor and align v with the most expanding direction (1).
    v0 : initial tangent vector; default a seeded random unit vector.
    record : keep the state after each averaged interval in ``states`` (K, n): with T
        the forcing period these are the Poincaré points of the same run.
    """
    x = np.array(x0, dtype=float)
    v = (np.random.default_rng(seed).standard_normal(x.size) if v0 is None
         else np.array(v0, dtype=float).ravel())
    v /= np.linalg.norm(v)
    growth = np.empty(n_intervals)
    states = np.empty((n_intervals, x.size)) if record else None
    for k in range(-n_transient, n_intervals):
        x, v = step(x, v)
        _check(x, v, k)
        norm = float(np.linalg.norm(v))
        if norm == 0.0:
            raise IntegrationError(f"tangent vector collapsed to zero at interval {k}")
        v = v / norm
        if k >= 0:
            growth[k] = np.log(norm)
            if record:
                states[k] = x
    exps, hist, err = exponent_statistics(growth, interval, n_batches)
    return LyapunovResult(exps, hist[:, 0], err, interval * n_intervals, x, states)


def lyapunov_spectrum(step: Step, x0, *, interval: float, n_intervals: int,
                      n_exponents: int | None = None, n_transient: int = 0,
                      seed: int = 0, n_batches: int = 10) -> LyapunovResult:
    """The ``n_exponents`` largest Lyapunov exponents by repeated QR (Gram–Schmidt)
    re-orthonormalisation of a set of tangent vectors every interval T.

    ``step(x, V)`` receives V of shape (n, m) and returns the propagated (x, V).  The sum
    of all n exponents equals the time average of tr J (sum rule).
    """
    x = np.array(x0, dtype=float)
    n = x.size
    m = n if n_exponents is None else int(n_exponents)
    if not 1 <= m <= n:
        raise ValueError(f"n_exponents must be in [1, {n}]; got {n_exponents!r}")
    q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((n, m)))
    growth = np.empty((n_intervals, m))
    for k in range(-n_transient, n_intervals):
        x, v = step(x, q)
        _check(x, v, k)
        q, r = np.linalg.qr(v)
        d = np.diag(r)
        if np.any(d == 0.0):
            raise IntegrationError(f"tangent vectors became linearly dependent at interval {k}")
        q = q * np.sign(d)        # keep Q continuous (positive diagonal of R)
        if k >= 0:
            growth[k] = np.log(np.abs(d))
    exps, hist, err = exponent_statistics(growth, interval, n_batches)
    return LyapunovResult(exps, hist, err, interval * n_intervals, x)
