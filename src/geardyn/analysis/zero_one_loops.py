"""Compiled loop of :func:`geardyn.analysis.zero_one.k_statistics` (numba, cached, one
thread): the modified displacement D_c(n) of each frequency from the series'
autocorrelation and a few sums over the record, and K_c from it (GM09 eqs. (2.1)–(3.1)).
Kept apart so that importing :mod:`.zero_one` loads no numba (the Snakefile's parse
imports it).
"""

from __future__ import annotations

import numba
import numpy as np

from ..dynamics import jit  # noqa: F401  (the cache locator, before any function is decorated)


@numba.njit(cache=True)
def k_from_autocorrelation(x, mean, acf, phase, rows, k):
    """K_c of each row: c of table row ``rows[r]`` (``phase[row, j − 1]`` = e^{i j c}).

    ``x`` = φ − Eφ (the centred series, N points), ``mean`` = Eφ, ``acf[d]`` =
    Σ_a x(a) x(a + d) for d < n_cut = ``acf.size``.  With z(j) = Σ_{a≤j} x(a) e^{iac},
    the window sums Δ_j(n) = z(j + n) − z(j), j = 0 … N − n − 1, give GM09's
    M_c(n) = μ² (1 − cos nc)/(1 − cos c) + ⟨|Δ_j|²⟩ + 2μ ⟨Re E_j Δ̄_j⟩ (φ = μ + x, E_j the
    window sum of e^{ikc}), so D_c(n) = ⟨|Δ_j|²⟩ + 2μ ⟨Re E_j Δ̄_j⟩ exactly, and:

    * Σ_j |Δ_j|² = Σ_{d<n} w_d cos(dc) Σ_a x(a) x(a+d) [(n−d) − (n−d−a)⁺ − (a−N+n)⁺]
      (w_0 = 1, else 2; the bracket counts the windows holding both points, for any
      n < N) = T(n) − Σ_{b<n} (n−b) g(b) − Σ_{b<n−1} (n−1−b) h(b), with T(n) =
      Σ_{d<n} (n−d) w_d cos(dc) acf(d) and the deficits of the first and last points from
      g(b) = x(b) (2 Re e^{ibc} z̄(b) − x(b)), h the same on the reversed series;
    * Σ_j E_j Δ̄_j = B_n [e^{−inc} (P(N) − P(n)) − P(N − n)], B_n = Σ_{k=1}^{n} e^{ikc},
      P(m) = Σ_{j<m} e^{ijc} z̄(j).

    So a row costs one pass over the record (z and P(N)) and O(n_cut) sums; the centred
    sums keep D_c free of the cancellation of μ² terms when |μ| ≫ std φ.  Each row
    depends on its own c only."""
    n, n_cut = x.size, acf.size
    g = np.empty(n_cut)
    h = np.empty(n_cut)
    y_head = np.empty((n_cut, 2))
    y_tail = np.empty((n_cut, 2))
    d = np.empty(n_cut)
    xi_mean = 0.5 * (n_cut + 1)
    xi2 = 0.0
    for lag in range(1, n_cut + 1):
        xi2 += (lag - xi_mean) ** 2
    for r in range(rows.size):
        row = rows[r]
        # the record's pass: z(j), Y(j) = e^{ijc} z̄(j), P(N); g and Y at both ends
        zr, zi = x[0], 0.0
        pr, pi = zr, 0.0
        g[0] = x[0] * (2.0 * zr - x[0])
        y_head[0, 0], y_head[0, 1] = zr, 0.0
        for j in range(1, n):
            e = phase[row, j - 1]
            er, ei = e.real, e.imag
            zr += x[j] * er
            zi += x[j] * ei
            yr = er * zr + ei * zi
            yi = ei * zr - er * zi
            pr += yr
            pi += yi
            if j < n_cut:
                g[j] = x[j] * (2.0 * yr - x[j])
                y_head[j, 0], y_head[j, 1] = yr, yi
            if j >= n - n_cut:
                y_tail[n - 1 - j, 0], y_tail[n - 1 - j, 1] = yr, yi
        # the reversed series' first n_cut points
        wr, wi = x[n - 1], 0.0
        h[0] = x[n - 1] * x[n - 1]
        for a in range(1, n_cut):
            e = phase[row, a - 1]
            er, ei = e.real, e.imag
            xa = x[n - 1 - a]
            wr += xa * er
            wi += xa * ei
            h[a] = xa * (2.0 * (er * wr + ei * wi) - xa)
        # T(n) and the deficits as running sums of running sums (T(n) = T(n−1) + C₀(n),
        # C₀(n) = Σ_{d<n} w_d cos(dc) acf(d)): no large terms cancel on bounded motion
        c0 = g0 = h0 = t_n = lo = up = 0.0
        br = bi = 0.0          # B_n
        hr = hi = 0.0          # P(n)
        sr = si = 0.0          # P(N) − P(N − n)
        d_sum = 0.0
        for lag in range(1, n_cut + 1):
            q = lag - 1
            cq = 1.0 if q == 0 else phase[row, q - 1].real
            c0 += (1.0 if q == 0 else 2.0) * cq * acf[q]
            t_n += c0
            g0 += g[q]
            lo += g0
            if q >= 1:
                h0 += h[q - 1]
                up += h0
            hr += y_head[q, 0]
            hi += y_head[q, 1]
            sr += y_tail[q, 0]
            si += y_tail[q, 1]
            e = phase[row, q]                       # e^{i n c}
            br += e.real
            bi += e.imag
            msd = t_n - lo - up
            # u = e^{−inc} (P(N) − P(n)) − P(N) + (P(N) − P(N − n))
            ar, ai = pr - hr, pi - hi
            ur = e.real * ar + e.imag * ai - pr + sr
            ui = e.real * ai - e.imag * ar - pi + si
            cross = br * ur - bi * ui
            d[q] = (msd + 2.0 * mean * cross) / (n - lag)
            d_sum += d[q]
        d_mean = d_sum / n_cut
        num, dd2 = 0.0, 0.0
        for lag in range(1, n_cut + 1):
            dd = d[lag - 1] - d_mean
            num += dd * (lag - xi_mean)
            dd2 += dd * dd
        denom = np.sqrt(xi2 * dd2)
        k[r] = num / denom if denom > 0 else 0.0
