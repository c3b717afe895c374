"""Periodic orbits by shooting and continuation: Floquet multipliers and bifurcation points.

:mod:`.shooting` Newton shooting on Pⁿ(x, λ) − x, :mod:`.arclength` pseudo-arclength
continuation with bifurcation location and branch switching, :mod:`.floquet` multipliers
and test functions, :mod:`.gear` the gear model's Poincaré map and monodromy matrix.
"""
