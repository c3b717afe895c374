"""Involute spur-gear pair: radii, line of action, contact ratio, friction arms (docs/model.md#geometry, #kinematics).

Conventions (paper eq. (7)-(10), Fig. 4): X and Y are the base-circle tangent points of
the line of action on the pinion (s) and gear (p) side, A the start and D the end of
active contact, P the pitch point.  Path coordinates are measured from A towards D.

Mesh phase φ ∈ [0, 1) is the time since the latest tooth pair entered contact, in mesh
periods.  Pair j (j = 0 newest) sits at s_j = (φ + j) p_b and is in contact while
s_j ≤ AD.  Friction arms (8): L_s,j = XA + s_j, L_p,j = XY − L_s,j; they are also the
radii of curvature of the involutes at the contact point.  Direction coefficient (10):
λ_j = sgn(L_s,j − XP), −1 in approach, +1 in recess.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from .errors import GeometryError


def pinion_angular_speed(pinion_speed_rpm: float) -> float:
    """ω_s (rad/s) from the pinion speed n_s (r/min)."""
    return pinion_speed_rpm * 2.0 * math.pi / 60.0


def input_torque(power: float, pinion_speed_rpm: float) -> float:
    """Pinion torque T_s = P / ω_s (N m) for power P (W) at n_s (r/min)."""
    return power / pinion_angular_speed(pinion_speed_rpm)


def involute(alpha: float) -> float:
    """inv α = tan α − α (rad)."""
    return math.tan(alpha) - alpha


def _inverse_involute(value: float) -> float:
    a = (3.0 * value) ** (1.0 / 3.0)  # series start, accurate for small angles
    for _ in range(50):
        f = involute(a) - value
        a -= f / math.tan(a) ** 2
        if abs(f) < 1e-15:
            break
    return a


@dataclass(frozen=True)
class ToothGeometry:
    """One gear's tooth in its own frame (docs/model.md#geometry; used by the stiffness models).

    The tooth centre line is the x axis through the gear centre.  A point of the
    involute flank with pressure angle α_r lies at radius r = r_b / cos α_r and polar
    angle θ(α_r) = θ_b − inv α_r from the centre line, θ_b being the half tooth angle on
    the base circle: θ_b = s/(2 r) + inv α with the pitch-circle tooth thickness
    s = m (π/2 + 2 x tan α) (standard rack, zero backlash).
    """

    teeth: int
    module: float              # m
    pressure_angle: float      # rad, of the generating rack
    profile_shift: float       # 1
    pitch_radius: float        # m
    base_radius: float         # m
    tip_radius: float          # m
    root_radius: float         # m
    rim_radius: float          # m, bore radius (inner radius of the body)
    dedendum_coefficient: float
    rack_tip_radius_coefficient: float

    @property
    def pitch_thickness(self) -> float:
        """Tooth thickness on the pitch circle s = m (π/2 + 2 x tan α) (m)."""
        return self.module * (0.5 * math.pi + 2.0 * self.profile_shift * math.tan(self.pressure_angle))

    @property
    def half_angle_base(self) -> float:
        """θ_b = s/(2 r) + inv α, half tooth angle on the base circle (rad)."""
        return self.pitch_thickness / (2.0 * self.pitch_radius) + involute(self.pressure_angle)

    @property
    def root_half_angle(self) -> float:
        """θ_f, half angle the tooth subtends on the root circle, fillets included (rad).

        The generating rack's tip flat (half width w_f = (π m/2 − 2 h_fP tan α)/2 −
        ρ_fP tan(π/4 − α/2), between its tip roundings) rolls without sliding on the
        pitch circle and envelopes the root circle over the angle 2 w_f / r; the tooth
        fills the rest of the angular pitch: θ_f = π/z − w_f / r.
        """
        m, a = self.module, self.pressure_angle
        flat = (0.5 * (0.5 * math.pi * m - 2.0 * self.dedendum_coefficient * m * math.tan(a))
                - self.rack_tip_radius_coefficient * m * math.tan(0.25 * math.pi - 0.5 * a))
        return math.pi / self.teeth - max(flat, 0.0) / self.pitch_radius

    def half_angle(self, radius):
        """Half tooth angle θ(r) = θ_b − inv α_r on the involute at radius r ≥ r_b (rad)."""
        r = np.asarray(radius, dtype=float)
        alpha = np.arccos(np.clip(self.base_radius / r, -1.0, 1.0))
        return self.half_angle_base - (np.tan(alpha) - alpha)

    def contact_pressure_angle(self, curvature_radius):
        """Pressure angle α_c = atan(ρ / r_b) of the contact point with involute radius of
        curvature ρ (= friction arm, eq. (8)) (rad)."""
        return np.arctan(np.asarray(curvature_radius, dtype=float) / self.base_radius)

    def load_angle(self, curvature_radius):
        """Angle β between the normal load and the perpendicular to the tooth centre line,
        β = tan α_c − θ_b (Yang & Lin 1987; Tian 2004 'α_1') (rad)."""
        return np.asarray(curvature_radius, dtype=float) / self.base_radius - self.half_angle_base


@dataclass(frozen=True)
class GearPair:
    """Standard-rack involute spur pair with optional profile shift (SI units).

    Attributes are inputs; derived quantities are properties.  ``s`` is the driving
    pinion, ``p`` the driven gear.
    """

    module: float                 # m
    teeth_pinion: int
    teeth_gear: int
    pressure_angle: float         # rad
    face_width: float             # m
    addendum_coefficient: float = 1.0
    dedendum_coefficient: float = 1.25
    rack_tip_radius_coefficient: float = 0.38
    profile_shift_pinion: float = 0.0
    profile_shift_gear: float = 0.0
    bore_ratio: float = 0.3
    youngs_modulus: float = 2.06e11   # Pa
    poisson_ratio: float = 0.3
    density: float = 7850.0           # kg/m^3

    # ---- construction -------------------------------------------------------------
    @classmethod
    def from_config(cls, config: Mapping) -> "GearPair":
        """Build from the ``gear`` and ``material`` sections; check feasibility."""
        g, mat = config["gear"], config["material"]
        pair = cls(
            module=g["module"], teeth_pinion=g["teeth_pinion"], teeth_gear=g["teeth_gear"],
            pressure_angle=math.radians(g["pressure_angle"]), face_width=g["face_width"],
            addendum_coefficient=g["addendum_coefficient"],
            dedendum_coefficient=g["dedendum_coefficient"],
            rack_tip_radius_coefficient=g["rack_tip_radius_coefficient"],
            profile_shift_pinion=g["profile_shift_pinion"],
            profile_shift_gear=g["profile_shift_gear"], bore_ratio=g["bore_ratio"],
            youngs_modulus=mat["youngs_modulus"], poisson_ratio=mat["poisson_ratio"],
            density=mat["density"],
        )
        pair.check()
        return pair

    def check(self) -> None:
        """Raise :class:`GeometryError` naming the parameter for an impossible pair."""
        for name, z, x in (("gear.teeth_pinion", self.teeth_pinion, self.profile_shift_pinion),
                           ("gear.teeth_gear", self.teeth_gear, self.profile_shift_gear)):
            z_min = 2.0 * (self.addendum_coefficient - x) / math.sin(self.pressure_angle) ** 2
            if z < z_min - 1e-9:
                raise GeometryError(
                    f"key '{name}': value {z} teeth undercuts with profile shift {x}; "
                    f"allowed: at least {math.ceil(z_min - 1e-9)} teeth (or more profile shift)")
        for name, sa in (("gear.profile_shift_pinion", self.tip_thickness_pinion),
                         ("gear.profile_shift_gear", self.tip_thickness_gear)):
            if sa <= 0.0:
                raise GeometryError(f"key '{name}': the tooth tip is pointed (tip thickness "
                                    f"{sa * 1e3:.3f} mm); allowed: a tip thickness > 0")
        if self.xa <= 0.0 or self.yd <= 0.0:
            which = "gear.teeth_gear" if self.xa <= 0.0 else "gear.teeth_pinion"
            raise GeometryError(f"key '{which}': involute interference (contact starts inside "
                                f"the base circle, XA = {self.xa * 1e3:.3f} mm, YD = "
                                f"{self.yd * 1e3:.3f} mm); allowed: XA > 0 and YD > 0")
        for name, tip, root in (("gear.dedendum_coefficient", self.tip_radius_gear, self.root_radius_pinion),
                                ("gear.dedendum_coefficient", self.tip_radius_pinion, self.root_radius_gear)):
            clearance = self.centre_distance - tip - root
            if clearance < 0.0:
                raise GeometryError(f"key '{name}': tip/root interference, the radial clearance "
                                    f"is {clearance * 1e3:.3f} mm with value "
                                    f"{self.dedendum_coefficient}; allowed: a dedendum that "
                                    f"leaves a clearance ≥ 0")
        starts = (("gear.teeth_gear", math.hypot(self.base_radius_pinion, self.xa), self.root_radius_pinion),
                  ("gear.teeth_pinion", math.hypot(self.base_radius_gear, self.yd), self.root_radius_gear))
        for name, r_start, root in starts:
            if r_start < root:
                raise GeometryError(f"key '{name}': active contact starts at radius "
                                    f"{r_start * 1e3:.3f} mm, below the root circle "
                                    f"{root * 1e3:.3f} mm (interference); allowed: contact "
                                    f"on the involute above the root circle")
        for which, pitch, root in (("pinion", self.pitch_radius_pinion, self.root_radius_pinion),
                                   ("gear", self.pitch_radius_gear, self.root_radius_gear)):
            if self.bore_ratio * pitch >= root:   # no body left under the teeth
                raise GeometryError(
                    f"key 'gear.bore_ratio': value {self.bore_ratio} puts the {which} bore "
                    f"(radius {self.bore_ratio * pitch * 1e3:.3f} mm) on or outside its root "
                    f"circle ({root * 1e3:.3f} mm); allowed: below {root / pitch:.4f}")
        if self.contact_ratio < 1.0:
            raise GeometryError(f"key 'gear.addendum_coefficient': contact ratio "
                                f"{self.contact_ratio:.3f} < 1 with value "
                                f"{self.addendum_coefficient}; allowed: a geometry with ε ≥ 1")

    # ---- the two teeth ------------------------------------------------------------
    def tooth(self, which: str) -> ToothGeometry:
        """:class:`ToothGeometry` of the pinion (``"pinion"``/``"s"``) or gear (``"gear"``/``"p"``)."""
        if which in ("pinion", "s"):
            z, x = self.teeth_pinion, self.profile_shift_pinion
            radii = (self.pitch_radius_pinion, self.base_radius_pinion, self.tip_radius_pinion,
                     self.root_radius_pinion)
        elif which in ("gear", "p"):
            z, x = self.teeth_gear, self.profile_shift_gear
            radii = (self.pitch_radius_gear, self.base_radius_gear, self.tip_radius_gear,
                     self.root_radius_gear)
        else:
            raise ValueError(f"tooth: which={which!r}; allowed: 'pinion' or 'gear'")
        return ToothGeometry(teeth=z, module=self.module, pressure_angle=self.pressure_angle,
                             profile_shift=x, pitch_radius=radii[0], base_radius=radii[1],
                             tip_radius=radii[2], root_radius=radii[3],
                             rim_radius=self.bore_ratio * radii[0],
                             dedendum_coefficient=self.dedendum_coefficient,
                             rack_tip_radius_coefficient=self.rack_tip_radius_coefficient)

    def operating_load(self, power: float, pinion_speed_rpm: float) -> tuple[float, float]:
        """(T_s, F_N): pinion torque T_s = P / ω_s (N m) and normal load on the line of
        action F_N = T_s / r_bs (N) for power P (W) at pinion speed n_s (r/min)."""
        if power <= 0.0 or pinion_speed_rpm <= 0.0:
            raise GeometryError(f"operating load: power {power!r} W and pinion speed "
                                f"{pinion_speed_rpm!r} r/min must both be > 0")
        torque = input_torque(power, pinion_speed_rpm)
        return torque, torque / self.base_radius_pinion

    # ---- circles ------------------------------------------------------------------
    @property
    def pitch_radius_pinion(self) -> float:
        return 0.5 * self.module * self.teeth_pinion

    @property
    def pitch_radius_gear(self) -> float:
        return 0.5 * self.module * self.teeth_gear

    @property
    def base_radius_pinion(self) -> float:
        return self.pitch_radius_pinion * math.cos(self.pressure_angle)

    @property
    def base_radius_gear(self) -> float:
        return self.pitch_radius_gear * math.cos(self.pressure_angle)

    @property
    def working_pressure_angle(self) -> float:
        """α_w from inv α_w = inv α + 2 tan α (x_s + x_p)/(z_s + z_p) (zero backlash)."""
        xs = self.profile_shift_pinion + self.profile_shift_gear
        if xs == 0.0:
            return self.pressure_angle
        inv = involute(self.pressure_angle) + 2.0 * math.tan(self.pressure_angle) * xs / (
            self.teeth_pinion + self.teeth_gear)
        return _inverse_involute(inv)

    @property
    def centre_distance(self) -> float:
        return ((self.pitch_radius_pinion + self.pitch_radius_gear)
                * math.cos(self.pressure_angle) / math.cos(self.working_pressure_angle))

    @property
    def tip_radius_pinion(self) -> float:
        return self.pitch_radius_pinion + (self.addendum_coefficient + self.profile_shift_pinion) * self.module

    @property
    def tip_radius_gear(self) -> float:
        return self.pitch_radius_gear + (self.addendum_coefficient + self.profile_shift_gear) * self.module

    @property
    def root_radius_pinion(self) -> float:
        return self.pitch_radius_pinion - (self.dedendum_coefficient - self.profile_shift_pinion) * self.module

    @property
    def root_radius_gear(self) -> float:
        return self.pitch_radius_gear - (self.dedendum_coefficient - self.profile_shift_gear) * self.module

    @property
    def base_pitch(self) -> float:
        """p_b = π m cos α (m)."""
        return math.pi * self.module * math.cos(self.pressure_angle)

    def _tip_thickness(self, z: int, x: float, ra: float) -> float:
        r = 0.5 * self.module * z
        s = self.module * (0.5 * math.pi + 2.0 * x * math.tan(self.pressure_angle))
        alpha_a = math.acos(r * math.cos(self.pressure_angle) / ra)
        return 2.0 * ra * (s / (2.0 * r) + involute(self.pressure_angle) - involute(alpha_a))

    @property
    def tip_thickness_pinion(self) -> float:
        return self._tip_thickness(self.teeth_pinion, self.profile_shift_pinion, self.tip_radius_pinion)

    @property
    def tip_thickness_gear(self) -> float:
        return self._tip_thickness(self.teeth_gear, self.profile_shift_gear, self.tip_radius_gear)

    # ---- line of action, eq. (7) ---------------------------------------------------
    @property
    def xy(self) -> float:
        """Length XY of the theoretical line of action (m)."""
        return (self.base_radius_pinion + self.base_radius_gear) * math.tan(self.working_pressure_angle)

    @property
    def xa(self) -> float:
        """XA: start of active contact A measured from X (m)."""
        return self.xy - math.sqrt(self.tip_radius_gear ** 2 - self.base_radius_gear ** 2)

    @property
    def yd(self) -> float:
        """YD: end of active contact D measured from Y (m)."""
        return self.xy - math.sqrt(self.tip_radius_pinion ** 2 - self.base_radius_pinion ** 2)

    @property
    def ad(self) -> float:
        """AD: length of the path of contact (m)."""
        return self.xy - self.xa - self.yd

    @property
    def xp(self) -> float:
        """XP: pitch point measured from X (m)."""
        return self.base_radius_pinion * math.tan(self.working_pressure_angle)

    @property
    def contact_ratio(self) -> float:
        """Transverse contact ratio ε = AD / p_b."""
        return self.ad / self.base_pitch

    @property
    def max_pairs(self) -> int:
        """Largest number of tooth pairs in contact at once (⌈ε⌉)."""
        return int(math.ceil(self.contact_ratio - 1e-12))

    # ---- mesh-phase functions --------------------------------------------------------
    def path_coordinate(self, phase, pair: int):
        """s_j(φ) = (φ + j) p_b, distance from A along the path of contact (m)."""
        return (np.asarray(phase, dtype=float) + pair) * self.base_pitch

    def in_contact(self, phase, pair: int):
        """True where pair j is inside the path of contact AD (geometric, unloaded)."""
        s = self.path_coordinate(phase, pair)
        return (s >= 0.0) & (s <= self.ad)

    def friction_arms(self, phase, pair: int):
        """Friction arms (8) (L_s,j, L_p,j) in m; also the involute radii of curvature."""
        ls = self.xa + self.path_coordinate(phase, pair)
        return ls, self.xy - ls

    def direction(self, phase, pair: int):
        """Direction coefficient λ_j (10): −1 in approach (before P), +1 in recess."""
        ls, _ = self.friction_arms(phase, pair)
        return np.sign(ls - self.xp)

    def pitch_phase(self, pair: int) -> float:
        """Mesh phase at which pair j passes the pitch point (may lie outside [0, 1))."""
        return (self.xp - self.xa) / self.base_pitch - pair

    def breakpoint_phases(self) -> np.ndarray:
        """Sorted phases in [0, 1) of every time-scheduled discontinuity.

        Pair entry/exit (φ = 0 and φ = frac(ε)) and the pitch-point friction reversal of
        each pair that passes P during the period.
        """
        pts = {0.0}
        frac = self.contact_ratio - math.floor(self.contact_ratio)
        if 1e-12 < frac < 1.0 - 1e-12:
            pts.add(frac)
        for j in range(self.max_pairs):
            phi = self.pitch_phase(j)
            if 0.0 < phi < 1.0:
                pts.add(phi)
        return np.array(sorted(pts))

    # ---- kinematics, eq. (26)-(27) ----------------------------------------------------
    def surface_speeds(self, phase, pair: int, pinion_speed: float):
        """(u_s, u_p) tangential surface speeds (m/s) for pinion speed ω_s (rad/s)."""
        ls, lp = self.friction_arms(phase, pair)
        omega_p = pinion_speed * self.teeth_pinion / self.teeth_gear
        return pinion_speed * ls, omega_p * lp

    def equivalent_radius(self, phase, pair: int):
        """R = ρ_s ρ_p / (ρ_s + ρ_p) (m)."""
        ls, lp = self.friction_arms(phase, pair)
        return ls * lp / (ls + lp)

    # ---- bodies ------------------------------------------------------------------------
    def _disc(self, radius: float) -> tuple[float, float]:
        r_in = self.bore_ratio * radius
        mass = self.density * math.pi * (radius ** 2 - r_in ** 2) * self.face_width
        inertia = 0.5 * mass * (radius ** 2 + r_in ** 2)
        return mass, inertia

    @property
    def mass_pinion(self) -> float:
        """Pinion body as a disc of the pitch diameter with a bore (kg)."""
        return self._disc(self.pitch_radius_pinion)[0]

    @property
    def mass_gear(self) -> float:
        return self._disc(self.pitch_radius_gear)[0]

    @property
    def inertia_pinion(self) -> float:
        """Polar moment of inertia of the pinion body (kg m²)."""
        return self._disc(self.pitch_radius_pinion)[1]

    @property
    def inertia_gear(self) -> float:
        return self._disc(self.pitch_radius_gear)[1]
