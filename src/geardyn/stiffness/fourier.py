"""Fourier series of the mesh stiffness, paper eq. (31) (docs/model.md#mesh-stiffness).

    K(φ) = K_m [1 + Σ_{a=1..l} κ_a cos(2π a φ + ψ_a)]

from N samples K_n = K(n/N), n = 0..N−1 (uniform in the mesh phase φ ∈ [0, 1)):
K_m = mean K_n and K_m κ_a e^{iψ_a} = (2/N) Σ_n K_n e^{−2πi a n/N} (discrete Fourier
transform; for l < N/2 it interpolates the samples exactly when l = ⌊(N−1)/2⌋).
"""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError


def harmonics(samples, count: int):
    """(K_m, κ_a, ψ_a) of uniformly sampled K(φ) (N/m): mean (N/m), relative amplitudes
    κ_a (1) and phases ψ_a (rad) for a = 1..count."""
    k = np.asarray(samples, dtype=float)
    n = k.size
    if not 1 <= count < n / 2:
        raise ConfigError(f"key 'stiffness.harmonics': value {count!r}; allowed: 1 ≤ l < "
                          f"positions/2 = {n / 2:g}")
    spec = np.fft.rfft(k) / n
    mean = spec[0].real
    c = 2.0 * spec[1:count + 1]
    return mean, np.abs(c) / mean, np.angle(c)


def evaluate(mean, amplitude, phase, phi):
    """K(φ) (N/m) from eq. (31): mean K_m (N/m), amplitudes κ_a (1) and phases ψ_a (rad)
    for a = 1..l, at mesh phases φ (1); ``mean = 1`` gives k̄(φ) = K(φ)/K_m.  The one
    evaluation of the series (the dynamics' phase tables use it too)."""
    phi = np.asarray(phi, dtype=float)
    out = np.ones_like(phi)
    pairs = zip(np.asarray(amplitude, float).tolist(), np.asarray(phase, float).tolist())
    for a, (kappa, psi) in enumerate(pairs, start=1):
        out += kappa * np.cos(2.0 * np.pi * a * phi + psi)
    return float(mean) * out
