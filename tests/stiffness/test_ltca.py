"""LTCA load sharing and the paper's fit (29)-(30) (docs/model.md#mesh-stiffness)."""

import numpy as np
import pytest

from geardyn.config import load_config
from geardyn.geometry import GearPair
from geardyn.stiffness.contact import ContactLaw
from geardyn.stiffness.ltca import (MeshPositions, Modifications, fit_deflection,
                                    fit_stiffness, pair_compliance, solve_load_sharing)


def _setup(*overrides, phase=None, contact="palmov"):
    pair = GearPair.from_config(load_config(None, list(overrides)))
    phase = np.arange(128) / 128 if phase is None else np.asarray(phase)
    pos = MeshPositions.of(pair, phase)
    law = ContactLaw(contact, youngs_modulus=pair.youngs_modulus,
                     poisson_ratio=pair.poisson_ratio, length=pair.face_width)
    q = pair_compliance(pair, pos)[:, None, :]
    return pair, pos, law, q, np.zeros_like(q)


def test_load_shares_sum_to_one_and_switch_where_geometry_says():
    pair, pos, law, q, g = _setup()
    sol = solve_load_sharing(q, g, law, 4500.0)
    share = sol.load_share
    assert np.allclose(share.sum(axis=0), 1.0, atol=1e-12)         # Σ c_j = 1
    assert np.all(share[~pos.in_contact] == 0.0)                   # no load out of contact
    assert np.all(share >= 0.0)
    loaded = (share > 0).sum(axis=0)
    # two pairs exactly for φ ≤ ε − 1, one pair after (geometry, docs/model.md#geometry)
    assert np.array_equal(loaded == 2, pos.phase <= pair.contact_ratio - 1.0)
    # compatibility: in double contact both pairs have the same deflection Z
    d = q[:, 0, :] * sol.pair_loads + law.approach(sol.pair_loads)
    two = loaded == 2
    assert np.allclose(d[0, two], sol.approach[two], rtol=1e-10)
    assert np.allclose(d[1, two], sol.approach[two], rtol=1e-10)


def test_equal_gears_give_a_symmetric_curve():
    # z_s = z_p: the mesh is symmetric about the pitch point, the pair at s mirrors the pair
    # at AD − s, i.e. phase φ mirrors φ' = (ε − 1 − φ) mod 1 (docs/stiffness.md).
    pair = GearPair.from_config(load_config(None, ["gear.teeth_gear=30"]))
    eps = pair.contact_ratio
    phi = np.array([0.05, 0.2, 0.4, 0.75, 0.8, 0.9])
    mirror = np.mod(eps - 1.0 - phi, 1.0)
    ks = []
    for ph in (phi, mirror):
        _, pos, law, q, g = _setup("gear.teeth_gear=30", phase=ph)
        ks.append(solve_load_sharing(q, g, law, 4500.0).tangent_stiffness)
    assert np.allclose(ks[0], ks[1], rtol=1e-9)


def test_more_load_stiffer_and_fit_nonlinear():
    pair, pos, law, q, g = _setup()
    load = 4500.0
    loads = np.array([0.1, 0.5, 0.9]) * load
    sols = [solve_load_sharing(q, g, law, f) for f in loads]
    z = np.array([s.approach for s in sols])
    k = np.array([s.tangent_stiffness for s in sols])
    assert np.all(np.diff(k, axis=0) > 0)                   # Palmov contact stiffens with load
    a, b, c = fit_deflection(loads, z)
    for i, f in enumerate(loads):                            # exact through the 3 points
        assert np.allclose(a + b * f + c * f ** (2 / 3), z[i], rtol=1e-10)
    assert np.all(c > 0)                                     # the T^(2/3) term is used
    assert np.all(c * load ** (2 / 3) > 0.03 * (a + b * load + c * load ** (2 / 3)))
    # the fit's tangent at the operating load is close to the exact LTCA tangent dF/dZ
    exact = solve_load_sharing(q, g, law, load).tangent_stiffness
    assert np.allclose(fit_stiffness(b, c, load), exact, rtol=5e-3)


def test_linear_contact_fit_is_linear():
    # With the linear Hertz law the deflection is exactly linear: a = c = 0, K = 1/b.
    pair, pos, law, q, g = _setup(contact="hertz_linear")
    loads = np.array([450.0, 2250.0, 4050.0])
    z = np.array([solve_load_sharing(q, g, law, f).approach for f in loads])
    a, b, c = fit_deflection(loads, z)
    exact = solve_load_sharing(q, g, law, 4500.0).tangent_stiffness
    assert np.allclose(1.0 / b, exact, rtol=1e-9)
    assert np.all(np.abs(c * 4500.0 ** (2 / 3)) < 1e-9 * z[-1])


def test_tip_relief_unloads_the_entering_pair():
    pair, pos, law, q, _ = _setup()
    mods = Modifications(tip_relief_amplitude=20e-6, tip_relief_length=0.3 * pair.ad)
    g = mods.profile_gap(pos.path, pair.ad)[:, None, :]
    plain = solve_load_sharing(q, np.zeros_like(q), law, 4500.0)
    relieved = solve_load_sharing(q, g, law, 4500.0)
    # at φ = 0 the new pair enters at the (relieved) gear tip: 20 µm exceeds the ~15 µm
    # deflection, so it carries nothing; without relief it carries ~40 %
    assert relieved.load_share[0, 0] == 0.0
    assert plain.load_share[0, 0] > 0.3
    assert np.allclose(relieved.load_share.sum(axis=0), 1.0, atol=1e-12)


def test_crowned_slices_load_the_middle():
    pair, pos, law, q, _ = _setup()
    n = 5
    lawn = ContactLaw("palmov", youngs_modulus=pair.youngs_modulus,
                      poisson_ratio=pair.poisson_ratio, length=pair.face_width / n)
    qn = np.repeat(q * n, n, axis=1)                      # strip compliance ∝ 1/width
    g = np.broadcast_to(Modifications(lead_crowning=5e-6).lead_gap(n)[None, :, None], qn.shape)
    sol = solve_load_sharing(qn, g, lawn, 4500.0)
    strips = sol.strip_loads[:, :, -1].sum(axis=0)         # single contact at the last phase
    assert strips[2] > strips[1] > strips[0]
    assert strips[0] == pytest.approx(strips[4], rel=1e-9)  # symmetric crowning
    # uncrowned strips reproduce the unsliced solution (independent springs in parallel
    # are not exactly equal: the Palmov law per strip differs from the full-width law)
    flat = solve_load_sharing(qn, np.zeros_like(qn), lawn, 4500.0)
    assert np.allclose(flat.load_share, solve_load_sharing(q, np.zeros_like(q), law, 4500.0).load_share,
                       atol=0.02)
