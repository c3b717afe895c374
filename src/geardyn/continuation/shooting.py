"""Newton shooting for period-n orbits of a Poincaré map P(x, λ).

A map is given as ``step(x, λ) → (P(x, λ), ∂P/∂x)``: one section-to-section return (one
forcing or mesh period) and its monodromy matrix.  A period-n orbit is a root of
G(x) = Pⁿ(x, λ) − x; Newton's correction solves (Mₙ − I) Δx = −G with the monodromy
matrix of the n returns Mₙ = ∂Pⁿ/∂x (chain rule over the n returns).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy.linalg

from ..errors import ConvergenceError

MapStep = Callable[[np.ndarray, float], tuple[np.ndarray, np.ndarray]]


def iterate(step: MapStep, x, lam: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Pⁿ(x, λ) and its monodromy matrix Mₙ = ∂Pⁿ/∂x (product of the n Jacobians)."""
    x = np.asarray(x, dtype=float)
    m = np.eye(x.size)
    for _ in range(n):
        x, j = step(x, lam)
        m = j @ m
    return x, m


def parameter_derivative(step: MapStep, x, lam: float, n: int, scale: float) -> np.ndarray:
    """∂Pⁿ/∂λ by central differences with step 1e-6·scale (the tangent equations give
    only the state derivatives; the parameter enters the tables, not the state)."""
    eps = 1e-6 * scale
    return (iterate(step, x, lam + eps, n)[0] - iterate(step, x, lam - eps, n)[0]) / (2 * eps)


@dataclass
class Orbit:
    """A period-n orbit: its section point, parameter, monodromy matrix and multipliers."""

    point: np.ndarray
    parameter: float
    period: int
    monodromy: np.ndarray
    iterations: int
    residual: float

    @property
    def multipliers(self) -> np.ndarray:
        from .floquet import multipliers

        return multipliers(self.monodromy)

    @property
    def stable(self) -> bool:
        return bool(np.max(np.abs(self.multipliers)) < 1.0)


def shoot(step: MapStep, x0, lam: float, period: int = 1, tol: float = 1e-11,
          max_iter: int = 40) -> Orbit:
    """Newton's method on Pⁿ(x, λ) − x = 0 from x0; converged when the max-norm of the
    residual is ≤ tol·(1 + |x|∞).  Raises ConvergenceError naming λ and the residual."""
    x = np.asarray(x0, dtype=float).copy()
    eye = np.eye(x.size)
    res = np.inf
    for it in range(max_iter + 1):
        px, m = iterate(step, x, lam, period)
        g = px - x
        res = float(np.max(np.abs(g)))
        if not np.isfinite(res):
            break
        if res <= tol * (1.0 + np.max(np.abs(x))):
            return Orbit(x, float(lam), period, m, it, res)
        x = x + scipy.linalg.solve(m - eye, -g)
    raise ConvergenceError(f"shooting for the period-{period} orbit at parameter {lam!r}: "
                           f"no convergence in {max_iter} Newton steps (residual {res:.3g}, "
                           f"allowed ≤ {tol:g})")
