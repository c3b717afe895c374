"""Dead-zone crossing location and the step split at crossings.

The dead-zone switches are the only state-dependent non-smoothness of eq. (37) (the
force is continuous, its slope jumps).  A step that straddles one is redone in pieces
split at the crossing, located on the cubic Hermite interpolant of the switching function
(end values and slopes from the state and eq. (37)); this restores fourth order
(docs/dynamics.md, "Accuracy").
"""

from __future__ import annotations

import numba as nb

from .rhs import _JIT, P_BPX, P_BPY, P_BSX, P_BSY, _node, _quad, _rk4, _rk4_tangent

_MAX_SPLITS = 6


@nb.njit(**_JIT)
def _hermite_root(g0, g1, d0, d1):
    """Root in (0, 1) of the cubic Hermite p(0)=g0, p(1)=g1, p'(0)=d0, p'(1)=d1 (g0 g1 < 0).

    Newton from the secant guess, safeguarded by bisection of the bracket."""
    lo, hi = 0.0, 1.0
    s = g0 / (g0 - g1)
    tol = 1e-15 * (abs(g0) + abs(g1))
    for _ in range(40):
        s2 = s * s
        s3 = s2 * s
        p = ((2.0 * s3 - 3.0 * s2 + 1.0) * g0 + (s3 - 2.0 * s2 + s) * d0
             + (-2.0 * s3 + 3.0 * s2) * g1 + (s3 - s2) * d1)
        if abs(p) <= tol:
            break
        if (p < 0.0) == (g0 < 0.0):
            lo = s
        else:
            hi = s
        dp = ((6.0 * s2 - 6.0 * s) * g0 + (3.0 * s2 - 4.0 * s + 1.0) * d0
              + (-6.0 * s2 + 6.0 * s) * g1 + (3.0 * s2 - 2.0 * s) * d1)
        sn = s - p / dp if dp != 0.0 else -1.0
        if not (lo < sn < hi):
            sn = 0.5 * (lo + hi)
        if abs(sn - s) < 1e-14:
            s = sn
            break
        s = sn
    return s


@nb.njit(**_JIT)
def _first_crossing(ya, yb, qa, qb, h, p):
    """Fraction θ ∈ (0, 1) of the step [a, b] at which the first dead-zone boundary is
    crossed (−1 if none).  Switching functions: δ ∓ b̄_h and Y_s, Y_p, X_s, X_p ∓ their
    half clearances; derivatives from eq. (37) at both ends (dδ/dτ = X′ + Y_s′ − Y_p′)."""
    theta = 2.0
    bh_a, bh_b = qa[3], qb[3]
    dbh = (bh_b - bh_a)  # per unit fraction of the step
    da = ya[0] + ya[2] - ya[4]
    db = yb[0] + yb[2] - yb[4]
    vda = h * (ya[1] + ya[3] - ya[5])
    vdb = h * (yb[1] + yb[3] - yb[5])
    if bh_a > 0.0 or bh_b > 0.0:
        for sign in (-1.0, 1.0):
            g0 = da + sign * bh_a
            g1 = db + sign * bh_b
            if g0 * g1 < 0.0:
                t = _hermite_root(g0, g1, vda + sign * dbh, vdb + sign * dbh)
                if 1e-12 < t < theta:
                    theta = t
    for (ix, iv, ib) in ((2, 3, P_BSY), (4, 5, P_BPY), (6, 7, P_BSX), (8, 9, P_BPX)):
        clr = p[ib]
        if clr > 0.0:
            for sign in (-1.0, 1.0):
                g0 = ya[ix] + sign * clr
                g1 = yb[ix] + sign * clr
                if g0 * g1 < 0.0:
                    t = _hermite_root(g0, g1, h * ya[iv], h * yb[iv])
                    if 1e-12 < t < theta:
                        theta = t
    return theta if theta <= 1.0 else -1.0


@nb.njit(inline="always", **_JIT)
def _region(x, b):
    """−1, 0, +1: below, inside, above the dead zone [−b, b]."""
    return (x > b) - (x < -b)


@nb.njit(inline="always", **_JIT)
def _regions_changed(ya, yb, bh_a, bh_b, p):
    """Cheap gate: did any of the five dead zones change region over the step?"""
    return ((_region(ya[0] + ya[2] - ya[4], bh_a) != _region(yb[0] + yb[2] - yb[4], bh_b))
            | (_region(ya[2], p[P_BSY]) != _region(yb[2], p[P_BSY]))
            | (_region(ya[4], p[P_BPY]) != _region(yb[4], p[P_BPY]))
            | (_region(ya[6], p[P_BSX]) != _region(yb[6], p[P_BSX]))
            | (_region(ya[8], p[P_BPX]) != _region(yb[8], p[P_BPX])))


@nb.njit(**_JIT)
def _split_step(y, v, tangent, theta, tab, i, h, p, b):
    """Redo step i in pieces: first to the crossing at fraction ``theta`` (found on the
    full step), then on, splitting at each further crossing (at most _MAX_SPLITS).
    The tangent vector ``v`` (if ``tangent``) follows the same pieces, each with the
    dead-zone slopes of its interior (``_rk4_tangent(..., piece=True)``)."""
    s0 = 0.0
    yt, vt = y, v
    for _ in range(_MAX_SPLITS):
        s1 = s0 + theta * (1.0 - s0)
        hq = (s1 - s0) * h
        qa, qm, qb = _quad(tab, i, b, s0), _quad(tab, i, b, 0.5 * (s0 + s1)), _quad(tab, i, b, s1)
        if tangent:
            y, v = _rk4_tangent(y, v, hq, qa, qm, qb, p, True)
        else:
            y = _rk4(y, hq, qa, qm, qb, p)
        s0 = s1
        qa = _quad(tab, i, b, s0)
        qm = _quad(tab, i, b, 0.5 * (s0 + 1.0))
        q1 = _node(tab, i, 2, b)
        rem = (1.0 - s0) * h
        if tangent:
            yt, vt = _rk4_tangent(y, v, rem, qa, qm, q1, p, True)
        else:
            yt, vt = _rk4(y, rem, qa, qm, q1, p), v
        theta = _first_crossing(y, yt, qa, q1, rem, p)
        if theta < 0.0:
            break
    return yt, vt


@nb.njit(inline="always", **_JIT)
def _step(y, v, tangent, locate, tab, i, h, p, b):
    """Grid step i of trajectory b as the time loop takes it: one RK4 step (with the
    tangent vector ``v`` if ``tangent``), redone in pieces if it crosses a dead zone."""
    q0, qm, q1 = _node(tab, i, 0, b), _node(tab, i, 1, b), _node(tab, i, 2, b)
    if tangent:
        yn, vn = _rk4_tangent(y, v, h, q0, qm, q1, p)
    else:
        yn, vn = _rk4(y, h, q0, qm, q1, p), v
    if locate and _regions_changed(y, yn, q0[3], q1[3], p):
        theta = _first_crossing(y, yn, q0, q1, h, p)
        if theta > 0.0:
            yn, vn = _split_step(y, v, tangent, theta, tab, i, h, p, b)
    return yn, vn
