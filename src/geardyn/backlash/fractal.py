"""Fractal (Weierstrass–Mandelbrot) backlash over the mesh phase: paper eq. (6), docs/model.md#fractal-backlash.

The paper writes the half backlash as a W–M function (its eq. (6), the formula itself is
lost; docs/model.md#fractal-backlash restores the standard form of Majumdar & Bhushan 1990, Berry & Lewis 1980)

    b_h(φ) = b_h0 + G^(D−1) Σ_{n=n1}^{n_max} cos(2π γ^n φ) / γ^((2−D) n),   1 < D < 2,

with γ = 1.5 and D = 1.1 … 1.9 [P].  What this module adds, and why (docs/backlash.md):

* **Units** [R].  G^(D−1) times a dimensionless sum is a length only in a fixed unit ℓ,
  so the series is evaluated as b_h0 + ℓ (G/ℓ)^(D−1) Σ …  (``length_unit`` ℓ; ℓ = 1 m
  is the formula read literally in SI).  Defaults ℓ = G = 1 µm give fluctuations of a
  few µm for every D (docs/model.md#fractal-backlash asks for that).
* **Periodicity** [R].  φ is the mesh phase in mesh periods.  γ^n is not an integer, so
  cos(2π γ^n φ) is not 1-periodic; each frequency is rounded to the nearest harmonic of
  the repeat period, k_n = round(γ^n N), while the amplitude keeps the W–M law
  γ^(−(2−D) n).  ``variant = "periodic"``: N = 1 (T_m-periodic forcing, the default, so
  the mesh-period Poincaré section stays meaningful); ``variant = "hunting"``: N is the
  hunting period lcm(Z_s, Z_p) in mesh periods (each tooth pair meets again after N
  meshes).  The rounding is admitted only while every k_n stays inside its W–M band
  (γ^(n−½) N, γ^(n+½) N], which keeps the band-averaged periodogram slope −(5 − 2D) exact
  (:func:`check_config`).
* **Non-negativity** [R].  A gap cannot be negative: b_h = max(0, b_h0 + W(φ)).  The
  clip acts only where the fluctuation exceeds the offset (never at the defaults,
  b_h0 = 40 µm); the stage reports the clipped fraction.

Over full repeat periods the cosine part has zero mean (integer harmonics, uniform
grid), so the mean backlash equals b_h0 for every D unless the clip acts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Mapping

import numpy as np

from ..errors import ConfigError
from ..jobs import open_inputs, write_output

_KEY = "backlash.fractal"


def hunting_period(teeth_pinion: int, teeth_gear: int) -> int:
    """Mesh periods after which the same pinion and gear teeth mesh again: lcm(Z_s, Z_p)."""
    return math.lcm(int(teeth_pinion), int(teeth_gear))


def harmonic_numbers(gamma: float, n_low: int, n_high: int, repeat_periods: int = 1):
    """W–M indices n and their rounded harmonic numbers k_n = round(γ^n N).

    k_n counts cycles per repeat period of N mesh periods, i.e. the frequency of term n
    is k_n / N per mesh period.  Returns ``(n, k)`` integer arrays.
    """
    n = np.arange(int(n_low), int(n_high) + 1)
    k = np.rint(float(gamma) ** n * repeat_periods).astype(np.int64)
    return n, k


def wm_amplitudes(dimension: float, gamma: float, scale: float, length_unit: float, n):
    """Amplitudes ℓ (G/ℓ)^(D−1) γ^(−(2−D) n) of the W–M terms (m), eq. (6)."""
    n = np.asarray(n, dtype=float)
    return length_unit * (scale / length_unit) ** (dimension - 1.0) * gamma ** (-(2.0 - dimension) * n)


@dataclass(frozen=True)
class WMBacklash:
    """One fractal backlash b_h(φ) (SI units), eq. (6) with the choices of the module doc.

    ``offset`` b_h0 (m), ``scale`` G (m), ``length_unit`` ℓ (m), ``repeat_periods`` N
    (1 = periodic variant, the hunting period for the hunting variant).
    """

    dimension: float
    offset: float
    gamma: float = 1.5
    scale: float = 1.0e-6
    length_unit: float = 1.0e-6
    n_low: int = 2
    n_high: int = 10
    repeat_periods: int = 1

    @classmethod
    def from_config(cls, backlash: Mapping, *, dimension: float | None = None,
                    hunting_period: int | None = None) -> "WMBacklash":
        """Build from the ``backlash`` config section (validated, defaults filled).

        ``dimension`` overrides ``backlash.fractal.dimension`` (Fig. 3 / Table 1 loop over
        ``dimensions``).  The hunting variant needs ``hunting_period`` (mesh periods, see
        :func:`hunting_period`).
        """
        f = backlash["fractal"]
        if f["variant"] == "hunting":
            if hunting_period is None:
                raise ConfigError(f"key '{_KEY}.variant': value 'hunting' needs the hunting "
                                  f"period (lcm of gear.teeth_pinion and gear.teeth_gear); "
                                  f"pass hunting_period=")
            repeat = int(hunting_period)
        else:
            repeat = 1
        offset = f["offset"] if f["offset"] is not None else backlash["half_backlash"]
        out = cls(dimension=float(f["dimension"] if dimension is None else dimension),
                  offset=float(offset), gamma=float(f["gamma"]), scale=float(f["scale"]),
                  length_unit=float(f["length_unit"]), n_low=int(f["n_low"]),
                  n_high=int(f["n_high"]), repeat_periods=repeat)
        out.check()
        return out

    def check(self) -> None:
        """Raise :class:`ConfigError` for values no W–M backlash can have."""
        if not 1.0 < self.dimension < 2.0:
            raise ConfigError(f"key '{_KEY}.dimension': value {self.dimension!r} is not "
                              f"allowed; expected 1 < D < 2")
        if not self.gamma > 1.0:
            raise ConfigError(f"key '{_KEY}.gamma': value {self.gamma!r} is not allowed; "
                              f"expected a value > 1")
        problems = index_range_problems(self.gamma, self.n_low, self.n_high, self.repeat_periods)
        if problems:
            raise ConfigError("; ".join(problems))

    # ---- the series ------------------------------------------------------------------
    @cached_property
    def indices(self) -> np.ndarray:
        return harmonic_numbers(self.gamma, self.n_low, self.n_high, self.repeat_periods)[0]

    @cached_property
    def harmonics(self) -> np.ndarray:
        """k_n, cycles per repeat period of ``repeat_periods`` mesh periods."""
        return harmonic_numbers(self.gamma, self.n_low, self.n_high, self.repeat_periods)[1]

    @cached_property
    def frequencies(self) -> np.ndarray:
        """Frequencies k_n / N of the terms in cycles per mesh period (orders of f_mesh)."""
        return self.harmonics / self.repeat_periods

    @cached_property
    def amplitudes(self) -> np.ndarray:
        """Term amplitudes (m)."""
        return wm_amplitudes(self.dimension, self.gamma, self.scale, self.length_unit, self.indices)

    def cosine_part(self, phase) -> np.ndarray:
        """W(φ) = Σ a_n cos(2π k_n φ / N) (m) for mesh phases φ (mesh periods, any real)."""
        phase = np.asarray(phase, dtype=float)
        # reduce to one repeat period first: exact periodicity and small cosine arguments
        u = np.mod(phase, self.repeat_periods) / self.repeat_periods
        out = np.zeros(u.shape)
        for a, k in zip(self.amplitudes, self.harmonics):
            out += a * np.cos(2.0 * np.pi * k * u)
        return out

    def __call__(self, phase) -> np.ndarray:
        """b_h(φ) = max(0, b_h0 + W(φ)) in m: the half backlash at mesh phase φ."""
        return np.maximum(self.offset + self.cosine_part(phase), 0.0)

    @property
    def expected_slope(self) -> float:
        """Log-log slope −(5 − 2D) of the W–M power spectral density (Berry & Lewis 1980)."""
        return -(5.0 - 2.0 * self.dimension)


def fractal_backlash(phase, backlash: Mapping, *, dimension: float | None = None,
                     hunting_period: int | None = None) -> np.ndarray:
    """Half backlash b_h(φ) in m at mesh phases ``phase`` (mesh periods), eq. (6).

    Uses ``backlash.fractal.dimension`` (or ``dimension``) and the other constants of the
    ``backlash`` config section; never negative (clipped at 0, see the module doc).  For
    ``variant: hunting`` pass the hunting period in mesh periods and the *continuous*
    mesh phase (periods since t = 0); the periodic variant only uses φ mod 1.
    """
    return WMBacklash.from_config(backlash, dimension=dimension, hunting_period=hunting_period)(phase)


# ---- configuration rules ----------------------------------------------------------------
def _in_band(gamma: float, n, repeat_periods: int):
    """True where k_n = round(γ^n N) lies in the W–M band (γ^(n−½) N, γ^(n+½) N]."""
    n = np.asarray(n)
    k = np.rint(gamma ** n * repeat_periods)
    return (k > gamma ** (n - 0.5) * repeat_periods) & (k <= gamma ** (n + 0.5) * repeat_periods)


def index_range_problems(gamma: float, n_low: int, n_high: int, repeat_periods: int = 1) -> list[str]:
    """Cross-key problems of (n_low, n_high, γ): empty range, harmonics outside their band."""
    if n_low > n_high:
        return [f"key '{_KEY}.n_low': value {n_low!r} must be <= '{_KEY}.n_high' = {n_high!r} "
                f"(the W–M index range is empty)"]
    n = np.arange(int(n_low), int(n_high) + 1)
    bad = n[~_in_band(gamma, n, repeat_periods)]
    if bad.size:
        smallest = int(n_high)
        while smallest > n_high - 500 and _in_band(gamma, smallest - 1, repeat_periods):
            smallest -= 1
        return [f"key '{_KEY}.n_low': value {n_low!r} with '{_KEY}.gamma' = {gamma!r} rounds "
                f"term(s) n = {', '.join(map(str, bad))} to harmonic(s) outside their W–M band "
                f"(γ^(n−½) N, γ^(n+½) N], N = {repeat_periods}; allowed: n_low >= {smallest}"]
    return []


def check_config(config: Mapping) -> None:
    """Cross-key rules of ``backlash.fractal`` (call from config.check_semantics).

    The index range n_low … n_high must be non-empty and its rounded harmonics must stay
    in their W–M bands; the grid must resolve the highest harmonic (Nyquist).  Raises
    :class:`ConfigError` naming both keys of each violated rule.
    """
    f = config["backlash"]["fractal"]
    repeat = 1
    if f["variant"] == "hunting":
        repeat = hunting_period(config["gear"]["teeth_pinion"], config["gear"]["teeth_gear"])
    problems = index_range_problems(f["gamma"], f["n_low"], f["n_high"], repeat)
    if not problems:
        k_max = harmonic_numbers(f["gamma"], f["n_high"], f["n_high"], repeat)[1][0] / repeat
        if not f["grid_points"] > 2.0 * k_max:
            problems.append(f"key '{_KEY}.grid_points': value {f['grid_points']!r} does not "
                            f"resolve the highest harmonic {k_max:g} per mesh period of "
                            f"'{_KEY}.n_high' = {f['n_high']!r}; allowed: more than "
                            f"{math.floor(2 * k_max)} points per mesh period")
    if problems:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(problems))


# ---- spectral check ------------------------------------------------------------------------
def band_periodogram(values, repeat_periods: int, gamma: float, n_low: int, n_high: int):
    """Band-averaged periodogram of one full repeat period of samples (Welch-free, exact).

    ``values`` are uniform samples of the series over ``repeat_periods`` mesh periods.  The
    one-sided periodogram P_j = 2 |X_j|² / M² (power of line j) is summed over the W–M bands
    (γ^(n−½), γ^(n+½)] (cycles per mesh period) and divided by the band width, giving a
    power spectral density estimate at the band centres γ^n.  Returns (f_centre, psd).
    """
    x = np.asarray(values, dtype=float)
    m = x.size
    spec = np.fft.rfft(x - x.mean())
    power = 2.0 * np.abs(spec) ** 2 / m ** 2
    f = np.arange(power.size) / repeat_periods       # cycles per mesh period
    n = np.arange(int(n_low), int(n_high) + 1)
    lo, hi = gamma ** (n - 0.5), gamma ** (n + 0.5)
    psd = np.array([power[(f > a) & (f <= b)].sum() / (b - a) for a, b in zip(lo, hi)])
    return gamma ** n.astype(float), psd


def spectral_slope(freq, psd) -> float:
    """Least-squares slope of log PSD against log frequency (positive bands only)."""
    freq, psd = np.asarray(freq, float), np.asarray(psd, float)
    ok = psd > 0
    return float(np.polyfit(np.log(freq[ok]), np.log(psd[ok]), 1)[0])


def periodogram_slope(values, repeat_periods: int, gamma: float, n_low: int, n_high: int) -> float:
    """Measured log-log slope of the band-averaged periodogram inside n_low … n_high."""
    return spectral_slope(*band_periodogram(values, repeat_periods, gamma, n_low, n_high))


# ---- the stage -----------------------------------------------------------------------------
def phase_grid(grid_points: int, repeat_periods: int = 1) -> np.ndarray:
    """Uniform mesh phases [0, N) with ``grid_points`` samples per mesh period (end excluded)."""
    return np.arange(int(grid_points) * int(repeat_periods)) / float(grid_points)


def statistics(series: WMBacklash, phase) -> dict[str, float]:
    """Mean, RMS deviation, min, max, mean |fluctuation|, clipped fraction (m or 1).

    ``phase`` must cover whole repeat periods uniformly (the window of every average).
    """
    w = series.cosine_part(phase)
    b = np.maximum(series.offset + w, 0.0)
    return {
        "mean": float(b.mean()),
        "rms": float(np.sqrt(np.mean((b - b.mean()) ** 2))),
        "min": float(b.min()),
        "max": float(b.max()),
        "mean_abs_fluctuation": float(np.mean(np.abs(b - series.offset))),
        "cosine_mean": float(w.mean()),
        "clipped_fraction": float(np.mean(series.offset + w < 0.0)),
    }


def build_dataset(config: Mapping):
    """The stage output: b_h(φ) per D on the grid, statistics, spectrum check (xarray).

    ``config`` is the validated configuration (``backlash`` and, for the hunting variant,
    ``gear`` are used).
    """
    import xarray as xr

    check_config(config)
    bk = config["backlash"]
    f = bk["fractal"]
    hp = (hunting_period(config["gear"]["teeth_pinion"], config["gear"]["teeth_gear"])
          if f["variant"] == "hunting" else None)
    dims = np.asarray(f["dimensions"], dtype=float)
    models = [WMBacklash.from_config(bk, dimension=d, hunting_period=hp) for d in dims]
    dyn = WMBacklash.from_config(bk, hunting_period=hp)
    phase = phase_grid(f["grid_points"], dyn.repeat_periods)
    values = np.stack([m(phase) for m in models])
    stats = [statistics(m, phase) for m in models]
    slopes = [periodogram_slope(m.cosine_part(phase), m.repeat_periods, m.gamma, m.n_low, m.n_high)
              for m in models]

    def stat(key):
        return np.array([s[key] for s in stats])

    m_attrs = {"units": "m"}
    ds = xr.Dataset(
        {
            "backlash": (("dimension", "phase"), values,
                         {**m_attrs, "long_name": "fractal half backlash b_h(φ), eq. (6)"}),
            "backlash_dynamics": (("phase",), dyn(phase),
                                  {**m_attrs, "long_name": "half backlash used by the dynamics "
                                   "(backlash.fractal.dimension)",
                                   "fractal_dimension": dyn.dimension}),
            "amplitude": (("dimension", "term"), np.stack([m.amplitudes for m in models]),
                          {**m_attrs, "long_name": "W–M term amplitude ℓ (G/ℓ)^(D−1) γ^(−(2−D)n)"}),
            "harmonic": (("term",), dyn.frequencies,
                         {"units": "1", "long_name": "term frequency in orders of the mesh "
                          "frequency, round(γ^n N)/N"}),
            "mean_backlash": (("dimension",), stat("mean"),
                              {**m_attrs, "long_name": "mean half backlash over the repeat period"}),
            "rms_backlash": (("dimension",), stat("rms"),
                             {**m_attrs, "long_name": "RMS deviation of b_h from its mean"}),
            "min_backlash": (("dimension",), stat("min"), {**m_attrs, "long_name": "minimum half backlash"}),
            "max_backlash": (("dimension",), stat("max"), {**m_attrs, "long_name": "maximum half backlash"}),
            "mean_abs_fluctuation": (("dimension",), stat("mean_abs_fluctuation"),
                                     {**m_attrs, "long_name": "mean of |b_h − b_h0|"}),
            "cosine_mean": (("dimension",), stat("cosine_mean"),
                            {**m_attrs, "long_name": "mean of the cosine part alone (expected 0)"}),
            "clipped_fraction": (("dimension",), stat("clipped_fraction"),
                                 {"units": "1", "long_name": "fraction of the period clipped at b_h = 0"}),
            "periodogram_slope": (("dimension",), np.array(slopes),
                                  {"units": "1", "long_name": "log-log slope of the band-averaged "
                                   "periodogram inside n_low..n_high"}),
            "expected_slope": (("dimension",), np.array([m.expected_slope for m in models]),
                               {"units": "1", "long_name": "W–M spectral slope −(5 − 2D)"}),
        },
        coords={
            "dimension": ("dimension", dims, {"units": "1", "long_name": "fractal dimension D"}),
            "phase": ("phase", phase, {"units": "1", "long_name": "mesh phase φ (mesh periods)"}),
            "term": ("term", dyn.indices, {"units": "1", "long_name": "W–M index n"}),
        },
        attrs={
            "variant": f["variant"], "repeat_periods": dyn.repeat_periods,
            "offset_m": dyn.offset, "gamma": dyn.gamma, "scale_m": dyn.scale,
            "length_unit_m": dyn.length_unit, "n_low": dyn.n_low, "n_high": dyn.n_high,
            "statistics_window": (f"one full repeat period ({dyn.repeat_periods} mesh "
                                  f"period(s)), {f['grid_points']} uniform samples per mesh "
                                  f"period; b_h clipped at 0, no absolute value"),
        },
    )
    return ds


def table1(ds):
    """Table 1 (mean backlash per D) as a dataset and CSV text, from the stage dataset."""
    keep = ["mean_backlash", "rms_backlash", "min_backlash", "max_backlash",
            "mean_abs_fluctuation", "clipped_fraction"]
    tab = ds[keep].copy()
    tab.attrs = {k: ds.attrs[k] for k in ("variant", "offset_m", "gamma", "scale_m",
                                         "length_unit_m", "n_low", "n_high", "statistics_window")}
    lines = ["D,mean_backlash_um,rms_um,min_um,max_um,mean_abs_fluctuation_um,clipped_fraction"]
    for i, d in enumerate(ds["dimension"].values):
        row = [f"{d:.2f}"] + [f"{ds[k].values[i] * 1e6:.4f}" for k in keep[:-1]]
        row.append(f"{ds['clipped_fraction'].values[i]:.4f}")
        lines.append(",".join(row))
    return tab, "\n".join(lines) + "\n"


def run_fractal_backlash(config, inputs, outputs, *, log=None, **_):
    """Entry point of the fractal-backlash stage: b_h(φ) per D, ``outputs['fractal_backlash']``."""
    ds = build_dataset(config)
    write_output("fractal_backlash", ds, outputs, config=config)
    if log:
        for d, s in zip(ds["dimension"].values, ds["periodogram_slope"].values):
            log.info("D = %.2f: periodogram slope %.4f (expected %.4f)", d, s, -(5 - 2 * d))
    return {"fractal_backlash": ds}


def run_table1(config, inputs, outputs, *, log=None, **_):
    """Entry point of Table 1 (mean backlash per D) as CSV and NetCDF from the stage dataset."""
    (ds,) = open_inputs(inputs, "fractal_backlash")
    tab, csv = table1(ds)
    write_output("csv", csv, outputs, config=config)
    write_output("nc", tab, outputs, config=config)
    if log:
        log.info("\n%s", csv)
    return {"nc": tab, "csv": csv}
