"""Compile the package's numba functions into numba's cache before any job needs them.

A job whose kernel is not in the cache compiles it on first call (≈ 320 CPU-s for all of
them on a 2 GHz Zen 1 core), and two jobs started together each compile the same
function, since neither finds the other's entry until it is written.
:func:`compile_kernels` makes every cache entry a study uses by running each compiled
path once on a two-period problem, through the same calls the jobs make (so the argument
types, hence the cache keys, are theirs).  The functions split into two ``PARTS`` of
similar compile cost, so two processes fill the cache in less time than one.
"""

from __future__ import annotations

import dataclasses

import numpy as np

PARTS = ("simd", "scalar")
"""``simd``: the SIMD lane drivers (≈ 220 CPU-s from an empty cache, beside the other part);
``scalar``: the scalar time loops of eq. (37) and of the friction-model variants, the
continuation map and the analysis loops (≈ 240 CPU-s)."""


def _model():
    """A small eq. (37) model of the schema defaults, with no upstream dataset, and its
    ``solver`` section on a coarse grid (the grid size is not part of any cache key)."""
    from .config import load_config
    from .dynamics.parameters import GearModel

    config = load_config(overrides=["dynamics.mesh_stiffness.source=rectangular",
                                    "dynamics.load_sharing=linear", "friction.model=coulomb"])
    return GearModel.from_config(config), {**config["solver"], "steps_per_period": 32}


def _integrate(models, solver, *, simd, threads):
    from .dynamics.simulate import Integrator

    integrator = Integrator({**solver, "batch_threads": threads}, simd=simd)
    initial = np.zeros((len(models), 10))
    integrator.run(models, initial, 1, 1, record_trajectory=True, lyapunov=True)


def compile_kernels(part: str) -> list[str]:
    """Run every compiled function of ``part`` (one of ``PARTS``) once, so that numba
    compiles and caches it (or loads it, if cached); returns what was run."""
    if part not in PARTS:
        raise ValueError(f"part {part!r}: allowed: {', '.join(PARTS)}")
    model, solver = _model()
    pair = [model, model.with_scalar("omega", 1.1 * model.omega)]
    if part == "simd":
        _integrate(pair, solver, simd=True, threads=1)
        _integrate(pair, solver, simd=True, threads=2)
        return ["kernel.integrate_simd_block", "kernel.integrate_simd_parallel"]
    _integrate(pair[:1], solver, simd=False, threads=1)
    _integrate(pair, solver, simd=False, threads=2)
    done = ["kernel.integrate_block", "kernel.integrate_parallel"]
    variant = [dataclasses.replace(m, friction_sliding="dynamic") for m in pair]
    _integrate(variant[:1], solver, simd=False, threads=1)
    _integrate(variant, solver, simd=False, threads=2)
    done += ["variants.integrate_block", "variants.integrate_parallel"]
    from .continuation.gear import GearPoincareMap

    GearPoincareMap(model, "omega", solver)(np.zeros(6), model.omega)
    done.append("continuation.gear.poincare_monodromy")
    from .analysis.indicators import analyse_poincare

    points = np.random.default_rng(0).standard_normal((64, 6))
    analyse_poincare(points, lle=0.01)
    analyse_poincare(points, lle=0.01, decide_only=True)
    done.append("analysis indicators (period, distinct points, 0-1 test)")
    return done
