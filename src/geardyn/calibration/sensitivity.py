"""Which parameter moves which boundary: a linear least-squares fit of every paper number
(and every fit score) over the design points against the parameters' unit coordinates
(a categorical parameter as one 0/1 indicator per choice after the first).  The effect of
a term is the change of the quantity across the parameter's whole range (paper units);
points where the boundary is missing are left out of that quantity's fit."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .space import Parameter


def design_matrix(params: Sequence[Parameter], units: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Regressors (intercept first) and their names, e.g. 'bore_ratio', 'friction_model=support_angle'."""
    cols, names = [np.ones(len(units))], []
    for k, p in enumerate(params):
        if p.categorical:
            picked = [p.value(u) for u in units[:, k]]
            for choice, _ in p.choices[1:]:
                cols.append(np.array([c == choice for c in picked], dtype=float))
                names.append(f"{p.name}={choice}")
        else:
            cols.append(units[:, k])
            names.append(p.name)
    return np.column_stack(cols), names


def effects(params: Sequence[Parameter], units: np.ndarray,
            quantities: Mapping[str, Sequence[float | None]]) -> list[dict]:
    """Rows of ``calibration_sensitivity.csv``: quantity, term, effect (change across the
    range), points used and the fit's R²; a quantity with too few points is skipped."""
    X, names = design_matrix(params, units)
    rows = []
    for quantity, values in quantities.items():
        y = np.array([np.nan if v is None else v for v in values], dtype=float)
        ok = np.isfinite(y)
        if ok.sum() < X.shape[1] + 2 or np.ptp(y[ok]) == 0:
            continue
        coef, *_ = np.linalg.lstsq(X[ok], y[ok], rcond=None)
        resid = y[ok] - X[ok] @ coef
        r2 = 1.0 - float(resid @ resid) / float(np.sum((y[ok] - y[ok].mean()) ** 2))
        rows += [{"quantity": quantity, "term": n, "effect": float(c), "points": int(ok.sum()),
                  "r2": r2} for n, c in zip(names, coef[1:])]
    return rows


def most_influential(rows: Sequence[Mapping], quantity: str, params: Sequence[Parameter],
                     count: int = 2) -> list[str]:
    """The ``count`` continuous parameters with the largest |effect| on ``quantity``
    (declaration order where there are too few rows)."""
    cont = [p.name for p in params if not p.categorical]
    ranked = sorted((r for r in rows if r["quantity"] == quantity and r["term"] in cont),
                    key=lambda r: -abs(r["effect"]))
    names = [r["term"] for r in ranked]
    return (names + [n for n in cont if n not in names])[:count]
