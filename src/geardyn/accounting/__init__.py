"""Every number of the paper accounted for: the friction-gain measurement and the table of
the paper's numbers against the default model, the fits and the calibration's reach
(docs/accounting.md)."""
