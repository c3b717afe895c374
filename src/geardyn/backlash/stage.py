"""The backlash stage: the fractal (W–M) half backlash per fractal dimension and
Table 1 (docs/backlash.md)."""

from __future__ import annotations

from ..stage import Output, Stage, open_inputs, write_output


def run_fractal_backlash(config, inputs, outputs, *, log=None, **_):
    """The stage's entry point: tabulate b_h(φ) per D, write ``outputs['fractal_backlash']``."""
    from .fractal import build_dataset

    ds = build_dataset(config)
    write_output(FRACTAL_BACKLASH, "fractal_backlash", ds, outputs, config=config)
    if log:
        for d, s in zip(ds["dimension"].values, ds["periodogram_slope"].values):
            log.info("D = %.2f: periodogram slope %.4f (expected %.4f)", d, s, -(5 - 2 * d))
    return {"fractal_backlash": ds}


def run_table1(config, inputs, outputs, *, log=None, **_):
    """Table 1 (mean backlash per D) as CSV and NetCDF from the stage dataset."""
    from .fractal import table1

    (ds,) = open_inputs(inputs, "fractal_backlash")
    tab, csv = table1(ds)
    write_output(TABLE1, "csv", csv, outputs, config=config)
    write_output(TABLE1, "nc", tab, outputs, config=config)
    if log:
        log.info("\n%s", csv)
    return {"nc": tab, "csv": csv}


FRACTAL_BACKLASH = Stage(
    "fractal_backlash", sections=("backlash", "gear"), modules=("geardyn.backlash.fractal",),
    outputs={"fractal_backlash": Output("intermediate/fractal_backlash.nc",
                                        "Fractal (W–M) half backlash per fractal dimension")},
    run=run_fractal_backlash, help="tabulate the fractal (W–M) backlash per D, with statistics")

TABLE1 = Stage(
    "table1", sections=("backlash", "gear"), modules=("geardyn.backlash.fractal",),
    inputs=lambda config: ("fractal_backlash",),
    outputs={"csv": Output("tables/table1_mean_backlash.csv"),
             "nc": Output("tables/table1_mean_backlash.nc",
                          "Table 1: mean half backlash per fractal dimension")},
    run=run_table1, help="Table 1: mean backlash per fractal dimension")

STAGES = (FRACTAL_BACKLASH, TABLE1)
