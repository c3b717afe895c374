"""The model-variant stages: one variant's study sweeps (:mod:`.study`) and the table of
all variants against the paper (:mod:`.table`; docs/model_variants.md); the table's
figure is a figure rule (:mod:`geardyn.plotting.model_variants`).

A variant's slice keeps the sweeps' labels: they match its sweeps to the paper's
statements.
"""

from __future__ import annotations

from typing import Mapping

from ..dynamics.slices import MODEL_SECTIONS, model_config, needs_friction_table
from ..schema import subtree
from ..stage import Output, Stage


def variant_inputs(config: Mapping) -> tuple[str, ...]:
    """Upstream datasets a model-variant job reads: the stiffness stage's always (the
    friction-dependent stiffness variant needs it), the friction table when the config's
    friction model does."""
    return ("mesh_stiffness",) + (("friction_table",) if needs_friction_table(config) else ())


def variant_study_config(config: Mapping, variant: str) -> dict:
    """Config of one variant's study: the model slice, ``analysis``, ``model_variants``
    with only that variant and only the study's sweeps, labelled (editing another sweep
    or variant reruns nothing).  Validated with the variant's overrides applied, so an
    invalid override is a one-line error naming the key before any job runs."""
    from .study import variant_config

    study = subtree(config, "analysis", "model_variants", "sweeps")
    names = study["model_variants"]["sweeps"]
    out = {**model_config(config), **study,
           "sweeps": {s: study["sweeps"][s] for s in names if s in study["sweeps"]}}
    variant_config({**out, "sweeps": study["sweeps"]}, variant)   # raises on a bad one
    out["model_variants"] = {**out["model_variants"],
                             "variants": {variant: out["model_variants"]["variants"][variant]}}
    return out


MODEL_VARIANT = Stage(
    "model_variant", sections=(*MODEL_SECTIONS, "sweeps", "analysis", "model_variants"),
    entry="geardyn.model_variants.study:run_model_variant", inputs=variant_inputs,
    select=lambda config, variant, **_: variant_study_config(config, variant),
    outputs={"variant_sweep": Output("model_variants/{variant}/{sweep}.nc",
                                     "Model variant {variant}: labelled sweep {sweep}")},
    help="integrate and label the study sweeps of one model variant")

MODEL_VARIANTS_TABLE = Stage(
    "model_variants_table", sections=("model_variants",),
    entry="geardyn.model_variants.table:run_model_variants_table",
    inputs=lambda config: ("variant_sweeps",),
    outputs={"variants_table": Output("tables/model_variants_vs_paper.csv")},
    help="the model variants against the paper: their table")

STAGES = (MODEL_VARIANT, MODEL_VARIANTS_TABLE)
