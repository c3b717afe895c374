description: Fixed-step RK4 kernel settings (docs/model.md#dynamics).
type: object
additionalProperties: false
properties:
  steps_per_period: {type: integer, minimum: 16, maximum: 65536, unit: "1", default: 256, description: RK4 steps per mesh period (the grid contains every time-scheduled breakpoint).}
  transient_periods: {type: integer, minimum: 0, maximum: 100000, unit: "1", default: 500, description: "Mesh periods discarded before recording, per parameter value."}
  recorded_periods: {type: integer, minimum: 1, maximum: 100000, unit: "1", default: 200, description: Mesh periods recorded (one Poincaré point each) per parameter value.}
  locate_crossings: {type: boolean, unit: "1", default: true, description: Split RK4 steps at dead-zone boundaries (restores fourth order).}
  divergence_bound: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, unit: "1", default: 1.0e+5, description: A value is labelled diverged when any |state| exceeds this (in units of b_c) or turns non-finite.}
  lyapunov: {type: boolean, unit: "1", default: true, description: Integrate the tangent-linear equations for the largest Lyapunov exponent of the coupled subsystem (costs about 1.5x).}
  lyapunov_alignment_periods: {type: integer, minimum: 0, maximum: 100000, unit: "1", default: 100, description: "Mesh periods of the transient over which the tangent vector aligns before λ1 is averaged over the record (it starts there, or at period 0 if the transient is shorter; the states do not depend on it)."}
  batch_threads: {type: integer, minimum: 1, maximum: 64, unit: "1", default: 1, description: Threads of one integration job (numba parallel chunks).}
