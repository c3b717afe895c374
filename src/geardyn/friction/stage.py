"""The friction stage: the friction table over (S_r, u_sp, w, R), the Fig. 6 curves and
μ(φ) along the path of contact (docs/friction.md)."""

from __future__ import annotations

from typing import Mapping

from ..schema import subtree
from ..stage import Output, Stage

SECTIONS = ("gear", "material", "operating", "lubricant", "friction")


def table_config(config: Mapping, **_) -> dict:
    """The table's slice: its sections without ``friction.gain``, the diagnostic factor of
    the dynamics on the friction forces, on which no μ of the table depends."""
    out = subtree(config, *SECTIONS)
    out["friction"] = {k: v for k, v in out["friction"].items() if k != "gain"}
    return out


STAGE = Stage(
    "friction_table", sections=SECTIONS, select=table_config,
    entry="geardyn.friction.table:run_friction_table",
    outputs={"friction_table": Output("intermediate/friction_table.nc",
                                      "Tooth friction table (EHL, Xu et al. 2007, "
                                      "Benedict-Kelley)")},
    help="build the friction table (NetCDF)")

STAGES = (STAGE,)
