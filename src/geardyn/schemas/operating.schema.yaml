description: Operating point (paper, EHL case - 100 kW at 5000 r/min of the pinion).
type: object
additionalProperties: false
properties:
  power: {type: number, exclusiveMinimum: 0, unit: W, default: 100000.0, description: Transmitted power P; with the pinion speed it sets the input torque T_s.}
  pinion_speed: {type: number, exclusiveMinimum: 0, unit: r/min, default: 5000.0, description: Pinion speed n_s at the operating point (sets T_s = P / ω_s and the EHL kinematics; the dynamics sweeps Ω independently).}
