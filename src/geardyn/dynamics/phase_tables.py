"""The mesh-period step grid and the per-step tables of phase functions.

Everything that depends only on mesh phase φ is tabulated here, once per parameter
value, so the kernel never evaluates geometry, stiffness or friction laws:

* the grid: ``steps_per_period`` RK4 steps per mesh period whose boundaries contain every
  time-scheduled breakpoint (pair entry/exit at φ = 0 and φ = ε − 1, pitch-point
  reversal of each pair, docs/model.md#geometry, #analysis); steps are uniform inside each segment;
* per step, at three nodes (start, midpoint, end; one-sided limits at breakpoints):
  k̄(φ) (eq. (31)), Γ(φ) and S(φ) = Σ c_j μ_j λ_j (friction, eq. (11)–(12), (37)),
  b̄_h(φ) (constant or fractal, eq. (6)) and ē″(τ) (eq. (33)).

Table layout ``tab[step, node, quantity]`` with quantities ``Q_*`` below.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..stiffness.fourier import evaluate as fourier_series
from .parameters import GearModel

Q_STIFFNESS, Q_GAMMA, Q_FRICTION, Q_BACKLASH, Q_ERROR_ACCEL = range(5)
N_QUANTITIES = 5
_EDGE = 1e-12  # one-sided limits at breakpoints, in mesh periods
_SPLINES: dict = {}  # segment splines by content (segment_interp)
_PHASE_MEMO: dict = {}  # phase functions that a sweep's values share, by content (_memo)
_GRIDS: dict = {}  # step grid and node phases by (gear pair, steps) (_node_grid)
_GRID_KEYS: dict = {}  # id -> (array, content key) of the node phases _GRIDS owns


def _key(x) -> tuple:
    """A content key of an array-like (shape and bytes)."""
    hit = _GRID_KEYS.get(id(x))
    if hit is not None and hit[0] is x:  # a memoised node-phase array: its key is known
        return hit[1]
    a = np.asarray(x, float)
    return a.shape, a.tobytes()


def _memo(key: tuple, compute):
    """``compute()`` once per content ``key``: the phase functions that do not depend on
    the swept parameter (geometry, stiffness, load shares) are the same for every value
    of a sweep, and were most of a table build.  The arrays are shared: read-only."""
    out = _PHASE_MEMO.get(key)
    if out is None:
        if len(_PHASE_MEMO) > 256:
            _PHASE_MEMO.clear()
        out = compute()
        for a in (out if isinstance(out, tuple) else (out,)):
            a.setflags(write=False)
        _PHASE_MEMO[key] = out
    return out


def step_grid(breakpoints: np.ndarray, steps_per_period: int) -> np.ndarray:
    """Phase boundaries φ_0 = 0 < φ_1 < ... < φ_N = 1 containing every breakpoint.

    Each segment between breakpoints gets steps in proportion to its length (at least
    one), uniform inside; the total is exactly ``steps_per_period``.
    """
    edges = np.unique(np.concatenate([np.asarray(breakpoints, float), [0.0, 1.0]]))
    lengths = np.diff(edges)
    n = np.maximum(1, np.round(lengths * steps_per_period).astype(int))
    while n.sum() > steps_per_period:
        n[np.argmax(n)] -= 1
    while n.sum() < steps_per_period:
        n[np.argmax(lengths / n)] += 1
    parts = [np.linspace(a, b, k, endpoint=False) for a, b, k in zip(edges[:-1], edges[1:], n)]
    return np.concatenate(parts + [np.array([1.0])])


def node_phases(grid: np.ndarray) -> np.ndarray:
    """(N, 3) phases of the start (+), midpoint and end (−) of every step."""
    a, b = grid[:-1], grid[1:]
    return np.stack([a + _EDGE, 0.5 * (a + b), b - _EDGE], axis=1)


# ---- phase functions ------------------------------------------------------------------
def segment_interp(model: GearModel, phi: np.ndarray, table, cache: dict | None = None,
                   key: str = "") -> np.ndarray:
    """Interpolate a table sampled on the uniform grid j/n of [0, 1) without crossing a
    breakpoint: inside each contact segment a cubic spline through that segment's samples
    only (extrapolated to the segment ends), so the coefficients are smooth (C²) inside
    every kernel step and jumps at pair entry/exit stay sharp.  ``cache`` keeps the
    splines between calls (the reference solver evaluates one phase at a time); without
    it they are kept by content (table and breakpoints), since every value of a sweep
    interpolates the same stiffness and load-share tables (building the splines was ~75 %
    of a table build)."""
    from scipy.interpolate import CubicSpline

    table = np.asarray(table, float)
    breakpoints = np.asarray(model.pair.breakpoint_phases(), float)
    if cache is None:
        cache, key = _SPLINES, (key, table.tobytes(), breakpoints.tobytes())
        if len(cache) > 64:  # a study interpolates a handful of tables
            cache.clear()
    splines = cache.get(key)
    if splines is None:
        n = table.size
        grid = np.arange(n) / n
        edges = np.unique(np.concatenate([breakpoints, [0.0, 1.0]]))
        splines = []
        for a, b in zip(edges[:-1], edges[1:]):
            sel = (grid >= a) & (grid < b)
            xs, ys = grid[sel], table[sel]
            if xs.size >= 4:
                f = CubicSpline(xs, ys)
            elif xs.size >= 2:
                f = (lambda x, xs=xs, ys=ys: np.interp(x, xs, ys))
            elif xs.size == 1:
                f = (lambda x, y=ys[0]: np.full_like(x, y))
            else:
                f = (lambda x, g=grid, t=table: np.interp(x, g, t, period=1.0))
            splines.append((a, b, f))
        cache[key] = splines
    out = np.empty_like(phi)
    for a, b, f in splines:
        inside = (phi >= a) & (phi < b)
        if inside.any():
            out[inside] = f(phi[inside])
    return out


def load_shares(model: GearModel, phi: np.ndarray, cache: dict | None = None) -> np.ndarray:
    """c_j(φ), shape (pairs, ...): the share of the mesh force carried by pair j.

    ``equal``: 1/n for n pairs in contact.  ``linear``: the paper's piecewise-linear
    factor (eq. (18) fallback): in double contact the entering pair's share rises
    linearly from 1/3 to 2/3 and the leaving pair's falls from 2/3 to 1/3; 1 in single
    contact.  ``ltca``: the loaded-contact shares of the stiffness stage.
    """
    if cache is None:
        table = model.load_share_table if model.load_sharing == "ltca" else ()
        return _memo(("shares", model.pair, model.load_sharing, _key(table), _key(phi)),
                     lambda: _load_shares(model, phi, None))
    return _load_shares(model, phi, cache)


def _load_shares(model: GearModel, phi: np.ndarray, cache: dict | None) -> np.ndarray:
    pair = model.pair
    n_pairs = pair.max_pairs
    contact = np.array([pair.in_contact(phi, j) for j in range(n_pairs)], dtype=float)
    if model.load_sharing == "ltca":
        table = np.asarray(model.load_share_table)  # (pairs, n_phase)
        out = np.array([segment_interp(model, phi, table[j], cache, f"share{j}")
                        for j in range(table.shape[0])])
        out = np.clip(out, 0.0, None) * contact[: out.shape[0]]
        return out / np.maximum(out.sum(axis=0), 1e-300)
    if model.load_sharing == "equal" or n_pairs != 2:
        return contact / contact.sum(axis=0)
    eps1 = pair.contact_ratio - 1.0
    rise = 1.0 / 3.0 + (1.0 / 3.0) * np.clip(phi / eps1, 0.0, 1.0)
    double = contact[1] > 0
    c0 = np.where(double, rise, 1.0)
    return np.array([c0, np.where(double, 1.0 - rise, 0.0)])


def _unzip(harmonics) -> tuple[tuple, tuple]:
    """(κ_a), (ψ_a) of (κ_a, ψ_a) pairs."""
    return tuple(h[0] for h in harmonics), tuple(h[1] for h in harmonics)


def stiffness(model: GearModel, phi: np.ndarray, cache: dict | None = None) -> np.ndarray:
    """k̄(φ) = K(φ)/K_m, eq. (31); with the friction-dependent option, the LTCA stiffness
    at μ0 (Fig. 8b), linear in μ between the stage's friction coefficients."""
    if model.friction_dependent_stiffness:
        return _friction_dependent_stiffness(model, phi, cache)
    if cache is None:
        return _memo(("stiffness", model.pair, model.stiffness_source,
                      model.double_to_single_ratio, _key(model.stiffness_harmonics),
                      _key(model.stiffness_table), _key(phi)),
                     lambda: _stiffness(model, phi, None))
    return _stiffness(model, phi, cache)


def _stiffness(model: GearModel, phi: np.ndarray, cache: dict | None) -> np.ndarray:
    if model.stiffness_source == "rectangular":
        eps1 = model.pair.contact_ratio - 1.0
        r = model.double_to_single_ratio
        k_single = 1.0 / (eps1 * r + (1.0 - eps1))
        return np.where(model.pair.in_contact(phi, 1), r * k_single, k_single)
    if model.stiffness_source == "ltca_fourier":
        return fourier_series(1.0, *_unzip(model.stiffness_harmonics), phi)
    return segment_interp(model, phi, model.stiffness_table, cache, "stiffness")


def _friction_dependent_stiffness(model: GearModel, phi: np.ndarray, cache) -> np.ndarray:
    mus = np.array([v[0] for v in model.stiffness_by_friction])
    mu = model.friction_coefficient
    if mu > mus[-1] + 1e-12:
        from ..errors import ConfigError

        raise ConfigError(f"friction coefficient {mu:g} is above the largest of "
                          f"'stiffness.friction_coefficients' ({mus[-1]:g}) needed by "
                          "'dynamics.mesh_stiffness.friction_dependent'; allowed: add it there")
    i = int(np.clip(np.searchsorted(mus, mu, side="right") - 1, 0, len(mus) - 1))
    j = min(i + 1, len(mus) - 1)
    w = 0.0 if j == i else (mu - mus[i]) / (mus[j] - mus[i])

    def variant(k):
        m, scale, harmonics, table = model.stiffness_by_friction[k]
        if model.stiffness_source == "ltca_fourier":
            return fourier_series(scale, *_unzip(harmonics), phi)
        return segment_interp(model, phi, table, cache, f"stiffness_mu{m:g}")

    lo = variant(i)
    return lo if w == 0.0 else (1.0 - w) * lo + w * variant(j)


def pair_friction(model: GearModel, phi: np.ndarray, cache: dict | None = None):
    """Per tooth pair j: c_j μ_j (load share × friction magnitude), the rigid direction
    λ_j (10) and the arm weight L_s,j r_bs/I_s + L_p,j r_bp/I_p (1/kg) of Γ."""
    pair = model.pair
    shares = load_shares(model, phi, cache)
    cmu = shares * friction_magnitudes(model, phi, shares)

    def arms():
        lam = np.array([pair.direction(phi, j) for j in range(shares.shape[0])])
        weight = []
        for j in range(shares.shape[0]):
            ls, lp = pair.friction_arms(phi, j)
            weight.append(ls * model.base_radius_pinion / model.inertia_pinion
                          + lp * model.base_radius_gear / model.inertia_gear)
        return lam, np.array(weight)

    if cache is not None:
        return (cmu, *arms())
    lam, weight = _memo(("arms", pair, shares.shape[0], model.base_radius_pinion,
                         model.inertia_pinion, model.base_radius_gear, model.inertia_gear,
                         _key(phi)), arms)
    return cmu, lam, weight


def friction_terms(model: GearModel, phi: np.ndarray,
                   cache: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(Γ(φ), S(φ)) of eq. (37): μ_j λ_j with reversal λ_j (10) and magnitude μ_j = μ0
    (Coulomb, eq. (11)-(12)) or, with ``friction.model: ehl``, the EHL table at each
    pair's local slide-to-roll ratio, entrainment speed and nominal load (docs/model.md#friction) for the
    pinion speed of this Ω (ω_s = Ω ω_n / Z_s)."""
    cmu, lam, weight = pair_friction(model, phi, cache)
    gamma = np.zeros_like(phi)
    s = np.zeros_like(phi)
    for j in range(cmu.shape[0]):
        cml = cmu[j] * lam[j]
        s += cml
        gamma += cml * weight[j]
    return model.equivalent_mass * gamma, s


def friction_magnitudes(model: GearModel, phi: np.ndarray, shares: np.ndarray) -> np.ndarray:
    """g μ_j(φ) ≥ 0 per pair (1): μ0 (Coulomb) or the EHL table (docs/model.md#friction),
    times the diagnostic gain g (``friction.gain``, default 1: 1.0 × μ is μ to the bit).
    Every friction force and moment of every kernel (Γ, S of eq. (37) and the friction
    models' c_j μ_j) is built from these, and μ0 enters nowhere else but the
    friction-dependent stiffness, so with Coulomb friction g at μ0 is the model at
    μ0' = g μ0 exactly (docs/model.md#friction-gain)."""
    if model.friction_model != "ehl":
        return np.full_like(shares, model.friction_gain * model.friction_coefficient)
    from ..friction.table import mu_along_path

    nominal = model.input_torque / model.base_radius_pinion / model.pair.face_width
    return model.friction_gain * mu_along_path(model.friction_table, model.pair,
                                               pinion_speed(model), phi, shares * nominal)


def backlash(model: GearModel, phi: np.ndarray) -> np.ndarray:
    """b̄_h(φ): constant, or the fractal W–M series of the backlash stage (eq. (6))."""
    if model.backlash_model == "constant":
        return np.full_like(phi, model.half_backlash)
    from .. import backlash as wm  # the backlash stage's W-M series

    return wm.fractal_backlash(phi, model.backlash_settings) / model.displacement_scale


def error_acceleration(model: GearModel, phi: np.ndarray) -> np.ndarray:
    """ē″(τ) of ē(τ) = Σ_b ē_b cos(b Ω τ + φ_b) (eq. (33)), with Ω τ = 2π φ."""
    out = np.zeros_like(phi)
    for b, (amp, ph) in enumerate(zip(model.ste_amplitudes, model.ste_phases), start=1):
        out -= amp * (b * model.omega) ** 2 * np.cos(2.0 * math.pi * b * phi + ph)
    return out


def _flat(phi) -> np.ndarray:
    """Phases ``phi`` as a flat array in [0, 1); a memoised node-phase array as it is."""
    hit = _GRID_KEYS.get(id(phi))
    if hit is not None and hit[0] is phi:
        return phi
    return np.asarray(phi, float).ravel() % 1.0


def phase_quantities(model: GearModel, phi: np.ndarray, cache: dict | None = None) -> np.ndarray:
    """All tabulated quantities at phases ``phi`` (any shape) → shape phi.shape + (Q,)."""
    flat = _flat(phi)
    q = np.empty((flat.size, N_QUANTITIES))
    _fill_columns(model, flat, range(N_QUANTITIES), q, cache)
    return q.reshape(np.shape(phi) + (N_QUANTITIES,))


def _fill_columns(model: GearModel, flat: np.ndarray, columns, out: np.ndarray,
                  cache: dict | None = None) -> None:
    """The quantities ``columns`` (Q_* indices) at the flat phases ``flat`` into the rows of
    ``out`` (flat.size, Q): the one map from a table column to its function."""
    if Q_GAMMA in columns or Q_FRICTION in columns:   # Γ and S come from one evaluation
        out[:, Q_GAMMA], out[:, Q_FRICTION] = friction_terms(model, flat, cache)
    if Q_STIFFNESS in columns:
        out[:, Q_STIFFNESS] = stiffness(model, flat, cache)
    if Q_BACKLASH in columns:
        out[:, Q_BACKLASH] = backlash(model, flat)
    if Q_ERROR_ACCEL in columns:
        out[:, Q_ERROR_ACCEL] = error_acceleration(model, flat)


# ---- friction models (docs/model.md "Friction models"; kernel: .friction_models) -------------
Q_ERROR_RATE = N_QUANTITIES          # ē′(τ)
Q_PAIR = N_QUANTITIES + 1            # first column of pair 0; per pair the 4 below
PAIR_LOAD_FRICTION, PAIR_ARM, PAIR_SLIDING, PAIR_DIRECTION = range(4)
VARIANT_PAIRS = 2
N_VARIANT_QUANTITIES = Q_PAIR + 4 * VARIANT_PAIRS


def pinion_speed(model: GearModel) -> float:
    """Nominal pinion speed ω_s = Ω ω_n / Z_s (rad/s) of the model's Ω."""
    return model.omega * model.natural_frequency / model.pair.teeth_pinion


def error_rate(model: GearModel, phi: np.ndarray) -> np.ndarray:
    """ē′(τ) of eq. (33), the transmission-error part of the gears' relative velocity."""
    out = np.zeros_like(phi)
    for b, (amp, ph) in enumerate(zip(model.ste_amplitudes, model.ste_phases), start=1):
        out -= amp * b * model.omega * np.sin(2.0 * math.pi * b * phi + ph)
    return out


def variant_quantities(model: GearModel, phi: np.ndarray, cache: dict | None = None) -> np.ndarray:
    """The tabulated quantities of the friction-model kernel at phases ``phi`` (1-D):
    those of :func:`phase_quantities`, then ē′ and per pair j: c_j μ_j, the dimensionless
    arm g_j = m_e (L_s,j r_bs/I_s + L_p,j r_bp/I_p) (Γ = Σ c_j μ_j λ_j g_j), the rigid
    sliding velocity v̄⁰_j = (ω_s L_s,j − ω_p L_p,j)/(b_c ω_n) and λ_j."""
    flat = _flat(phi)
    pair = model.pair
    if pair.max_pairs > VARIANT_PAIRS:
        from ..errors import ConfigError

        raise ConfigError(f"contact ratio {pair.contact_ratio:.3f}: the friction models "
                          f"(friction.sliding, dynamics.support_axis_angle) support at most "
                          f"{VARIANT_PAIRS} pairs in contact; allowed: contact ratio < 2")
    out = np.zeros((flat.size, N_VARIANT_QUANTITIES))
    out[:, :N_QUANTITIES] = phase_quantities(model, flat, cache)
    out[:, Q_ERROR_RATE] = error_rate(model, flat)
    cmu, lam, weight = pair_friction(model, flat, cache)
    v_scale = model.displacement_scale * model.natural_frequency
    for j in range(cmu.shape[0]):
        u_s, u_p = pair.surface_speeds(flat, j, pinion_speed(model))
        c = Q_PAIR + 4 * j
        out[:, c + PAIR_LOAD_FRICTION] = cmu[j]
        out[:, c + PAIR_ARM] = model.equivalent_mass * weight[j]
        out[:, c + PAIR_SLIDING] = (u_s - u_p) / v_scale
        out[:, c + PAIR_DIRECTION] = lam[j]
    return out


def _node_grid(pair, steps_per_period: int):
    """(grid (N+1,), step lengths in mesh periods (N,), node phases (N·3,) in [0, 1)) of
    one gear pair, read-only: computed once, since every value of a study shares them
    (building them was a third of a table build)."""
    key = (pair, steps_per_period)
    out = _GRIDS.get(key)
    if out is None:
        if len(_GRIDS) > 16:
            _GRIDS.clear()
            _GRID_KEYS.clear()
        grid = step_grid(pair.breakpoint_phases(), steps_per_period)
        out = grid, np.diff(grid), node_phases(grid).ravel() % 1.0
        for a in out:
            a.setflags(write=False)
        _GRID_KEYS[id(out[2])] = (out[2], (out[2].shape, out[2].tobytes()))
        _GRIDS[key] = out
    return out


def build_tables(model: GearModel, steps_per_period: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(grid phases (N+1,), step lengths in τ (N,), tables (N, 3, Q)) for one model."""
    grid, dphi, phases = _node_grid(model.pair, steps_per_period)
    if model.uses_variant_kernel:
        tab = variant_quantities(model, phases)
    else:
        tab = phase_quantities(model, phases)
    return grid, _step_lengths(dphi, model), tab.reshape(dphi.shape + (3, tab.shape[-1]))


def _step_lengths(dphi: np.ndarray, model: GearModel) -> np.ndarray:
    period = 2.0 * math.pi / model.omega  # mesh period in τ
    return dphi * period


# The fields the sweepable scalars (geardyn.sweepable) set, with the table columns that
# read them; the other columns of a model that differs from another only in these are the
# other's.  Ω also sets the pinion speed of the EHL friction, μ0 the friction-dependent
# stiffness (both below); the mesh damping is not tabulated.
_SCALAR_COLUMNS = {
    "omega": (Q_ERROR_ACCEL,), "ste_amplitudes": (Q_ERROR_ACCEL,),
    "ste_phases": (Q_ERROR_ACCEL,), "half_backlash": (Q_BACKLASH,),
    "backlash_settings": (Q_BACKLASH,), "friction_coefficient": (Q_GAMMA, Q_FRICTION),
    "mesh_damping_ratio": (), "mesh_damping": (),
}
_MODEL_FIELDS = tuple(f.name for f in dataclasses.fields(GearModel))


def _changed_columns(a: GearModel, b: GearModel) -> set | None:
    """The table columns of ``b`` that may differ from those of ``a``, or None when ``b``
    differs in another field (then it is built in full).  Other fields are compared by
    identity (:meth:`GearModel.with_scalar` keeps their objects), scalars by value."""
    if a.uses_variant_kernel or b.uses_variant_kernel:
        return None
    columns: set = set()
    for name in _MODEL_FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        if x is y:
            continue
        if name not in _SCALAR_COLUMNS:
            if type(x) is type(y) and isinstance(x, (float, int, str)) and x == y:
                continue
            return None
        columns.update(_SCALAR_COLUMNS[name])
        if name == "omega" and b.friction_model == "ehl":
            columns.update((Q_GAMMA, Q_FRICTION))
        if name == "friction_coefficient" and b.friction_dependent_stiffness:
            columns.add(Q_STIFFNESS)
    return columns


def batch_tables(models, steps_per_period: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(grid (N+1,), step lengths (B, N), tables (B, N, 3, Q)) of a batch of models that
    share the gear, as :func:`build_tables` per model.  A model that differs from the
    previous fully built one only in swept scalars (Ω, b_h, μ0, ζ, ē_1) takes its table
    and recomputes the columns that read them, so a sweep builds one table per batch."""
    grid, hs, tabs, ref = None, [], [], None
    for m in models:
        g, dphi, phases = _node_grid(m.pair, steps_per_period)
        if grid is not None and g is not grid and not np.array_equal(g, grid):
            raise ValueError("models of one batch must share the step grid (same gear)")
        grid = g
        columns = None if ref is None else _changed_columns(ref[0], m)
        if columns is None:
            _, h, tab = build_tables(m, steps_per_period)
            ref = m, tab
        else:
            tab = ref[1].copy()
            _fill_columns(m, phases, columns, tab.reshape(-1, N_QUANTITIES))
            h = _step_lengths(dphi, m)
        hs.append(h)
        tabs.append(tab)
    return grid, np.stack(hs), np.stack(tabs)
