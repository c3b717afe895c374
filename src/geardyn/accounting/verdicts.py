"""The verdict on one paper number (docs/accounting.md#verdicts): a pure function of the
paper's value, ours (the default model, each fit, the closest evaluated point), the
tolerance and the conflicting statement, and the counts per verdict.

In order, the first that holds:

1. ``reproduced``: the default model is within the tolerance;
2. ``reproduced by fit``: a fit of the calibration is (the default is not);
3. ``paper conflict``: the number conflicts with another statement of the paper (named),
   so no single model meets both;
4. ``not searched``: nothing but the default model was evaluated for this number (the
   calibration scores no such number, or its sweep is not among the calibration's);
5. ``reachable, not jointly``: some evaluated point is within the tolerance, no fit is;
6. ``out of reach``: no evaluated point is; the detail says by how much.

"Within" is |ours − paper| ≤ tolerance (``relation`` ``equal``), or ours ≤ paper −
tolerance for a number the paper states as "smaller" (``below``: it must fall by more
than the tolerance), both up to a relative 1e-9 of the tolerance, so a difference of
exactly the tolerance counts despite the rounding of the subtraction.
"""

from __future__ import annotations

from collections import Counter
from typing import Iterable, Mapping

REPRODUCED = "reproduced"
BY_FIT = "reproduced by fit"
CONFLICT = "paper conflict"
NOT_SEARCHED = "not searched"
REACHABLE = "reachable, not jointly"
OUT_OF_REACH = "out of reach"
VERDICTS = (REPRODUCED, BY_FIT, REACHABLE, OUT_OF_REACH, CONFLICT, NOT_SEARCHED)
"""Every verdict, in the order the tables and the figure list them."""

RELATIONS = ("equal", "below")
ROUNDING = 1.0e-9
"""Relative slack on the tolerance (the rounding of ours − paper)."""


def within(ours: float | None, paper: float | None, tolerance: float,
           relation: str = "equal") -> bool:
    """Whether ``ours`` meets the paper's number ``paper`` (same unit) to ``tolerance``
    (> 0): |ours − paper| ≤ tolerance, or ours ≤ paper − tolerance for ``below``; no
    value of ours, or no paper value, meets nothing."""
    if relation not in RELATIONS:
        raise ValueError(f"relation {relation!r}; allowed: {', '.join(RELATIONS)}")
    if not tolerance > 0:
        raise ValueError(f"tolerance {tolerance!r}; allowed: a number > 0")
    if ours is None or paper is None:
        return False
    slack = tolerance * ROUNDING
    if relation == "below":
        return ours - paper <= -tolerance + slack
    return abs(ours - paper) <= tolerance + slack


def _err(ours: float, paper: float | None) -> str:
    return f"{ours:.4g}" if paper is None else f"{ours - paper:+.3g}"


def verdict(paper: float | None, default: float | None, fits: Mapping[str, float | None],
            closest: tuple[float, str] | None, tolerance: float, *, conflict: str = "",
            searched: bool = True, relation: str = "equal") -> tuple[str, str]:
    """(verdict, detail) of one number (module docstring).

    paper : the paper's value (its unit); None where the paper states none.
    default : the default model's value, None where it finds no such boundary.
    fits : fit name → that fit's value (None: not found).
    closest : (value, point label) of the evaluated point closest to the paper (default
        and fits included), None where no evaluated point finds the boundary.
    tolerance : the tolerance (the number's unit, > 0).
    conflict : the conflicting paper statement ('' = none).
    searched : whether points other than the default model were evaluated.
    """
    if within(default, paper, tolerance, relation):
        return REPRODUCED, f"default {_err(default, paper)}"
    hits = sorted(n for n, v in fits.items() if within(v, paper, tolerance, relation))
    base = "default finds none" if default is None else f"default {_err(default, paper)}"
    if hits:
        errs = ", ".join(f"{n} {_err(fits[n], paper)}" for n in hits)
        return BY_FIT, f"fit {errs}; {base}"
    near = "" if closest is None else f"closest {_err(closest[0], paper)} ({closest[1]})"
    if conflict:
        return CONFLICT, f"conflicts with {conflict}; " + (near or base)
    if not searched:
        return NOT_SEARCHED, f"{base}; no other model evaluated"
    if closest is not None and within(closest[0], paper, tolerance, relation):
        return REACHABLE, f"{near}; no fit within {tolerance:g}"
    if closest is None or paper is None:
        return OUT_OF_REACH, "no evaluated point finds this boundary"
    miss = (closest[0] - paper + tolerance if relation == "below"
            else abs(closest[0] - paper) - tolerance)
    return OUT_OF_REACH, f"by {miss:.3g} beyond the tolerance {tolerance:g}: {near}"


def verdict_counts(verdicts: Iterable[str]) -> dict[str, int]:
    """Verdict → count, every verdict of :data:`VERDICTS` present (0 where none)."""
    counts = Counter(verdicts)
    unknown = set(counts) - set(VERDICTS)
    if unknown:
        raise ValueError(f"unknown verdicts {sorted(unknown)}; allowed: {', '.join(VERDICTS)}")
    return {v: counts.get(v, 0) for v in VERDICTS}


def count_column(v: str) -> str:
    """The column of a summary row holding the count of verdict ``v``."""
    return "n_" + v.replace(",", "").replace(" ", "_")


def summary_rows(rows: Iterable[Mapping], key: str = "figure") -> list[dict]:
    """One summary row per value of ``key`` (in order of appearance) and one overall:
    ``n_total`` and the count of each verdict (``n_reproduced``, ...) of the rows given."""
    rows = list(rows)
    groups: dict[str, list[str]] = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r["verdict"])
    groups["all"] = [r["verdict"] for r in rows]
    out = []
    for name, vs in groups.items():
        counts = verdict_counts(vs)
        out.append({key: name, "n_total": len(vs),
                    **{count_column(v): n for v, n in counts.items()}})
    return out
