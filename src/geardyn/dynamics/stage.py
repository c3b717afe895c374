"""The dynamics stages: sweep chunks, case trajectories (docs/dynamics.md) and the
model-variant study (docs/model.md#friction-models).

All integrate the model of :mod:`.parameters` with the config slice of
:func:`.parameters.model_config`; the labels of a sweep or case (``figure``, ``panel``)
are not part of an integration's slice, so relabelling never reruns one (the variant
study keeps them: they match its sweeps to the paper's statements).
"""

from __future__ import annotations

from typing import Mapping

from ..stage import Output, Stage, open_inputs, write_output
from .parameters import model_config, needs_friction_table, needs_mesh_stiffness

LABELS = ("figure", "panel")
"""Keys of a sweep or case that place it in a figure; they never change its data."""


def solver_settings(config: Mapping) -> dict:
    """The solver provenance of an integration dataset: the method and ``solver``."""
    return {"method": "fixed-step classical RK4 on a mesh-synchronous grid with dead-zone "
                      "crossing location (geardyn.dynamics.kernel)", **config["solver"]}


def unlabelled(entry: Mapping) -> dict:
    """A sweep or case without its figure labels."""
    return {k: v for k, v in entry.items() if k not in LABELS}


def model_inputs(config: Mapping) -> tuple[str, ...]:
    """Upstream datasets an integration of this config reads."""
    return (("mesh_stiffness",) if needs_mesh_stiffness(config) else ()) + (
        ("friction_table",) if needs_friction_table(config) else ())


def variant_inputs(config: Mapping) -> tuple[str, ...]:
    """Upstream datasets a model-variant job reads: the stiffness stage's always (the
    friction-dependent stiffness variant needs it), the friction table when the config's
    friction model does."""
    return ("mesh_stiffness",) + (("friction_table",) if needs_friction_table(config) else ())


def sweep_config(config: Mapping, sweep: str) -> dict:
    """Config of one sweep's integration: the model slice and that sweep, unlabelled."""
    return {**model_config(config), "sweeps": {sweep: unlabelled(config["sweeps"][sweep])}}


def case_config(config: Mapping, case: str) -> dict:
    """Config of one case's integration: the model slice and that case, unlabelled."""
    return {**model_config(config), "case": unlabelled(config["cases"][case])}


def run_sweep_chunk(config, inputs, outputs, *, sweep, chunk, chunks=None, log=None, **_):
    """Integrate chunk ``chunk`` (of ``chunks``, default the sweep's) of ``sweep``."""
    import numpy as np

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



def variant_study_config(config: Mapping, variant: str) -> dict:
    """Config of one variant's study: the model slice, ``analysis``, ``model_variants``
    with only that variant and only the study's sweeps, labelled (editing another sweep
    or variant reruns nothing).  Validated with the variant's overrides applied, so an
    invalid override is a one-line error naming the key before any job runs."""
    from ..config import subtree
    from .variant_study import variant_config

    study = subtree(config, "analysis", "model_variants", "sweeps")
    names = study["model_variants"]["sweeps"]
    out = {**model_config(config), **study,
           "sweeps": {s: study["sweeps"][s] for s in names if s in study["sweeps"]}}
    variant_config({**out, "sweeps": study["sweeps"]}, variant)   # raises on a bad one
    out["model_variants"] = {**out["model_variants"],
                             "variants": {variant: out["model_variants"]["variants"][variant]}}
    return out


def run_model_variant(config, inputs, outputs, *, variant, log=None, **_):
    """The study sweeps of one variant, integrated and labelled, one dataset per sweep
    (``outputs['variant_sweep']``: their paths in the order of ``model_variants.sweeps``)."""
    from .variant_study import study_sweep, variant_config

    study = variant_config(config, variant)
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    paths = outputs.get("variant_sweep") or []
    paths = [paths] if isinstance(paths, str) else list(paths)   # one sweep: one path
    sweeps = []
    for k, name in enumerate(study["model_variants"]["sweeps"]):
        ds = study_sweep(study, name, mesh_stiffness=stiffness, friction_table=friction)
        if log:
            log.info("variant %s, sweep %s: %d values x %d directions, indicators agree on "
                     "%.1f %%", variant, name, ds.sizes[ds.attrs["parameter"]],
                     ds.sizes["direction"], 100 * float(ds["indicators_agree"].mean()))
        if paths:
            write_output(MODEL_VARIANT, "variant_sweep", ds, {"variant_sweep": paths[k]},
                         config={**study, "model_variant": variant},
                         solver=solver_settings(study), variant=variant, sweep=name)
        sweeps.append(ds)
    return {"variant_sweep": sweeps}


def run_model_variants_table(config, inputs, outputs, *, log=None, **_):
    """The variants against the paper: ``tables/model_variants_vs_paper.csv`` and the
    chaos-window figure, from every variant's study sweeps (variant-major order)."""
    from ..analysis.tables import write_csv
    from ..plotting.model_variants import chaos_window_figure
    from .variant_study import comparison

    (datasets,) = open_inputs(inputs, "variant_sweeps")
    datasets = datasets if isinstance(datasets, list) else [datasets]
    variants = list(config["model_variants"]["variants"])
    n = len(config["model_variants"]["sweeps"])
    rows = [r for k, v in enumerate(variants) for r in comparison(v, datasets[k * n:(k + 1) * n])]
    if outputs.get("variants_table"):
        write_csv(rows, outputs["variants_table"])
    figures = [outputs[k] for k in ("variants_pdf", "variants_png") if outputs.get(k)]
    if figures:
        chaos_window_figure(rows, variants, figures, config["figures"])
    if log:
        log.info("%d rows for %d variants", len(rows), len(variants))
    return {"variants_table": rows}


MODEL_VARIANT = Stage(
    "model_variant", sections=SWEEP_CHUNK.sections + ("analysis", "model_variants"),
    modules=("geardyn.dynamics.variant_study",),
    inputs=variant_inputs,
    select=lambda config, variant, **_: variant_study_config(config, variant),
    outputs={"variant_sweep": Output("model_variants/{variant}/{sweep}.nc",
                                     "Model variant {variant}: labelled sweep {sweep}")},
    run=run_model_variant, help="integrate and label the study sweeps of one model variant")

MODEL_VARIANTS_TABLE = Stage(
    "model_variants_table", sections=("model_variants", "figures"),
    modules=("geardyn.dynamics.variant_study", "geardyn.plotting.model_variants"),
    inputs=lambda config: ("variant_sweeps",),
    outputs={"variants_table": Output("tables/model_variants_vs_paper.csv"),
             "variants_pdf": Output("figures/model_variants_chaos.pdf"),
             "variants_png": Output("figures/model_variants_chaos.png")},
    run=run_model_variants_table,
    help="the model variants against the paper: table and chaos-window figure")

STAGES = (SWEEP_CHUNK, TRAJECTORY, MODEL_VARIANT, MODEL_VARIANTS_TABLE)
