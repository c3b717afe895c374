"""The calibration stages (docs/calibration.md): one evaluation per design point
(``calibration_point``, a wildcard, so the workflow caches, resumes and parallelises
them), the refinement of the best points per fit on finer sweeps (``calibration_refine``,
one job, an on-disk evaluation cache beside its output) and the products
(``calibration``)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

from ..stage import Output, Stage, open_inputs
from .sections import EVALUATION_SECTIONS


def _evaluation_slice(config: Mapping) -> dict:
    from ..config import subtree

    out = subtree(config, *EVALUATION_SECTIONS)
    sweeps = subtree(config, "sweeps")["sweeps"]  # with figure labels: they match statements
    out["sweeps"] = {s: sweeps[s] for s in config["calibration"]["sweeps"] if s in sweeps}
    return out


def point_config(config: Mapping, point=None, **_) -> dict:
    """Config of one design evaluation: the model, the calibration sweeps and the design."""
    from ..config import subtree

    cal = subtree(config, "calibration")["calibration"]
    return {**_evaluation_slice(config), "calibration": {
        k: cal[k] for k in ("seed", "design_points", "sweeps", "coarse", "parameters")}}


def refine_config(config: Mapping, **_) -> dict:
    """Config of the refinement: the model, the calibration sweeps, all of ``calibration``."""
    from ..config import subtree

    return {**_evaluation_slice(config), **subtree(config, "calibration")}


def calibration_inputs(config: Mapping) -> tuple[str, ...]:
    """The friction table when the config's friction model reads it (the mesh stiffness is
    recomputed per evaluation: the bore ratio changes it)."""
    from ..dynamics.parameters import needs_friction_table

    return ("friction_table",) if needs_friction_table(config) else ()


def point_name(point: int) -> str:
    return f"{int(point):04d}"


def _validated(config: Mapping) -> dict:
    from ..config import validate_config

    return validate_config(json.loads(json.dumps(dict(config))))


def _read_json(value):
    if isinstance(value, Mapping):  # already an evaluation (the CLI chains in memory)
        return value
    return json.loads(Path(value).read_text(encoding="utf-8"))


def run_point(config, inputs, outputs, *, point, log=None, **_):
    """Evaluate design point ``point`` on the coarse sweeps."""
    from .design import design, design_overrides
    from .evaluate import evaluate
    from .refine import write_json

    cfg = _validated(config)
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


def run_refine(config, inputs, outputs, *, log=None, cache_dir=None, **_):
    """Refine the best design points of every fit on the fine sweeps; evaluate the default
    model there too. Evaluations are cached in ``cache_dir`` (default: ``cache/`` beside
    the output)."""
    from .refine import EvaluationCache, refine, write_json
    from .score import score

    cfg = _validated(config)
    cal = cfg["calibration"]
    (friction,) = open_inputs(inputs, "friction_table")
    design_evals = [_read_json(v) for v in inputs["design"]]
    if cache_dir is None:
        cache_dir = Path(outputs["refinement"]).parent / "cache"
    cache = EvaluationCache(cache_dir)
    default = cache.get(cfg, [], cal["fine"], friction)
    evaluations = {default["key"]: default}
    fits = {}
    for name, figures in cal["fits"].items():
        def coarse(ev):
            s = score(ev["rows"], figures, cal["scales"], cal["error_cap"])
            return (s, ev["point"])
        ranked = sorted(design_evals, key=coarse)[:max(cal["refine"]["starts"], 1)]
        history = []
        for ev in ranked:
            history += refine(cfg, ev["unit"], figures, cache, friction,
                              evaluations=1 if cal["refine"]["starts"] == 0 else None)
        for h in history:
            evaluations[h["key"]] = cache.get(cfg, h["overrides"], cal["fine"], friction)
        best = min(history, key=lambda h: h["score"])
        fits[name] = {"figures": list(figures), "starts": [ev["point"] for ev in ranked],
                      "history": history, "best": best,
                      "default_score": score(default["rows"], figures, cal["scales"],
                                             cal["error_cap"])}
        if log:
            log.info("fit %s: score %.4g (default %.4g) after %d evaluations", name,
                     best["score"], fits[name]["default_score"], len(history))
    payload = {"default": default, "fits": fits, "evaluations": evaluations}
    if outputs.get("refinement"):
        write_json(payload, outputs["refinement"])
    if log:
        log.info("refinement: %d evaluations computed, the others read from %s",
                 cache.computed, cache_dir)
    return {"refinement": payload, "refinement_computed": cache.computed}


def run_report(config, inputs, outputs, *, log=None, **_):
    """The calibration's tables, landscape figure and calibrated config."""
    from ..analysis.tables import write_csv
    from ..plotting.calibration import landscape_figure
    from .report import calibrated_config, calibration_rows, sensitivity_rows, vs_paper_rows
    from .sensitivity import most_influential
    from .space import parameters

    cfg = _validated(config)
    cal = cfg["calibration"]
    design_evals = [_read_json(v) for v in inputs["design"]]
    refinement = _read_json(inputs["refinement"])
    rows = calibration_rows(cfg, design_evals, refinement)
    sens = sensitivity_rows(cfg, design_evals)
    _, text = calibrated_config(cfg, refinement)
    if outputs.get("evaluations"):
        write_csv(rows, outputs["evaluations"])
        write_csv(vs_paper_rows(cfg, refinement, design_evals), outputs["vs_paper"])
        write_csv(sens, outputs["sensitivity"])
        Path(outputs["calibrated"]).write_text(text, encoding="utf-8")
        axes = most_influential(sens, f"score_{cal['calibrated_fit']}", parameters(cfg))
        landscape_figure(rows, list(cal["fits"]), axes, [outputs["pdf"], outputs["png"]],
                         cfg.get("figures"), log_axes={p.name for p in parameters(cfg) if p.log})
    if log:
        for name, fit in refinement["fits"].items():
            log.info("fit %s: %s", name, ", ".join(f"{k}={v}" for k, v in fit["best"]["values"].items()))
    return {"rows": rows, "calibrated": text}


CALIBRATION_POINT = Stage(
    "calibration_point", sections=(*EVALUATION_SECTIONS, "sweeps", "calibration"),
    modules=("geardyn.calibration.evaluate", "geardyn.calibration.design"),
    inputs=calibration_inputs, select=point_config, run=run_point,
    outputs={"evaluation": Output("calibration/design/point{point}.json")},
    help="evaluate one design point of the calibration")

CALIBRATION_REFINE = Stage(
    "calibration_refine", sections=(*EVALUATION_SECTIONS, "sweeps", "calibration"),
    modules=("geardyn.calibration.refine",),
    inputs=calibration_inputs, select=refine_config, run=run_refine,
    outputs={"refinement": Output("calibration/refinement.json")},
    help="refine the best design points of every fit")

CALIBRATION = Stage(
    "calibration", sections=(), modules=("geardyn.calibration.report",
                                         "geardyn.plotting.calibration"),
    select=lambda config, **_: _plain(config), run=run_report,
    outputs={"evaluations": Output("tables/calibration.csv"),
             "vs_paper": Output("tables/calibration_vs_paper.csv"),
             "sensitivity": Output("tables/calibration_sensitivity.csv"),
             "calibrated": Output("calibration/calibrated.yaml"),
             "pdf": Output("figures/calibration_landscape.pdf"),
             "png": Output("figures/calibration_landscape.png")},
    help="the calibration's tables, figure and calibrated config")


def _plain(config: Mapping) -> dict:
    """The whole config as builtins: the calibrated config is a complete study."""
    return json.loads(json.dumps(dict(config)))


STAGES = (CALIBRATION_POINT, CALIBRATION_REFINE, CALIBRATION)
