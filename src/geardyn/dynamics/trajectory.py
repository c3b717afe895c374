"""Single parameter points and the time histories of the cases (the ``trajectory`` stage,
``geardyn point``): one integration from the static equilibrium, resampled uniformly."""

from __future__ import annotations

from typing import Mapping

import numpy as np
import xarray as xr

from . import outputs
from ..jobs import open_inputs, write_output
from .parameters import STATE_LONG_NAMES, STATE_NAMES, GearModel
from .slices import solver_settings
from .sweep import _scale_attrs, _summaries


def point(config: Mapping, scalars: Mapping[str, float] | None = None, mesh_stiffness=None,
          record_trajectory: bool = False, friction_table=None):
    """Integrate one parameter point from the static equilibrium; returns (model, result)."""
    model = GearModel.from_config(config, mesh_stiffness, friction_table).with_scalars(
        scalars or {})
    from .simulate import Integrator

    solver = config["solver"]
    integ = Integrator(solver)
    res = integ.run([model], model.static_equilibrium()[None], solver["transient_periods"],
                    solver["recorded_periods"], record_trajectory,
                    lyapunov=bool(solver.get("lyapunov", True)))
    return model, res


def point_summary(model: GearModel, res) -> dict:
    """Scalar summary of a single point (the ``geardyn point --json`` payload)."""
    s = {k: float(v[0]) for k, v in _summaries(res.stats).items()}
    s.update({"omega": model.omega, "status": int(res.status[0]), "lle": float(res.lle[0]),
              "pinion_speed_rpm": model.pinion_speed_rpm()})
    return s


def parameter_label(model: GearModel) -> str:
    """Short label of a case's scalar parameters, e.g. 'Ω = 1.79, μ0 = 0.05, b_h = 40 µm'."""
    return (f"Ω = {model.omega:.2f}, μ0 = {model.friction_coefficient:.2f}, "
            f"b_h = {model.half_backlash * model.displacement_scale * 1e6:.0f} µm, "
            f"ζ = {model.mesh_damping_ratio:.2f}")


def trajectory_dataset(model: GearModel, res, case: str, samples_per_period: int = 64) -> xr.Dataset:
    """Uniformly resampled time history of one case (cubic spline on the step grid)."""
    from scipy.interpolate import CubicSpline

    grid = res.grid
    n_steps = grid.size - 1
    traj, force = res.trajectory[0], res.force[0]
    n_rec = (traj.shape[0] - 1) // n_steps
    t_grid = (np.arange(n_rec)[:, None] + grid[None, :-1]).ravel()
    t_grid = np.append(t_grid, n_rec)
    t = np.arange(n_rec * samples_per_period) / samples_per_period
    ds = xr.Dataset(coords={
        # not named "time": it is dimensionless (t/T_m), not a CF time axis
        "mesh_time": ("mesh_time", t, {"long_name": "time in mesh periods (t/T_m) from the "
                                                    "first recorded period", "units": "1"}),
        "period": ("period", np.arange(n_rec, dtype=np.int32),
                   {"long_name": "recorded mesh period", "units": "1"}),
        "state": ("state", list(STATE_NAMES), {"long_name": "state variable of eq. (37)"}),
    })
    for k, name in enumerate(STATE_NAMES):
        ds[name] = ("mesh_time", CubicSpline(t_grid, traj[:, k])(t),
                    {"long_name": STATE_LONG_NAMES[k], "units": "1"})
    ds["mesh_force"] = ("mesh_time", CubicSpline(t_grid, force)(t),
                        {"long_name": "dimensionless mesh force F_N/(K_m b_c) (eq. (4))",
                         "units": "1"})
    ds["poincare"] = (("period", "state"), res.poincare[0],
                      {"long_name": "Poincare section (phase 0) of the states", "units": "1"})
    ds["status"] = ((), np.int8(res.status[0]),
                    {"long_name": "integration status", "units": "1",
                     "flag_values": np.array([0, 1, 2], dtype=np.int8),
                     "flag_meanings": outputs.STATUS_MEANINGS})
    ds.attrs.update({"case": case, "omega": model.omega,
                     "parameter_label": parameter_label(model), **_scale_attrs(model),
                     "samples_per_period": samples_per_period})
    return ds


def run_trajectory(config, inputs, outputs, *, case, log=None, **_):
    """Entry point of the ``trajectory`` stage: integrate one case from the static
    equilibrium and keep its time history."""
    stiffness, friction = open_inputs(inputs, "mesh_stiffness", "friction_table")
    model, res = point(config, config["case"]["set"], stiffness, record_trajectory=True,
                       friction_table=friction)
    ds = trajectory_dataset(model, res, case)
    write_output("trajectory", ds, outputs, config=config, solver=solver_settings(config),
                 case=case)
    return {"trajectory": ds}
