"""The space-filling design: a scrambled Sobol sequence (scipy.stats.qmc), seeded, so
every design point is a pure function of the config (the workflow knows them at parse
time: one job per point)."""

from __future__ import annotations

import warnings
from typing import Mapping

import numpy as np
from scipy.stats import qmc

from .space import parameters, point_overrides


def design(config: Mapping) -> np.ndarray:
    """Unit coordinates of the design points, shape (calibration.design_points, parameters)."""
    cal = config["calibration"]
    sobol = qmc.Sobol(d=len(parameters(config)), scramble=True, seed=cal["seed"])
    with warnings.catch_warnings():  # a count that is not a power of 2 is allowed
        warnings.simplefilter("ignore", UserWarning)
        return sobol.random(cal["design_points"])


def design_overrides(config: Mapping, point: int) -> list[str]:
    """The config overrides of design point ``point``."""
    return point_overrides(parameters(config), design(config)[point])
