"""geardyn: non-linear dynamics of a multi-clearance spur-gear pair with tooth friction.

The package holds every model of the study (geometry, mesh stiffness, friction, fractal
backlash, the 5-DOF dimensionless dynamics, analysis, datasets, figures); the Snakemake
workflow under ``workflow/`` only calls it.  The public functions (``geardyn.sweep``,
``geardyn.orbit``, ...) are those of :mod:`geardyn.api`.  Equation numbers (n) refer to
the paper, Advances in Mechanical Engineering 2020, DOI 10.1177/1687814020937500.
"""

__version__ = "0.1.0"

# The public functions (geardyn.api) are imported on first use, not here: every module's
# code digest includes this file (the digest rule, geardyn.stage), so it imports nothing.
_API = ("Orbit", "compile", "continuation", "fractal_backlash", "friction_table",
        "load_config", "mesh_stiffness", "orbit", "plot_bifurcation", "plot_map", "point",
        "regime_map", "sweep", "trajectory")


def __getattr__(name: str):
    if name in _API:
        import importlib

        return getattr(importlib.import_module("geardyn.api"), name)
    raise AttributeError(f"module 'geardyn' has no attribute {name!r}")


def __dir__():
    return sorted([*globals(), *_API])
