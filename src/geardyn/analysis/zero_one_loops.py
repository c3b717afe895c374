"""Compiled loops of :func:`geardyn.analysis.zero_one.k_statistics` (numba, cached, one
thread): the translation variables with the cumulative |z|², the even part of the power
spectrum, and M_c, D_c and K_c from them (GM09 eqs. (2.1)–(3.1)).  Kept apart so that
importing :mod:`.zero_one` loads no numba (the Snakefile's parse imports it).
"""

from __future__ import annotations

import numba
import numpy as np

from ..dynamics import jit  # noqa: F401  (the cache locator, before any function is decorated)


@numba.njit(cache=True)
def translation(phi, phase, rows, z, c2):
    """z[r, :N] = p_c + i q_c = Σ_{j' ≤ j} φ(j') e^{i j' c}, c of table row ``rows[r]``
    (GM09 eq. (2.1)), the same sequential sums, to the bit, as np.cumsum; zeros after N
    (the FFT's padding); c2[r, j] = Σ_{j' < j} |z_j'|²."""
    n = phi.size
    for r in range(rows.size):
        re, im, s = 0.0, 0.0, 0.0
        c2[r, 0] = 0.0
        for j in range(n):
            w = phase[rows[r], j]
            re += phi[j] * w.real
            im += phi[j] * w.imag
            z[r, j] = complex(re, im)
            s += re * re + im * im
            c2[r, j + 1] = s
        z[r, n:] = 0.0


@numba.njit(cache=True)
def even_power(f, even):
    """Even part of the power |f|² (rows of the FFT of z): Re ifft(|f|²) = irfft(even),
    stored complex (imaginary part 0) because scipy's irfft copies a real input to complex."""
    m = f.shape[1]
    for r in range(f.shape[0]):
        even[r, 0] = complex(f[r, 0].real * f[r, 0].real + f[r, 0].imag * f[r, 0].imag, 0.0)
        for i in range(1, even.shape[1]):
            a, b = f[r, i], f[r, m - i]
            even[r, i] = complex((a.real * a.real + a.imag * a.imag
                                  + (b.real * b.real + b.imag * b.imag)) * 0.5, 0.0)


@numba.njit(cache=True)
def correlations(c2, acf, mean_sq, osc, rows, k):
    """K_c of each row from the cumulative sums c2 of |z|² and the autocorrelation of z
    (``acf[:, n]`` = Σ_j Re z_{j+n} z̄_j): M_c(n), D_c(n), corr(ξ, D_c) (GM09 (2.2)–(3.1))."""
    n, n_cut = c2.shape[1] - 1, acf.shape[1] - 1
    d = np.empty(n_cut)
    xi_mean = 0.5 * (n_cut + 1)
    xi2 = 0.0
    for lag in range(1, n_cut + 1):
        xi2 += (lag - xi_mean) ** 2
    for r in range(c2.shape[0]):
        d_sum = 0.0
        for lag in range(1, n_cut + 1):
            # Σ_{j<N−n}|z_j|² + Σ_{j≥n}|z_j|² − 2 Σ_j Re z_{j+n} z̄_j, over the N − n pairs
            msd = (c2[r, n - lag] + (c2[r, n] - c2[r, lag]) - 2.0 * acf[r, lag]) / (n - lag)
            d[lag - 1] = msd - mean_sq * osc[rows[r], lag - 1]
            d_sum += d[lag - 1]
        d_mean = d_sum / n_cut
        num, dd2 = 0.0, 0.0
        for lag in range(1, n_cut + 1):
            dd = d[lag - 1] - d_mean
            num += dd * (lag - xi_mean)
            dd2 += dd * dd
        denom = np.sqrt(xi2 * dd2)
        k[r] = num / denom if denom > 0 else 0.0
