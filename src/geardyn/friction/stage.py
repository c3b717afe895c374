"""The friction stage: the friction table over (S_r, u_sp, w, R), the Fig. 6 curves and
μ(φ) along the path of contact (docs/friction.md)."""

from __future__ import annotations

from ..stage import Output, Stage


STAGE = Stage(
    "friction_table", sections=("gear", "material", "operating", "lubricant", "friction"),
    entry="geardyn.friction.table:run_friction_table",
    outputs={"friction_table": Output("intermediate/friction_table.nc",
                                      "Tooth friction table (EHL, Xu et al. 2007, "
                                      "Benedict-Kelley)")},
    help="build the friction table (NetCDF)")

STAGES = (STAGE,)
