description: "The model-variant study (target model_variants, docs/model.md#friction-models) - the Fig. 9 speed sweeps at μ0 = 0, 0.05, 0.09 and the Fig. 11 backlash sweep at μ0 = 0.05, both directions, for every variant, labelled by geardyn.analysis and compared with the paper."
type: object
additionalProperties: false
properties:
  sweeps:
    type: array
    items: {type: string}
    minItems: 1
    unit: "1"
    default: [fig09a, fig09b, fig09c, fig11b]
    description: Names of the `sweeps` the study repeats for every variant (their range, directions and `set`; only `points` is replaced).
  points: {type: integer, minimum: 4, maximum: 100000, unit: "1", default: 300, description: Values per sweep and direction (one unchunked continuation chain each).}
  transient_periods: {type: integer, minimum: 0, maximum: 100000, unit: "1", default: 300, description: "Transient mesh periods per value (replaces solver.transient_periods in the study; continuation makes a shorter transient enough)."}
  recorded_periods: {type: integer, minimum: 16, maximum: 100000, unit: "1", default: 100, description: Recorded mesh periods per value (replaces solver.recorded_periods in the study).}
  extend_record:
    type: array
    items: {type: integer, minimum: 1, maximum: 1000000}
    unit: "1"
    default: [1000]
    description: Record extension of values whose indicators disagree (replaces analysis.extend_record in the study; docs/analysis.md).
  variants:
    type: object
    additionalProperties:
      type: array
      items: {type: string, pattern: "^[A-Za-z0-9_.]+=.+$"}
      unit: "1"
      default: []
      description: "The overrides of one variant, e.g. [\"friction.sliding=dynamic\"]; [] = the config as it is."
    unit: "1"
    default:
      current: []
      dynamic_sliding: ["friction.sliding=dynamic"]
      dynamic_sliding_sharp: ["friction.sliding=dynamic", "friction.sliding_velocity_scale=0.005"]
      support_angle: ["dynamics.support_axis_angle=20.0", "dynamics.supports.pinion.stiffness_x=1.0e+8", "dynamics.supports.gear.stiffness_x=1.0e+8"]
      friction_stiffness: ["dynamics.mesh_stiffness.friction_dependent=true"]
      combined: ["friction.sliding=dynamic", "dynamics.support_axis_angle=20.0", "dynamics.supports.pinion.stiffness_x=1.0e+8", "dynamics.supports.gear.stiffness_x=1.0e+8", "dynamics.mesh_stiffness.friction_dependent=true"]
    description: "Variant name -> config overrides (`key.path=value`, as `--set`) applied to the study config; each is validated like the config itself. current = the config as it is."
