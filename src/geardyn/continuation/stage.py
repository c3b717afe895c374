"""The continuation stages: each sweep's continued orbits (:mod:`.sweep`), and the table
of their bifurcation points beside the brute-force boundaries (:mod:`.tables`;
docs/continuation.md)."""

from __future__ import annotations

from ..dynamics.slices import MODEL_SECTIONS, model_inputs, sweep_config
from ..stage import Output, Stage

CONTINUATION = Stage(
    "continuation_sweep", sections=(*MODEL_SECTIONS, "sweeps"),
    entry="geardyn.continuation.sweep:run_continuation", inputs=model_inputs,
    select=lambda config, sweep, **_: sweep_config(config, sweep),
    outputs={"continuation": Output("datasets/continuation_{sweep}.nc",
                                    "Continued periodic orbits, sweep {sweep}")},
    help="continue the periodic orbits of a sweep (branches, multipliers, bifurcation points)")

BIFURCATION_POINTS = Stage(
    "bifurcation_points", sections=(), entry="geardyn.continuation.tables:run_bifurcation_points",
    inputs=lambda config: ("continuation", "bifurcation"),
    outputs={"table": Output("tables/bifurcation_points.csv")},
    help="bifurcation points of every sweep's continuation beside the brute-force boundaries")

STAGES = (CONTINUATION, BIFURCATION_POINTS)
