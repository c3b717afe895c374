description: Single-parameter trajectories for the panel figures (phase portrait, Poincaré map, time history, spectrum).
type: object
propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
additionalProperties:
  type: object
  additionalProperties: false
  properties:
    set: {$ref: "sweeps.schema.yaml#/$defs/scalars", default: {}}
    figure: {type: string, enum: [fig10, fig12, fig14], unit: "1", default: fig10, description: "The panel figure this case belongs to (Fig. 10 speed, 12 backlash, 14 friction); panel letters are distinct within a figure."}
    panel: {type: string, pattern: "^[a-z]$", unit: "1", default: a, description: Panel letter.}
