"""The accounting stages (docs/accounting.md): the friction-gain measurement, one job per
gain (``friction_gain``, a wildcard) and its table (``friction_gain_table``), and the
table of every paper number (``paper_accounting``; its figure is a figure rule)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import MODEL_SECTIONS, model_inputs
from ..schema import subtree
from ..stage import Output, Stage


def _gain_slice(config: Mapping, gain, **_) -> dict:
    from .friction_gain import gain_slice   # parse-safe: the module imports no kernel

    return gain_slice(config, gain)


FRICTION_GAIN = Stage(
    "friction_gain", sections=(*MODEL_SECTIONS, "sweeps", "analysis", "accounting"),
    entry="geardyn.accounting.friction_gain:run_friction_gain", inputs=model_inputs,
    select=_gain_slice,
    outputs={"gain_sweep": Output("friction_gain/g{gain}/{sweep}.nc",
                                  "Friction gain {gain}: labelled sweep {sweep}")},
    help="the Fig. 9 sweeps at mu0 > 0 with the friction forces times one gain")

FRICTION_GAIN_TABLE = Stage(
    "friction_gain_table", sections=("accounting", "sweeps"),
    entry="geardyn.accounting.gain_table:run_friction_gain_table",
    inputs=lambda config: ("gain_sweep", "bifurcation"),
    select=lambda config, **_: subtree(config, "accounting", "sweeps"),
    outputs={"gain_table": Output("tables/friction_gain.csv")},
    help="the chaos onset's shift per friction gain against the paper's")

PAPER_ACCOUNTING = Stage(
    "paper_accounting", sections=("accounting", "calibration"),
    entry="geardyn.accounting.table:run_paper_accounting",
    inputs=lambda config: ("paper", "regimes", "csv", "mesh_stiffness", "evaluation",
                           "refinement", "gain_table"),
    outputs={"accounting": Output("tables/paper_accounting.csv")},
    help="every number of the paper: the default, the fits, the calibration's reach, a verdict")

STAGES = (FRICTION_GAIN, FRICTION_GAIN_TABLE, PAPER_ACCOUNTING)
