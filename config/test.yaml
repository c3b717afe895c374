# The same study as config.yaml, tiny, for CI: 12 values per panel, 2 chunks of 2 chains,
# short records.
# Every key, its unit and default: src/geardyn/schemas/*.schema.yaml and config/README.md.
run: test

solver:
  steps_per_period: 128
  transient_periods: 60
  recorded_periods: 24

# Record extension of values whose indicators disagree (docs/analysis.md#record-extension),
# kept short.
analysis:
  extend_record: [120]

# Fig. 9: bifurcation vs dimensionless speed, b_h = 40 µm, supports 10 µm, ζ = 0.05.
# Fig. 11: vs half backlash at Ω = 2.4. Fig. 13: vs μ0 at Ω = 2.4 for ζ = 0.05, 0.07, 0.09
# (the paper does not state Fig. 13's backlash: the default 40 µm is used).
sweeps:
  fig09a: &speed {parameter: omega, start: 0.5, stop: 3.5, points: 12, chunks: 2, chains: 2,
                  overlap: 2, directions: [up, down], set: {friction_coefficient: 0.0},
                  figure: fig09, panel: a}
  fig09b: {<<: *speed, set: {friction_coefficient: 0.05}, panel: b}
  fig09c: {<<: *speed, set: {friction_coefficient: 0.09}, panel: c}
  fig11a: &backlash {parameter: half_backlash, start: 0.0, stop: 1.6e-5, points: 12, chunks: 2,
                     chains: 2, overlap: 2, directions: [up, down],
                     set: {omega: 2.4, friction_coefficient: 0.0}, figure: fig11, panel: a}
  fig11b: {<<: *backlash, set: {omega: 2.4, friction_coefficient: 0.05}, panel: b}
  fig11c: {<<: *backlash, set: {omega: 2.4, friction_coefficient: 0.09}, panel: c}
  fig13a: &friction {parameter: friction_coefficient, start: 0.0, stop: 1.0, points: 12,
                     chunks: 2, chains: 2, overlap: 2, directions: [up, down],
                     set: {omega: 2.4, mesh_damping_ratio: 0.05}, figure: fig13, panel: a}
  fig13b: {<<: *friction, set: {omega: 2.4, mesh_damping_ratio: 0.07}, panel: b}
  fig13c: {<<: *friction, set: {omega: 2.4, mesh_damping_ratio: 0.09}, panel: c}

# Panel figures (phase portrait, Poincaré map, time history, spectrum) at the paper's values.
cases:
  fig10a: {set: {omega: 1.00, friction_coefficient: 0.05}, figure: fig10, panel: a}
  fig10b: {set: {omega: 1.79, friction_coefficient: 0.05}, figure: fig10, panel: b}
  fig10c: {set: {omega: 1.96, friction_coefficient: 0.05}, figure: fig10, panel: c}
  fig10d: {set: {omega: 2.00, friction_coefficient: 0.05}, figure: fig10, panel: d}
  fig10e: {set: {omega: 2.61, friction_coefficient: 0.05}, figure: fig10, panel: e}
  fig10f: {set: {omega: 2.82, friction_coefficient: 0.05}, figure: fig10, panel: f}
  fig12a: {set: {omega: 2.4, half_backlash: 2.0e-6, friction_coefficient: 0.0}, figure: fig12, panel: a}
  fig12b: {set: {omega: 2.4, half_backlash: 1.1e-5, friction_coefficient: 0.0}, figure: fig12, panel: b}
  fig12c: {set: {omega: 2.4, half_backlash: 1.6e-5, friction_coefficient: 0.0}, figure: fig12, panel: c}
  fig14a: {set: {omega: 2.4, friction_coefficient: 0.46, mesh_damping_ratio: 0.05}, figure: fig14, panel: a}
  fig14b: {set: {omega: 2.4, friction_coefficient: 0.66, mesh_damping_ratio: 0.05}, figure: fig14, panel: b}
  fig14c: {set: {omega: 2.4, friction_coefficient: 0.69, mesh_damping_ratio: 0.05}, figure: fig14, panel: c}

# A small friction table and Fig. 6 curves (the paper resolution is the schema default).
friction:
  table:
    entrainment_speed: [1.0, 3.0, 10.0]
    load_per_width: [50000.0, 150000.0]
    radius_points: 2
    path_points: 41
  fig06:
    slide_roll_points: 21

# The model-variant study (docs/model.md, friction models), tiny.
model_variants: {points: 8, transient_periods: 60, recorded_periods: 24, extend_record: [120]}

# Two-parameter regime maps (docs/maps.md), tiny: 12 speeds x 4 friction coefficients.
maps:
  speed_friction:
    inner: {parameter: omega, start: 0.5, stop: 3.5, points: 12, chunks: 2, overlap: 2, chains: 2}
    outer: {parameter: friction_coefficient, start: 0.0, stop: 0.09, points: 4, blocks: 2}
    extend_record: [96]

# Basins of attraction (docs/basins.md), tiny: 16 x 16 initial conditions and 64 Sobol samples
# at Omega = 0.95 of fig09b, where its up and down sweeps end on different attractors.
basins:
  fig09b_095:
    set: {omega: 0.95, friction_coefficient: 0.05}
    x: {coordinate: x_sp, start: -60.0, stop: 60.0, points: 16}
    y: {coordinate: x_sp_velocity, start: -60.0, stop: 60.0, points: 16}
    samples: {points: 64, seed: 1}
    transient_periods: 2000
    recorded_periods: 64
    entropy_box: 4

# The calibration (docs/calibration.md), tiny: three parameters, 6 design points, three sweeps.
calibration:
  design_points: 6
  sweeps: [fig09a, fig09b, fig11a]
  coarse: {points: 8, chunks: 2, overlap: 2, transient_periods: 40, recorded_periods: 24}
  fine: {points: 10, chunks: 2, overlap: 2, transient_periods: 40, recorded_periods: 24}
  fits: {fig09: [fig09], all: [fig09, fig11]}
  refine: {starts: 1, max_evaluations: 3, initial_step: 0.2}
  parameters:
    transmission_error_1:
      paths: [dynamics.transmission_error.0.amplitude]
      low: 6.0e-6
      high: 1.0e-5
      source: "a narrow part of the paper config's range (the test keeps the calibration tiny)"
    support_damping:
      paths: [dynamics.supports.pinion.damping_ratio_y, dynamics.supports.gear.damping_ratio_y]
      low: 0.03
      high: 0.08
      source: "a narrow part of the paper config's range"
    mesh_damping_mass:
      choices: {equivalent: [dynamics.mesh_damping_mass=equivalent], translational: [dynamics.mesh_damping_mass=translational]}
      source: "the two readings of eq. (5)"

# The friction-gain measurement (docs/model.md#friction-gain), tiny: two gains.
accounting:
  friction_gain: {gains: [1.0, 4.0]}
