"""``geardyn backlash``: the fractal-backlash stage (eq. (6), MODEL §5) without Snakemake."""

from __future__ import annotations

from .cli import add_config_arguments, print_json
from .config import load_config, subtree


def register(sub) -> None:
    p = sub.add_parser("backlash", help="tabulate the fractal (W–M) backlash per D, with statistics")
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
    from .backlash import build_dataset
    from .io import write_dataset

    config = load_config(args.config, args.set)
    ds = build_dataset(config)
    if args.out:
        write_dataset(ds, args.out, title="Fractal (W–M) half backlash per fractal dimension",
                      config=subtree(config, "backlash", "gear"))
    if args.json or not args.out:
        print_json(summary(ds))
    return 0
