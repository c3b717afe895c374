"""The friction table and μ along the path of contact (docs/model.md#kinematics, #friction; paper Fig. 6).

:func:`build_friction_table` solves the EHL problem on a grid of entrainment speeds
u_sp, loads per unit width w and reduced radii R, evaluates the Eyring traction at every
slide-to-roll ratio S_r (the Newtonian Reynolds solution does not depend on S_r), adds
Xu et al. (2007) and Benedict–Kelley on the same grid, the Fig. 6 curves at the paper's
operating point and μ_j(φ) per tooth pair along the path at that operating point.

:func:`mu_along_path` is what the dynamics calls (``friction.model: ehl``): it
interpolates the table at the local |S_r|, u_sp, w and R of each pair for a pinion speed.

Kinematics (docs/model.md#kinematics): u_s = ω_s ρ_s, u_p = ω_p ρ_p, u_sp = (u_s + u_p)/2,
S_r = (u_s − u_p)/u_sp (so |S_r| ≤ 2), R = ρ_s ρ_p/(ρ_s + ρ_p).
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from typing import Mapping

import numpy as np
import xarray as xr
from scipy.interpolate import RegularGridInterpolator

from ..errors import ConfigError
from ..geometry import GearPair, input_torque, pinion_angular_speed
from ..jobs import write_output
from . import hertz
from .ehl import EHLSettings, solve_line_contact
from .empirical import benedict_kelley_friction, xu_friction
from .film_fits import dowson_toyoda_central_film, moes_central_film
from .rheology import Lubricant


# ---- operating point and kinematics ------------------------------------------------
def pinion_speed_rad(config: Mapping) -> float:
    """ω_s (rad/s) from ``operating.pinion_speed`` (r/min)."""
    return pinion_angular_speed(config["operating"]["pinion_speed"])


def nominal_load_per_width(config: Mapping, gear: GearPair) -> float:
    """Total normal load per face width w = T_s/(r_bs B), T_s = P/ω_s (N/m)."""
    torque = input_torque(config["operating"]["power"], config["operating"]["pinion_speed"])
    return torque / gear.base_radius_pinion / gear.face_width


def path_kinematics(gear: GearPair, pinion_speed: float, phase, pair: int):
    """(S_r, u_sp (m/s), R (m)) of pair j at mesh phase φ for ω_s (rad/s), docs/model.md#kinematics."""
    us, up = gear.surface_speeds(phase, pair, pinion_speed)
    usp = 0.5 * (us + up)
    with np.errstate(divide="ignore", invalid="ignore"):
        sr = np.where(usp > 0.0, (us - up) / usp, 0.0)
    return sr, usp, gear.equivalent_radius(phase, pair)


def load_share_piecewise(gear: GearPair, phase, pair: int):
    """Fallback load share c_j(φ) of eq. (18) [R] when LTCA is off (1 ≤ ε < 2).

    Piecewise linear along the path: 1/3 at the start of contact A rising to 2/3 at the
    start of single contact, 1 in single contact, 2/3 at its end falling to 1/3 at D; the
    two pairs in double contact always sum to 1.  Zero outside contact.  For ε ≥ 2 the
    load is shared equally between the pairs in contact.
    """
    s = gear.path_coordinate(phase, pair)
    ad, pb = gear.ad, gear.base_pitch
    inside = (s >= 0.0) & (s < ad)        # half-open: a pair leaving at D hands over
    if gear.contact_ratio >= 2.0:
        n = sum(np.asarray(gear.in_contact(phase, j), dtype=float) for j in range(gear.max_pairs))
        return np.where(inside, 1.0 / np.maximum(n, 1.0), 0.0)
    d = ad - pb                                   # length of each double-contact zone
    if d <= 0.0:
        return np.where(inside, 1.0, 0.0)
    c = np.where(s < d, 1.0 / 3.0 + s / (3.0 * d),
                 np.where(s >= pb, 2.0 / 3.0 - (s - pb) / (3.0 * d), 1.0))
    return np.where(inside, c, 0.0)


def table_radii(gear: GearPair, points: int) -> np.ndarray:
    """R grid: ``points`` values evenly between min and max R on the path (pitch if 1)."""
    if points == 1:
        return np.array([gear.equivalent_radius((gear.xp - gear.xa) / gear.base_pitch, 0)])
    s = np.linspace(0.0, gear.ad, 401)
    r = gear.equivalent_radius(s / gear.base_pitch, 0)
    return np.linspace(r.min(), r.max(), points)


def _check_increasing(name: str, values) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    if v.ndim != 1 or v.size < 2 or np.any(np.diff(v) <= 0.0):
        raise ConfigError(f"key 'friction.table.{name}': value {list(values)!r} is not allowed;"
                          " expected at least 2 strictly increasing values")
    return v


# ---- the EHL grid -----------------------------------------------------------------
def _solve_chain(args):
    """Solve one (w, R) over increasing speeds, each solve starting from the previous."""
    w, r, speeds, lub, e_red, settings, slide_roll = args
    out, prev = [], None
    for u in speeds:
        sol = solve_line_contact(w, r, u, lub, e_red, settings, initial=prev)
        out.append((sol.friction_coefficient(slide_roll), sol.h_central, sol.h_min,
                    sol.p_max, sol.iterations))
        prev = sol
    return out


def _init_worker():
    try:  # one BLAS thread per worker process
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:  # pragma: no cover
        pass


def _map(func, jobs, workers: int):
    if workers <= 1 or len(jobs) < 2:
        return [func(j) for j in jobs]
    with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker) as pool:
        return list(pool.map(func, jobs))


def ehl_grid(slide_roll, speeds, loads, radii, lub: Lubricant, e_red: float,
             settings: EHLSettings, workers: int = 1) -> dict[str, np.ndarray]:
    """μ_EHL(S_r, u, w, R) and the film results h_c, h_min, p_max, iterations (u, w, R)."""
    sr = np.asarray(slide_roll, dtype=float)
    jobs = [(float(w), float(r), [float(u) for u in speeds], lub, e_red, settings, sr)
            for w in loads for r in radii]
    chains = _map(_solve_chain, jobs, workers)           # [(w, r)][u]
    out = [chains[iw * len(radii) + ir][iu] for iu in range(len(speeds))
           for iw in range(len(loads)) for ir in range(len(radii))]
    shape = (len(speeds), len(loads), len(radii))
    mu = np.stack([o[0] for o in out]).reshape(*shape, sr.size)
    return {"mu": np.moveaxis(mu, -1, 0),
            "h_central": np.array([o[1] for o in out]).reshape(shape),
            "h_min": np.array([o[2] for o in out]).reshape(shape),
            "p_max": np.array([o[3] for o in out]).reshape(shape),
            "iterations": np.array([o[4] for o in out], dtype=np.int32).reshape(shape)}


def build_friction_table(config: Mapping, workers: int | None = None) -> xr.Dataset:
    """The friction-stage dataset (see the module docstring) from a validated config."""
    fr, emp = config["friction"], config["friction"]["empirical"]
    tab = fr["table"]
    gear = GearPair.from_config(config)
    lub = Lubricant.from_config(config)
    settings = EHLSettings.from_config(config)
    e_red = hertz.reduced_modulus(gear.youngs_modulus, gear.poisson_ratio)
    workers = int(workers or tab["workers"])
    sr = _check_increasing("slide_roll", tab["slide_roll"])
    speeds = _check_increasing("entrainment_speed", tab["entrainment_speed"])
    loads = _check_increasing("load_per_width", tab["load_per_width"])
    radii = table_radii(gear, tab["radius_points"])

    grid = ehl_grid(sr, speeds, loads, radii, lub, e_red, settings, workers)
    S, U, W, R = np.meshgrid(sr, speeds, loads, radii, indexing="ij")
    ph = np.sqrt(W * e_red / (2.0 * math.pi * R))
    mu_xu = xu_friction(S, ph, U, lub.viscosity, R, emp["roughness_rms"])
    mu_bk = benedict_kelley_friction(W, S * U, 2.0 * U, lub.viscosity, emp["roughness_factor"])
    fits = {name: np.array([[[fn(w, r, u, lub.viscosity, lub.pressure_viscosity_coefficient,
                                  e_red) for r in radii] for w in loads] for u in speeds])
            for name, fn in (("moes", moes_central_film), ("dt", dowson_toyoda_central_film))}

    dims4 = ("slide_roll", "entrainment_speed", "load_per_width", "radius")
    dims3 = dims4[1:]
    ds = xr.Dataset(coords={
        "slide_roll": ("slide_roll", sr, {"units": "1", "long_name": "slide-to-roll ratio |S_r| = |u_s - u_p|/u_sp"}),
        "entrainment_speed": ("entrainment_speed", speeds, {"units": "m s-1", "long_name": "entrainment speed u_sp = (u_s + u_p)/2"}),
        "load_per_width": ("load_per_width", loads, {"units": "N m-1", "long_name": "normal load per unit face width w"}),
        "radius": ("radius", radii, {"units": "m", "long_name": "reduced radius of curvature R"}),
    })
    ds["mu_ehl"] = (dims4, grid["mu"], {"units": "1", "long_name": "EHL friction coefficient (Newtonian Reynolds, Ree-Eyring traction)"})
    ds["mu_xu"] = (dims4, mu_xu, {"units": "1", "long_name": "Xu et al. (2007) friction coefficient, eq. (22)-(23)"})
    ds["mu_benedict_kelley"] = (dims4, mu_bk, {"units": "1", "long_name": "Benedict-Kelley friction coefficient, eq. (13)"})
    ds["hertz_pressure"] = (dims3, ph[0], {"units": "Pa", "long_name": "Hertz maximum pressure p_h"})
    ds["h_central"] = (dims3, grid["h_central"], {"units": "m", "long_name": "EHL central film thickness"})
    ds["h_min"] = (dims3, grid["h_min"], {"units": "m", "long_name": "EHL minimum film thickness"})
    ds["p_max"] = (dims3, grid["p_max"], {"units": "Pa", "long_name": "EHL maximum pressure"})
    ds["newton_iterations"] = (dims3, grid["iterations"], {"units": "1", "long_name": "Newton iterations of the EHL solve"})
    ds["moes_h_central"] = (dims3, fits["moes"], {"units": "m", "long_name": "Moes/Venner central film thickness fit"})
    ds["dowson_toyoda_h_central"] = (dims3, fits["dt"], {"units": "m", "long_name": "Dowson-Toyoda central film thickness fit"})

    ds = ds.merge(_fig06_curves(config, gear, lub, e_red, settings))
    ds = ds.merge(_path_curves(config, gear, lub, ds))
    ds.attrs["slide_roll_convention"] = "S_r = (u_s - u_p)/u_sp, u_sp = (u_s + u_p)/2 (docs/model.md#kinematics)"
    return ds


# ---- Fig. 6 curves ------------------------------------------------------------------
def _fig06_curves(config, gear, lub, e_red, settings) -> xr.Dataset:
    f6, emp = config["friction"]["fig06"], config["friction"]["empirical"]
    w = nominal_load_per_width(config, gear)
    r = float(gear.equivalent_radius((gear.xp - gear.xa) / gear.base_pitch, 0))
    ph = hertz.max_pressure(w, r, e_red)
    sr = np.linspace(0.0, f6["slide_roll_max"], f6["slide_roll_points"])
    speeds = np.asarray(f6["entrainment_speeds"], dtype=float)
    ehl = np.stack([c[0] for c in _solve_chain((w, r, speeds, lub, e_red, settings, sr))])
    xu = np.stack([xu_friction(sr, ph, u, lub.viscosity, r, emp["roughness_rms"]) for u in speeds])
    bk = np.stack([benedict_kelley_friction(w, sr * u, 2.0 * u, lub.viscosity,
                                            emp["roughness_factor"]) for u in speeds])
    d = ("fig06_speed", "fig06_slide_roll")
    ds = xr.Dataset(coords={
        "fig06_speed": ("fig06_speed", speeds, {"units": "m s-1", "long_name": "entrainment speed u_sp of the Fig. 6 curves"}),
        "fig06_slide_roll": ("fig06_slide_roll", sr, {"units": "1", "long_name": "slide-to-roll ratio S_r of the Fig. 6 curves"}),
        "coulomb_coefficient": ("coulomb_coefficient", np.asarray(f6["coulomb_coefficients"], dtype=float), {"units": "1", "long_name": "Coulomb friction coefficient mu_0"}),
    })
    ds["fig06_mu_ehl"] = (d, ehl, {"units": "1", "long_name": "EHL friction coefficient at the Fig. 6 operating point"})
    ds["fig06_mu_xu"] = (d, xu, {"units": "1", "long_name": "Xu et al. (2007) friction coefficient at the Fig. 6 operating point"})
    ds["fig06_mu_benedict_kelley"] = (d, bk, {"units": "1", "long_name": "Benedict-Kelley friction coefficient at the Fig. 6 operating point"})
    ds["fig06_load_per_width"] = ((), w, {"units": "N m-1", "long_name": "load per width of the Fig. 6 operating point (one pair, full load)"})
    ds["fig06_radius"] = ((), r, {"units": "m", "long_name": "reduced radius at the pitch point"})
    ds["fig06_hertz_pressure"] = ((), ph, {"units": "Pa", "long_name": "Hertz pressure of the Fig. 6 operating point"})
    return ds


# ---- along the path -------------------------------------------------------------------
def _path_curves(config, gear: GearPair, lub: Lubricant, table: xr.Dataset) -> xr.Dataset:
    emp = config["friction"]["empirical"]
    n = config["friction"]["table"]["path_points"]
    phase = np.linspace(0.0, 1.0, n, endpoint=False)
    omega = pinion_speed_rad(config)
    w_tot = nominal_load_per_width(config, gear)
    pairs = np.arange(gear.max_pairs)
    load = np.stack([w_tot * load_share_piecewise(gear, phase, j) for j in pairs])
    mu_ehl = mu_along_path(table, gear, omega, phase, load)
    kin = [path_kinematics(gear, omega, phase, j) for j in pairs]
    sr = np.stack([k[0] for k in kin])
    u = np.stack([k[1] for k in kin])
    r = np.stack([k[2] for k in kin])
    on = load > 0.0
    e_red = hertz.reduced_modulus(gear.youngs_modulus, gear.poisson_ratio)
    ph = np.sqrt(np.maximum(load, 0.0) * e_red / (2.0 * math.pi * r))
    mu_xu = np.where(on, xu_friction(sr, ph, u, lub.viscosity, r, emp["roughness_rms"]), 0.0)
    mu_bk = np.where(on, benedict_kelley_friction(load, sr * u, 2.0 * u, lub.viscosity,
                                                  emp["roughness_factor"]), 0.0)
    d = ("pair", "phase")
    ds = xr.Dataset(coords={
        "pair": ("pair", pairs.astype(np.int32), {"units": "1", "long_name": "tooth pair index j (0 = newest)"}),
        "phase": ("phase", phase, {"units": "1", "long_name": "mesh phase phi in mesh periods"}),
    })
    for name, val, unit, long in (
            ("path_mu_ehl", mu_ehl, "1", "EHL friction coefficient magnitude along the path (table interpolation)"),
            ("path_mu_xu", mu_xu, "1", "Xu et al. friction coefficient magnitude along the path (0 at zero sliding and out of contact)"),
            ("path_mu_benedict_kelley", mu_bk, "1", "Benedict-Kelley friction coefficient magnitude along the path (0 at zero sliding and out of contact)"),
            ("path_slide_roll", np.where(on, sr, 0.0), "1", "slide-to-roll ratio S_r of pair j"),
            ("path_entrainment_speed", np.where(on, u, 0.0), "m s-1", "entrainment speed u_sp of pair j"),
            ("path_load_per_width", load, "N m-1", "load per width of pair j (piecewise-linear share, eq. (18) fallback)"),
            ("path_radius", r, "m", "reduced radius of curvature of pair j"),
            ("path_direction", np.stack([gear.direction(phase, j) for j in pairs]), "1", "direction coefficient lambda_j, eq. (10)")):
        ds[name] = (d, np.nan_to_num(val, nan=0.0), {"units": unit, "long_name": long})
    ds["path_pinion_speed"] = ((), omega, {"units": "rad s-1", "long_name": "pinion speed of the path curves"})
    return ds


def table_interpolator(table: xr.Dataset, variable: str = "mu_ehl"):
    """Linear interpolator of ``variable`` over (|S_r|, ln u_sp, ln w[, R]); clamps to the grid."""
    axes = [table["slide_roll"].values, np.log(table["entrainment_speed"].values),
            np.log(table["load_per_width"].values)]
    values = table[variable].transpose("slide_roll", "entrainment_speed", "load_per_width",
                                       "radius").values
    if table.sizes["radius"] > 1:
        axes.append(table["radius"].values)
    else:
        values = values[..., 0]
    interp = RegularGridInterpolator(axes, values, method="linear")
    lo = np.array([a[0] for a in axes])
    hi = np.array([a[-1] for a in axes])

    def evaluate(slide_roll, speed, load, radius):
        pts = [np.abs(slide_roll), np.log(speed), np.log(load)]
        if len(axes) == 4:
            pts.append(radius)
        q = np.stack(np.broadcast_arrays(*pts), axis=-1)
        return interp(np.clip(q, lo, hi))

    return evaluate


def mu_along_path(table: xr.Dataset, gear: GearPair, pinion_speed: float, phase,
                  load_per_width) -> np.ndarray:
    """μ_j(φ) ≥ 0 from the EHL table at each pair's |S_r|, u_sp, w and R (docs/model.md#friction).

    Parameters
    ----------
    table : the friction-table dataset (:func:`build_friction_table`).
    gear : the gear pair (kinematics and radii of curvature).
    pinion_speed : ω_s (rad/s), > 0 (per speed Ω of the dynamics).
    phase : mesh phases φ (1), shape (n,).
    load_per_width : normal load per unit width of each pair (N/m), shape (pairs, n).

    Returns μ of shape (pairs, n): the magnitude (the sign is λ_j, eq. (10)); 0 where a
    pair is out of contact or unloaded.  Queries outside the table grid are clamped to
    its edges (the table should span the speeds and loads of the study).
    """
    if not (pinion_speed > 0.0 and math.isfinite(pinion_speed)):
        raise ConfigError(f"parameter 'pinion_speed': value {pinion_speed!r} is not allowed; "
                          "expected a finite value > 0 rad/s")
    phase = np.asarray(phase, dtype=float)
    load = np.atleast_2d(np.asarray(load_per_width, dtype=float))
    evaluate = table_interpolator(table)
    out = np.zeros_like(load)
    for j in range(load.shape[0]):
        sr, u, r = path_kinematics(gear, pinion_speed, phase, j)
        on = (load[j] > 0.0) & gear.in_contact(phase, j) & (u > 0.0)
        if np.any(on):
            out[j, on] = evaluate(sr[on], u[on], load[j, on], r[on])
    return out


def summary(ds: xr.Dataset) -> dict[str, float]:
    """Headline numbers of a friction table (for the stage log)."""
    f = ds["fig06_mu_ehl"]
    return {"table_points": float(ds["mu_ehl"].size),
            "ehl_solves": float(ds["h_central"].size),
            "max_newton_iterations": float(ds["newton_iterations"].max()),
            "fig06_hertz_pressure_Pa": float(ds["fig06_hertz_pressure"]),
            "fig06_mu_ehl_max": float(f.max()),
            "h_central_over_moes_min": float((ds["h_central"] / ds["moes_h_central"]).min()),
            "h_central_over_moes_max": float((ds["h_central"] / ds["moes_h_central"]).max())}


def run_friction_table(config, inputs, outputs, *, threads=None, log=None, **_):
    """Entry point of the friction stage: build the table, write ``outputs['friction_table']``."""
    ds = build_friction_table(config, workers=threads)
    write_output("friction_table", ds, outputs, config=config, solver=config["friction"]["ehl"])
    if log:
        for key, value in summary(ds).items():
            log.info("%s = %.6g", key, value)
    return {"friction_table": ds}
