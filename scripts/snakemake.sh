#!/usr/bin/env bash
# Run snakemake so that the same command also resumes an interrupted run (as the SLURM
# profile does): --rerun-incomplete reruns the jobs a kill left incomplete, and a stale
# lock (left by a killed snakemake) is removed first, but only when no snakemake is
# running in this directory (a live run's lock is never touched).
# Usage: bash scripts/snakemake.sh [targets] [snakemake options], e.g.
#   bash scripts/snakemake.sh fig09 --cores 2 --configfile config/test.yaml
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# A config is data: Snakemake's own loader would evaluate a YTE template (__use_yte__) in a
# --configfile before the Snakefile refuses it, so each is read by geardyn's reader first.
python="$(dirname "$(command -v snakemake)")/python"   # the environment snakemake runs in
[[ -x $python ]] || python=python3
"$python" -m geardyn.configfiles "$@" || exit 2
snakemake_running_here() {
    local pid
    for pid in $(pgrep -f '(^|/)snakemake( |$)' || true); do
        [[ $pid != "$$" && "$(readlink "/proc/$pid/cwd" 2>/dev/null)" == "$root" ]] && return 0
    done
    return 1
}
# A live run's lock stays: snakemake itself then refuses overlapping outputs.
if compgen -G ".snakemake/locks/*" >/dev/null && ! snakemake_running_here; then
    echo "snakemake.sh: removing the stale lock of an interrupted run" >&2
    snakemake --unlock "$@" >/dev/null
fi
# The greedy scheduler: among ready jobs of equal priority it starts those with the larger
# input first (the most chaotic sweep chunks, whose analyses run longest: the study's
# tail), and it needs no ILP solver process per scheduling round. An option given wins.
exec snakemake --rerun-incomplete --scheduler greedy "$@"
