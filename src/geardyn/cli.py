"""The geardyn command: run any single stage or case without Snakemake.

Each stage package has a ``cli.py`` whose ``register(subparsers)`` adds its commands
(built from the stage's declaration in its ``stage.py``); this module mounts them and
adds ``geardyn config``.  Errors are one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import sys

from . import __version__
from .errors import GeardynError
from .commands import add_command, add_config_arguments, cli_config, print_json
from .precompile import PARTS

# The stage packages whose cli.py contributes commands, in the order of the help text.
COMMAND_PACKAGES = ("dynamics", "analysis", "stiffness", "friction", "backlash", "archive",
                    "continuation", "maps", "basins", "calibration", "model_variants",
                    "accounting")


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line (the usage itself is under ``--help``), exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    import importlib

    parser = _Parser(
        prog="geardyn", description="Run any single stage or case of the geardyn study "
        "without Snakemake (geardyn COMMAND --help for each).")
    parser.add_argument("--version", action="version", version=f"geardyn {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    p = add_command(sub, "config", "validate a config and print it with defaults filled")
    add_config_arguments(p)
    p.add_argument("--keys", action="store_true",
                   help="print every config key (type, unit, default, description) as Markdown")
    p.add_argument("--cost", action="store_true",
                   help="print the study's estimated work per part (RK4 steps, largest "
                        "record, the keys that set them) as JSON instead of the config")
    p.set_defaults(func=_run_config)
    p = add_command(sub, "compile", "compile the numba kernels into numba's cache "
                    "(NUMBA_CACHE_DIR), so that no job compiles them")
    p.add_argument("--part", choices=PARTS, action="append",
                   help="only this part (repeatable; default: all); two processes with "
                        "one part each fill an empty cache in ~3/4 of the time of one")
    p.set_defaults(func=_run_compile)
    for name in COMMAND_PACKAGES:
        importlib.import_module(f"geardyn.{name}.cli").register(sub)
    return parser


def _run_config(args) -> int:
    if args.keys:
        from .config import keys_markdown

        print(keys_markdown(), end="")
        return 0
    from .config import cost_estimate

    config = cli_config(args)
    parts = cost_estimate(config)
    if args.cost:
        print_json(parts)
        return 0
    print_json(config)
    total = sum(p["steps"] for p in parts)
    largest = max((p["record_bytes"] for p in parts), default=0)
    print(f"geardyn config: estimate, worst case: {total:.3g} RK4 steps over "
          f"{', '.join(p['part'] for p in parts) or 'no part'}; largest record in one job "
          f"{largest / 2**20:.3g} MiB (geardyn config --cost)", file=sys.stderr)
    return 0


def _run_compile(args) -> int:
    from .precompile import compile_kernels

    for part in args.part or PARTS:
        for name in compile_kernels(part):
            print(f"compiled or loaded: {name}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:   # usage error (status 2, one line) or --help/--version
        return int(exc.code or 0)
    try:
        status = int(args.func(args) or 0)
        sys.stdout.flush()   # a closed pipe surfaces here, not at interpreter exit
        return status
    except GeardynError as exc:
        print(f"geardyn {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:   # e.g. ``geardyn describe-dataset F | head``
        from .commands import stdout_closed_ok

        stdout_closed_ok()
        return 0


def run() -> int:
    """The ``geardyn`` process (console script, ``python -m geardyn.cli``): :func:`main`,
    then the end of the process without shutdown collections (tests call :func:`main`)."""
    from .jobs import skip_exit_collection

    status = main()
    skip_exit_collection()
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(run())
