"""The calibration's products from the design evaluations and the refinement:
``tables/calibration.csv`` (every evaluated point and its scores),
``tables/calibration_vs_paper.csv`` (paper / default / each fit, per number, held-out
numbers marked, conflicting claims named), ``tables/calibration_sensitivity.csv`` and the
calibrated config (a complete config, validated by :mod:`geardyn.config`)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import yaml

from ..config import validate_config
from ..io import write_text
from ..jobs import write_csv
from .jobs import read_json, validated
from .design import design
from .score import CONFLICTS, fit_scores, numbers
from .sensitivity import effects
from .space import apply, parameters, point_values


def _values(params, unit) -> dict:
    return {k: (v if isinstance(v, str) else float(v)) for k, v in point_values(params, unit).items()}


def calibration_rows(config: Mapping, design_evals: Sequence[Mapping],
                     refinement: Mapping) -> list[dict]:
    """Rows of ``calibration.csv``: the default model (fine sweeps), every design point
    (coarse) and every refinement evaluation (fine), with parameter values and scores."""
    params = parameters(config)
    default = refinement["default"]
    rows = [{"stage": "default", "fit": "", "point": "",
             "points": default["resolution"]["points"], **fit_scores(default, config)}]
    units = design(config)
    for ev in design_evals:
        rows.append({"stage": "design", "fit": "", "point": ev["point"],
                     "points": ev["resolution"]["points"],
                     **_values(params, units[ev["point"]]), **fit_scores(ev, config)})
    for name, fit in refinement["fits"].items():
        for k, h in enumerate(fit["history"]):
            ev = refinement["evaluations"][h["key"]]
            rows.append({"stage": "refine", "fit": name, "point": k,
                         "points": ev["resolution"]["points"],
                         **_values(params, h["unit"]), **fit_scores(ev, config)})
    return rows


def vs_paper_rows(config: Mapping, refinement: Mapping,
                  design_evals: Sequence[Mapping] = ()) -> list[dict]:
    """Rows of ``calibration_vs_paper.csv``: per paper number, the paper's value, the
    default model's and each fit's (fine sweeps), signed normalised errors, whether the
    number is held out of the fit, the number it conflicts with, and the smallest error
    any evaluated point reached (``closest_error``, ``closest_point``: whether any point
    of the space, design or refinement, reproduces it)."""
    cal = config["calibration"]
    cap = cal["error_cap"]
    conflicts = {}
    for a, b, why in CONFLICTS:
        conflicts[a] = f"{b}: {why}"
        conflicts[b] = f"{a}: {why}"
    table = {n["number"]: {"number": n["number"], "figure": n["figure"],
                           "parameter": n["parameter"], "unit": n["unit"], "paper": n["paper"],
                           "scale": n["scale"], "default": n["ours"], "default_error": n["error"]}
             for n in numbers(refinement["default"]["rows"], cal["scales"], cap)}
    for name, fit in refinement["fits"].items():
        best = refinement["evaluations"][fit["best"]["key"]]
        for n in numbers(best["rows"], cal["scales"], cap):
            row = table[n["number"]]
            row[name] = n["ours"]
            row[f"{name}_error"] = n["error"]
            row[f"{name}_held_out"] = int(n["figure"] not in fit["figures"])
    for row in table.values():
        row["conflicts_with"] = conflicts.get(row["number"], "")
    labelled = [("default", refinement["default"])]
    labelled += [(f"design {ev['point']}", ev) for ev in design_evals]
    labelled += [(f"refine {name} {k}", refinement["evaluations"][h["key"]])
                 for name, fit in refinement["fits"].items()
                 for k, h in enumerate(fit["history"])]
    for label, ev in labelled:
        for n in numbers(ev["rows"], cal["scales"], cap):
            row = table.get(n["number"])
            if row is None or n["ours"] is None:
                continue
            if "closest_error" not in row or abs(n["error"]) < abs(row["closest_error"]):
                row.update(closest_error=n["error"], closest_point=label)
    return list(table.values())


def sensitivity_rows(config: Mapping, design_evals: Sequence[Mapping]) -> list[dict]:
    """Rows of ``calibration_sensitivity.csv`` over the design points: the effect of each
    parameter on each paper number (paper units) and on each fit's score."""
    cal = config["calibration"]
    units = design(config)[[ev["point"] for ev in design_evals]]
    quantities: dict[str, list] = {}
    for ev in design_evals:
        for n in numbers(ev["rows"], cal["scales"], cal["error_cap"]):
            quantities.setdefault(n["number"], []).append(n["ours"])
        for k, v in fit_scores(ev, config).items():
            quantities.setdefault(k, []).append(v if np.isfinite(v) else None)
    complete = {k: v for k, v in quantities.items() if len(v) == len(design_evals)}
    return effects(parameters(config), units, complete)


def calibrated_config(config: Mapping, refinement: Mapping) -> tuple[dict, str]:
    """The calibrated study (``calibration.calibrated_fit`` applied to the config, run
    ``calibrated``) as a validated config and its YAML text with a provenance header."""
    cal = config["calibration"]
    fit = refinement["fits"][cal["calibrated_fit"]]
    base = {k: v for k, v in config.items()}
    base["run"] = "calibrated"
    cfg = apply(base, fit["best"]["overrides"])
    header = (f"# The calibrated study: fit {cal['calibrated_fit']!r} of the calibration "
              f"(figures {', '.join(fit['figures'])}; seed {cal['seed']}; score "
              f"{fit['best']['score']:.6g}, default {fit['default_score']:.6g}).\n"
              "# Written by `snakemake calibration` (docs/calibration.md); overrides applied:\n"
              + "".join(f"#   {o}\n" for o in fit["best"]["overrides"]))
    text = header + yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True, width=100)
    validate_config(yaml.safe_load(text))  # what is written reads back as a valid config
    return cfg, text


def run_report(config, inputs, outputs, *, log=None, **_):
    """Entry point of the ``calibration`` stage: the tables and the calibrated config (the
    landscape figure is its own rule: :func:`geardyn.plotting.calibration.calibration_landscape`)."""
    cfg = validated(config)
    design_evals = [read_json(v) for v in inputs["design"]]
    refinement = read_json(inputs["refinement"])
    rows = calibration_rows(cfg, design_evals, refinement)
    sens = sensitivity_rows(cfg, design_evals)
    _, text = calibrated_config(cfg, refinement)
    if outputs.get("evaluations"):
        write_csv(rows, outputs["evaluations"])
        write_csv(vs_paper_rows(cfg, refinement, design_evals), outputs["vs_paper"])
        write_csv(sens, outputs["sensitivity"])
        write_text(outputs["calibrated"], text)
    if log:
        for name, fit in refinement["fits"].items():
            log.info("fit %s: %s", name, ", ".join(f"{k}={v}" for k, v in fit["best"]["values"].items()))
    return {"rows": rows, "calibrated": text}
