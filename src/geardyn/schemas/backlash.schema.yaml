description: Gear backlash (docs/model.md#fractal-backlash, #dynamics).
type: object
additionalProperties: false
properties:
  model:
    type: string
    enum: [constant, fractal]
    unit: "1"
    default: constant
    description: constant = the half backlash below; fractal = the W–M series of backlash.fractal over mesh phase (eq. (6)), its offset b_h0 defaulting to the half backlash below.
  half_backlash: {type: number, minimum: 0, maximum: 1.0e-3, unit: m, default: 4.0e-5, description: Half backlash b_h (the paper's Fig. 9 uses 40 µm; Fig. 11 sweeps it).}
  fractal:
    description: >
      Weierstrass–Mandelbrot backlash, paper eq. (6) and docs/model.md#fractal-backlash, over the mesh phase
      (docs/backlash.md). b_h(φ) = max(0, b_h0 + ℓ (G/ℓ)^(D−1) Σ_{n=n_low}^{n_high}
      cos(2π k_n φ / N) / γ^((2−D) n)), k_n = round(γ^n N), N = 1 (periodic) or the
      hunting period (hunting). Cross-key rules: geardyn.backlash.check_config.
    type: object
    additionalProperties: false
    default: {}
    properties:
      dimension:
        type: number
        exclusiveMinimum: 1
        exclusiveMaximum: 2
        unit: "1"
        default: 1.5
        description: Fractal dimension D of the backlash the dynamics uses (backlash.model fractal).
      dimensions:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 1, exclusiveMaximum: 2}
        unit: "1"
        default: [1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9]
        description: Fractal dimensions shown in Fig. 3 and listed in Table 1 (paper - 1.1 to 1.9).
      gamma:
        type: number
        maximum: 10
        exclusiveMinimum: 1
        unit: "1"
        default: 1.5
        description: Frequency ratio γ of successive W–M terms (paper - 1.5; its text calls it λ).
      scale:
        type: number
        maximum: 1.0e-3
        exclusiveMinimum: 0
        unit: m
        default: 1.0e-6
        description: Characteristic scale G (the paper's λ_b, value not given) [R].
      length_unit:
        type: number
        maximum: 1.0
        exclusiveMinimum: 0
        unit: m
        default: 1.0e-6
        description: >
          Length ℓ in which eq. (6), which is not dimensionally homogeneous, is evaluated
          (G^(D−1) becomes ℓ (G/ℓ)^(D−1)); 1.0 = the formula read literally in metres [R].
      n_low:
        type: integer
        maximum: 100
        unit: "1"
        default: 2
        description: Lowest W–M index n1 (the paper's "contact coefficient" k, value not given) [R].
      n_high:
        type: integer
        maximum: 100
        unit: "1"
        default: 10
        description: Highest W–M index n_max (not given in the paper) [R]; must be >= n_low.
      offset:
        type: [number, "null"]
        maximum: 1.0e-3
        minimum: 0
        unit: m
        default: null
        description: Mean level b_h0 of the fractal backlash; null = backlash.half_backlash.
      grid_points:
        type: integer
        maximum: 1048576
        minimum: 16
        unit: "1"
        default: 2048
        description: Samples per mesh period of the tabulated b_h(φ) (stage output, Fig. 3, Table 1).
      variant:
        type: string
        enum: [periodic, hunting]
        unit: "1"
        default: periodic
        description: >
          periodic = frequencies rounded to integer harmonics of the mesh frequency
          (T_m-periodic forcing, the default); hunting = rounded to harmonics of the
          hunting period lcm(Z_s, Z_p) T_m (per tooth pair).
