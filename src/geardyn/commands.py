"""The pieces every stage's ``cli.py`` builds its commands from.

Outside every stage's import closure (the digest rule, :mod:`geardyn.stage`): editing how the command
line parses or prints changes no stage's code digest, so it reruns no job.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Mapping

from .errors import ConfigError
from .jobs import open_input
from .stage import Stage, all_stages


def add_command(sub, name: str, help: str, description: str | None = None):
    """A subcommand whose ``--help`` starts with what it does."""
    return sub.add_parser(name, help=help, description=description or help[0].upper() + help[1:] + ".")


def add_config_arguments(p: argparse.ArgumentParser) -> None:
    """The ``--config C [--set key=value ...]`` pair every stage command takes."""
    p.add_argument("--config", help="YAML config file (default: schema defaults only)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config key by dotted path, e.g. dynamics.omega=2.0")


def cli_config(args) -> dict:
    """The validated config of ``--config``/``--set``; a missing or unreadable file and
    invalid YAML are one-line errors."""
    import yaml

    from .config import load_config

    from .schema import YAMLSyntaxError

    if args.config is not None and not Path(args.config).exists():
        raise ConfigError(f"--config {args.config}: no such file; allowed: a YAML config "
                          "file, e.g. config/test.yaml")
    try:
        return load_config(args.config, args.set)
    except YAMLSyntaxError as exc:
        override = exc.source.startswith("override ")
        where = f"--set {exc.source.removeprefix('override ')}" if override else f"--config {args.config}"
        mark = exc.problem_mark
        line = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        allowed = "YAML such as key.path=1.5" if override else "a YAML mapping of sections"
        raise ConfigError(f"{where}: invalid YAML{line}: {exc.problem}; allowed: {allowed}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"--config {args.config}: invalid YAML: {exc}") from None
    except ConfigError as exc:
        if str(exc).startswith("override "):   # a --set argument: name the option
            raise ConfigError("--set " + str(exc).removeprefix("override ")) from None
        raise
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"--config {args.config}: cannot be read ({exc})") from None


def named_entry(config: Mapping, key: str, name: str, option: str):
    """The entry ``name`` of the config mapping at dotted ``key`` (``sweeps``,
    ``model_variants.variants``), or a one-line error naming ``option`` and what is allowed."""
    section = config
    for part in key.split("."):
        section = section[part]
    if name not in section:
        raise ConfigError(f"{option} {name!r}: not in '{key}'; allowed: "
                          f"{', '.join(section) or 'none (the config has no ' + key + ')'}")
    return section[name]


def add_input_arguments(p: argparse.ArgumentParser, *names: str) -> None:
    """``--mesh-stiffness F`` etc.: upstream stage datasets a command may take."""
    for name in names:
        p.add_argument("--" + name.replace("_", "-"), dest=name, metavar="FILE",
                       help=f"{name}.nc written by the {name} stage (default: computed "
                            "in-process where the config needs it)")


def stage_command(sub, name: str, help: str, *, inputs: tuple[str, ...] = (),
                  out: str | None = None, json: str | None = None):
    """A command that computes from a config: ``--config``/``--set``, the upstream
    datasets ``inputs`` it may take, a required ``--out`` (help ``out``) and ``--json``
    (help ``json``) where given; the caller adds its own options."""
    p = add_command(sub, name, help)
    add_config_arguments(p)
    add_input_arguments(p, *inputs)
    if out:
        p.add_argument("--out", required=True, help=out)
    if json:
        p.add_argument("--json", action="store_true", help=json)
    return p


def _json_safe(value):
    """Builtins for JSON: numpy scalars as Python numbers, NaN/±inf ("not computed",
    e.g. the 0-1 test on a periodic orbit) as null, so the output is strict JSON."""
    if isinstance(value, Mapping):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return _json_safe(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def print_json(payload: Mapping, *, one_line: bool = False) -> None:
    """Print ``payload`` as strict JSON (RFC 8259: no NaN or Infinity tokens), indented
    or as one line (one record per line, e.g. per sweep)."""
    print(json.dumps(_json_safe(payload), indent=None if one_line else 2, sort_keys=True,
                     allow_nan=False), flush=one_line)


def non_negative(text: str) -> int:
    """argparse type: an integer >= 0."""
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"value {value}: allowed: an integer >= 0")
    return value


def positive(text: str) -> int:
    """argparse type: an integer >= 1."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"value {value}: allowed: an integer >= 1")
    return value


def stdout_closed_ok() -> None:
    """After output to a pipe that closed early (``| head``): exit quietly."""
    import os

    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


def upstream_datasets(stage: Stage, config: Mapping, given: Mapping[str, Any]) -> dict:
    """The upstream datasets ``stage`` reads for ``config`` (what Snakemake would pass):
    each read from ``given[name]`` (a path, one-line error if unreadable) or else built
    in memory by the stage that declares it as an output (the CLI without Snakemake)."""
    producers = {k: s for s in all_stages() for k in s.outputs}
    out = {}
    for name in stage.inputs(config):
        if given.get(name):
            out[name] = open_input(given[name], "--" + name.replace("_", "-"))
        else:
            producer = producers[name]
            out[name] = producer.run(producer.config(config), {}, {})[name]
    return out
