"""Non-linear analysis of the gear responses (docs/model.md#analysis): period-n detection from
Poincaré points, Lyapunov exponents from tangent vectors, the Gottwald–Melbourne 0–1
test, amplitude spectra, regime labels and intervals, and the paper's reported regimes.
See docs/analysis.md for the methods, thresholds and the decision rule.

The package imports none of its modules, so a stage's code digest holds only the
analysis modules it runs (the digest rule, :mod:`geardyn.stage`)."""
