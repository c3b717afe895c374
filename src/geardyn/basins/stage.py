"""The basins stage: one basin picture per study of ``basins`` (docs/basins.md)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import MODEL_SECTIONS, model_config, model_inputs
from ..schema import subtree
from ..stage import Output, Stage


def basin_config(config: Mapping, basin: str, **_) -> dict:
    """Config of one basin study's job: the model slice, the ``analysis`` thresholds (not
    its record extension, which a basin study does not use) and that study."""
    analysis = {k: v for k, v in subtree(config, "analysis")["analysis"].items()
                if k != "extend_record"}
    return {**model_config(config), "analysis": analysis,
            "basins": {basin: subtree(config, "basins")["basins"][basin]}}


STAGE = Stage(
    "basins", sections=(*MODEL_SECTIONS, "analysis", "basins"),
    entry="geardyn.basins.compute:run_basins", inputs=model_inputs, select=basin_config,
    outputs={"basins": Output("datasets/basins_{basin}.nc", "Basins of attraction {basin}")},
    help="integrate a grid (and samples) of initial conditions and label their attractors")

STAGES = (STAGE,)
