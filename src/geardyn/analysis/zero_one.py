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

import functools

import numpy as np

C_RANGE = (np.pi / 5.0, 4.0 * np.pi / 5.0)
"""Interval of c (rad) recommended by GM09 §3 (avoids resonances at c = 0, π)."""


@functools.lru_cache(maxsize=8)
def frequencies(n_c: int = 100, seed: int = 0) -> np.ndarray:
    """The ``n_c`` test frequencies c (rad), uniform in (π/5, 4π/5), seeded (sorted;
    read-only, as it is shared: a generator per call is 27 µs, 5 % of a 200-point test)."""
    if n_c < 1:
        raise ValueError(f"n_c must be >= 1; got {n_c!r}")
    rng = np.random.default_rng(seed)
    c = np.sort(rng.uniform(C_RANGE[0], C_RANGE[1], size=n_c))
    c.setflags(write=False)
    return c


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
    """e^{i j c}, j = 1 … n, per row c, to ~1 ulp (the D_c sums of
    :func:`k_statistics` need the phases of the whole record consistent): c = c_hi + c_lo
    with c_hi on a 2^-24 grid, so j c_hi is exact for j < 2^26 and cos/sin reduce it exactly,
    and j c_lo is tiny (np.exp(1j j c) itself errs by ε j c: 2·10⁻¹² rad at j = 10⁴).
    The same for every series of one length (cached)."""
    def make(j, c):
        c_hi = np.round(c * 2.0 ** 24) / 2.0 ** 24
        return np.exp(1j * (j * c_hi)) * np.exp(1j * (j * (c - c_hi)))
    if n >= 1 << 26:
        raise ValueError(f"the 0-1 test takes records of < 2^26 points; got {n}")
    return _prefix_table("phase", n, c_bytes, make)


def _fft_size(m: int) -> int:
    """Smallest 2^k or 3·2^k ≥ m (the transform length of the autocorrelation)."""
    two = 1 << max(0, (m - 1).bit_length())
    three = 3 << max(0, (-(-m // 3) - 1).bit_length())
    return min(two, three)


def k_statistics(series, c: np.ndarray, n_cut: int | None = None,
                 rows: np.ndarray | None = None) -> np.ndarray:
    """K_c for each frequency in ``c`` (GM09 eq. (3.1)), or for ``c[rows]`` only; ``n_cut``
    defaults to N // 10.  Each K_c depends on its own c only, to the bit (not on the
    other rows computed with it: tests/analysis/test_zero_one.py).

    M_c(n) is a quadratic form in φ whose kernel depends on the lag only, so D_c(n) follows
    from the autocorrelation of the centred series (one real transform for all c, zero
    padded to ≥ N + n_cut so lags < n_cut do not wrap) and, per c, one pass over the
    record and O(n_cut) sums (:func:`.zero_one_loops.k_from_autocorrelation`, where the
    algebra is).
    """
    import scipy.fft

    from . import zero_one_loops as loops   # numba on first use (not at the parse)

    phi = np.asarray(series, dtype=float)
    n = phi.size
    if n_cut is None:
        n_cut = n // 10
    if n_cut < 3 or n_cut >= n:
        raise ValueError(f"n_cut must be in [3, N); got n_cut={n_cut} for N={n} points "
                         "(the 0-1 test needs N >= 30)")
    key = np.ascontiguousarray(c, dtype=float).tobytes()
    rows = np.arange(len(c)) if rows is None else np.asarray(rows, dtype=np.int64)
    mean = float(phi.mean())
    x = phi - mean
    m = _fft_size(n + n_cut)
    f = scipy.fft.rfft(x, m)
    acf = scipy.fft.irfft(f.real * f.real + f.imag * f.imag, m)[:n_cut]
    k = np.empty(rows.size)
    loops.k_from_autocorrelation(x, mean, acf, _phase_factors(n, key), rows, k)
    return k


def _batches(n_c: int) -> list[np.ndarray]:
    """Row batches of the early exit: first n_c // 2 + 1 rows (the fewest that can fix the
    median's side), then four more; rows interleaved so that each batch spans (π/5, 4π/5)."""
    order = np.argsort(np.arange(n_c) % 8, kind="stable")
    first = n_c // 2 + 1
    cuts = [0, first] + [first + (n_c - first) * i // 4 for i in range(1, 5)]
    return [order[a:b] for a, b in zip(cuts, cuts[1:]) if b > a]


def median_bounds(known: np.ndarray, n: int) -> tuple[float, float]:
    """Bounds of the median of n values of which ``known`` are known, whatever the others.

    Order statistics: with s known values b_(1) ≤ … ≤ b_(s) and u = n − s unknown ones,
    the i-th smallest of all n lies in [b_(i−u), b_(i)] (b_(k) = −∞ for k < 1, +∞ for
    k > s): raising an unknown value never lowers any order statistic, so the largest
    K_(i) is reached with every unknown above all known ones (K_(i) = b_(i)), the smallest
    with every unknown below them (K_(i) = b_(i−u)).  The median of an even count n = 2h is
    (K_(h) + K_(h+1))/2 (odd n = 2h + 1: K_(h+1)), monotone in each, and so lies between
    the same expression at the lower and at the upper bounds, computed as np.median does
    (rounding is monotone, so the bounds hold in floating point too).  Both bounds are
    finite once s ≥ ⌊n/2⌋ + 1.
    """
    b = np.sort(np.asarray(known, dtype=float))
    s, u = b.size, n - b.size
    mid = (n // 2 - 1, n // 2) if n % 2 == 0 else (n // 2,)     # 0-based order statistics

    def stat(i, shift):
        j = i - shift
        return -np.inf if j < 0 else (np.inf if j >= s else float(b[j]))
    lo = [stat(i, u) for i in mid]
    hi = [stat(i, 0) for i in mid]
    return (sum(lo) / len(lo), sum(hi) / len(hi))


def _sides(k: float, below, above) -> tuple:
    """The two predicates of :func:`classify` on K that the caller asks about."""
    return (below is None or k < below, above is None or k > above)


def zero_one_test(series, *, n_c: int = 100, seed: int = 0, n_cut: int | None = None,
                  constant_tol: float = 1.0e-9, below: float | None = None,
                  above: float | None = None) -> float:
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
    below, above : early exit (exact): when given, the K_c are computed in batches
        (:func:`_batches`) and the test stops as soon as whether K < ``below`` and whether
        K > ``above`` are certain whatever the remaining K_c (:func:`median_bounds`: both
        predicates are monotone in K, so equal at the two bounds means fixed between them).
        The value returned is then the upper bound of K, which answers both as K does;
        otherwise K itself.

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
    kc = _RECENT.pop(key, None)
    if kc is None:
        if len(_RECENT) >= 4:
            _RECENT.pop(next(iter(_RECENT)))
        kc = np.full(n_c, np.nan)
    _RECENT[key] = kc                       # the newest last
    c = frequencies(n_c, seed)
    early = below is not None or above is not None
    for rows in _batches(n_c) if early else [np.arange(n_c)]:
        rows = rows[np.isnan(kc[rows])]
        if rows.size:
            kc[rows] = k_statistics(phi, c, n_cut, rows)
        if early:
            lo, hi = median_bounds(kc[~np.isnan(kc)], n_c)
            if np.isfinite(lo) and np.isfinite(hi) and \
                    _sides(lo, below, above) == _sides(hi, below, above):
                return hi
    return float(np.median(kc))


_RECENT: dict = {}
"""The K_c of the last few series (NaN: not computed yet): the record extension asks at a
length whether K is on the side that decides agreement, and then, on the record it stops
at, for K itself (the same series twice; the second call computes only the missing K_c)."""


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
                       seed: int = 0, constant_tol: float = 1.0e-9,
                       below: float | None = None, above: float | None = None) -> float:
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

    ``bands`` ≤ 1 gives the plain :func:`zero_one_test`.  Other parameters as there
    (``below``, ``above``: the early exit, residual method only).
    """
    if method not in BAND_METHODS:
        raise ValueError(f"method must be one of {BAND_METHODS}; got {method!r}")
    phi = np.asarray(series, dtype=float).ravel()
    kwargs = dict(n_c=n_c, seed=seed, constant_tol=constant_tol)
    early = dict(below=below, above=above)
    if bands <= 1 or not np.all(np.isfinite(phi)):
        return zero_one_test(phi, **kwargs, **early)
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
    return zero_one_test(resid, **kwargs, **early)
