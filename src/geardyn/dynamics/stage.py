"""The dynamics stages: sweep chunks and case trajectories (docs/dynamics.md).

Both integrate the model of :mod:`.parameters` with the config slice of
:mod:`.slices`; the labels of a sweep or case (``figure``, ``panel``) are not part of an
integration's slice, so relabelling never reruns one.
"""

from __future__ import annotations

from ..stage import Output, Stage
from .slices import MODEL_SECTIONS, case_config, model_inputs, sweep_config

SWEEP_CHUNK = Stage(
    "sweep_chunk", sections=(*MODEL_SECTIONS, "sweeps"),
    entry="geardyn.dynamics.sweep:run_sweep_chunk", inputs=model_inputs,
    select=lambda config, sweep, **_: sweep_config(config, sweep),
    outputs={"chunk": Output("sweeps/{sweep}/chunk{chunk}.nc",
                             "Sweep {sweep}, chunk {chunk}")},
    help="integrate one chunk of a bifurcation sweep")

TRAJECTORY = Stage(
    "trajectory", sections=(*MODEL_SECTIONS, "cases"),
    entry="geardyn.dynamics.trajectory:run_trajectory", inputs=model_inputs,
    select=lambda config, case, **_: case_config(config, case),
    outputs={"trajectory": Output("datasets/trajectory_{case}.nc", "Trajectory of case {case}")},
    help="integrate one case and write its time history")

STAGES = (SWEEP_CHUNK, TRAJECTORY)
