"""Reference systems with known chaos indicators, used to validate the analysis tools.

* Lorenz (1963), σ = 10, ρ = 28, β = 8/3: Lyapunov spectrum ≈ (0.9056, 0, −14.5723)
  (J. C. Sprott, *Chaos and Time-Series Analysis*, Oxford 2003, Table A.1; also
  Viswanath 1998), sum = −(σ + 1 + β) = −13.6667 exactly, since div f = −(σ + 1 + β).
* Logistic map x → r x (1 − x), r = 4: λ = ln 2 (conjugate to the tent map; e.g.
  Ott, *Chaos in Dynamical Systems*, 2nd ed. 2002, §2.3).
* Chirikov standard map p' = p + K sin θ, θ' = θ + p': regular (KAM tori) for K = 0.5
  below K_c ≈ 0.9716, widespread chaos at K = 6 (Chirikov 1979; GM09 use it for the
  0–1 test).

The Lorenz integrator is a numba fixed-step RK4 of the state and the variational
equations V' = J(x) V together (so the tangent vectors follow the same discrete scheme
as the state, like the gear kernel's tangent-linear propagation).
"""

from __future__ import annotations

import numba
import numpy as np

LORENZ_PARAMETERS = (10.0, 28.0, 8.0 / 3.0)
LORENZ_SPECTRUM = (0.9056, 0.0, -14.5723)   # Sprott (2003), Table A.1
LORENZ_SUM = -(10.0 + 1.0 + 8.0 / 3.0)      # tr J, exact


@numba.njit(cache=True)
def _lorenz_rhs(x, sigma, rho, beta, out):
    out[0] = sigma * (x[1] - x[0])
    out[1] = x[0] * (rho - x[2]) - x[1]
    out[2] = x[0] * x[1] - beta * x[2]


@numba.njit(cache=True)
def _lorenz_jv(x, v, sigma, rho, beta, out):
    # J = [[-σ, σ, 0], [ρ - z, -1, -x], [y, x, -β]], applied to each column of v
    for c in range(v.shape[1]):
        out[0, c] = sigma * (v[1, c] - v[0, c])
        out[1, c] = (rho - x[2]) * v[0, c] - v[1, c] - x[0] * v[2, c]
        out[2, c] = x[1] * v[0, c] + x[0] * v[1, c] - beta * v[2, c]


@numba.njit(cache=True)
def lorenz_rk4(x0, v0, dt, n_steps, sigma, rho, beta):
    """RK4 of the Lorenz state x (3,) and tangent vectors v (3, m) over n_steps × dt.
    Pass v0 of shape (3, 0) for the plain flow.  Returns copies (x, v)."""
    x = x0.copy()
    v = v0.copy()
    m = v.shape[1]
    k1 = np.empty(3); k2 = np.empty(3); k3 = np.empty(3); k4 = np.empty(3); xt = np.empty(3)
    l1 = np.empty((3, m)); l2 = np.empty((3, m)); l3 = np.empty((3, m)); l4 = np.empty((3, m))
    vt = np.empty((3, m))
    for _ in range(n_steps):
        _lorenz_rhs(x, sigma, rho, beta, k1)
        _lorenz_jv(x, v, sigma, rho, beta, l1)
        for i in range(3):
            xt[i] = x[i] + 0.5 * dt * k1[i]
            for c in range(m):
                vt[i, c] = v[i, c] + 0.5 * dt * l1[i, c]
        _lorenz_jv(xt, vt, sigma, rho, beta, l2)
        _lorenz_rhs(xt, sigma, rho, beta, k2)
        for i in range(3):
            xt[i] = x[i] + 0.5 * dt * k2[i]
            for c in range(m):
                vt[i, c] = v[i, c] + 0.5 * dt * l2[i, c]
        _lorenz_jv(xt, vt, sigma, rho, beta, l3)
        _lorenz_rhs(xt, sigma, rho, beta, k3)
        for i in range(3):
            xt[i] = x[i] + dt * k3[i]
            for c in range(m):
                vt[i, c] = v[i, c] + dt * l3[i, c]
        _lorenz_jv(xt, vt, sigma, rho, beta, l4)
        _lorenz_rhs(xt, sigma, rho, beta, k4)
        for i in range(3):
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            for c in range(m):
                v[i, c] += dt / 6.0 * (l1[i, c] + 2.0 * l2[i, c] + 2.0 * l3[i, c] + l4[i, c])
    return x, v


def lorenz_step(interval: float = 1.0, dt: float = 0.01, parameters=LORENZ_PARAMETERS):
    """A ``step(x, v)`` for :mod:`geardyn.analysis.lyapunov`: RK4 over ``interval`` (time
    units of the Lorenz system) with ``round(interval/dt)`` steps; v is (3,) or (3, m)."""
    n = int(round(interval / dt))
    h = interval / n
    sigma, rho, beta = parameters

    def step(x, v):
        vv = v.reshape(3, -1)
        xn, vn = lorenz_rk4(np.ascontiguousarray(x, dtype=float),
                            np.ascontiguousarray(vv, dtype=float), h, n, sigma, rho, beta)
        return xn, vn.reshape(v.shape)

    return step


def logistic_step(r: float = 4.0):
    """Map step for the logistic map and its derivative: x → r x (1 − x), v → r (1 − 2x) v."""

    def step(x, v):
        return r * x * (1.0 - x), r * (1.0 - 2.0 * x) * v

    return step


def standard_map_orbit(k: float, theta0: float, p0: float, n: int) -> np.ndarray:
    """Orbit (n, 2) of (θ mod 2π, p) of the Chirikov standard map with kick strength k."""
    out = np.empty((n, 2))
    theta, p = float(theta0), float(p0)
    for i in range(n):
        p = p + k * np.sin(theta)
        theta = (theta + p) % (2.0 * np.pi)
        out[i] = theta, p
    return out


def logistic_orbit(r: float, x0: float, n: int, n_transient: int = 1000) -> np.ndarray:
    """n iterates of the logistic map after ``n_transient`` discarded ones."""
    x = float(x0)
    for _ in range(n_transient):
        x = r * x * (1.0 - x)
    out = np.empty(n)
    for i in range(n):
        x = r * x * (1.0 - x)
        out[i] = x
    return out


# --- Single-DOF gear pair with backlash (Kahraman & Singh, J. Sound Vib. 142 (1990)
# 49–75; the reduced form of docs/model.md#dynamics without supports):
#     x'' + 2 ζ x' + k(τ) f(x, b) = F_m + F_a Ω² cos(Ω τ),   k(τ) = 1 + κ cos(Ω τ),
# f the dead zone (docs/model.md#dynamics eq. (3)).  The force is continuous in x (only its slope
# jumps at |x| = b) and the forcing is time-scheduled: the case for which docs/analysis.md
# argues that the saltation matrix is the identity, checked in the tests by comparing
# the tangent-vector exponent with a two-trajectory (finite-difference) estimate.

@numba.njit(cache=True)
def _dz(x, b):
    if x > b:
        return x - b, 1.0
    if x < -b:
        return x + b, 1.0
    return 0.0, 0.0


@numba.njit(cache=True)
def _osc_rhs(t, y, v, p, dy, dv):
    zeta, fm, fa, kappa, b, omega = p[0], p[1], p[2], p[3], p[4], p[5]
    k = 1.0 + kappa * np.cos(omega * t)
    f, slope = _dz(y[0], b)
    dy[0] = y[1]
    dy[1] = fm + fa * omega * omega * np.cos(omega * t) - 2.0 * zeta * y[1] - k * f
    for c in range(v.shape[1]):
        dv[0, c] = v[1, c]
        dv[1, c] = -k * slope * v[0, c] - 2.0 * zeta * v[1, c]


@numba.njit(cache=True)
def forced_rk4(rhs, t0, y0, v0, n_periods, steps_per_period, params):
    """RK4 of a forced system y' = f(t, y) with tangent vectors v' = J(t, y) v (v of shape
    (n, m)) over ``n_periods`` forcing periods 2π/Ω from time t0; Ω = params[-1] and
    ``rhs(t, y, v, params, dy, dv)`` fills f and J v.  Returns (t, y, v).  The grid is
    synchronous with the forcing period (the Poincaré section t = 0 mod 2π/Ω falls on it)."""
    omega = params[params.shape[0] - 1]
    h = 2.0 * np.pi / omega / steps_per_period
    n = y0.shape[0]
    y = y0.copy(); v = v0.copy(); m = v.shape[1]
    k1 = np.empty(n); k2 = np.empty(n); k3 = np.empty(n); k4 = np.empty(n); yt = np.empty(n)
    l1 = np.empty((n, m)); l2 = np.empty((n, m)); l3 = np.empty((n, m)); l4 = np.empty((n, m))
    vt = np.empty((n, m))
    n_total = n_periods * steps_per_period
    for s in range(n_total):
        t = t0 + s * h
        rhs(t, y, v, params, k1, l1)
        for i in range(n):
            yt[i] = y[i] + 0.5 * h * k1[i]
            for c in range(m):
                vt[i, c] = v[i, c] + 0.5 * h * l1[i, c]
        rhs(t + 0.5 * h, yt, vt, params, k2, l2)
        for i in range(n):
            yt[i] = y[i] + 0.5 * h * k2[i]
            for c in range(m):
                vt[i, c] = v[i, c] + 0.5 * h * l2[i, c]
        rhs(t + 0.5 * h, yt, vt, params, k3, l3)
        for i in range(n):
            yt[i] = y[i] + h * k3[i]
            for c in range(m):
                vt[i, c] = v[i, c] + h * l3[i, c]
        rhs(t + h, yt, vt, params, k4, l4)
        for i in range(n):
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            for c in range(m):
                v[i, c] += h / 6.0 * (l1[i, c] + 2.0 * l2[i, c] + 2.0 * l3[i, c] + l4[i, c])
    return t0 + n_total * h, y, v


def dead_zone_oscillator_rk4(t0, y0, v0, n_periods, steps_per_period, params):
    """:func:`forced_rk4` of the 1-DOF backlash oscillator (state (x, x'), tangent vectors
    v (2, m)); params = (ζ, F_m, F_a, κ, b, Ω).  Returns (t, y, v)."""
    return forced_rk4(_osc_rhs, t0, y0, v0, n_periods, steps_per_period, params)


# --- Forced Duffing oscillator  x'' + δ x' + α x + β x³ = γ cos(ω t)  (e.g. Nayfeh &
# Mook, *Nonlinear Oscillations*, 1979, ch. 4; Guckenheimer & Holmes 1983, §2.2): smooth,
# with period-1 folds (the jump of the frequency response) and period doublings.

@numba.njit(cache=True)
def _duffing_rhs(t, y, v, p, dy, dv):
    delta, alpha, beta, gamma, omega = p[0], p[1], p[2], p[3], p[4]
    dy[0] = y[1]
    dy[1] = gamma * np.cos(omega * t) - delta * y[1] - alpha * y[0] - beta * y[0] ** 3
    stiff = alpha + 3.0 * beta * y[0] * y[0]
    for c in range(v.shape[1]):
        dv[0, c] = v[1, c]
        dv[1, c] = -stiff * v[0, c] - delta * v[1, c]


def duffing_rk4(t0, y0, v0, n_periods, steps_per_period, params):
    """:func:`forced_rk4` of the Duffing oscillator; params = (δ, α, β, γ, ω)."""
    return forced_rk4(_duffing_rhs, t0, y0, v0, n_periods, steps_per_period, params)


class DeadZoneOscillator:
    """Step factory for the 1-DOF backlash oscillator: ``step(y, v)`` advances one forcing
    period (the interval T = 2π/Ω, in units of τ), keeping track of time internally so the
    Poincaré phase is preserved; ``poincare(y0, n_transient, n)`` records section points."""

    def __init__(self, omega, *, zeta=0.05, fm=0.1, fa=0.2, kappa=0.2, b=1.0,
                 steps_per_period=256):
        self.params = np.array([zeta, fm, fa, kappa, b, omega], dtype=float)
        self.omega = float(omega)
        self.period = 2.0 * np.pi / self.omega
        self.steps = int(steps_per_period)

    def step(self, y, v):
        vv = np.ascontiguousarray(np.reshape(v, (2, -1)), dtype=float)
        _, yn, vn = dead_zone_oscillator_rk4(0.0, np.ascontiguousarray(y, dtype=float), vv,
                                             1, self.steps, self.params)
        return yn, vn.reshape(np.shape(v))

    def poincare(self, y0, n_transient, n):
        y = np.ascontiguousarray(y0, dtype=float)
        empty = np.zeros((2, 0))
        _, y, _ = dead_zone_oscillator_rk4(0.0, y, empty, n_transient, self.steps, self.params)
        out = np.empty((n, 2))
        for i in range(n):
            _, y, _ = dead_zone_oscillator_rk4(0.0, y, empty, 1, self.steps, self.params)
            out[i] = y
        return out


def section_map(rk4, params, index: int, steps_per_period: int):
    """The Poincaré map (t = 0 mod 2π/Ω) of a forced reference system as ``step(x, λ) →
    (P(x), ∂P/∂x)`` with parameter ``params[index]`` = λ (for :mod:`geardyn.continuation`);
    ``rk4`` is :func:`duffing_rk4` or :func:`dead_zone_oscillator_rk4`."""
    base = np.array(params, dtype=float)
    n = 2

    def step(x, lam):
        p = base.copy()
        p[index] = lam
        _, y, v = rk4(0.0, np.ascontiguousarray(x, dtype=float), np.eye(n), 1,
                      steps_per_period, p)
        return y, v

    return step
