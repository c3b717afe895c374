"""Non-linear analysis of the gear responses (docs/model.md#analysis): period-n detection from
Poincaré points, Lyapunov exponents from tangent vectors, the Gottwald–Melbourne 0–1
test, amplitude spectra, regime labels and intervals, and the paper's reported regimes.
See docs/analysis.md for the methods, thresholds and the decision rule."""

from .indicators import (COUPLED_STATES, AnalysisSettings, Indicators, analyse_poincare,
                         indicator_dataset, sweep_indicators)
from .lyapunov import LyapunovResult, exponent_statistics, largest_lyapunov, lyapunov_spectrum
from .paper_regimes import (PAPER_STATEMENTS, coexistence_intervals, comparison_rows,
                            paper_regimes, paper_statements)
from .periodicity import (MAX_PERIOD, attractor_size, band_period, count_distinct,
                          detect_period)
from .regimes import (CHAOTIC, DIVERGED, FLAG_MEANINGS, FLAG_VALUES, QUASI_PERIODIC,
                      UNDETERMINED, Interval, Regime, agreement_fraction, classify,
                      classify_many, intervals_rows, label, regime_intervals)
from .spectrum import amplitude_spectrum, dominant_peaks
from .tables import (DISAGREEMENT_COLUMNS, disagreement_rows, jump_intervals, paper_rows,
                     regimes_rows, write_csv)
from .zero_one import band_residual, band_zero_one_test, zero_one_test

__all__ = [
    "COUPLED_STATES", "AnalysisSettings", "Indicators", "analyse_poincare",
    "indicator_dataset", "sweep_indicators", "jump_intervals", "paper_rows", "regimes_rows",
    "write_csv", "DISAGREEMENT_COLUMNS", "disagreement_rows",
    "LyapunovResult", "exponent_statistics", "largest_lyapunov", "lyapunov_spectrum",
    "PAPER_STATEMENTS", "coexistence_intervals", "comparison_rows", "paper_regimes",
    "paper_statements",
    "MAX_PERIOD", "attractor_size", "band_period", "count_distinct", "detect_period",
    "CHAOTIC", "DIVERGED", "FLAG_MEANINGS", "FLAG_VALUES", "QUASI_PERIODIC", "UNDETERMINED",
    "Interval", "Regime", "agreement_fraction", "classify", "classify_many", "intervals_rows",
    "label", "regime_intervals", "amplitude_spectrum", "dominant_peaks", "zero_one_test",
    "band_residual", "band_zero_one_test",
]
