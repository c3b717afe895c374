"""Loaded tooth contact analysis: load sharing, transmission error, the paper's fit
(docs/model.md#mesh-stiffness; paper eq. (27)-(30)).

At every mesh position φ the tooth pairs j that the geometry puts inside the path of
contact AD (:meth:`geardyn.geometry.GearPair.in_contact`) are cut into ``slices`` strips
across the face.  Each strip e is an independent non-linear spring (no coupling across
the face):

    δ_e(P_e) = q_e P_e + δ_c(P_e),     q_e = 1/k_tooth,s + 1/k_tooth,p   (m/N)

with the potential-energy tooth compliances of :mod:`.potential_energy` (per strip of
width B/n) and the contact law of :mod:`.contact`.  The compatibility problem is

    δ_e(P_e) + g_e = Z  where P_e > 0,   δ_e + g_e ≥ Z where P_e = 0,   Σ_e P_e = F,

g_e ≥ 0 the initial separations (linear tip relief, parabolic lead crowning), Z the
loaded transmission error along the line of action (m).  Because every δ_e is
increasing, Σ_e P_e(Z) is increasing (and convex) in Z and the unique solution is found
by a monotone Newton iteration on Z, the strip loads P_e(Z − g_e) by an inner monotone
Newton iteration.

The paper's fit (29): from the solutions at loads F_i = f_i F (f = 0.1, 0.5, 0.9) the
deflection Z(F) = a + b F + c F^(2/3) is fitted exactly per position (three equations,
three unknowns) and the mesh stiffness (30) is the tangent dF/dZ = 1 / (b + ⅔ c F^(-1/3))
at the operating load F.  We fit the line-of-action displacement against the normal
load; the paper's angle Δφ = Z / r_bs against torque T = F r_bs is the same fit scaled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, ConvergenceError
from ..geometry import GearPair
from .contact import ContactLaw, WeberContact
from .potential_energy import tooth_compliance


@dataclass(frozen=True)
class Modifications:
    """Initial separations: linear tip relief C_a (m) over roll length L_a (m) of the path
    of contact from each tip (both gears), and lead crowning C_c (m) at the face ends."""

    tip_relief_amplitude: float = 0.0
    tip_relief_length: float = 0.0
    lead_crowning: float = 0.0

    def profile_gap(self, s, ad: float):
        """Tip-relief separation (m) at path coordinate s from A (m); A is the gear tip,
        D the pinion tip."""
        s = np.asarray(s, dtype=float)
        if self.tip_relief_amplitude == 0.0:
            return np.zeros_like(s)
        if not 0.0 < self.tip_relief_length <= 0.5 * ad:
            raise ConfigError(f"key 'stiffness.tip_relief.length': value "
                              f"{self.tip_relief_length!r} m; allowed: 0 < L_a ≤ AD/2 = "
                              f"{0.5 * ad:.6g} m when an amplitude is given")
        la, ca = self.tip_relief_length, self.tip_relief_amplitude
        return ca * (np.clip(1.0 - s / la, 0.0, None) + np.clip(1.0 - (ad - s) / la, 0.0, None))

    def lead_gap(self, slices: int):
        """Crowning separation (m) at each slice centre z_k: C_c (2 z_k / B)²."""
        z = (np.arange(slices) + 0.5) / slices * 2.0 - 1.0
        return self.lead_crowning * z ** 2


@dataclass
class MeshPositions:
    """Geometry of every pair at every mesh phase (arrays shaped (pairs, phases))."""

    phase: np.ndarray
    in_contact: np.ndarray
    rho_pinion: np.ndarray     # L_s,j (m)
    rho_gear: np.ndarray       # L_p,j (m)
    direction: np.ndarray      # λ_j (1)
    path: np.ndarray           # s_j (m)

    @classmethod
    def of(cls, pair: GearPair, phase) -> "MeshPositions":
        phase = np.asarray(phase, dtype=float)
        j = range(pair.max_pairs)
        rho = [pair.friction_arms(phase, k) for k in j]
        return cls(phase=phase,
                   in_contact=np.array([pair.in_contact(phase, k) for k in j]),
                   rho_pinion=np.array([r[0] for r in rho]),
                   rho_gear=np.array([r[1] for r in rho]),
                   direction=np.array([pair.direction(phase, k) for k in j]),
                   path=np.array([pair.path_coordinate(phase, k) for k in j]))


def pair_compliance(pair: GearPair, pos: MeshPositions, *, friction_coefficient: float = 0.0,
                    width: float | None = None, fillet_foundation: bool | str = True,
                    nodes: int = 40) -> np.ndarray:
    """Linear (tooth) compliance q_j(φ) = 1/k_s + 1/k_p (m/N) of each pair, shape
    (pairs, phases), for a contact line of ``width`` (default the face width) and Coulomb
    friction μ0 = ``friction_coefficient`` with direction λ_j(φ) (eq. (10)); NaN out of
    contact.  ``fillet_foundation``: a ``stiffness.fillet_foundation`` value (or bool),
    see :func:`.potential_energy.tooth_compliance`."""
    width = pair.face_width if width is None else width
    q = np.full(pos.in_contact.shape, np.nan)
    kw = dict(face_width=width, youngs_modulus=pair.youngs_modulus,
              poisson_ratio=pair.poisson_ratio, fillet_foundation=fillet_foundation,
              nodes=nodes)
    for j in range(q.shape[0]):
        m = pos.in_contact[j]
        if not m.any():
            continue
        mu = friction_coefficient * pos.direction[j, m]   # signed, μ0 λ_j
        qs = tooth_compliance(pair.tooth("pinion"), pos.rho_pinion[j, m], friction=mu, **kw)
        qp = tooth_compliance(pair.tooth("gear"), pos.rho_gear[j, m], friction=mu, **kw)
        q[j, m] = qs["total"] + qp["total"]
    return q


def strip_load(w, q, law: ContactLaw | WeberContact, start=None, rtol: float = 1e-14,
               max_iterations: int = 100):
    """Load P ≥ 0 (N) of a strip solving q P + δ_c(P) = w for approach w (m).

    δ(P) is increasing and concave (exponent ≤ 1), so Newton from any start above the
    root (``start``, capped by the bound min(w/q, (w/C)^(1/n)) ≥ root) lands below it
    once and then converges monotonically from below; w ≤ 0 gives P = 0."""
    w = np.asarray(w, dtype=float)
    wp = np.where(w > 0.0, w, 0.0)
    if law.is_linear:
        return law.upper_bound(wp, q)
    p = law.upper_bound(wp, q)
    if start is not None:
        p = np.minimum(p, start)
    for _ in range(max_iterations):
        f = q * p + law.approach(p) - wp
        if np.all(np.abs(f) <= rtol * wp):
            break
        d = q + law.derivative(p)
        p = np.where(p > 0.0, np.maximum(p - f / d, 0.0), 0.0)
    else:
        raise ConvergenceError(f"LTCA strip load: Newton did not converge in {max_iterations} "
                               f"iterations (max residual {np.abs(f).max():.3g} m)")
    return p


@dataclass
class LoadSharing:
    """LTCA solution at one load: approach Z (phases,), strip loads (pairs, slices,
    phases), tangent stiffness of the mesh dF/dZ (phases,)."""

    load: float
    approach: np.ndarray
    strip_loads: np.ndarray
    tangent_stiffness: np.ndarray

    @property
    def pair_loads(self) -> np.ndarray:
        return self.strip_loads.sum(axis=1)

    @property
    def load_share(self) -> np.ndarray:
        return self.pair_loads / self.load


def solve_load_sharing(q_strip, gaps, law: ContactLaw | WeberContact, load: float, rtol: float = 1e-12,
                       max_iterations: int = 100) -> LoadSharing:
    """Solve the compatibility problem (module docstring) at every phase.

    q_strip : linear compliance of each strip (m/N), shape (pairs, slices, phases); NaN
        marks a pair out of contact.
    gaps : initial separations g_e (m), same shape.
    load : total normal load F (N) > 0.

    The total load G(Z) = Σ_e P_e(Z − g_e) is increasing and convex in Z (each P_e is the
    inverse of an increasing concave δ_e), so Newton on G(Z) = F started from the upper
    bound Z_0 = min g + max q F + δ_c(F) converges monotonically from above, with
    dG/dZ = Σ_e 1 / (q_e + δ_c'(P_e)).
    """
    if load <= 0.0:
        raise ConfigError(f"LTCA load {load!r} N must be > 0 (check 'operating.power')")
    active = np.isfinite(q_strip)
    if not active.any(axis=(0, 1)).all():
        raise ConvergenceError("LTCA: a mesh position has no pair in contact")
    q = np.where(active, q_strip, 1.0)
    g = np.where(active, gaps, np.inf)
    full = np.full(q.shape, float(load))
    z = g.min(axis=(0, 1)) + np.where(active, q * load + law.approach(full), -np.inf).max(axis=(0, 1))
    p = None
    for _ in range(max_iterations):
        p = np.where(active, strip_load(z - g, q, law, start=p), 0.0)
        residual = p.sum(axis=(0, 1)) - load
        if np.all(np.abs(residual) <= rtol * load):
            break
        with np.errstate(divide="ignore"):
            slope = np.where(p > 0.0, 1.0 / (q + law.derivative(p)), 0.0).sum(axis=(0, 1))
        z = z - residual / slope
    else:
        raise ConvergenceError(f"LTCA: Newton on the approach did not converge in "
                               f"{max_iterations} iterations at load {load:.6g} N "
                               f"(max residual {np.abs(residual).max():.3g} N)")
    with np.errstate(divide="ignore"):
        k = np.where(p > 0.0, 1.0 / (q + law.derivative(p)), 0.0)
    return LoadSharing(load=load, approach=z, strip_loads=p, tangent_stiffness=k.sum(axis=(0, 1)))


def fit_deflection(loads, approaches):
    """Coefficients (a, b, c) of Z(F) = a + b F + c F^(2/3) (eq. (29)) through the three
    (F_i, Z_i) points at every phase; loads (3,) in N, approaches (3, phases) in m.
    Units: a m, b m/N, c m N^(-2/3)."""
    f = np.asarray(loads, dtype=float)
    if f.shape != (3,):
        raise ConfigError(f"key 'stiffness.load_fractions': {len(f)} values; allowed: exactly 3")
    scale = f.max()
    t = f / scale
    mat = np.stack([np.ones(3), t, t ** (2.0 / 3.0)], axis=1)
    coef = np.linalg.solve(mat, np.asarray(approaches, dtype=float))
    return coef[0], coef[1] / scale, coef[2] / scale ** (2.0 / 3.0)


def fit_stiffness(b, c, load: float, kind: str = "tangent"):
    """Mesh stiffness from the fit (30) at load F (N): tangent 1/(b + ⅔ c F^(-1/3)) or
    secant F / (b F + c F^(2/3)) (N/m)."""
    if kind == "tangent":
        return 1.0 / (b + (2.0 / 3.0) * c * load ** (-1.0 / 3.0))
    if kind == "secant":
        return load / (b * load + c * load ** (2.0 / 3.0))
    raise ConfigError(f"key 'stiffness.stiffness_definition': value {kind!r}; allowed: "
                      "fit_tangent, fit_secant, exact_tangent")
