# The paper study at paper resolution (docs/model.md#paper-results): >= 1000 values per bifurcation
# panel and direction, 500 transient + 200 recorded mesh periods, 256 steps per period.
# Each sweep: 1 job of 8 continuation chains per direction (16 SIMD lanes); the chains are
# those of 8 chunks of one chain, so the data do not depend on that split (benchmarks/
# RESULTS.md, "Whole study": one job per sweep takes 14-19 % less time here than two of 4).
# Every key, its unit and default: src/geardyn/schemas/*.schema.yaml and config/README.md.
run: paper

solver:
  steps_per_period: 256
  transient_periods: 500
  recorded_periods: 200

# Fig. 9: bifurcation vs dimensionless speed, b_h = 40 µm, supports 10 µm, ζ = 0.05.
# Fig. 11: vs half backlash at Ω = 2.4. Fig. 13: vs μ0 at Ω = 2.4 for ζ = 0.05, 0.07, 0.09
# (the paper does not state Fig. 13's backlash: the default 40 µm is used).
sweeps:
  fig09a: &speed {parameter: omega, start: 0.5, stop: 3.5, points: 1000, chunks: 1, chains: 8,
                  overlap: 10, directions: [up, down], set: {friction_coefficient: 0.0},
                  figure: fig09, panel: a}
  fig09b: {<<: *speed, set: {friction_coefficient: 0.05}, panel: b}
  fig09c: {<<: *speed, set: {friction_coefficient: 0.09}, panel: c}
  fig11a: &backlash {parameter: half_backlash, start: 0.0, stop: 1.6e-5, points: 1000, chunks: 1,
                     chains: 8, overlap: 10, directions: [up, down],
                     set: {omega: 2.4, friction_coefficient: 0.0}, figure: fig11, panel: a}
  fig11b: {<<: *backlash, set: {omega: 2.4, friction_coefficient: 0.05}, panel: b}
  fig11c: {<<: *backlash, set: {omega: 2.4, friction_coefficient: 0.09}, panel: c}
  fig13a: &friction {parameter: friction_coefficient, start: 0.0, stop: 1.0, points: 1000,
                     chunks: 1, chains: 8, overlap: 10, directions: [up, down],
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

# The model-variant study (docs/model.md, friction models): 300 values per sweep and
# direction, 300 transient + 100 recorded periods, one record extension to 1000 periods.
model_variants: {points: 300}

# Two-parameter regime maps (target maps, not in all; docs/maps.md): 200 inner values per
# row and direction, 100 rows. Each row is the inner sweep at one outer value; the record
# extension is shortened to one step of 1000 periods.
maps:
  speed_friction: &map_speed
    inner: {parameter: omega, start: 0.5, stop: 3.5, points: 200, chunks: 2, overlap: 10}
    outer: {parameter: friction_coefficient, start: 0.0, stop: 0.1, points: 100, blocks: 10}
    extend_record: [1000]
  speed_friction_wide:
    <<: *map_speed
    outer: {parameter: friction_coefficient, start: 0.0, stop: 1.0, points: 100, blocks: 10}
  speed_backlash:
    <<: *map_speed
    outer: {parameter: half_backlash, start: 0.0, stop: 4.0e-5, points: 100, blocks: 10}
  friction_damping:
    inner: {parameter: friction_coefficient, start: 0.0, stop: 1.0, points: 200, chunks: 2,
            overlap: 10}
    outer: {parameter: mesh_damping_ratio, start: 0.02, stop: 0.12, points: 100, blocks: 10}
    set: {omega: 2.4}
    extend_record: [1000]

# Basins of attraction (target basins, not in all; docs/basins.md) at fig09b's settings
# (mu0 = 0.05), Omega = 0.95 and 1.9 where its up and down sweeps differ: 200 x 200 initial
# conditions of (X_sp, X_sp') around the static equilibrium and 4096 Sobol samples, 2000 +
# 200 periods each (one job per study; docs/basins.md states the cost).
basins:
  fig09b_095: &basin_paper
    set: {omega: 0.95, friction_coefficient: 0.05}
    x: {coordinate: x_sp, start: -60.0, stop: 60.0, points: 200}
    y: {coordinate: x_sp_velocity, start: -60.0, stop: 60.0, points: 200}
    samples: {points: 4096, seed: 1}
    transient_periods: 2000
    recorded_periods: 200
  fig09b_190:
    <<: *basin_paper
    set: {omega: 1.9, friction_coefficient: 0.05}

# The calibration (docs/calibration.md): a 32-point Sobol design on coarse sweeps (24
# values, 120 + 50 periods), Nelder-Mead from the best point of each fit on 48 values
# (10 evaluations); the declared space is the schema default (calibration.schema.yaml).
calibration:
  design_points: 32
  coarse: {points: 24, chunks: 3, overlap: 3, transient_periods: 120, recorded_periods: 50}
  fine: {points: 48, chunks: 3, overlap: 3, transient_periods: 150, recorded_periods: 60}
  refine: {starts: 1, max_evaluations: 10, initial_step: 0.1}
