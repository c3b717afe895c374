description: The 5-DOF dimensionless bending-torsional model (docs/model.md#dynamics, eq. (32)-(37)).
type: object
additionalProperties: false
$defs:
  support:
    type: object
    additionalProperties: false
    properties:
      stiffness_x: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, unit: N m-1, default: 5.0e+8, description: Support stiffness K_ix perpendicular to the line of action (friction direction).}
      stiffness_y: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, unit: N m-1, default: 5.0e+8, description: Support stiffness K_iy along the line of action.}
      damping_ratio_x: {type: number, minimum: 0, maximum: 2, unit: "1", default: 0.05, description: Support damping ratio; C_ix = 2 ζ sqrt(K_ix m_i).}
      damping_ratio_y: {type: number, minimum: 0, maximum: 2, unit: "1", default: 0.05, description: Support damping ratio; C_iy = 2 ζ sqrt(K_iy m_i).}
      clearance_x: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 1.0e-5, description: Half support clearance b_ix (paper - 10 µm).}
      clearance_y: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 1.0e-5, description: Half support clearance b_iy (paper - 10 µm).}
  harmonic:
    type: object
    additionalProperties: false
    required: [amplitude]
    properties:
      amplitude: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 8.0e-6, description: Amplitude e_b of the b-th static transmission error harmonic.}
      phase: {type: number, minimum: -6.283185307179586, maximum: 6.283185307179586, unit: rad, default: 0.0, description: Phase φ_b of the harmonic.}
properties:
  omega: {type: number, exclusiveMinimum: 0, maximum: 50, unit: "1", default: 1.0, description: Dimensionless mesh frequency Ω = ω_h / ω_n (the paper's dimensionless speed) for single points and cases.}
  displacement_scale: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: m, default: 1.0e-6, description: Displacement scale b_c of eq. (37).}
  mesh_damping_ratio: {type: number, minimum: 0, maximum: 2, unit: "1", default: 0.05, description: Mesh damping ratio ζ of eq. (5).}
  mesh_damping_mass:
    type: string
    enum: [equivalent, translational]
    unit: "1"
    default: equivalent
    description: Mass in C_m = 2 ζ sqrt(K_m m) - equivalent = m_e of the torsional coordinate (docs/model.md#dynamics); translational = m_s m_p/(m_s + m_p), the paper's literal wording of eq. (5).
  mesh_stiffness:
    type: object
    additionalProperties: false
    default: {}
    properties:
      source:
        type: string
        enum: [ltca_fourier, ltca_table, rectangular]
        unit: "1"
        default: ltca_fourier
        description: K(φ) - ltca_fourier = the Fourier series (31) of the LTCA stiffness (stiffness stage, friction-free variant); ltca_table = the LTCA table itself, interpolated inside each contact segment; rectangular = single/double-contact wave on the geometric contact-ratio phases (mean and ratio below).
      friction_dependent: {type: boolean, unit: "1", default: false, description: "With an ltca source, use the friction-dependent LTCA stiffness (Fig. 8b) at the current μ0, interpolated linearly between the stiffness stage's stiffness.friction_coefficients (which must cover every μ0 of the study); K_m and ω_n stay those of μ = 0. false = the friction-free stiffness for every μ0."}
      mean: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, unit: N m-1, default: 6.0e+8, description: Mean mesh stiffness K_m of the rectangular wave.}
      double_to_single_ratio: {type: number, minimum: 1, maximum: 10, unit: "1", default: 1.8, description: k_double / k_single of the rectangular wave.}
  load_sharing:
    type: string
    enum: [ltca, equal, linear]
    unit: "1"
    default: ltca
    description: Load share c_j(φ) of each pair - ltca = the loaded-contact shares of the stiffness stage; equal = 1/n in n-pair contact; linear = the paper's piecewise-linear 1/3...1 factor (eq. (18) fallback).
  transmission_error:
    type: array
    items: {$ref: "#/$defs/harmonic"}
    unit: "1"
    default: [{amplitude: 8.0e-6, phase: 0.0}]
    description: Static transmission error harmonics e_b cos(b Ω τ + φ_b), b = 1, 2, ... (eq. (2), (33)). Table 4 is lost - one harmonic of 8 µm, the smallest amplitude of a scan 5, 6, 8, 10 µm at which the full LTCA chain's speed sweep shows the 1P → chaos → 1P shape of the paper (docs/model.md#paper-results).
  supports:
    type: object
    additionalProperties: false
    default: {}
    properties:
      pinion: {$ref: "#/$defs/support", default: {}}
      gear: {$ref: "#/$defs/support", default: {}}
  support_axis_angle: {type: number, minimum: -90, maximum: 90, unit: degree, default: 0.0, description: "Angle β of the support axes (the x and y of `supports`) against the friction direction and the line of action (the paper's Fig. 1 frame is lost; docs/model.md#friction-models). 0 = eq. (37); with anisotropic supports β ≠ 0 couples the friction-direction motion X_s, X_p back into the mesh deflection."}
