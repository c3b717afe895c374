"""Check the study config files of a Snakemake command line before Snakemake reads them.

Snakemake loads every ``--configfile`` with its own loader before the Snakefile runs, and
that loader evaluates a YTE template (a file with ``__use_yte__: true``): Python code.
``scripts/snakemake.sh`` (and so ``scripts/reproduce.sh``) first reads each such file
here with geardyn's bounded, data-only reader (:func:`geardyn.schema.read_config_file`),
so a template, an alias bomb, an oversized or over-deep file is refused in one line
before any of it is evaluated.  Usage: ``python -m geardyn.configfiles SNAKEMAKE_ARGS...``
(exit 0: every file is plain data; 2: the first problem, one line).
"""

from __future__ import annotations

import sys
from typing import Sequence

from .errors import ConfigError
from .schema import read_config_file

OPTIONS = ("--configfile", "--configfiles")


def configfiles(argv: Sequence[str]) -> list[str]:
    """The values of ``--configfile``/``--configfiles`` in a Snakemake command line (each
    takes the words up to the next option; ``--configfile=F`` too)."""
    out, taking = [], False
    for word in argv:
        if word.startswith("-"):
            name, eq, value = word.partition("=")
            taking = name in OPTIONS and not eq
            if name in OPTIONS and eq:
                out.append(value)
        elif taking:
            out.append(word)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    for path in configfiles(sys.argv[1:] if argv is None else argv):
        try:
            read_config_file(path)
        except ConfigError as exc:
            print(f"Error: {exc}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
