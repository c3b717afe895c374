"""``geardyn calibrate``: the whole calibration in-process into a directory laid out as
``results/{run}`` (design evaluations already there with the same key are kept, and the
refinement reads its cache, so an interrupted run resumes)."""

from __future__ import annotations

import json
from pathlib import Path

from ..commands import (add_command, add_config_arguments, add_input_arguments, cli_config,
                        print_json)
from .stage import CALIBRATION, CALIBRATION_POINT, CALIBRATION_REFINE, point_name


def register(sub) -> None:
    p = add_command(sub, "calibrate", "calibrate the lost parameters to the paper's regime "
                                      "boundaries (design, refinement, tables, calibrated "
                                      "config; docs/calibration.md)")
    add_config_arguments(p)
    add_input_arguments(p, "friction_table")
    p.add_argument("--out", required=True, help="output directory (laid out as results/{run})")
    p.set_defaults(func=run_calibrate)


def calibrate(config, out: str | Path, inputs=None, log=None) -> dict:
    """Run every stage of the calibration for ``config`` into ``out``; returns the
    refinement and report results and how many design points were computed."""
    from .design import design_overrides
    from .evaluate import evaluation_config, evaluation_key
    from .space import check_space

    check_space(config)
    out = Path(out)
    inputs = dict(inputs or {})
    cal = config["calibration"]

    def path(stage, name, **fields):
        return str(out / stage.outputs[name].path.format(**fields))

    files, computed = [], 0
    for k in range(cal["design_points"]):
        f = path(CALIBRATION_POINT, "evaluation", point=point_name(k))
        key = evaluation_key(evaluation_config(config, design_overrides(config, k), cal["coarse"]))
        if not (Path(f).is_file() and json.loads(Path(f).read_text())["key"] == key):
            CALIBRATION_POINT.run(CALIBRATION_POINT.config(config), inputs, {"evaluation": f},
                                  point=k, log=log)
            computed += 1
        files.append(f)
    refined = CALIBRATION_REFINE.run(
        CALIBRATION_REFINE.config(config), {**inputs, "design": files},
        {"refinement": path(CALIBRATION_REFINE, "refinement")}, log=log)
    report = CALIBRATION.run(
        CALIBRATION.config(config), {"design": files,
                                     "refinement": path(CALIBRATION_REFINE, "refinement")},
        {k: path(CALIBRATION, k) for k in CALIBRATION.outputs}, log=log)
    from ..plotting.calibration import calibration_landscape

    calibration_landscape(config, [json.loads(Path(f).read_text()) for f in files],
                          refined["refinement"], [str(out / "figures" / f"calibration_landscape.{e}")
                                                  for e in ("pdf", "png")])
    return {"design_computed": computed, **refined, **report}


def run_calibrate(args) -> int:
    config = cli_config(args)
    given = {"friction_table": args.friction_table} if args.friction_table else {}
    result = calibrate(config, args.out, given)
    fits = result["refinement"]["fits"]
    print_json({"design_computed": result["design_computed"],
                "fits": {n: {"score": f["best"]["score"], "default_score": f["default_score"],
                             "values": f["best"]["values"]} for n, f in fits.items()}})
    return 0
