"""Labelled sweeps: integrated chunks joined with their regime indicators, indexed by the
swept parameter and carrying their figure labels — the layout of the bifurcation
datasets, which the paper tables (:mod:`.tables`, :mod:`.paper_regimes`) read.

Two ways in, one layout out: :func:`assemble_sweep` joins a sweep's chunk and indicator
datasets (the workflow's ``assemble_sweep`` stage), :func:`labelled_sweeps` integrates
and analyses sweeps in-process at whatever resolution their config states (the
model-variant study, the calibration's evaluations), every chain of the sweeps of one
swept parameter in one kernel batch with its warm-up
(:func:`geardyn.dynamics.sweep.run_chunks`), so the SIMD lanes are full.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping, Sequence

from ..dynamics.slices import LABELS, solver_settings
from ..jobs import open_inputs, write_output

if TYPE_CHECKING:
    import xarray as xr


def labelled(chunks: xr.Dataset, indicators: xr.Dataset, sweep: Mapping) -> xr.Dataset:
    """A sweep's integration joined with its indicators, indexed by the swept parameter,
    with the sweep's figure labels as attributes (the paper statements it is matched to)."""
    from ..dynamics.sweep import by_parameter
    from .record_extension import with_indicators

    ds = by_parameter(with_indicators(chunks, indicators))
    ds.attrs.update({k: sweep[k] for k in LABELS})
    return ds


def labelled_sweeps(config: Mapping, mesh_stiffness=None, friction_table=None) -> list[xr.Dataset]:
    """Every sweep of ``config`` (validated; its ``chunks``, ``chains`` and ``overlap`` as
    stated), integrated in one batch per swept parameter, analysed with ``analysis`` and
    labelled, in the order of ``config['sweeps']``."""
    from ..dynamics.parameters import GearModel
    from ..dynamics.sweep import ChunkJob, assemble, run_chunks
    from .record_extension import analyse_chunk

    model = GearModel.from_config(config, mesh_stiffness, friction_table)
    by_param: dict[str, list[str]] = {}
    for name, sweep in config["sweeps"].items():
        by_param.setdefault(sweep["parameter"], []).append(name)
    out = {}
    for names in by_param.values():
        jobs = [ChunkJob(model.with_scalars(config["sweeps"][name].get("set", {})), name,
                         config["sweeps"][name], k)
                for name in names for k in range(config["sweeps"][name]["chunks"])]
        pieces: dict[str, list] = {}
        for job, ds in zip(jobs, run_chunks(jobs, config["solver"])):
            pieces.setdefault(job.name, []).append(ds)
        for name, parts in pieces.items():
            ds = assemble(parts)
            one = {**config, "sweeps": {name: config["sweeps"][name]}}
            out[name] = labelled(ds, analyse_chunk(ds, one, mesh_stiffness, friction_table),
                                 config["sweeps"][name])
    return [out[n] for n in config["sweeps"]]


def assemble_sweep(chunks: Sequence[xr.Dataset], indicators: Sequence[xr.Dataset],
                   sweep: Mapping, first_value: int = 0) -> xr.Dataset:
    """The bifurcation dataset of a sweep from its chunk and indicator datasets
    (``first_value`` > 0: of the part of it from that value index on)."""
    from ..dynamics.sweep import assemble

    return labelled(assemble(chunks, first_value), assemble(indicators, first_value), sweep)


def run_assemble_sweep(config, inputs, outputs, *, sweep, first_value=0, log=None, **_):
    """Entry point of the ``assemble_sweep`` stage (``geardyn sweep --chunk``: from
    ``first_value`` on)."""
    chunks, indicators = open_inputs(inputs, "chunks", "indicators")
    ds = assemble_sweep(chunks, indicators, config["sweeps"][sweep], first_value)
    if log:
        log.info("assembled %d chunks, %d values; indicators agree on %.1f %%", len(chunks),
                 ds.sizes[ds.attrs["parameter"]], 100 * float(ds["indicators_agree"].mean()))
    write_output("bifurcation", ds, outputs, config=config, solver=solver_settings(config),
                 sweep=sweep)
    return {"bifurcation": ds}
