#!/usr/bin/env bash
# Reproduce the whole study into results/paper/: every dataset, table and figure, the
# archive (results/paper/archive/, with SHA256SUMS) and the HTML report.
# Extra arguments go to snakemake (e.g. --cores 8, --executor slurm --profile ...).
# After an interruption (kill, power loss, closed terminal) run the same command again: it
# resumes, rerunning only what is missing or incomplete (scripts/snakemake.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/bootstrap.sh
export PATH="$root/.venv/bin:$PATH"
# targets first: --configfile takes several values
bash scripts/snakemake.sh all archive --cores "${CORES:-all}" --configfile config/config.yaml "$@"
snakemake --report results/paper/report.html --cores 1 --configfile config/config.yaml
echo "done: results/paper/ (report: results/paper/report.html)"
