#!/usr/bin/env bash
# Run the whole test suite: the pinned environment (.venv), the system packages the
# workflow tests need, then pytest (-k, -x and other pytest options pass through) in two
# pytest-xdist workers, one per core of the 2-core machine it is sized for (a later -n
# wins: -n 0 runs serially), each taking whole modules, and tests/workflow/ as one unit
# (tests/conftest.py).
#
# System packages (Debian/Ubuntu, installed with apt-get only when running as root and
# missing):
#   slurm-wlm, munge  the private single-node SLURM cluster of tests/workflow/test_slurm.py
#                     (scripts/install-system-deps.sh)
#   chromium          headless browser that opens the HTML report in
#                     tests/workflow/test_figures_report.py (scripts/install-report-deps.sh)
# GEARDYN_SKIP_SYSTEM_DEPS=1 installs nothing; the tests that need a missing package then
# skip, each saying which package and why.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/bootstrap.sh
if [[ ${GEARDYN_SKIP_SYSTEM_DEPS:-0} == 1 ]]; then
    echo "test.sh: GEARDYN_SKIP_SYSTEM_DEPS=1: installing no system packages; the SLURM" \
         "and report-browser tests skip if theirs are missing" >&2
elif [[ $(id -u) -eq 0 ]]; then
    if ! { command -v slurmctld && command -v munged; } >/dev/null; then
        echo "test.sh: installing slurm-wlm and munge with apt-get (the SLURM test's private" \
             "cluster); set GEARDYN_SKIP_SYSTEM_DEPS=1 to skip that test instead" >&2
        bash scripts/install-system-deps.sh
    fi
    if ! command -v chromium >/dev/null; then
        echo "test.sh: installing chromium with apt-get (the report test's headless browser);" \
             "set GEARDYN_SKIP_SYSTEM_DEPS=1 to skip that test instead" >&2
        bash scripts/install-report-deps.sh
    fi
fi
export PATH="$root/.venv/bin:$PATH"
# one numba cache for every process of the suite, the Snakemake jobs in the tests'
# repository copies included, and for every clone on this machine
source scripts/numba-cache.sh
# ... filled before the tests start, one process per part (on an empty cache ≈ 5 min;
# a warm one loads in seconds): otherwise the two workers and their Snakemake jobs compile
# the same kernels at the same time, each for itself (geardyn/precompile.py)
for part in simd scalar; do
    .venv/bin/geardyn compile --part "$part" >/dev/null & pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
exec .venv/bin/python -m pytest -n 2 --dist loadscope --no-loadscope-reorder "$@"
