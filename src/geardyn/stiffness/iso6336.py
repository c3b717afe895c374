"""ISO 6336-1:2019 §9 reference values of the tooth stiffness (docs/model.md#mesh-stiffness).

    q′ = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1² + C9 x2²
         (mm·µm/N, ISO 6336-1 eq. (96), Table 9)
    c′_th = 1 / q′                                        (N/(mm·µm), eq. (95))
    c′ = c′_th C_M C_R C_B cos β  [× (F_t K_A / b / 100)^0.25 if F_t K_A / b < 100 N/mm]
    C_B = [1 + 0.5 (1.2 − h_fP/m_n)] [1 − 0.02 (20° − α_Pn)]
    c_γα = c′ (0.75 ε_α + 0.25)                           (× 0.9 if ε_α < 1.2, docs/model.md#mesh-stiffness)

C_M = 0.8 (theoretical correction factor), C_R = 1 (solid gear blanks), β = 0 (spur).
1 N/(mm·µm) of stiffness per mm of face width is 1e9 N/m per metre of face width, so the
mesh stiffness of face width B (m) is K = c_γα · 1e9 · B (N/m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..geometry import GearPair

#: ISO 6336-1 Table 9 (docs/model.md#mesh-stiffness): C1..C9 in mm·µm/N.
ISO_C = (0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182)
C_M = 0.8
C_R = 1.0
#: 1 N/(mm·µm) per mm of face width, in N/m per metre of face width.
N_PER_MM_UM_TO_SI = 1.0e9


def flexibility_q(z1: float, z2: float, x1: float = 0.0, x2: float = 0.0) -> float:
    """Minimum flexibility q′ (mm·µm/N) of a pair, ISO 6336-1 eq. (96)."""
    c = ISO_C
    return (c[0] + c[1] / z1 + c[2] / z2 + c[3] * x1 + c[4] * x1 / z1 + c[5] * x2
            + c[6] * x2 / z2 + c[7] * x1 ** 2 + c[8] * x2 ** 2)


def basic_rack_factor(dedendum_coefficient: float, pressure_angle_deg: float) -> float:
    """C_B = [1 + 0.5 (1.2 − h_fP/m)] [1 − 0.02 (20 − α_Pn/°)] (1)."""
    return (1.0 + 0.5 * (1.2 - dedendum_coefficient)) * (1.0 - 0.02 * (20.0 - pressure_angle_deg))


@dataclass(frozen=True)
class IsoStiffness:
    """ISO 6336-1 values: c′_th, c′, c_γα in N/(mm·µm) and the mesh stiffness K (N/m)."""

    c_prime_th: float
    c_prime: float
    c_gamma_alpha: float
    k_mesh: float
    load_factor: float


def iso_stiffness(pair: GearPair, tangential_load: float | None = None,
                  application_factor: float = 1.0) -> IsoStiffness:
    """ISO 6336-1 single-pair and mesh stiffness of ``pair``.

    tangential_load : F_t at the pitch circle (N); when F_t K_A / b < 100 N/mm the ISO
        low-load correction (F_t K_A / b / 100)^0.25 is applied to c′.
    """
    q = flexibility_q(pair.teeth_pinion, pair.teeth_gear, pair.profile_shift_pinion,
                      pair.profile_shift_gear)
    c_th = 1.0 / q
    c_b = basic_rack_factor(pair.dedendum_coefficient, math.degrees(pair.pressure_angle))
    load_factor = 1.0
    if tangential_load is not None:
        w = tangential_load * application_factor / (pair.face_width * 1e3)  # N/mm
        if w < 100.0:
            load_factor = (w / 100.0) ** 0.25
    c_prime = c_th * C_M * C_R * c_b * load_factor
    eps = pair.contact_ratio
    c_ga = c_prime * (0.75 * eps + 0.25) * (0.9 if eps < 1.2 else 1.0)
    return IsoStiffness(c_prime_th=c_th, c_prime=c_prime, c_gamma_alpha=c_ga,
                        k_mesh=c_ga * N_PER_MM_UM_TO_SI * pair.face_width,
                        load_factor=load_factor)
