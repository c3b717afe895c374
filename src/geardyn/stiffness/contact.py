"""Contact approach of two involute teeth (docs/model.md#mesh-stiffness, contact term).

Two laws, both per contact line of length b (the face width or one slice of it):

* ``palmov`` (default, non-linear): δ_c = 1.275 F^0.9 / (E^0.9 b^0.8) (Palmov 1963, as
  used for spur-gear mesh stiffness by e.g. Kiekbusch et al., Strojniški vestnik 57
  (2011) 810); the exponent 0.9 < 1 makes the approach, and hence the mesh deflection,
  non-linear in load: the contact stiffens as the load grows.
* ``hertz_linear``: the linear Hertz reference δ_c = 4 (1 − ν²) F / (π E b), i.e.
  k_h = π E b / (4 (1 − ν²)) (Yang & Lin 1987; docs/model.md#mesh-stiffness).
* ``weber``: Weber's (1949) approach of the two tooth centre lines, position dependent,
  δ_c = 2 F (1 − ν²)/(π E b) [ln(2 h_s/a_H) + ln(2 h_p/a_H) − ν/(1 − ν)], h_i the distance
  from the contact point to tooth i's centre line, a_H = sqrt(8 F R (1 − ν²)/(π E b)) the
  Hertz half width, R = ρ_s ρ_p/(ρ_s + ρ_p) (:class:`WeberContact`).

Every law is increasing and concave in F (what the LTCA solver relies on) and offers
``approach``, ``derivative`` and ``upper_bound`` (a load ≥ the strip load at approach w).

Units: F in N, E in Pa, b in m, δ in m.
"""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError

PALMOV_COEFFICIENT = 1.275
PALMOV_EXPONENT = 0.9
CONTACT_MODELS = ("palmov", "hertz_linear", "weber")


class ContactLaw:
    """δ_c(F) = linear · F + coefficient · F^exponent for one contact line."""

    def __init__(self, model: str, *, youngs_modulus: float, poisson_ratio: float,
                 length: float):
        if model not in CONTACT_MODELS[:2]:
            raise ConfigError(f"key 'stiffness.contact_model': value {model!r}; allowed here: "
                              + ", ".join(CONTACT_MODELS[:2]) + " (weber: WeberContact)")
        if length <= 0.0:
            raise ConfigError(f"contact line length {length!r} m must be > 0")
        self.model = model
        if model == "palmov":
            self.linear = 0.0
            self.coefficient = PALMOV_COEFFICIENT / (youngs_modulus ** PALMOV_EXPONENT
                                                     * length ** 0.8)
            self.exponent = PALMOV_EXPONENT
        else:
            self.linear = 4.0 * (1.0 - poisson_ratio ** 2) / (np.pi * youngs_modulus * length)
            self.coefficient = 0.0
            self.exponent = 1.0

    def approach(self, force):
        """Contact approach δ_c(F) (m) for F ≥ 0 (N)."""
        f = np.maximum(np.asarray(force, dtype=float), 0.0)
        return self.linear * f + self.coefficient * f ** self.exponent

    def derivative(self, force):
        """dδ_c/dF (m/N); infinite at F = 0 for the Palmov law."""
        f = np.maximum(np.asarray(force, dtype=float), 0.0)
        with np.errstate(divide="ignore"):
            return self.linear + self.coefficient * self.exponent * f ** (self.exponent - 1.0)

    @property
    def is_linear(self) -> bool:
        return self.coefficient == 0.0

    def upper_bound(self, w, q):
        """A load ≥ the root of q P + δ_c(P) = w (N), for w ≥ 0 (m)."""
        if self.is_linear:
            return w / (q + self.linear)
        return np.minimum(w / q, (w / self.coefficient) ** (1.0 / self.exponent))


class WeberContact:
    """Weber (1949) contact approach per contact line (module docstring); the arrays
    h_pinion, h_gear, radius (m) broadcast against the strip arrays of the LTCA."""

    is_linear = False

    def __init__(self, *, youngs_modulus: float, poisson_ratio: float, length: float,
                 h_pinion, h_gear, radius):
        if length <= 0.0:
            raise ConfigError(f"contact line length {length!r} m must be > 0")
        self.model = "weber"
        nu = poisson_ratio
        self.scale = 2.0 * (1.0 - nu ** 2) / (np.pi * youngs_modulus * length)   # m/N
        self.kappa = 8.0 * (1.0 - nu ** 2) / (np.pi * youngs_modulus * length)   # a_H² = κ R F
        self.log_geometry = (np.log(4.0 * np.asarray(h_pinion) * np.asarray(h_gear)
                                    / (self.kappa * np.asarray(radius))) - nu / (1.0 - nu))

    def _log(self, f):
        return self.log_geometry - np.log(f)

    def approach(self, force):
        """δ_c(F) (m); 0 at F = 0."""
        f = np.maximum(np.asarray(force, dtype=float), 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(f > 0.0, self.scale * f * self._log(f), 0.0)

    def derivative(self, force):
        """dδ_c/dF = C [ln(4 h_s h_p/(κ R F)) − ν/(1 − ν) − 1] (m/N); infinite at F = 0."""
        f = np.maximum(np.asarray(force, dtype=float), 0.0)
        with np.errstate(divide="ignore"):
            return self.scale * (self._log(f) - 1.0)

    def upper_bound(self, w, q):
        """w / q ≥ the strip load, since δ_c ≥ 0 for loads with a_H < 2 sqrt(h_s h_p)."""
        return w / q
