description: Figure style (changing it reruns figures only).
type: object
additionalProperties: false
properties:
  dpi: {type: integer, minimum: 50, maximum: 1200, unit: "1", default: 300, description: Resolution of the PNG files.}
  font_size: {type: number, exclusiveMinimum: 0, unit: pt, default: 8.0, description: Base font size.}
  column_width: {type: number, exclusiveMinimum: 0, unit: inch, default: 7.0, description: Figure width.}
  poincare_color: {type: string, unit: "1", default: red, description: Colour of Poincaré points (paper - red).}
