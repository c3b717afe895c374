description: Bifurcation sweeps, by name. Each is integrated in `chunks` jobs by integer index and assembled into one dataset.
type: object
propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
additionalProperties: {$ref: "#/$defs/sweep"}
$defs:
  scalars:
    type: object
    additionalProperties: false
    description: Scalar study parameters that a sweep or case may set or sweep.
    properties:
      omega: {type: number, exclusiveMinimum: 0, maximum: 50, unit: "1", description: Dimensionless mesh frequency Ω.}
      half_backlash: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, description: Half backlash b_h.}
      friction_coefficient: {type: number, minimum: 0, maximum: 2, unit: "1", description: Coulomb μ0.}
      mesh_damping_ratio: {type: number, minimum: 0, maximum: 2, unit: "1", description: Mesh damping ratio ζ.}
      ste_amplitude: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, description: Amplitude of the first static transmission error harmonic.}
  sweep:
    type: object
    additionalProperties: false
    required: [parameter, start, stop, points]
    properties:
      parameter:
        type: string
        enum: [omega, half_backlash, friction_coefficient, mesh_damping_ratio, ste_amplitude]
        unit: "1"
        default: omega
        description: The swept scalar (units as in `set`).
      start: {type: number, unit: parameter, default: 0.5, description: First value (SI units of the parameter).}
      stop: {type: number, unit: parameter, default: 3.5, description: Last value.}
      points: {type: integer, minimum: 2, maximum: 100000, unit: "1", default: 100, description: "Number of values, evenly spaced, both ends included."}
      directions:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [up, down]}
        unit: "1"
        default: [up, down]
        description: Continuation directions (up = increasing parameter).
      chunks: {type: integer, minimum: 1, maximum: 10000, unit: "1", default: 1, description: Number of integration jobs; chunk k holds an integer index range of the values.}
      chains: {type: integer, minimum: 1, maximum: 1000, unit: "1", default: 1, description: "Continuation chains per direction in each chunk (contiguous sub-ranges, each with its own warm-up overlap), advanced together in the SIMD lanes of one job: 8 fill the 16 lanes for two directions. Changes the data where continuation history matters (longer than the overlap)."}
      overlap: {type: integer, minimum: 0, maximum: 1000, unit: "1", default: 10, description: "Warm-up values integrated (and discarded) before a chain's first value, continuing from the previous values, so continuation crosses chunk boundaries."}
      set: {$ref: "#/$defs/scalars", default: {}}
      figure: {type: string, enum: [fig09, fig11, fig13], unit: "1", default: fig09, description: "The bifurcation figure this sweep belongs to (Fig. 9 speed, 11 backlash, 13 friction); panel letters are distinct within a figure."}
      panel: {type: string, pattern: "^[a-z]$", unit: "1", default: a, description: Panel letter within the figure.}
