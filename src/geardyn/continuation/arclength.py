"""Pseudo-arclength continuation of period-n orbits in a scalar parameter λ.

Unknowns u = (x, λ/s_λ) (``parameter_scale`` s_λ makes λ commensurate with the state in
the arclength metric).  F(u) = Pⁿ(x, λ) − x; its Jacobian [Mₙ − I, s_λ ∂Pⁿ/∂λ] has a
one-dimensional null space along the branch, the tangent t (Keller 1977; Allgower &
Georg, *Numerical Continuation Methods*, 1990, §2).  Each step predicts u + Δs t and
corrects by Newton on {F(u) = 0, t·(u − u_pred) = 0}, so folds in λ pass smoothly.
Steps adapt to the Newton count and to the turn of the tangent (a guard against jumping
to a neighbouring branch).  Between consecutive points a sign change of a test function
(:mod:`.floquet`) is located by Brent's method on the arclength s ↦ ψ(u(s)), each
evaluation a corrected point; so are zeros of optional ``monitors`` (grazing test
functions of the orbit, reported as kind ``grazing`` with the monitor's name).  A
period-doubling point seeds the period-2n branch (:func:`switch_period_doubling`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.optimize

from ..errors import ConvergenceError
from .floquet import (FOLD, KINDS, NEIMARK_SACKER, PERIOD_DOUBLING, bifurcation_functions,
                      critical_vector, is_neimark_sacker, multipliers)
from .shooting import MapStep, Orbit, iterate, parameter_derivative

GRAZING = "grazing"
ALL_KINDS = KINDS + (GRAZING,)


@dataclass
class Bifurcation:
    """A located bifurcation point of a branch (between points ``index``−1 and ``index``)."""

    kind: str
    parameter: float
    point: np.ndarray
    multipliers: np.ndarray
    period: int
    index: int
    monodromy: np.ndarray = field(repr=False)
    boundary: str = ""   # the monitor's name, for kind ``grazing``


@dataclass
class Branch:
    """A continued branch of period-n orbits, in continuation order."""

    period: int
    parameter: np.ndarray      # (K,)
    points: np.ndarray         # (K, d) section points
    multipliers: np.ndarray    # (K, d) complex, by decreasing modulus
    bifurcations: list
    stop_reason: str

    @property
    def stable(self) -> np.ndarray:
        return np.max(np.abs(self.multipliers), axis=1) < 1.0


class Continuation:
    """Continuation of the period-``period`` orbits of ``step`` (see :mod:`.shooting`).

    tol: Newton tolerance on |F|∞ (relative to 1 + |x|∞); parameter_scale: s_λ;
    monitors: ``monitors(x, λ, period) → {name: value}``, further test functions."""

    def __init__(self, step: MapStep, period: int = 1, parameter_scale: float = 1.0,
                 tol: float = 1e-10, max_newton: int = 8, monitors=None):
        self.step, self.period = step, int(period)
        self.scale, self.tol, self.max_newton = float(parameter_scale), tol, max_newton
        self.monitors = monitors

    def _psi(self, u, m) -> dict[str, float]:
        """The Floquet test functions of M and the monitors at u."""
        psi = bifurcation_functions(m)
        if self.monitors is not None:
            psi.update(self.monitors(u[:-1], self._lam(u), self.period))
        return psi

    # -- u = (x, λ/s_λ) -------------------------------------------------------------
    def _lam(self, u):
        return float(u[-1] * self.scale)

    def _system(self, u):
        """F(u), its Jacobian (d × d+1) and the monodromy matrix."""
        x, lam = u[:-1], self._lam(u)
        px, m = iterate(self.step, x, lam, self.period)
        dl = parameter_derivative(self.step, x, lam, self.period, self.scale) * self.scale
        jac = np.hstack([m - np.eye(x.size), dl[:, None]])
        return px - x, jac, m

    @staticmethod
    def _tangent(jac, previous):
        """Unit null vector of ``jac`` with positive projection on ``previous``."""
        a = np.vstack([jac, previous])
        rhs = np.zeros(a.shape[0]); rhs[-1] = 1.0
        t = scipy.linalg.solve(a, rhs)
        return t / np.linalg.norm(t)

    def correct(self, u_pred, t):
        """Newton on {F(u) = 0, t·(u − u_pred) = 0}; returns (u, jac, M, iterations)."""
        u = np.array(u_pred, dtype=float)
        for it in range(1, self.max_newton + 1):
            g, jac, m = self._system(u)
            if not np.all(np.isfinite(g)):
                break
            du = scipy.linalg.solve(np.vstack([jac, t]),
                                    -np.append(g, np.dot(t, u - u_pred)))
            u = u + du
            if (np.max(np.abs(g)) <= self.tol * (1.0 + np.max(np.abs(u[:-1])))
                    and np.max(np.abs(du)) <= 1e3 * self.tol * (1.0 + np.max(np.abs(u)))):
                g, jac, m = self._system(u)
                return u, jac, m, it
        raise ConvergenceError(f"continuation corrector of the period-{self.period} branch "
                               f"near parameter {self._lam(u_pred)!r}: no convergence in "
                               f"{self.max_newton} Newton steps")

    # -- the branch ---------------------------------------------------------------------
    def run(self, start: Orbit, bounds: tuple[float, float], ds: float = 0.02,
            ds_min: float = 1e-5, ds_max: float = 0.1, max_points: int = 400,
            direction: float = 1.0, orient=None, collapse_period: int | None = None,
            max_parameter_step: float = np.inf) -> Branch:
        """Continue from ``start`` (an orbit of this period) while λ stays in ``bounds``.

        The first step goes towards increasing λ if ``direction`` > 0, or along the
        (d+1)-vector ``orient`` (scaled u coordinates) if given.  ``collapse_period`` m
        (a divisor of the period): stop before the orbit, having grown away from it, passes
        through a period-m orbit (Pᵐ(x) − x reverses direction): a period doubling of the
        period-m branch, where a doubled branch ends (else it would run on along its twin,
        the same orbit shifted by m periods).  A branch that returns to its start closes."""
        lo, hi = sorted(float(b) for b in bounds)
        u = np.append(start.point, start.parameter / self.scale)
        u_start = u.copy()
        _, jac, m = self._system(u)
        if orient is None:
            orient = np.zeros(u.size); orient[-1] = np.sign(direction) or 1.0
        t = self._tangent(jac, orient)
        lams, pts, mus, bifs = [start.parameter], [start.point.copy()], [multipliers(m)], []
        psi = self._psi(u, m)
        reason = "max_points"
        if collapse_period:
            d = self._offset(u, collapse_period)
            r0 = grown = float(np.max(np.abs(d)))
        while len(lams) < max_points:
            ds = min(ds, max_parameter_step / (self.scale * abs(t[-1]) + 1e-300))
            try:
                u_new, jac_new, m_new, its = self.correct(u + ds * t, t)
                t_new = self._tangent(jac_new, t)
                ok = np.dot(t_new, t) > 0.95
            except (ConvergenceError, np.linalg.LinAlgError):
                ok = False
            if not ok:
                ds *= 0.5
                if ds < ds_min:
                    reason = "step_below_minimum"
                    break
                continue
            if not lo <= self._lam(u_new) <= hi:
                reason = "parameter_bounds"
                break
            psi_new = self._psi(u_new, m_new)
            if collapse_period:
                d_new = self._offset(u_new, collapse_period)
                if grown > 2.0 * r0 and np.dot(d_new, d) < 0.0:
                    reason = f"collapsed_to_period_{collapse_period}"
                    break
                d, grown = d_new, max(grown, float(np.max(np.abs(d_new))))
            for kind in psi:
                if psi[kind] * psi_new[kind] < 0.0:
                    b = self._locate(kind, u, t, u_new, len(lams))
                    if b is not None:
                        bifs.append(b)
            u, t, m, psi = u_new, t_new, m_new, psi_new
            lams.append(self._lam(u)); pts.append(u[:-1].copy()); mus.append(multipliers(m))
            if len(lams) > 3 and np.linalg.norm(u - u_start) < 0.5 * ds:
                reason = "closed_loop"
                break
            ds = min(ds * 1.5, ds_max) if its <= 3 else (ds / 1.5 if its >= 6 else ds)
        return Branch(self.period, np.array(lams), np.array(pts), np.array(mus), bifs, reason)

    def _offset(self, u, m: int) -> np.ndarray:
        """Pᵐ(x) − x at the point u: how far its orbit is from a period-m one."""
        return iterate(self.step, u[:-1], self._lam(u), m)[0] - u[:-1]

    def _locate(self, kind, u_a, t_a, u_b, index):
        """Zero of ψ_kind on the arclength between two branch points (Brent)."""
        cache = {}

        def point(s):
            if s not in cache:
                u, _, m, _ = self.correct(u_a + s * t_a, t_a)
                cache[s] = (u, m)
            return cache[s]

        def psi(s):
            return self._psi(*point(s))[kind]

        s_b = float(np.dot(t_a, u_b - u_a))
        try:
            s = scipy.optimize.brentq(psi, 0.0, s_b, xtol=1e-12 * (1 + abs(s_b)), rtol=1e-13)
        except ValueError:  # the corrected end points did not bracket (a rounding sign)
            return None
        u, m = point(s)
        if kind == NEIMARK_SACKER and not is_neimark_sacker(m):
            return None
        if kind in KINDS:
            return Bifurcation(kind, self._lam(u), u[:-1].copy(), multipliers(m), self.period,
                               index, m)
        return Bifurcation(GRAZING, self._lam(u), u[:-1].copy(), multipliers(m), self.period,
                           index, m, boundary=kind)


def switch_period_doubling(step: MapStep, bif: Bifurcation, amplitude: float,
                           parameter_scale: float = 1.0, tol: float = 1e-10) -> tuple[Orbit, np.ndarray]:
    """The period-2n orbit born at a period-doubling point, ``amplitude`` away from it
    along the critical eigenvector e (μ = −1), and the direction away from the point.

    At the flip the doubled branch leaves the period-n one tangentially to (e, 0) (a
    pitchfork of P²ⁿ), so Newton on {P²ⁿ(x, λ) − x = 0, e·(x − x_PD) = amplitude} finds it."""
    if bif.kind != PERIOD_DOUBLING:
        raise ValueError(f"branch switching needs a period_doubling point, got {bif.kind!r}")
    cont = Continuation(step, 2 * bif.period, parameter_scale, tol)
    e = critical_vector(bif.monodromy, -1.0)
    t = np.append(e, 0.0)
    u_pd = np.append(bif.point, bif.parameter / parameter_scale)
    u, _, m, its = cont.correct(u_pd + amplitude * t, t)
    res = float(np.max(np.abs(iterate(step, u[:-1], u[-1] * parameter_scale, 2 * bif.period)[0]
                              - u[:-1])))
    orbit = Orbit(u[:-1].copy(), float(u[-1] * parameter_scale), 2 * bif.period, m, its, res)
    return orbit, t


__all__ = ["Bifurcation", "Branch", "Continuation", "switch_period_doubling", "FOLD",
           "PERIOD_DOUBLING", "NEIMARK_SACKER", "GRAZING"]
