"""Amplitude spectra of synthetic sums of sines (amplitudes known by construction)."""

import numpy as np
import pytest

from geardyn.analysis.spectrum import amplitude_spectrum, dominant_peaks

SPP = 64                      # samples per mesh period
N = SPP * 128                 # 128 mesh periods: mesh harmonics and halves fall on bins
T = np.arange(N) / SPP        # time in mesh periods


def test_on_bin_sines_give_their_amplitudes():
    x = 3.0 + 1.0 * np.cos(2 * np.pi * T + 0.3) + 0.25 * np.sin(2 * np.pi * 0.5 * T) \
        + 0.1 * np.cos(2 * np.pi * 3.0 * T - 1.0)
    f, a = amplitude_spectrum(x, SPP)
    assert f[1] == pytest.approx(1.0 / 128)          # resolution 1/(record in periods)
    for freq, amp in [(1.0, 1.0), (0.5, 0.25), (3.0, 0.1)]:
        # Hann window, coherent-gain normalisation: exact on bin (Heinzel et al. 2002)
        assert a[np.argmin(np.abs(f - freq))] == pytest.approx(amp, rel=1e-9)
    assert a[0] == pytest.approx(0.0, abs=1e-12)       # mean removed
    peaks = dominant_peaks(f, a, 3)
    assert [p[0] for p in peaks] == [1.0, 0.5, 3.0]


def test_off_bin_amplitude_within_scalloping_loss():
    # Half-bin offset: Hann scalloping loss is 0.8488 (−1.42 dB; Heinzel et al. 2002),
    # so the peak bin reads between 0.8488 and 1 of the true amplitude.
    x = 0.7 * np.sin(2 * np.pi * (1.0 + 0.5 / 128) * T)
    f, a = amplitude_spectrum(x, SPP)
    assert a.max() == pytest.approx(0.7 * 0.8488, rel=2e-3)


def test_dc_and_nyquist_and_rectangular():
    x = 2.0 + 0.5 * np.cos(np.pi * np.arange(N))        # Nyquist tone, amplitude 0.5
    f, a = amplitude_spectrum(x, SPP, window_name="rectangular", remove_mean=False)
    assert a[0] == pytest.approx(2.0) and a[-1] == pytest.approx(0.5)
    assert f[-1] == pytest.approx(SPP / 2)


def test_bad_input():
    with pytest.raises(ValueError, match="samples_per_period"):
        amplitude_spectrum(np.ones(8), 0.0)
    with pytest.raises(ValueError, match="window"):
        amplitude_spectrum(np.ones(8), 4, window_name="kaiser")


def test_odd_length_has_no_nyquist_bin():
    """N odd: every bin but DC has a negative-frequency twin, the last one too.  A pure
    sinusoid on the last bin, m = (N - 1)/2, reads its amplitude (closed form: a cos
    sampled on a DFT bin, rectangular window, |X_m| = a N/2)."""
    n = 2 * 64 + 1
    m = (n - 1) // 2
    k = np.arange(n)
    x = 0.3 * np.cos(2 * np.pi * m * k / n + 0.4)
    f, a = amplitude_spectrum(x, SPP, window_name="rectangular")
    assert f.size == m + 1 and f[-1] == pytest.approx(m * SPP / n)
    assert a[-1] == pytest.approx(0.3, rel=1e-12)
