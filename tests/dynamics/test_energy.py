"""Energy balance of eq. (37) over one mesh period (docs/model.md#dynamics).

With constant stiffness the energy
  E = ½X′² + Σ_i ½v_i²/r_i + ½ f(δ, b_h)² + Σ_i (k̄_i/r_i) ½ f(q_i, b_i)²
obeys dE/dτ = P_in − P_damp + P_fric with
  P_in = (F̄_m − ē″) X′,  P_damp = 2ζ δ′² + Σ_i c̄_i v_i²/r_i,
  P_fric = −F̄_N [Γ X′ + S (X_s′ − X_p′)].
We integrate the work terms alongside the state (DOP853, rtol 1e-11) through contact
loss and friction reversals and check the balance closes.  The kernel's own trajectory
must reproduce the energy change too.
"""
from dataclasses import replace

import numpy as np
from scipy.integrate import solve_ivp

from geardyn.dynamics.reference import ReferenceSolver, dead_zone
from geardyn.dynamics.simulate import Integrator


def _energy(y, p, bh):
    rs, rp = p[2], p[3]
    e = 0.5 * y[1] ** 2 + 0.5 * (y[3] ** 2 + y[7] ** 2) / rs + 0.5 * (y[5] ** 2 + y[9] ** 2) / rp
    e += 0.5 * dead_zone(y[0] + y[2] - y[4], bh) ** 2
    e += 0.5 * p[4] / rs * dead_zone(y[2], p[6]) ** 2 + 0.5 * p[7] / rp * dead_zone(y[4], p[9]) ** 2
    e += 0.5 * p[10] / rs * dead_zone(y[6], p[12]) ** 2 + 0.5 * p[13] / rp * dead_zone(y[8], p[15]) ** 2
    return e


def test_energy_balance_closes_over_a_period(model):
    m = replace(model, double_to_single_ratio=1.0).with_scalars(
        {"omega": 2.3, "friction_coefficient": 0.09})
    y0 = Integrator({"steps_per_period": 256, "locate_crossings": True,
                     "divergence_bound": 1e5}).run([m], m.static_equilibrium()[None], 100, 1).state[0]
    ref = ReferenceSolver(m)
    p, bh = ref.p, m.half_backlash
    y = np.concatenate([y0, np.zeros(3)])
    for seg, (a, b, _) in enumerate(ref.fits):
        def f(tau, z, seg=seg):
            k, gam, s, _, edd = ref._q(seg, tau / ref.period)
            dy = ref.rhs(seg, 0.0)(tau, z[:10])
            q = z[:10]
            ddelta = q[1] + q[3] - q[5]
            force = k * dead_zone(q[0] + q[2] - q[4], bh) + p[1] * ddelta
            p_in = (p[0] - edd) * q[1]
            p_d = (p[1] * ddelta ** 2 + (p[5] * q[3] ** 2 + p[11] * q[7] ** 2) / p[2]
                   + (p[8] * q[5] ** 2 + p[14] * q[9] ** 2) / p[3])
            p_f = -force * (gam * q[1] + s * (q[7] - q[9]))
            return np.concatenate([dy, [p_in, p_d, p_f]])
        sol = solve_ivp(f, (a * ref.period, b * ref.period), y, method="DOP853",
                        rtol=1e-11, atol=1e-11)
        y = sol.y[:, -1]
    w_in, w_d, w_f = y[10:]
    de = _energy(y[:10], p, bh) - _energy(y0, p, bh)
    assert abs(de - (w_in - w_d + w_f)) < 1e-7 * max(abs(w_in), abs(w_d))
    assert w_d > 0                       # damping dissipates
    assert abs(w_f) > 0                  # friction does work through Γ and S

    # the fast kernel (256 steps/period) reproduces the same energy change
    res = Integrator({"steps_per_period": 256, "locate_crossings": True,
                      "divergence_bound": 1e5}).run([m], y0[None], 0, 1)
    de_kernel = _energy(res.state[0], p, bh) - _energy(y0, p, bh)
    assert abs(de_kernel - de) < 1e-5 * abs(w_in)
