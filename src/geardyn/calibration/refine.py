"""Local refinement of the best design points on the fine sweeps (Nelder–Mead in the
unit cube of the continuous parameters, categorical ones fixed at the start's), every
evaluation kept in an on-disk cache keyed by its overrides and resolution, so a killed
refinement resumes without recomputing what it finished."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
from scipy.optimize import minimize

from ..jobs import open_inputs
from ..schema import declared_order
from .evaluate import evaluate, evaluation_config, evaluation_key
from .jobs import read_json, validated, write_json
from .score import score
from .space import parameters, point_overrides, point_values

log = logging.getLogger(__name__)


class EvaluationCache:
    """Evaluations on disk, one JSON file per key (:func:`evaluation_key`)."""

    def __init__(self, directory: str | Path):
        self.directory = Path(directory)
        self.computed = 0  # evaluations computed (not read) by this instance

    def get(self, config: Mapping, overrides: Sequence[str], resolution: Mapping,
            friction_table=None) -> dict:
        key = evaluation_key(evaluation_config(config, overrides, resolution))
        path = self.directory / f"{key}.json"
        if path.is_file():
            return json.loads(path.read_text(encoding="utf-8"))
        result = evaluate(config, overrides, resolution, friction_table)
        write_json(result, path)
        self.computed += 1
        return result


def refine(config: Mapping, start: Sequence[float], figures: Sequence[str],
           cache: EvaluationCache, friction_table=None, evaluations: int | None = None) -> list[dict]:
    """Nelder–Mead from unit point ``start`` on the score of ``figures`` (fine sweeps), at
    most ``evaluations`` (default ``calibration.refine.max_evaluations``; 1 = the start
    only).  Returns every evaluation in the order made: unit point, values, overrides,
    key, score."""
    cal = config["calibration"]
    params = parameters(config)
    cont = [i for i, p in enumerate(params) if not p.categorical]
    x0 = np.asarray(start, dtype=float)
    history: list[dict] = []

    def full(x):
        u = x0.copy()
        u[cont] = np.clip(x, 0.0, 1.0)
        return u

    def entry(u):
        ov = point_overrides(params, u)
        ev = cache.get(config, ov, cal["fine"], friction_table)
        s = score(ev["rows"], figures, cal["scales"], cal["error_cap"])
        history.append({"unit": [float(v) for v in u], "values": point_values(params, u),
                        "overrides": ov, "key": ev["key"], "score": s})
        log.info("refinement evaluation %d: score %.4g (%s)", len(history), s, ev["key"])
        return s

    budget = cal["refine"]["max_evaluations"] if evaluations is None else evaluations
    if not cont or budget <= 1:
        entry(x0)
        return history
    step = cal["refine"]["initial_step"]
    xs = x0[cont]
    simplex = [xs] + [xs + step * np.eye(len(cont))[k] * (1 if xs[k] + step <= 1 else -1)
                      for k in range(len(cont))]
    minimize(lambda x: entry(full(x)), xs, method="Nelder-Mead",
             bounds=[(0.0, 1.0)] * len(cont),
             options={"maxfev": budget, "initial_simplex": simplex,
                      "xatol": 1e-3, "fatol": 1e-6})
    return history


def run_refine(config, inputs, outputs, *, log=None, cache_dir=None, **_):
    """Entry point of the ``calibration_refine`` stage: refine the best design points of every fit on the fine sweeps; evaluate the default
    model there too. Evaluations are cached in ``cache_dir`` (default: ``cache/`` beside
    the output)."""
    cfg = validated(config)
    cal = cfg["calibration"]
    (friction,) = open_inputs(inputs, "friction_table")
    design_evals = [read_json(v) for v in inputs["design"]]
    if cache_dir is None:
        cache_dir = Path(outputs["refinement"]).parent / "cache"
    cache = EvaluationCache(cache_dir)
    default = cache.get(cfg, [], cal["fine"], friction)
    evaluations = {default["key"]: default}
    fits = {}
    for name in declared_order(cal["fits"], "calibration.fits"):
        figures = cal["fits"][name]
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
