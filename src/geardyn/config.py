"""Load and validate a study configuration against the JSON schema.

One loader and one validator serve both the Snakemake workflow (the ``Snakefile`` calls
:func:`workflow_config` before any rule is scheduled) and the ``geardyn`` CLI
(:func:`load_config`), so a configuration file that one accepts the other accepts too,
with the same values.  A config file is a whole study: what it leaves out takes the
schema default, never a value of another file.  The schema lives in
``src/geardyn/schemas/`` (one file per section, joined by ``$ref``) and is exposed to the
package as ``geardyn/schemas``.

Why not ``snakemake.utils.validate`` alone: it raises on the first error with
jsonschema's raw text; here every error is collected and rewritten to name the key
(dotted path), the value and what is allowed.  The YAML reader differs from plain
``yaml.safe_load`` in two ways: duplicate keys are errors, and ``2.1e11`` (YAML 1.1
reads it as a string) is a number, as in YAML 1.2.  Numbers must be finite and integer
keys take integers only (``1.0e+300`` is not an integer).  Defaults are filled the way
snakemake does it (``default`` of each property, recursively).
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
from jsonschema import Draft202012Validator, validators
from referencing import Registry, Resource
from referencing.jsonschema import DRAFT202012 as _DRAFT

from .errors import ConfigError, GeardynError

SCHEMA_NAME = "config.schema.yaml"
# The study the workflow runs when no --configfile is given.
DEFAULT_STUDY = "config/config.yaml"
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


class YAMLSyntaxError(ConfigError, yaml.YAMLError):
    """Invalid YAML, as a one-line ConfigError that is also a ``yaml.YAMLError`` (with its
    ``problem`` and ``problem_mark``), so a caller may word it for its own option."""

    def __init__(self, message: str, problem: str, problem_mark):
        super().__init__(message)
        self.problem, self.problem_mark = problem, problem_mark


def read_yaml(text_or_stream, source: str) -> Any:
    """Parse study YAML with :class:`StudyLoader`; errors name ``source``."""
    try:
        return yaml.load(text_or_stream, Loader=StudyLoader)  # noqa: S506 (a SafeLoader)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        line = f" at line {where.line + 1}" if where is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise YAMLSyntaxError(f"{source}: invalid YAML{line}: {problem}", problem,
                              where) from None


def read_config_file(path: str | Path) -> dict:
    """One study config file as a mapping (empty file = all defaults)."""
    try:
        with open(path, encoding="utf-8") as fh:
            loaded = read_yaml(fh, f"config file {path}")
    except OSError as exc:
        raise ConfigError(f"config file {path}: cannot be read ({exc.strerror}); "
                          "allowed: a readable YAML file") from None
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

    return validators.extend(validator_class, {"properties": set_defaults})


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
        msg += " (the value is quoted: write the number without quotes)"
    return msg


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


def _scalar_schema(name: str) -> dict:
    """Schema of one sweepable scalar (sweeps.schema.yaml, $defs/scalars)."""
    root, registry = _schema_and_registry(str(schema_dir()))
    scalars = registry.resolver().lookup("sweeps.schema.yaml#/$defs/scalars").contents
    return scalars["properties"][name]


def _end_problems(key: str, sweep: Mapping) -> list[str]:
    """Both ends of a sweep (or map axis) inside its parameter's own range (Ω > 0,
    μ0 <= 2, b_h >= 0, ...)."""
    validator = _DefaultingValidator(_scalar_schema(sweep["parameter"]))
    return [f"key '{key}.{end}': value {sweep[end]!r} is not allowed; expected "
            f"{_describe_allowed(err)} (the range of '{sweep['parameter']}')"
            for end in ("start", "stop") for err in validator.iter_errors(sweep[end])]


def _map_problems(config: Mapping) -> list[str]:
    """Cross-key rules of ``maps`` (docs/maps.md): ordered axes inside their parameters'
    ranges, two different parameters neither of which is also set, at most one job per
    value, a record extension longer than the record."""
    problems: list[str] = []
    recorded = config.get("solver", {}).get("recorded_periods", 0)
    for name, spec in config.get("maps", {}).items():
        key = f"maps.{name}"
        for axis, size in (("inner", "chunks"), ("outer", "blocks")):
            a = spec[axis]
            if not (a["start"] < a["stop"] or (axis == "outer" and a["points"] == 1)):
                problems.append(f"key '{key}.{axis}.start': value {a['start']!r} must be < "
                                f"'{key}.{axis}.stop' = {a['stop']!r}")
            problems += _end_problems(f"{key}.{axis}", a)
            if a[size] > a["points"]:
                problems.append(f"key '{key}.{axis}.{size}': value {a[size]!r} must be <= "
                                f"'{key}.{axis}.points' = {a['points']!r}")
            if a["parameter"] in spec.get("set", {}):
                problems.append(f"key '{key}.set.{a['parameter']}': the {axis} parameter "
                                "cannot also be set to a fixed value")
        if spec["inner"]["parameter"] == spec["outer"]["parameter"]:
            problems.append(f"key '{key}.outer.parameter': value "
                            f"{spec['outer']['parameter']!r} is also the inner parameter; "
                            "allowed: another sweepable scalar")
        ext = list(spec["extend_record"])
        if ext and (ext[0] <= recorded or any(b <= a for a, b in zip(ext, ext[1:]))):
            problems.append(f"key '{key}.extend_record': value {ext!r} must be strictly "
                            f"increasing and longer than 'solver.recorded_periods' = "
                            f"{recorded!r}; allowed: e.g. [1000], or [] (never extend)")
    return problems


def _sweep_problems(config: Mapping) -> list[str]:
    problems: list[str] = []
    for name, sweep in config.get("sweeps", {}).items():
        key = f"sweeps.{name}"
        if not sweep["start"] < sweep["stop"]:
            problems.append(f"key '{key}.start': value {sweep['start']!r} must be < "
                            f"'{key}.stop' = {sweep['stop']!r}")
        problems += _end_problems(key, sweep)
        if sweep["chunks"] > sweep["points"]:
            problems.append(f"key '{key}.chunks': value {sweep['chunks']!r} must be <= "
                            f"'{key}.points' = {sweep['points']!r}")
        elif sweep["chunks"] * sweep["chains"] > sweep["points"]:
            problems.append(f"key '{key}.chains': value {sweep['chains']!r} times "
                            f"'{key}.chunks' = {sweep['chunks']!r} must be <= "
                            f"'{key}.points' = {sweep['points']!r} (every chain owns a value)")
        if sweep["parameter"] in sweep.get("set", {}):
            problems.append(f"key '{key}.set.{sweep['parameter']}': the swept parameter "
                            f"cannot also be set to a fixed value")
    for group in ("sweeps", "cases"):
        taken: dict[tuple[str, str], str] = {}
        for name, item in config.get(group, {}).items():
            slot = (item["figure"], item["panel"])
            if slot in taken:
                problems.append(f"key '{group}.{name}.panel': value {item['panel']!r} is already "
                                f"panel {slot[1]} of {slot[0]} ('{group}.{taken[slot]}'); "
                                "allowed: a letter not used by another member of that figure")
            taken.setdefault(slot, name)
    return problems


def _stage_problems(config: Mapping, pair) -> list[str]:
    """Limits the stiffness and friction stages would otherwise hit only when they run."""
    problems: list[str] = []
    st = config.get("stiffness", {})
    if "harmonics" in st and not st["harmonics"] < st["positions"] / 2:
        problems.append(f"key 'stiffness.harmonics': value {st['harmonics']!r} must be < "
                        f"'stiffness.positions'/2 = {st['positions'] / 2:g}; allowed: 1 ≤ l < "
                        "positions/2 (the Fourier series of the sampled stiffness)")
    tip = st.get("tip_relief", {})
    if pair is not None and tip.get("amplitude", 0.0) > 0.0 \
            and not 0.0 < tip["length"] <= 0.5 * pair.ad:
        problems.append(f"key 'stiffness.tip_relief.length': value {tip['length']!r} m is not "
                        f"allowed with 'stiffness.tip_relief.amplitude' = {tip['amplitude']!r}; "
                        f"allowed: 0 < L_a ≤ AD/2 = {0.5 * pair.ad:.6g} m (half the path of "
                        "contact)")
    table = config.get("friction", {}).get("table", {})
    for axis in ("slide_roll", "entrainment_speed", "load_per_width"):
        values = table.get(axis)
        if values is not None and any(b <= a for a, b in zip(values, values[1:])):
            problems.append(f"key 'friction.table.{axis}': value {values!r} is not allowed; "
                            "allowed: strictly increasing values (a table axis)")
    return problems


def check_semantics(config: Mapping) -> None:
    """Rules across keys that the schema cannot state (e.g. start < stop)."""
    problems = _sweep_problems(config) + _map_problems(config)
    pair = None
    try:
        from .geometry import GearPair

        pair = GearPair.from_config(config)
    except GeardynError as exc:
        problems.append(str(exc))
    problems += _stage_problems(config, pair)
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
        for name, spec in config.get("maps", {}).items():
            if "friction_coefficient" in (spec["inner"]["parameter"], spec["outer"]["parameter"],
                                          *spec.get("set", {})):
                problems.append(f"key 'maps.{name}': the Coulomb coefficient has no effect with "
                                "friction.model 'ehl'; allowed: maps of other parameters, or "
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
        for spec in config.get("maps", {}).values():
            used.append(spec.get("set", {}).get("friction_coefficient", 0.0))
            used += [a["stop"] for a in (spec["inner"], spec["outer"])
                     if a["parameter"] == "friction_coefficient"]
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


def load_config(path: str | Path | None = None, overrides: Iterable[str] = (),
                updates: Mapping | None = None) -> dict:
    """Read a YAML config, apply overrides, validate, return it (defaults filled).

    With no path, the schema defaults alone make the configuration.  ``updates`` is a
    nested mapping merged in first (Snakemake's ``--config``), then each ``key.path=value``
    of ``overrides`` (the CLI's ``--set``).
    """
    config = read_config_file(path) if path is not None else {}
    if updates:
        _merge(config, copy.deepcopy(dict(updates)))
    for item in overrides:
        set_by_path(config, item)
    return validate_config(config)


def workflow_config(configfiles: Iterable, updates: Mapping | None = None) -> dict:
    """The Snakefile's configuration: the one ``--configfile`` (or ``config/config.yaml``
    when none is given) read by :func:`load_config`, ``--config`` values on top.

    Snakemake's own ``configfile:`` would merge a user's file over the paper study and read
    YAML differently; this reads it exactly as ``geardyn config --config`` does.
    """
    files = [str(f) for f in configfiles] or [DEFAULT_STUDY]
    if len(files) > 1:
        raise ConfigError(f"--configfile: {len(files)} files given ({', '.join(files)}); "
                          "allowed: one study config file (it is complete on its own)")
    return load_config(files[0], updates=updates)


def _merge(base: dict, extra: Mapping) -> None:
    for key, value in extra.items():
        if isinstance(value, Mapping) and isinstance(base.get(key), dict):
            _merge(base[key], value)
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
