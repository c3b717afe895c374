"""The fractal (Weierstrass–Mandelbrot) backlash, paper eq. (6) (docs/backlash.md):
:mod:`.fractal` the series, its checks and the stage dataset; :mod:`.stage` the stage
declaration; :mod:`.cli` ``geardyn backlash``."""

from .fractal import (WMBacklash, band_periodogram, build_dataset, check_config,  # noqa: F401
                      fractal_backlash, harmonic_numbers, hunting_period, index_range_problems,
                      periodogram_slope, phase_grid, spectral_slope, statistics, table1,
                      wm_amplitudes)
