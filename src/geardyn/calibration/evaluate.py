"""One evaluation of the calibration: the calibration sweeps of a modified config at a
stated resolution, integrated in-process and labelled by :mod:`geardyn.analysis`, reduced
to the rows of ``regimes_vs_paper.csv`` (our boundary beside each paper statement).

The sweeps of one swept parameter (the three μ0 of Fig. 9, ...) are cut into
``chunks`` sub-ranges (one chain each, with a warm-up ``overlap``) and every chain of them
— sweeps × directions × sub-ranges — advances in one
:func:`geardyn.analysis.labelled.labelled_sweeps` batch, so the batch fills the kernel's
SIMD lanes.  The mesh stiffness is computed per evaluation (the bore ratio changes it).
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from typing import Mapping, Sequence

from ..analysis.labelled import labelled_sweeps
from ..analysis.tables import paper_rows
from ..config import at_resolution
from ..dynamics.slices import needs_friction_table, needs_mesh_stiffness
from ..jobs import open_inputs
from .design import design, design_overrides
from .jobs import validated, write_json
from .sections import EVALUATION_SECTIONS
from .space import apply

RESOLUTION_KEYS = ("points", "chunks", "overlap", "transient_periods", "recorded_periods",
                   "extend_record")
ROW_KEYS = ("sweep", "figure", "panel", "parameter", "unit", "kind", "regime",
            "paper_statement", "paper_low", "paper_high", "ours_low", "ours_high", "ours")


def evaluation_config(config: Mapping, overrides: Sequence[str], resolution: Mapping) -> dict:
    """The validated study config of one evaluation: the overrides applied, only the
    calibration sweeps at the given resolution (its sub-ranges are its chunks, one chain
    each), its solver periods and record extension (:func:`geardyn.config.at_resolution`)."""
    base = {k: config[k] for k in (*EVALUATION_SECTIONS, "sweeps") if k in config}
    return apply(at_resolution(base, config["calibration"]["sweeps"], resolution), overrides)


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


def evaluate(config: Mapping, overrides: Sequence[str], resolution: Mapping,
             friction_table=None) -> dict:
    """One evaluation: the overrides, the resolution and, per paper statement of the
    calibration sweeps, our boundary (the up sweep, as ``regimes_vs_paper.csv``)."""
    cfg = evaluation_config(config, overrides, resolution)
    stiffness = None
    if needs_mesh_stiffness(cfg):
        from ..stiffness.mesh import compute_mesh_stiffness

        stiffness = compute_mesh_stiffness(cfg)
    if friction_table is None and needs_friction_table(cfg):
        from ..friction.table import build_friction_table

        friction_table = build_friction_table(cfg)
    rows = [{k: r[k] for k in ROW_KEYS}
            for ds in labelled_sweeps(cfg, stiffness, friction_table) for r in paper_rows(ds)]
    return {"key": evaluation_key(cfg), "overrides": list(overrides),
            "resolution": {k: resolution[k] for k in RESOLUTION_KEYS}, "rows": rows}


def run_point(config, inputs, outputs, *, point, log=None, **_):
    """Entry point of the ``calibration_point`` stage: evaluate design point ``point`` on
    the coarse sweeps."""
    cfg = validated(config)
    (friction,) = open_inputs(inputs, "friction_table")
    k = int(point)
    if k >= cfg["calibration"]["design_points"]:
        raise ValueError(f"design point {k}: allowed 0..{cfg['calibration']['design_points'] - 1}")
    ev = evaluate(cfg, design_overrides(cfg, k), cfg["calibration"]["coarse"], friction)
    ev.update(point=k, unit=[float(u) for u in design(cfg)[k]])
    if outputs.get("evaluation"):
        write_json(ev, outputs["evaluation"])
    if log:
        log.info("design point %d: %d paper statements compared", k, len(ev["rows"]))
    return {"evaluation": ev}
