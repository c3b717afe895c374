"""The dynamics stages: sweep chunks and case trajectories (docs/dynamics.md).

Both integrate the model of :mod:`.parameters` with the config slice of
:func:`.parameters.model_config`; the labels of a sweep or case (``figure``, ``panel``)
are not part of it, so relabelling never reruns an integration.
"""

from __future__ import annotations

from typing import Mapping

from ..stage import Output, Stage, open_inputs, write_output
from .parameters import model_config, needs_friction_table, needs_mesh_stiffness

LABELS = ("figure", "panel")
"""Keys of a sweep or case that place it in a figure; they never change its data."""


def unlabelled(entry: Mapping) -> dict:
    """A sweep or case without its figure labels."""
    return {k: v for k, v in entry.items() if k not in LABELS}


def model_inputs(config: Mapping) -> tuple[str, ...]:
    """Upstream datasets an integration of this config reads."""
    return (("mesh_stiffness",) if needs_mesh_stiffness(config) else ()) + (
        ("friction_table",) if needs_friction_table(config) else ())


def sweep_config(config: Mapping, sweep: str) -> dict:
    """Config of one sweep's integration: the model slice and that sweep, unlabelled."""
    return {**model_config(config), "sweeps": {sweep: unlabelled(config["sweeps"][sweep])}}


def case_config(config: Mapping, case: str) -> dict:
    """Config of one case's integration: the model slice and that case, unlabelled."""
    return {**model_config(config), "case": unlabelled(config["cases"][case])}


def run_sweep_chunk(config, inputs, outputs, *, sweep, chunk, chunks=None, log=None, **_):
    """Integrate chunk ``chunk`` (of ``chunks``, default the sweep's) of ``sweep``."""
    import numpy as np

    from .simulate import solver_settings
    from .sweep import sweep_chunk

    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    ds = sweep_chunk(config, sweep, int(chunk), chunks, mesh_stiffness=stiffness,
                     friction_table=friction)
    if log:
        codes, counts = np.unique(ds.status.values, return_counts=True)
        log.info("chunk %d: %d values x %d directions, status counts %s", int(chunk),
                 ds.sizes["value"], ds.sizes["direction"],
                 dict(zip(codes.tolist(), counts.tolist())))
    write_output(SWEEP_CHUNK, "chunk", ds, outputs, config=config,
                 solver=solver_settings(config), sweep=sweep, chunk=int(chunk))
    return {"chunk": ds}


def run_trajectory(config, inputs, outputs, *, case, log=None, **_):
    """Integrate one case from the static equilibrium and keep its time history."""
    from .simulate import solver_settings
    from .sweep import point, trajectory_dataset

    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    model, res = point(config, config["case"]["set"], stiffness, record_trajectory=True,
                       friction_table=friction)
    ds = trajectory_dataset(model, res, case)
    write_output(TRAJECTORY, "trajectory", ds, outputs, config=config,
                 solver=solver_settings(config), case=case)
    return {"trajectory": ds}


SWEEP_CHUNK = Stage(
    "sweep_chunk", sections=("gear", "material", "operating", "dynamics", "backlash",
                             "friction", "solver", "sweeps"),
    modules=("geardyn.dynamics.sweep",), inputs=model_inputs,
    select=lambda config, sweep, **_: sweep_config(config, sweep),
    outputs={"chunk": Output("sweeps/{sweep}/chunk{chunk}.nc",
                             "Sweep {sweep}, chunk {chunk}")},
    run=run_sweep_chunk, help="integrate one chunk of a bifurcation sweep")

TRAJECTORY = Stage(
    "trajectory", sections=("gear", "material", "operating", "dynamics", "backlash",
                            "friction", "solver", "cases"),
    modules=("geardyn.dynamics.sweep",), inputs=model_inputs,
    select=lambda config, case, **_: case_config(config, case),
    outputs={"trajectory": Output("datasets/trajectory_{case}.nc", "Trajectory of case {case}")},
    run=run_trajectory, help="integrate one case and write its time history")

STAGES = (SWEEP_CHUNK, TRAJECTORY)
