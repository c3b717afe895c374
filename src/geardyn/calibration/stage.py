"""The calibration stages (docs/calibration.md): one evaluation per design point
(``calibration_point``, a wildcard, so the workflow caches, resumes and parallelises
them), the refinement of the best points per fit on finer sweeps (``calibration_refine``,
one job, an on-disk evaluation cache beside its output) and the products
(``calibration``)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import needs_friction_table
from ..schema import subtree
from ..stage import Output, Stage
from .sections import EVALUATION_SECTIONS


def _evaluation_slice(config: Mapping) -> dict:
    out = subtree(config, *EVALUATION_SECTIONS)
    sweeps = subtree(config, "sweeps")["sweeps"]  # with figure labels: they match statements
    out["sweeps"] = {s: sweeps[s] for s in config["calibration"]["sweeps"] if s in sweeps}
    return out


def point_config(config: Mapping, point=None, **_) -> dict:
    """Config of one design evaluation: the model, the calibration sweeps and the design."""
    cal = subtree(config, "calibration")["calibration"]
    return {**_evaluation_slice(config), "calibration": {
        k: cal[k] for k in ("seed", "design_points", "sweeps", "coarse", "parameters")}}


def refine_config(config: Mapping, **_) -> dict:
    """Config of the refinement: the model, the calibration sweeps, all of ``calibration``."""
    return {**_evaluation_slice(config), **subtree(config, "calibration")}


def calibration_inputs(config: Mapping) -> tuple[str, ...]:
    """The friction table when the config's friction model reads it (the mesh stiffness is
    recomputed per evaluation: the bore ratio changes it)."""
    return ("friction_table",) if needs_friction_table(config) else ()


def point_name(point: int) -> str:
    return f"{int(point):04d}"


CALIBRATION_POINT = Stage(
    "calibration_point", sections=(*EVALUATION_SECTIONS, "sweeps", "calibration"),
    entry="geardyn.calibration.evaluate:run_point",
    inputs=calibration_inputs, select=point_config,
    outputs={"evaluation": Output("calibration/design/point{point}.json")},
    help="evaluate one design point of the calibration")

CALIBRATION_REFINE = Stage(
    "calibration_refine", sections=(*EVALUATION_SECTIONS, "sweeps", "calibration"),
    entry="geardyn.calibration.refine:run_refine",
    inputs=calibration_inputs, select=refine_config,
    outputs={"refinement": Output("calibration/refinement.json")},
    help="refine the best design points of every fit")

CALIBRATION = Stage(
    "calibration", sections=(), entry="geardyn.calibration.report:run_report",
    select=lambda config, **_: dict(config),
    outputs={"evaluations": Output("tables/calibration.csv"),
             "vs_paper": Output("tables/calibration_vs_paper.csv"),
             "sensitivity": Output("tables/calibration_sensitivity.csv"),
             "calibrated": Output("calibration/calibrated.yaml")},
    help="the calibration's tables and calibrated config")

STAGES = (CALIBRATION_POINT, CALIBRATION_REFINE, CALIBRATION)
