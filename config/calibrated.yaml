# The calibrated study: fit 'fig09' of the calibration (figures fig09; seed 0; score 2.74434, default 3.70751).
# Written by `snakemake calibration` (docs/calibration.md); overrides applied:
#   dynamics.transmission_error.0.amplitude=8.08897149860859e-06
#   dynamics.transmission_error.1.amplitude=1.5315535366535186e-06
#   dynamics.supports.pinion.stiffness_x=125586911.69075927
#   dynamics.supports.pinion.stiffness_y=125586911.69075927
#   dynamics.supports.gear.stiffness_x=125586911.69075927
#   dynamics.supports.gear.stiffness_y=125586911.69075927
#   dynamics.supports.pinion.damping_ratio_x=0.07536569379270076
#   dynamics.supports.pinion.damping_ratio_y=0.07536569379270076
#   dynamics.supports.gear.damping_ratio_x=0.07536569379270076
#   dynamics.supports.gear.damping_ratio_y=0.07536569379270076
#   gear.bore_ratio=0.5833715375512838
#   dynamics.mesh_damping_mass=translational
#   friction.sliding=rigid
#   dynamics.support_axis_angle=0.0
run: calibrated
solver:
  steps_per_period: 256
  transient_periods: 500
  recorded_periods: 200
  locate_crossings: true
  divergence_bound: 100000.0
  lyapunov: true
  batch_threads: 1
sweeps:
  fig09a:
    parameter: omega
    start: 0.5
    stop: 3.5
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      friction_coefficient: 0.0
    figure: fig09
    panel: a
  fig09b:
    parameter: omega
    start: 0.5
    stop: 3.5
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      friction_coefficient: 0.05
    figure: fig09
    panel: b
  fig09c:
    parameter: omega
    start: 0.5
    stop: 3.5
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      friction_coefficient: 0.09
    figure: fig09
    panel: c
  fig11a:
    parameter: half_backlash
    start: 0.0
    stop: 1.6e-05
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      friction_coefficient: 0.0
    figure: fig11
    panel: a
  fig11b:
    parameter: half_backlash
    start: 0.0
    stop: 1.6e-05
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      friction_coefficient: 0.05
    figure: fig11
    panel: b
  fig11c:
    parameter: half_backlash
    start: 0.0
    stop: 1.6e-05
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      friction_coefficient: 0.09
    figure: fig11
    panel: c
  fig13a:
    parameter: friction_coefficient
    start: 0.0
    stop: 1.0
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      mesh_damping_ratio: 0.05
    figure: fig13
    panel: a
  fig13b:
    parameter: friction_coefficient
    start: 0.0
    stop: 1.0
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      mesh_damping_ratio: 0.07
    figure: fig13
    panel: b
  fig13c:
    parameter: friction_coefficient
    start: 0.0
    stop: 1.0
    points: 1000
    chunks: 1
    chains: 8
    overlap: 10
    directions:
    - up
    - down
    set:
      omega: 2.4
      mesh_damping_ratio: 0.09
    figure: fig13
    panel: c
cases:
  fig10a:
    set:
      omega: 1.0
      friction_coefficient: 0.05
    figure: fig10
    panel: a
  fig10b:
    set:
      omega: 1.79
      friction_coefficient: 0.05
    figure: fig10
    panel: b
  fig10c:
    set:
      omega: 1.96
      friction_coefficient: 0.05
    figure: fig10
    panel: c
  fig10d:
    set:
      omega: 2.0
      friction_coefficient: 0.05
    figure: fig10
    panel: d
  fig10e:
    set:
      omega: 2.61
      friction_coefficient: 0.05
    figure: fig10
    panel: e
  fig10f:
    set:
      omega: 2.82
      friction_coefficient: 0.05
    figure: fig10
    panel: f
  fig12a:
    set:
      omega: 2.4
      half_backlash: 2.0e-06
      friction_coefficient: 0.0
    figure: fig12
    panel: a
  fig12b:
    set:
      omega: 2.4
      half_backlash: 1.1e-05
      friction_coefficient: 0.0
    figure: fig12
    panel: b
  fig12c:
    set:
      omega: 2.4
      half_backlash: 1.6e-05
      friction_coefficient: 0.0
    figure: fig12
    panel: c
  fig14a:
    set:
      omega: 2.4
      friction_coefficient: 0.46
      mesh_damping_ratio: 0.05
    figure: fig14
    panel: a
  fig14b:
    set:
      omega: 2.4
      friction_coefficient: 0.66
      mesh_damping_ratio: 0.05
    figure: fig14
    panel: b
  fig14c:
    set:
      omega: 2.4
      friction_coefficient: 0.69
      mesh_damping_ratio: 0.05
    figure: fig14
    panel: c
model_variants:
  points: 300
  sweeps:
  - fig09a
  - fig09b
  - fig09c
  - fig11b
  transient_periods: 300
  recorded_periods: 100
  extend_record:
  - 1000
  variants:
    current: []
    dynamic_sliding:
    - friction.sliding=dynamic
    dynamic_sliding_sharp:
    - friction.sliding=dynamic
    - friction.sliding_velocity_scale=0.005
    support_angle:
    - dynamics.support_axis_angle=20.0
    - dynamics.supports.pinion.stiffness_x=1.0e+8
    - dynamics.supports.gear.stiffness_x=1.0e+8
    friction_stiffness:
    - dynamics.mesh_stiffness.friction_dependent=true
    combined:
    - friction.sliding=dynamic
    - dynamics.support_axis_angle=20.0
    - dynamics.supports.pinion.stiffness_x=1.0e+8
    - dynamics.supports.gear.stiffness_x=1.0e+8
    - dynamics.mesh_stiffness.friction_dependent=true
maps:
  speed_friction:
    inner:
      parameter: omega
      start: 0.5
      stop: 3.5
      points: 200
      chunks: 2
      overlap: 10
      directions:
      - up
      - down
      chains: 1
    outer:
      parameter: friction_coefficient
      start: 0.0
      stop: 0.1
      points: 100
      blocks: 10
    extend_record:
    - 1000
    set: {}
  speed_friction_wide:
    inner:
      parameter: omega
      start: 0.5
      stop: 3.5
      points: 200
      chunks: 2
      overlap: 10
      directions:
      - up
      - down
      chains: 1
    outer:
      parameter: friction_coefficient
      start: 0.0
      stop: 1.0
      points: 100
      blocks: 10
    extend_record:
    - 1000
    set: {}
  speed_backlash:
    inner:
      parameter: omega
      start: 0.5
      stop: 3.5
      points: 200
      chunks: 2
      overlap: 10
      directions:
      - up
      - down
      chains: 1
    outer:
      parameter: half_backlash
      start: 0.0
      stop: 4.0e-05
      points: 100
      blocks: 10
    extend_record:
    - 1000
    set: {}
  friction_damping:
    inner:
      parameter: friction_coefficient
      start: 0.0
      stop: 1.0
      points: 200
      chunks: 2
      overlap: 10
      directions:
      - up
      - down
      chains: 1
    outer:
      parameter: mesh_damping_ratio
      start: 0.02
      stop: 0.12
      points: 100
      blocks: 10
    set:
      omega: 2.4
    extend_record:
    - 1000
calibration:
  design_points: 32
  coarse:
    points: 24
    chunks: 3
    overlap: 3
    transient_periods: 120
    recorded_periods: 50
    extend_record: []
  fine:
    points: 48
    chunks: 3
    overlap: 3
    transient_periods: 150
    recorded_periods: 60
    extend_record: []
  refine:
    starts: 1
    max_evaluations: 10
    initial_step: 0.1
  seed: 0
  sweeps:
  - fig09a
  - fig09b
  - fig09c
  - fig11a
  - fig11b
  - fig11c
  - fig13a
  - fig13b
  - fig13c
  scales:
    omega: 0.1
    half_backlash: 5.0e-07
    friction_coefficient: 0.033
  error_cap: 3.0
  fits:
    fig09:
    - fig09
    all:
    - fig09
    - fig11
    - fig13
  calibrated_fit: fig09
  parameters:
    transmission_error_1:
      paths:
      - dynamics.transmission_error.0.amplitude
      low: 4.0e-06
      high: 1.2e-05
      source: brackets the scan of docs/model.md (5 µm no chaos, 10 µm wider windows); mesh-harmonic transmission
        errors of ground spur gears of m = 3 mm are a few µm to ~15 µm (ISO 1328 classes 5-8)
      log: false
      choices: {}
    transmission_error_2:
      paths:
      - dynamics.transmission_error.1.amplitude
      low: 0.0
      high: 4.0e-06
      source: a second mesh harmonic up to half the first, the order of measured and LTCA transmission-error
        spectra of unmodified spur gears
      log: false
      choices: {}
    support_stiffness:
      paths:
      - dynamics.supports.pinion.stiffness_x
      - dynamics.supports.pinion.stiffness_y
      - dynamics.supports.gear.stiffness_x
      - dynamics.supports.gear.stiffness_y
      low: 100000000.0
      high: 2000000000.0
      log: true
      source: radial stiffness of rolling-element bearings with their shafts and housings for shafts of
        this size (1e8-1e9 N/m), up to 4x the mesh stiffness
      choices: {}
    support_damping:
      paths:
      - dynamics.supports.pinion.damping_ratio_x
      - dynamics.supports.pinion.damping_ratio_y
      - dynamics.supports.gear.damping_ratio_x
      - dynamics.supports.gear.damping_ratio_y
      low: 0.02
      high: 0.1
      source: structural damping ratios of bearing supports, 2-10 %
      log: false
      choices: {}
    bore_ratio:
      paths:
      - gear.bore_ratio
      low: 0.2
      high: 0.6
      source: 'shaft bores of 0.2-0.6 d (18-54 mm on the pinion): the masses and inertias of the lost
        Table 4, and the rim radius of Sainsot''s fillet foundation, so also K_m (F_m/(K_m b_c) = 11.2
        at 0.2, 7.4 at 0.6)'
      log: false
      choices: {}
    mesh_damping_mass:
      choices:
        equivalent:
        - dynamics.mesh_damping_mass=equivalent
        translational:
        - dynamics.mesh_damping_mass=translational
      source: the two readings of eq. (5) (docs/model.md#choices-the-reconstruction-makes); the ratio
        itself is the paper's 0.05
      paths: []
      low: 0.0
      high: 1.0
      log: false
    friction_model:
      choices:
        rigid:
        - friction.sliding=rigid
        - dynamics.support_axis_angle=0.0
        dynamic_sliding:
        - friction.sliding=dynamic
        - dynamics.support_axis_angle=0.0
        support_angle:
        - friction.sliding=rigid
        - dynamics.support_axis_angle=20.0
        - dynamics.supports.pinion.stiffness_x=1.0e+8
        - dynamics.supports.gear.stiffness_x=1.0e+8
      source: the friction models of the variant study (docs/model.md#friction-models) - rigid sign (eq.
        (37)), dynamic sliding, support axes at 20 deg with soft K_x
      paths: []
      low: 0.0
      high: 1.0
      log: false
gear:
  module: 0.003
  teeth_pinion: 30
  teeth_gear: 45
  pressure_angle: 20.0
  face_width: 0.03
  addendum_coefficient: 1.0
  dedendum_coefficient: 1.25
  rack_tip_radius_coefficient: 0.38
  profile_shift_pinion: 0.0
  profile_shift_gear: 0.0
  bore_ratio: 0.5833715375512838
material:
  youngs_modulus: 206000000000.0
  poisson_ratio: 0.3
  density: 7850.0
operating:
  power: 100000.0
  pinion_speed: 5000.0
lubricant:
  name: Mobil DTE 24
  viscosity: 0.027
  pressure_viscosity_coefficient: 2.2e-08
  density: 871.0
  eyring_stress: 5000000.0
  viscosity_model: roelands
  roelands_index: null
  density_model: dowson_higginson
  thermal_conductivity: 0.13
  temperature_viscosity_coefficient: 0.0297
friction:
  model: coulomb
  coefficient: 0.05
  sliding: rigid
  sliding_velocity_scale: 0.05
  empirical:
    roughness_rms: 0.0
    roughness_factor: 1.0
  ehl:
    nodes: 201
    inlet: 1.5
    outlet: 1.25
    inlet_film_factor: 10.0
    max_nodes: 601
    inlet_cells: 12.0
    pressure_tolerance: 1.0e-08
    load_tolerance: 1.0e-08
    max_iterations: 60
    max_step: 0.5
    wedge_scheme: upwind2
    continuation_steps: 8
  table:
    slide_roll:
    - 0.0
    - 0.02
    - 0.05
    - 0.1
    - 0.15
    - 0.2
    - 0.3
    - 0.4
    - 0.5
    - 0.6
    - 0.8
    - 1.0
    - 1.25
    - 1.5
    - 1.75
    - 2.0
    entrainment_speed:
    - 0.1
    - 0.2
    - 0.5
    - 1.0
    - 2.0
    - 3.0
    - 5.0
    - 8.0
    - 12.0
    - 18.0
    - 30.0
    load_per_width:
    - 20000.0
    - 50000.0
    - 100000.0
    - 150000.0
    - 250000.0
    - 400000.0
    radius_points: 3
    path_points: 101
    workers: 2
  fig06:
    entrainment_speeds:
    - 1.0
    - 2.0
    - 3.0
    slide_roll_max: 2.0
    slide_roll_points: 81
    coulomb_coefficients:
    - 0.05
    - 0.09
stiffness:
  positions: 128
  harmonics: 15
  load_fractions:
  - 0.1
  - 0.5
  - 0.9
  friction_coefficients:
  - 0.0
  - 0.05
  - 0.09
  contact_model: palmov
  stiffness_definition: fit_tangent
  fillet_foundation: sainsot
  quadrature_nodes: 40
  slices: 1
  lead_crowning: 0.0
  tip_relief:
    amplitude: 0.0
    length: 0.0
backlash:
  model: constant
  half_backlash: 4.0e-05
  fractal:
    dimension: 1.5
    dimensions:
    - 1.1
    - 1.2
    - 1.3
    - 1.4
    - 1.5
    - 1.6
    - 1.7
    - 1.8
    - 1.9
    gamma: 1.5
    scale: 1.0e-06
    length_unit: 1.0e-06
    n_low: 2
    n_high: 10
    offset: null
    grid_points: 2048
    variant: periodic
dynamics:
  omega: 1.0
  displacement_scale: 1.0e-06
  mesh_damping_ratio: 0.05
  mesh_damping_mass: translational
  mesh_stiffness:
    source: ltca_fourier
    friction_dependent: false
    mean: 600000000.0
    double_to_single_ratio: 1.8
  load_sharing: ltca
  transmission_error:
  - amplitude: 8.08897149860859e-06
    phase: 0.0
  - amplitude: 1.5315535366535186e-06
    phase: 0.0
  supports:
    pinion:
      stiffness_x: 125586911.69075927
      stiffness_y: 125586911.69075927
      damping_ratio_x: 0.07536569379270076
      damping_ratio_y: 0.07536569379270076
      clearance_x: 1.0e-05
      clearance_y: 1.0e-05
    gear:
      stiffness_x: 125586911.69075927
      stiffness_y: 125586911.69075927
      damping_ratio_x: 0.07536569379270076
      damping_ratio_y: 0.07536569379270076
      clearance_x: 1.0e-05
      clearance_y: 1.0e-05
  support_axis_angle: 0.0
analysis:
  period_rel_tol: 0.001
  max_period: 32
  lle_tol: 0.01
  k01_low: 0.5
  k01_high: 0.8
  k01_n_c: 100
  k01_seed: 0
  extend_record:
  - 2000
  - 10000
figures:
  dpi: 300
  font_size: 8.0
  column_width: 7.0
  poincare_color: red
