"""The layout of the kernel's per-trajectory outputs: the statistics columns and the status
codes (the CF ``flag_values`` of the datasets).

Kept apart from the compiled drivers (:mod:`.scalar_driver`, which uses them) so that the
jobs that only read, assemble or plot datasets never load numba (~1 s per process).
"""

# statistics columns
(S_X_MIN, S_X_MAX, S_X_SQ, S_F_MIN, S_F_MAX, S_F_INT, S_T_SEP, S_T_BACK, S_T_TOTAL) = range(9)
N_STATS = 9
# status codes (CF flag_values of the datasets)
STATUS_OK, STATUS_NONFINITE, STATUS_BOUND = 0, 1, 2
STATUS_MEANINGS = "ok diverged_non_finite diverged_bound_exceeded"
