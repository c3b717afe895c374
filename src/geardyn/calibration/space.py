"""The declared parameter space of the calibration (``calibration.parameters``).

Each parameter is either continuous — config keys (``paths``) all set to one value in
[``low``, ``high``], on a log scale with ``log: true`` — or categorical — named
``choices``, each a list of ``key.path=value`` overrides (as ``--set``).  A path element
that is an integer indexes a list (``dynamics.transmission_error.1.amplitude``: the
second harmonic, appended with zero amplitude where the config has fewer).  A point of
the space is a vector in the unit cube, one coordinate per parameter in declaration
order; a categorical coordinate u picks choice ⌊u n⌋.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Mapping, Sequence

from ..config import read_yaml, set_by_path, validate_config
from ..errors import ConfigError
from ..schema import declared_order


@dataclass(frozen=True)
class Parameter:
    name: str
    source: str
    paths: tuple[str, ...] = ()
    low: float = 0.0
    high: float = 0.0
    log: bool = False
    choices: tuple[tuple[str, tuple[str, ...]], ...] = ()

    @property
    def categorical(self) -> bool:
        return bool(self.choices)

    def value(self, u: float):
        """The parameter's value (a number, or a choice name) at unit coordinate u."""
        u = min(max(float(u), 0.0), 1.0)
        if self.categorical:
            return self.choices[min(int(u * len(self.choices)), len(self.choices) - 1)][0]
        if self.log:
            return float(math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low))))
        return float(self.low + u * (self.high - self.low))

    def coordinate(self, value) -> float:
        """The unit coordinate of a value (the centre of a choice's cell)."""
        if self.categorical:
            names = [c[0] for c in self.choices]
            return (names.index(value) + 0.5) / len(names)
        if self.log:
            return (math.log(value) - math.log(self.low)) / (math.log(self.high) - math.log(self.low))
        return (value - self.low) / (self.high - self.low)

    def overrides(self, value) -> list[str]:
        """``key.path=value`` overrides setting this parameter to ``value``."""
        if self.categorical:
            return list(dict(self.choices)[value])
        return [f"{p}={value!r}" for p in self.paths]


def parameters(config: Mapping) -> list[Parameter]:
    """The declared parameters of ``calibration.parameters``, in the schema's order
    (:func:`geardyn.schema.declared_order`: the design's columns do not depend on how the
    config file orders them)."""
    out = []
    declared = config["calibration"]["parameters"]
    for name in declared_order(declared, "calibration.parameters"):
        spec = declared[name]
        key = f"calibration.parameters.{name}"
        if bool(spec.get("choices")) == bool(spec.get("paths")):
            raise ConfigError(f"key '{key}': give either 'paths' (with low, high) or "
                              "'choices'; allowed: one of them")
        if spec.get("paths"):
            low, high = spec.get("low"), spec.get("high")
            if low is None or high is None or not low < high:
                raise ConfigError(f"key '{key}': low {low}, high {high}; allowed: numbers "
                                  "with low < high")
            if spec.get("log") and low <= 0:
                raise ConfigError(f"key '{key}.low': value {low} with log: true; allowed: > 0")
            out.append(Parameter(name, spec["source"], tuple(spec["paths"]), float(low),
                                 float(high), bool(spec.get("log", False))))
        else:
            choices = declared_order(spec["choices"], f"calibration.parameters.{name}.choices")
            out.append(Parameter(name, spec["source"], choices=tuple(
                (c, tuple(spec["choices"][c])) for c in choices)))
    return out


def _set_path(config: dict, assignment: str) -> None:
    """``set_by_path`` with integer path elements indexing lists (see module docstring)."""
    key, raw = assignment.split("=", 1)
    parts = key.strip().split(".")
    if not any(p.isdigit() for p in parts):
        set_by_path(config, assignment)
        return
    node = config
    for i, p in enumerate(parts[:-1]):
        nxt = parts[i + 1]
        if p.isdigit():
            k = int(p)
            while len(node) <= k:  # a missing harmonic: zero amplitude, the same model
                node.append({"amplitude": 0.0})
            node = node[k]
        else:
            node = node.setdefault(p, [] if nxt.isdigit() else {})
    last = parts[-1]
    value = read_yaml(raw, f"override {assignment!r}")
    if last.isdigit():
        node[int(last)] = value
    else:
        node[last] = value


def apply(config: Mapping, overrides: Sequence[str]) -> dict:
    """A validated copy of ``config`` with the overrides applied (one-line error naming
    the key if the result is not a valid config)."""
    out = copy.deepcopy(dict(config))
    for item in overrides:
        _set_path(out, item)
    return validate_config(out)


def point_overrides(params: Sequence[Parameter], unit: Sequence[float]) -> list[str]:
    """The overrides of the point with unit coordinates ``unit`` (categorical ones last,
    so a choice's own settings win)."""
    values = [p.value(u) for p, u in zip(params, unit)]
    cont = [o for p, v in zip(params, values) if not p.categorical for o in p.overrides(v)]
    cat = [o for p, v in zip(params, values) if p.categorical for o in p.overrides(v)]
    return cont + cat


def point_values(params: Sequence[Parameter], unit: Sequence[float]) -> dict:
    """Parameter name → value (number or choice name) of a unit point."""
    return {p.name: p.value(u) for p, u in zip(params, unit)}


def check_space(config: Mapping) -> None:
    """The calibration section is usable: its sweeps exist, its fits name figures of them,
    the calibrated fit is a fit, and every range end and every choice gives a valid config
    (one-line errors naming the key; run before any job)."""
    cal = config["calibration"]
    for s in cal["sweeps"]:
        if s not in config["sweeps"]:
            raise ConfigError(f"key 'calibration.sweeps': value {s!r} is not a sweep of the "
                              f"config; allowed: {', '.join(config['sweeps']) or 'none'}")
    figures = {config["sweeps"][s].get("figure", "") for s in cal["sweeps"]}
    for name, figs in cal["fits"].items():
        for f in figs:
            if f not in figures:
                raise ConfigError(f"key 'calibration.fits.{name}': value {f!r} has no sweep in "
                                  f"calibration.sweeps; allowed: {', '.join(sorted(figures))}")
    if cal["calibrated_fit"] not in cal["fits"]:
        raise ConfigError(f"key 'calibration.calibrated_fit': value {cal['calibrated_fit']!r}; "
                          f"allowed: {', '.join(cal['fits'])}")
    params = parameters(config)
    if all(p.categorical for p in params):
        raise ConfigError("key 'calibration.parameters': no continuous parameter; allowed: at "
                          "least one with paths, low and high (the refinement moves those)")
    for p in params:
        for v in ([c[0] for c in p.choices] if p.categorical else [p.low, p.high]):
            try:
                apply(config, p.overrides(v))
            except ConfigError as exc:
                why = " ".join(line.strip() for line in str(exc).splitlines())
                raise ConfigError(f"key 'calibration.parameters.{p.name}': value {v!r} gives "
                                  f"an invalid config ({why})") from None
