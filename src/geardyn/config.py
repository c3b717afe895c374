"""Load and validate a study configuration against the JSON schema.

One validator serves both the Snakemake workflow (the ``Snakefile`` calls
:func:`validate_config` before any rule is scheduled) and the ``geardyn`` CLI, so a
configuration that one accepts the other accepts too.  The schema lives in
``src/geardyn/schemas/`` (one file per section, joined by ``$ref``) and is exposed to the
package as ``geardyn/schemas``.

Why not ``snakemake.utils.validate`` alone: it raises on the first error with
jsonschema's raw text; here every error is collected and rewritten to name the key
(dotted path), the value and what is allowed, with a hint for the YAML pitfall that
``1e-6`` is read as a *string* (write ``1.0e-6``).  Defaults are filled the same way
snakemake does it (``default`` of each property, recursively).
"""

from __future__ import annotations

import copy
import json
import re
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml
from jsonschema import Draft202012Validator, validators
from referencing import Registry, Resource
from referencing.jsonschema import DRAFT202012 as _DRAFT

from .errors import ConfigError, GeardynError

SCHEMA_NAME = "config.schema.yaml"
_NUMBER_LIKE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def schema_dir() -> Path:
    """Directory holding ``config.schema.yaml`` and its section files."""
    return Path(str(resources.files("geardyn") / "schemas")).resolve()


def _load_yaml(path: Path) -> Any:
    with open(path, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


@lru_cache(maxsize=None)
def _schema_and_registry(directory: str) -> tuple[dict, Registry]:
    d = Path(directory)
    resources_ = []
    for f in sorted(d.glob("*.schema.yaml")):
        contents = _load_yaml(f)
        resources_.append((f.name, Resource.from_contents(contents, default_specification=_DRAFT)))
    registry = Registry().with_resources(resources_)
    root = _load_yaml(d / SCHEMA_NAME)
    return root, registry



def _extend_with_default(validator_class):
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for name, sub in properties.items():
                if "$ref" in sub and "default" not in sub:
                    sub = validator._resolver.lookup(sub["$ref"]).contents
                if "default" in sub and name not in instance:
                    instance[name] = copy.deepcopy(sub["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return validators.extend(validator_class, {"properties": set_defaults})


_DefaultingValidator = _extend_with_default(Draft202012Validator)


def _describe_allowed(error) -> str:
    v, s = error.validator, error.schema
    if v == "type":
        t = s["type"]
        kinds = {"number": "a number", "integer": "an integer", "string": "a string",
                 "boolean": "true or false", "object": "a mapping", "array": "a list",
                 "null": "null"}
        if isinstance(t, list):
            return " or ".join(kinds.get(x, x) for x in t)
        return kinds.get(t, t)
    if v == "enum":
        return "one of " + ", ".join(map(repr, s["enum"]))
    if v == "const":
        return repr(s["const"])
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        op = {"minimum": ">=", "maximum": "<=", "exclusiveMinimum": ">", "exclusiveMaximum": "<"}[v]
        return f"a value {op} {s[v]}"
    if v in ("minItems", "maxItems"):
        return f"a list with {'at least' if v == 'minItems' else 'at most'} {s[v]} items"
    if v == "pattern":
        return f"a string matching {s['pattern']!r}"
    if v == "required":
        return "the required keys " + ", ".join(s["required"])
    if v == "additionalProperties":
        return "only the keys " + ", ".join(sorted(s.get("properties", {})))
    if v == "uniqueItems":
        return "distinct items"
    return f"{v} = {s.get(v)!r}"


def _format_error(error) -> str:
    path = ".".join(str(p) for p in error.absolute_path) or "<top level>"
    if error.validator == "additionalProperties":
        allowed = set(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - allowed)
        return (f"unknown key(s) {', '.join(map(repr, unknown))} in '{path}'; "
                f"allowed keys: {', '.join(sorted(allowed))}")
    if error.validator == "required":
        # jsonschema's own message names the key; the instance may have been filled with
        # defaults since (keyword order), so it cannot be used to find the missing one.
        m = re.match(r"^'(.+)' is a required property", error.message)
        missing = m.group(1) if m else ", ".join(map(repr, error.validator_value))
        return (f"missing required key '{missing}' in '{path}'; "
                f"required keys: {', '.join(error.validator_value)}")
    msg = f"key '{path}': value {error.instance!r} is not allowed; expected {_describe_allowed(error)}"
    if isinstance(error.instance, str) and _NUMBER_LIKE.match(error.instance.strip()):
        msg += (f" (YAML reads {error.instance} as a string: write it with a decimal point, "
                f"e.g. {_suggest_float(error.instance)})")
    return msg


def _suggest_float(text: str) -> str:
    m = re.match(r"^([+-]?\d+)([eE][+-]?\d+)$", text.strip())
    if m:
        return f"{m.group(1)}.0{m.group(2)}"
    return text


def validate_config(config: dict, schema_directory: Path | None = None) -> dict:
    """Validate ``config`` in place (filling defaults) and return it.

    Raises :class:`ConfigError` listing every problem, each naming the key, the value
    and what is allowed.  After the schema, the cross-key rules that JSON schema cannot
    express are checked (:func:`check_semantics`).
    """
    root, registry = _schema_and_registry(str(schema_directory or schema_dir()))
    validator = _DefaultingValidator(root, registry=registry)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        lines = sorted({_format_error(e) for e in errors})
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(lines))
    check_semantics(config)
    return config


def check_semantics(config: Mapping) -> None:
    """Rules across keys that the schema cannot state (e.g. start < stop)."""
    problems: list[str] = []
    for name, sweep in config.get("sweeps", {}).items():
        key = f"sweeps.{name}"
        if not sweep["start"] < sweep["stop"]:
            problems.append(f"key '{key}.start': value {sweep['start']!r} must be < "
                            f"'{key}.stop' = {sweep['stop']!r}")
        if sweep["chunks"] > sweep["points"]:
            problems.append(f"key '{key}.chunks': value {sweep['chunks']!r} must be <= "
                            f"'{key}.points' = {sweep['points']!r}")
        if sweep["parameter"] in sweep.get("set", {}):
            problems.append(f"key '{key}.set.{sweep['parameter']}': the swept parameter "
                            f"cannot also be set to a fixed value")
    try:
        from .geometry import GearPair

        GearPair.from_config(config)
    except GeardynError as exc:
        problems.append(str(exc))
    try:
        from .backlash import check_config as check_backlash

        check_backlash(config)
    except GeardynError as exc:
        problems.append(str(exc).replace("invalid configuration:\n  - ", ""))
    if config.get("friction", {}).get("model") == "ehl":
        for name, sw in config.get("sweeps", {}).items():
            if sw["parameter"] == "friction_coefficient" or "friction_coefficient" in sw.get("set", {}):
                problems.append(f"key 'sweeps.{name}': the Coulomb coefficient has no effect with "
                                "friction.model 'ehl'; allowed: sweeps of other parameters, or "
                                "friction.model 'coulomb'")
    ms = config.get("dynamics", {}).get("mesh_stiffness", {})
    if ms.get("friction_dependent"):
        if ms.get("source") == "rectangular":
            problems.append("key 'dynamics.mesh_stiffness.friction_dependent': value true needs "
                            "an ltca source; allowed: false with 'rectangular'")
        top = max([0.0, *config.get("stiffness", {}).get("friction_coefficients", [])])
        used = [config.get("friction", {}).get("coefficient", 0.0)]
        for group in ("sweeps", "cases"):
            for name, item in config.get(group, {}).items():
                used.append(item.get("set", {}).get("friction_coefficient", 0.0))
                if item.get("parameter") == "friction_coefficient":
                    used.append(item["stop"])
        if max(used) > top + 1e-12:
            problems.append(f"key 'stiffness.friction_coefficients': largest value {top:g} does not "
                            f"cover μ0 = {max(used):g} used by the study with "
                            "'dynamics.mesh_stiffness.friction_dependent' true; allowed: a list "
                            "reaching the largest μ0")
    ext = list(config.get("analysis", {}).get("extend_record", []))
    recorded = config.get("solver", {}).get("recorded_periods", 0)
    if ext and (ext[0] <= recorded or any(b <= a for a, b in zip(ext, ext[1:]))):
        problems.append(f"key 'analysis.extend_record': value {ext!r} must be strictly "
                        f"increasing and longer than 'solver.recorded_periods' = {recorded!r}; "
                        "allowed: e.g. [2000, 10000], or [] (never extend)")
    backlash = config.get("backlash", {})
    if backlash.get("model") == "fractal" and backlash.get("fractal", {}).get("variant") == "hunting":
        problems.append("key 'backlash.fractal.variant': value 'hunting' is not available to the "
                        "dynamics (its mesh-period tables need a mesh-periodic backlash); "
                        "allowed: 'periodic' when backlash.model is 'fractal'")
    if problems:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(problems))


def load_config(path: str | Path | None = None, overrides: Iterable[str] = ()) -> dict:
    """Read a YAML config, apply ``key.path=value`` overrides, validate, return it.

    With no path, the schema defaults alone make the configuration.
    """
    config: dict = {}
    if path is not None:
        loaded = _load_yaml(Path(path))
        if loaded is not None and not isinstance(loaded, dict):
            raise ConfigError(f"config file {path}: top level must be a mapping")
        config = loaded or {}
    for item in overrides:
        set_by_path(config, item)
    return validate_config(config)


def set_by_path(config: dict, assignment: str) -> None:
    """Apply one ``a.b.c=value`` override; the value is parsed as YAML."""
    if "=" not in assignment:
        raise ConfigError(f"override {assignment!r}: expected key.path=value")
    key, raw = assignment.split("=", 1)
    parts = key.strip().split(".")
    node = config
    for p in parts[:-1]:
        node = node.setdefault(p, {})
        if not isinstance(node, dict):
            raise ConfigError(f"override {assignment!r}: '{p}' is not a section")
    node[parts[-1]] = yaml.safe_load(raw)


def subtree(config: Mapping, *keys: str) -> dict:
    """Plain-builtin copy of the named top-level sections (for rule ``params:``)."""
    return json.loads(json.dumps({k: config[k] for k in keys if k in config}))


def schema_leaves(schema_directory: Path | None = None) -> list[dict]:
    """Every leaf key of the schema: dotted key, type, unit, default, description.

    ``*`` stands for a user-chosen name (a sweep or case) in the dotted key.
    """
    root, registry = _schema_and_registry(str(schema_directory or schema_dir()))
    resolver = registry.resolver()
    out: list[dict] = []

    def resolve(node, res):
        while "$ref" in node:
            r = res.lookup(node["$ref"])
            node, res = {**r.contents, **{k: v for k, v in node.items() if k != "$ref"}}, r.resolver
        return node, res

    def walk(node, res, prefix):
        node, res = resolve(node, res)
        props = node.get("properties")
        extra = node.get("additionalProperties")
        if node.get("type") == "object" and (props or isinstance(extra, dict)):
            for name, sub in (props or {}).items():
                walk(sub, res, f"{prefix}.{name}" if prefix else name)
            if isinstance(extra, dict):
                walk(extra, res, f"{prefix}.*" if prefix else "*")
            return
        if node.get("type") == "array" and isinstance(node.get("items"), dict):
            items, ires = resolve(node["items"], res)
            if items.get("type") == "object":
                for name, sub in items.get("properties", {}).items():
                    walk(sub, ires, f"{prefix}[].{name}")
        out.append({"key": prefix, "type": node.get("type"), "unit": node.get("unit"),
                    "default": node.get("default"), "description": node.get("description"),
                    "has_default": "default" in node,
                    "enum": node.get("enum")})

    walk(root, resolver, "")
    return out


def keys_markdown() -> str:
    """config/README.md: every key with its type, unit, default and description."""
    lines = ["# Configuration keys", "",
             "Generated from `src/geardyn/schemas/*.schema.yaml` by `geardyn config --keys`; "
             "`tests/test_config_schema.py` checks it is current. SI units unless the unit "
             "says otherwise; `1` = dimensionless. `*` = a name you choose (a sweep or case); "
             "`[]` = each item of a list. `config/config.yaml` is the paper study, "
             "`config/test.yaml` the same study, tiny.", "",
             "| key | type | unit | default | description |", "|---|---|---|---|---|"]
    for leaf in schema_leaves():
        typ = leaf["type"] if not leaf["enum"] else " \\| ".join(map(str, leaf["enum"]))
        default = json.dumps(leaf["default"]) if leaf["has_default"] else "(required)"
        desc = " ".join(str(leaf["description"] or "").split()).replace("|", "\\|")
        lines.append(f"| `{leaf['key']}` | {typ} | {leaf['unit']} | `{default}` | {desc} |")
    return "\n".join(lines) + "\n"
