"""The ``geardyn`` command: run any single stage or case without Snakemake.

Subcommands are contributed by the domain packages: each module listed in
``_COMMAND_MODULES`` has ``register(subparsers)``, which adds its parser(s) and sets
``func(args) -> int`` as the default.  A stage that is not built is not listed.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys

from . import __version__
from .errors import GeardynError

_COMMAND_MODULES = [
    "geardyn.dynamics.cli",
    "geardyn.config_cli",
    "geardyn.friction.cli",
    "geardyn.stiffness.cli",
    "geardyn.backlash_cli",
    "geardyn.archive",
    "geardyn.continuation.cli",
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="geardyn", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"geardyn {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in _COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def add_config_arguments(p: argparse.ArgumentParser) -> None:
    """The ``--config C [--set key=value ...]`` pair every stage command takes."""
    p.add_argument("--config", help="YAML config file (default: schema defaults only)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config key by dotted path, e.g. dynamics.omega=2.0")


def print_json(payload: dict) -> None:
    print(json.dumps(payload, indent=2, sort_keys=True, default=float))


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except GeardynError as exc:
        print(f"geardyn {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
