"""Mesh stiffness of the spur pair (docs/model.md#mesh-stiffness; paper eq. (27)-(31), Fig. 8).

Modules by concept: :mod:`.potential_energy` (tooth compliance), :mod:`.contact`
(contact approach), :mod:`.ltca` (load sharing, fit (29)-(30)), :mod:`.ishikawa`,
:mod:`.iso6336`, :mod:`.fourier` (series (31)), :mod:`.stage` (the dataset),
:mod:`.cli` (``geardyn stiffness``).
"""

from .fourier import evaluate, harmonics  # noqa: F401
