"""``tables/paper_accounting.csv`` (docs/accounting.md): one row per number the paper
states, with where it is stated, the default model's value (the study at its resolution:
``regimes_vs_paper.csv``, ``regimes.csv``, Table 1, the stiffness stage), each
calibration fit's value, the range over every evaluated calibration point and the one
closest to the paper, the tolerance, and the verdict (:mod:`.verdicts`); two derived rows
(the friction effect as the onset's shift from μ0 = 0) with the friction gain that would
give it (``tables/friction_gain.csv``); a summary row per figure and overall.

Numbers, with the id of :func:`geardyn.calibration.score.number_id` where the calibration
scores them:

* ``interval``, ``onset``, ``jump`` statements (Figs. 9, 11, 13): each finite bound, as
  the calibration scores it (the study's from ``regimes_vs_paper.csv``);
* ``sequence`` statements: the start of the first class of the sequence nearest the
  stated value; ``mixed`` ones: the start of the windows (the classes after the first)
  nearest it; the case statements (Figs. 10, 12, 14): the value of the stated class
  nearest the case's — all from the up sweep's intervals in ``regimes.csv``, runs of
  the class as :func:`geardyn.analysis.paper_regimes.compare` takes them; the
  calibration evaluates none of these;
* Fig. 8(b) and Table 1 (:mod:`.statements`).
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Mapping, Sequence

from ..analysis.paper_regimes import CASE_STATEMENTS, CLASSES, PAPER_STATEMENTS, Statement
from ..calibration.score import BOUNDS, CONFLICTS, number_id, numbers
from ..jobs import open_inputs, write_csv
from ..sweepable import PARAMETERS
from .statements import FIG08_STIFFNESS, TABLE1_TREND
from .verdicts import VERDICTS, count_column, summary_rows, verdict

STUDY = "default (study)"
"""Label of the study's own value among the evaluated points."""
GROUP_ORDER = ("fig08", "table1", "fig09", "fig10", "fig11", "fig12", "fig13", "fig14")


def read_csv(value) -> list[dict]:
    """Rows of a CSV table (a path), or the rows themselves (the CLI chains in memory)."""
    if isinstance(value, (list, tuple)):
        return [dict(r) for r in value]
    with open(value, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _float(v):
    return None if v in ("", None) else float(v)


def tolerances(config: Mapping) -> dict[str, float]:
    """Parameter → tolerance in the paper's units (``accounting.tolerances`` is SI)."""
    return {p: float(t) * PARAMETERS[p].display_scale
            for p, t in config["accounting"]["tolerances"].items()}


def where(figure: str, panel: str) -> str:
    """'text on Fig. 9(c)': the paper reached us as prose, each figure's numbers in the
    text that discusses it."""
    return f"text on Fig. {int(figure[3:])}({panel})" if panel else f"text on Fig. {int(figure[3:])}"


def _statement_row(s: Statement, bound: str) -> dict:
    return {"figure": s.figure, "panel": s.panel, "regime": s.regime, "kind": s.kind,
            "paper_low": s.low, "paper_high": "" if s.high is None else s.high}


def statement_numbers() -> list[dict]:
    """Every number of :data:`PAPER_STATEMENTS` (module docstring): id, figure, panel,
    kind, parameter, the paper's value, the statement, and for the numbers read from
    intervals the class whose start (nearest the value) is ours."""
    out = []
    for s in PAPER_STATEMENTS:
        base = {"figure": s.figure, "panel": s.panel, "kind": s.kind, "parameter": s.parameter,
                "statement": s.text, "where": where(s.figure, s.panel)}
        if s.kind in BOUNDS:
            for bound in BOUNDS[s.kind]:
                value = s.low if bound == "low" else s.high
                if value is not None:
                    out.append({**base, "number": number_id(_statement_row(s, bound), bound),
                                "paper": float(value), "onset_of": ""})
        else:
            first, *rest = s.regime.split(">" if s.kind == "sequence" else "+")
            onset_of = first if s.kind == "sequence" else "+".join(rest)
            out.append({**base, "number": number_id(_statement_row(s, "low"), "low"),
                        "paper": float(s.low), "onset_of": onset_of})
    return out


def class_mask(codes, regime: str):
    """In-class flags of regime codes: a class of :data:`CLASSES`, or a '+'-joined union
    of them ('QP+chaos': aperiodic)."""
    import numpy as np

    if regime in CLASSES:
        return CLASSES[regime](np.asarray(codes))
    parts = regime.split("+")
    unknown = [p for p in parts if p not in CLASSES]
    if unknown:
        raise ValueError(f"unknown regime class {unknown[0]!r}; allowed: {sorted(CLASSES)}")
    return np.any([CLASSES[p](np.asarray(codes)) for p in parts], axis=0)


def class_runs(intervals: Sequence[Mapping], regime: str) -> list[tuple[float, float]]:
    """The runs (start, end) of class ``regime`` along one sweep direction from its
    intervals in ``regimes.csv`` (consecutive intervals of the class merged, as the runs
    of :func:`geardyn.analysis.regimes.runs` over the values)."""
    ivs = sorted(intervals, key=lambda r: float(r["low"]))
    inside = class_mask([int(r["code"]) for r in ivs], regime) if ivs else []
    out: list[tuple[float, float]] = []
    prev = False
    for r, flag in zip(ivs, inside):
        if flag and prev:
            out[-1] = (out[-1][0], float(r["high"]))
        elif flag:
            out.append((float(r["low"]), float(r["high"])))
        prev = bool(flag)
    return out


def nearest_start(runs, value: float) -> float | None:
    """The start of a run nearest ``value`` (None: no run)."""
    return min((a for a, _ in runs), key=lambda a: abs(a - value), default=None)


def nearest_member(runs, value: float) -> float | None:
    """The value in a run nearest ``value`` (``value`` itself inside a run; None: no run)."""
    return min((min(max(value, a), b) for a, b in runs), key=lambda x: abs(x - value),
               default=None)


def up_intervals(regimes: Sequence[Mapping], figure: str, panel: str) -> list[dict]:
    return [r for r in regimes if r["figure"] == figure and r["panel"] == panel
            and r["direction"] == "up"]


def evaluations(design_evals: Sequence[Mapping], refinement: Mapping) -> list[tuple[str, list]]:
    """(label, rows) of every evaluated calibration point, labelled as in
    ``calibration_vs_paper.csv``: the default model on the fine sweeps, each design point
    (coarse), each refinement evaluation (fine)."""
    out = [("default", refinement["default"]["rows"])]
    out += [(f"design {ev['point']}", ev["rows"]) for ev in design_evals]
    out += [(f"refine {name} {k}", refinement["evaluations"][h["key"]]["rows"])
            for name, fit in refinement["fits"].items() for k, h in enumerate(fit["history"])]
    return out


def _values(config: Mapping, rows: Sequence[Mapping]) -> dict[str, float | None]:
    cal = config["calibration"]
    return {n["number"]: n["ours"] for n in numbers(rows, cal["scales"], cal["error_cap"])}


def _conflicts() -> dict[str, str]:
    out = {}
    for a, b, why in CONFLICTS:
        out[a] = f"{b}: {why}"
        out[b] = f"{a}: {why}"
    for c in CASE_STATEMENTS:
        if c.conflicts_with:
            out[case_number(c)] = c.conflicts_with
    return out


def case_number(c) -> str:
    """The id of a case statement, e.g. 'fig10d QP case 2'."""
    return f"{c.figure}{c.panel} {c.regime} case {c.value:g}"


def _shift_pairs() -> list[tuple[Statement, Statement]]:
    """(reference, statement): the Fig. 9 chaos intervals at μ0 > 0 and the one at μ0 = 0."""
    chaos = [s for s in PAPER_STATEMENTS
             if s.figure == "fig09" and s.kind == "interval" and s.regime == "chaos"]
    return [(chaos[0], s) for s in chaos[1:]]


def shift_number(ref: Statement, s: Statement) -> str:
    return f"{s.figure}{s.panel} chaos onset shift from {ref.figure}{ref.panel} {s.low - ref.low:g}"


def fig08_value(mesh_stiffness) -> tuple[float | None, str]:
    """Ours for Fig. 8(b) (:data:`FIG08_STIFFNESS`), in %, and a description."""
    import numpy as np

    mus = [float(m) for m in mesh_stiffness["friction_coefficient"].values]
    if max(mus) <= 0.0:
        return None, "no friction coefficient > 0 in stiffness.friction_coefficients"
    k = mesh_stiffness["mesh_stiffness"]
    single = mesh_stiffness["in_contact"].sum("pair").values == 1
    rel = 100.0 * (k.sel(friction_coefficient=max(mus)).values
                   / k.sel(friction_coefficient=0.0).values - 1.0)[single]
    return float(np.max(np.abs(rel))), (f"at mu = {max(mus):g}, single contact: "
                                        f"{rel.max():+.2f} % to {rel.min():+.2f} %")


def table1_value(rows: Sequence[Mapping]) -> tuple[float | None, str]:
    """Ours for Table 1 (:data:`TABLE1_TREND`): mean at the largest D minus the smallest (µm)."""
    if not rows:
        return None, "no Table 1 rows"
    by_d = sorted(rows, key=lambda r: float(r["D"]))
    lo, hi = float(by_d[0]["mean_backlash_um"]), float(by_d[-1]["mean_backlash_um"])
    return hi - lo, (f"mean {lo:.4f} um at D = {float(by_d[0]['D']):g}, {hi:.4f} um at "
                     f"D = {float(by_d[-1]['D']):g}")


def accounting_rows(config: Mapping, *, paper: Sequence[Mapping], regimes: Sequence[Mapping],
                    table1: Sequence[Mapping], mesh_stiffness, design_evals: Sequence[Mapping],
                    refinement: Mapping, gains: Sequence[Mapping]) -> list[dict]:
    """Every row of ``tables/paper_accounting.csv`` (module docstring): the numbers, the
    two derived shifts, then the summaries (``row_type`` number / derived / summary)."""
    tol = tolerances(config)
    fits = refinement["fits"]
    fit_values = {n: _values(config, refinement["evaluations"][f["best"]["key"]]["rows"])
                  for n, f in fits.items()}
    evaluated = [(label, _values(config, rows)) for label, rows in evaluations(design_evals, refinement)]
    study = _values(config, paper)
    conflicts = _conflicts()
    rows = []

    def account(base: dict, default, *, tolerance, values=(), fit_vals=None, relation="equal"):
        """One row: the fits' values (``fit_vals``: fit → id → value), the range and
        closest point over the evaluated points (``values``: (label, id → value)) and the
        study's default, and the verdict; searched = some evaluated point has the number."""
        nid, paper_value = base["number"], base["paper"]
        fv = {n: v.get(nid) for n, v in (fit_vals or {}).items()}
        found = [(v[nid], lab) for lab, v in values if v.get(nid) is not None]
        if default is not None:
            found.append((default, STUDY))
        present = sum(1 for _, v in values if nid in v)
        closest = (min(found, key=lambda p: abs(p[0] - paper_value))
                   if found and paper_value is not None else None)
        verdict_, detail = verdict(paper_value, default, fv, closest, tolerance,
                                   conflict=conflicts.get(nid, ""), searched=present > 0,
                                   relation=relation)
        row = {"row_type": "number", **base, "tolerance": tolerance, "default": default}
        for n in fits:
            row[f"fit_{n}"] = fv.get(n)
            row[f"fit_{n}_held_out"] = int(base["figure"] not in fits[n]["figures"])
        vals = [v for v, _ in found]
        row.update(reach_low=min(vals) if vals else None, reach_high=max(vals) if vals else None,
                   evaluated=present + 1, closest=None if closest is None else closest[0],
                   closest_error=None if closest is None else closest[0] - paper_value,
                   closest_point="" if closest is None else closest[1],
                   conflicts_with=conflicts.get(nid, ""), verdict=verdict_, detail=detail)
        rows.append(row)
        return row

    for n in statement_numbers():
        p = n["parameter"]
        base = {k: n[k] for k in ("figure", "panel", "number", "kind", "parameter")}
        base.update(unit=PARAMETERS[p].ascii_unit, paper=n["paper"], statement=n["statement"],
                    where=n["where"])
        if n["onset_of"]:
            runs = class_runs(up_intervals(regimes, n["figure"], n["panel"]), n["onset_of"])
            account(base, nearest_start(runs, n["paper"]), tolerance=tol[p])
        else:
            account(base, study.get(n["number"]), tolerance=tol[p], values=evaluated,
                    fit_vals=fit_values)
    for c in CASE_STATEMENTS:
        fig, panel = c.sweep[:5], c.sweep[5:]
        runs = class_runs(up_intervals(regimes, fig, panel), c.regime)
        base = {"figure": c.figure, "panel": c.panel, "number": case_number(c), "kind": "case",
                "parameter": c.parameter, "unit": PARAMETERS[c.parameter].ascii_unit,
                "paper": c.value, "statement": c.text,
                "where": f"{where(c.figure, c.panel)}; ours: the {c.regime} value of the "
                         f"{c.sweep} up sweep nearest it"}
        account(base, nearest_member(runs, c.value), tolerance=tol[c.parameter])
    for pn, (value, description) in ((FIG08_STIFFNESS, fig08_value(mesh_stiffness)),
                                     (TABLE1_TREND, table1_value(table1))):
        base = {"figure": pn.figure, "panel": pn.panel, "number": pn.number, "kind": pn.relation,
                "parameter": pn.parameter, "unit": pn.unit, "paper": pn.paper,
                "statement": pn.text, "where": pn.where + (f"; tolerance: {pn.tolerance_source}"
                                                           if pn.tolerance_source else "")}
        row = account(base, value, tolerance=tol[pn.parameter] if pn.parameter else pn.tolerance,
                      relation=pn.relation)
        row["detail"] += f"; ours: {description}"
    gain_by_panel: dict[str, list] = {}
    for g in gains:
        gain_by_panel.setdefault(g["panel"], []).append(g)
    for ref, s in _shift_pairs():
        nid = shift_number(ref, s)
        a = number_id(_statement_row(ref, "low"), "low")
        b = number_id(_statement_row(s, "low"), "low")

        def shifted(v):
            """{nid: shift} of one point's values ({} where it lacks either number)."""
            if a not in v or b not in v:
                return {}
            return {nid: None if v[a] is None or v[b] is None else v[b] - v[a]}

        base = {"figure": s.figure, "panel": s.panel, "number": nid, "kind": "shift",
                "parameter": "omega", "unit": PARAMETERS["omega"].ascii_unit,
                "paper": s.low - ref.low,
                "statement": f"chaos onset {ref.low:g} -> {s.low:g} (panel {ref.panel} -> {s.panel})",
                "where": f"{where(ref.figure, ref.panel)} and {where(s.figure, s.panel)}"}
        row = account(base, shifted(study).get(nid), tolerance=tol["omega"],
                      values=[(lab, shifted(v)) for lab, v in evaluated],
                      fit_vals={n: shifted(v) for n, v in fit_values.items()})
        row["row_type"] = "derived"
        row.update(friction_gain_detail(gain_by_panel.get(s.panel, [])))
    order = {g: k for k, g in enumerate(GROUP_ORDER)}
    rows.sort(key=lambda r: (r["row_type"] != "number", order.get(r["figure"], len(order))))
    summaries = summary_rows([r for r in rows if r["row_type"] == "number"])
    return rows + [{"row_type": "summary", **s} for s in summaries]


def friction_gain_detail(gains: Sequence[Mapping]) -> dict:
    """The gain columns of a shift row from its rows of ``friction_gain.csv``: the smallest
    g whose shift is within the tolerance of the paper's (``friction_gain``; empty: none),
    the friction work as a fraction of the damping work at that g, and a description."""
    gains = sorted(gains, key=lambda r: float(r["gain"]))
    if not gains:
        return {"friction_gain": None, "friction_work_fraction": None,
                "friction_gain_detail": "not measured"}
    hit = next((r for r in gains if int(r["within_tolerance"])), None)
    reached = next((r for r in gains if int(r["reached"])), None)
    top = gains[-1]
    shifts = ", ".join(f"g = {float(r['gain']):g}: "
                       + (f"{float(r['shift']):+.3g}" if r["shift"] != "" else "no chaos")
                       for r in gains)
    if hit is not None:
        text = f"shift within tolerance from g = {float(hit['gain']):g} ({shifts})"
    elif reached is not None:
        text = (f"no g of the grid within tolerance; the shift passes the paper's from "
                f"g = {float(reached['gain']):g} ({shifts})")
    else:
        text = (f"no g up to {float(top['gain']):g} moves the onset by the paper's amount "
                f"({shifts}); |W_friction|/W_damping {float(top['friction_to_damping']):.3g} "
                f"at g = {float(top['gain']):g}")
    pick = hit or reached
    return {"friction_gain": None if hit is None else float(hit["gain"]),
            "friction_work_fraction": None if pick is None else float(pick["friction_to_damping"]),
            "friction_gain_detail": text}


def run_paper_accounting(config, inputs, outputs, *, log=None, **_):
    """Entry point of the ``paper_accounting`` stage: ``tables/paper_accounting.csv``
    (its figure is its own rule: :func:`geardyn.plotting.accounting.accounting_figure`)."""
    from ..calibration.jobs import read_json

    (mesh,) = open_inputs(inputs, "mesh_stiffness")
    design = inputs.get("evaluation") or []
    design = [design] if isinstance(design, (str, Path)) else list(design)
    rows = accounting_rows(
        config, paper=read_csv(inputs["paper"]), regimes=read_csv(inputs["regimes"]),
        table1=read_csv(inputs["csv"]), mesh_stiffness=mesh,
        design_evals=[read_json(d) for d in design], refinement=read_json(inputs["refinement"]),
        gains=read_csv(inputs["gain_table"]))
    if outputs.get("accounting"):
        write_csv(rows, outputs["accounting"], columns=columns(config))
    if log:
        total = next(r for r in rows if r["row_type"] == "summary" and r["figure"] == "all")
        log.info("%d numbers: %s", total["n_total"],
                 ", ".join(f"{v} {total[count_column(v)]}" for v in VERDICTS))
    return {"accounting": rows}


def columns(config: Mapping) -> list[str]:
    """The columns of ``paper_accounting.csv`` (the fits' from ``calibration.fits``)."""
    fits = [c for n in config["calibration"]["fits"] for c in (f"fit_{n}", f"fit_{n}_held_out")]
    return ["row_type", "figure", "panel", "number", "kind", "parameter", "unit", "paper",
            "statement", "where", "tolerance", "default", *fits, "reach_low", "reach_high",
            "evaluated", "closest", "closest_error", "closest_point", "conflicts_with",
            "verdict", "detail", "friction_gain", "friction_work_fraction",
            "friction_gain_detail", "n_total", *[count_column(v) for v in VERDICTS]]
