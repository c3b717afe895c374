"""Record extension of values whose indicators disagree (geardyn.analysis.record_extension,
docs/analysis.md, "Record extension")."""

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.dynamics.cli import point_payload

# Ω = 2.4, ζ = 0.07, μ0 = 0.40 (a Fig. 13b value, paper config): two-band, phase-coherent
# chaos with λ1 ≈ 0.03 per mesh period (stable over 200 … 20 000 periods), whose 0–1 test K
# converges slowly: K (band residual) = 0.45 / 0.63 / 0.95 at N = 1000 / 3000 / 10 000
# (docs/analysis.md, "Record extension").
WEAK_CHAOS = ["dynamics.omega=2.4", "dynamics.mesh_damping_ratio=0.07",
              "friction.coefficient=0.40", "solver.transient_periods=500",
              "solver.recorded_periods=200"]


def _point(extra):
    return point_payload(load_config("config/config.yaml", WEAK_CHAOS + extra))


@pytest.fixture(scope="module")
def unextended():
    return _point(["analysis.extend_record=[]"])


def test_weak_chaos_disagrees_on_the_short_record(unextended):
    p = unextended
    assert p["record_periods"] == 200
    assert p["period"] == 0 and p["lle"] > 0.01      # chaos by λ1 ...
    assert p["k01"] < 0.8                             # ... not (yet) by the 0-1 test
    assert not p["indicators_agree"]


def test_extension_resolves_it_on_the_longer_record(unextended):
    p = _point(["analysis.extend_record=[10000]"])
    assert p["record_periods"] == 10000
    assert p["regime"] == "chaos" and p["indicators_agree"]
    assert p["k01"] > 0.9
    # λ1 is a property of the attractor, not of the record length (±0.01 per period)
    assert p["lle"] == pytest.approx(0.03, abs=0.01)
    # the distinct-point count stays that of the stored (figure) record
    assert p["n_distinct"] == unextended["n_distinct"]


def test_agreeing_values_are_not_extended():
    # Ω = 1.0 (default config, μ0 = 0.05): period 1, all three indicators agree at 200
    p = point_payload(load_config("config/config.yaml", [
        "dynamics.omega=1.0", "solver.transient_periods=500", "solver.recorded_periods=200",
        "analysis.extend_record=[10000]"]))
    assert (p["period"], p["record_periods"], p["indicators_agree"]) == (1, 200, True)


def test_fft_mean_square_displacement_equals_the_direct_average():
    from geardyn.analysis.zero_one import _mean_square_displacement, frequencies

    rng = np.random.default_rng(3)
    for phi in (rng.standard_normal(500), np.sin(0.7 * np.arange(500)) + 0.3):
        c = frequencies(20, 1)[:, None]
        z = np.cumsum(phi * np.exp(1j * np.arange(1, 501) * c), axis=1)
        direct = np.array([np.mean(np.abs(z[:, n:] - z[:, :-n]) ** 2, axis=1)
                           for n in range(1, 51)]).T
        np.testing.assert_allclose(_mean_square_displacement(z, 50), direct,
                                   rtol=1e-10, atol=1e-10 * direct.max())
