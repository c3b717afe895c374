#!/usr/bin/env bash
# Reproduce the whole study into results/paper/: every dataset, table and figure, the
# archive (results/paper/archive/, with SHA256SUMS) and the HTML report.
# Usage: reproduce.sh [SNAKEMAKE_OPTION ...] [-- TARGET ...]
# Options go to snakemake (e.g. --cores 8, --profile workflow/profiles/slurm); targets
# (default: all archive) follow a `--`, because an option such as --configfile takes
# every word after it as a value and would swallow a target.
# --calibrated runs the same study on config/calibrated.yaml (the parameters fitted by
# the calibration, docs/calibration.md) into results/calibrated/.
# After an interruption (kill, power loss, closed terminal) run the same command again: it
# resumes, rerunning only what is missing or incomplete (scripts/snakemake.sh).
set -euo pipefail
options=()
targets=()
config=config/config.yaml
run=paper
while (($#)); do
  if [[ $1 == -- ]]; then shift; targets=("$@"); break; fi
  if [[ $1 == --calibrated ]]; then config=config/calibrated.yaml; run=calibrated; shift; continue; fi
  options+=("$1"); shift
done
((${#targets[@]})) || targets=(all archive)
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/bootstrap.sh
export PATH="$root/.venv/bin:$PATH"
source scripts/numba-cache.sh   # the kernels compiled once per machine, not per clone
# targets first: --configfile takes several values
bash scripts/snakemake.sh "${targets[@]}" --cores "${CORES:-all}" --configfile "$config" ${options[@]+"${options[@]}"}
snakemake --report "results/$run/report.html" --cores 1 --configfile "$config"
echo "done: results/$run/ (report: results/$run/report.html)"
