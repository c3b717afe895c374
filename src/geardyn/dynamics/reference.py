"""Adaptive reference solver on the same right-hand side (scipy DOP853 with events).

Independent of the fixed-step kernel in everything but the physics: the phase functions
are not read from the kernel's three-node tables but evaluated at every right-hand-side
call (:func:`geardyn.dynamics.phase_tables.phase_quantities`, with its splines cached); every
segment between time-scheduled breakpoints is integrated separately so no step crosses a
breakpoint, and every dead-zone boundary is an event at which the integration stops and
restarts, so no step crosses a kink either.  Used by the tests and the accuracy
report (docs/dynamics.md), never in production sweeps.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from .parameters import GearModel
from .phase_tables import phase_quantities


def dead_zone(x, b):
    """Eq. (3)."""
    return x - np.clip(x, -b, b)


class ReferenceSolver:
    """DOP853 integration of eq. (37) for one model (rtol 1e-11 by default)."""

    def __init__(self, model: GearModel, rtol: float = 1e-11, atol: float = 1e-11):
        self.model = model
        self.rtol, self.atol = rtol, atol
        edges = np.unique(np.concatenate([model.pair.breakpoint_phases(), [0.0, 1.0]]))
        self.edges = edges
        self.period = 2.0 * math.pi / model.omega
        self.fits = [(a, b, None) for a, b in zip(edges[:-1], edges[1:])]  # the segments
        self._cache: dict = {}
        p = model.parameter_vector()
        self.p = p
        self.clearances = (p[6], p[9], p[12], p[15])  # b_sy, b_py, b_sx, b_px

    def _q(self, seg: int, phi: float) -> np.ndarray:
        """Phase functions at φ, as the one-sided limit inside segment ``seg``."""
        a, b, _ = self.fits[seg]
        phi = min(max(phi, a + 1e-13), b - 1e-13)
        return phase_quantities(self.model, np.array([phi]), self._cache)[0]

    def rhs(self, seg: int, tau0: float):
        p = self.p

        def f(tau, y):
            k, gam, s, bh, edd = self._q(seg, (tau - tau0) / self.period)
            delta = y[0] + y[2] - y[4]
            force = k * dead_zone(delta, bh) + p[1] * (y[1] + y[3] - y[5])
            return np.array([
                y[1], p[0] - edd - (1.0 + gam) * force,
                y[3], -p[5] * y[3] - p[4] * dead_zone(y[2], p[6]) - p[2] * force,
                y[5], -p[8] * y[5] - p[7] * dead_zone(y[4], p[9]) + p[3] * force,
                y[7], -p[11] * y[7] - p[10] * dead_zone(y[6], p[12]) - p[2] * force * s,
                y[9], -p[14] * y[9] - p[13] * dead_zone(y[8], p[15]) + p[3] * force * s,
            ])
        return f

    def _events(self, seg: int, tau0: float):
        evs = []

        def mk(fun):
            fun.terminal = True
            return fun

        for sign in (-1.0, 1.0):
            evs.append(mk(lambda t, y, s=sign: y[0] + y[2] - y[4]
                          + s * self._q(seg, (t - tau0) / self.period)[3]))
        for ix, b in zip((2, 4, 6, 8), self.clearances):
            if b > 0:
                for sign in (-1.0, 1.0):
                    evs.append(mk(lambda t, y, i=ix, s=sign, bb=b: y[i] + s * bb))
        return evs

    def advance_period(self, y: np.ndarray, tau_start: float = 0.0,
                       record: list | None = None) -> np.ndarray:
        """Integrate one mesh period from phase 0; optionally append (τ, y) samples."""
        y = np.asarray(y, float).copy()
        for seg, (a, b, _) in enumerate(self.fits):
            t0 = tau_start + a * self.period
            t1 = tau_start + b * self.period
            f = self.rhs(seg, tau_start)
            evs = self._events(seg, tau_start)
            t = t0
            masked = None
            while t < t1 - 1e-15 * self.period:
                active = [e for i, e in enumerate(evs) if i != masked]
                sol = solve_ivp(f, (t, t1), y, method="DOP853", rtol=self.rtol,
                                atol=self.atol, events=active, dense_output=False)
                if not sol.success:
                    raise RuntimeError(f"reference solver failed: {sol.message}")
                y = sol.y[:, -1]
                if record is not None:
                    record.extend(zip(sol.t, sol.y.T))
                if sol.status == 1:  # stopped at an event: restart there, mask that one
                    hit = [i for i, te in enumerate(sol.t_events) if te.size]
                    t = float(sol.t[-1])
                    idx = [i for i in range(len(evs)) if i != masked]
                    masked = idx[hit[0]]
                else:
                    t = t1
        return y

    def poincare(self, y0: np.ndarray, n_periods: int) -> np.ndarray:
        """States at the start of each of ``n_periods`` periods after y0 (y0 excluded)."""
        out = np.empty((n_periods, 10))
        y = np.asarray(y0, float)
        for n in range(n_periods):
            y = self.advance_period(y, n * self.period)
            out[n] = y
        return out
