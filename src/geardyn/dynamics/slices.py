"""The config slices of the integrating stages: what a sweep, case, map or model-variant
job depends on, the upstream datasets it reads and the solver provenance it records.

Parse-safe (it imports only :mod:`geardyn.schema`): every stage declaration imports it.
The labels of a sweep or case (``figure``, ``panel``) are not part of an integration's
slice, so relabelling never reruns one.
"""

from __future__ import annotations

from typing import Mapping

from ..schema import subtree

LABELS = ("figure", "panel")
"""Keys of a sweep or case that place it in a figure; they never change its data."""

MODEL_SECTIONS = ("gear", "material", "operating", "dynamics", "backlash", "friction", "solver")
"""The config sections the model of an integration is built from."""


def unlabelled(entry: Mapping) -> dict:
    """A sweep or case without its figure labels."""
    return {k: v for k, v in entry.items() if k not in LABELS}


def needs_mesh_stiffness(config: Mapping) -> bool:
    """Whether the model reads the stiffness-stage dataset (``ltca_*`` stiffness or
    ``ltca`` load sharing)."""
    dyn = config["dynamics"]
    return dyn["mesh_stiffness"]["source"] != "rectangular" or dyn["load_sharing"] == "ltca"


def needs_friction_table(config: Mapping) -> bool:
    """Whether the model reads the friction-stage dataset (``friction.model: ehl``)."""
    return config["friction"]["model"] == "ehl"


def model_inputs(config: Mapping) -> tuple[str, ...]:
    """Upstream datasets an integration of this config reads."""
    return (("mesh_stiffness",) if needs_mesh_stiffness(config) else ()) + (
        ("friction_table",) if needs_friction_table(config) else ())


def model_config(config: Mapping) -> dict:
    """The config an integration depends on, and nothing else (its rule params): the
    model sections and ``solver``; of ``backlash`` the W–M settings only when the model
    is fractal; of ``friction`` the law, μ0, the friction model's sign (an EHL table
    arrives as a dataset) and the diagnostic ``gain`` only where it is not 1, so a study
    at the default has the slice, the params and the provenance it had without the key."""
    out = subtree(config, "gear", "material", "operating", "dynamics", "solver")
    b = subtree(config, "backlash")["backlash"]
    out["backlash"] = b if b["model"] != "constant" else {
        "model": b["model"], "half_backlash": b["half_backlash"]}
    f = config["friction"]
    out["friction"] = {k: f[k] for k in ("model", "coefficient", "sliding",
                                         "sliding_velocity_scale")}
    if f.get("gain", 1.0) != 1.0:
        out["friction"]["gain"] = f["gain"]
    return out


def sweep_config(config: Mapping, sweep: str) -> dict:
    """Config of one sweep's integration: the model slice and that sweep, unlabelled."""
    return {**model_config(config), "sweeps": {sweep: unlabelled(config["sweeps"][sweep])}}


def case_config(config: Mapping, case: str) -> dict:
    """Config of one case's integration: the model slice and that case, unlabelled."""
    return {**model_config(config), "case": unlabelled(config["cases"][case])}


def analysis_config(config: Mapping, sweep: str) -> dict:
    """Config of one sweep's indicators: its integration slice and ``analysis``."""
    return {**sweep_config(config, sweep), **subtree(config, "analysis")}


def solver_settings(config: Mapping) -> dict:
    """The solver provenance of an integration dataset: the method and ``solver``."""
    return {"method": "fixed-step classical RK4 on a mesh-synchronous grid with dead-zone "
                      "crossing location (geardyn.dynamics.kernel)", **config["solver"]}
