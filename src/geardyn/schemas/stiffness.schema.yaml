description: Mesh-stiffness stage (docs/model.md#mesh-stiffness, docs/stiffness.md).
type: object
additionalProperties: false
properties:
  positions: {type: integer, minimum: 64, maximum: 8192, unit: "1", default: 128, description: "Mesh positions per mesh period (uniform in the phase φ, 0 ≤ φ < 1)."}
  harmonics: {type: integer, minimum: 1, maximum: 200, unit: "1", default: 15, description: "Fourier harmonics l of K(φ), eq. (31) (must be < positions/2)."}
  load_fractions:
    type: array
    minItems: 3
    maxItems: 3
    items: {type: number, exclusiveMinimum: 0, maximum: 10}
    unit: "1"
    default: [0.1, 0.5, 0.9]
    description: Loads, as fractions of the operating load, at which the deflection is fitted by Z = a + b F + c F^(2/3), eq. (29).
  friction_coefficients:
    type: array
    items: {type: number, minimum: 0, maximum: 1}
    unit: "1"
    default: [0.0, 0.05, 0.09]
    description: Coulomb friction coefficients of the friction-dependent stiffness (μ = 0 is always added); the sweeps' values (Fig. 8b, 9, 11).
  contact_model:
    type: string
    enum: [palmov, weber, hertz_linear]
    unit: "1"
    default: palmov
    description: Contact approach - palmov = non-linear 1.275 F^0.9/(E^0.9 b^0.8); weber = Weber (1949) approach of the tooth centre lines (load and position dependent); hertz_linear = 4(1-ν²)F/(π E b).
  stiffness_definition:
    type: string
    enum: [fit_tangent, fit_secant, exact_tangent]
    unit: "1"
    default: fit_tangent
    description: K(φ) written as mesh_stiffness - tangent (eq. (30), default) or secant of the fit (29), or the exact LTCA tangent dF/dZ.
  fillet_foundation:
    type: string
    enum: [sainsot, sainsot_rim, none]
    unit: "1"
    default: sainsot
    description: "Fillet-foundation compliance - sainsot = Sainsot, Velex & Duverger (2004), a body clamped on its bore, including the body's torsional wind-up between bore and root circle (default: the dynamic model's bodies are rigid discs with no body-torsion spring, so the wind-up belongs in the mesh there); sainsot_rim = Sainsot minus the closed-form wind-up of that annulus (teeth and adjacent rim only, like-for-like with ISO 6336-1 c' for solid discs; docs/stiffness-checks.md); none = no foundation term."
  quadrature_nodes: {type: integer, minimum: 8, maximum: 400, unit: "1", default: 40, description: Gauss-Legendre nodes per tooth segment in the potential-energy integrals.}
  slices: {type: integer, minimum: 1, maximum: 100, unit: "1", default: 1, description: Independent strips across the face width in the LTCA (useful with lead crowning).}
  lead_crowning: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 0.0, description: Parabolic lead crowning C_c at the face ends (separation C_c (2z/B)²).}
  tip_relief:
    type: object
    additionalProperties: false
    default: {}
    properties:
      amplitude: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 0.0, description: Linear tip relief C_a at the tip of both gears.}
      length: {type: number, minimum: 0, maximum: 0.1, unit: m, default: 0.0, description: "Length L_a of the path of contact over which the tip relief acts, from each end of AD."}
