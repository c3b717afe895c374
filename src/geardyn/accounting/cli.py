"""``geardyn friction-gain`` (one gain's sweeps) and ``geardyn paper-accounting`` (the
table from a run's products), without Snakemake, through the stages' entry points."""

from __future__ import annotations

from pathlib import Path

from ..commands import cli_config, print_json, stage_command, upstream_datasets
from ..calibration.stage import point_name
from ..errors import ConfigError
from .stage import FRICTION_GAIN, PAPER_ACCOUNTING


def register(sub) -> None:
    p = stage_command(sub, "friction-gain", FRICTION_GAIN.help,
                      inputs=("mesh_stiffness", "friction_table"),
                      out="output directory: one labelled sweep dataset SWEEP.nc per gain sweep")
    p.add_argument("--gain", required=True, type=float,
                   help="the gain g (one of 'accounting.friction_gain.gains')")
    p.set_defaults(func=run_friction_gain)
    p = stage_command(sub, "paper-accounting", PAPER_ACCOUNTING.help,
                      out="the table to write (CSV)", json="print the summary rows as JSON")
    p.add_argument("--results", required=True,
                   help="a run directory results/{run} with the study's tables, the "
                        "calibration and tables/friction_gain.csv")
    p.set_defaults(func=run_paper_accounting)


def run_friction_gain(args) -> int:
    config = cli_config(args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    paths = [str(out / f"{s}.nc") for s in config["accounting"]["friction_gain"]["sweeps"]]
    FRICTION_GAIN.run(FRICTION_GAIN.config(config, gain=args.gain),
                      upstream_datasets(FRICTION_GAIN, config, vars(args)),
                      {"gain_sweep": paths}, gain=args.gain)
    print("\n".join(paths))
    return 0


def _inputs(results: Path, config) -> dict:
    from ..stage import all_stages

    paths = {k: o.path for s in all_stages() for k, o in s.outputs.items()}
    inputs = {n: str(results / paths[n]) for n in
              ("paper", "regimes", "csv", "mesh_stiffness", "refinement", "gain_table")}
    inputs["evaluation"] = [str(results / paths["evaluation"].format(point=point_name(k)))
                            for k in range(config["calibration"]["design_points"])]
    missing = [p for p in (*[v for k, v in inputs.items() if k != "evaluation"],
                           *inputs["evaluation"]) if not Path(p).is_file()]
    if missing:
        raise ConfigError(f"--results {results}: {missing[0]} is missing; allowed: a run "
                          "directory after `snakemake paper_accounting` (or its inputs)")
    return inputs


def run_paper_accounting(args) -> int:
    config = cli_config(args)
    rows = PAPER_ACCOUNTING.run(PAPER_ACCOUNTING.config(config),
                                _inputs(Path(args.results), config),
                                {"accounting": args.out})["accounting"]
    if args.json:
        print_json({"summary": [r for r in rows if r["row_type"] == "summary"]})
    else:
        print(args.out)
    return 0
