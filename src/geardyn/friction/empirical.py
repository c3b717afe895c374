"""Empirical friction-coefficient formulas: Benedict–Kelley and Xu et al. (2007).

Both return the magnitude μ ≥ 0 (dimensionless); the direction comes from λ_j (eq. (10)).
"""

from __future__ import annotations

import numpy as np

# Xu, Kahraman, Anderson, Maddock (2007), "A model to predict friction losses of hypoid
# gears", Gear Technology / AGMA 05FTM08, eq. for μ (docs/model.md#friction, paper eq. (22)-(23)).
# Units of the regression: P_h in GPa, ν0 (absolute viscosity) in cP = mPa s, u_sp in
# m/s, R in m, surface roughness R_rms in µm.
XU_COEFFICIENTS = (-8.916465, 1.03303, 1.036077, -0.354068, 2.812084, -0.100601,
                   0.752755, -0.390958, 0.620305)


def xu_friction(slide_roll, hertz_pressure, entrainment_speed, viscosity, radius,
                roughness_rms: float = 0.0):
    """Xu et al. (2007) EHL regression, paper eq. (22)-(23).

    μ = e^f P_h^b2 |S_r|^b3 u_sp^b6 ν0^b7 R^b8,
    f = b1 + b4 |S_r| P_h log10 ν0 + b5 exp(−|S_r| P_h log10 ν0) + b9 exp(R_rms).

    Parameters (SI in, converted internally): slide_roll S_r (1), hertz_pressure p_h (Pa),
    entrainment_speed u_sp = (u_s + u_p)/2 (m/s), viscosity η0 (Pa s), radius R (m),
    roughness_rms (m).  With b3 > 0, μ → 0 at zero sliding (|S_r| = 0).
    """
    b1, b2, b3, b4, b5, b6, b7, b8, b9 = XU_COEFFICIENTS
    sr = np.abs(np.asarray(slide_roll, dtype=float))
    ph = np.asarray(hertz_pressure, dtype=float) * 1e-9           # GPa
    u = np.asarray(entrainment_speed, dtype=float)
    nu = np.asarray(viscosity, dtype=float) * 1e3                  # cP
    r = np.asarray(radius, dtype=float)
    rq = float(roughness_rms) * 1e6                                # µm
    lg = np.log10(nu)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = b1 + b4 * sr * ph * lg + b5 * np.exp(-sr * ph * lg) + b9 * np.exp(rq)
        mu = np.exp(f) * ph ** b2 * sr ** b3 * u ** b6 * nu ** b7 * r ** b8
    return np.where(sr > 0.0, mu, 0.0)


def benedict_kelley_friction(load_per_width, sliding_speed, rolling_speed, viscosity,
                             roughness_factor: float = 1.0):
    """Benedict & Kelley (1961) formula in the metric reading of docs/model.md#friction, paper eq. (13).

    μ = 0.0127 C_R log10[29.66 W_t / (η0 |u_e| u_r²)]

    with W_t the load per unit width in N/mm (input in N/m), η0 in Pa s, the sliding speed
    u_e = u_s − u_p and the rolling (sum) speed u_r = u_s + u_p in m/s, C_R = 1 for smooth
    surfaces.  The formula diverges at zero sliding (outside its range): NaN is returned
    there; negative values of the logarithm are clipped to μ = 0.
    """
    w = np.asarray(load_per_width, dtype=float) * 1e-3            # N/mm
    ue = np.abs(np.asarray(sliding_speed, dtype=float))
    ur = np.asarray(rolling_speed, dtype=float)
    eta = np.asarray(viscosity, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        mu = 0.0127 * roughness_factor * np.log10(29.66 * w / (eta * ue * ur * ur))
    return np.where(ue > 0.0, np.clip(mu, 0.0, None), np.nan)
