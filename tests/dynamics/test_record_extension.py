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


def _weak_chaos_values(mus):
    """Models and stored-record results of the Fig. 13b point at several μ0 (paper config)."""
    from geardyn.dynamics.trajectory import point

    out = [point(load_config("config/config.yaml", WEAK_CHAOS + [f"friction.coefficient={mu}"]))
           for mu in mus]
    config = load_config("config/config.yaml", WEAK_CHAOS)
    models = [m for m, _ in out]
    stacked = [np.concatenate([getattr(r, k) for _, r in out])
               for k in ("state", "poincare", "lle", "status")]
    return config, models, stacked


def _extend(config, models, stacked, lengths):
    from geardyn.analysis.indicators import AnalysisSettings
    from geardyn.analysis.record_extension import analyse_values

    settings = AnalysisSettings.from_mapping({**config["analysis"], "extend_record": lengths})
    return analyse_values(models, *stacked, config["solver"], settings)


def test_extension_stops_at_the_first_length_that_agrees():
    # μ0 = 0.40: K = 0.89 on the first 6000 periods of the continuation, below 0.8 on the
    # first 4000 (measured with this test's setup); λ1 = 0.035 decides chaos throughout
    config, models, stacked = _weak_chaos_values([0.40])
    lengths = [2000, 4000, 6000, 8000, 10000]
    (ind,), used = _extend(config, models, stacked, lengths)
    assert used[0] == 6000 and ind.agree and ind.regime_label == "chaos"
    # the same record as a single extension of that length: K to the bit (the pieces
    # repeat the states exactly), λ1 to the re-alignment of the tangent between pieces
    (alone,), _ = _extend(config, models, stacked, [6000])
    assert ind.k01 == alone.k01 and ind.period == alone.period
    assert ind.lle == pytest.approx(alone.lle, abs=1e-3)
    (short,), used_short = _extend(config, models, stacked, [4000])
    assert used_short[0] == 4000 and not short.agree


def test_extension_is_independent_of_the_batch(monkeypatch):
    from geardyn.analysis import record_extension

    mus = [0.30, 0.40, 0.50]
    config, models, stacked = _weak_chaos_values(mus)
    lengths = [2000, 4000, 6000, 8000, 10000]
    together = _extend(config, models, stacked, lengths)
    # the values stop at different lengths, so the batch mixes them (which lengths, beyond
    # 0.50 before 0.40, depends on the last bits of these chaotic records, i.e. on numpy's
    # CPU dispatch: [6000, 6000, 4000] with AVX2, [8000, 6000, 4000] with AVX-512)
    assert len(set(together[1])) >= 2 and together[1][2] < together[1][1]
    monkeypatch.setattr(record_extension, "EXTENSION_LANES", 1)
    one_lane = _extend(config, models, stacked, lengths)
    for b in range(len(mus)):
        alone = _extend(config, models[b:b + 1], [a[b:b + 1] for a in stacked], lengths)
        for other in (alone, (one_lane[0][b:b + 1], one_lane[1][b:b + 1])):
            assert other[0][0] == together[0][b] and other[1][0] == together[1][b]
