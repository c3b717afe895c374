"""Basins of attraction of coexisting attractors (docs/basins.md): :mod:`.labels` the
generic labelling, fractions and entropies, :mod:`.compute` the gear study and its dataset,
:mod:`.stage` the stage declaration, :mod:`.cli` ``geardyn basins``."""
