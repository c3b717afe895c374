"""Isothermal line-contact EHL: a Newton full-system solver (docs/model.md#friction, paper eq. (14)-(21)).

Dimensionless form (Venner & Lubrecht, *Multilevel Methods in Lubrication*, 2000, ch. 8),
with the Hertz half-width b and pressure p_h of :mod:`geardyn.friction.hertz`:
X = x/b, P = p/p_h, H = h R/b², ρ̄ = ρ/ρ0, η̄ = η/η0,

* Reynolds (14):     d/dX(ε dP/dX) − d(ρ̄H)/dX = 0,   ε = ρ̄ H³/(η̄ λ),
                     λ = 12 u_sp η0 R² / (b³ p_h),  u_sp = (u_s + u_p)/2;
  P(X_in) = 0, P = dP/dX = 0 at the free outlet, P ≥ 0 (cavitation, a complementarity
  condition: P ≥ 0, Reynolds residual ≤ 0, their product = 0).
* Film (15)-(16):    H = H0 + X²/2 − (1/π) ∫ P(X') ln|X − X'| dX'
  (= h0 + x²/(2R) − (4/(π E')) ∫ p ln|x − s| ds with E' of eq. (24); the coefficient 1/π
  is the one for which the Hertz pressure gives a flat film, checked in the tests).
* Load balance:      ∫ P dX = π/2  (∫ p dx = w); H0 is its unknown.
* Viscosity / density: :class:`geardyn.friction.rheology.Lubricant` (Roelands, Barus or
  Cameron; Dowson–Higginson).

Discretisation: uniform grid on [X_in, X_out], second-order central differences for the
Poiseuille term with ε at mid-points (arithmetic mean), second-order upwind for the wedge
term ((3q_i − 4q_{i−1} + q_{i−2})/(2Δ), q = ρ̄H; first-order upwind as an option, the
stable choice at high load of Venner & Lubrecht), piecewise-constant pressure elements for
the elastic integral (exact kernel).

Solution: semismooth Newton on the full system (pressures and H0) with the dense
Jacobian, including the elastic coupling through H in ε and ρ̄H (Houpert & Hamrock 1986,
"Fast approach for calculating film thicknesses and pressures in EHL contacts at high
loads", J. Tribol. 108); cavitation by an active set (a node is cavitated, equation P_i = 0, when P_i ≤ 0 and
its Reynolds residual is negative; negative updates are clipped to 0).  Steps are damped
so that no nodal pressure changes by more than ``max_step`` p_h and the film stays
positive.  Converged when (i) the relative L1 pressure update is below
``pressure_tolerance``, (ii) the relative load error is below ``load_tolerance`` and
(iii) the cavitation set did not change in the last step.  A start from the Hertz profile
that fails is retried by continuation in the pressure-viscosity exponent
(ln η̄ → θ ln η̄, θ = 1/n, 2/n, …, 1).  Anything else raises
:class:`geardyn.errors.ConvergenceError` naming the operating point.

Grid: uniform; the domain follows the film (fully flooded inlet, see :func:`_domain`) and
the spacing resolves the inlet zone at high load (``inlet_cells``).

The traction (paper eq. (20)-(23)): τ(x) from Ree–Eyring with the Couette shear rate
|S_r| u_sp / h(x) (with the film-temperature correction of
:func:`geardyn.friction.rheology.eyring_shear_stress`) over the Hertz zone |x| ≤ b,
μ = ∫ τ dx / w.  Newtonian Reynolds with Eyring shear for the traction is the "first
level" of docs/model.md#friction (the pressure and film do not depend on S_r, so one solve serves every
slide-to-roll ratio).  docs/friction.md documents every choice and the verification.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import Mapping

import numpy as np

from ..errors import ConfigError, ConvergenceError
from . import hertz
from .film_fits import moes_central_dimensionless, moes_parameters
from .rheology import Lubricant, eyring_shear_stress


@dataclass(frozen=True)
class EHLSettings:
    """Grid and convergence settings (the ``friction.ehl`` config section)."""

    nodes: int = 201                 # grid nodes on the default domain
    inlet: float = 1.5               # X_in ≤ −inlet (half-widths)
    outlet: float = 1.25             # X_out ≥ outlet (half-widths)
    inlet_film_factor: float = 10.0  # X_in ≤ −(1 + factor H_c^(2/3)), H_c Moes in hR/b²
    max_nodes: int = 601             # cap of nodes (wide domains, fine inlets)
    inlet_cells: float = 12.0        # refine so that Δ ≤ H_c^(2/3)/inlet_cells (0: off)
    pressure_tolerance: float = 1.0e-8
    load_tolerance: float = 1.0e-8
    max_iterations: int = 60
    max_step: float = 0.5            # largest nodal pressure change per step (p_h)
    continuation_steps: int = 8
    wedge_scheme: str = "upwind2"    # upwind2 (second order) or upwind1

    def __post_init__(self):
        if self.nodes < 21:
            raise ConfigError(f"key 'friction.ehl.nodes': value {self.nodes!r} is not allowed; "
                              "expected at least 21")
        if self.wedge_scheme not in ("upwind1", "upwind2"):
            raise ConfigError(f"key 'friction.ehl.wedge_scheme': value {self.wedge_scheme!r} "
                              "is not allowed; expected 'upwind1' or 'upwind2'")
        if not (self.inlet > 1.0 and self.outlet > 1.0):
            raise ConfigError(f"key 'friction.ehl.inlet'/'outlet': values {self.inlet!r}, "
                              f"{self.outlet!r} are not allowed; expected both > 1 half-width")

    @classmethod
    def from_config(cls, config: Mapping) -> "EHLSettings":
        e = config["friction"].get("ehl", {})
        return cls(**{k: e[k] for k in cls.__dataclass_fields__ if k in e})

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class EHLSolution:
    """Converged line-contact solution; arrays along x (SI units)."""

    load_per_width: float        # w (N/m)
    radius: float                # R (m)
    entrainment_speed: float     # u_sp (m/s)
    reduced_modulus: float       # E' (Pa)
    lubricant: Lubricant
    hertz_half_width: float      # b (m)
    hertz_pressure: float        # p_h (Pa)
    x: np.ndarray                # m
    pressure: np.ndarray         # Pa
    film: np.ndarray             # m
    iterations: int
    converged: bool = True
    continuation: int = 0
    extra: dict = field(default_factory=dict)

    @property
    def h_central(self) -> float:
        """Film thickness at x = 0 (m)."""
        return float(np.interp(0.0, self.x, self.film))

    @property
    def h_min(self) -> float:
        """Minimum film thickness (m) (at the outlet constriction)."""
        return float(self.film.min())

    @property
    def p_max(self) -> float:
        """Maximum pressure (Pa) (the outlet spike when there is one)."""
        return float(self.pressure.max())

    def friction_coefficient(self, slide_roll) -> np.ndarray:
        """μ = ∫_{−b}^{b} τ dx / w (1) for each S_r (array or scalar), paper eq. (22)-(23).

        The shear is integrated over the Hertz zone |x| ≤ b, where the paper says the
        sliding friction is generated; outside it the film is thick and the shear small,
        and this keeps μ independent of the inlet length of the computational domain.
        """
        sr = np.atleast_1d(np.abs(np.asarray(slide_roll, dtype=float)))
        zone = (np.abs(self.x) <= self.hertz_half_width) & (self.pressure > 0.0)
        eta = self.lubricant.viscosity_at(self.pressure[zone])
        h = self.film[zone]
        tau = eyring_shear_stress(eta[None, :], sr[:, None] * self.entrainment_speed,
                                  h[None, :], self.lubricant)
        tau = np.where(sr[:, None] > 0.0, tau, 0.0)
        dx = self.x[1] - self.x[0]
        mu = tau.sum(axis=1) * dx / self.load_per_width
        return mu if np.ndim(slide_roll) else float(mu[0])

    def summary(self) -> dict:
        return {"hertz_half_width_m": self.hertz_half_width,
                "hertz_pressure_Pa": self.hertz_pressure,
                "h_central_m": self.h_central, "h_min_m": self.h_min,
                "p_max_Pa": self.p_max, "converged": self.converged,
                "iterations": self.iterations, "continuation_steps": self.continuation,
                "nodes": int(self.x.size)}


def elastic_kernel(x: np.ndarray) -> np.ndarray:
    """K_ij = ∫ over element j (width Δ, centred at X_j) of ln|X_i − s| ds (uniform grid).

    Exact for piecewise-constant pressure: K_ij = F(d + Δ/2) − F(d − Δ/2), d = X_i − X_j,
    F(t) = t ln|t| − t.  Toeplitz (depends on i − j only) and cached per grid.
    """
    return _kernel(int(x.size), float(x[1] - x[0])).copy()


@lru_cache(maxsize=16)
def _kernel(n: int, dx: float) -> np.ndarray:
    d = dx * np.arange(-(n - 1), n)
    half = 0.5 * dx

    def f(t):
        a = np.abs(t)
        return np.where(a > 0.0, t * np.log(np.where(a > 0.0, a, 1.0)) - t, 0.0)

    line = f(d + half) - f(d - half)
    idx = np.arange(n)[:, None] - np.arange(n)[None, :] + (n - 1)
    k = line[idx]
    k.setflags(write=False)
    return k


class _Problem:
    """The discrete system at one operating point (dimensionless)."""

    def __init__(self, x, lam, ph, lub: Lubricant, wedge_scheme: str = "upwind2"):
        self.x = x
        n = x.size
        # wedge-term weights on (ρ̄H)_i, (ρ̄H)_{i−1}, (ρ̄H)_{i−2}; node 1 is first order
        if wedge_scheme == "upwind2":
            self.wedge = (np.r_[1.0, np.full(n - 3, 1.5)], np.r_[-1.0, np.full(n - 3, -2.0)],
                          np.r_[0.0, np.full(n - 3, 0.5)])
        else:
            self.wedge = (np.ones(n - 2), -np.ones(n - 2), np.zeros(n - 2))
        self.dx = x[1] - x[0]
        self.k = _kernel(int(x.size), float(x[1] - x[0])) / math.pi
        self.lam = lam
        self.ph = ph
        self.lub = lub
        self.n = x.size

    def film(self, p, h0):
        return h0 + 0.5 * self.x ** 2 - self.k @ p

    def residual_and_jacobian(self, p, h0, theta):
        lub, ph, dx, k = self.lub, self.ph, self.dx, self.k
        h = self.film(p, h0)
        ln_eta, dln_eta = lub.log_viscosity_ratio(p * ph)
        rho, drho = lub.density_ratio(p * ph)
        dln_eta = dln_eta * ph * theta
        drho = drho * ph
        pos = h > 0.0
        hp = np.where(pos, h, 0.0)
        eps = rho * hp ** 3 * np.exp(-theta * ln_eta) / self.lam
        epsh = 0.5 * (eps[:-1] + eps[1:])
        i = np.arange(1, self.n - 1)
        dp = p[i + 1] - p[i]
        dm = p[i] - p[i - 1]
        a = epsh[i] * dp - epsh[i - 1] * dm
        rh = rho * h
        w0, w1, w2 = self.wedge
        im2 = np.maximum(i - 2, 0)
        res = a - dx * (w0 * rh[i] + w1 * rh[i - 1] + w2 * rh[im2])
        # Jacobian.  dε_j/dP_k = ε_j (ρ̄'/ρ̄ − θ ln η̄')_j δ_jk + a_j K_jk, a = −3ε/H, and
        # d(ρ̄H)_j/dP_k = ρ̄'_j H_j δ_jk + b_j K_jk, b = −ρ̄ (K includes the 1/π), so the
        # dense part of row i is α_i K[i+1] + β_i K[i] + γ_i K[i−1] + δ_i K[i−2].
        c3 = np.where(pos, 3.0 * eps / np.where(pos, hp, 1.0), 0.0)
        a_ = -c3
        b_ = -rho
        alpha = 0.5 * dp * a_[i + 1]
        beta = 0.5 * (dp - dm) * a_[i] - dx * w0 * b_[i]
        gamma = -0.5 * dm * a_[i - 1] - dx * w1 * b_[i - 1]
        delta = -dx * w2 * b_[im2]
        jac = alpha[:, None] * k[i + 1] + beta[:, None] * k[i] + gamma[:, None] * k[i - 1] \
            + delta[:, None] * k[im2]
        d_eps = eps * (drho / rho - dln_eta)          # diagonal of dε/dP
        d_rh = drho * h                               # diagonal of d(ρ̄H)/dP
        rows = np.arange(i.size)
        jac[rows, i + 1] += 0.5 * dp * d_eps[i + 1] + epsh[i]
        jac[rows, i] += 0.5 * (dp - dm) * d_eps[i] - dx * w0 * d_rh[i] - (epsh[i] + epsh[i - 1])
        jac[rows, i - 1] += -0.5 * dm * d_eps[i - 1] - dx * w1 * d_rh[i - 1] + epsh[i - 1]
        jac[rows, im2] += -dx * w2 * d_rh[im2]
        jac_h0 = 0.5 * dp * c3[i + 1] + 0.5 * (dp - dm) * c3[i] - 0.5 * dm * c3[i - 1] \
            - dx * (w0 * rho[i] + w1 * rho[i - 1] + w2 * rho[im2])
        return res, jac[:, 1:-1], jac_h0, h


_BLAS = None


def _single_blas_thread():
    """Context limiting BLAS/LAPACK to one thread: the dense systems are small, and a
    threaded BLAS on a shared machine (or in worker processes) only oversubscribes."""
    global _BLAS
    try:
        from threadpoolctl import ThreadpoolController
    except ImportError:  # pragma: no cover - optional dependency
        import contextlib

        return contextlib.nullcontext()
    if _BLAS is None:
        _BLAS = ThreadpoolController()
    return _BLAS.limit(limits=1, user_api="blas")


def _domain(settings: EHLSettings, h_moes_hertz: float):
    """X_in, X_out and node count for a central-film estimate H_c (in hR/b²).

    The inlet must be fully flooded: X_in = −max(inlet, 1 + f H_c^(2/3)), f =
    ``inlet_film_factor`` (about 3× the inlet distance 1 + 3.52 H_c^(2/3) beyond which
    Wedeven, Evans & Cameron (1971) found no further film increase); the outlet
    X_out = max(outlet, 1 + (f/2) H_c^(2/3)).  ``nodes`` span domains up to the reference
    length 5.5 half-widths; longer domains keep that spacing up to ``max_nodes``.
    """
    ext = h_moes_hertz ** (2.0 / 3.0)
    x_in = max(settings.inlet, 1.0 + settings.inlet_film_factor * ext)
    x_out = max(settings.outlet, 1.0 + 0.5 * settings.inlet_film_factor * ext)
    dx = 5.5 / (settings.nodes - 1)
    if settings.inlet_cells > 0:          # resolve the inlet zone of length ~ H_c^(2/3)
        dx = min(dx, ext / settings.inlet_cells)
    n = int(min(settings.max_nodes, max(settings.nodes, round((x_in + x_out) / dx) + 1)))
    return -x_in, x_out, n


def _newton(prob: _Problem, p, h0, theta, settings: EHLSettings):
    """Damped semismooth Newton; returns (p, h0, iterations, converged)."""
    n_int = prob.n - 2
    target = 0.5 * math.pi
    dx = prob.dx
    active_old = None
    for it in range(1, settings.max_iterations + 1):
        res, jac, jac_h0, _ = prob.residual_and_jacobian(p, h0, theta)
        pin = p[1:-1]
        active = (pin <= 0.0) & (res < 0.0)       # cavitated: equation P_i = 0
        big = np.zeros((n_int + 1, n_int + 1))
        rhs = np.empty(n_int + 1)
        big[:n_int, :n_int] = jac
        big[:n_int, n_int] = jac_h0
        rhs[:n_int] = -res
        ia = np.nonzero(active)[0]
        big[ia, :] = 0.0
        big[ia, ia] = 1.0
        rhs[ia] = -pin[ia]
        big[n_int, :n_int] = dx
        big[n_int, n_int] = 0.0
        rhs[n_int] = target - dx * pin.sum()
        try:
            step = np.linalg.solve(big, rhs)
        except np.linalg.LinAlgError:
            return p, h0, it, False
        dpv = step[:n_int]
        if not np.all(np.isfinite(step)):
            return p, h0, it, False
        omega = min(1.0, settings.max_step / max(np.abs(dpv).max(), 1e-300))
        # keep the film positive: H + ω δH ≥ H/4 at every node (H is linear in P, H0)
        h_old = prob.film(p, h0)
        p_trial = p.copy()
        p_trial[1:-1] = pin + dpv
        dh = prob.film(p_trial, h0 + step[n_int]) - h_old
        shrink = dh < 0.0
        if np.any(shrink):
            omega = min(omega, float(np.min(-0.75 * h_old[shrink] / dh[shrink])))
        p = p.copy()
        p[1:-1] = np.maximum(pin + omega * dpv, 0.0)
        h0 = h0 + omega * step[n_int]
        change = omega * np.abs(dpv).sum() / max(p.sum(), 1e-300)
        load_err = abs(dx * p.sum() - target) / target
        same_set = active_old is not None and np.array_equal(active, active_old)
        active_old = active
        if omega == 1.0 and change < settings.pressure_tolerance \
                and load_err < settings.load_tolerance and same_set:
            return p, h0, it, True
    return p, h0, settings.max_iterations, False


def solve_line_contact(load_per_width: float, radius: float, entrainment_speed: float,
                       lubricant: Lubricant, reduced_modulus: float,
                       settings: EHLSettings | None = None,
                       initial: EHLSolution | None = None) -> EHLSolution:
    """Solve the isothermal line-contact EHL problem at one operating point.

    Parameters
    ----------
    load_per_width : w, normal load per unit face width (N/m), > 0.
    radius : R, reduced radius of curvature (m), > 0.
    entrainment_speed : u_sp = (u_s + u_p)/2 (m/s), > 0.
    lubricant : rheology (η0, α, ρ0, τ0, models).
    reduced_modulus : E' (Pa), eq. (24).
    settings : grid and convergence settings.
    initial : a solution at a nearby operating point to start from (its dimensionless
        pressure P(X), and its film H_c scaled by the ratio of the Moes estimates);
        default: the Hertz pressure with the Moes central film.

    Raises :class:`ConvergenceError` naming the operating point if Newton (with
    continuation) does not meet the convergence criteria.
    """
    settings = settings or EHLSettings()
    u = hertz._positive("entrainment_speed", entrainment_speed)
    b = hertz.half_width(load_per_width, radius, reduced_modulus)
    ph = 2.0 * load_per_width / (math.pi * b)
    eta0 = lubricant.viscosity
    lam = 12.0 * u * eta0 * radius ** 2 / (b ** 3 * ph)
    m, l_ = moes_parameters(load_per_width, radius, u, eta0,
                            lubricant.pressure_viscosity_coefficient, reduced_modulus)
    hc_moes = moes_central_dimensionless(m, l_) * math.pi / (8.0 * m)   # in H = hR/b²
    x_in, x_out, n = _domain(settings, hc_moes)
    x = np.linspace(x_in, x_out, n)
    prob = _Problem(x, lam, ph, lubricant, settings.wedge_scheme)
    if initial is None:   # Hertz profile, widened to >= 5 cells on very coarse grids
        a = max(1.0, 5.0 * prob.dx)
        p_start = np.sqrt(np.clip(1.0 - (x / a) ** 2, 0.0, None))
        hc_start = hc_moes
    else:
        b0 = initial.hertz_half_width
        p_start = np.interp(x, initial.x / b0, initial.pressure / initial.hertz_pressure,
                            left=0.0, right=0.0)
        hc_start = (initial.h_central * initial.radius / b0 ** 2) * hc_moes \
            / initial.extra["moes_hc_dimensionless"]
    p_start[[0, -1]] = 0.0
    p_start *= 0.5 * math.pi / (prob.dx * p_start.sum())
    h0_start = hc_start + float(prob.k[np.argmin(np.abs(x))] @ p_start)

    total = 0
    with _single_blas_thread():
        p, h0, its, ok = _newton(prob, p_start, h0_start, 1.0, settings)
        total += its
        steps = 0
        if not ok:
            steps = settings.continuation_steps
            p, h0 = p_start, h0_start
            for s in range(1, steps + 1):
                p, h0, its, ok = _newton(prob, p, h0, s / steps, settings)
                total += its
                if not ok:
                    break
    if not ok:
        raise ConvergenceError(
            f"EHL line contact did not converge at w = {load_per_width:.6g} N/m, "
            f"R = {radius:.6g} m, u_sp = {u:.6g} m/s (p_h = {ph / 1e9:.4g} GPa, "
            f"M = {m:.4g}, L = {l_:.4g}) with {n} nodes after {total} Newton iterations")
    h = prob.film(p, h0)
    if np.any(h <= 0.0):
        raise ConvergenceError(
            f"EHL line contact at w = {load_per_width:.6g} N/m, R = {radius:.6g} m, "
            f"u_sp = {u:.6g} m/s: non-positive film thickness in the solution")
    scale_h = b * b / radius
    return EHLSolution(load_per_width=float(load_per_width), radius=float(radius),
                       entrainment_speed=u, reduced_modulus=float(reduced_modulus),
                       lubricant=lubricant, hertz_half_width=b, hertz_pressure=ph,
                       x=x * b, pressure=p * ph, film=h * scale_h, iterations=total,
                       continuation=steps,
                       extra={"moes_M": m, "moes_L": l_, "moes_hc_dimensionless": hc_moes})
