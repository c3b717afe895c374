"""Floquet multipliers of a periodic orbit and the test functions of its bifurcations.

The multipliers μ are the eigenvalues of the monodromy matrix M (``scipy.linalg.eigvals``).
Along a branch, each codimension-one bifurcation of a periodic orbit is a sign change of
a real test function of M (Kuznetsov, *Elements of Applied Bifurcation Theory*, 3rd ed.
2004, §10.2):

* fold (cyclic fold, a jump)  μ = +1:         ψ_F  = det(M − I)
* period doubling (flip)      μ = −1:         ψ_PD = det(M + I)
* Neimark–Sacker              μ μ̄ = 1:        ψ_NS = Π_{i<j} (μ_i μ_j − 1)

ψ_NS also vanishes where two real multipliers have μ_i μ_j = 1 (a neutral saddle); a zero
counts as Neimark–Sacker only if the critical pair is complex and on the unit circle.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

FOLD, PERIOD_DOUBLING, NEIMARK_SACKER = "fold", "period_doubling", "neimark_sacker"
KINDS = (FOLD, PERIOD_DOUBLING, NEIMARK_SACKER)


def multipliers(monodromy) -> np.ndarray:
    """Floquet multipliers, sorted by decreasing modulus."""
    mu = scipy.linalg.eigvals(np.asarray(monodromy, dtype=float))
    return mu[np.argsort(-np.abs(mu), kind="stable")]


def bifurcation_functions(monodromy) -> dict[str, float]:
    """ψ_F, ψ_PD, ψ_NS of a monodromy matrix (see the module docstring)."""
    m = np.asarray(monodromy, dtype=float)
    eye = np.eye(m.shape[0])
    mu = scipy.linalg.eigvals(m)
    i, j = np.triu_indices(mu.size, 1)
    return {FOLD: float(np.linalg.det(m - eye)), PERIOD_DOUBLING: float(np.linalg.det(m + eye)),
            NEIMARK_SACKER: float(np.real(np.prod(mu[i] * mu[j] - 1.0)))}


def is_neimark_sacker(monodromy, tol: float = 1e-3) -> bool:
    """Whether a zero of ψ_NS is a true Neimark–Sacker point: a complex pair with |μ| ≈ 1."""
    mu = multipliers(monodromy)
    return bool(np.any((np.abs(mu.imag) > tol) & (np.abs(np.abs(mu) - 1.0) < tol)))


def critical_vector(monodromy, target: float) -> np.ndarray:
    """Unit real eigenvector of M for the multiplier nearest to ``target`` (±1)."""
    mu, vec = scipy.linalg.eig(np.asarray(monodromy, dtype=float))
    k = int(np.argmin(np.abs(mu - target)))
    v = np.real(vec[:, k])
    return v / np.linalg.norm(v)
