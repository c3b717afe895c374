"""The gear model's Poincaré map (φ = 0, one mesh period) and its monodromy matrix.

The map acts on the coupled δ-subsystem x = (X_sp, X_sp′, Y_s, Y_s′, Y_p, Y_p′) of
eq. (37): its right-hand side does not involve the friction-direction translations
X_s, X_p (they are driven by the mesh force but do not feed back), so the orbit, its
multipliers and its bifurcations are those of this 6-dimensional map.  X_s, X_p, which
float neutrally inside their clearances, start every period at rest at the centre of
their clearances; they only decide where a step is split at their dead-zone switches.

The monodromy matrix comes from the kernel's tangent-linear equations: the compiled
driver :func:`poincare_monodromy` advances the state and each of the six columns of the
matrix with the kernel's grid step ``_step`` (RK4, split at dead-zone crossings exactly as
the kernel's time loop; bit-identical, so the map's fixed points are the brute-force
sweep's period-1 points) over n periods, without renormalisation.
"""

from __future__ import annotations

from collections import OrderedDict

import numba as nb
import numpy as np

from ..dynamics import kernel
from ..dynamics.kernel import _params, _step
from ..dynamics.parameters import GearModel
from ..dynamics.phase_tables import Q_BACKLASH, build_tables
from ..errors import ConfigError
from ..sweepable import PARAMETERS

N_COUPLED = 6  # X_sp, Y_s, Y_p and their velocities: the state indices 0..5
# the switching functions δ − b̄_h, δ + b̄_h, Y_s ∓ b_sy, Y_p ∓ b_py: boundaries crossed
# by contact loss (drive side), back-side contact and the four support-clearance impacts
GRAZING_BOUNDARIES = ("drive_contact", "back_contact", "pinion_support_upper",
                      "pinion_support_lower", "gear_support_upper", "gear_support_lower")


@nb.njit(**kernel._JIT)
def _hermite_extremes(g0, g1, d0, d1):
    """(min, max) over s ∈ [0, 1] of the cubic Hermite p(0)=g0, p(1)=g1, p'(0)=d0,
    p'(1)=d1 (end values and the zeros of the quadratic p')."""
    lo, hi = min(g0, g1), max(g0, g1)
    a = 6.0 * g0 + 3.0 * d0 - 6.0 * g1 + 3.0 * d1
    b = -6.0 * g0 - 4.0 * d0 + 6.0 * g1 - 2.0 * d1
    c = d0
    if a != 0.0:
        disc = b * b - 4.0 * a * c
        if disc < 0.0:
            return lo, hi
        r = np.sqrt(disc)
        roots = ((-b - r) / (2.0 * a), (-b + r) / (2.0 * a))
    else:
        roots = (-c / b if b != 0.0 else -1.0, -1.0)
    for s in roots:
        if 0.0 < s < 1.0:
            s2 = s * s
            s3 = s2 * s
            v = ((2.0 * s3 - 3.0 * s2 + 1.0) * g0 + (s3 - 2.0 * s2 + s) * d0
                 + (-2.0 * s3 + 3.0 * s2) * g1 + (s3 - s2) * d1)
            lo, hi = min(lo, v), max(hi, v)
    return lo, hi


@nb.njit(inline="always", **kernel._JIT)
def _switching(y, bh, p):
    """The coupled dead zones' arguments minus/plus their half widths (δ ∓ b̄_h, Y_s ∓ b_sy,
    Y_p ∓ b_py) and their rates dδ/dτ, Y_s′, Y_p′."""
    delta = y[0] + y[2] - y[4]
    return ((delta - bh, delta + bh, y[2] - p[kernel.P_BSY], y[2] + p[kernel.P_BSY],
             y[4] - p[kernel.P_BPY], y[4] + p[kernel.P_BPY]), (y[1] + y[3] - y[5], y[3], y[5]))


@nb.njit(**kernel._JIT)
def _update_extremes(ext, ya, yb, bh_a, bh_b, hi, p):
    """Widen ext (6, 2) by the step's extremes of the switching functions (cubic Hermite
    in the step fraction; b̄_h linear across the step)."""
    ga, va = _switching(ya, bh_a, p)
    gb, vb = _switching(yb, bh_b, p)
    dbh = bh_b - bh_a
    for j in range(6):
        sign = -1.0 if j == 0 else (1.0 if j == 1 else 0.0)
        lo, hi_ = _hermite_extremes(ga[j], gb[j], hi * va[j // 2] + sign * dbh,
                                    hi * vb[j // 2] + sign * dbh)
        ext[j, 0] = min(ext[j, 0], lo)
        ext[j, 1] = max(ext[j, 1], hi_)


@nb.njit(**kernel._JIT)
def poincare_monodromy(x0, tab, h, par, n_periods, locate):
    """Advance the coupled state x0 (6,) over ``n_periods`` mesh periods of trajectory 0
    of the tables (``tab`` (1, N, 3, Q), ``h`` (1, N), ``par`` (1, 16)); X_s, X_p start at
    rest.  Returns (x (6,), M (6, 6) = ∂x/∂x0, extremes (6, 2)): the orbit's min and max of
    δ − b̄_h, δ + b̄_h, Y_s − b_sy, Y_s + b_sy, Y_p − b_py, Y_p + b_py (grazing tests)."""
    p = _params(par, 0)
    y = (x0[0], x0[1], x0[2], x0[3], x0[4], x0[5], 0.0, 0.0, 0.0, 0.0)
    m = np.eye(N_COUPLED)
    ext = np.empty((6, 2))
    ext[:, 0] = np.inf
    ext[:, 1] = -np.inf
    n_steps = h.shape[1]
    for _ in range(n_periods):
        for i in range(n_steps):
            hi = h[0, i]
            yn = y
            for c in range(N_COUPLED):  # the kernel's grid step with its tangent, per column
                v = (m[0, c], m[1, c], m[2, c], m[3, c], m[4, c], m[5, c])
                yn, vn = _step(y, v, True, locate, tab, i, hi, p, 0)
                for k in range(N_COUPLED):
                    m[k, c] = vn[k]
            _update_extremes(ext, y, yn, tab[0, i, 0, Q_BACKLASH], tab[0, i, 2, Q_BACKLASH],
                             hi, p)
            y = yn
    x = np.empty(N_COUPLED)
    for k in range(N_COUPLED):
        x[k] = y[k]
    return x, m, ext


class GearPoincareMap:
    """``step(x, λ) → (P(x), M)`` of the gear model for the scalar study parameter
    ``parameter`` (a key of ``geardyn.sweepable.PARAMETERS``, SI units as in the sweeps).

    The tables of the last few λ are kept (Newton and the λ-derivative revisit them)."""

    def __init__(self, model: GearModel, parameter: str, solver: dict, cache_size: int = 8):
        if parameter not in PARAMETERS:
            raise ConfigError(f"continuation parameter {parameter!r}: not a sweepable "
                              f"parameter; allowed: {', '.join(PARAMETERS)}")
        self.model, self.parameter = model, parameter
        self.steps = int(solver["steps_per_period"])
        self.locate = bool(solver["locate_crossings"])
        self._cache: OrderedDict = OrderedDict()
        self._size = cache_size

    def tables(self, lam: float):
        """(tab, h, par) of the model at λ, batch-shaped for the kernel."""
        key = float(lam)
        if key not in self._cache:
            m = self.model.with_scalar(self.parameter, key)
            _, h, tab = build_tables(m, self.steps)
            self._cache[key] = (np.ascontiguousarray(tab[None]), np.ascontiguousarray(h[None]),
                                np.ascontiguousarray(m.parameter_vector()[None]))
            while len(self._cache) > self._size:
                self._cache.popitem(last=False)
        return self._cache[key]

    def _run(self, x, lam, n_periods):
        tab, h, par = self.tables(lam)
        return poincare_monodromy(np.ascontiguousarray(x, dtype=float), tab, h, par,
                                  int(n_periods), self.locate)

    def __call__(self, x, lam: float, n_periods: int = 1):
        return self._run(x, lam, n_periods)[:2]

    def grazing(self, x, lam: float, n_periods: int = 1) -> dict[str, float]:
        """Grazing test functions of the orbit through x: for each boundary of the coupled
        dead zones (``GRAZING_BOUNDARIES``), the orbit's min and max of the switching
        function; a zero means the orbit touches that boundary (contact loss, back-side
        contact or a support impact begins or ends)."""
        ext = self._run(x, lam, n_periods)[2]
        return {f"{name}_{side}": float(ext[j, k]) for j, name in enumerate(GRAZING_BOUNDARIES)
                for k, side in enumerate(("min", "max"))}

    def scale(self) -> float:
        """A typical size of the parameter (the arclength metric's s_λ): the displacement
        scale for lengths (half backlash, STE amplitude), 1 for the dimensionless ones."""
        return self.model.displacement_scale if PARAMETERS[self.parameter].unit == "m" else 1.0
