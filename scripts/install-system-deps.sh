#!/usr/bin/env bash
# System packages the test suite needs beyond the Python environment (run as root, Debian):
#   slurm-wlm, munge: the single-node SLURM cluster of scripts/slurm-cluster.sh, which
#                     tests/workflow/test_slurm.py starts to run the workflow through
#                     `--executor slurm`.
#   openssh-client:   ssh-keygen, which signs and checks archive signatures
#                     (tests/archive/test_archive_checks.py; docs/archive.md).
# The packages' own services are not needed (the test cluster runs private daemons with
# its own key, socket and ports); whether the package scripts start them is left to the
# machine's policy-rc.d.
set -euo pipefail

[[ $(id -u) -eq 0 ]] || { echo "install-system-deps: run as root" >&2; exit 1; }

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends slurm-wlm slurm-client munge openssh-client

# Report what was installed, so CI logs show the versions the test ran against.
slurmctld -V
munged -V
