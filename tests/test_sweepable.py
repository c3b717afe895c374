"""The registry of sweepable parameters (geardyn.sweepable) is the one list: the schema's
scalars, the model's ``with_scalar`` and the config keys all agree with it."""

import pytest
import yaml

from geardyn.config import load_config, schema_dir
from geardyn.dynamics.parameters import GearModel
from geardyn.sweepable import PARAMETERS


def _scalars():
    schema = yaml.safe_load((schema_dir() / "sweeps.schema.yaml").read_text(encoding="utf-8"))
    return schema["$defs"]["scalars"]["properties"], schema["$defs"]["sweep"]["properties"]


def test_schema_lists_the_registry_with_its_units():
    scalars, sweep = _scalars()
    assert set(scalars) == set(PARAMETERS)
    assert {k: v["unit"] for k, v in scalars.items()} == {k: p.unit for k, p in PARAMETERS.items()}
    if "enum" in sweep["parameter"]:
        assert set(sweep["parameter"]["enum"]) == set(PARAMETERS)


def _get(config, dotted):
    node = config
    for part in dotted.replace("[0]", ".0").split("."):
        node = node[int(part)] if part.isdigit() else node[part]
    return node


@pytest.mark.parametrize("name", sorted(PARAMETERS))
def test_a_scalar_equals_setting_its_config_key(name):
    """with_scalar(name, v) gives the model of the config with config_key = v."""
    p = PARAMETERS[name]
    config = load_config(None, ["dynamics.mesh_stiffness.source=rectangular",
                                "dynamics.load_sharing=linear"])
    value = 1.5 * _get(config, p.config_key) if _get(config, p.config_key) else 0.03
    set_key = p.config_key.replace("[0]", "")
    if "[0]" in p.config_key:
        items = [dict(config["dynamics"]["transmission_error"][0], amplitude=value)]
        edited = load_config(None, ["dynamics.mesh_stiffness.source=rectangular",
                                    "dynamics.load_sharing=linear",
                                    f"dynamics.transmission_error={items!r}"])
    else:
        edited = load_config(None, ["dynamics.mesh_stiffness.source=rectangular",
                                    "dynamics.load_sharing=linear", f"{set_key}={value!r}"])
    # exact: both paths apply the same SI → dimensionless formula to the same value
    assert GearModel.from_config(config).with_scalar(name, value) == GearModel.from_config(edited)


def test_display_of_a_value():
    # the paper's Fig. 11 writes b_h in µm
    assert PARAMETERS["half_backlash"].display(4.0e-5) == "40 µm"
    assert PARAMETERS["half_backlash"].ascii_unit == "um"
