"""The friction stage: the friction table over (S_r, u_sp, w, R), the Fig. 6 curves and
μ(φ) along the path of contact (docs/friction.md)."""

from __future__ import annotations

from ..stage import Output, Stage, write_output


def run(config, inputs, outputs, *, threads=None, log=None, **_):
    """The stage's entry point: build the table, write ``outputs['friction_table']``."""
    from .table import build_friction_table, summary

    ds = build_friction_table(config, workers=threads)
    write_output(STAGE, "friction_table", ds, outputs, config=config,
                 solver=config["friction"]["ehl"])
    if log:
        for key, value in summary(ds).items():
            log.info("%s = %.6g", key, value)
    return {"friction_table": ds}


STAGE = Stage(
    "friction_table", sections=("gear", "material", "operating", "lubricant", "friction"),
    modules=("geardyn.friction.table",),
    outputs={"friction_table": Output("intermediate/friction_table.nc",
                                      "Tooth friction table (EHL, Xu et al. 2007, "
                                      "Benedict-Kelley)")},
    run=run, help="build the friction table (NetCDF)")

STAGES = (STAGE,)
