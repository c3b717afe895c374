"""Two-parameter regime maps: per outer value, the continuation sweep of the inner
parameter in both directions, labelled by the sweeps' analysis (docs/maps.md)."""
