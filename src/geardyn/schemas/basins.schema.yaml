description: "Basins of attraction (target basins, docs/basins.md), by name. Each study integrates a grid of initial conditions on a plane of two coupled state coordinates (the other states at the static equilibrium plus `base`), and optionally Sobol samples over a box, at one set of scalar parameters, and labels every initial condition by the attractor it reaches."
type: object
propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
unit: "1"
default: {}
additionalProperties:
  type: object
  additionalProperties: false
  required: [x, y]
  properties:
    set: {$ref: "sweeps.schema.yaml#/$defs/scalars", default: {}}
    x: {$ref: "#/$defs/axis"}
    y: {$ref: "#/$defs/axis"}
    base:
      type: object
      unit: "1"
      default: {}
      description: "Offsets (dimensionless, units of the state: b_c or b_c ω_n) added to the static equilibrium for the states off the plane, by coupled state name; absent states stay at the equilibrium."
      propertyNames: {enum: [x_sp, x_sp_velocity, y_s, y_s_velocity, y_p, y_p_velocity]}
      additionalProperties: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, unit: "1", default: 0.0, description: "Offset of that state from the static equilibrium (units of the state)."}
    samples:
      type: object
      additionalProperties: false
      default: {}
      description: "Scrambled Sobol samples (scipy.stats.qmc.Sobol) of the initial state for the basin fractions with binomial errors."
      properties:
        points: {type: integer, minimum: 0, maximum: 1048576, unit: "1", default: 0, description: "Number of samples (0: none; a power of 2 keeps the Sobol sequence balanced)."}
        seed: {type: integer, minimum: 0, maximum: 4294967295, unit: "1", default: 0, description: Seed of the Sobol scrambling.}
        box:
          type: object
          unit: "1"
          default: {}
          description: "Offset ranges from the base state sampled uniformly, by coupled state name ({start, stop}); the plane's two coordinates default to the grid's ranges, any other coupled state listed is sampled too."
          propertyNames: {enum: [x_sp, x_sp_velocity, y_s, y_s_velocity, y_p, y_p_velocity]}
          additionalProperties:
            type: object
            additionalProperties: false
            required: [start, stop]
            properties:
              start: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, unit: "1", default: -1.0, description: Lower offset (units of the state).}
              stop: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, unit: "1", default: 1.0, description: Upper offset (units of the state).}
    transient_periods: {type: integer, minimum: 0, maximum: 10000000, unit: "1", default: 500, description: "Mesh periods integrated before the record (fixed: no early decision in this version)."}
    recorded_periods: {type: integer, minimum: 4, maximum: 100000, unit: "1", default: 200, description: "Mesh periods recorded (one Poincaré point each) and labelled."}
    batch: {type: integer, minimum: 1, maximum: 65536, unit: "1", default: 256, description: "Initial conditions integrated together (SIMD lanes of one kernel call)."}
    match_tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", default: 0.02, description: "Two periodic orbits of the same period are one attractor when every Poincaré point of one lies within this fraction of the larger attractor size (geardyn.analysis.periodicity.attractor_size) of a point of the other (max-norm)."}
    entropy_box: {type: integer, minimum: 2, maximum: 1000, unit: "1", default: 5, description: "Side of the boxes of grid points of the basin entropy (Daza et al. 2016 use 5)."}
$defs:
  axis:
    type: object
    additionalProperties: false
    required: [coordinate, start, stop, points]
    description: "One axis of the plane: a coupled state and its offsets from the base state on an evenly spaced grid."
    properties:
      coordinate: {type: string, enum: [x_sp, x_sp_velocity, y_s, y_s_velocity, y_p, y_p_velocity], unit: "1", default: x_sp, description: "Coupled state (geardyn.analysis.indicators.COUPLED_STATES)."}
      start: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, unit: "1", default: -1.0, description: "First offset from the base state (units of the state: b_c or b_c ω_n)."}
      stop: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, unit: "1", default: 1.0, description: Last offset.}
      points: {type: integer, minimum: 2, maximum: 4096, unit: "1", default: 16, description: "Grid points, both ends included."}
