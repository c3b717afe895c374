"""Fourier series (31) of K(φ) (docs/model.md#mesh-stiffness)."""

import numpy as np
import pytest

from geardyn.stiffness import fourier


def test_recovers_a_known_series():
    # K = K_m [1 + 0.2 cos(2πφ + 0.3) + 0.05 cos(6πφ − 1)], sampled at 64 points
    phi = np.arange(64) / 64
    k = 5e8 * (1 + 0.2 * np.cos(2 * np.pi * phi + 0.3) + 0.05 * np.cos(6 * np.pi * phi - 1.0))
    mean, amp, psi = fourier.harmonics(k, 5)
    assert mean == pytest.approx(5e8, rel=1e-12)
    assert np.allclose(amp, [0.2, 0.0, 0.05, 0.0, 0.0], atol=1e-12)
    assert psi[0] == pytest.approx(0.3, abs=1e-10) and psi[2] == pytest.approx(-1.0, abs=1e-10)
    fine = np.linspace(0, 1, 101)
    ref = 5e8 * (1 + 0.2 * np.cos(2 * np.pi * fine + 0.3) + 0.05 * np.cos(6 * np.pi * fine - 1.0))
    assert np.allclose(fourier.evaluate(mean, amp, psi, fine), ref, rtol=1e-12)


def test_rectangular_wave_coefficients():
    # Rectangular wave k_d on [0, d), k_s after: a-th cosine amplitude of the continuous
    # wave 2 (k_d − k_s) |sin(π a d)| / (π a); sampled at 8192 points the discrete values
    # agree to O((a/N)²).
    n, d, kd, ks = 8192, 0.6875, 8e8, 5e8   # d N integer: the samples are an exact rectangle
    phi = np.arange(n) / n
    k = np.where(phi < d, kd, ks)
    mean, amp, _ = fourier.harmonics(k, 5)
    a = np.arange(1, 6)
    exact = 2 * (kd - ks) * np.abs(np.sin(np.pi * a * d)) / (np.pi * a)
    assert mean == pytest.approx(ks + d * (kd - ks), rel=1e-4)
    assert np.allclose(amp * mean, exact, rtol=1e-5)


def test_all_harmonics_interpolate_the_samples():
    rng = np.random.default_rng(1)
    k = 5e8 + 1e8 * rng.random(65)                 # odd N: (N − 1)/2 = 32 harmonics
    phi = np.arange(65) / 65
    mean, amp, psi = fourier.harmonics(k, 32)
    assert np.allclose(fourier.evaluate(mean, amp, psi, phi), k, rtol=1e-12)
