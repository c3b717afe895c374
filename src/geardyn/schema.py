"""The study YAML reader and the JSON-schema validator: the bottom of the config stack.

One reader serves the Snakemake workflow and the ``geardyn`` CLI, so a file that one
accepts the other accepts with the same values.  It differs from plain
``yaml.safe_load`` in two ways: duplicate keys are errors, and ``2.1e11`` (YAML 1.1 reads
it as a string) is a number, as in YAML 1.2.  The schema lives in
``src/geardyn/schemas/`` (one file per section, joined by ``$ref``).  Validation fills
the defaults (the ``default`` of each property, recursively, as snakemake does), refuses
NaN and infinities (numbers must be finite), takes integer keys as integers only
(``1.0e+300`` is not an integer), and stores the value of every ``number`` key as a float,
so ``2`` and ``2.0`` are the same config (and the same rule params).

Why not ``snakemake.utils.validate`` alone: it raises on the first error with
jsonschema's raw text; here every error is collected and rewritten to name the key
(dotted path), the value and what is allowed.  The rules across keys and stages that a
schema cannot state are :mod:`geardyn.config`'s.
"""

from __future__ import annotations

import copy
import json
import math
import re
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml
from jsonschema import Draft202012Validator, ValidationError, validators
from referencing import Registry, Resource
from referencing.jsonschema import DRAFT202012 as _DRAFT

from .errors import ConfigError

SCHEMA_NAME = "config.schema.yaml"
_NUMBER_LIKE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
# YAML 1.2 floats that YAML 1.1 (PyYAML) leaves as strings: an exponent without a
# decimal point or without a sign, e.g. 2.1e11, 1e-6.
_EXPONENT_FLOAT = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)[eE][-+]?[0-9]+$")


# libyaml's parser when PyYAML has it (several times faster); same safe constructor.
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class StudyLoader(_SafeLoader):
    """PyYAML's safe loader, with exponent floats as numbers and duplicate keys refused."""

    def construct_mapping(self, node, deep=False):
        # Own keys only: keys merged in by `<<: *anchor` may be overridden on purpose.
        seen: dict = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = (key_node.value if isinstance(key_node, yaml.ScalarNode)
                   else self.construct_object(key_node, deep=True))
            if key in seen:
                raise ConfigError(f"duplicate key {key!r} at line {key_node.start_mark.line + 1} "
                                  f"(first at line {seen[key] + 1}); allowed: each key once "
                                  "per mapping")
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


StudyLoader.yaml_implicit_resolvers = {k: list(v) for k, v in
                                       yaml.SafeLoader.yaml_implicit_resolvers.items()}
StudyLoader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT,
                                  list("-+.0123456789"))


MAX_CONFIG_BYTES = 1 << 20
"""Largest study config file or ``--set`` value read (the paper study is ~10 kB)."""
MAX_CONFIG_NODES = 100_000
"""Most YAML nodes a config may hold, aliases counted as the nodes they repeat (the paper
study has ~2 000): an alias bomb of a few hundred bytes would otherwise expand to billions
of values in validation."""
MAX_CONFIG_DEPTH = 32
"""Deepest nesting of mappings and lists in a config (the schema's deepest key is 6)."""


def check_yaml_bounds(text: str) -> None:
    """Refuse, from the YAML event stream and before any value is built, a text over
    :data:`MAX_CONFIG_BYTES`, nested deeper than :data:`MAX_CONFIG_DEPTH` or holding more
    than :data:`MAX_CONFIG_NODES` nodes once its aliases are expanded (one pass, memory
    bounded by the text: an anchor's expanded size is counted once, at its end)."""
    size = len(text.encode("utf-8"))
    if size > MAX_CONFIG_BYTES:
        raise ConfigError(f"{size} bytes; allowed: at most {MAX_CONFIG_BYTES} bytes "
                          "(a study config is a few kB)")
    nodes, depth, open_ = 0, 0, []        # open_: (anchor, nodes before it) per collection
    sizes: dict[str, int] = {}
    for event in yaml.parse(text, Loader=_SafeLoader):
        if isinstance(event, yaml.AliasEvent):
            if event.anchor not in sizes:
                raise ConfigError(f"alias *{event.anchor} inside its own anchor (a "
                                  "recursive structure); allowed: aliases of complete values")
            nodes += sizes[event.anchor]
        elif isinstance(event, yaml.ScalarEvent):
            nodes += 1
            if event.anchor:
                sizes[event.anchor] = 1
        elif isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_CONFIG_DEPTH:
                raise ConfigError(f"nesting deeper than {MAX_CONFIG_DEPTH} levels at "
                                  f"line {event.start_mark.line + 1}; allowed: at most "
                                  f"{MAX_CONFIG_DEPTH}")
            open_.append((event.anchor, nodes))
            nodes += 1
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
            anchor, before = open_.pop()
            if anchor:
                sizes[anchor] = nodes - before
        if nodes > MAX_CONFIG_NODES:
            raise ConfigError(f"more than {MAX_CONFIG_NODES} values once its aliases "
                              "are expanded; allowed: a study config (the paper's has ~2 000)")


class YAMLSyntaxError(ConfigError, yaml.YAMLError):
    """Invalid YAML, as a one-line ConfigError that is also a ``yaml.YAMLError`` (with its
    ``problem`` and ``problem_mark``), so a caller may word it for its own option."""

    def __init__(self, message: str, problem: str, problem_mark, source: str = ""):
        super().__init__(message)
        self.problem, self.problem_mark, self.source = problem, problem_mark, source


def read_yaml(text: str, source: str) -> Any:
    """Parse study YAML with :class:`StudyLoader` within the bounds of
    :func:`check_yaml_bounds`; errors name ``source``.  YAML is data here: no tag builds a
    Python object and a Snakemake/yte template (``__use_yte__``) is refused, never run."""
    try:
        check_yaml_bounds(text)
        loaded = yaml.load(text, Loader=StudyLoader)  # noqa: S506 (a SafeLoader)
        if isinstance(loaded, dict) and "__use_yte__" in loaded:
            raise ConfigError("key '__use_yte__': a YTE template is code, and a study config "
                              "is data; allowed: plain YAML (write the values themselves)")
        return loaded
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        line = f" at line {where.line + 1}" if where is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise YAMLSyntaxError(f"{source}: invalid YAML{line}: {problem}", problem,
                              where, source) from None


def read_config_file(path: str | Path) -> dict:
    """One study config file as a mapping (empty file = all defaults): a regular file of at
    most :data:`MAX_CONFIG_BYTES`, read within the bounds of :func:`check_yaml_bounds`."""
    import os
    import stat

    try:
        st = os.stat(path)
        if stat.S_ISDIR(st.st_mode):
            raise ConfigError(f"config file {path}: is a directory; allowed: a YAML file")
        if not stat.S_ISREG(st.st_mode):
            raise ConfigError(f"config file {path}: not a regular file (a device, FIFO or "
                              "socket); allowed: a YAML file")
        if st.st_size > MAX_CONFIG_BYTES:
            raise ConfigError(f"config file {path}: {st.st_size} bytes; allowed: at most "
                              f"{MAX_CONFIG_BYTES} bytes (a study config is a few kB)")
        with open(path, encoding="utf-8") as fh:
            text = fh.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise ConfigError(f"config file {path}: cannot be read ({exc.strerror}); "
                          "allowed: a readable YAML file") from None
    except UnicodeDecodeError:
        raise ConfigError(f"config file {path}: not UTF-8 text; allowed: a YAML file") from None
    loaded = read_yaml(text, f"config file {path}")
    if loaded is None:
        return {}
    if not isinstance(loaded, dict):
        raise ConfigError(f"config file {path}: top level is a {type(loaded).__name__}; "
                          "allowed: a mapping of sections")
    return loaded


def schema_dir() -> Path:
    """Directory holding ``config.schema.yaml`` and its section files."""
    return Path(str(resources.files("geardyn") / "schemas")).resolve()


def _load_yaml(path: Path) -> Any:
    # libyaml's parser: the schemas load in 14 instead of 120 ms, paid by every CLI call
    with open(path, encoding="utf-8") as fh:
        return yaml.load(fh, Loader=_SafeLoader)  # noqa: S506 (a SafeLoader)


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

    def whole_pattern(validator, pattern, instance, schema):
        # jsonschema searches (``$`` matches before a final newline): a name is matched whole
        if validator.is_type(instance, "string") and re.fullmatch(pattern, instance) is None:
            yield ValidationError(f"{instance!r} does not match {pattern!r}")

    return validators.extend(validator_class, {"properties": set_defaults,
                                               "pattern": whole_pattern})


def _is_integer(checker, instance) -> bool:
    # an int, not a float with an integral value (1.0e+300 would reach numba as a float)
    return isinstance(instance, int) and not isinstance(instance, bool)


def _is_number(checker, instance) -> bool:
    # NaN passes every bound and ±inf every one-sided bound: neither is a number here
    if isinstance(instance, bool):
        return False
    return isinstance(instance, int) or (isinstance(instance, float) and math.isfinite(instance))


_TYPES = Draft202012Validator.TYPE_CHECKER.redefine_many(
    {"integer": _is_integer, "number": _is_number})
_DefaultingValidator = validators.extend(_extend_with_default(Draft202012Validator),
                                         type_checker=_TYPES)


def _describe_allowed(error) -> str:
    v, s = error.validator, error.schema
    if v == "type":
        t = s["type"]
        kinds = {"number": "a finite number", "integer": "an integer", "string": "a string",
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
    # a key with a newline or other control character is shown escaped, on one line
    path = ".".join(str(p).encode("unicode_escape").decode("ascii", "replace")
                    for p in error.absolute_path) or "<top level>"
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
        msg += " (the value is quoted: write the number without quotes)"
    return msg


def validate_schema(config: dict, schema_directory: Path | None = None) -> dict:
    """Validate ``config`` against the schema in place (defaults filled, ``number`` keys
    as floats) and return it; raises :class:`ConfigError` listing every problem, each
    naming the key, the value and what is allowed."""
    root, registry = _schema_and_registry(str(schema_directory or schema_dir()))
    validator = _DefaultingValidator(root, registry=registry)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        lines = sorted({_format_error(e) for e in errors})
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(lines))
    _numbers_as_floats(config, root, registry.resolver())
    return config


def _resolve(node: Mapping, res):
    """``node`` with its ``$ref`` chain merged in, and the resolver of the last target."""
    while "$ref" in node:
        r = res.lookup(node["$ref"])
        node, res = {**r.contents, **{k: v for k, v in node.items() if k != "$ref"}}, r.resolver
    return node, res


def _numbers_as_floats(instance, node: Mapping, res):
    """The value of every ``number`` leaf of a valid ``instance`` as a float, in place."""
    node, res = _resolve(node, res)
    if isinstance(instance, dict):
        props, extra = node.get("properties", {}), node.get("additionalProperties")
        for key, value in instance.items():
            sub = props.get(key, extra if isinstance(extra, dict) else None)
            if sub is not None:
                instance[key] = _numbers_as_floats(value, sub, res)
    elif isinstance(instance, list) and isinstance(node.get("items"), dict):
        instance[:] = [_numbers_as_floats(v, node["items"], res) for v in instance]
    elif node.get("type") == "number" and _is_integer(None, instance):
        return float(instance)   # bounded by the schema's maximum: no overflow
    return instance


def scalar_schema(name: str) -> dict:
    """Schema of one sweepable scalar (sweeps.schema.yaml, ``$defs/scalars``)."""
    root, registry = _schema_and_registry(str(schema_dir()))
    scalars = registry.resolver().lookup("sweeps.schema.yaml#/$defs/scalars").contents
    return scalars["properties"][name]


def scalar_problems(key: str, sweep: Mapping) -> list[str]:
    """Both ends of a sweep (or map axis) inside its parameter's own range (Ω > 0,
    μ0 <= 2, b_h >= 0, ...)."""
    validator = _DefaultingValidator(scalar_schema(sweep["parameter"]))
    return [f"key '{key}.{end}': value {sweep[end]!r} is not allowed; expected "
            f"{_describe_allowed(err)} (the range of '{sweep['parameter']}')"
            for end in ("start", "stop") for err in validator.iter_errors(sweep[end])]


def merge(base: dict, extra: Mapping) -> None:
    """Merge ``extra`` into ``base`` recursively, in place (values of ``extra`` win)."""
    for key, value in extra.items():
        if isinstance(value, Mapping) and isinstance(base.get(key), dict):
            merge(base[key], value)
        else:
            base[key] = value


def set_by_path(config: dict, assignment: str) -> None:
    """Apply one ``a.b.c=value`` override; the value is parsed as study YAML."""
    if "=" not in assignment:
        raise ConfigError(f"override {assignment!r}: expected key.path=value")
    key, raw = assignment.split("=", 1)
    parts = key.strip().split(".")
    node = config
    for p in parts[:-1]:
        node = node.setdefault(p, {})
        if not isinstance(node, dict):
            raise ConfigError(f"override {assignment!r}: '{p}' is not a section")
    node[parts[-1]] = read_yaml(raw, f"override {assignment!r}")


def subtree(config: Mapping, *keys: str) -> dict:
    """Plain-builtin copy of the named top-level sections, keys sorted (:func:`canonical`)."""
    return canonical({k: config[k] for k in keys if k in config})


def canonical(value: Any) -> Any:
    """``value`` as plain builtins with every mapping's keys sorted, recursively: the
    form of a rule's params, whose ``repr`` Snakemake compares, so that a config with
    the same values in another key order is the same params."""
    return json.loads(json.dumps(value, sort_keys=True))


def schema_leaves(schema_directory: Path | None = None) -> list[dict]:
    """Every leaf key of the schema: dotted key, type, unit, default, description.

    ``*`` stands for a user-chosen name (a sweep or case) in the dotted key.
    """
    root, registry = _schema_and_registry(str(schema_directory or schema_dir()))
    resolver = registry.resolver()
    out: list[dict] = []

    def walk(node, res, prefix):
        node, res = _resolve(node, res)
        props = node.get("properties")
        extra = node.get("additionalProperties")
        if node.get("type") == "object" and (props or isinstance(extra, dict)):
            for name, sub in (props or {}).items():
                walk(sub, res, f"{prefix}.{name}" if prefix else name)
            if isinstance(extra, dict):
                walk(extra, res, f"{prefix}.*" if prefix else "*")
            return
        if node.get("type") == "array" and isinstance(node.get("items"), dict):
            items, ires = _resolve(node["items"], res)
            if items.get("type") == "object":
                for name, sub in items.get("properties", {}).items():
                    walk(sub, ires, f"{prefix}[].{name}")
        out.append({"key": prefix, "type": node.get("type"), "unit": node.get("unit"),
                    "default": node.get("default"), "description": node.get("description"),
                    "has_default": "default" in node,
                    "enum": node.get("enum"), "range": _range_text(node)})

    walk(root, resolver, "")
    return out


def _range_text(node: Mapping) -> str:
    """Bounds of a numeric leaf (of its items for a list), e.g. '> 0, <= 50'."""
    if node.get("type") == "array" and isinstance(node.get("items"), dict):
        node = node["items"]
    ops = (("exclusiveMinimum", ">"), ("minimum", ">="), ("maximum", "<="), ("exclusiveMaximum", "<"))
    return ", ".join(f"{op} {node[k]:g}" for k, op in ops if k in node)


def keys_markdown() -> str:
    """config/README.md: every key with its type, unit, default and description."""
    lines = ["# Configuration keys", "",
             "Generated from `src/geardyn/schemas/*.schema.yaml` by `geardyn config --keys`; "
             "`tests/test_config_schema.py` checks it is current. SI units unless the unit "
             "says otherwise; `1` = dimensionless. `*` = a name you choose (a sweep or case); "
             "`[]` = each item of a list. `config/config.yaml` is the paper study, "
             "`config/test.yaml` the same study, tiny.", "",
             "| key | type | unit | allowed | default | description |",
             "|---|---|---|---|---|---|"]
    for leaf in schema_leaves():
        typ = leaf["type"] if not leaf["enum"] else " \\| ".join(map(str, leaf["enum"]))
        default = json.dumps(leaf["default"]) if leaf["has_default"] else "(required)"
        desc = " ".join(str(leaf["description"] or "").split()).replace("|", "\\|")
        lines.append(f"| `{leaf['key']}` | {typ} | {leaf['unit']} | {leaf['range']} | "
                     f"`{default}` | {desc} |")
    return "\n".join(lines) + "\n"


def schema_default(key: str, schema_directory: Path | None = None) -> Any:
    """The schema default at dotted ``key``, looked up inside the default of an enclosing
    key where the schema declares one (``calibration.parameters.support_damping.choices``);
    None if the schema states none."""
    root, registry = _schema_and_registry(str(schema_directory or schema_dir()))
    node, res = _resolve(root, registry.resolver())
    parts = key.split(".")
    for k, part in enumerate(parts):
        props = node.get("properties", {})
        if part in props:
            node, res = _resolve(props[part], res)
            continue
        value = node.get("default")   # inside the default of the enclosing key
        for rest in parts[k:]:
            value = value.get(rest) if isinstance(value, Mapping) else None
        return value
    return node.get("default")


def declared_order(names: Iterable[str], key: str) -> list[str]:
    """``names`` (keys of the mapping at dotted ``key``) in the order of the schema's
    default for it, then the others sorted.  A config's canonical form (keys sorted) does
    not carry the order its file wrote, so where an order matters (the columns of the
    calibration design, the variants of a table) it is this one, the same for any
    spelling of the config."""
    default = schema_default(key)
    known = list(default) if isinstance(default, Mapping) else []
    names = list(names)
    return [n for n in known if n in names] + sorted(n for n in names if n not in known)


def schema_sections(schema_directory: Path | None = None) -> tuple[str, ...]:
    """The top-level keys of a study config (``run``, ``gear``, ..., ``calibration``)."""
    root, _ = _schema_and_registry(str(schema_directory or schema_dir()))
    return tuple(root["properties"])
