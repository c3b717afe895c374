"""SI configuration → the dimensionless model of eq. (35)–(37) (docs/model.md#dynamics).

This module is the one place where SI becomes dimensionless.  Notation (docs/model.md#dynamics):
x_i = r_bi θ_i, m_es = I_s/r_bs², m_ep = I_p/r_bp², m_e = m_es m_ep/(m_es + m_ep),
ω_n = sqrt(K_m/m_e), τ = ω_n t, displacement scale b_c, Ω = ω_h/ω_n,
F̄_m = T_s/(r_bs K_m b_c), ζ_m = C_m/(2 m_e ω_n), k̄(φ) = K(φ)/K_m,
k̄_ij = K_ij/(m_i ω_n²), c̄_ij = C_ij/(m_i ω_n), r_i = m_e/m_i,
Γ(φ) = m_e Σ_j c_j μ_j λ_j (L_s,j r_bs/I_s + L_p,j r_bp/I_p), S(φ) = Σ_j c_j μ_j λ_j.

State vector (10, dimensionless, ′ = d/dτ):
``[X_sp, X_sp′, Y_s, Y_s′, Y_p, Y_p′, X_s, X_s′, X_p, X_p′]``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Mapping

import numpy as np

from ..errors import ConfigError
from ..geometry import GearPair, input_torque
from ..sweepable import PARAMETERS
from .slices import needs_friction_table, needs_mesh_stiffness

STATE_NAMES = ("x_sp", "x_sp_velocity", "y_s", "y_s_velocity", "y_p", "y_p_velocity",
               "x_s", "x_s_velocity", "x_p", "x_p_velocity")
STATE_LONG_NAMES = (
    "dimensionless relative displacement along the line of action X_sp/b_c (eq. (36))",
    "dimensionless relative velocity dX_sp/dtau",
    "dimensionless pinion displacement along the line of action Y_s/b_c",
    "dimensionless pinion velocity dY_s/dtau",
    "dimensionless gear displacement along the line of action Y_p/b_c",
    "dimensionless gear velocity dY_p/dtau",
    "dimensionless pinion displacement in the friction direction X_s/b_c",
    "dimensionless pinion velocity dX_s/dtau",
    "dimensionless gear displacement in the friction direction X_p/b_c",
    "dimensionless gear velocity dX_p/dtau",
)

@dataclass(frozen=True)
class SupportGroups:
    """Dimensionless support stiffness, damping and half clearance of one direction."""

    stiffness: float
    damping: float
    clearance: float


@dataclass(frozen=True)
class GearModel:
    """Everything the dimensionless equations (37) need, plus the SI scales.

    Construct with :meth:`from_config`; derive a variant for one sweep value with
    :meth:`with_scalar`.  Phase functions (stiffness, load shares, friction) are
    evaluated by :mod:`geardyn.dynamics.phase_tables`.
    """

    pair: GearPair
    # SI scales
    mean_mesh_stiffness: float        # K_m, N/m
    equivalent_mass: float            # m_e, kg
    natural_frequency: float          # ω_n, rad/s
    displacement_scale: float         # b_c, m
    input_torque: float               # T_s, N m
    # dimensionless groups, eq. (37)
    omega: float                      # Ω
    static_force: float               # F̄_m
    mesh_damping: float               # ζ_m
    mass_ratio_pinion: float          # r_s
    mass_ratio_gear: float            # r_p
    support_pinion_x: SupportGroups
    support_pinion_y: SupportGroups
    support_gear_x: SupportGroups
    support_gear_y: SupportGroups
    half_backlash: float              # b̄_h (constant part)
    friction_coefficient: float       # μ0
    ste_amplitudes: tuple             # ē_b
    ste_phases: tuple                 # φ_b, rad
    # phase-function settings (plain data, see tables.py)
    stiffness_source: str = "rectangular"
    double_to_single_ratio: float = 1.8
    stiffness_harmonics: tuple = ()   # (κ_a, ψ_a) pairs for ltca_fourier
    stiffness_table: tuple = ()       # K(φ)/K_m samples on a uniform grid (ltca_table)
    load_sharing: str = "linear"
    load_share_table: tuple = ()      # (pair, phase) samples for ltca load sharing
    backlash_model: str = "constant"
    backlash_settings: Mapping = field(default_factory=dict)
    inertia_pinion: float = 0.0
    inertia_gear: float = 0.0
    base_radius_pinion: float = 0.0
    base_radius_gear: float = 0.0
    mesh_damping_ratio: float = 0.05
    mesh_damping_mass: str = "equivalent"
    friction_dependent_stiffness: bool = False
    stiffness_by_friction: tuple = ()    # (μ, K_m,μ/K_m,0, harmonics, table/K_m,0) per μ
    friction_model: str = "coulomb"
    friction_table: object = field(default=None, compare=False, repr=False)  # EHL μ table
    # friction models (docs/model.md "Friction models"); the defaults give eq. (37)
    friction_sliding: str = "rigid"   # sign of friction: rigid kinematics or dynamic sliding
    sliding_velocity_scale: float = 1.0  # v̄_ε = v_ε/(b_c ω_n) of the regularised sign
    support_axis_angle: float = 0.0   # β, rad: support axes against (LOA, friction direction)
    # diagnostic factor g on the friction forces and moments (friction.gain; 1 = the model)
    friction_gain: float = 1.0

    @property
    def uses_variant_kernel(self) -> bool:
        """True when a friction-model term beyond eq. (37) is on (:mod:`.friction_models`)."""
        return self.friction_sliding == "dynamic" or self.support_axis_angle != 0.0

    # ------------------------------------------------------------------------------
    @classmethod
    def from_config(cls, config: Mapping, mesh_stiffness=None, friction_table=None) -> "GearModel":
        """Build from a validated config; ``mesh_stiffness`` is the stiffness-stage
        dataset used by the ``ltca_*`` stiffness sources and ``ltca`` load sharing (the
        workflow passes its file; without it the stage is computed here, ~0.05 s).
        ``friction_table`` is the friction-stage dataset, required by ``friction.model:
        ehl``."""
        pair = GearPair.from_config(config)
        dyn, op = config["dynamics"], config["operating"]
        ms = dyn["mesh_stiffness"]
        source = ms["source"]
        if mesh_stiffness is None and needs_mesh_stiffness(config):
            if "stiffness" not in config:
                raise ConfigError(f"key 'dynamics.mesh_stiffness.source': value {source!r} "
                                  "needs the mesh-stiffness dataset or the 'stiffness' section")
            from ..stiffness.mesh import compute_mesh_stiffness

            mesh_stiffness = compute_mesh_stiffness(config)
        harmonics: tuple = ()
        table: tuple = ()
        stiffness_by_friction: tuple = ()
        share_table: tuple = ()
        if source == "rectangular":
            k_mean = float(ms["mean"])
        else:
            sel = mesh_stiffness.sel(friction_coefficient=0.0, method="nearest")
            k_mean = float(sel["stiffness_mean"])
            if source == "ltca_fourier":
                n = int(ms.get("harmonics", sel.sizes["harmonic"]))
                harmonics = tuple(zip(sel["stiffness_harmonic_amplitude"].values[:n].tolist(),
                                      sel["stiffness_harmonic_phase"].values[:n].tolist()))
            table = tuple((sel["mesh_stiffness"].values / k_mean).tolist())
            if ms.get("friction_dependent"):
                by_friction = []
                for mu in mesh_stiffness["friction_coefficient"].values.tolist():
                    v = mesh_stiffness.sel(friction_coefficient=mu)
                    n = sel.sizes["harmonic"]
                    by_friction.append((
                        float(mu), float(v["stiffness_mean"]) / k_mean,
                        tuple(zip(v["stiffness_harmonic_amplitude"].values[:n].tolist(),
                                  v["stiffness_harmonic_phase"].values[:n].tolist())),
                        tuple((v["mesh_stiffness"].values / k_mean).tolist())))
                stiffness_by_friction = tuple(by_friction)
        if dyn["load_sharing"] == "ltca":
            sel = mesh_stiffness.sel(friction_coefficient=0.0, method="nearest")
            share_table = tuple(map(tuple, sel["load_share"].values.tolist()))

        m_es = pair.inertia_pinion / pair.base_radius_pinion ** 2
        m_ep = pair.inertia_gear / pair.base_radius_gear ** 2
        m_e = m_es * m_ep / (m_es + m_ep)
        omega_n = math.sqrt(k_mean / m_e)
        b_c = dyn["displacement_scale"]
        torque = input_torque(op["power"], op["pinion_speed"])
        m_s, m_p = pair.mass_pinion, pair.mass_gear

        def support(side: Mapping, axis: str, mass: float) -> SupportGroups:
            k = side[f"stiffness_{axis}"]
            c = 2.0 * side[f"damping_ratio_{axis}"] * math.sqrt(k * mass)
            return SupportGroups(k / (mass * omega_n ** 2), c / (mass * omega_n),
                                 side[f"clearance_{axis}"] / b_c)

        friction_model = config["friction"]["model"]
        if needs_friction_table(config) and friction_table is None:
            raise ConfigError("key 'friction.model': value 'ehl' needs the friction table "
                              "(intermediate/friction_table.nc, geardyn friction-table)")
        sp, sg = dyn["supports"]["pinion"], dyn["supports"]["gear"]
        ste = dyn["transmission_error"]
        model = cls(
            pair=pair, mean_mesh_stiffness=k_mean, equivalent_mass=m_e,
            natural_frequency=omega_n, displacement_scale=b_c, input_torque=torque,
            omega=dyn["omega"], static_force=torque / (pair.base_radius_pinion * k_mean * b_c),
            mesh_damping=0.0, mass_ratio_pinion=m_e / m_s, mass_ratio_gear=m_e / m_p,
            support_pinion_x=support(sp, "x", m_s), support_pinion_y=support(sp, "y", m_s),
            support_gear_x=support(sg, "x", m_p), support_gear_y=support(sg, "y", m_p),
            half_backlash=config["backlash"]["half_backlash"] / b_c,
            friction_coefficient=config["friction"]["coefficient"],
            ste_amplitudes=tuple(h["amplitude"] / b_c for h in ste),
            ste_phases=tuple(h.get("phase", 0.0) for h in ste),
            stiffness_source=source, double_to_single_ratio=ms["double_to_single_ratio"],
            stiffness_harmonics=harmonics, stiffness_table=table,
            friction_dependent_stiffness=bool(stiffness_by_friction),
            stiffness_by_friction=stiffness_by_friction,
            load_sharing=dyn["load_sharing"], load_share_table=share_table,
            backlash_model=config["backlash"]["model"],
            backlash_settings=dict(config["backlash"]),
            inertia_pinion=pair.inertia_pinion, inertia_gear=pair.inertia_gear,
            base_radius_pinion=pair.base_radius_pinion, base_radius_gear=pair.base_radius_gear,
            mesh_damping_mass=dyn["mesh_damping_mass"],
            friction_model=friction_model,
            friction_table=friction_table if friction_model == "ehl" else None,
            friction_sliding=config["friction"]["sliding"],
            sliding_velocity_scale=config["friction"]["sliding_velocity_scale"] / (b_c * omega_n),
            support_axis_angle=math.radians(dyn["support_axis_angle"]),
            # a slice without the key is a model without a gain (dynamics.slices.model_config)
            friction_gain=config["friction"].get("gain", 1.0),
        )
        return model.with_scalar("mesh_damping_ratio", dyn["mesh_damping_ratio"])

    def with_scalar(self, name: str, value: float) -> "GearModel":
        """The model with one scalar study parameter (SI units) replaced."""
        if name == "omega":
            return replace(self, omega=float(value))
        if name == "half_backlash":
            # the fractal series' offset defaults to the half backlash: keep them together
            settings = {**self.backlash_settings, "half_backlash": float(value)}
            return replace(self, half_backlash=float(value) / self.displacement_scale,
                           backlash_settings=settings)
        if name == "friction_coefficient":
            return replace(self, friction_coefficient=float(value))
        if name == "ste_amplitude":
            amps = (float(value) / self.displacement_scale,) + tuple(self.ste_amplitudes[1:])
            phases = self.ste_phases if self.ste_phases else (0.0,)
            return replace(self, ste_amplitudes=amps, ste_phases=phases)
        if name == "mesh_damping_ratio":
            # eq. (5): C_m = 2 ζ sqrt(K_m m); ζ_m = C_m / (2 m_e ω_n)
            if self.mesh_damping_mass == "equivalent":
                mass = self.equivalent_mass
            else:
                m_s, m_p = self.pair.mass_pinion, self.pair.mass_gear
                mass = m_s * m_p / (m_s + m_p)
            c_m = 2.0 * value * math.sqrt(self.mean_mesh_stiffness * mass)
            return replace(self, mesh_damping_ratio=float(value),
                           mesh_damping=c_m / (2.0 * self.equivalent_mass * self.natural_frequency))
        raise ConfigError(f"unknown scalar parameter {name!r}; allowed: "
                          + ", ".join(PARAMETERS))

    def with_scalars(self, values: Mapping[str, float]) -> "GearModel":
        m = self
        for k, v in values.items():
            m = m.with_scalar(k, v)
        return m

    # ------------------------------------------------------------------------------
    def groups(self) -> dict[str, float]:
        """The dimensionless groups of eq. (37) and the SI scales (stored in datasets)."""
        g = {
            "omega": self.omega, "static_force": self.static_force,
            "mesh_damping": self.mesh_damping, "mass_ratio_pinion": self.mass_ratio_pinion,
            "mass_ratio_gear": self.mass_ratio_gear, "half_backlash": self.half_backlash,
            "friction_coefficient": self.friction_coefficient,
            "mean_mesh_stiffness_N_per_m": self.mean_mesh_stiffness,
            "equivalent_mass_kg": self.equivalent_mass,
            "natural_frequency_rad_per_s": self.natural_frequency,
            "displacement_scale_m": self.displacement_scale,
            "input_torque_N_m": self.input_torque,
            "contact_ratio": self.pair.contact_ratio,
        }
        if self.friction_gain != 1.0:   # recorded only where it acts
            g["friction_gain"] = self.friction_gain
        for name, s in (("pinion_x", self.support_pinion_x), ("pinion_y", self.support_pinion_y),
                        ("gear_x", self.support_gear_x), ("gear_y", self.support_gear_y)):
            g[f"support_stiffness_{name}"] = s.stiffness
            g[f"support_damping_{name}"] = s.damping
            g[f"support_clearance_{name}"] = s.clearance
        for b, (a, p) in enumerate(zip(self.ste_amplitudes, self.ste_phases), start=1):
            g[f"ste_amplitude_{b}"] = a
            g[f"ste_phase_{b}"] = p
        return g

    def pinion_speed_rpm(self, omega: float | None = None) -> float:
        """Pinion speed (r/min) that corresponds to Ω: ω_s = Ω ω_n / Z_s."""
        om = self.omega if omega is None else omega
        return om * self.natural_frequency / self.pair.teeth_pinion * 60.0 / (2.0 * math.pi)

    def parameter_vector(self) -> np.ndarray:
        """Constants of the kernel, in the order of ``kernel.P_*`` indices."""
        s = (self.support_pinion_y, self.support_gear_y, self.support_pinion_x, self.support_gear_x)
        return np.array([
            self.static_force, 2.0 * self.mesh_damping, self.mass_ratio_pinion, self.mass_ratio_gear,
            s[0].stiffness, s[0].damping, s[0].clearance,
            s[1].stiffness, s[1].damping, s[1].clearance,
            s[2].stiffness, s[2].damping, s[2].clearance,
            s[3].stiffness, s[3].damping, s[3].clearance,
        ], dtype=np.float64)

    def static_equilibrium(self) -> np.ndarray:
        """Static state for the mean stiffness, no friction, no error (exact for k̄ = 1)."""
        f_m = self.static_force
        y = np.zeros(10)
        ys = -(self.support_pinion_y.clearance + self.mass_ratio_pinion * f_m / self.support_pinion_y.stiffness)
        yp = self.support_gear_y.clearance + self.mass_ratio_gear * f_m / self.support_gear_y.stiffness
        delta = self.half_backlash + f_m
        y[0] = delta - ys + yp
        y[2], y[4] = ys, yp
        return y
