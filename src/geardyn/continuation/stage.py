"""The continuation stages: each sweep's continued orbits, and the table of their
bifurcation points beside the brute-force boundaries (docs/continuation.md)."""

from __future__ import annotations

from ..dynamics.stage import SWEEP_CHUNK, model_inputs, solver_settings, sweep_config
from ..stage import Output, Stage, open_inputs, write_output


def run_continuation(config, inputs, outputs, *, sweep, max_period=2, log=None, **_):
    """Continue the periodic orbits of ``sweep`` (docs/continuation.md)."""
    from .sweep import SETTINGS, continue_sweep

    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = continue_sweep(config, sweep, stiffness, friction, max_period)
    if log:
        log.info("%d branches, %d points, %d bifurcation points", ds.sizes["branch"],
                 ds.sizes["point"], ds.sizes["bifurcation"])
    write_output(CONTINUATION, "continuation", ds, outputs, config=config,
                 solver={**solver_settings(config), "continuation": SETTINGS,
                         "max_period": max_period}, sweep=sweep)
    return {"continuation": ds}


def run_bifurcation_points(config, inputs, outputs, *, log=None, **_):
    """``tables/bifurcation_points.csv`` of every sweep."""
    from ..analysis.tables import write_csv
    from .tables import COLUMNS, bifurcation_points_rows

    conts, sweeps = open_inputs(inputs, "continuation", "bifurcation")
    rows = [r for c, s in zip(conts, sweeps) for r in bifurcation_points_rows(c, s)]
    write_csv(rows, outputs["table"], columns=COLUMNS)
    if log:
        log.info("%d rows, %d inside their brute-force cell", len(rows),
                 sum(r.get("inside", 0) for r in rows))
    return {"table": rows}


CONTINUATION = Stage(
    "continuation_sweep", sections=SWEEP_CHUNK.sections,
    modules=("geardyn.continuation.sweep",), inputs=model_inputs,
    select=lambda config, sweep, **_: sweep_config(config, sweep),
    outputs={"continuation": Output("datasets/continuation_{sweep}.nc",
                                    "Continued periodic orbits, sweep {sweep}")},
    run=run_continuation, help="continue the periodic orbits of a sweep (branches, "
                               "multipliers, bifurcation points)")

BIFURCATION_POINTS = Stage(
    "bifurcation_points", sections=(), modules=("geardyn.continuation.tables",),
    inputs=lambda config: ("continuation", "bifurcation"),
    outputs={"table": Output("tables/bifurcation_points.csv")},
    run=run_bifurcation_points,
    help="bifurcation points of every sweep's continuation beside the brute-force boundaries")

STAGES = (CONTINUATION, BIFURCATION_POINTS)
