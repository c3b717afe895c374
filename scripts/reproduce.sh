#!/usr/bin/env bash
# Reproduce the whole study into results/paper/: every dataset, table and figure, the
# archive (results/paper/archive/, with SHA256SUMS) and the HTML report.
# Usage: reproduce.sh [SNAKEMAKE_OPTION ...] [-- TARGET ...]
# Options go to snakemake (e.g. --cores 8, --profile workflow/profiles/slurm); targets
# (default: all archive) follow a `--`, because an option such as --configfile takes
# every word after it as a value and would swallow a target.
set -euo pipefail
options=()
targets=()
while (($#)); do
  if [[ $1 == -- ]]; then shift; targets=("$@"); break; fi
  options+=("$1"); shift
done
((${#targets[@]})) || targets=(all archive)
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/bootstrap.sh
export PATH="$root/.venv/bin:$PATH"
# targets first: --configfile takes several values
snakemake "${targets[@]}" --cores "${CORES:-all}" --configfile config/config.yaml ${options[@]+"${options[@]}"}
snakemake --report results/paper/report.html --cores 1 --configfile config/config.yaml
echo "done: results/paper/ (report: results/paper/report.html)"
