"""``tables/friction_gain.csv`` (docs/model.md#friction-gain): per friction gain g and
sweep (:mod:`.friction_gain`) the chaos onset of the up sweep, as in
``regimes_vs_paper.csv``, its shift from the μ0 = 0 onset of the study beside the paper's
shift, and the work per mesh period of friction and damping."""

from __future__ import annotations

from typing import Mapping, Sequence

from ..jobs import open_inputs, write_csv
from .friction_gain import WORK_KEYS, chaos_statement


def _float(v):
    return None if v in ("", None) else float(v)


def gain_rows(config: Mapping, datasets: Sequence, reference) -> list[dict]:
    """Rows of ``tables/friction_gain.csv``: per gain sweep dataset (any order), the chaos
    onset of its up sweep, its shift from the onset of the reference sweep's dataset
    (``reference``: the study's bifurcation dataset at μ0 = 0, where g does nothing), the
    paper's shift, whether it is within the Ω tolerance (``accounting.tolerances.omega``)
    or at least the paper's less the tolerance (``reached``), and the work per mesh period
    (units of K_m b_c²) with |friction|/damping."""
    import json

    from ..analysis.tables import paper_rows
    from .verdicts import within

    acc = config["accounting"]
    tol = float(acc["tolerances"]["omega"])
    ref = chaos_statement(config, acc["friction_gain"]["reference"], "accounting.friction_gain.reference")

    def onset(ds):
        row = next(r for r in paper_rows(ds) if r["kind"] == "interval" and r["regime"] == "chaos")
        return _float(row["ours_low"]), row["ours"]

    ref_onset, _ = onset(reference)
    rows = []
    for ds in datasets:
        st = chaos_statement(config, ds.attrs["sweep"], "accounting.friction_gain.sweeps")
        ours, text = onset(ds)
        shift = None if ours is None or ref_onset is None else ours - ref_onset
        paper_shift = st.low - ref.low
        mu0 = json.loads(ds.attrs["dimensionless_groups_json"])["friction_coefficient"]
        g = float(ds.attrs["friction_gain"])
        work = {k: float(ds[f"work_{k}"]) for k in WORK_KEYS}
        rows.append({
            "gain": g, "sweep": ds.attrs["sweep"], "figure": st.figure, "panel": st.panel,
            "friction_coefficient": mu0, "effective_coefficient": g * mu0,
            "onset": "" if ours is None else ours,
            "reference_onset": "" if ref_onset is None else ref_onset,
            "shift": "" if shift is None else shift, "paper_shift": paper_shift,
            "shift_error": "" if shift is None else shift - paper_shift,
            "tolerance": tol, "within_tolerance": int(within(shift, paper_shift, tol)),
            "reached": int(shift is not None and shift >= paper_shift - tol),
            "work_omega": float(ds.attrs["work_omega"]),
            **{f"work_{k}": v for k, v in work.items()},
            "friction_to_damping": abs(work["friction"]) / work["damping"], "ours": text})
    return sorted(rows, key=lambda r: (r["sweep"], r["gain"]))


def run_friction_gain_table(config, inputs, outputs, *, log=None, **_):
    """Entry point of the ``friction_gain_table`` stage: ``tables/friction_gain.csv`` from
    every gain's datasets and the study's dataset of the reference sweep."""
    datasets, reference = open_inputs(inputs, "gain_sweep", "bifurcation")
    datasets = datasets if isinstance(datasets, list) else [datasets]
    rows = gain_rows(config, datasets, reference)
    if outputs.get("gain_table"):
        write_csv(rows, outputs["gain_table"])
    if log:
        log.info("%d rows (%d gains)", len(rows), len({r["gain"] for r in rows}))
    return {"gain_table": rows}
