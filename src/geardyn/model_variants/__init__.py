"""The model-variant study (docs/model.md#friction-models): the paper's friction-sensitive
sweeps integrated for every friction model of ``model_variants.variants`` and put beside
the paper's numbers.  :mod:`.stage` declares its stages, :mod:`.study` integrates one
variant, :mod:`.table` compares them, :mod:`.cli` is ``geardyn model-variant``."""
