"""The mesh stiffness of the spur pair: ``intermediate/mesh_stiffness.nc`` (docs/model.md#mesh-stiffness).

:func:`compute_mesh_stiffness` runs, for μ = 0 and every friction coefficient of
``stiffness.friction_coefficients``, the LTCA at the loads f_i F (f = load_fractions)
and at the operating load F = T_s / r_bs (``operating``), fits eq. (29), takes the
stiffness (30), expands it in the Fourier series (31), and adds the Ishikawa curve and
the ISO 6336-1 values.  :func:`summary` gives the CLI numbers.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from ..geometry import GearPair
from ..jobs import write_output
from . import fourier, ishikawa
from .contact import ContactLaw, WeberContact
from .iso6336 import iso_stiffness
from .potential_energy import ToothProfile
from .ltca import (MeshPositions, Modifications, fit_deflection, fit_stiffness,
                   pair_compliance, solve_load_sharing)

if TYPE_CHECKING:
    import xarray as xr


def friction_list(stiffness_cfg: Mapping) -> list[float]:
    """μ = 0 plus the configured coefficients, sorted, without duplicates."""
    return sorted({0.0, *map(float, stiffness_cfg["friction_coefficients"])})


def contact_law(pair: GearPair, pos: MeshPositions, model: str, width: float):
    """The contact law of ``stiffness.contact_model`` for strips of ``width`` (m); the
    Weber law gets the centre-line distances h_s, h_p and the radius R of every pair and
    phase, shaped (pairs, 1, phases) to broadcast over the slices."""
    kw = dict(youngs_modulus=pair.youngs_modulus, poisson_ratio=pair.poisson_ratio, length=width)
    if model != "weber":
        return ContactLaw(model, **kw)
    rs = np.where(pos.in_contact, pos.rho_pinion, pair.xp)      # pitch-point dummies
    rp = np.where(pos.in_contact, pos.rho_gear, pair.xy - pair.xp)  # out of contact
    hs = ToothProfile.of(pair.tooth("pinion")).contact_point(rs)[1]
    hp = ToothProfile.of(pair.tooth("gear")).contact_point(rp)[1]
    return WeberContact(h_pinion=hs[:, None, :], h_gear=hp[:, None, :],
                        radius=(rs * rp / (rs + rp))[:, None, :], **kw)


def compute_mesh_stiffness(config: Mapping) -> xr.Dataset:
    """Dataset of the stiffness stage for a validated config (sections gear, material,
    operating, stiffness).  Names and units: docs/stiffness.md, 'Dataset'."""
    import xarray as xr

    pair = GearPair.from_config(config)
    st = config["stiffness"]
    n = int(st["positions"])
    phase = np.arange(n) / n
    pos = MeshPositions.of(pair, phase)
    torque, load = pair.operating_load(config["operating"]["power"],
                                       config["operating"]["pinion_speed"])
    slices = int(st["slices"])
    width = pair.face_width / slices
    law = contact_law(pair, pos, st["contact_model"], width)
    mods = Modifications(tip_relief_amplitude=st["tip_relief"]["amplitude"],
                         tip_relief_length=st["tip_relief"]["length"],
                         lead_crowning=st["lead_crowning"])
    gaps = (mods.profile_gap(pos.path, pair.ad)[:, None, :]
            + mods.lead_gap(slices)[None, :, None])
    fractions = np.asarray(st["load_fractions"], dtype=float)
    fit_loads = fractions * load
    mus = friction_list(st)
    definition = st["stiffness_definition"]
    fillet = st["fillet_foundation"]   # sainsot | sainsot_rim | none

    out = {k: [] for k in ("k", "k_tan", "k_exact", "k_secant", "share", "te", "a", "b", "c",
                           "mean", "amp", "psi", "te_fit", "z_fit")}
    for mu in mus:
        q = pair_compliance(pair, pos, friction_coefficient=mu, width=width,
                            fillet_foundation=fillet, nodes=int(st["quadrature_nodes"]))
        q_strip = np.repeat(q[:, None, :], slices, axis=1)
        op = solve_load_sharing(q_strip, gaps, law, load)
        z_fit = np.array([solve_load_sharing(q_strip, gaps, law, f).approach for f in fit_loads])
        a, b, c = fit_deflection(fit_loads, z_fit)
        k_tan = fit_stiffness(b, c, load, "tangent")
        k_sec = fit_stiffness(b, c, load, "secant")
        k = {"fit_tangent": k_tan, "fit_secant": k_sec,
             "exact_tangent": op.tangent_stiffness}[definition]
        mean, amp, psi = fourier.harmonics(k, int(st["harmonics"]))
        for key, val in (("k", k), ("k_tan", k_tan), ("k_exact", op.tangent_stiffness), ("k_secant", k_sec),
                         ("share", op.load_share), ("te", op.approach), ("a", a), ("b", b),
                         ("c", c), ("mean", mean), ("amp", amp), ("psi", psi),
                         ("te_fit", a + b * load + c * load ** (2.0 / 3.0)), ("z_fit", z_fit)):
            out[key].append(val)

    iso = iso_stiffness(pair, tangential_load=torque / pair.pitch_radius_pinion)
    ls = np.where(pos.in_contact, pos.rho_pinion, 0.0)
    lp = np.where(pos.in_contact, pos.rho_gear, 0.0)
    fm = ("friction_coefficient",)
    fp = ("friction_coefficient", "phase")
    fjp = ("friction_coefficient", "pair", "phase")
    one = "1"

    def var(dims, data, units, long_name, **extra):
        return xr.Variable(dims, np.asarray(data, dtype=float),
                           {"units": units, "long_name": long_name, **extra})

    ds = xr.Dataset(
        data_vars={
            "mesh_stiffness": var(fp, out["k"], "N m-1", "mesh stiffness K(phi) at the operating load",
                                  definition=definition),
            "mesh_stiffness_exact_tangent": var(fp, out["k_exact"], "N m-1",
                                                "exact LTCA tangent mesh stiffness dF/dZ"),
            "mesh_stiffness_fit_secant": var(fp, out["k_secant"], "N m-1",
                                             "secant mesh stiffness of the fit (29)"),
            "load_share": var(fjp, out["share"], one, "load share c_j of each tooth pair"),
            "transmission_error": var(fp, out["te"], "m",
                                      "loaded transmission error Z along the line of action"),
            "transmission_error_fit": var(fp, out["te_fit"], "m",
                                          "fit (29) of the transmission error at the operating load"),
            "fit_transmission_error": var(("friction_coefficient", "load_fraction", "phase"),
                                          out["z_fit"], "m",
                                          "LTCA transmission error at the fit loads f_i F"),
            "fit_a": var(fp, out["a"], "m", "coefficient a of Z = a + b F + c F^(2/3), eq. (29)"),
            "fit_b": var(fp, out["b"], "m N-1", "coefficient b of eq. (29)"),
            "fit_c": var(fp, out["c"], "m N-2/3", "coefficient c of eq. (29)"),
            "stiffness_mean": var(fm, out["mean"], "N m-1", "mean mesh stiffness K_m, eq. (31)"),
            "stiffness_harmonic_amplitude": var(("friction_coefficient", "harmonic"), out["amp"],
                                                one, "relative harmonic amplitude kappa_a, eq. (31)"),
            "stiffness_harmonic_phase": var(("friction_coefficient", "harmonic"), out["psi"], "rad",
                                            "harmonic phase psi_a, eq. (31)"),
            "in_contact": var(("pair", "phase"), pos.in_contact, one,
                              "1 where the pair is inside the path of contact AD"),
            "friction_arm_pinion": var(("pair", "phase"), ls, "m",
                                       "friction arm L_s,j eq. (8) (0 out of contact)"),
            "friction_arm_gear": var(("pair", "phase"), lp, "m",
                                     "friction arm L_p,j eq. (8) (0 out of contact)"),
            "friction_direction": var(("pair", "phase"), np.where(pos.in_contact, pos.direction, 0.0),
                                      one, "direction coefficient lambda_j eq. (10)"),
            "ishikawa_stiffness": var(("phase",), ishikawa.mesh_stiffness(pair, phase), "N m-1",
                                      "mesh stiffness by the Ishikawa method"),
            "iso_c_prime_th": var((), iso.c_prime_th, "N mm-1 um-1",
                                  "ISO 6336-1 theoretical single stiffness c'_th"),
            "iso_c_prime": var((), iso.c_prime, "N mm-1 um-1", "ISO 6336-1 single stiffness c'"),
            "iso_c_gamma_alpha": var((), iso.c_gamma_alpha, "N mm-1 um-1",
                                     "ISO 6336-1 mesh stiffness c_gamma_alpha"),
            "iso_k_mesh": var((), iso.k_mesh, "N m-1", "ISO 6336-1 mesh stiffness c_gamma_alpha B"),
            "fit_tangent_deviation": var(
                fm, np.abs(np.asarray(out["k_tan"]) / np.asarray(out["k_exact"]) - 1.0).max(axis=1),
                one, "max over the phases of |K_fit_tangent / K_exact_tangent - 1|"),
            "stiffness_mean_to_iso": var(fm, np.asarray(out["mean"]) / iso.k_mesh, one,
                                         "K_m / (c_gamma_alpha B)"),
            "operating_load": var((), load, "N", "normal load F = T_s / r_bs"),
            "operating_torque": var((), torque, "N m", "pinion torque T_s"),
            "contact_ratio": var((), pair.contact_ratio, one, "transverse contact ratio"),
            "base_pitch": var((), pair.base_pitch, "m", "base pitch p_b"),
        },
        coords={
            "phase": ("phase", phase, {"units": one, "long_name": "mesh phase phi (mesh periods)"}),
            "pair": ("pair", np.arange(pair.max_pairs),
                     {"units": one, "long_name": "tooth pair index (0 = newest)"}),
            "friction_coefficient": ("friction_coefficient", np.asarray(mus),
                                     {"units": one, "long_name": "Coulomb friction coefficient mu"}),
            "harmonic": ("harmonic", np.arange(1, int(st["harmonics"]) + 1),
                         {"units": one, "long_name": "harmonic order a"}),
            "load_fraction": ("load_fraction", fractions,
                              {"units": one, "long_name": "fit load / operating load"}),
        },
        attrs={"contact_model": st["contact_model"]},
    )
    return ds


def summary(ds: xr.Dataset) -> dict:
    """The CLI numbers (μ = 0): mean, single-contact minimum and double-contact maximum of
    K (N/m), contact ratio, ISO values (N/(mm·µm)) and the ISO mesh stiffness (N/m)."""
    k = ds["mesh_stiffness"].sel(friction_coefficient=0.0).values
    npairs = ds["in_contact"].sum("pair").values
    single = k[npairs == npairs.min()]
    double = k[npairs == npairs.max()]
    km = float(ds["stiffness_mean"].sel(friction_coefficient=0.0))
    out = {
        "k_mean_N_per_m": km,
        "k_single_min_N_per_m": float(single.min()),
        "k_double_max_N_per_m": float(double.max()),
        "contact_ratio": float(ds["contact_ratio"]),
        "iso_c_prime_th": float(ds["iso_c_prime_th"]),
        "iso_c_prime": float(ds["iso_c_prime"]),
        "iso_c_gamma_alpha": float(ds["iso_c_gamma_alpha"]),
        "iso_k_mesh_N_per_m": float(ds["iso_k_mesh"]),
        "k_mean_to_iso": km / float(ds["iso_k_mesh"]),
        "ishikawa_mean_N_per_m": float(ds["ishikawa_stiffness"].mean()),
        "fit_tangent_deviation": float(ds["fit_tangent_deviation"].max()),
    }
    for mu in ds["friction_coefficient"].values:
        out[f"k_mean_mu_{mu:g}_N_per_m"] = float(ds["stiffness_mean"].sel(friction_coefficient=mu))
    return out


def run_mesh_stiffness(config, inputs, outputs, *, log=None, **_):
    """The stage's entry point: compute, write ``outputs['mesh_stiffness']`` if given."""
    ds = compute_mesh_stiffness(config)
    write_output("mesh_stiffness", ds, outputs, config=config)
    if log:
        for key, value in summary(ds).items():
            log.info("%s = %.6g", key, value)
    return {"mesh_stiffness": ds}
