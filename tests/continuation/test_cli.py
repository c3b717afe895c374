"""``geardyn orbit`` and ``geardyn continue`` on config/test.yaml."""

import json

import numpy as np

from geardyn.cli import main
from geardyn.io import read_dataset

CONFIG = "config/test.yaml"


def test_orbit_json(capsys):
    # Ω = 0.6 lies on the stable period-1 part of Fig. 9b (docs/continuation.md)
    rc = main(["orbit", "--config", CONFIG, "--set", "dynamics.omega=0.6",
               "--set", "friction.coefficient=0.05", "--period", "2", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["minimal_period"] == 1 and out["period"] == 2 and out["stable"] is True
    mod = np.array(out["multiplier_moduli"])
    assert np.all(np.diff(mod) <= 0) and mod[0] < 1.0
    # the period-2 multipliers are the squares of the period-1 ones
    rc = main(["orbit", "--config", CONFIG, "--set", "dynamics.omega=0.6",
               "--set", "friction.coefficient=0.05", "--json"])
    one = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(np.array(one["multiplier_moduli"]) ** 2, mod, rtol=1e-6)
    np.testing.assert_allclose(list(one["poincare"].values()), list(out["poincare"].values()),
                               rtol=0, atol=1e-8 * max(map(abs, one["poincare"].values())))


def test_bad_period_is_one_line_error(capsys):
    assert main(["orbit", "--config", CONFIG, "--period", "0", "--json"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "--period" in err and "allowed: an integer >= 1" in err


def test_unknown_sweep_is_one_line_error(capsys):
    assert main(["continue", "--config", CONFIG, "--sweep", "nope", "--out", "x.nc"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "--sweep 'nope': not in 'sweeps'; allowed: fig09a" in err


def test_continue_writes_cf_dataset(tmp_path):
    out = tmp_path / "c.nc"
    rc = main(["continue", "--config", CONFIG, "--sweep", "fig09b", "--set",
               "sweeps.fig09b.stop=0.8", "--out", str(out)])
    assert rc == 0
    ds = read_dataset(out)
    assert int(ds["branch_period"][0]) == 1 and int(ds["branch_parent"][0]) == -1
    lam = ds["omega"].values
    assert lam[0] == 0.5 and np.all((lam >= 0.5) & (lam <= 0.8))
    # the small hysteresis loop near Ω = 0.51: two folds, the middle part unstable
    kinds = ds["bifurcation_kind"].attrs["flag_meanings"].split()
    got = np.array([kinds[k] for k in ds["bifurcation_kind"].values])
    assert list(got[got != "grazing"]) == ["fold", "fold"]
    mu = np.hypot(ds["bifurcation_multiplier_real"], ds["bifurcation_multiplier_imag"]).values
    np.testing.assert_allclose(mu[got == "fold", 0], 1.0, atol=1e-6)
    # and the grazing points on the way (contact loss from Ω ≈ 0.62), each naming its boundary
    bounds = ds["bifurcation_boundary"].attrs["flag_meanings"].split()
    names = [bounds[k] for k in ds["bifurcation_boundary"].values[got == "grazing"]]
    assert "drive_contact_min" in names and "none" not in names
    for name in ds.variables:
        assert ds[name].attrs.get("units"), name
