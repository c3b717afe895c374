"""The friction gain the paper needs (docs/model.md#friction-gain): the Fig. 9 speed sweeps
at μ0 > 0 (``accounting.friction_gain.sweeps``, as configured: the paper resolution in
config/config.yaml) with every friction force and moment multiplied by g
(``friction.gain``), one job per g of ``accounting.friction_gain.gains``, labelled by
:mod:`geardyn.analysis`; and their table, ``tables/friction_gain.csv``: per g and sweep the
chaos onset (up sweep, as ``regimes_vs_paper.csv``), its shift from the μ0 = 0 onset of
the study (``reference``, where g does nothing) beside the paper's shift (1.81 → 1.99 →
2.42: +0.18, +0.61), and the work per mesh period of friction and of damping at the
paper's onset.  With Coulomb friction, g at μ0 is the model at μ0' = g μ0 exactly
(:func:`geardyn.dynamics.phase_tables.friction_magnitudes`)."""

from __future__ import annotations

import copy
from typing import Mapping

from ..analysis.paper_regimes import paper_statements
from ..dynamics.slices import model_config
from ..errors import ConfigError
from ..jobs import StageOutputs, open_inputs, write_output
from ..schema import subtree

WORK_KEYS = ("input", "damping", "friction")


def gain_name(gain: float) -> str:
    """The file name part of one gain, e.g. '4' for 4.0, '0.5' (``friction_gain/g{gain}``)."""
    return f"{float(gain):g}"


def chaos_statement(config: Mapping, sweep: str, key: str):
    """The paper's chaos interval of sweep ``sweep``'s figure panel (a Fig. 9 speed sweep),
    or a one-line error naming ``key``."""
    spec = config["sweeps"].get(sweep)
    if spec is None:
        raise ConfigError(f"key '{key}': value {sweep!r} is not a sweep of the config; "
                          f"allowed: {', '.join(config['sweeps']) or 'none'}")
    found = [s for s in paper_statements(spec["figure"], spec["panel"])
             if s.kind == "interval" and s.regime == "chaos" and s.parameter == "omega"]
    if spec["parameter"] != "omega" or not found:
        raise ConfigError(f"key '{key}': sweep {sweep!r} ({spec['figure']}{spec['panel']}) has "
                          "no chaos onset of the paper in Omega; allowed: the speed sweeps of "
                          "Fig. 9")
    return found[0]


def gain_slice(config: Mapping, gain, **_) -> dict:
    """Config of one gain's job: the model slice with ``friction.gain`` = ``gain``, the
    analysis and the gain sweeps with their labels (their rows match the paper's), and
    ``accounting.friction_gain``.  A gain not in ``gains`` is a one-line error."""
    fg = subtree(config, "accounting")["accounting"]["friction_gain"]
    g = float(gain)
    if g not in [float(x) for x in fg["gains"]]:
        raise ConfigError(f"friction gain {gain!r} is not in 'accounting.friction_gain.gains'; "
                          f"allowed: {', '.join(gain_name(x) for x in fg['gains'])}")
    for s in (*fg["sweeps"], fg["reference"]):
        chaos_statement(config, s, "accounting.friction_gain.sweeps")
    sweeps = subtree(config, "sweeps")["sweeps"]
    out = {**model_config(config), **subtree(config, "analysis"),
           "sweeps": {s: sweeps[s] for s in fg["sweeps"]}, "accounting": {"friction_gain": fg}}
    out["friction"]["gain"] = g
    return out


def gain_study(config: Mapping) -> dict:
    """The validated study of one gain's slice (:func:`gain_slice`): its sweeps only."""
    from ..config import validate_config

    cfg = copy.deepcopy(dict(config))
    cfg.update(cases={}, maps={})
    return validate_config(cfg)


def run_friction_gain(config, inputs, outputs, *, gain, log=None, **_):
    """Entry point of the ``friction_gain`` stage: the gain sweeps at one g, integrated and
    labelled, one dataset each (``outputs['gain_sweep']``, in the order of
    ``accounting.friction_gain.sweeps``) with the mean work per mesh period of input,
    damping and friction at the paper's chaos onset of its panel."""
    import numpy as np

    from ..analysis.labelled import labelled_sweeps
    from ..dynamics.parameters import GearModel
    from ..dynamics.slices import solver_settings
    from ..model_variants.study import work_per_period

    study = gain_study(config)
    g = float(study["friction"]["gain"])
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    paths = outputs.get("gain_sweep") or []
    paths = [paths] if isinstance(paths, str) else list(paths)
    base = GearModel.from_config(study, stiffness, friction)
    names = study["accounting"]["friction_gain"]["sweeps"]
    out = []
    for k, (name, ds) in enumerate(zip(names, labelled_sweeps(study, stiffness, friction))):
        omega = chaos_statement(study, name, "accounting.friction_gain.sweeps").low
        model = base.with_scalars(study["sweeps"][name].get("set", {})).with_scalar("omega", omega)
        work = work_per_period(model, study["solver"], int(study["solver"]["recorded_periods"]))
        for key in WORK_KEYS:
            ds[f"work_{key}"] = ((), np.float64(work[key]), {
                "units": "1", "long_name": f"mean {key} work per mesh period on the vibration at "
                                           f"Omega = {omega:g}, in units of K_m b_c^2"})
        ds.attrs.update(friction_gain=g, work_omega=omega)
        if log:
            log.info("gain %g, sweep %s: friction/damping work %.4g at Omega = %g", g, name,
                     abs(work["friction"]) / work["damping"], omega)
        if paths:
            write_output("gain_sweep", ds, StageOutputs({"gain_sweep": paths[k]}, outputs.titles),
                         config=study, solver=solver_settings(study), gain=gain_name(g),
                         sweep=name)
        out.append(ds)
    return {"gain_sweep": out}
