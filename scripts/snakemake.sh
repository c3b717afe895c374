#!/usr/bin/env bash
# Run snakemake so that the same command also resumes an interrupted run (as the SLURM
# profile does): --rerun-incomplete reruns the jobs a kill left incomplete, and a stale
# lock (left by a killed snakemake) is removed first.
#
# One run at a time per directory: two runs of the study side by side delete each other's
# outputs (a failed job's outputs are removed by snakemake), so a second run is refused
# with one line while another is in progress, however the directory is spelled (through a
# symlink, a bind mount: the resolved path counts, as /proc/PID/cwd shows it).  A run is in
# progress while
#   * a run of this script holds .snakemake/geardyn-run.lock (flock, held by snakemake
#     itself, which inherits it, until it ends: a killed run releases it at once), or
#   * any snakemake process has this directory as its working directory (one started
#     without this script).
# Snakemake's own locks (.snakemake/locks/) are removed only when neither holds: then they
# are provably stale (snakemake writes no pid in them).
# Commands that only read (-n, --summary, --list..., --dag, --unlock, ...) and --nolock
# run at any time, without the lock.
# Usage: bash scripts/snakemake.sh [targets] [snakemake options], e.g.
#   bash scripts/snakemake.sh fig09 --cores 2 --configfile config/test.yaml
set -euo pipefail
# the resolved path (pwd -P): what /proc/PID/cwd of a snakemake running here says
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
cd "$root"
# A config is data: Snakemake's own loader would evaluate a YTE template (__use_yte__) in a
# --configfile before the Snakefile refuses it, so each is read by geardyn's reader first.
python="$(dirname "$(command -v snakemake)")/python"   # the environment snakemake runs in
[[ -x $python ]] || python=python3
"$python" -m geardyn.configfiles "$@" || exit 2

only_reads() {
    local arg
    for arg in "$@"; do
        case $arg in
            -n | -np | -pn | --dry-run | --dryrun | --summary | -S | --detailed-summary | -D \
            | --list | -l | --list-target-rules | --lt | --list-rules | --lint | --dag \
            | --rulegraph | --filegraph | --unlock | --nolock | --version | -v | --help | -h)
                return 0 ;;
        esac
    done
    return 1
}

snakemake_running_here() {   # prints "pid: command" of one, if any
    local pid
    for pid in $(pgrep -f '(^|/| )snakemake( |$)' || true); do
        if [[ $pid != "$$" && "$(readlink "/proc/$pid/cwd" 2>/dev/null)" == "$root" ]]; then
            echo "$pid: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | cut -c1-120)"
            return 0
        fi
    done
    return 1
}

refuse() {
    echo "snakemake.sh: refused: a run of the workflow is in progress in $root ($1);" \
         "wait for it to end or stop it, then run this again (two runs in one directory" \
         "delete each other's files)" >&2
    exit 1
}

# The greedy scheduler: among ready jobs of equal priority it starts those with the larger
# input first (the most chaotic sweep chunks, whose analyses run longest: the study's
# tail), and it needs no ILP solver process per scheduling round. An option given wins.
if only_reads "$@"; then
    exec snakemake --rerun-incomplete --scheduler greedy "$@"
fi
mkdir -p .snakemake
lock=.snakemake/geardyn-run.lock
if command -v flock >/dev/null; then
    exec 9>>"$lock"
    if ! flock -n 9; then
        refuse "$(head -c 300 "$lock" 2>/dev/null | tr -d '\n' || true)"
    fi
fi
if other="$(snakemake_running_here)"; then
    refuse "snakemake pid $other"
fi
# what a refused run names (the file is never removed: its inode carries the lock)
printf 'pid %s since %s: snakemake %s\n' "$$" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" \
    "$(echo "$*" | cut -c1-160)" >"$lock"
if compgen -G ".snakemake/locks/*" >/dev/null; then
    echo "snakemake.sh: removing the stale lock of an interrupted run" >&2
    snakemake --unlock "$@" >/dev/null
fi
# exec: snakemake keeps fd 9, so the lock is held for exactly as long as it runs
exec snakemake --rerun-incomplete --scheduler greedy "$@"
