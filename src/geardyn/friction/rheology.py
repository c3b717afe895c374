"""Lubricant rheology: pressure-viscosity, pressure-density, Ree–Eyring shear (docs/model.md#friction).

* Viscosity (paper eq. (17)-(18)), ``ln(η/η0)`` and its pressure derivative:
  - Roelands (1966): η = η0 exp{(ln η0 + 9.67)[(1 + p/p_r)^z − 1]}, p_r = 1.96e8 Pa;
    z defaults to α p_r / (ln η0 + 9.67), the index whose low-pressure slope equals the
    Barus α (Houpert 1985; Venner & Lubrecht 2000, §2.3);
  - Barus (1893): η = η0 exp(α p);
  - Cameron: η = η0 (1 + C_d p)^16, C_d = α/15 (the paper's choice, eq. (18)).
* Density, Dowson & Higginson (1966): ρ/ρ0 = (5.9e8 + 1.34 p)/(5.9e8 + p), paper eq. (19);
  ``incompressible`` (ρ = ρ0) for comparisons with the Moes/Venner fit.
* Shear (paper eq. (20)-(21)): Ree–Eyring τ = τ0 asinh(η γ̇ / τ0) with the Couette shear
  rate γ̇ = |u_s − u_p| / h.  Optional film-temperature correction [R] (see
  :func:`eyring_shear_stress`).

Pressures in Pa, viscosities in Pa s, density ratios dimensionless.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from ..errors import ConfigError

ROELANDS_PRESSURE = 1.96e8      # p_r (Pa), Roelands (1966)
ROELANDS_LN_ETA_INF = -9.67     # ln(η_∞ / Pa s), η_∞ = 6.31e-5 Pa s, Roelands (1966)
DH_A = 5.9e8                    # Pa, Dowson & Higginson (1966)
DH_B = 1.34
VISCOSITY_MODELS = ("roelands", "barus", "cameron")
DENSITY_MODELS = ("dowson_higginson", "incompressible")


@dataclass(frozen=True)
class Lubricant:
    """Isothermal lubricant properties at the inlet (SI units)."""

    viscosity: float = 0.027                       # η0, Pa s
    pressure_viscosity_coefficient: float = 2.2e-8  # α, m²/N
    density: float = 871.0                         # ρ0, kg/m³
    eyring_stress: float = 5.0e6                   # τ0, Pa
    viscosity_model: str = "roelands"
    roelands_index: float | None = None            # z (1); None: from α
    density_model: str = "dowson_higginson"
    thermal_conductivity: float = 0.13             # k, W/(m K)
    temperature_viscosity_coefficient: float = 0.0297  # β, 1/K (0: isothermal traction)

    def __post_init__(self):
        for name in ("viscosity", "pressure_viscosity_coefficient", "density", "eyring_stress",
                     "thermal_conductivity"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
                raise ConfigError(f"key 'lubricant.{name}': value {v!r} is not allowed; "
                                  "expected a finite value > 0")
        if self.temperature_viscosity_coefficient < 0.0:
            raise ConfigError("key 'lubricant.temperature_viscosity_coefficient': value "
                              f"{self.temperature_viscosity_coefficient!r} is not allowed; "
                              "expected a value >= 0")
        if self.viscosity_model not in VISCOSITY_MODELS:
            raise ConfigError(f"key 'lubricant.viscosity_model': value {self.viscosity_model!r}"
                              f" is not allowed; expected one of {', '.join(VISCOSITY_MODELS)}")
        if self.density_model not in DENSITY_MODELS:
            raise ConfigError(f"key 'lubricant.density_model': value {self.density_model!r} "
                              f"is not allowed; expected one of {', '.join(DENSITY_MODELS)}")
        if self.viscosity_model == "roelands":
            if math.log(self.viscosity) - ROELANDS_LN_ETA_INF <= 0.0:
                raise ConfigError(f"key 'lubricant.viscosity': value {self.viscosity!r} is not "
                                  "allowed with the Roelands model; expected η0 > 6.31e-5 Pa s "
                                  "(Roelands' η_∞)")
            z = self.z
            if not (0.0 < z < 2.0):
                raise ConfigError(f"key 'lubricant.roelands_index': value {z!r} is not "
                                  "allowed; expected 0 < z < 2 (mineral oils: 0.4-0.9)")

    @classmethod
    def from_config(cls, config: Mapping) -> "Lubricant":
        """From the ``lubricant`` section (validated config)."""
        lub = config["lubricant"]
        return cls(viscosity=lub["viscosity"],
                   pressure_viscosity_coefficient=lub["pressure_viscosity_coefficient"],
                   density=lub["density"], eyring_stress=lub["eyring_stress"],
                   viscosity_model=lub.get("viscosity_model", "roelands"),
                   roelands_index=lub.get("roelands_index"),
                   density_model=lub.get("density_model", "dowson_higginson"),
                   thermal_conductivity=lub.get("thermal_conductivity", 0.13),
                   temperature_viscosity_coefficient=lub.get(
                       "temperature_viscosity_coefficient", 0.0297))

    @property
    def z(self) -> float:
        """Roelands pressure-viscosity index z (1)."""
        if self.roelands_index is not None:
            return float(self.roelands_index)
        return (self.pressure_viscosity_coefficient * ROELANDS_PRESSURE
                / (math.log(self.viscosity) - ROELANDS_LN_ETA_INF))

    # ---- viscosity ----------------------------------------------------------------
    def log_viscosity_ratio(self, p):
        """(ln(η/η0), d ln(η/η0)/dp) at pressure p (Pa); negative p is treated as 0."""
        p = np.maximum(np.asarray(p, dtype=float), 0.0)
        a = self.pressure_viscosity_coefficient
        if self.viscosity_model == "barus":
            return a * p, np.full_like(p, a)
        if self.viscosity_model == "cameron":
            cd = a / 15.0
            return 16.0 * np.log1p(cd * p), 16.0 * cd / (1.0 + cd * p)
        c = math.log(self.viscosity) - ROELANDS_LN_ETA_INF
        z = self.z
        q = 1.0 + p / ROELANDS_PRESSURE
        qz = q ** z
        return c * (qz - 1.0), c * z * qz / (q * ROELANDS_PRESSURE)

    def viscosity_at(self, p):
        """η(p) (Pa s)."""
        return self.viscosity * np.exp(self.log_viscosity_ratio(p)[0])

    # ---- density ------------------------------------------------------------------
    def density_ratio(self, p):
        """(ρ/ρ0, d(ρ/ρ0)/dp) at pressure p (Pa), Dowson–Higginson or incompressible."""
        p = np.maximum(np.asarray(p, dtype=float), 0.0)
        if self.density_model == "incompressible":
            return np.ones_like(p), np.zeros_like(p)
        return (DH_A + DH_B * p) / (DH_A + p), (DH_B - 1.0) * DH_A / (DH_A + p) ** 2


def eyring_shear_stress(viscosity, sliding_speed, film, lubricant: Lubricant,
                        iterations: int = 60):
    """Ree–Eyring shear stress τ (Pa) in a Couette film, paper eq. (20)-(21).

    Isothermal (β = 0):  τ = τ0 asinh(η |Δu| / (h τ0)).

    With β > 0 [R]: the shear heating τ γ̇ is conducted through the film to both surfaces,
    held at the inlet temperature; the film-mean temperature rise is
    ΔT = τ |Δu| h / (12 k) (uniform heat source between isothermal walls), and the
    viscosity becomes η e^(−β ΔT).  τ then solves
    g(τ) = τ − τ0 asinh(η e^(−c τ) |Δu| / (h τ0)) = 0,  c = β |Δu| h / (12 k),
    which has exactly one root in [0, τ_iso] (g increasing); safeguarded Newton.
    Arrays broadcast; ``viscosity`` η (Pa s), ``sliding_speed`` Δu (m/s), ``film`` h (m).
    """
    eta = np.asarray(viscosity, dtype=float)
    du = np.abs(np.asarray(sliding_speed, dtype=float))
    h = np.asarray(film, dtype=float)
    tau0 = lubricant.eyring_stress
    a = eta * du / (h * tau0)
    tau_iso = tau0 * np.arcsinh(a)
    beta = lubricant.temperature_viscosity_coefficient
    if beta == 0.0:
        return tau_iso
    c = beta * du * h / (12.0 * lubricant.thermal_conductivity)
    lo = np.zeros_like(tau_iso)
    hi = tau_iso.copy()
    tau = tau_iso.copy()
    for _ in range(iterations):
        ae = a * np.exp(-c * tau)
        g = tau - tau0 * np.arcsinh(ae)
        lo = np.where(g < 0.0, tau, lo)
        hi = np.where(g > 0.0, tau, hi)
        dg = 1.0 + tau0 * ae * c / np.sqrt(1.0 + ae * ae)
        new = tau - g / dg
        outside = (new <= lo) | (new >= hi)
        new = np.where(outside, 0.5 * (lo + hi), new)
        if np.all(np.abs(new - tau) <= 1e-10 * np.maximum(tau0, tau)):
            return new
        tau = new
    return tau
