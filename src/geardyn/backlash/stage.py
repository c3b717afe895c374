"""The backlash stage: the fractal (W–M) half backlash per fractal dimension and
Table 1 (:mod:`.fractal`; docs/backlash.md)."""

from __future__ import annotations

from ..stage import Output, Stage

FRACTAL_BACKLASH = Stage(
    "fractal_backlash", sections=("backlash", "gear"),
    entry="geardyn.backlash.fractal:run_fractal_backlash",
    outputs={"fractal_backlash": Output("intermediate/fractal_backlash.nc",
                                        "Fractal (W–M) half backlash per fractal dimension")},
    help="tabulate the fractal (W–M) backlash per D, with statistics")

TABLE1 = Stage(
    "table1", sections=("backlash", "gear"), entry="geardyn.backlash.fractal:run_table1",
    inputs=lambda config: ("fractal_backlash",),
    outputs={"csv": Output("tables/table1_mean_backlash.csv"),
             "nc": Output("tables/table1_mean_backlash.nc",
                          "Table 1: mean half backlash per fractal dimension")},
    help="Table 1: mean backlash per fractal dimension")

STAGES = (FRACTAL_BACKLASH, TABLE1)
