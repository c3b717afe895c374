"""Attractor labels of initial conditions from their Poincaré sequences, basin fractions
and basin entropies (docs/basins.md).  Generic: nothing here knows the gear model, so the
same functions label a forced Duffing oscillator (tests/basins/test_duffing.py).

Per initial condition, :func:`classify_sequences` gives the regime of the recorded
Poincaré points (:func:`geardyn.analysis.indicators.analyse_poincare`: period n ≤ 32,
quasi-periodic, chaotic, undetermined, diverged); :func:`match_attractors` then gives one
attractor id per distinct attractor:

* a period-n orbit is represented by its last n Poincaré points; two orbits of the same
  period are the same attractor when every point of each lies within
  ``tol = match_tolerance × max(size_a, size_b)`` (max-norm over the states) of a point
  of the other, ``size`` being :func:`geardyn.analysis.periodicity.attractor_size` of the
  orbit's recorded points (its range, floored by 1 % of its magnitude for a fixed point);
* non-periodic attractors are told apart by their indicators only: one attractor per kind
  (quasi-periodic, chaotic, undetermined), the representative point that of the first
  initial condition of the kind;
* divergence is its own label.

Ids are assigned in order of first appearance over the initial conditions as given (grid
row-major first, then the samples), so the labels are deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..analysis.indicators import AnalysisSettings, analyse_poincare
from ..analysis.periodicity import attractor_size
from ..analysis.regimes import CHAOTIC, DIVERGED, QUASI_PERIODIC, UNDETERMINED

KINDS = ("periodic", "quasi_periodic", "chaotic", "undetermined", "diverged")
"""Attractor kinds (the ``kind`` flag of the attractor table, in this order)."""
_KIND_OF_REGIME = {QUASI_PERIODIC: "quasi_periodic", CHAOTIC: "chaotic",
                   UNDETERMINED: "undetermined", DIVERGED: "diverged"}


@dataclass(frozen=True)
class Attractor:
    """One attractor of a basin picture.

    kind : one of :data:`KINDS`.
    period : n (mesh or forcing periods) of a periodic orbit, 0 otherwise.
    points : (period, n_states) Poincaré points of a periodic orbit (units of the
        sequences); (1, n_states) representative point otherwise (NaN when diverged).
    size : attractor size of the first sequence that founded it (units of the points).
    """

    kind: str
    period: int
    points: np.ndarray
    size: float

    @property
    def name(self) -> str:
        """Label word: ``period_<n>``, ``quasi_periodic``, ``chaotic``, ... (CF flag)."""
        return f"period_{self.period}" if self.kind == "periodic" else self.kind


def classify_sequences(sequences, *, lle=None, diverged=None,
                       settings: AnalysisSettings = AnalysisSettings()) -> np.ndarray:
    """Regime code per initial condition (:mod:`geardyn.analysis.regimes` codes).

    sequences : (M, N, d) Poincaré points of M initial conditions, N periods, d states.
    lle : (M,) largest Lyapunov exponent per period of the Poincaré map (NaN: not known,
        the 0–1 test decides chaos against quasi-periodicity).
    diverged : (M,) bool, the integration diverged (non-finite points count too).
    """
    x = np.asarray(sequences, dtype=float)
    m = x.shape[0]
    lle = np.full(m, np.nan) if lle is None else np.asarray(lle, dtype=float)
    diverged = np.zeros(m, bool) if diverged is None else np.asarray(diverged, bool)
    return np.array([analyse_poincare(x[i], lle=float(lle[i]), diverged=bool(diverged[i]),
                                      settings=settings).regime for i in range(m)],
                    dtype=np.int16)


def _same_orbit(a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    """Every point of ``a`` within ``tol`` (max-norm) of a point of ``b`` and vice versa."""
    d = np.max(np.abs(a[:, None, :] - b[None, :, :]), axis=2)
    return bool(np.all(d.min(axis=1) <= tol) and np.all(d.min(axis=0) <= tol))


def match_attractors(sequences, regimes, *, match_tolerance: float = 0.02
                     ) -> tuple[np.ndarray, list[Attractor]]:
    """Attractor id per initial condition and the attractor table (module docstring).

    sequences : (M, N, d) Poincaré points; regimes : (M,) codes of
    :func:`classify_sequences`; match_tolerance : relative tolerance (1).
    Returns ``labels`` (M,) int16 ids into the returned list of :class:`Attractor`.
    """
    x = np.asarray(sequences, dtype=float)
    regimes = np.asarray(regimes)
    labels = np.empty(len(regimes), dtype=np.int16)
    table: list[Attractor] = []
    for i, code in enumerate(regimes):
        code = int(code)
        if 1 <= code < QUASI_PERIODIC:
            orbit = x[i, -code:]
            size = attractor_size(x[i])
            for j, att in enumerate(table):
                if att.kind == "periodic" and att.period == code and _same_orbit(
                        orbit, att.points, match_tolerance * max(size, att.size)):
                    labels[i] = j
                    break
            else:
                labels[i] = len(table)
                table.append(Attractor("periodic", code, orbit.copy(), size))
            continue
        kind = _KIND_OF_REGIME[code]
        j = next((j for j, att in enumerate(table) if att.kind == kind), None)
        if j is None:
            j = len(table)
            point = x[i, -1:].copy() if kind != "diverged" else np.full((1, x.shape[2]), np.nan)
            size = attractor_size(x[i]) if kind != "diverged" else float("nan")
            table.append(Attractor(kind, 0, point, size))
        labels[i] = j
    return labels, table


def basin_fractions(labels, n_attractors: int) -> tuple[np.ndarray, np.ndarray]:
    """Fraction of the initial conditions in each basin and its binomial standard error
    ``sqrt(f (1 − f) / M)`` (M initial conditions; exact for independent uniform samples,
    an indication only for a grid or a Sobol sequence, whose errors are smaller)."""
    lab = np.asarray(labels).ravel()
    m = lab.size
    f = np.bincount(lab, minlength=n_attractors)[:n_attractors] / m
    return f, np.sqrt(f * (1.0 - f) / m)


def basin_entropy(image, box: int = 5) -> tuple[float, float, int, int]:
    """Basin entropy S_b and boundary basin entropy S_bb of a label image (Daza, Wagemakers,
    Georgeot, Guéry-Odelin, Sanjuán, Sci. Rep. 6 (2016) 31416, eqs. (3)–(5)).

    The image (n_y, n_x) is cut into boxes of ``box`` × ``box`` pixels (a remainder at the
    high ends is left out); in box i with attractor fractions p_ij,
    S_i = −Σ_j p_ij ln p_ij; S_b = (1/N) Σ_i S_i over all N boxes and
    S_bb = (1/N_b) Σ_i S_i over the N_b boxes holding more than one label (0 when none).
    Natural logarithms (units: nat); S_bb > ln 2 is Daza et al.'s sufficient condition
    for a fractal boundary.  Returns (S_b, S_bb, N, N_b).
    """
    img = np.asarray(image)
    ny, nx = img.shape[0] // box, img.shape[1] // box
    if ny < 1 or nx < 1:
        raise ValueError(f"a {img.shape} image holds no box of {box} x {box} pixels")
    blocks = img[:ny * box, :nx * box].reshape(ny, box, nx, box).swapaxes(1, 2)
    blocks = blocks.reshape(ny * nx, box * box)
    s = np.zeros(len(blocks))
    mixed = np.zeros(len(blocks), bool)
    for i, b in enumerate(blocks):
        _, counts = np.unique(b, return_counts=True)
        p = counts / counts.sum()
        s[i] = float(-(p * np.log(p)).sum())
        mixed[i] = counts.size > 1
    n_b = int(mixed.sum())
    return float(s.mean()), float(s[mixed].mean()) if n_b else 0.0, len(blocks), n_b
