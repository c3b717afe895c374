"""The 5-DOF dimensionless bending–torsional gear model (docs/model.md#dynamics, eq. (32)–(37)).

Modules:

* :mod:`.parameters` — SI configuration → the dimensionless groups of eq. (37);
* :mod:`.tables` — the mesh-period step grid and the per-step phase tables;
* :mod:`.kernel` — the compiled fixed-step RK4 kernel (batched, crossing location);
* :mod:`.outputs` — the layout of its statistics and status outputs (no numba);
* :mod:`.reference` — an adaptive DOP853 reference with dead-zone events;
* :mod:`.sweep` — sweeps with continuation, chunks, single points and trajectories.
"""

from .parameters import GearModel, STATE_NAMES  # noqa: F401
