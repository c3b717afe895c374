"""Response panels (paper Figs. 10, 12, 14): per case one row of phase portrait with
Poincaré points, Poincaré map, time history and amplitude spectrum of X̄_sp.

Input: trajectory datasets ``datasets/trajectory_{case}.nc`` with the uniformly sampled
``x_sp(mesh_time)`` and ``x_sp_velocity(mesh_time)`` (``mesh_time`` in mesh periods), the
section ``poincare(period, state)`` and attrs ``case``, ``parameter_label`` (e.g.
"Ω = 1.79").  The spectrum is :func:`geardyn.analysis.spectrum.amplitude_spectrum`;
no physics is recomputed.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.ticker import MaxNLocator

from ..analysis.spectrum import amplitude_spectrum
from .common import figure_style, save_figure

HISTORY_PERIODS = 8.0
"""Mesh periods shown in the time history (the last ones of the record): few enough
that the waveform within a period stays visible."""
SPECTRUM_MAX_ORDER = 4.0
"""Upper end of the spectrum axis, in orders of the mesh frequency."""
MAP_MIN_SPAN = 0.1
"""Smallest Poincaré-map window, as a fraction of the attractor's extent in the phase
portrait: a periodic orbit's points (spread ~1e-11, round-off) show as the few dots
they are, not as a cloud blown up to fill the axes."""
COLUMN_TITLES = ("phase portrait", "Poincaré map", "time history", "amplitude spectrum")
X_LABEL = r"$\bar{X}_{sp}$ (–)"
V_LABEL = r"$\bar{X}_{sp}'$ (–)"


def _sample_spacing(time: np.ndarray) -> float:
    dt = np.diff(time)
    if dt.size == 0 or not np.allclose(dt, dt[0], rtol=1e-6, atol=0):
        raise ValueError("trajectory 'mesh_time' must be uniformly sampled for the spectrum")
    return float(dt[0])


def map_limits(points: np.ndarray, attractor: np.ndarray,
               min_span: float = MAP_MIN_SPAN) -> tuple[float, float]:
    """Axis limits of one Poincaré-map coordinate: the points' range with 15 % margins,
    widened about its centre to at least ``min_span`` × the attractor's range."""
    lo, hi = float(np.min(points)), float(np.max(points))
    span = max(1.3 * (hi - lo), min_span * float(np.ptp(attractor)))
    if span == 0.0:   # a fixed point of a constant trajectory
        span = max(abs(lo), 1.0) * min_span
    mid = 0.5 * (lo + hi)
    return mid - 0.5 * span, mid + 0.5 * span


def plot_case_row(axes, ds: xr.Dataset, poincare_color: str = "red") -> None:
    """Fill one row of four axes for one trajectory dataset."""
    t = ds["mesh_time"].values.astype(float)
    x = ds["x_sp"].values.astype(float)
    v = ds["x_sp_velocity"].values.astype(float)
    px = ds["poincare"].sel(state="x_sp").values.astype(float)
    pv = ds["poincare"].sel(state="x_sp_velocity").values.astype(float)
    ok = np.isfinite(px) & np.isfinite(pv)
    fin = np.isfinite(x) & np.isfinite(v)
    ax_phase, ax_map, ax_time, ax_fft = axes

    ax_phase.plot(x, v, color="k", lw=0.3, rasterized=True)
    ax_phase.plot(px[ok], pv[ok], ls="none", marker="o", ms=2.0, mew=0, color=poincare_color,
                  zorder=3)
    ax_phase.set_xlabel(X_LABEL)
    ax_phase.set_ylabel(V_LABEL)

    ax_map.plot(px[ok], pv[ok], ls="none", marker="o", ms=2.0, mew=0, color=poincare_color)
    if ok.any() and fin.any():
        ax_map.set_xlim(*map_limits(px[ok], x[fin]))
        ax_map.set_ylim(*map_limits(pv[ok], v[fin]))
    ax_map.set_xlabel(X_LABEL)
    ax_map.set_ylabel(V_LABEL)
    # plain tick values (no '+8.268e1' offset text over the axis label)
    ax_map.ticklabel_format(useOffset=False, style="plain")

    last = t >= t[-1] - HISTORY_PERIODS
    ax_time.plot(t[last], x[last], color="k", lw=0.6)
    ax_time.set_xlim(t[last][0], t[last][-1])
    ax_time.set_xlabel(r"$t/T_m$ (–)")
    ax_time.set_ylabel(X_LABEL)

    if fin.all():
        f, a = amplitude_spectrum(x, 1.0 / _sample_spacing(t))
        keep = f <= SPECTRUM_MAX_ORDER
        ax_fft.plot(f[keep], a[keep], color="k", lw=0.6)
        ax_fft.set_xlim(0.0, min(SPECTRUM_MAX_ORDER, float(f[-1])))
        ax_fft.set_ylim(bottom=0.0)
    ax_fft.set_xlabel(r"$f/f_m$ (–)")
    ax_fft.set_ylabel("amplitude (–)")
    for ax in axes:
        ax.xaxis.set_major_locator(MaxNLocator(nbins=4))
        ax.yaxis.set_major_locator(MaxNLocator(nbins=4))
    for ax in (ax_phase, ax_map):   # phase-plane panels: square boxes, not squashed
        ax.set_box_aspect(1.0)


def plot_panels(trajectories: list[xr.Dataset], panels: list[str], figures_cfg: Mapping | None,
                paths: Iterable[str | Path]) -> None:
    """One row of four axes per case, rows headed '(a) Ω = 1.00, …', columns titled once.

    Poincaré points in ``figures.poincare_color`` (paper: red); time history over the
    last ``HISTORY_PERIODS`` mesh periods; spectrum up to ``SPECTRUM_MAX_ORDER`` f_mesh.
    """
    if len(trajectories) != len(panels):
        raise ValueError(f"plot_panels: {len(trajectories)} trajectories but {len(panels)} panel labels")
    figures_cfg = figures_cfg or {}
    width = figures_cfg.get("column_width", 7.0)
    color = figures_cfg.get("poincare_color", "red")
    with figure_style(figures_cfg):
        fig = plt.figure(figsize=(width, 0.26 * width * len(trajectories) + 0.3),
                         layout="constrained")
        rows = fig.subfigures(len(trajectories), 1, squeeze=False)[:, 0]
        for k, (sub, ds, letter) in enumerate(zip(rows, trajectories, panels)):
            axes = sub.subplots(1, 4, width_ratios=[1.0, 1.0, 1.25, 1.25])
            plot_case_row(axes, ds, color)
            label = ds.attrs.get("parameter_label", ds.attrs.get("case", ""))
            # same style as common.panel_label, with the case's parameters appended
            sub.suptitle(f"({letter}) {label}".rstrip(), x=0.0, ha="left", fontweight="bold",
                         fontsize=plt.rcParams["axes.titlesize"])
            if k == 0:
                for ax, title in zip(axes, COLUMN_TITLES):
                    ax.set_title(title)
        save_figure(fig, paths, dpi=figures_cfg.get("dpi", 300))
