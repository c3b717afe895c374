"""Local refinement of the best design points on the fine sweeps (Nelder–Mead in the
unit cube of the continuous parameters, categorical ones fixed at the start's), every
evaluation kept in an on-disk cache keyed by its overrides and resolution, so a killed
refinement resumes without recomputing what it finished."""

from __future__ import annotations

import json
import logging
import os
import tempfile
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
from scipy.optimize import minimize

from .evaluate import evaluate, evaluation_config, evaluation_key
from .score import score
from .space import parameters, point_overrides, point_values

log = logging.getLogger(__name__)


def write_json(payload, path: str | Path) -> None:
    """Write JSON atomically (sorted keys: same content, same bytes)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(json.dumps(payload, indent=1, sort_keys=True, allow_nan=False) + "\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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
