"""Unit tests of the plotting functions of the dynamics figures (Figs. 9–14):
``geardyn.plotting.bifurcation`` and ``geardyn.plotting.panels``.

These are tests of PLOTTING only.  The datasets are small synthetic ones built here with
the variable names of the dynamics' bifurcation / trajectory datasets (the logistic map
stands in for a Poincaré section; sinusoids for a trajectory); no gear physics is involved.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from matplotlib.image import imread

from geardyn.plotting.bifurcation import (axis_label, plot_bifurcation, plot_bifurcation_axes,
                                          regime_group, regime_runs)
from geardyn.plotting.panels import MAP_MIN_SPAN, map_limits, plot_case_row, plot_panels

STATES = ["x_sp", "x_sp_velocity", "y_s", "y_s_velocity", "y_p", "y_p_velocity",
          "x_s", "x_s_velocity", "x_p", "x_p_velocity"]
# CF regime codes in the layout of geardyn.analysis.regimes (0 undetermined, 1..32
# period_n, 33 quasi_periodic, 34 chaotic, 35 diverged)
FLAG_VALUES = np.arange(36, dtype=np.int16)
FLAG_MEANINGS = " ".join(["undetermined", *(f"period_{n}" for n in range(1, 33)),
                          "quasi_periodic", "chaotic", "diverged"])
FIG = {"dpi": 80, "font_size": 8.0, "column_width": 7.0, "poincare_color": "red"}


def _logistic_sweep(r, n_rec, x0, transient=300):
    """Continuation sweep of the logistic map over r: Poincaré-like samples per value."""
    out = np.empty((r.size, n_rec))
    x = x0
    for i, ri in enumerate(r):
        for _ in range(transient):
            x = ri * x * (1 - x)
        for k in range(n_rec):
            x = ri * x * (1 - x)
            out[i, k] = x
    return out


def _regime_codes(samples):
    codes = []
    for row in samples:
        if not np.all(np.isfinite(row)):
            codes.append(35)
            continue
        n = np.unique(np.round(row, 6)).size
        codes.append(n if n <= 32 and n < row.size else 34)   # all distinct: chaotic
    return np.array(codes, dtype=np.int16)


def bifurcation_dataset(n_values=60, n_rec=40, regime="value", diverge_at=None):
    r = np.linspace(2.8, 4.0, n_values)
    up = _logistic_sweep(r, n_rec, 0.3)
    down = _logistic_sweep(r[::-1], n_rec, 0.6)[::-1]
    if diverge_at is not None:
        up[diverge_at] = np.nan
    poincare = np.zeros((2, n_values, n_rec, len(STATES)))
    poincare[0, :, :, 0], poincare[1, :, :, 0] = up, down
    ds = xr.Dataset(
        {"poincare": (("direction", "r", "period", "state"), poincare,
                      {"units": "1", "long_name": "Poincaré section"})},
        coords={"direction": ["up", "down"], "r": ("r", r, {"units": "1", "long_name": "map parameter r"}),
                "period": np.arange(n_rec), "state": STATES},
        attrs={"parameter": "r", "parameter_long_name": "dimensionless speed Ω",
               "parameter_units": "1"})
    attrs = {"units": "1", "long_name": "regime", "flag_values": FLAG_VALUES,
             "flag_meanings": FLAG_MEANINGS}
    if regime == "value":
        ds["regime"] = ("r", _regime_codes(up), attrs)
    elif regime == "direction":
        ds["regime"] = (("direction", "r"), np.stack([_regime_codes(up), _regime_codes(down)]), attrs)
    return ds


def trajectory_dataset(label="Ω = 1.79", n_periods=60, spp=32):
    t = np.arange(n_periods * spp) / spp
    # period-2 response: mesh harmonic plus a subharmonic, as a 2P gear response would be
    x = np.cos(2 * np.pi * t) + 0.4 * np.cos(np.pi * t + 0.3)
    v = -2 * np.pi * np.sin(2 * np.pi * t) - 0.4 * np.pi * np.sin(np.pi * t + 0.3)
    k = np.arange(40)
    pc = np.zeros((k.size, len(STATES)))
    pc[:, 0] = np.cos(2 * np.pi * (k + 20)) + 0.4 * np.cos(np.pi * (k + 20) + 0.3)
    pc[:, 1] = -0.4 * np.pi * np.sin(np.pi * (k + 20) + 0.3)
    return xr.Dataset(
        {"x_sp": ("mesh_time", x, {"units": "1", "long_name": "X_sp"}),
         "x_sp_velocity": ("mesh_time", v, {"units": "1", "long_name": "X_sp'"}),
         "mesh_force": ("mesh_time", 1 + 0.1 * x, {"units": "1", "long_name": "F_N"}),
         "poincare": (("period", "state"), pc, {"units": "1", "long_name": "Poincaré section"})},
        coords={"mesh_time": t, "period": k, "state": STATES},
        attrs={"case": "omega_179", "parameter_label": label})


def _png_std(path):
    return float(imread(path)[..., :3].std())


# ---- helpers ------------------------------------------------------------------------------
def test_poincare_map_of_a_periodic_orbit_is_scaled_to_the_attractor():
    """A period-1 orbit's section points differ by round-off (1e-11): the map's window is
    MAP_MIN_SPAN of the attractor's extent (the phase portrait's), not the round-off."""
    import matplotlib.pyplot as plt

    ds = trajectory_dataset()
    pc = ds["poincare"].values.copy()
    pc[:, 0] = 1.2 + 1e-11 * np.sin(np.arange(pc.shape[0]))
    pc[:, 1] = -0.5 + 1e-11 * np.cos(np.arange(pc.shape[0]))
    ds["poincare"] = (("period", "state"), pc, ds["poincare"].attrs)
    fig, axes = plt.subplots(1, 4)
    plot_case_row(axes, ds)
    (x0, x1), (y0, y1) = axes[1].get_xlim(), axes[1].get_ylim()
    # attractor extent of trajectory_dataset: x in [-1.4, 1.4] at most, ptp from the data
    assert x1 - x0 == pytest.approx(MAP_MIN_SPAN * np.ptp(ds["x_sp"].values), rel=1e-9)
    assert y1 - y0 == pytest.approx(MAP_MIN_SPAN * np.ptp(ds["x_sp_velocity"].values), rel=1e-9)
    assert x0 < 1.2 < x1 and y0 < -0.5 < y1
    plt.close(fig)


def test_map_limits_keep_a_wide_cloud():
    """A chaotic cloud wider than MAP_MIN_SPAN of the attractor keeps its own range (+30 %)."""
    lo, hi = map_limits(np.array([0.0, 4.0]), np.array([-5.0, 5.0]))
    assert (lo, hi) == pytest.approx((-0.6, 4.6))


def test_regime_runs_tile_the_axis():
    runs = regime_runs(["period_1", "period_1", "period_2", "period_2", "period_2", "chaotic"],
                       np.arange(6.0))
    assert runs == [(-0.5, 1.5, "period_1"), (1.5, 4.5, "period_2"), (4.5, 5.5, "chaotic")]


def test_regime_groups_and_axis_label():
    assert regime_group("period_2") == "period_2"
    assert regime_group("period_7") == "multi_periodic"
    assert regime_group("chaotic") == "chaotic"
    assert regime_group("something_else") == "undetermined"
    assert axis_label("dimensionless speed Ω", "1") == "dimensionless speed Ω (–)"
    assert axis_label("half backlash", "m") == "half backlash (m)"


def test_bifurcation_axes_plot_every_finite_point():
    """All finite Poincaré samples of both directions are drawn; diverged (NaN) ones are not."""
    import matplotlib.pyplot as plt

    ds = bifurcation_dataset(n_values=30, n_rec=20, diverge_at=5)
    fig, ax = plt.subplots()
    handles = plot_bifurcation_axes(ax, ds)
    drawn = {h.get_label(): h.get_xdata().size for h in handles if hasattr(h, "get_xdata")}
    assert drawn["up sweep"] == 29 * 20                   # one value diverged
    assert drawn["down sweep"] == 30 * 20
    assert ax.get_xlabel() == "dimensionless speed Ω (–)"
    assert "X" in ax.get_ylabel()
    assert any(h.get_label() == "chaos" for h in handles)  # r = 4 is chaotic
    plt.close(fig)


def continuation_dataset():
    """The logistic map's period-1 branch x* = 1 - 1/r over the sweep's range, stable while
    |f'(x*)| = |2 - r| < 1, with its period doubling at r = 3 (multiplier -1), in the layout
    of geardyn.continuation's datasets (the parameter variable named as the sweep's)."""
    r = np.linspace(2.8, 4.0, 25)
    poincare = np.zeros((r.size, 6))
    poincare[:, 0] = 1 - 1 / r
    kinds = "fold period_doubling neimark_sacker grazing"
    return xr.Dataset(
        {"point_branch": ("point", np.zeros(r.size, np.int32)),
         "r": ("point", r),
         "poincare": (("point", "state"), poincare),
         "stable": ("point", (np.abs(2 - r) < 1).astype(np.int8)),
         "bifurcation_kind": ("bifurcation", np.array([1], np.int8),
                              {"flag_values": np.arange(4, dtype=np.int8), "flag_meanings": kinds}),
         "bifurcation_parameter": ("bifurcation", [3.0]),
         "bifurcation_poincare": (("bifurcation", "state"), [[2 / 3, 0, 0, 0, 0, 0]])},
        coords={"branch": [0], "state": STATES[:6]}, attrs={"parameter": "r"})


def test_continued_branches_are_drawn_by_stability_with_bifurcation_markers():
    """Stable part solid, unstable part dashed, meeting at the period doubling (r = 3,
    x* = 2/3, the closed form above), whose marker is drawn; the sweep's y range is kept."""
    import matplotlib.pyplot as plt

    ds = bifurcation_dataset(n_values=30, n_rec=20)
    fig, ax = plt.subplots()
    plot_bifurcation_axes(ax, ds)
    ylim = ax.get_ylim()
    fig2, ax2 = plt.subplots()
    handles = plot_bifurcation_axes(ax2, ds, continuation_dataset())
    assert ax2.get_ylim() == ylim
    labels = {h.get_label() for h in handles}
    assert {"continued orbit, stable", "continued orbit, unstable", "period doubling"} <= labels
    lines = {ln.get_label(): ln for ln in ax2.get_lines()}
    stable, unstable = lines["continued orbit, stable"], lines["continued orbit, unstable"]
    assert stable.get_linestyle() == "-" and unstable.get_linestyle() == "--"
    assert stable.get_xdata().max() <= unstable.get_xdata().min() + 0.06   # one grid step
    pd = lines["period doubling"]
    assert pd.get_xdata()[0] == 3.0 and abs(pd.get_ydata()[0] - 2 / 3) < 1e-12
    plt.close(fig)
    plt.close(fig2)


# ---- figures: deterministic bytes, not blank ---------------------------------------------
@pytest.mark.parametrize("regime", ["value", "direction", None])
def test_plot_bifurcation_deterministic_and_not_blank(tmp_path, regime):
    dss = [bifurcation_dataset(30, 20, regime=regime), bifurcation_dataset(25, 20, regime=regime),
           bifurcation_dataset(20, 20, regime=regime, diverge_at=3)]
    suffixes = [".png", ".pdf"] if regime == "value" else [".png"]   # PDF once (slow fonts)
    a = [tmp_path / f"a{s}" for s in suffixes]
    b = [tmp_path / f"b{s}" for s in suffixes]
    plot_bifurcation(dss, ["a", "b", "c"], FIG, a)
    plot_bifurcation(dss, ["a", "b", "c"], FIG, b)
    for pa, pb in zip(a, b):
        assert pa.read_bytes() == pb.read_bytes()
    # measured ~0.2–0.3 for these figures; a blank white canvas gives 0
    assert _png_std(a[0]) > 0.08


def test_plot_bifurcation_has_one_legend_and_visible_markers(monkeypatch):
    """One legend for the figure (not one per panel) naming both sweeps, and markers of
    at least 3.5 px at 300 dpi (1 pt = 300/72 px)."""
    import geardyn.plotting.bifurcation as bif

    saved = {}
    monkeypatch.setattr(bif, "save_figure", lambda fig, paths, dpi: saved.update(fig=fig))
    plot_bifurcation([bifurcation_dataset(20, 10, regime="direction")] * 2, ["a", "b"], FIG, [])
    fig = saved["fig"]
    assert len(fig.legends) == 1 and all(ax.get_legend() is None for ax in fig.axes)
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert texts[:2] == ["up sweep", "down sweep"] and "chaos" in texts
    sizes = [ln.get_markersize() for ax in fig.axes for ln in ax.get_lines()]
    assert sizes and min(sizes) * 300 / 72 >= 3.5
    # the x label once, under the bottom panel (both panels sweep the same parameter)
    assert [ax.get_xlabel() for ax in fig.axes] == ["", "dimensionless speed Ω (–)"]
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_plot_bifurcation_panel_count_mismatch():
    with pytest.raises(ValueError, match="panel labels"):
        plot_bifurcation([bifurcation_dataset()], ["a", "b"], FIG, [])


def test_plot_panels_deterministic_and_not_blank(tmp_path):
    trajs = [trajectory_dataset("Ω = 1.00"), trajectory_dataset("Ω = 1.79")]
    a = [tmp_path / "a.png", tmp_path / "a.pdf"]
    b = [tmp_path / "b.png", tmp_path / "b.pdf"]
    plot_panels(trajs, ["a", "b"], FIG, a)
    plot_panels(trajs, ["a", "b"], FIG, b)
    assert a[0].read_bytes() == b[0].read_bytes()
    assert a[1].read_bytes() == b[1].read_bytes()
    assert _png_std(a[0]) > 0.08                        # measured ~0.2; blank = 0


def test_plot_panels_needs_uniform_time(tmp_path):
    ds = trajectory_dataset()
    t = ds["mesh_time"].values.copy()
    t[10] += 1e-3
    with pytest.raises(ValueError, match="uniformly"):
        plot_panels([ds.assign_coords(mesh_time=t)], ["a"], FIG, [tmp_path / "x.png"])


def test_plot_bifurcation_after_netcdf_round_trip(tmp_path):
    """The figure reads what geardyn.io writes: string 'direction'/'state' coordinates and
    the CF regime attributes survive write_dataset/read_dataset."""
    from geardyn.io import read_dataset, write_dataset

    ds = bifurcation_dataset(20, 10, regime="direction")
    for name in ("direction", "period", "state"):
        ds[name].attrs.update(units="1", long_name=name)
    path = write_dataset(ds, tmp_path / "bif.nc", title="synthetic bifurcation (plot test)")
    back = read_dataset(path)
    assert [str(d) for d in back["direction"].values] == ["up", "down"]
    plot_bifurcation([back], ["a"], FIG, [tmp_path / "r.png"])
    assert _png_std(tmp_path / "r.png") > 0.08
