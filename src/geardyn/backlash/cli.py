"""``geardyn backlash``: the fractal-backlash stage without Snakemake."""

from __future__ import annotations

from ..commands import add_command, add_config_arguments, cli_config, print_json
from .stage import FRACTAL_BACKLASH


def register(sub) -> None:
    p = add_command(sub, "backlash", FRACTAL_BACKLASH.help)
    add_config_arguments(p)
    p.add_argument("--out", help="write the stage dataset (NetCDF) to this path")
    p.add_argument("--json", action="store_true",
                   help="print the statistics per D (µm) and the periodogram slopes as JSON")
    p.set_defaults(func=run)


def summary(ds) -> dict:
    """Per-D statistics (µm) and spectral slopes of a stage dataset, JSON-ready."""
    rows = {}
    for i, d in enumerate(ds["dimension"].values):
        rows[f"{d:.2f}"] = {
            "mean_um": float(ds["mean_backlash"][i]) * 1e6,
            "rms_um": float(ds["rms_backlash"][i]) * 1e6,
            "min_um": float(ds["min_backlash"][i]) * 1e6,
            "max_um": float(ds["max_backlash"][i]) * 1e6,
            "mean_abs_fluctuation_um": float(ds["mean_abs_fluctuation"][i]) * 1e6,
            "cosine_mean_um": float(ds["cosine_mean"][i]) * 1e6,
            "clipped_fraction": float(ds["clipped_fraction"][i]),
            "periodogram_slope": float(ds["periodogram_slope"][i]),
            "expected_slope": float(ds["expected_slope"][i]),
        }
    return {"variant": ds.attrs["variant"], "harmonics": [float(h) for h in ds["harmonic"].values],
            "dimensions": rows}


def run(args) -> int:
    config = cli_config(args)
    ds = FRACTAL_BACKLASH.run(FRACTAL_BACKLASH.config(config), {},
                              {"fractal_backlash": args.out})["fractal_backlash"]
    if args.json or not args.out:
        print_json(summary(ds))
    return 0
