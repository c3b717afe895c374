description: "Every number of the paper accounted for (target paper_accounting, docs/accounting.md) - the tolerances of the verdicts and the friction-gain measurement (target friction_gain, docs/model.md#friction-gain)."
type: object
additionalProperties: false
properties:
  tolerances:
    type: object
    additionalProperties: false
    default: {}
    description: "How close a value of ours must be to a paper number (in its parameter) to count as that number: the verdicts of tables/paper_accounting.csv and whether a friction gain moves the chaos onset by the paper's amount."
    properties:
      omega: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", default: 0.05, description: "Tolerance in Ω (5 steps of the paper's two-decimal numbers; 1/60 of its axis 0.5-3.5)."}
      half_backlash: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, unit: m, default: 1.0e-6, description: "Tolerance in b_h (1/16 of the paper's axis 0-16 µm)."}
      friction_coefficient: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", default: 0.05, description: "Tolerance in μ0 (1/20 of the paper's axis 0-1)."}
  friction_gain:
    type: object
    additionalProperties: false
    default: {}
    description: "The friction-gain measurement: the sweeps at μ0 > 0 repeated with friction.gain = g for each g, their chaos onset against the reference sweep's (μ0 = 0, where g does nothing)."
    properties:
      sweeps:
        type: array
        items: {type: string}
        minItems: 1
        unit: "1"
        default: [fig09b, fig09c]
        description: "Names of the speed sweeps repeated per gain (their range, resolution, directions and `set` as configured; Fig. 9 panels with a chaos interval of the paper)."
      reference: {type: string, unit: "1", default: fig09a, description: "The speed sweep at μ0 = 0 whose chaos onset (the study's) the shifts are measured from."}
      gains:
        type: array
        items: {type: number, minimum: 0, maximum: 100}
        minItems: 1
        unit: "1"
        default: [1.0, 2.0, 4.0, 8.0, 16.0, 32.0]
        description: "The gains g, one job each (friction.gain; g = 1 repeats the study's sweeps, a check)."
