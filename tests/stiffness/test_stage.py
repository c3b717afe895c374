"""The stiffness stage dataset, friction effect, ISO comparison and CLI (docs/model.md#mesh-stiffness)."""

import json
import math

import numpy as np
import pytest

from geardyn.cli import main
from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.io import read_dataset, write_dataset
from geardyn.stiffness import fourier
from geardyn.stiffness.mesh import compute_mesh_stiffness, summary


@pytest.fixture(scope="module")
def default():
    config = load_config()
    return GearPair.from_config(config), compute_mesh_stiffness(config)


def test_dataset_contract(default, tmp_path):
    _, ds = default
    assert list(ds["friction_coefficient"].values) == [0.0, 0.05, 0.09]
    assert ds["phase"].size == 128 and ds["harmonic"].size == 15
    assert np.allclose(np.diff(ds["phase"].values), 1 / 128) and ds["phase"].values[0] == 0.0
    assert ds["mesh_stiffness"].dims == ("friction_coefficient", "phase")
    assert ds["load_share"].dims == ("friction_coefficient", "pair", "phase")
    assert ds["mesh_stiffness"].attrs["units"] == "N m-1"
    assert ds["stiffness_harmonic_phase"].attrs["units"] == "rad"
    share = ds["load_share"].values
    assert np.allclose(share.sum(axis=1), 1.0, atol=1e-12)
    assert np.all(share[:, ds["in_contact"].values == 0] == 0.0)
    path = write_dataset(ds, tmp_path / "mesh_stiffness.nc", title="test")
    back = read_dataset(path)
    assert np.allclose(back["mesh_stiffness"], ds["mesh_stiffness"], rtol=0)


def test_fourier_reconstruction_error(default):
    # 15 harmonics of the discontinuous K(φ): RMS error 3.6 % of K_m, max 18-19 % at the
    # two jumps (Gibbs); measured, docs/stiffness.md.  The mean is exact.
    _, ds = default
    for mu in ds["friction_coefficient"].values:
        sel = ds.sel(friction_coefficient=mu)
        k = sel["mesh_stiffness"].values
        rec = fourier.evaluate(sel["stiffness_mean"], sel["stiffness_harmonic_amplitude"],
                               sel["stiffness_harmonic_phase"], ds["phase"].values)
        err = rec - k
        assert float(sel["stiffness_mean"]) == pytest.approx(k.mean(), rel=1e-12)
        assert np.sqrt(np.mean(err ** 2)) / k.mean() < 0.05
        assert np.abs(err).max() / k.mean() < 0.25


def test_friction_stiffens_approach_softens_recess(default):
    # Paper Fig. 8b: "a few per cent", higher in approach, lower in recess.  Measured in
    # single contact: +3.3 % / −3.4 % at μ = 0.05, +5.9 % / −6.2 % at μ = 0.09.
    pair, ds = default
    phi = ds["phase"].values
    single = phi > pair.contact_ratio - 1.0
    approach = single & (phi < pair.pitch_phase(0))
    recess = single & (phi > pair.pitch_phase(0))
    k0 = ds["mesh_stiffness"].sel(friction_coefficient=0.0).values
    for mu, lo, hi in ((0.05, 0.02, 0.05), (0.09, 0.04, 0.09)):
        r = ds["mesh_stiffness"].sel(friction_coefficient=mu).values / k0 - 1.0
        assert np.all((r[approach] > lo) & (r[approach] < hi))
        assert np.all((r[recess] < -lo) & (r[recess] > -hi))


SETS = [(17, 40, 0.001, 0.1, -0.1), (20, 60, 0.002), (30, 45, 0.003), (25, 100, 0.005),
        (40, 80, 0.008), (100, 100, 0.002)]


@pytest.mark.parametrize("gear_set", SETS)
def test_mean_stiffness_against_iso(gear_set, iso_set_config):
    # K_m / (c_γα B), measured (docs/stiffness.md): hertz_linear 0.81-0.99 (within ±20 %
    # of ISO 6336-1 for every set), palmov 0.73-0.89 (the load-dependent contact is softer
    # than the linear Hertz reference), weber 0.75-0.89.
    lin = summary(compute_mesh_stiffness(iso_set_config(*gear_set, contact_model="hertz_linear")))
    assert 0.8 <= lin["k_mean_to_iso"] <= 1.2
    pal = summary(compute_mesh_stiffness(iso_set_config(*gear_set)))
    assert 0.7 <= pal["k_mean_to_iso"] < lin["k_mean_to_iso"]
    # the two load-dependent laws (Palmov, Weber) are independent formulas: K_m within 3 %
    web = summary(compute_mesh_stiffness(iso_set_config(*gear_set, contact_model="weber")))
    assert web["k_mean_N_per_m"] == pytest.approx(pal["k_mean_N_per_m"], rel=0.03)


def test_cli_json(capsys):
    assert main(["stiffness", "--set", "stiffness.positions=64", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("k_mean_N_per_m", "k_single_min_N_per_m", "k_double_max_N_per_m",
                "contact_ratio", "iso_c_prime_th", "iso_c_prime", "iso_c_gamma_alpha",
                "iso_k_mesh_N_per_m"):
        assert math.isfinite(out[key])
    assert out["k_single_min_N_per_m"] < out["k_mean_N_per_m"] < out["k_double_max_N_per_m"]
    assert out["iso_c_prime_th"] == pytest.approx(17.1984, abs=1e-4)   # hand value, test_iso6336


def test_cli_reports_bad_key(capsys):
    assert main(["stiffness", "--set", "stiffness.positions=10"]) == 2
    assert "stiffness.positions" in capsys.readouterr().err


def test_fit_deviation_flags_tip_relief():
    # Without modifications the paper's 3-point fit gives the LTCA tangent to 0.11 %; with
    # tip relief a pair engages between 0.1 F and F, a kink the smooth fit (29) cannot
    # follow (measured 37 %): the dataset reports it, exact_tangent is the remedy.
    plain = summary(compute_mesh_stiffness(load_config(None, ["stiffness.positions=64"])))
    assert plain["fit_tangent_deviation"] < 2e-3
    relief = ["stiffness.positions=64", "stiffness.tip_relief.amplitude=1.0e-5",
              "stiffness.tip_relief.length=0.002"]
    fit = summary(compute_mesh_stiffness(load_config(None, relief)))
    exact = summary(compute_mesh_stiffness(load_config(None, relief + ["stiffness.stiffness_definition=exact_tangent"])))
    assert fit["fit_tangent_deviation"] > 0.1
    assert exact["k_mean_N_per_m"] == pytest.approx(plain["k_mean_N_per_m"], rel=0.01)
