description: Single-parameter trajectories for the panel figures (phase portrait, Poincaré map, time history, spectrum).
type: object
propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
additionalProperties:
  type: object
  additionalProperties: false
  properties:
    set: {$ref: "sweeps.schema.yaml#/$defs/scalars", default: {}}
    figure: {type: string, pattern: "^fig[0-9]{2}$", unit: "1", default: fig10, description: The figure this case belongs to.}
    panel: {type: string, pattern: "^[a-z]$", unit: "1", default: a, description: Panel letter.}
