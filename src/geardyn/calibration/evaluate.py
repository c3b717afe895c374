"""One evaluation of the calibration: the calibration sweeps of a modified config at a
stated resolution, integrated in-process and labelled by :mod:`geardyn.analysis`, reduced
to the rows of ``regimes_vs_paper.csv`` (our boundary beside each paper statement).

The sweeps of one swept parameter (the three μ0 of Fig. 9, ...) are cut into
``chunks`` sub-ranges (one chain each, with a warm-up ``overlap``) and every chain of them
— sweeps × directions × sub-ranges — advances in one
:func:`geardyn.dynamics.sweep.run_chunks` batch, so the batch fills the kernel's SIMD
lanes.
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from typing import Mapping, Sequence

from ..analysis.record_extension import analyse_chunk, with_indicators
from ..analysis.tables import paper_rows
from ..dynamics.parameters import GearModel
from ..dynamics.stage import LABELS, SWEEP_CHUNK
from ..dynamics.sweep import ChunkJob, assemble, by_parameter, run_chunks
from ..commands import upstream_datasets
from .sections import EVALUATION_SECTIONS
from .space import apply

RESOLUTION_KEYS = ("points", "chunks", "overlap", "transient_periods", "recorded_periods",
                   "extend_record")
ROW_KEYS = ("sweep", "figure", "panel", "parameter", "unit", "kind", "regime",
            "paper_statement", "paper_low", "paper_high", "ours_low", "ours_high", "ours")


def evaluation_config(config: Mapping, overrides: Sequence[str], resolution: Mapping) -> dict:
    """The validated study config of one evaluation: the overrides applied, only the
    calibration sweeps at the given resolution, its solver periods and record extension."""
    cal = config["calibration"]
    base = {k: config[k] for k in EVALUATION_SECTIONS if k in config}
    # the resolution's sub-ranges are its chunks, one chain each (not the study's split)
    base["sweeps"] = {s: {**config["sweeps"][s], "points": resolution["points"],
                          "chunks": resolution["chunks"], "chains": 1,
                          "overlap": resolution["overlap"]}
                      for s in cal["sweeps"]}
    base["cases"] = {}
    base["solver"] = {**config["solver"], "transient_periods": resolution["transient_periods"],
                      "recorded_periods": resolution["recorded_periods"]}
    base["analysis"] = {**config.get("analysis", {}), "extend_record": resolution["extend_record"]}
    return apply(base, overrides)


@lru_cache(maxsize=None)
def _code_digest() -> str:
    from ..stage import module_digest

    return module_digest("geardyn.calibration.evaluate")


def evaluation_key(cfg: Mapping) -> str:
    """Cache key of an evaluation: SHA-256 (16 hex digits) of its whole validated config
    (:func:`evaluation_config`) and of the code that computes it, so a changed model,
    resolution or code never reads a stale evaluation."""
    text = json.dumps({"config": cfg, "code": _code_digest()}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def labelled_sweeps(cfg: Mapping, friction_table=None) -> list:
    """Every sweep of ``cfg``, integrated (one batched call per swept parameter) and
    labelled: datasets in the layout of the bifurcation datasets."""
    given = {"friction_table": friction_table} if friction_table is not None else {}
    inputs = upstream_datasets(SWEEP_CHUNK, cfg, given)
    stiffness, friction = inputs.get("mesh_stiffness"), inputs.get("friction_table")
    model = GearModel.from_config(cfg, stiffness, friction)
    by_param: dict[str, list[str]] = {}
    for name, sweep in cfg["sweeps"].items():
        by_param.setdefault(sweep["parameter"], []).append(name)
    out = {}
    for names in by_param.values():
        jobs = [ChunkJob(model.with_scalars(cfg["sweeps"][name].get("set", {})), name,
                         cfg["sweeps"][name], k)
                for name in names for k in range(cfg["sweeps"][name]["chunks"])]
        pieces: dict[str, list] = {}
        for job, ds in zip(jobs, run_chunks(jobs, cfg["solver"])):
            pieces.setdefault(job.name, []).append(ds)
        for name, parts in pieces.items():
            ds = assemble(parts)
            one = {**cfg, "sweeps": {name: cfg["sweeps"][name]}}
            ds = by_parameter(with_indicators(ds, analyse_chunk(ds, one, stiffness, friction)))
            ds.attrs.update({k: cfg["sweeps"][name][k] for k in LABELS})
            out[name] = ds
    return [out[n] for n in cfg["sweeps"]]


def evaluate(config: Mapping, overrides: Sequence[str], resolution: Mapping,
             friction_table=None) -> dict:
    """One evaluation: the overrides, the resolution and, per paper statement of the
    calibration sweeps, our boundary (the up sweep, as ``regimes_vs_paper.csv``)."""
    cfg = evaluation_config(config, overrides, resolution)
    rows = [{k: r[k] for k in ROW_KEYS}
            for ds in labelled_sweeps(cfg, friction_table) for r in paper_rows(ds)]
    return {"key": evaluation_key(cfg), "overrides": list(overrides),
            "resolution": {k: resolution[k] for k in RESOLUTION_KEYS}, "rows": rows}
