"""The analysis stages: regime indicators per sweep chunk (with record extension), the
assembled bifurcation dataset of a sweep, and the regime tables (docs/analysis.md)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import MODEL_SECTIONS, analysis_config, model_inputs
from ..schema import subtree
from ..stage import Output, Stage


def assembly_config(config: Mapping, sweep: str) -> dict:
    """Config of an assembled sweep: as its indicators', with the sweep's figure labels
    (the assembly is the first product that carries them)."""
    out = analysis_config(config, sweep)
    out["sweeps"] = {sweep: subtree(config, "sweeps")["sweeps"][sweep]}
    return out


_SWEEP_SECTIONS = (*MODEL_SECTIONS, "sweeps", "analysis")

ANALYSE_CHUNK = Stage(
    "analyse_chunk", sections=_SWEEP_SECTIONS,
    entry="geardyn.analysis.record_extension:run_analyse_chunk",
    inputs=lambda config: model_inputs(config) + ("chunk",),
    select=lambda config, sweep, **_: analysis_config(config, sweep),
    outputs={"indicators": Output("sweeps/{sweep}/indicators{chunk}.nc",
                                  "Sweep {sweep}, chunk {chunk}: regime indicators")},
    help="regime indicators of one sweep chunk")

ASSEMBLE_SWEEP = Stage(
    "assemble_sweep", sections=_SWEEP_SECTIONS,
    entry="geardyn.analysis.labelled:run_assemble_sweep",
    inputs=lambda config: ("chunks", "indicators"),
    select=lambda config, sweep, **_: assembly_config(config, sweep),
    outputs={"bifurcation": Output("datasets/bifurcation_{sweep}.nc",
                                   "Bifurcation diagram data, sweep {sweep}")},
    help="join the chunks of a sweep and their indicators")

REGIMES = Stage(
    "regimes", sections=(), entry="geardyn.analysis.tables:run_regimes",
    inputs=lambda config: ("bifurcation",),
    outputs={"regimes": Output("tables/regimes.csv"),
             "paper": Output("tables/regimes_vs_paper.csv"),
             "disagreements": Output("tables/indicator_disagreements.csv")},
    help="regime intervals of every sweep and the paper's beside them")

STAGES = (ANALYSE_CHUNK, ASSEMBLE_SWEEP, REGIMES)
