"""Explore the study's datasets with plain xarray: what is there, what a variable means,
a bifurcation diagram and a regime count.

    python examples/explore_datasets.py [RUN_DIR] [OUT_DIR]

RUN_DIR defaults to results/paper (``bash scripts/reproduce.sh`` makes it; results/test
for the tiny study).
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import xarray as xr  # noqa: E402

import geardyn as gd  # noqa: E402

run = Path(sys.argv[1] if len(sys.argv) > 1 else "results/paper")
out = Path(sys.argv[2] if len(sys.argv) > 2 else "example_output")
out.mkdir(parents=True, exist_ok=True)

files = sorted((run / "datasets").glob("bifurcation_*.nc"))
print(f"{len(files)} bifurcation datasets in {run / 'datasets'}")
with xr.open_dataset(files[0]) as ds:      # plain xarray: units and long names on each
    ds = ds.load()
print(ds.attrs["title"])
for name in ("poincare", "lle", "regime"):
    v = ds[name]
    print(f"  {name}{v.dims}: {v.attrs.get('long_name')} [{v.attrs.get('units')}]")
meanings = ds["regime"].attrs["flag_meanings"].split()
codes = ds["regime"].attrs["flag_values"]
counts = {m: int((ds["regime"] == c).sum()) for m, c in zip(meanings, codes)}
print("regimes (values x directions):", {m: n for m, n in counts.items() if n})

ax = gd.plot_bifurcation(ds)
ax.figure.savefig(out / f"{files[0].stem}.png", dpi=120)
print(f"figure: {out / (files[0].stem + '.png')}")
