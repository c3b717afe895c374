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
``_split_step``), and the six columns of the matrix with ``_rk4_tangent`` along the same
pieces, over n periods, without renormalisation.  The state is bit-identical to the
kernel's, so the map's fixed points are the brute-force sweep's period-1 points.
"""

from __future__ import annotations

from collections import OrderedDict

import numba as nb
import numpy as np

from ..dynamics import kernel
from ..dynamics.kernel import (_first_crossing, _node, _params, _regions_changed,
                               _rk4_tangent, _split_step)
from ..dynamics.parameters import SCALAR_PARAMETERS, GearModel
from ..dynamics.tables import build_tables
from ..errors import ConfigError

N_COUPLED = 6  # X_sp, Y_s, Y_p and their velocities: the state indices 0..5


@nb.njit(**kernel._JIT)
def poincare_monodromy(x0, tab, h, par, n_periods, locate):
    """Advance the coupled state x0 (6,) over ``n_periods`` mesh periods of trajectory 0
    of the tables (``tab`` (1, N, 3, Q), ``h`` (1, N), ``par`` (1, 16)); X_s, X_p start at
    rest.  Returns (x (6,), M (6, 6) = ∂x/∂x0)."""
    p = _params(par, 0)
    y = (x0[0], x0[1], x0[2], x0[3], x0[4], x0[5], 0.0, 0.0, 0.0, 0.0)
    m = np.eye(N_COUPLED)
    n_steps = h.shape[1]
    for _ in range(n_periods):
        for i in range(n_steps):
            hi = h[0, i]
            q0, qm, q1 = _node(tab, i, 0, 0), _node(tab, i, 1, 0), _node(tab, i, 2, 0)
            yn = y
            for c in range(N_COUPLED):  # the state update is the same for every column
                v = (m[0, c], m[1, c], m[2, c], m[3, c], m[4, c], m[5, c])
                yn, vn = _rk4_tangent(y, v, hi, q0, qm, q1, p)
                if locate and _regions_changed(y, yn, q0[3], q1[3], p):
                    theta = _first_crossing(y, yn, q0, q1, hi, p)
                    if theta > 0.0:
                        yn, vn = _split_step(y, v, True, theta, tab, i, hi, p, 0)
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
