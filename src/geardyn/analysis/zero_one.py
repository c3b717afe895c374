"""The Gottwald–Melbourne 0–1 test for chaos, correlation method.

Reference: G. A. Gottwald and I. Melbourne, "On the implementation of the 0–1 test for
chaos", SIAM J. Appl. Dyn. Syst. 8 (2009) 129–145 (GM09 below), §2–3.

For a scalar observable φ(j), j = 1 … N (here the Poincaré sequence of X̄_sp) and a
frequency c ∈ (π/5, 4π/5):

* translation variables  p_c(n) = Σ_{j≤n} φ(j) cos(j c),  q_c(n) = Σ_{j≤n} φ(j) sin(j c)
  (GM09 eq. (2.1));
* mean-square displacement  M_c(n) = ⟨[p_c(j+n) − p_c(j)]² + [q_c(j+n) − q_c(j)]²⟩_j
  for n ≤ n_cut = N/10 (GM09 eq. (2.2), average over the j available);
* modified displacement  D_c(n) = M_c(n) − (Eφ)² (1 − cos n c)/(1 − cos c)
  (GM09 eq. (2.4)–(2.5); it removes the oscillating term of a non-zero mean);
* K_c = corr(ξ, Δ), ξ = (1 … n_cut), Δ = (D_c(1) … D_c(n_cut)) (GM09 eq. (3.1));
* K = median over c of K_c (GM09 §3, which uses 100 random c).

K ≈ 0 for regular (periodic or quasi-periodic) dynamics, where p_c, q_c stay bounded,
and K ≈ 1 for chaos, where they diffuse.  The c values are drawn from a seeded generator,
so the result is deterministic.

A constant observable (a period-1 Poincaré sequence) gives D_c ≡ 0 analytically; in
floating point D_c is then round-off whose correlation with n is arbitrary, and any noise
makes p_c, q_c diffuse (GM09 §5: noise looks like chaos to the test).  So a series whose
standard deviation is below ``constant_tol`` times its scale is declared regular (K = 0).
"""

from __future__ import annotations

import numpy as np

C_RANGE = (np.pi / 5.0, 4.0 * np.pi / 5.0)
"""Interval of c (rad) recommended by GM09 §3 (avoids resonances at c = 0, π)."""


def frequencies(n_c: int = 100, seed: int = 0) -> np.ndarray:
    """The ``n_c`` test frequencies c (rad), uniform in (π/5, 4π/5), seeded (sorted)."""
    if n_c < 1:
        raise ValueError(f"n_c must be >= 1; got {n_c!r}")
    rng = np.random.default_rng(seed)
    return np.sort(rng.uniform(C_RANGE[0], C_RANGE[1], size=n_c))


_PREFIX_TABLES: dict = {}
"""Per (table, c): the longest table computed so far; shorter records use its prefix."""


def _prefix_table(name: str, n: int, c_bytes: bytes, make) -> np.ndarray:
    """Columns 1 … n of the table ``make(k, c)`` (k = 1 … m, one row per c), cached as the
    longest computed: every entry depends on its own k and c only, so a prefix equals the
    shorter table to the bit, and records of several lengths (record extension) share one."""
    table = _PREFIX_TABLES.get((name, c_bytes))
    if table is None or table.shape[1] < n:
        if len(_PREFIX_TABLES) >= 8:   # a few (n_c, seed) at a time; drop the oldest
            _PREFIX_TABLES.pop(next(iter(_PREFIX_TABLES)))
        c = np.frombuffer(c_bytes)[:, None]
        table = make(np.arange(1, n + 1), c)
        table.setflags(write=False)
        _PREFIX_TABLES[(name, c_bytes)] = table
    return table[:, :n]


def _phase_factors(n: int, c_bytes: bytes) -> np.ndarray:
    """e^{i j c}, j = 1 … n, per row c: the same for every series of one length (cached;
    the exponentials are a third of the test's cost on long records)."""
    return _prefix_table("phase", n, c_bytes, lambda j, c: np.exp(1j * j * c))


def _oscillation(n_cut: int, c_bytes: bytes) -> np.ndarray:
    """(1 − cos n c)/(1 − cos c), n = 1 … n_cut, per row c (GM09 eq. (2.5) without (Eφ)²)."""
    return _prefix_table("oscillation", n_cut, c_bytes,
                         lambda lags, c: (1.0 - np.cos(lags[None, :] * c)) / (1.0 - np.cos(c)))


def _fft_size(m: int) -> int:
    """Smallest 2^k or 3·2^k ≥ m (measured faster than other 5-smooth lengths here)."""
    two = 1 << max(0, (m - 1).bit_length())
    three = 3 << max(0, (-(-m // 3) - 1).bit_length())
    return min(two, three)


def _mean_square_displacement(z: np.ndarray, n_cut: int) -> np.ndarray:
    """M_c(n) = ⟨|z(j + n) − z(j)|²⟩_j, n = 1 … n_cut, for each row of z = p_c + i q_c.

    |z_{j+n} − z_j|² = |z_{j+n}|² + |z_j|² − 2 Re(z_{j+n} z̄_j): the two norm sums are
    cumulative sums and the cross term is the autocorrelation of z, computed by FFT (zero
    padded to ≥ N + n_cut, so lags ≤ n_cut do not wrap), O(N log N) per frequency instead
    of O(N n_cut).  Equal to the direct average to round-off
    (tests/analysis/test_zero_one.py).
    """
    import scipy.fft

    n = z.shape[1]
    m = _fft_size(n + n_cut + 1)
    f = scipy.fft.fft(z, m, axis=1)
    power = f.real * f.real + f.imag * f.imag
    # Re ifft(P) = irfft of P's even part (P real): half the inverse transform
    half = m // 2 + 1
    even = power[:, :half].copy()
    even[:, 1:] += power[:, m - 1:m - half:-1]
    even[:, 1:] *= 0.5
    acf = scipy.fft.irfft(even, m, axis=1)[:, 1:n_cut + 1]     # Σ_j Re z_{j+n} z̄_j
    a2 = z.real * z.real + z.imag * z.imag
    c2 = np.concatenate([np.zeros((z.shape[0], 1)), np.cumsum(a2, axis=1)], axis=1)
    lags = np.arange(1, n_cut + 1)
    head = c2[:, n - lags]                     # Σ_{j < N−n} |z_j|²
    tail = c2[:, n:n + 1] - c2[:, lags]        # Σ_{j ≥ n} |z_j|²
    return (head + tail - 2.0 * acf) / (n - lags)


def k_statistics(series, c: np.ndarray, n_cut: int | None = None) -> np.ndarray:
    """K_c for each frequency in ``c`` (GM09 eq. (3.1)); ``n_cut`` defaults to N // 10."""
    phi = np.asarray(series, dtype=float)
    n = phi.size
    if n_cut is None:
        n_cut = n // 10
    if n_cut < 3 or n_cut >= n:
        raise ValueError(f"n_cut must be in [3, N); got n_cut={n_cut} for N={n} points "
                         "(the 0-1 test needs N >= 30)")
    key = np.ascontiguousarray(c, dtype=float).tobytes()
    z = np.cumsum(phi * _phase_factors(n, key), axis=1)     # p_c + i q_c, (n_c, N)
    msd = _mean_square_displacement(z, n_cut)
    lags = np.arange(1, n_cut + 1)
    d = msd - phi.mean() ** 2 * _oscillation(n_cut, key)
    xi = lags - lags.mean()
    dd = d - d.mean(axis=1, keepdims=True)
    denom = np.sqrt(np.sum(xi * xi) * np.sum(dd * dd, axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        k = np.where(denom > 0, (dd @ xi) / denom, 0.0)
    return k


def zero_one_test(series, *, n_c: int = 100, seed: int = 0, n_cut: int | None = None,
                  constant_tol: float = 1.0e-9) -> float:
    """Gottwald–Melbourne K ∈ [−1, 1] of a scalar series (≈ 0 regular, ≈ 1 chaotic).

    Parameters
    ----------
    series : observable φ(j), one value per Poincaré section (units arbitrary), N ≥ 30;
        GM09 recommend N of order 1000 or more.  With a few hundred values strongly
        chaotic maps still give K ≈ 1, but weak chaos, periods ≳ N/10 and slow
        quasi-periodicity are misjudged (measured: docs/analysis.md, "The 0–1 test").
    n_c : number of frequencies c (1); GM09 use 100.
    seed : seed of the c draw (1): the same seed gives the same K.
    n_cut : largest lag (1), default N // 10 (GM09 §3).
    constant_tol : a series with std ≤ constant_tol × max|φ| is regular, K = 0.

    Returns NaN if the series holds non-finite values.
    """
    phi = np.asarray(series, dtype=float).ravel()
    if not np.all(np.isfinite(phi)):
        return float("nan")
    scale = float(np.max(np.abs(phi))) if phi.size else 0.0
    scale = scale if scale > 0 else 1.0
    if phi.size and float(np.std(phi)) <= constant_tol * scale:
        return 0.0
    key = (phi.tobytes(), n_c, seed, n_cut)
    if key not in _RECENT:
        if len(_RECENT) >= 4:
            _RECENT.pop(next(iter(_RECENT)))
        _RECENT[key] = float(np.median(k_statistics(phi, frequencies(n_c, seed), n_cut)))
    return _RECENT[key]


_RECENT: dict = {}
"""The last few K by series: the record extension asks for the K that decides agreement and
then, on the record it stops at, for all indicators (the same series twice)."""


BAND_METHODS = ("residual", "iterate")
"""Observables of :func:`band_zero_one_test`."""

MIN_RETURN_ITERATES = 30
"""Fewest iterates of the p-th return map (N // p) for the band-aware test: the minimum
length of the 0–1 test itself (n_cut = N/10 ≥ 3)."""


def band_residual(series, bands: int) -> np.ndarray:
    """φ(k) − s(k mod p): the series minus its band centres s(i) = mean of φ(i), φ(i + p), …
    (the p-periodic conditional mean, the "skeleton" of p-band chaos), units of φ."""
    phi = np.asarray(series, dtype=float).ravel()
    if bands < 1 or bands > phi.size:
        raise ValueError(f"bands must be in [1, N={phi.size}]; got {bands!r}")
    out = phi.copy()
    for i in range(bands):
        out[i::bands] -= phi[i::bands].mean()
    return out


def band_zero_one_test(series, bands: int, *, method: str = "residual", n_c: int = 100,
                       seed: int = 0, constant_tol: float = 1.0e-9) -> float:
    """0–1 test of the within-band motion of p-band chaos (p = ``bands``; docs/analysis.md, "The 0–1 test").

    For a sequence that visits p bands cyclically, φ(k) = s(k mod p) + ψ(k): a p-periodic
    skeleton s (the band centres) plus the motion ψ inside the bands.  The skeleton's
    translation variables stay bounded and oscillate, like those of the mean Eφ that GM09
    remove in eq. (2.5); with a strong skeleton (band spacing ≫ band width) and a few
    hundred points this bounded oscillation dominates M_c(n) for n ≤ n_cut and hides the
    diffusion of ψ, so chaos reads as regular.  The natural observable of banded chaos is
    the p-th return map, which maps each band into itself (GM09 §5 also recommend choosing
    the sampling of the observable so that it is not dominated by a periodic component):

    * ``method="residual"`` (default): the test on ψ(k) = φ(k) − s(k mod p)
      (:func:`band_residual`), the GM09 mean correction extended from a constant to a
      p-periodic mean.  It keeps all N points and the lag range n_cut = N/10.
    * ``method="iterate"``: the test on each phase of the p-th iterate, φ(i), φ(i + p), …,
      i = 0 … p − 1, median of the p values of K.

    Both need N // p ≥ 30 iterates of the p-th return map (:data:`MIN_RETURN_ITERATES`, the
    0–1 test's own minimum; ValueError otherwise): with fewer, the residual's lags n ≤ N/10
    span less than 3 return-map steps and a slow regular drift inside the bands reads as
    chaos (standard map K = 0.5 next to its period-8 island chain: K = 0.97 at N = 200,
    0.05 at N = 2000; docs/analysis.md, "The 0–1 test").  At N = 200 that is p ≤ 6.

    ``bands`` ≤ 1 gives the plain :func:`zero_one_test`.  Other parameters as there.
    """
    if method not in BAND_METHODS:
        raise ValueError(f"method must be one of {BAND_METHODS}; got {method!r}")
    phi = np.asarray(series, dtype=float).ravel()
    kwargs = dict(n_c=n_c, seed=seed, constant_tol=constant_tol)
    if bands <= 1 or not np.all(np.isfinite(phi)):
        return zero_one_test(phi, **kwargs)
    if phi.size // bands < MIN_RETURN_ITERATES:
        raise ValueError(f"the band-aware 0-1 test needs N // bands >= {MIN_RETURN_ITERATES} "
                         f"iterates of the return map; got N={phi.size}, bands={bands}")
    if method == "iterate":
        return float(np.median([zero_one_test(phi[i::bands], **kwargs)
                                for i in range(bands)]))
    resid = band_residual(phi, bands)
    scale = float(np.max(np.abs(phi))) or 1.0
    if float(np.std(resid)) <= constant_tol * scale:     # exactly periodic: regular
        return 0.0
    return zero_one_test(resid, **kwargs)
