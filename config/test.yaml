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
