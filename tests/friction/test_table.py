"""Friction table, μ along the path, CLI and schema (small grids: seconds)."""

import json
import math

import numpy as np
import pytest

from geardyn.cli import main
from geardyn.config import load_config
from geardyn.errors import ConfigError
from geardyn.friction import hertz
from geardyn.friction.ehl import EHLSettings, solve_line_contact
from geardyn.friction.rheology import Lubricant
from geardyn.friction.table import (build_friction_table, load_share_piecewise, mu_along_path,
                                    nominal_load_per_width, path_kinematics, pinion_speed_rad,
                                    table_interpolator)
from geardyn.geometry import GearPair
from geardyn.io import read_dataset, write_dataset

SMALL = ["friction.table.slide_roll=[0.0, 0.25, 0.5, 1.0, 2.0]",
         "friction.table.entrainment_speed=[1.0, 4.0, 12.0]",
         "friction.table.load_per_width=[30000.0, 100000.0, 200000.0]",
         "friction.table.radius_points=2", "friction.table.path_points=41",
         "friction.fig06.slide_roll_points=11"]


@pytest.fixture(scope="module")
def config():
    return load_config(None, SMALL)


@pytest.fixture(scope="module")
def table(config):
    return build_friction_table(config, workers=1)


def test_table_grid_and_cf_attributes(table, tmp_path):
    assert table["mu_ehl"].dims == ("slide_roll", "entrainment_speed", "load_per_width", "radius")
    assert table["mu_ehl"].shape == (5, 3, 3, 2)
    assert np.all(table["mu_ehl"].isel(slide_roll=0) == 0.0)      # no sliding, no traction
    assert np.all(np.isfinite(table["mu_xu"])) and np.all(table["mu_ehl"] >= 0.0)
    path = write_dataset(table, tmp_path / "friction_table.nc", title="test")
    back = read_dataset(path)
    assert back["mu_ehl"].attrs["units"] == "1"
    np.testing.assert_allclose(back["mu_ehl"].values, table["mu_ehl"].values, rtol=0, atol=0)


def test_table_matches_a_direct_solve(config, table):
    gear = GearPair.from_config(config)
    e_red = hertz.reduced_modulus(gear.youngs_modulus, gear.poisson_ratio)
    r = float(table["radius"][1])
    sol = solve_line_contact(1e5, r, 4.0, Lubricant.from_config(config), e_red,
                             EHLSettings.from_config(config))
    got = table["mu_ehl"].sel(entrainment_speed=4.0, load_per_width=1e5, radius=r).values
    # the table chains warm starts; the converged answer is the same to solver tolerance
    np.testing.assert_allclose(got, sol.friction_coefficient(table["slide_roll"].values),
                               rtol=1e-6)


def test_interpolator_reproduces_grid_nodes(table):
    ev = table_interpolator(table)
    s, u, w, r = np.meshgrid(table.slide_roll, table.entrainment_speed, table.load_per_width,
                             table.radius, indexing="ij")
    np.testing.assert_allclose(ev(s.ravel(), u.ravel(), w.ravel(), r.ravel()),
                               table["mu_ehl"].values.ravel(), rtol=1e-12, atol=1e-15)


def test_load_share_sums_to_one_and_ranges(config):
    gear = GearPair.from_config(config)
    phase = np.linspace(0, 1, 500, endpoint=False)
    c = np.stack([load_share_piecewise(gear, phase, j) for j in range(gear.max_pairs)])
    # the paper's fallback (eq. (18)): shares of the pairs in contact sum to 1, in [1/3, 1]
    np.testing.assert_allclose(c.sum(axis=0), 1.0, atol=1e-12)
    assert c[c > 0].min() >= 1 / 3 - 1e-12 and c.max() <= 1.0 + 1e-12


def test_path_kinematics_closed_forms(config):
    gear = GearPair.from_config(config)
    omega = pinion_speed_rad(config)
    phi_p = gear.pitch_phase(0)
    sr, u, r = path_kinematics(gear, omega, phi_p, 0)
    # at the pitch point both flanks roll: S_r = 0, u_sp = ω_s r_s sin α, R = r_s r_p sin α/(r_s + r_p)
    assert abs(float(sr)) < 1e-12
    assert float(u) == pytest.approx(omega * gear.pitch_radius_pinion * math.sin(gear.pressure_angle), rel=1e-12)
    rs, rp = gear.pitch_radius_pinion, gear.pitch_radius_gear
    assert float(r) == pytest.approx(rs * rp * math.sin(gear.pressure_angle) / (rs + rp), rel=1e-12)
    # |S_r| ≤ 2 with S_r = (u_s − u_p)/u_sp
    s_all, _, _ = path_kinematics(gear, omega, np.linspace(0, 1, 101), 0)
    assert np.all(np.abs(s_all[gear.in_contact(np.linspace(0, 1, 101), 0)]) <= 2.0)


def test_mu_along_path(config, table):
    gear = GearPair.from_config(config)
    omega = pinion_speed_rad(config)
    phase = np.linspace(0, 1, 41, endpoint=False)
    w = nominal_load_per_width(config, gear)
    load = np.stack([w * load_share_piecewise(gear, phase, j) for j in range(gear.max_pairs)])
    mu = mu_along_path(table, gear, omega, phase, load)
    assert mu.shape == load.shape
    assert np.all(mu[load == 0.0] == 0.0) and np.all(mu[load > 0.0] > 0.0)
    # near the pitch point the sliding vanishes and so does the EHL friction
    mu_p = mu_along_path(table, gear, omega, np.array([gear.pitch_phase(0)]), np.array([[w]]))
    assert float(mu_p[0, 0]) < 1e-3
    # the stored path curve is this same interpolation
    np.testing.assert_allclose(table["path_mu_ehl"].values, mu, rtol=1e-12)
    with pytest.raises(ConfigError, match="pinion_speed"):
        mu_along_path(table, gear, -1.0, phase, load)


def test_fig06_curves_and_levels(table):
    # the paper's operating point (100 kW, 5000 r/min): p_h ≈ 0.77 GPa at the pitch point
    assert float(table["fig06_hertz_pressure"]) == pytest.approx(0.766e9, rel=0.01)
    ehl = table["fig06_mu_ehl"].values
    assert np.all(ehl[:, 1:] < 0.09)          # below the larger Coulomb level (paper, Fig. 6)


def test_cli_ehl_json(capsys):
    rc = main(["ehl", "--load-per-width", "1.5e5", "--radius", "0.00923", "--u-mean", "2",
               "--slide-roll", "0.3", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0
    for key in ("hertz_half_width_m", "hertz_pressure_Pa", "h_central_m", "h_min_m", "p_max_Pa",
                "friction_coefficient", "converged", "iterations", "moes_h_central_m",
                "dowson_toyoda_h_central_m"):
        assert key in out
    # h_c within 20 % of both fits (Roelands + Dowson–Higginson lower it a little)
    assert 0.8 < out["h_central_m"] / out["moes_h_central_m"] < 1.2
    assert 0.8 < out["h_central_m"] / out["dowson_toyoda_h_central_m"] < 1.2


def test_cli_error_names_the_value(capsys):
    rc = main(["ehl", "--load-per-width", "-5", "--radius", "0.01", "--u-mean", "2"])
    assert rc == 2 and "load_per_width" in capsys.readouterr().err


@pytest.mark.parametrize("override,key", [
    ("lubricant.viscosity=0.0", "lubricant.viscosity"),
    ("lubricant.pressure_viscosity_coefficient=-1.0e-8", "lubricant.pressure_viscosity_coefficient"),
    ("lubricant.density=0.0", "lubricant.density"),
    ("lubricant.roelands_index=2.5", "lubricant.roelands_index"),
    ("friction.table.load_per_width=[-1.0, 2.0]", "friction.table.load_per_width"),
    ("friction.ehl.nodes=5", "friction.ehl.nodes"),
    ("lubricant.viscosity_model=vogel", "lubricant.viscosity_model"),
])
def test_schema_rejects_bad_input(override, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config(None, [override])


def test_table_rejects_unsorted_grid():
    # the config check refuses a decreasing axis before any stage runs, naming the key
    with pytest.raises(ConfigError, match="entrainment_speed.*strictly increasing"):
        load_config(None, SMALL + ["friction.table.entrainment_speed=[4.0, 1.0]"])
    # and the stage itself refuses it for callers that bypass the config check
    cfg = load_config(None, SMALL)
    cfg["friction"]["table"]["entrainment_speed"] = [4.0, 1.0]
    with pytest.raises(ConfigError, match="entrainment_speed"):
        build_friction_table(cfg, workers=1)


def test_cli_friction_table_writes_a_cf_dataset(tmp_path):
    out = tmp_path / "ft.nc"
    sets = [a for s in SMALL + ["friction.table.radius_points=1"] for a in ("--set", s)]
    assert main(["friction-table", *sets, "--out", str(out), "--workers", "1"]) == 0
    ds = read_dataset(out)
    assert ds.attrs["Conventions"] == "CF-1.11" and "friction" in json.loads(ds.attrs["config_json"])
    assert ds["mu_ehl"].shape == (5, 3, 3, 1)
    # one radius: the interpolator drops that axis and still reproduces the nodes
    ev = table_interpolator(ds)
    assert float(ev(0.5, 4.0, 1e5, 0.0).item()) == pytest.approx(
        ds["mu_ehl"].sel(slide_roll=0.5, entrainment_speed=4.0, load_per_width=1e5).item(), rel=1e-12)
