"""The analysis stages: regime indicators per sweep chunk (with record extension), the
assembled bifurcation dataset of a sweep, and the regime tables (docs/analysis.md)."""

from __future__ import annotations

from typing import Mapping

from ..dynamics.stage import model_inputs, solver_settings, sweep_config
from ..stage import Output, Stage, open_inputs, write_output


def analysis_config(config: Mapping, sweep: str) -> dict:
    """Config of one sweep's indicators: its integration slice and ``analysis``."""
    from ..config import subtree

    return {**sweep_config(config, sweep), **subtree(config, "analysis")}


def assembly_config(config: Mapping, sweep: str) -> dict:
    """Config of an assembled sweep: as its indicators', with the sweep's figure labels
    (the assembly is the first product that carries them)."""
    from ..config import subtree

    out = analysis_config(config, sweep)
    out["sweeps"] = {sweep: subtree(config, "sweeps")["sweeps"][sweep]}
    return out


def run_analyse_chunk(config, inputs, outputs, *, sweep, chunk, log=None, **_):
    """Indicators of one integrated chunk, extending records where they disagree."""
    from .record_extension import analyse_chunk

    stiffness, friction, data = open_inputs(inputs, "mesh_stiffness", "friction_table", "chunk")
    ds = analyse_chunk(data, config, mesh_stiffness=stiffness, friction_table=friction)
    if log:
        log.info("chunk %s: indicators agree on %.1f %% of %d values; %d extended", chunk,
                 100 * float(ds.indicators_agree.mean()), ds.indicators_agree.size,
                 int((ds.record_periods > data.sizes["period"]).sum()))
    write_output(ANALYSE_CHUNK, "indicators", ds, outputs, config=config,
                 solver=solver_settings(config), sweep=sweep, chunk=chunk)
    return {"indicators": ds}


def run_assemble_sweep(config, inputs, outputs, *, sweep, first_value=0, log=None, **_):
    """Join the chunks of one sweep and their indicators into its bifurcation dataset
    (``first_value`` > 0: of the part of it from that value index on, ``geardyn sweep
    --chunk``)."""
    from ..dynamics.stage import LABELS
    from ..dynamics.sweep import assemble, by_parameter
    from .record_extension import with_indicators

    chunks, indicators = open_inputs(inputs, "chunks", "indicators")
    ds = by_parameter(with_indicators(assemble(chunks, first_value),
                                      assemble(indicators, first_value)))
    ds.attrs.update({k: config["sweeps"][sweep][k] for k in LABELS})
    if log:
        log.info("assembled %d chunks, %d values; indicators agree on %.1f %%", len(chunks),
                 ds.sizes[ds.attrs["parameter"]], 100 * float(ds["indicators_agree"].mean()))
    write_output(ASSEMBLE_SWEEP, "bifurcation", ds, outputs, config=config,
                 solver=solver_settings(config), sweep=sweep)
    return {"bifurcation": ds}


def run_regimes(config, inputs, outputs, *, log=None, **_):
    """The regime tables of every assembled sweep."""
    from .tables import (DISAGREEMENT_COLUMNS, disagreement_rows, paper_rows, regimes_rows,
                         write_csv)

    (sweeps,) = open_inputs(inputs, "bifurcation")
    write_csv([r for ds in sweeps for r in regimes_rows(ds)], outputs["regimes"])
    rows = [r for ds in sweeps for r in paper_rows(ds, "up")]
    write_csv(rows, outputs["paper"])
    bad = [r for ds in sweeps for r in disagreement_rows(ds)]
    write_csv(bad, outputs["disagreements"], columns=DISAGREEMENT_COLUMNS)
    if log:
        log.info("%d sweeps, %d comparison rows, %d values whose indicators disagree",
                 len(sweeps), len(rows), len(bad))


_SWEEP_SECTIONS = ("gear", "material", "operating", "dynamics", "backlash", "friction",
                   "solver", "sweeps", "analysis")

ANALYSE_CHUNK = Stage(
    "analyse_chunk", sections=_SWEEP_SECTIONS, modules=("geardyn.analysis.record_extension",),
    inputs=lambda config: model_inputs(config) + ("chunk",),
    select=lambda config, sweep, **_: analysis_config(config, sweep),
    outputs={"indicators": Output("sweeps/{sweep}/indicators{chunk}.nc",
                                  "Sweep {sweep}, chunk {chunk}: regime indicators")},
    run=run_analyse_chunk, help="regime indicators of one sweep chunk")

ASSEMBLE_SWEEP = Stage(
    "assemble_sweep", sections=_SWEEP_SECTIONS,
    modules=("geardyn.dynamics.sweep", "geardyn.analysis.record_extension"),
    inputs=lambda config: ("chunks", "indicators"),
    select=lambda config, sweep, **_: assembly_config(config, sweep),
    outputs={"bifurcation": Output("datasets/bifurcation_{sweep}.nc",
                                   "Bifurcation diagram data, sweep {sweep}")},
    run=run_assemble_sweep, help="join the chunks of a sweep and their indicators")

REGIMES = Stage(
    "regimes", sections=(), modules=("geardyn.analysis.tables",),
    inputs=lambda config: ("bifurcation",),
    outputs={"regimes": Output("tables/regimes.csv"),
             "paper": Output("tables/regimes_vs_paper.csv"),
             "disagreements": Output("tables/indicator_disagreements.csv")},
    run=run_regimes, help="regime intervals of every sweep and the paper's beside them")

STAGES = (ANALYSE_CHUNK, ASSEMBLE_SWEEP, REGIMES)
