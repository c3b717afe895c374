"""The gear model's Poincaré map (φ = 0, one mesh period) and its monodromy matrix.

The map acts on the coupled δ-subsystem x = (X_sp, X_sp′, Y_s, Y_s′, Y_p, Y_p′) of
eq. (37): its right-hand side does not involve the friction-direction translations
X_s, X_p (they are driven by the mesh force but do not feed back), so the orbit, its
multipliers and its bifurcations are those of this 6-dimensional map.  X_s, X_p, which
float neutrally inside their clearances, start every period at rest at the centre of
their clearances; they only decide where a step is split at their dead-zone switches.

The monodromy matrix comes from the kernel's tangent-linear equations: the compiled
driver :func:`poincare_monodromy` advances the state with the kernel's RK4 step, split at
dead-zone crossings exactly as the kernel does (``_regions_changed``, ``_first_crossing``,
``_split_step``; bit-identical, so the map's fixed points are the brute-force sweep's
period-1 points), and the six columns of the matrix with the kernel's ``_rk4_tangent``
over n periods, without renormalisation.  Across the few steps that are split at a
crossing the step's Jacobian is taken by central differences of the split step instead
(docs/continuation.md, "Monodromy matrix" says why).
"""

from __future__ import annotations

from collections import OrderedDict

import numba as nb
import numpy as np

from ..dynamics import kernel
from ..dynamics.kernel import (_first_crossing, _node, _params, _regions_changed, _rk4,
                               _rk4_tangent, _split_step)
from ..dynamics.parameters import SCALAR_PARAMETERS, GearModel
from ..dynamics.tables import build_tables
from ..errors import ConfigError

N_COUPLED = 6  # X_sp, Y_s, Y_p and their velocities: the state indices 0..5


_FD_STEP = 1e-7  # relative central-difference step across a split kernel step


@nb.njit(inline="always", **kernel._JIT)
def _kernel_step(y, tab, i, hi, p, locate):
    """One kernel step of the state alone (RK4, split at dead-zone crossings), as the
    kernel's time loop takes it."""
    q0, qm, q1 = _node(tab, i, 0, 0), _node(tab, i, 1, 0), _node(tab, i, 2, 0)
    yn = _rk4(y, hi, q0, qm, q1, p)
    if locate and _regions_changed(y, yn, q0[3], q1[3], p):
        theta = _first_crossing(y, yn, q0, q1, hi, p)
        if theta > 0.0:
            yn, _ = _split_step(y, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0), False, theta, tab, i, hi,
                                p, 0)
    return yn


@nb.njit(inline="always", **kernel._JIT)
def _shifted(y, k, d):
    """The 10-tuple y with d added to entry k (k < 6)."""
    return (y[0] + (d if k == 0 else 0.0), y[1] + (d if k == 1 else 0.0),
            y[2] + (d if k == 2 else 0.0), y[3] + (d if k == 3 else 0.0),
            y[4] + (d if k == 4 else 0.0), y[5] + (d if k == 5 else 0.0),
            y[6], y[7], y[8], y[9])


@nb.njit(**kernel._JIT)
def poincare_monodromy(x0, tab, h, par, n_periods, locate):
    """Advance the coupled state x0 (6,) over ``n_periods`` mesh periods of trajectory 0
    of the tables (``tab`` (1, N, 3, Q), ``h`` (1, N), ``par`` (1, 16)); X_s, X_p start at
    rest.  Returns (x (6,), M (6, 6) = ∂x/∂x0)."""
    p = _params(par, 0)
    y = (x0[0], x0[1], x0[2], x0[3], x0[4], x0[5], 0.0, 0.0, 0.0, 0.0)
    m = np.eye(N_COUPLED)
    jac = np.empty((N_COUPLED, N_COUPLED))
    n_steps = h.shape[1]
    for _ in range(n_periods):
        for i in range(n_steps):
            hi = h[0, i]
            q0, qm, q1 = _node(tab, i, 0, 0), _node(tab, i, 1, 0), _node(tab, i, 2, 0)
            yn = _rk4(y, hi, q0, qm, q1, p)
            split = False
            if locate and _regions_changed(y, yn, q0[3], q1[3], p):
                theta = _first_crossing(y, yn, q0, q1, hi, p)
                split = theta > 0.0
            if split:
                # the step's Jacobian by central differences of the kernel's split step:
                # its tangent is evaluated with the slope of the side the located crossing
                # lands on, which the root's error can leave on the old side
                for c in range(N_COUPLED):
                    d = _FD_STEP * (1.0 + abs(y[c]))
                    yp = _kernel_step(_shifted(y, c, d), tab, i, hi, p, locate)
                    ym = _kernel_step(_shifted(y, c, -d), tab, i, hi, p, locate)
                    for k in range(N_COUPLED):
                        jac[k, c] = (yp[k] - ym[k]) / (2.0 * d)
                m = jac @ m
                yn = _kernel_step(y, tab, i, hi, p, locate)
            else:
                for c in range(N_COUPLED):  # the kernel's tangent-linear RK4, per column
                    v = (m[0, c], m[1, c], m[2, c], m[3, c], m[4, c], m[5, c])
                    _, vn = _rk4_tangent(y, v, hi, q0, qm, q1, p)
                    for k in range(N_COUPLED):
                        m[k, c] = vn[k]
            y = yn
    x = np.empty(N_COUPLED)
    for k in range(N_COUPLED):
        x[k] = y[k]
    return x, m


class GearPoincareMap:
    """``step(x, λ) → (P(x), M)`` of the gear model for the scalar study parameter
    ``parameter`` (a key of ``SCALAR_PARAMETERS``, SI units as in the sweeps).

    The tables of the last few λ are kept (Newton and the λ-derivative revisit them)."""

    def __init__(self, model: GearModel, parameter: str, solver: dict, cache_size: int = 8):
        if parameter not in SCALAR_PARAMETERS:
            raise ConfigError(f"continuation parameter {parameter!r}: not a sweepable "
                              f"parameter (allowed: {', '.join(SCALAR_PARAMETERS)})")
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

    def __call__(self, x, lam: float, n_periods: int = 1):
        tab, h, par = self.tables(lam)
        return poincare_monodromy(np.ascontiguousarray(x, dtype=float), tab, h, par,
                                  int(n_periods), self.locate)

    def scale(self) -> float:
        """A typical size of the parameter (the arclength metric's s_λ): the displacement
        scale for the half backlash (metres), 1 for the dimensionless ones."""
        return self.model.displacement_scale if self.parameter in ("half_backlash",
                                                                    "ste_amplitude") else 1.0
