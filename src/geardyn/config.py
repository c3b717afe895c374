"""The study config: read, validate against the schema, then check the rules across keys
and stages that a schema cannot state (start < stop, one panel per slot, a tip relief
inside the path of contact, the backlash model's own limits, ...).

One loader serves the Snakemake workflow (the ``Snakefile`` calls :func:`workflow_config`
before any rule is scheduled) and the ``geardyn`` CLI (:func:`load_config`), so a file
that one accepts the other accepts too, with the same values.  A config file is a whole
study: what it leaves out takes the schema default, never a value of another file.

The YAML reader and the schema validator are :mod:`geardyn.schema` (the bottom layer);
this module sits above the domain stages, whose checks it calls.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Iterable, Mapping

from .errors import ConfigError, GeardynError
from .schema import (StudyLoader, YAMLSyntaxError, keys_markdown, merge, read_config_file,
                     read_yaml, scalar_problems, schema_dir, schema_leaves, set_by_path,
                     subtree, validate_schema)

__all__ = ["DEFAULT_STUDY", "StudyLoader", "YAMLSyntaxError", "check_semantics",
           "keys_markdown", "load_config", "read_yaml", "schema_dir", "schema_leaves",
           "set_by_path", "subtree", "validate_config", "workflow_config", "at_resolution",
           "check_cost", "cost_estimate", "module_config"]

DEFAULT_STUDY = "config/config.yaml"


def validate_config(config: dict, schema_directory: Path | None = None) -> dict:
    """Validate ``config`` in place (defaults filled, ``number`` keys as floats) and return
    it.  Raises :class:`ConfigError` listing every problem, each naming the key, the value
    and what is allowed: the schema's (:func:`geardyn.schema.validate_schema`), then the
    rules across keys (:func:`check_semantics`)."""
    validate_schema(config, schema_directory)
    check_semantics(config)
    return config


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
            problems += scalar_problems(f"{key}.{axis}", a)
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


def _basin_problems(config: Mapping) -> list[str]:
    """Cross-key rules of ``basins`` (docs/basins.md): two different coordinates, ordered
    ranges of positive width (grid and sample box), plane coordinates not in `base`, at least
    two entropy boxes along each axis.  The schema has already refused unknown coordinates
    and non-finite values (naming the key)."""
    problems: list[str] = []
    for name, spec in config.get("basins", {}).items():
        key = f"basins.{name}"
        if spec["x"]["coordinate"] == spec["y"]["coordinate"]:
            problems.append(f"key '{key}.y.coordinate': value {spec['y']['coordinate']!r} is "
                            "also the x coordinate; allowed: another coupled state")
        ranges = [(f"{key}.{a}", spec[a]) for a in ("x", "y")]
        ranges += [(f"{key}.samples.box.{c}", r)
                   for c, r in spec.get("samples", {}).get("box", {}).items()]
        for where, r in ranges:
            if not r["start"] < r["stop"]:
                problems.append(f"key '{where}.start': value {r['start']!r} must be < "
                                f"'{where}.stop' = {r['stop']!r} (a box of positive width)")
        for c in spec.get("base", {}):
            if c in (spec["x"]["coordinate"], spec["y"]["coordinate"]):
                problems.append(f"key '{key}.base.{c}': {c!r} is a coordinate of the plane; "
                                "allowed: offsets of the states off the plane")
        box = spec["entropy_box"]
        for a in ("x", "y"):
            if spec[a]["points"] < 2 * box:
                problems.append(f"key '{key}.{a}.points': value {spec[a]['points']!r} gives fewer "
                                f"than two boxes of 'basins.{name}.entropy_box' = {box!r}; "
                                f"allowed: >= {2 * box}")
    return problems


def _sweep_problems(config: Mapping) -> list[str]:
    problems: list[str] = []
    for name, sweep in config.get("sweeps", {}).items():
        key = f"sweeps.{name}"
        if not sweep["start"] < sweep["stop"]:
            problems.append(f"key '{key}.start': value {sweep['start']!r} must be < "
                            f"'{key}.stop' = {sweep['stop']!r}")
        problems += scalar_problems(key, sweep)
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
    problems = _sweep_problems(config) + _map_problems(config) + _basin_problems(config)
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
        merge(config, copy.deepcopy(dict(updates)))
    for item in overrides:
        set_by_path(config, item)
    validate_config(config)
    check_cost(config)
    return config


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


def module_config(given: Mapping) -> dict:
    """The study of the workflow used as a Snakemake module: the ``config:`` the host
    passes, its keys outside geardyn's sections (the host's own) left out, validated and
    with defaults filled as a config file is, cost checked."""
    from .schema import schema_sections

    sections = schema_sections()
    return load_config(updates={k: v for k, v in dict(given).items() if k in sections})


def at_resolution(config: Mapping, sweeps: Iterable[str], resolution: Mapping) -> dict:
    """A copy of ``config`` narrowed to an in-process study of ``sweeps`` at
    ``resolution`` (the model-variant study, the calibration's evaluations): those sweeps
    only, each with ``resolution['points']`` values cut into its ``chunks`` (default 1),
    one continuation chain each with a warm-up ``overlap`` (default 0); no cases or maps;
    the solver's ``transient_periods``, ``recorded_periods`` and the analysis's
    ``extend_record`` of ``resolution``.  Not validated: the caller applies its overrides
    and validates the result."""
    out = copy.deepcopy(dict(config))
    out["sweeps"] = {s: {**out["sweeps"][s], "points": resolution["points"],
                         "chunks": resolution.get("chunks", 1), "chains": 1,
                         "overlap": resolution.get("overlap", 0)} for s in sweeps}
    out["cases"] = {}
    out["maps"] = {}
    out["solver"] = {**out["solver"], "transient_periods": resolution["transient_periods"],
                     "recorded_periods": resolution["recorded_periods"]}
    out["analysis"] = {**out.get("analysis", {}), "extend_record": resolution["extend_record"]}
    return out


# ---- what a config costs, before any job runs ----------------------------------------------
MAX_PART_STEPS = 2.0e12
"""RK4 steps (summed over trajectories) one part of a study may take without
``allow_large``: about 40 times the paper study's sweeps at their worst case (every value's
record extended to the last length), ~6 h of one core at the kernel's ~10 ns per step."""
MAX_RECORD_BYTES = 8 << 30
"""Largest record one job may hold in memory without ``allow_large`` (8 GiB)."""
EXTENSION_LANES = 64
"""Values one record-extension batch holds: the value of
:data:`geardyn.analysis.record_extension.EXTENSION_LANES`, which this layer may not import
(tests/test_hostile_config.py checks they agree)."""
COUPLED_BYTES = 6 * 8   # the coupled states of one Poincaré point, float64 each


def _values(n_points: int, directions) -> int:
    return int(n_points) * len(directions)


def _steps_per_value(solver: Mapping, transient: int | None = None,
                     recorded: int | None = None) -> int:
    t = solver["transient_periods"] if transient is None else transient
    r = solver["recorded_periods"] if recorded is None else recorded
    return (int(t) + int(r)) * int(solver["steps_per_period"])


def _extension(values: int, lengths, steps_per_period: int) -> int:
    """Worst case of record extension: every value continued to the last length."""
    return values * (max(lengths) if lengths else 0) * steps_per_period


def _extension_bytes(lengths) -> int:
    """The records one record-extension batch holds at the last length."""
    return EXTENSION_LANES * max(lengths or [0]) * COUPLED_BYTES


def cost_estimate(config: Mapping) -> list[dict]:
    """The integration work of each part of a validated study, worst case: ``part``,
    ``steps`` (RK4 steps summed over trajectories, record extension of every value to the
    last length included), ``record_bytes`` (the largest record one job holds) and
    ``driver`` (the keys that set it)."""
    solver, n = config["solver"], int(config["solver"]["steps_per_period"])
    ext = list(config.get("analysis", {}).get("extend_record", []))
    parts = []
    sweeps = config.get("sweeps", {})
    if sweeps:
        per = {s: _values(sw["points"], sw["directions"])
               * (1 + sw["chunks"] * sw["chains"] * sw["overlap"] / sw["points"]) for s, sw in sweeps.items()}
        top = max(per, key=per.get)
        values = sum(per.values())
        extension = _extension_bytes(ext)
        chunk = max(_values(sw["points"], sw["directions"]) / sw["chunks"]
                    for sw in sweeps.values()) * solver["recorded_periods"] * 10 * 8
        parts.append({"part": "sweeps", "steps": values * _steps_per_value(solver)
                      + _extension(int(values), ext, n),
                      "record_bytes": max(extension, chunk),
                      "driver": f"sweeps.{top}.points ({sweeps[top]['points']}) x "
                                f"solver.steps_per_period ({n}) x (solver.transient_periods + "
                                "solver.recorded_periods), analysis.extend_record"
                                + (" (the record: analysis.extend_record)" if extension > chunk
                                   else " (the record: points per chunk x recorded_periods)")})
    cases = config.get("cases", {})
    if cases:
        parts.append({"part": "cases", "steps": len(cases) * _steps_per_value(solver),
                      "record_bytes": solver["recorded_periods"] * n * 11 * 8,
                      "driver": f"solver.recorded_periods ({solver['recorded_periods']}) x "
                                f"solver.steps_per_period ({n}): a case keeps every step"})
    for name, spec in config.get("maps", {}).items():
        values = _values(spec["inner"]["points"], spec["inner"]["directions"]) * spec["outer"]["points"]
        parts.append({"part": f"maps.{name}", "steps": values * _steps_per_value(solver)
                      + _extension(values, spec["extend_record"], n),
                      "record_bytes": _extension_bytes(spec["extend_record"]),
                      "driver": f"maps.{name}.inner.points x maps.{name}.outer.points ({values} "
                                "values) and maps.{name}.extend_record"})
    for name, spec in config.get("basins", {}).items():
        states = spec["x"]["points"] * spec["y"]["points"] + spec["samples"]["points"]
        parts.append({"part": f"basins.{name}", "steps": states * _steps_per_value(
            solver, spec["transient_periods"], spec["recorded_periods"]),
            # one job holds every state's coupled Poincaré points
            "record_bytes": states * spec["recorded_periods"] * COUPLED_BYTES,
            "driver": f"basins.{name}.x.points x basins.{name}.y.points + "
                      f"basins.{name}.samples.points ({states} states) x "
                      f"(basins.{name}.transient_periods + recorded_periods) x "
                      f"solver.steps_per_period ({n})"})
    mv = config.get("model_variants", {})
    names = [s for s in mv.get("sweeps", []) if s in sweeps]
    if mv.get("variants") and names:
        values = len(mv["variants"]) * sum(_values(mv["points"], sweeps[s]["directions"])
                                           for s in names)
        parts.append({"part": "model_variants", "steps": values * _steps_per_value(
            solver, mv["transient_periods"], mv["recorded_periods"])
            + _extension(values, mv["extend_record"], n),
            "record_bytes": _extension_bytes(mv["extend_record"]),
            "driver": "model_variants.points x model_variants.variants x model_variants.sweeps"})
    cal = config.get("calibration", {})
    names = [s for s in cal.get("sweeps", []) if s in sweeps]
    if names:
        def evaluation(res):
            v = sum(_values(res["points"], sweeps[s]["directions"]) for s in names)
            return (v * _steps_per_value(solver, res["transient_periods"], res["recorded_periods"])
                    + _extension(v, res["extend_record"], n))
        fine_evaluations = 1 + len(cal["fits"]) * max(cal["refine"]["starts"], 1) * \
            cal["refine"]["max_evaluations"]
        parts.append({"part": "calibration", "steps": cal["design_points"] * evaluation(cal["coarse"])
                      + fine_evaluations * evaluation(cal["fine"]),
                      "record_bytes": _extension_bytes(cal["coarse"]["extend_record"]
                                                       + cal["fine"]["extend_record"]),
                      "driver": "calibration.design_points x calibration.coarse, and "
                                "calibration.refine x calibration.fine"})
    return parts


def check_cost(config: Mapping) -> None:
    """Refuse, before any job, a study part above :data:`MAX_PART_STEPS` or a record above
    :data:`MAX_RECORD_BYTES`, naming the part, the estimate and the keys that drive it,
    unless the config sets ``allow_large: true``."""
    if config.get("allow_large"):
        return
    problems = []
    for p in cost_estimate(config):
        if p["steps"] > MAX_PART_STEPS:
            problems.append(f"{p['part']}: about {p['steps']:.2g} RK4 steps (limit "
                            f"{MAX_PART_STEPS:.0e}), set by {p['driver']}")
        if p["record_bytes"] > MAX_RECORD_BYTES:
            problems.append(f"{p['part']}: a record of about {p['record_bytes'] / 2**30:.3g} GiB "
                            f"in one job (limit {MAX_RECORD_BYTES / 2**30:.0f} GiB), set by "
                            f"{p['driver']}")
    if problems:
        raise ConfigError("the study is too large to run without 'allow_large: true':\n  - "
                          + "\n  - ".join(problems))
