description: Regime indicators (docs/analysis.md). Changing them reruns the chunk analyses (analyse_chunk), the sweep assembly and what follows, not the integrations.
type: object
additionalProperties: false
properties:
  period_rel_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", default: 1.0e-3, description: Poincaré points closer than this fraction of the attractor size count as one point (period detection).}
  max_period: {type: integer, minimum: 1, maximum: 64, unit: "1", default: 32, description: Largest period n labelled Pn.}
  lle_tol: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", default: 1.0e-2, description: A largest Lyapunov exponent (per mesh period) with |λ1| below this counts as zero.}
  k01_low: {type: number, minimum: 0, maximum: 1, unit: "1", default: 0.5, description: 0–1 test K below this reads regular.}
  k01_high: {type: number, minimum: 0, maximum: 1, unit: "1", default: 0.8, description: 0–1 test K above this reads chaotic.}
  k01_n_c: {type: integer, minimum: 10, maximum: 10000, unit: "1", default: 100, description: Number of random frequencies c of the 0–1 test.}
  k01_seed: {type: integer, minimum: 0, maximum: 4294967295, unit: "1", default: 0, description: Seed of the 0–1 test's frequencies (deterministic).}
  extend_record:
    type: array
    items: {type: integer, minimum: 30, maximum: 1000000}
    unit: "1"
    default: [2000, 4000, 6000, 8000, 10000]
    description: "Record lengths (mesh periods) of the extension of a value whose indicators disagree on the recorded periods: the value is continued from its final state in one integration and its first L periods are analysed at each length L in turn, stopping at the first where the indicators agree (docs/analysis.md#record-extension). Strictly increasing; [] never extends. Changing it reruns the chunk analyses, not the integrations."
