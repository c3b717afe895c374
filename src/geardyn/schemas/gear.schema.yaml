description: Involute spur pair (docs/model.md#geometry). s = driving pinion, p = driven gear.
type: object
additionalProperties: false
properties:
  module: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: m, default: 0.003, description: Normal module m.}
  teeth_pinion: {type: integer, minimum: 6, maximum: 1000, unit: "1", default: 30, description: Teeth Z_s of the driving pinion.}
  teeth_gear: {type: integer, minimum: 6, maximum: 1000, unit: "1", default: 45, description: Teeth Z_p of the driven gear.}
  pressure_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 45, unit: degree, default: 20.0, description: Standard pressure angle α.}
  face_width: {type: number, exclusiveMinimum: 0, maximum: 1.0, unit: m, default: 0.030, description: Face width B.}
  addendum_coefficient: {type: number, exclusiveMinimum: 0, maximum: 2, unit: "1", default: 1.0, description: Addendum h_a* in modules.}
  dedendum_coefficient: {type: number, exclusiveMinimum: 0, maximum: 2.5, unit: "1", default: 1.25, description: Dedendum h_f* in modules.}
  rack_tip_radius_coefficient: {type: number, minimum: 0, maximum: 0.6, unit: "1", default: 0.38, description: Tip radius of the generating rack in modules (shapes the trochoid fillet).}
  profile_shift_pinion: {type: number, minimum: -1, maximum: 1, unit: "1", default: 0.0, description: Profile shift coefficient x_s.}
  profile_shift_gear: {type: number, minimum: -1, maximum: 1, unit: "1", default: 0.0, description: Profile shift coefficient x_p.}
  bore_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.9, unit: "1", default: 0.3, description: "Bore diameter / pitch diameter of both gear bodies (discs); sets masses, inertias and the fillet-foundation rim."}
