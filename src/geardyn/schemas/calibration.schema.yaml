description: "The calibration of the lost parameters to the paper's regime boundaries (target calibration, docs/calibration.md) - a declared parameter space, a seeded Sobol design on coarse sweeps, a local refinement on finer sweeps, per fit a discrepancy score against geardyn.analysis.paper_regimes."
type: object
additionalProperties: false
$defs:
  resolution:
    type: object
    additionalProperties: false
    properties:
      points: {type: integer, minimum: 4, maximum: 100000, unit: "1", default: 40, description: "Values per calibration sweep and direction."}
      chunks: {type: integer, minimum: 1, maximum: 64, unit: "1", default: 2, description: "Sub-ranges per sweep and direction, each a continuation chain with a warm-up (more chains fill more SIMD lanes of one batch)."}
      overlap: {type: integer, minimum: 0, maximum: 1000, unit: "1", default: 3, description: "Warm-up values of a sub-range's chain (as sweeps.*.overlap)."}
      transient_periods: {type: integer, minimum: 0, maximum: 100000, unit: "1", default: 200, description: "Transient mesh periods per value (replaces solver.transient_periods)."}
      recorded_periods: {type: integer, minimum: 16, maximum: 100000, unit: "1", default: 60, description: "Recorded mesh periods per value (replaces solver.recorded_periods)."}
      extend_record:
        type: array
        items: {type: integer, minimum: 30, maximum: 1000000}
        unit: "1"
        default: []
        description: Record extension of values whose indicators disagree (replaces analysis.extend_record; [] = none).
  parameter:
    type: object
    additionalProperties: false
    required: [source]
    properties:
      paths:
        type: array
        items: {type: string, pattern: "^[A-Za-z0-9_.]+$"}
        unit: "1"
        default: []
        description: "Config keys (dotted; an integer element indexes a list) all set to the parameter's value - a continuous parameter."
      low: {type: number, minimum: -1.0e+12, maximum: 1.0e+12, unit: "as the keys", default: 0.0, description: "Lower end of a continuous parameter's range (SI, as its keys)."}
      high: {type: number, minimum: -1.0e+12, maximum: 1.0e+12, unit: "as the keys", default: 1.0, description: "Upper end of a continuous parameter's range (SI, as its keys)."}
      log: {type: boolean, unit: "1", default: false, description: "Sample the range on a log scale."}
      choices:
        type: object
        additionalProperties:
          type: array
          items: {type: string, pattern: "^[A-Za-z0-9_.]+=.+$"}
          unit: "1"
          default: []
          description: "The overrides of one choice (`key.path=value`, as --set); [] = the config as it is."
        unit: "1"
        default: {}
        description: Choice name -> overrides - a categorical parameter (instead of paths).
      source: {type: string, unit: "1", default: "", description: "Why this range is physical (where it comes from)."}
properties:
  seed: {type: integer, minimum: 0, maximum: 4294967295, unit: "1", default: 0, description: "Seed of the scrambled Sobol design (same seed, same design, same calibrated config)."}
  design_points: {type: integer, minimum: 1, maximum: 4096, unit: "1", default: 64, description: "Points of the space-filling design (a power of 2 keeps the Sobol sequence balanced)."}
  sweeps:
    type: array
    items: {type: string}
    minItems: 1
    unit: "1"
    default: [fig09a, fig09b, fig09c, fig11a, fig11b, fig11c, fig13a, fig13b, fig13c]
    description: "Names of the `sweeps` every evaluation integrates (their range, directions, `set` and figure labels; resolution from coarse/fine)."
  coarse: {$ref: "#/$defs/resolution", default: {}, description: "Resolution of the design evaluations."}
  fine: {$ref: "#/$defs/resolution", default: {points: 80}, description: "Resolution of the refinement, the default model's evaluation and the calibrated points."}
  scales:
    type: object
    additionalProperties: false
    default: {}
    properties:
      omega: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "1", default: 0.1, description: "Error scale of a boundary in Ω (1/30 of the paper's axis 0.5-3.5)."}
      half_backlash: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: m, default: 5.0e-7, description: "Error scale of a boundary in b_h (1/32 of the paper's axis 0-16 µm)."}
      friction_coefficient: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", default: 0.033, description: "Error scale of a boundary in μ0 (1/30 of the paper's axis 0-1)."}
  error_cap: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "1", default: 3.0, description: "A normalised error counts at most this much (squared loss clipped at error_cap^2), so a paper number no point reproduces, or two conflicting numbers, cannot dominate the score; a boundary we do not find counts error_cap."}
  fits:
    type: object
    additionalProperties:
      type: array
      items: {type: string, enum: [fig09, fig11, fig13]}
      minItems: 1
      unit: "1"
      default: [fig09]
      description: The paper figures whose numbers a fit's score uses (the others are held out).
    unit: "1"
    default: {fig09: [fig09], all: [fig09, fig11, fig13]}
    description: Fit name -> figures it is scored on; each fit is refined separately.
  calibrated_fit: {type: string, unit: "1", default: fig09, description: "The fit written as the calibrated config (a name of `fits`)."}
  refine:
    type: object
    additionalProperties: false
    default: {}
    properties:
      starts: {type: integer, minimum: 0, maximum: 64, unit: "1", default: 2, description: "Best design points (per fit) refined on the fine sweeps; 0 = no refinement (the best design point, re-evaluated on the fine sweeps)."}
      max_evaluations: {type: integer, minimum: 1, maximum: 10000, unit: "1", default: 20, description: "Evaluations of one Nelder-Mead refinement (each cached on disk)."}
      initial_step: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", default: 0.1, description: "Size of the initial Nelder-Mead simplex, as a fraction of each continuous parameter's range."}
  parameters:
    type: object
    additionalProperties: {$ref: "#/$defs/parameter"}
    unit: "1"
    default:
      transmission_error_1:
        paths: [dynamics.transmission_error.0.amplitude]
        low: 4.0e-6
        high: 1.2e-5
        source: "brackets the scan of docs/model.md (5 µm no chaos, 10 µm wider windows); mesh-harmonic transmission errors of ground spur gears of m = 3 mm are a few µm to ~15 µm (ISO 1328 classes 5-8)"
      transmission_error_2:
        paths: [dynamics.transmission_error.1.amplitude]
        low: 0.0
        high: 4.0e-6
        source: "a second mesh harmonic up to half the first, the order of measured and LTCA transmission-error spectra of unmodified spur gears"
      support_stiffness:
        paths: [dynamics.supports.pinion.stiffness_x, dynamics.supports.pinion.stiffness_y, dynamics.supports.gear.stiffness_x, dynamics.supports.gear.stiffness_y]
        low: 1.0e+8
        high: 2.0e+9
        log: true
        source: "radial stiffness of rolling-element bearings with their shafts and housings for shafts of this size (1e8-1e9 N/m), up to 4x the mesh stiffness"
      support_damping:
        paths: [dynamics.supports.pinion.damping_ratio_x, dynamics.supports.pinion.damping_ratio_y, dynamics.supports.gear.damping_ratio_x, dynamics.supports.gear.damping_ratio_y]
        low: 0.02
        high: 0.1
        source: "structural damping ratios of bearing supports, 2-10 %"
      bore_ratio:
        paths: [gear.bore_ratio]
        low: 0.2
        high: 0.6
        source: "shaft bores of 0.2-0.6 d (18-54 mm on the pinion): the masses and inertias of the lost Table 4, and the rim radius of Sainsot's fillet foundation, so also K_m (F_m/(K_m b_c) = 11.2 at 0.2, 7.4 at 0.6)"
      mesh_damping_mass:
        choices: {equivalent: [dynamics.mesh_damping_mass=equivalent], translational: [dynamics.mesh_damping_mass=translational]}
        source: "the two readings of eq. (5) (docs/model.md#choices-the-reconstruction-makes); the ratio itself is the paper's 0.05"
      friction_model:
        choices:
          rigid: [friction.sliding=rigid, dynamics.support_axis_angle=0.0]
          dynamic_sliding: [friction.sliding=dynamic, dynamics.support_axis_angle=0.0]
          support_angle: [friction.sliding=rigid, dynamics.support_axis_angle=20.0, dynamics.supports.pinion.stiffness_x=1.0e+8, dynamics.supports.gear.stiffness_x=1.0e+8]
        source: "the friction models of the variant study (docs/model.md#friction-models) - rigid sign (eq. (37)), dynamic sliding, support axes at 20 deg with soft K_x"
    description: "Parameter name -> a continuous parameter (paths, low, high[, log]) or a categorical one (choices), each with its source; every evaluation applies them in this order, choices last."
