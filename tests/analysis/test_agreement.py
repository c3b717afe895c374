"""Recomputed indicator agreement of a sweep dataset (geardyn.analysis.agreement)."""

import numpy as np
import pytest
import xarray as xr

from geardyn.analysis.indicators import sweep_indicators
from geardyn.analysis.agreement import agreement_summary
from geardyn.analysis.reference_systems import logistic_orbit

STATES = ("x_sp", "x_sp_velocity", "y_s", "y_s_velocity", "y_p", "y_p_velocity")


def banded_sweep():
    """Three values: P1; 2-band logistic chaos (r = 3.6, plain K = 0.35 at N = 200, see
    test_band_zero_one.py); unbanded chaos (r = 4).  λ1 stored as a positive exponent for
    the chaotic ones (ln 2 at r = 4; ≈ 0.18 at r = 3.6, Ott 2002 Fig. 2.11b)."""
    n = 200
    pts = np.zeros((1, 3, n, len(STATES)))
    pts[0, 0, :, 0] = 45.0
    pts[0, 1, :, 0] = 40.0 + 10.0 * logistic_orbit(3.6, 0.3, n)
    pts[0, 2, :, 0] = 40.0 + 10.0 * logistic_orbit(4.0, 0.3, n)
    pts[..., 2] = 0.5 * pts[..., 0]
    attrs = {"units": "1", "long_name": "x"}
    return xr.Dataset(
        {"poincare": (("direction", "value", "period", "state"), pts, attrs),
         "status": (("direction", "value"), np.zeros((1, 3), np.int8), attrs),
         "lle": (("direction", "value"), np.array([[-0.2, 0.18, np.log(2.0)]]), attrs)},
        coords={"direction": ["up"], "value": np.arange(3), "period": np.arange(n),
                "state": list(STATES)},
        attrs={"sweep": "test"})


def test_band_aware_agreement_counts():
    s = agreement_summary(banded_sweep())
    # plain: the 2-band value disagrees (chaos by λ1, K < 0.8) -> 2/3; band-aware: 3/3
    assert (s["n"], s["banded"]) == (3, 1)
    assert s["plain"] == pytest.approx(2 / 3) and s["band_aware"] == 1.0
    assert s["chaos_lowK_banded"] == s["chaos_lowK_unbanded"] == s["other"] == 0


def test_observable_must_be_an_analysed_state():
    ds = banded_sweep()
    with pytest.raises(ValueError, match="observable 'x_s'"):
        sweep_indicators(ds, observable="x_s")
    # y_s = X_sp / 2 here: same K (the test is invariant to scaling and offset of φ
    # up to the constant-series check)
    a = sweep_indicators(ds)["k01"].values
    b = sweep_indicators(ds, observable="y_s")["k01"].values
    np.testing.assert_allclose(a[:, 1:], b[:, 1:], atol=1e-9)


def test_json_lines_are_strict_json(tmp_path, capsys):
    # banded_sweep has no stored indicators_agree, so "stored" is NaN ("not computed"):
    # it must print as null, one strict JSON object per sweep (RFC 8259 has no NaN token)
    import json

    from geardyn.cli import main
    from geardyn.io import write_dataset

    ds = banded_sweep()
    for name in ds.coords:   # the CF attributes write_dataset requires
        ds[name].attrs.update({"long_name": name, **({"units": "1"} if name != "direction"
                                                     and name != "state" else {})})
    path = tmp_path / "bifurcation_test.nc"
    write_dataset(ds, path, title="banded sweep", config={})
    assert main(["agreement", str(path), str(path), "--json"]) == 0

    def refuse(token):
        raise ValueError(f"non-JSON token {token}")

    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    s = json.loads(lines[0], parse_constant=refuse)
    assert s["stored"] is None and s["n"] == 3 and s["band_aware"] == 1.0
