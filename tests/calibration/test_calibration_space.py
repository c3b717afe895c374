"""The declared parameter space, its design and its checks (geardyn.calibration.space,
.design)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from geardyn.calibration.design import design, design_overrides
from geardyn.calibration.space import (Parameter, apply, check_space, parameters,
                                       point_overrides)
from geardyn.config import load_config
from geardyn.dynamics.trajectory import point
from geardyn.errors import ConfigError


@pytest.fixture(scope="module")
def config(repo):
    return load_config(repo / "config" / "test.yaml")


def test_continuous_and_log_values_map_the_unit_interval_onto_the_range():
    lin = Parameter("a", "", ("x",), 2.0, 6.0)
    log = Parameter("b", "", ("y",), 1.0e8, 1.0e10, log=True)
    # the ends and the middle: linear midpoint 4, geometric midpoint 1e9 (exact arithmetic)
    assert [lin.value(u) for u in (0.0, 0.5, 1.0)] == pytest.approx([2.0, 4.0, 6.0], rel=1e-15)
    assert log.value(0.5) == pytest.approx(1.0e9, rel=1e-12)
    for p, v in ((lin, 3.3), (log, 4.2e8)):
        assert p.value(p.coordinate(v)) == pytest.approx(v, rel=1e-12)


def test_a_categorical_coordinate_picks_the_choice_of_its_cell():
    cat = Parameter("m", "", choices=(("a", ()), ("b", ("k=1",)), ("c", ("k=2",))))
    # cells [0, 1/3), [1/3, 2/3), [2/3, 1]
    assert [cat.value(u) for u in (0.0, 0.33, 0.34, 0.99, 1.0)] == ["a", "a", "b", "c", "c"]
    assert cat.value(cat.coordinate("b")) == "b"


def test_choices_are_applied_after_the_continuous_parameters(config):
    params = parameters(config)
    ov = point_overrides(params, [0.5] * len(params))
    kinds = [any(o in p.overrides(p.value(0.5)) for p in params if p.categorical) for o in ov]
    assert kinds == sorted(kinds)  # False (continuous) before True (choices)


def test_an_indexed_path_appends_a_zero_harmonic_that_leaves_the_model_unchanged(config):
    two = apply(config, ["dynamics.transmission_error.1.amplitude=0.0"])
    assert [h["amplitude"] for h in two["dynamics"]["transmission_error"]] == [8.0e-6, 0.0]
    # a zero-amplitude second harmonic adds exactly zero to e(t): the same bits
    one_cfg = copy.deepcopy(config)
    _, a = point(one_cfg, {"omega": 2.0})
    _, b = point(two, {"omega": 2.0})
    np.testing.assert_array_equal(a.poincare, b.poincare)
    # and a non-zero one changes the response
    _, c = point(apply(config, ["dynamics.transmission_error.1.amplitude=3.0e-6"]), {"omega": 2.0})
    assert not np.array_equal(a.poincare, c.poincare)


def test_the_design_is_a_pure_function_of_the_seed(config):
    a, b = design(config), design(config)
    np.testing.assert_array_equal(a, b)
    assert a.shape == (config["calibration"]["design_points"], len(parameters(config)))
    assert np.all((a >= 0) & (a < 1))
    other = copy.deepcopy(config)
    other["calibration"]["seed"] = 1
    assert not np.array_equal(design(other), a)
    assert design_overrides(config, 2) == point_overrides(parameters(config), a[2])


@pytest.mark.parametrize("edit, key", [
    (lambda c: c["calibration"].update(sweeps=["fig09a", "nosuch"]), "calibration.sweeps"),
    (lambda c: c["calibration"]["fits"].update(bad=["fig13"]), "calibration.fits.bad"),
    (lambda c: c["calibration"].update(calibrated_fit="nosuch"), "calibration.calibrated_fit"),
    (lambda c: c["calibration"]["parameters"]["transmission_error_1"].update(low=2e-5),
     "calibration.parameters.transmission_error_1"),
    (lambda c: c["calibration"]["parameters"]["support_damping"].update(high=5.0),
     "calibration.parameters.support_damping"),
    (lambda c: c["calibration"]["parameters"]["mesh_damping_mass"]["choices"].update(
        bad=["dynamics.mesh_damping_mass=heavy"]), "calibration.parameters.mesh_damping_mass"),
    (lambda c: c["calibration"].update(
        parameters={"m": c["calibration"]["parameters"]["mesh_damping_mass"]}),
     "calibration.parameters"),
])
def test_an_unusable_calibration_section_is_a_one_line_error_naming_the_key(config, edit, key):
    bad = copy.deepcopy(config)
    edit(bad)
    with pytest.raises(ConfigError) as exc:
        check_space(bad)
    message = str(exc.value)
    assert f"'{key}" in message and "\n" not in message


def test_the_paper_config_space_is_usable(repo):
    paper = load_config(repo / "config" / "config.yaml")
    check_space(paper)
    names = [p.name for p in parameters(paper)]
    assert {"transmission_error_1", "transmission_error_2", "support_stiffness",
            "support_damping", "bore_ratio", "mesh_damping_mass", "friction_model"} == set(names)
    assert all(p.source for p in parameters(paper))  # every range says where it comes from
    assert not math.isnan(parameters(paper)[0].value(0.5))
