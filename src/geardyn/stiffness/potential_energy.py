"""Tooth compliance by the potential-energy method (docs/model.md#mesh-stiffness).

A tooth is a variable-section cantilever along its centre line x, clamped on the root
circle, loaded at the contact point by the normal force F (along the line of action) and,
optionally, by the sliding-friction force μ λ F along the profile.  In the tooth frame
the normal force has a bending component F cos β and a compressive component F sin β,
β the load angle (:meth:`geardyn.geometry.ToothGeometry.load_angle`).  Friction on
either tooth points towards its tip with signed magnitude μ λ F (λ = −1 in approach,
+1 in recess, eq. (10)); derivation in docs/stiffness.md.  Then

    F_b = F (cos β + μλ sin β),   F_a = F (sin β − μλ cos β),
    M(x) = F_b (x_c − x) − F_a h_c,

and with U = F² / (2 k) (Yang & Lin 1987; Tian 2004; Chaari et al. 2009):

    1/k_b = ∫ [(cos β + μλ sin β)(x_c − x) − (sin β − μλ cos β) h_c]² / (E I_x) dx
    1/k_s = ∫ 1.2 (cos β + μλ sin β)² / (G A_x) dx
    1/k_a = ∫ (sin β − μλ cos β)² / (E A_x) dx

with I_x = (2 h_x)³ B / 12, A_x = 2 h_x B, G = E / (2 (1 + ν)).  The flank is the
involute above the base circle; where the root circle lies below the base circle the
flank between them is taken as straight with the base-circle half thickness
(Wan et al. 2014; the trochoid fillet is not modelled, the body under the root circle
is carried by the Sainsot foundation term).

Fillet-foundation compliance after Sainsot, Velex & Duverger (2004), eq. (docs/model.md#mesh-stiffness):

    1/k_f = cos² β / (E B) [L* (u_f/S_f)² + M* (u_f/S_f) + P* (1 + Q* tan² β)],

X*(h_f, θ_f) = A/θ_f² + B h_f² + C h_f/θ_f + D/θ_f + E h_f + F, h_f = r_f / r_int,
θ_f the half angle the tooth subtends on the root circle between the ends of its two
fillets (:attr:`geardyn.geometry.ToothGeometry.root_half_angle`), S_f = 2 r_f θ_f the
tooth thickness on the root circle, u_f the distance along the centre line from the
root circle to the point where the line of the load crosses it (Sainsot 2004;
:func:`load_line_arm`).  The fit describes a body clamped on its bore (a rigid shaft): its
compliance grows with h_f and contains the body's torsional wind-up between bore and root
circle, so a larger bore is stiffer (docs/stiffness-checks.md#the-sainsot-foundation-term).  With friction the resultant
F' = F sqrt(1 + μ²) acts at β' = atan2(F_a, F_b); the term is evaluated for that
resultant and rescaled to the normal load: 1/k_f,μ = (1 + μ²) 1/k_f(β', u_f(β')).

``fillet_foundation = "sainsot_rim"`` (:func:`body_windup_compliance`) subtracts from this
term the torsional wind-up of the body annulus r_int < r < r_f clamped at the bore.  The
annulus carries the torque T of the tooth load about the gear axis by the shear stress
τ(r) = T / (2π r² B); its strain energy is

    U = ∫ τ² / (2G) · 2π r B dr = T² / (2 K_t),   1/K_t = (1/r_int² − 1/r_f²) / (4π G B)

(equivalently the rim turns by ψ = T/K_t, from r dψ/dr = τ/G).  T is the moment of the
resultant about the axis: its line crosses the centre line at r_f + u_f(β') and makes
the angle β' with the perpendicular to it, so T = F' (r_f + u_f(β')) cos β'
= x_c F_b − h_c F_a = F (r_b + μλ ρ) (the normal force along the line of action has the
arm r_b, the friction force μλF along the profile the arm ρ = the friction arm of
eq. (8)).  As a compliance of the normal load (U = F²/(2k), like every term here):

    1/k_w = (1 + μ²) [(r_f + u_f(β')) cos β']² / K_t = (r_b + μλ ρ)² / K_t,

i.e. the wind-up transforms with the resultant exactly as the Sainsot term does, and at
μ = 0 it is E B/k_w = 2(1+ν)/(4π) r_b² (1/r_int² − 1/r_f²), ~35 % of Sainsot's term for
the default bore (docs/stiffness-checks.md#the-sainsot-foundation-term).  Why it is an option and not the default: the
dynamic model's bodies are rigid discs whose rotation is measured at the shaft and it
has no separate body-torsion spring, so there the wind-up belongs in the mesh compliance
(``sainsot``, default); ``sainsot_rim`` (teeth plus the adjacent rim) is what compares
like-for-like with ISO 6336-1's c' for solid discs (docs/stiffness-checks.md#against-iso-6336-1).

All functions are vectorised over contact positions; inputs and outputs in SI.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError
from ..geometry import ToothGeometry

#: Sainsot, Velex & Duverger (2004) polynomial coefficients A..F for L*, M*, P*, Q*
#: (Sainsot, Velex & Duverger 2004, their table of coefficients).
SAINSOT_COEFFICIENTS = {
    "L": (-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045),
    "M": (60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086),
    "P": (-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236),
    "Q": (-6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904),
}

#: Timoshenko shear coefficient of a rectangular section used by the energy method.
SHEAR_COEFFICIENT = 1.2


def sainsot_polynomial(name: str, h_f, theta_f):
    """X*(h_f, θ_f) = A/θ_f² + B h_f² + C h_f/θ_f + D/θ_f + E h_f + F (Sainsot 2004)."""
    a, b, c, d, e, f = SAINSOT_COEFFICIENTS[name]
    return a / theta_f ** 2 + b * h_f ** 2 + c * h_f / theta_f + d / theta_f + e * h_f + f


@dataclass(frozen=True)
class ToothProfile:
    """Quadrature of one tooth's centre line: nodes x (m), half thickness h(x) (m),
    weights w (m), from the root circle up to the base circle or to the contact point."""

    tooth: ToothGeometry
    root_x: float          # x of the flank on the root circle (m)
    root_half_thickness: float  # m
    base_x: float          # x where the involute starts (root circle or base circle) (m)
    alpha_start: float     # pressure angle where the involute part starts (rad)

    @classmethod
    def of(cls, tooth: ToothGeometry) -> "ToothProfile":
        rb, rf = tooth.base_radius, tooth.root_radius
        if rf >= rb:
            alpha0 = float(np.arccos(rb / rf))
            theta = float(tooth.half_angle(rf))
            return cls(tooth, rf * np.cos(theta), rf * np.sin(theta), rf * np.cos(theta), alpha0)
        hb = rb * np.sin(tooth.half_angle_base)
        return cls(tooth, float(np.sqrt(rf ** 2 - hb ** 2)), float(hb),
                   rb * np.cos(tooth.half_angle_base), 0.0)

    def contact_point(self, rho):
        """Contact point (x_c, h_c) in the tooth frame for involute curvature radius ρ (m)."""
        t = self.tooth
        alpha = t.contact_pressure_angle(rho)
        r = t.base_radius / np.cos(alpha)
        theta = t.half_angle_base - (np.tan(alpha) - alpha)
        return r * np.cos(theta), r * np.sin(theta)

    def quadrature(self, rho, nodes: int):
        """Nodes x (npos, n), half thickness h and weights dx for the centre-line integral
        from the root circle to the contact point(s) with curvature radius ρ (m)."""
        rho = np.atleast_1d(np.asarray(rho, dtype=float))
        t = self.tooth
        g, gw = np.polynomial.legendre.leggauss(nodes)
        # involute part: parameter α from alpha_start to α_c
        a_c = t.contact_pressure_angle(rho)[:, None]
        a0 = self.alpha_start
        alpha = a0 + (a_c - a0) * 0.5 * (g + 1.0)
        r = t.base_radius / np.cos(alpha)
        theta = t.half_angle_base - (np.tan(alpha) - alpha)
        x = r * np.cos(theta)
        h = r * np.sin(theta)
        dx_dalpha = r * np.tan(alpha) * np.cos(theta) + r * np.sin(theta) * np.tan(alpha) ** 2
        w = dx_dalpha * (a_c - a0) * 0.5 * gw
        if self.base_x > self.root_x:  # straight part between root and base circle
            xs = self.root_x + (self.base_x - self.root_x) * 0.5 * (g + 1.0)
            ws = (self.base_x - self.root_x) * 0.5 * gw
            x = np.concatenate([np.broadcast_to(xs, (rho.size, nodes)), x], axis=1)
            h = np.concatenate([np.full((rho.size, nodes), self.root_half_thickness), h], axis=1)
            w = np.concatenate([np.broadcast_to(ws, (rho.size, nodes)), w], axis=1)
        return x, h, w


#: Values of ``stiffness.fillet_foundation``.
FOUNDATION_MODELS = ("sainsot", "sainsot_rim", "none")


def foundation_model(value) -> str:
    """The foundation model name for ``stiffness.fillet_foundation`` (True/False are
    accepted as ``"sainsot"``/``"none"`` for callers of the earlier boolean flag)."""
    if value is True:
        return "sainsot"
    if value is False:
        return "none"
    if value not in FOUNDATION_MODELS:
        raise ConfigError(f"key 'stiffness.fillet_foundation': value {value!r}; allowed: "
                          + ", ".join(FOUNDATION_MODELS))
    return value


def tooth_compliance(tooth: ToothGeometry, rho, *, face_width: float, youngs_modulus: float,
                     poisson_ratio: float, friction=0.0, fillet_foundation: bool | str = True,
                     nodes: int = 40) -> dict[str, np.ndarray]:
    """Compliances 1/k (m/N) of one tooth loaded at curvature radius ρ (m).

    Parameters
    ----------
    tooth : the tooth (pinion or gear) geometry.
    rho : involute radius of curvature at the contact point(s), i.e. the friction arm
        L_s or L_p of eq. (8) (m).
    face_width : B (m) of the (slice of the) tooth.
    friction : signed friction coefficient μ λ (1), scalar or per position.
    fillet_foundation : ``"sainsot"`` (or True) for the Sainsot (2004) foundation term,
        ``"sainsot_rim"`` for that term minus the body's torsional wind-up
        (:func:`body_windup_compliance`), ``"none"`` (or False) for none.
    nodes : Gauss-Legendre nodes per segment.

    Returns a dict with ``bending``, ``shear``, ``axial``, ``foundation`` (as used, i.e.
    with the wind-up subtracted for ``sainsot_rim``) and ``total`` compliances (m/N), each
    shaped like ``rho``.
    """
    model = foundation_model(fillet_foundation)
    rho = np.atleast_1d(np.asarray(rho, dtype=float))
    mu = np.broadcast_to(np.asarray(friction, dtype=float), rho.shape)
    E, B = youngs_modulus, face_width
    G = E / (2.0 * (1.0 + poisson_ratio))
    prof = ToothProfile.of(tooth)
    beta = tooth.load_angle(rho)
    xc, hc = prof.contact_point(rho)
    x, h, w = prof.quadrature(rho, nodes)
    cb = np.cos(beta) + mu * np.sin(beta)       # F_b / F
    ca = np.sin(beta) - mu * np.cos(beta)       # F_a / F
    area = 2.0 * h * B
    inertia = (2.0 * h) ** 3 * B / 12.0
    moment = cb[:, None] * (xc[:, None] - x) - ca[:, None] * hc[:, None]
    out = {
        "bending": np.sum(w * moment ** 2 / (E * inertia), axis=1),
        "shear": np.sum(w * SHEAR_COEFFICIENT * cb[:, None] ** 2 / (G * area), axis=1),
        "axial": np.sum(w * ca[:, None] ** 2 / (E * area), axis=1),
    }
    if model != "none":
        out["foundation"] = foundation_compliance(prof, beta, xc, hc, mu, face_width=B,
                                                  youngs_modulus=E)
        if model == "sainsot_rim":
            windup = body_windup_compliance(prof, beta, xc, hc, mu, face_width=B,
                                            youngs_modulus=E, poisson_ratio=poisson_ratio)
            out["foundation"] = rim_foundation(out["foundation"], windup, tooth)
    else:
        out["foundation"] = np.zeros_like(rho)
    out["total"] = out["bending"] + out["shear"] + out["axial"] + out["foundation"]
    return out


def load_line_arm(xc, hc, beta, root_radius):
    """Sainsot's u_f (m): distance along the tooth centre line from the root circle to the
    point where the line of the load crosses the centre line, u_f = x_c − h_c tan β − r_f.

    With this arm the root moment of the load (F_b, F_a) about the centre-line point on the
    root circle is F cos β · u_f = F_b (x_c − r_f) − F_a h_c, which is what the
    cos² β (u_f/S_f)² structure of the formula expresses (Sainsot et al. 2004, figure of
    the geometrical parameters; Chaari et al. 2009 reproduce it).  Some implementations use
    the radial height x_c − r_f of the contact point instead (e.g. ROSS's GearElementTVMS);
    that drops the F sin β h_c part of the moment (it lowers K_m by 5 % for a 62/62,
    m = 2 mm pair, docs/stiffness-checks.md#the-sainsot-foundation-term).
    """
    return np.asarray(xc) - np.asarray(hc) * np.tan(beta) - root_radius


def foundation_compliance(prof: ToothProfile, beta, xc, hc, mu, *, face_width: float,
                          youngs_modulus: float) -> np.ndarray:
    """Sainsot, Velex & Duverger (2004) fillet-foundation compliance (m/N), rescaled for
    the friction-rotated resultant (module docstring)."""
    t = prof.tooth
    if t.rim_radius <= 0.0:
        raise ConfigError("key 'gear.bore_ratio': value 0 gives no rim radius for the Sainsot "
                          "fillet-foundation term (h_f = r_f / r_int); allowed: a bore ratio > 0 "
                          "or stiffness.fillet_foundation = none")
    rf = t.root_radius
    theta_f = t.root_half_angle
    h_f = rf / t.rim_radius
    s_f = 2.0 * rf * theta_f
    cb = np.cos(beta) + mu * np.sin(beta)
    ca = np.sin(beta) - mu * np.cos(beta)
    beta_r = np.arctan2(ca, cb)
    u_f = load_line_arm(xc, hc, beta_r, rf)
    ratio = u_f / s_f
    L, M, P, Q = (sainsot_polynomial(n, h_f, theta_f) for n in "LMPQ")
    base = np.cos(beta_r) ** 2 / (youngs_modulus * face_width) * (
        L * ratio ** 2 + M * ratio + P * (1.0 + Q * np.tan(beta_r) ** 2))
    return (1.0 + np.asarray(mu) ** 2) * base


def annulus_torsion_compliance(inner_radius: float, outer_radius: float, *, face_width: float,
                               shear_modulus: float) -> float:
    """1/K_t (rad/(N m)) of an annulus r_int < r < r_o of width B clamped at r_int and
    twisted by a torque at r_o: (1/r_int² − 1/r_o²) / (4π G B) (module docstring)."""
    return (1.0 / inner_radius ** 2 - 1.0 / outer_radius ** 2) / (4.0 * math.pi * shear_modulus
                                                                  * face_width)


def body_windup_compliance(prof: ToothProfile, beta, xc, hc, mu, *, face_width: float,
                           youngs_modulus: float, poisson_ratio: float) -> np.ndarray:
    """Torsional wind-up of the gear body between bore and root circle per unit normal
    load (m/N): 1/k_w = (1 + μ²) [(r_f + u_f(β')) cos β']² / K_t, the energy of the
    annulus under the moment of the friction-rotated resultant about the gear axis
    (= F (r_b + μλ ρ)); derivation in the module docstring.  ``mu`` is the signed μλ."""
    t = prof.tooth
    rf, r_int = t.root_radius, t.rim_radius
    if not 0.0 < r_int < rf:
        ratio = r_int / t.pitch_radius
        raise ConfigError(f"key 'gear.bore_ratio': value {ratio:g} puts the bore "
                          f"(r_int = {r_int:.6g} m) outside the root circle (r_f = {rf:.6g} m) "
                          f"of the {t.teeth}-tooth gear; the body wind-up of "
                          f"stiffness.fillet_foundation = sainsot_rim needs 0 < r_int < r_f")
    shear = youngs_modulus / (2.0 * (1.0 + poisson_ratio))
    c_t = annulus_torsion_compliance(r_int, rf, face_width=face_width, shear_modulus=shear)
    mu = np.asarray(mu, dtype=float)
    cb = np.cos(beta) + mu * np.sin(beta)
    ca = np.sin(beta) - mu * np.cos(beta)
    beta_r = np.arctan2(ca, cb)
    arm = (rf + load_line_arm(xc, hc, beta_r, rf)) * np.cos(beta_r)
    return (1.0 + mu ** 2) * arm ** 2 * c_t


def rim_foundation(sainsot, windup, tooth: ToothGeometry) -> np.ndarray:
    """Sainsot's compliance minus the body wind-up (m/N), refusing a result ≤ 0."""
    rest = np.asarray(sainsot) - np.asarray(windup)
    if not np.all(rest > 0.0):
        i = int(np.argmin(rest))
        ratio = tooth.rim_radius / tooth.pitch_radius
        raise ConfigError(
            f"key 'stiffness.fillet_foundation': value 'sainsot_rim' leaves a fillet-foundation "
            f"compliance ≤ 0 for the {tooth.teeth}-tooth gear with gear.bore_ratio = {ratio:g} "
            f"(h_f = r_f/r_int = {tooth.root_radius / tooth.rim_radius:.4g}): the body wind-up "
            f"{float(np.ravel(windup)[i]):.4g} m/N exceeds Sainsot's term "
            f"{float(np.ravel(sainsot)[i]):.4g} m/N (at such h_f, near or beyond the top of its "
            f"fitted range, Sainsot's fit grows more slowly with h_f than the annulus wind-up); "
            f"allowed: a larger gear.bore_ratio or stiffness.fillet_foundation = sainsot")
    return rest
