# Sourced by scripts/test.sh and scripts/reproduce.sh: the numba cache of every geardyn
# process on this machine, every clone's included. Entries are stamped by source content
# (src/geardyn/dynamics/jit.py), so a clone whose kernel sources are unchanged compiles
# nothing, and one whose sources differ compiles its own. NUMBA_CACHE_DIR overrides it.
export NUMBA_CACHE_DIR="${NUMBA_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/geardyn/numba}"
