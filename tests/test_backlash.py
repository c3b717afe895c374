"""Fractal (W–M) backlash, paper eq. (6) / docs/model.md#fractal-backlash: spectrum, means, closed forms, limits,
config rules, stage dataset, Table 1, Fig. 3 and the CLI."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from geardyn import backlash as bl
from geardyn.cli import main
from geardyn.config import load_config, validate_config
from geardyn.errors import ConfigError
from geardyn.io import read_dataset

DIMS = [1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9]


@pytest.fixture(scope="module")
def config():
    return load_config(None)


def _model(config, d, hunting_period=None, **fractal):
    """The W–M backlash of the default config with D = d and ``fractal`` keys changed."""
    bk = copy.deepcopy(config["backlash"])
    bk["fractal"].update(fractal)
    return bl.WMBacklash.from_config(bk, dimension=d, hunting_period=hunting_period)


# ---- spectrum ----------------------------------------------------------------------------
@pytest.mark.parametrize("d", DIMS)
def test_band_periodogram_slope_is_wm_slope(config, d):
    """Band-averaged periodogram slope = −(5 − 2D) ± 0.1 (Berry & Lewis 1980; Majumdar &
    Bhushan 1990: S(ω) ∝ ω^−(5−2D)) inside n_low … n_high, for every D of Fig. 3."""
    m = _model(config, d)
    phase = bl.phase_grid(config["backlash"]["fractal"]["grid_points"])
    slope = bl.periodogram_slope(m.cosine_part(phase), 1, m.gamma, m.n_low, m.n_high)
    assert slope == pytest.approx(-(5.0 - 2.0 * d), abs=0.1)


@pytest.mark.parametrize("d", [1.1, 1.5, 1.9])
def test_line_density_periodogram_slope(config, d):
    """A second, band-free estimator written here from numpy.fft alone: power of each
    spectral line divided by the local line spacing (bands bounded at the geometric
    midpoints of neighbouring lines).  The rounding of γ^n to integer harmonics moves the
    lines by up to 11 % (n = 2), so this estimator is biased; with the default range
    2 … 10 the bias is ≤ 0.09 (measured), inside the ±0.1 of the issue."""
    m = _model(config, d)
    phase = bl.phase_grid(2048)
    x = m.cosine_part(phase)
    power = 2.0 * np.abs(np.fft.rfft(x)) ** 2 / x.size ** 2
    lines = np.nonzero(power > 1e-12 * power.max())[0]
    f = lines.astype(float)
    lf = np.log(f)
    mid = 0.5 * (lf[1:] + lf[:-1])
    lo = np.r_[2 * lf[0] - mid[0], mid]
    hi = np.r_[mid, 2 * lf[-1] - mid[-1]]
    slope = np.polyfit(lf, np.log(power[lines] / (np.exp(hi) - np.exp(lo))), 1)[0]
    assert slope == pytest.approx(-(5.0 - 2.0 * d), abs=0.1)


def test_spectral_slope_estimator_on_dense_power_law():
    """The estimator on a synthetic dense line spectrum with amplitude k^(−β/2) at every
    integer k (PSD slope −β by construction, unit line spacing) returns −β."""
    beta, n = 2.3, 4096
    k = np.arange(1, 400)
    phase = np.arange(n) / n
    x = (k[:, None] ** (-beta / 2) * np.cos(2 * np.pi * k[:, None] * phase)).sum(0)
    gamma = 1.5
    slope = bl.periodogram_slope(x, 1, gamma, 3, 14)     # bands 3.4 … 356 cycles/period
    assert slope == pytest.approx(-beta, abs=0.05)


def test_hunting_variant_slope_and_period(config):
    """Hunting variant: lines at round(γ^n N)/N, N = lcm(30, 45) = 90 mesh periods, so the
    series repeats after 90 periods, not after one, and the slope stays −(5 − 2D)."""
    n_h = bl.hunting_period(config["gear"]["teeth_pinion"], config["gear"]["teeth_gear"])
    assert n_h == 90                                  # lcm(30, 45)
    m = _model(config, 1.3, variant="hunting", n_low=-8, hunting_period=n_h)
    phase = bl.phase_grid(256, n_h)
    x = m.cosine_part(phase)
    assert bl.periodogram_slope(x, n_h, m.gamma, m.n_low, m.n_high) == pytest.approx(-2.4, abs=0.1)
    assert np.allclose(m(phase + n_h), m(phase), rtol=0, atol=1e-15)
    assert np.max(np.abs(m(phase[:256] + 1.0) - m(phase[:256]))) > 1e-8


# ---- means, closed forms, limits --------------------------------------------------------
@pytest.mark.parametrize("variant", ["periodic", "hunting"])
def test_cosine_part_has_zero_mean_over_full_periods(config, variant):
    """Integer harmonics on a uniform grid over whole repeat periods average to 0 exactly
    (up to rounding, ~1e-16 of the amplitude); the start phase does not matter."""
    kw = {"variant": variant, "hunting_period": 90} if variant == "hunting" else {}
    for d in (1.1, 1.9):
        m = _model(config, d, **kw)
        phase = bl.phase_grid(512, m.repeat_periods) + 0.37
        assert abs(m.cosine_part(phase).mean()) < 1e-12 * m.amplitudes.sum()


@pytest.mark.parametrize("d", [1.1, 1.5, 1.9])
def test_peak_and_rms_closed_forms(config, d):
    """At φ = 0 every cosine is 1: W(0) = ℓ(G/ℓ)^(D−1) r^n1 (1 − r^m)/(1 − r), r = γ^−(2−D),
    m terms (geometric sum).  RMS deviation = sqrt(Σ a_n²/2) (Parseval, distinct lines)."""
    f = config["backlash"]["fractal"]
    m = _model(config, d)
    r = f["gamma"] ** (-(2.0 - d))
    nt = f["n_high"] - f["n_low"] + 1
    c = f["length_unit"] * (f["scale"] / f["length_unit"]) ** (d - 1.0)
    peak = c * r ** f["n_low"] * (1.0 - r ** nt) / (1.0 - r)
    assert m.cosine_part(0.0) == pytest.approx(peak, rel=1e-12)
    assert m(3.0) == pytest.approx(m.offset + peak, rel=1e-12)   # 1-periodic
    stats = bl.statistics(m, bl.phase_grid(2048))
    assert stats["rms"] == pytest.approx(np.sqrt(np.sum(m.amplitudes ** 2) / 2), rel=1e-10)
    assert stats["mean"] == pytest.approx(m.offset, rel=1e-12)
    assert stats["clipped_fraction"] == 0.0


def test_length_unit_si_literal_reading(config):
    """ℓ = 1 m is eq. (6) read literally in SI: amplitudes G^(D−1) γ^(−(2−D)n) with G in m."""
    m = _model(config, 1.4, length_unit=1.0, scale=1.0e-9)
    expected = (1.0e-9) ** 0.4 * 1.5 ** (-0.6 * np.arange(2, 11))
    assert np.allclose(m.amplitudes, expected, rtol=1e-12)


def test_never_negative_and_offset(config):
    """b_h0 = 0 puts half of the fluctuation below zero: the clip keeps b_h ≥ 0; a null
    offset takes backlash.half_backlash; an explicit offset wins."""
    m = _model(config, 1.5, offset=0.0)
    phase = bl.phase_grid(2048)
    b = m(phase)
    assert b.min() == 0.0
    s = bl.statistics(m, phase)
    assert 0.2 < s["clipped_fraction"] < 0.8          # zero-mean fluctuation around 0
    assert s["mean"] > 0.0
    assert _model(config, 1.5).offset == config["backlash"]["half_backlash"]
    assert _model(config, 1.5, offset=1.0e-5).offset == 1.0e-5


def test_fractal_backlash_interface(config):
    """The dynamics' entry point uses backlash.fractal.dimension and vectorises."""
    phase = np.linspace(0, 3, 301)
    b = bl.fractal_backlash(phase, config["backlash"])
    assert b.shape == phase.shape
    ref = bl.WMBacklash.from_config(config["backlash"])(phase)
    assert np.array_equal(b, ref)
    assert bl.WMBacklash.from_config(config["backlash"]).dimension == 1.5   # schema default


# ---- configuration rules ----------------------------------------------------------------
@pytest.mark.parametrize("key,value", [
    ("dimension", 1.0), ("dimension", 2.0), ("dimension", 2.5),
    ("dimensions", [1.1, 2.0]), ("gamma", 1.0), ("gamma", 0.5), ("scale", 0.0),
])
def test_schema_rejects(key, value):
    """Schema bounds: 1 < D < 2, γ > 1, G > 0 (docs/model.md#fractal-backlash)."""
    with pytest.raises(ConfigError, match=f"backlash.fractal.{key}"):
        validate_config({"backlash": {"fractal": {key: value}}})


def test_check_config_empty_index_range_names_both_keys(config):
    cfg = copy.deepcopy(config)
    cfg["backlash"]["fractal"].update(n_low=6, n_high=5)
    with pytest.raises(ConfigError, match=r"backlash\.fractal\.n_low.*backlash\.fractal\.n_high"):
        bl.check_config(cfg)


def test_check_config_rounding_and_grid(config):
    """n = 1 would round 1.5 to 2, outside its band (1.22, 1.84]: rejected, naming n_low
    and gamma; a grid below Nyquist for the top harmonic (58 at n = 10) is rejected."""
    cfg = copy.deepcopy(config)
    cfg["backlash"]["fractal"]["n_low"] = 1
    with pytest.raises(ConfigError, match=r"n_low.*gamma.*n_low >= 2"):
        bl.check_config(cfg)
    cfg["backlash"]["fractal"].update(n_low=2, grid_points=100)
    with pytest.raises(ConfigError, match=r"grid_points.*n_high"):
        bl.check_config(cfg)
    bl.check_config(config)                           # defaults pass


def test_hunting_needs_the_period(config):
    bk = copy.deepcopy(config["backlash"])
    bk["fractal"]["variant"] = "hunting"
    with pytest.raises(ConfigError, match="backlash.fractal.variant"):
        bl.fractal_backlash(0.0, bk)


# ---- stage, Table 1, Fig. 3, CLI -------------------------------------------------------
def test_stage_dataset_table1_and_cli(tmp_path, capsys):
    out = tmp_path / "fb.nc"
    assert main(["backlash", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    ds = read_dataset(out)
    assert list(ds["dimension"].values) == pytest.approx(DIMS)
    assert ds["backlash"].dims == ("dimension", "phase")
    assert ds.attrs["Conventions"] == "CF-1.11"
    # slopes recorded by the stage match −(5 − 2D) (Berry & Lewis)
    assert np.allclose(ds["periodogram_slope"], ds["expected_slope"], atol=0.1)
    assert np.all(np.abs(ds["cosine_mean"].values) < 1e-15)   # m; amplitudes are ~1e-6 m
    # RMS grows with D at the defaults G = ℓ (what the formula gives, docs/backlash.md)
    assert np.all(np.diff(ds["rms_backlash"].values) > 0)
    assert summary["dimensions"]["1.50"]["mean_um"] == pytest.approx(40.0, rel=1e-12)
    tab, csv = bl.table1(ds)
    rows = csv.strip().splitlines()
    assert len(rows) == 1 + len(DIMS)
    assert rows[1].startswith("1.10,40.0000,")


def test_fig03_deterministic_and_not_blank(tmp_path, config):
    from matplotlib.image import imread

    from geardyn.plotting.fig03 import plot_fig03

    cfg = copy.deepcopy(config)
    cfg["backlash"]["fractal"]["grid_points"] = 256
    ds = bl.build_dataset(cfg)
    p1 = [tmp_path / "a.png", tmp_path / "a.pdf"]
    p2 = [tmp_path / "b.png", tmp_path / "b.pdf"]
    plot_fig03(ds, {"dpi": 60}, p1)
    plot_fig03(ds, {"dpi": 60}, p2)
    assert p1[0].read_bytes() == p2[0].read_bytes()
    assert p1[1].read_bytes() == p2[1].read_bytes()
    assert imread(p1[0])[..., :3].std() > 0.05       # ink on the page, not a blank canvas
