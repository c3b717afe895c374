"""Inverse reproduction: the lost parameters calibrated to the paper's reported regime
boundaries (docs/calibration.md).  Modules by concept: :mod:`.space` (the declared
parameter space), :mod:`.design` (the seeded space-filling design), :mod:`.evaluate`
(coarse sweeps of a modified config, integrated and labelled), :mod:`.score` (signed,
normalised errors against :mod:`geardyn.analysis.paper_regimes`), :mod:`.refine`
(local refinement with an on-disk evaluation cache), :mod:`.sensitivity`."""
