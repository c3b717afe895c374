"""Your own gear: mesh stiffness -> a speed sweep -> a periodic orbit -> a figure.

    python examples/own_gear.py [CONFIG] [OUT_DIR]

CONFIG defaults to config/test.yaml (tiny, ~1 min with the kernels compiled); edit the
overrides below (any config key, dotted with ``__``) for your own pair.
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import geardyn as gd  # noqa: E402

config = sys.argv[1] if len(sys.argv) > 1 else "config/test.yaml"
out = Path(sys.argv[2] if len(sys.argv) > 2 else "example_output")
out.mkdir(parents=True, exist_ok=True)
mine = {"gear__teeth_pinion": 27, "dynamics__mesh_damping_ratio": 0.06}   # your own pair

k = gd.mesh_stiffness(config, **mine)                      # LTCA stiffness harmonics
km = float(k["stiffness_mean"].sel(friction_coefficient=0.0))
print(f"mean mesh stiffness {km:.4g} N/m, contact ratio {float(k['contact_ratio']):.3f}")

ds = gd.sweep(config, parameter="omega", values=(0.8, 3.2, 24), directions=["up", "down"],
              fixed={"friction_coefficient": 0.05}, mesh_stiffness=k, **mine)
meaning = dict(zip(ds["regime"].attrs["flag_values"].tolist(),
                   ds["regime"].attrs["flag_meanings"].split()))
found = sorted({meaning[int(c)] for c in ds["regime"].values.ravel()})
print(f"sweep: {ds.sizes['omega']} speeds x {ds.sizes['direction']} directions; regimes {found}")

o = gd.orbit(config, mesh_stiffness=k, dynamics__omega=1.0, **mine)
print(f"orbit at Ω = 1: period {o.minimal_period}, stable {o.stable}, "
      f"largest |multiplier| {max(abs(m) for m in o.multipliers):.4f}")

ax = gd.plot_bifurcation(ds)
ax.figure.savefig(out / "own_gear_sweep.png", dpi=120)
print(f"figure: {out / 'own_gear_sweep.png'}")
