"""One-sided amplitude spectra of uniformly sampled signals (the FFT panels of Figs. 10,
12, 14: amplitude of X̄_sp against frequency in units of the mesh frequency f_m).

Method (e.g. Heinzel, Rüdiger & Schilling, "Spectrum and spectral density estimation by
the DFT", MPI Gravitationsphysik 2002, §9): ``scipy.signal.periodogram`` with a periodic
(DFT-even) window w_k and ``scaling="spectrum"`` gives the one-sided power spectrum
P_m = c_m |X_m|² / S1², X_m = Σ w_k x_k e^{−2πi km/N}, S1 = Σ w_k (the window's coherent
gain), c_m = 2 except at m = 0 and at the Nyquist bin m = N/2 (N even), which have no
negative-frequency twin.  The amplitude is

    A_m = sqrt(2 P_m) (0 < m < N/2),   A_m = sqrt(P_m) (m = 0, m = N/2),

so a sinusoid a cos(2π f t + ψ) whose frequency falls on a bin gives A = a exactly; off
bin the Hann window's scalloping loss lowers the peak bin to no less than 0.849 a
(−1.42 dB, at half-bin offset).  Frequencies are f_m / f_mesh = m × samples_per_period / N.
"""

from __future__ import annotations

import numpy as np

# our names -> scipy.signal window names
_WINDOWS = {"hann": "hann", "rectangular": "boxcar"}


def amplitude_spectrum(samples, samples_per_period: float, *, window_name: str = "hann",
                       remove_mean: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum of a uniformly sampled signal.

    Parameters
    ----------
    samples : (N,) samples, uniformly spaced in time (any unit; the amplitude has it).
    samples_per_period : samples per mesh period T_m (1), so that frequency is returned in
        units of the mesh frequency f_m = 1/T_m.  For a whole number of mesh periods in
        the record the mesh harmonics fall on bins exactly.
    window_name : 'hann' (default) or 'rectangular'.
    remove_mean : subtract the mean first (then A_0 = 0; the mean of X̄_sp, the static
        deflection, would otherwise dominate the plot).

    Returns
    -------
    frequency : (N//2 + 1,) frequencies in units of f_m (1).
    amplitude : (N//2 + 1,) amplitudes, same unit as the signal.
    """
    x = np.asarray(samples, dtype=float)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"samples: need a 1-D record of at least 2 samples; got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("samples hold non-finite values")
    if not (np.isfinite(samples_per_period) and samples_per_period > 0):
        raise ValueError(f"samples_per_period must be positive; got {samples_per_period!r}")
    if window_name not in _WINDOWS:
        raise ValueError(f"window must be one of {tuple(_WINDOWS)}; got {window_name!r}")
    from scipy import signal as sps  # here: its import is most of a sweep job's start-up

    freq, power = sps.periodogram(x, fs=samples_per_period, window=_WINDOWS[window_name],
                                  detrend="constant" if remove_mean else False,
                                  return_onesided=True, scaling="spectrum")
    twin = np.full(freq.size, 2.0)
    twin[0] = 1.0
    if x.size % 2 == 0:
        twin[-1] = 1.0
    return freq, np.sqrt(twin * power)


def dominant_peaks(frequency, amplitude, n_peaks: int = 5,
                   min_relative: float = 1.0e-3) -> list[tuple[float, float]]:
    """The ``n_peaks`` largest local maxima (frequency, amplitude), largest first, among
    those above ``min_relative`` × the largest amplitude."""
    f = np.asarray(frequency)
    a = np.asarray(amplitude)
    if a.size < 3:
        return []
    interior = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:])) + 1
    interior = interior[a[interior] >= min_relative * a.max()]
    order = interior[np.argsort(a[interior])[::-1]][:n_peaks]
    return [(float(f[i]), float(a[i])) for i in order]
