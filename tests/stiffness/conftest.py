"""Shared fixtures of the stiffness tests."""

import math

import pytest

from geardyn.config import load_config


@pytest.fixture
def iso_set_config():
    """Config builder of one ISO 6336-1 comparison set (docs/stiffness-checks.md#against-iso-6336-1): face width
    10 modules, load F_t/b = 200 N/mm (above ISO's low-load correction), 64 positions, no
    friction variants; ``stiffness`` keys (e.g. ``contact_model="weber"``) override the
    defaults (Palmov contact, Sainsot foundation)."""
    def build(zs, zp, m, xs=0.0, xp=0.0, **stiffness):
        b = 10 * m
        power = 200.0 * b * 1e3 * 0.5 * m * zs * 5000 * 2 * math.pi / 60
        return load_config(None, [
            f"gear.teeth_pinion={zs}", f"gear.teeth_gear={zp}", f"gear.module={m}",
            f"gear.profile_shift_pinion={xs}", f"gear.profile_shift_gear={xp}",
            f"gear.face_width={b}", f"operating.power={power}",
            "stiffness.friction_coefficients=[]", "stiffness.positions=64",
            *(f"stiffness.{k}={v}" for k, v in stiffness.items())])
    return build
