"""The public Python interface of geardyn: the study's stages as functions.

Every function takes a config — ``None`` (the schema defaults), a path to a study YAML
file, or a mapping (validated here, defaults filled) — and config values as keyword
arguments, dotted keys written with ``__`` (``dynamics__omega=2.0``, as the CLI's
``--set dynamics.omega=2.0``).  Datasets come back in the layout of the files the
workflow writes, as :func:`geardyn.io.read_dataset` returns them; the CLI commands and
the workflow's stage entry points run the same code, so their results are the same bits.

>>> import geardyn as gd
>>> k = gd.mesh_stiffness("config/test.yaml")                        # doctest: +SKIP
>>> ds = gd.sweep("config/test.yaml", "fig09b", mesh_stiffness=k)     # doctest: +SKIP
>>> gd.orbit("config/test.yaml", dynamics__omega=1.0).stable          # doctest: +SKIP

The first call of a function that integrates compiles the numba kernels unless their
cache is current (minutes, once per machine; :func:`compile` does it ahead, and a notice
on stderr says so).  docs/api.md lists the functions with examples.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from .commands import named_entry, upstream_datasets

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["Orbit", "compile", "continuation", "fractal_backlash", "friction_table",
           "load_config", "mesh_stiffness", "orbit", "plot_bifurcation", "plot_map", "point",
           "regime_map", "sweep", "trajectory"]


# ---- configs ---------------------------------------------------------------------------
def _assignments(values: Mapping[str, Any]) -> list[str]:
    import json

    return [f"{key.replace('__', '.')}={json.dumps(value)}" for key, value in values.items()]


def load_config(config: str | Path | Mapping | None = None, overrides: Iterable[str] = (),
                **values) -> dict:
    """A validated study config (defaults filled): ``config`` a YAML path, a mapping or
    None (the schema defaults); then ``overrides`` (``"key.path=value"`` strings, the
    CLI's ``--set``) and ``values`` (``dynamics__omega=2.0``).  Invalid input raises
    :class:`geardyn.errors.ConfigError` naming the key, the value and what is allowed."""
    from .config import load_config as _load

    assignments = list(overrides) + _assignments(values)
    if isinstance(config, Mapping):   # load_config copies it: the caller's stays as it is
        return _load(None, assignments, updates=config)
    return _load(config, assignments)


def _study(config, values) -> dict:
    return load_config(config, **values)


def _upstream(stage, config, mesh_stiffness=None, friction_table=None) -> dict:
    """The upstream datasets ``stage`` reads for ``config``: those given, else computed."""
    given = {"mesh_stiffness": mesh_stiffness, "friction_table": friction_table}
    return upstream_datasets(stage, config, {k: v for k, v in given.items() if v is not None})


def _notice_compile() -> None:
    """One line on stderr before a first integration of this process that may compile."""
    global _NOTICED
    if not _NOTICED:
        _NOTICED = True
        print("geardyn: integrating; the first call compiles the numba kernels unless their "
              "cache is current (minutes, once per machine; geardyn.compile() does it ahead)",
              file=sys.stderr)


_NOTICED = False


# ---- upstream stages -----------------------------------------------------------------
def mesh_stiffness(config=None, **values) -> xr.Dataset:
    """The mesh-stiffness dataset (LTCA, Ishikawa, ISO 6336-1; docs/stiffness.md)."""
    from .stiffness.stage import STAGE

    return STAGE.run(STAGE.config(_study(config, values)), {}, {})["mesh_stiffness"]


def friction_table(config=None, **values) -> xr.Dataset:
    """The EHL friction table (docs/friction.md)."""
    from .friction.stage import STAGE

    return STAGE.run(STAGE.config(_study(config, values)), {}, {})["friction_table"]


def fractal_backlash(config=None, **values) -> xr.Dataset:
    """The fractal (W–M) half backlash per fractal dimension (docs/backlash.md)."""
    from .backlash.stage import FRACTAL_BACKLASH as STAGE

    return STAGE.run(STAGE.config(_study(config, values)), {}, {})["fractal_backlash"]


# ---- the dynamics ----------------------------------------------------------------------
def point(config=None, *, mesh_stiffness=None, friction_table=None, **values) -> dict:
    """One parameter point from the static equilibrium: the response summary and its
    regime indicators (the ``geardyn point --json`` payload)."""
    from .analysis.indicators import AnalysisSettings
    from .analysis.record_extension import analyse_point
    from .dynamics.stage import SWEEP_CHUNK
    from .dynamics.trajectory import point as integrate, point_summary

    study = _study(config, values)
    up = _upstream(SWEEP_CHUNK, study, mesh_stiffness, friction_table)
    _notice_compile()
    model, res = integrate(study, mesh_stiffness=up.get("mesh_stiffness"),
                           friction_table=up.get("friction_table"))
    out = point_summary(model, res)
    ind, periods = analyse_point(model, res, study["solver"],
                                 AnalysisSettings.from_mapping(study.get("analysis")))
    out.update(ind.as_json())
    out["n_poincare_distinct"] = ind.n_distinct
    out["record_periods"] = periods
    return out


def sweep(config=None, name: str | None = None, *, parameter: str | None = None,
          values: Sequence[float] | None = None, directions: Sequence[str] = ("up", "down"),
          fixed: Mapping[str, float] | None = None, chunks: Iterable[int] | None = None,
          of: int | None = None, out: str | Path | None = None, mesh_stiffness=None,
          friction_table=None, **config_values) -> xr.Dataset:
    """The bifurcation dataset of sweep ``name`` of the config, or of an ad-hoc sweep of
    ``parameter`` over evenly spaced ``values`` (start, stop, points) with ``fixed``
    scalars: integrated chunk by chunk with continuation, analysed (record extension
    included) and assembled as the workflow does (``datasets/bifurcation_<name>.nc``).
    ``chunks``/``of``: only those chunks of ``of`` (default: every chunk of the sweep);
    ``out``: also write the dataset there, with its title and provenance."""
    from .analysis.stage import ANALYSE_CHUNK, ASSEMBLE_SWEEP
    from .dynamics.chunks import chunk_range
    from .dynamics.stage import SWEEP_CHUNK
    from .errors import ConfigError

    if (name is None) == (parameter is None):
        raise ConfigError("sweep: give a sweep name of the config or a parameter with values; "
                          "allowed: one of them")
    extra = {}
    if parameter is not None:
        if values is None or len(values) != 3:
            raise ConfigError(f"sweep {parameter}: values {values!r}; allowed: (start, stop, "
                              "points)")
        name = f"{parameter}_sweep"
        start, stop, points = values
        extra = {f"sweeps__{name}": {"parameter": parameter, "start": float(start),
                                     "stop": float(stop), "points": int(points),
                                     "directions": list(directions), "set": dict(fixed or {}),
                                     "figure": "fig09", "panel": "z"}}
    study = _study(config, {**config_values, **extra})
    spec = named_entry(study, "sweeps", name, "sweep")
    n = of or spec["chunks"]
    ks = list(chunks) if chunks is not None else list(range(n))
    up = _upstream(SWEEP_CHUNK, study, mesh_stiffness, friction_table)
    _notice_compile()
    pieces, indicators = [], []
    for k in ks:   # as the workflow: sweep_chunk, analyse_chunk per chunk, then assemble
        c = SWEEP_CHUNK.run(SWEEP_CHUNK.config(study, sweep=name), up, {}, sweep=name,
                            chunk=k, chunks=n)["chunk"]
        pieces.append(c)
        indicators.append(ANALYSE_CHUNK.run(ANALYSE_CHUNK.config(study, sweep=name),
                                            {**up, "chunk": c}, {}, sweep=name,
                                            chunk=f"{k:03d}")["indicators"])
    return ASSEMBLE_SWEEP.run(ASSEMBLE_SWEEP.config(study, sweep=name),
                              {"chunks": pieces, "indicators": indicators},
                              {"bifurcation": out} if out else {}, sweep=name,
                              first_value=chunk_range(spec["points"], n, ks[0])[0])["bifurcation"]


def trajectory(config=None, case: str | None = None, *, mesh_stiffness=None,
               friction_table=None, **values) -> xr.Dataset:
    """The time history of case ``case`` of the config, or of the config's own parameter
    values (``case=None``; ``dynamics__omega=...``), as ``datasets/trajectory_<case>.nc``."""
    from .dynamics.stage import TRAJECTORY

    if case is None:   # the config's own values, as an unplaced case
        case = "point"
        values = {**values, "cases__point": {"set": {}, "figure": "fig10", "panel": "z"}}
    study = _study(config, values)
    named_entry(study, "cases", case, "case")
    up = _upstream(TRAJECTORY, study, mesh_stiffness, friction_table)
    _notice_compile()
    return TRAJECTORY.run(TRAJECTORY.config(study, case=case), up, {}, case=case)["trajectory"]


@dataclass(frozen=True)
class Orbit:
    """A periodic orbit of the Poincaré map at the config's Ω: the point (coupled states,
    dimensionless), its period (``minimal_period`` divides ``period``), the Floquet
    multipliers (complex), stability and the Newton convergence."""

    omega: float
    period: int
    minimal_period: int
    poincare: dict
    multipliers: tuple
    stable: bool
    newton_iterations: int
    residual: float

    def as_json(self) -> dict:
        """The ``geardyn orbit --json`` payload (multipliers as [real, imaginary])."""
        return {"omega": self.omega, "period": self.period,
                "minimal_period": self.minimal_period, "poincare": dict(self.poincare),
                "multipliers": [[m.real, m.imag] for m in self.multipliers],
                "multiplier_moduli": [abs(m) for m in self.multipliers],
                "stable": self.stable, "newton_iterations": self.newton_iterations,
                "residual": self.residual}


def orbit(config=None, period: int = 1, *, mesh_stiffness=None, friction_table=None,
          **values) -> Orbit:
    """The attracting period-``period`` orbit at the config's parameter values, converged
    by shooting on the Poincaré map, with its Floquet multipliers (docs/continuation.md)."""
    import numpy as np

    from .continuation.gear import GearPoincareMap
    from .continuation.stage import CONTINUATION
    from .continuation.sweep import COUPLED_NAMES, attracting_orbit
    from .dynamics.parameters import GearModel

    study = _study(config, values)
    up = _upstream(CONTINUATION, study, mesh_stiffness, friction_table)
    _notice_compile()
    model = GearModel.from_config(study, up.get("mesh_stiffness"), up.get("friction_table"))
    pmap = GearPoincareMap(model, "omega", study["solver"])
    found = attracting_orbit(pmap, model.omega, int(study["solver"]["transient_periods"]), period)
    # the smallest n dividing N with Pⁿ(x) = x (a period-1 orbit is also a period-2 one)
    minimal = next(n for n in range(1, period + 1) if period % n == 0 and np.max(np.abs(
        pmap(found.point, model.omega, n)[0] - found.point)) <= 1e-8 * (1 + np.max(np.abs(
            found.point))))
    return Orbit(float(model.omega), int(period), int(minimal),
                 dict(zip(COUPLED_NAMES, found.point.tolist())),
                 tuple(complex(m) for m in found.multipliers), bool(found.stable),
                 int(found.iterations), float(found.residual))


def continuation(config=None, name: str | None = None, *, max_period: int = 2,
                 mesh_stiffness=None, friction_table=None, **values) -> xr.Dataset:
    """The continued periodic orbits of sweep ``name`` (branches, multipliers,
    bifurcation points), as ``datasets/continuation_<name>.nc``."""
    from .continuation.stage import CONTINUATION

    study = _study(config, values)
    up = _upstream(CONTINUATION, study, mesh_stiffness, friction_table)
    _notice_compile()
    return CONTINUATION.run(CONTINUATION.config(study, sweep=name), up, {}, sweep=name,
                            max_period=max_period)["continuation"]


def regime_map(config=None, name: str | None = None, *, mesh_stiffness=None,
               friction_table=None, **values) -> xr.Dataset:
    """The two-parameter regime map ``name`` of the config (every tile integrated and
    labelled, then assembled), as ``datasets/map_<name>.nc``."""
    from .maps.grid import tiles
    from .maps.stage import ASSEMBLE_MAP, MAP_TILE

    study = _study(config, values)
    up = _upstream(MAP_TILE, study, mesh_stiffness, friction_table)
    _notice_compile()
    parts = [MAP_TILE.run(MAP_TILE.config(study, map=name), up, {}, map=name, block=b,
                          chunk=c)["tile"] for b, c in tiles(study["maps"][name])]
    return ASSEMBLE_MAP.run(ASSEMBLE_MAP.config(study, map=name), {"tiles": parts}, {},
                            map=name)["map"]


# ---- figures and the cache -------------------------------------------------------------
def plot_bifurcation(ds: xr.Dataset, ax=None, continuation: xr.Dataset | None = None):
    """Draw any bifurcation dataset (returned here, read by :func:`geardyn.io.read_dataset`
    or opened by plain ``xarray.open_dataset``) on ``ax`` (a new figure if None); returns
    the axes."""
    import matplotlib.pyplot as plt

    from .io import decoded
    from .plotting.bifurcation import plot_bifurcation_axes

    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 3.5))
    handles = plot_bifurcation_axes(ax, decoded(ds), None if continuation is None
                                    else decoded(continuation))
    ax.legend(handles=handles, fontsize="x-small", loc="best")
    return ax


def plot_map(ds: xr.Dataset, paths: Iterable[str | Path], sweeps: Sequence[Mapping] = ()):
    """The figure of a regime map (regimes per direction, λ1, hysteresis) into ``paths``
    (e.g. ``["map.png"]``); ``sweeps``: lines of one-parameter sweeps to draw on it."""
    from .io import decoded
    from .plotting.maps import plot_map as draw

    draw(decoded(ds), list(sweeps), None, [str(p) for p in paths])


def compile(parts: Sequence[str] | None = None) -> list[str]:
    """Compile (or load from the cache) every numba kernel the study uses, so that no
    later call compiles; returns what was compiled or loaded.  ``parts``: of
    :data:`geardyn.precompile.PARTS` (default all)."""
    from .precompile import PARTS, compile_kernels

    return [name for part in (parts or PARTS) for name in compile_kernels(part)]
