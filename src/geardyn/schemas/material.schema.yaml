description: Gear material (both gears).
type: object
additionalProperties: false
properties:
  youngs_modulus: {type: number, exclusiveMinimum: 0, unit: Pa, default: 2.06e+11, description: Young's modulus E.}
  poisson_ratio: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5, unit: "1", default: 0.3, description: Poisson's ratio ν.}
  density: {type: number, exclusiveMinimum: 0, unit: kg m-3, default: 7850.0, description: Density ρ of the gear bodies.}
