"""The config sections a calibration evaluation depends on, apart from the module that
evaluates: the stage declarations name them at import, and the Snakefile's parse imports
every declaration (the evaluation itself pulls in numba and xarray)."""

EVALUATION_SECTIONS = ("gear", "material", "operating", "lubricant", "friction", "stiffness",
                       "backlash", "dynamics", "solver", "analysis")
"""The sections an evaluation's integrations and labels depend on (with its sweeps)."""
