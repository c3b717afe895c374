description: "Two-parameter regime maps (target maps, docs/maps.md), by name. Each row of a map is the one-parameter continuation sweep `inner` at one value of the `outer` parameter (the other scalars from `set`), in both directions, labelled by the analysis of the sweeps."
type: object
propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
unit: "1"
default: {}
additionalProperties:
  type: object
  additionalProperties: false
  required: [inner, outer]
  properties:
    inner:
      type: object
      additionalProperties: false
      required: [parameter, start, stop, points]
      description: The continuation sweep of each row (the keys of a sweep, without figure labels).
      properties:
        parameter: {$ref: "sweeps.schema.yaml#/$defs/sweep/properties/parameter"}
        start: {type: number, unit: parameter, default: 0.5, description: First value (SI units of the parameter).}
        stop: {type: number, unit: parameter, default: 3.5, description: Last value.}
        points: {type: integer, minimum: 2, maximum: 100000, unit: "1", default: 100, description: "Number of values, evenly spaced, both ends included."}
        directions: {$ref: "sweeps.schema.yaml#/$defs/sweep/properties/directions"}
        chunks: {type: integer, minimum: 1, maximum: 10000, unit: "1", default: 1, description: "Index chunks of each row (the sweep's `chunks`); one job per (outer block, chunk)."}
        overlap: {$ref: "sweeps.schema.yaml#/$defs/sweep/properties/overlap"}
        chains: {$ref: "sweeps.schema.yaml#/$defs/sweep/properties/chains"}
    outer:
      type: object
      additionalProperties: false
      required: [parameter, start, stop, points]
      description: The parameter that is fixed along each row, on an evenly spaced grid.
      properties:
        parameter: {$ref: "sweeps.schema.yaml#/$defs/sweep/properties/parameter"}
        start: {type: number, unit: parameter, default: 0.0, description: First value (SI units of the parameter).}
        stop: {type: number, unit: parameter, default: 0.1, description: Last value.}
        points: {type: integer, minimum: 1, maximum: 100000, unit: "1", default: 10, description: "Number of rows, evenly spaced, both ends included (1: the single row at start)."}
        blocks: {type: integer, minimum: 1, maximum: 10000, unit: "1", default: 1, description: "Jobs along the outer axis; a block's rows are integrated in one batch (SIMD lanes)."}
    set: {$ref: "sweeps.schema.yaml#/$defs/scalars", default: {}}
    extend_record:
      type: array
      items: {type: integer, minimum: 1, maximum: 1000000}
      unit: "1"
      default: [1000]
      description: "Record extension of values whose indicators disagree (replaces analysis.extend_record for this map; docs/maps.md, \"Record extension\")."
