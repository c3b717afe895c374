"""The scalar study parameters a sweep may sweep and a sweep or case may ``set``: the one
registry that the dynamics, the figures and the paper tables read.

Each entry: the parameter's name (``sweeps.*.parameter``), the config key whose value it
replaces, its CF long name and SI unit, the unit of the paper's figures and tables with
the factor from SI to it, and its axis label and symbol.  The schema's list of scalars
(``sweeps.schema.yaml``, ``$defs.scalars``) must name the same parameters with the same
units; tests/test_sweepable.py checks it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SweepParameter:
    name: str
    config_key: str       # the key a sweep value replaces (dotted; [0] = first list item)
    long_name: str        # CF long_name of the swept coordinate
    unit: str             # SI unit (CF)
    display_unit: str     # unit of the paper's figures and tables
    display_scale: float  # SI value × display_scale = value in display_unit
    label: str            # axis label (matplotlib mathtext), without unit
    symbol: str           # short symbol for legends and captions
    display_format: str   # format of one value in display_unit, unit included

    @property
    def ascii_unit(self) -> str:
        """The display unit in ASCII (CSV tables): µm → um."""
        return self.display_unit.replace("µ", "u")

    def display(self, si_value: float) -> str:
        return self.display_format.format(si_value * self.display_scale)


PARAMETERS = {p.name: p for p in (
    SweepParameter("omega", "dynamics.omega",
                   "dimensionless mesh frequency Omega = omega_h/omega_n", "1", "1", 1.0,
                   r"dimensionless speed $\Omega = \omega_h/\omega_n$", "Ω", "{:.2f}"),
    SweepParameter("half_backlash", "backlash.half_backlash", "half backlash b_h", "m", "µm",
                   1.0e6, r"half backlash $b_h$", "b_h", "{:.0f} µm"),
    SweepParameter("friction_coefficient", "friction.coefficient",
                   "Coulomb friction coefficient mu_0", "1", "1", 1.0,
                   r"Coulomb friction coefficient $\mu_0$", "μ0", "{:.2f}"),
    SweepParameter("mesh_damping_ratio", "dynamics.mesh_damping_ratio", "mesh damping ratio zeta",
                   "1", "1", 1.0, r"mesh damping ratio $\zeta$", "ζ", "{:.2f}"),
    SweepParameter("ste_amplitude", "dynamics.transmission_error[0].amplitude",
                   "amplitude of the first static transmission error harmonic", "m", "µm",
                   1.0e6, r"transmission error amplitude $e_1$", "e_1", "{:.1f} µm"),
)}
