description: Tooth friction (docs/model.md#friction); the friction stage builds results/{run}/intermediate/friction_table.nc (geardyn.friction).
type: object
additionalProperties: false
properties:
  model:
    type: string
    enum: [coulomb, ehl]
    unit: "1"
    default: coulomb
    description: Friction law used by the dynamics. coulomb = μ0 with direction reversal at the pitch point, eq. (11)-(12) (the paper's sweeps); ehl = per speed Ω, μ_j(φ) interpolated from the friction table at each pair's slide-to-roll ratio, entrainment speed and nominal load (docs/model.md#friction), with the same reversal; μ0 is then unused.
  coefficient: {type: number, minimum: 0, maximum: 2, unit: "1", default: 0.05, description: Coulomb friction coefficient magnitude μ0 (swept in Fig. 13).}
  gain: {type: number, minimum: 0, maximum: 100, unit: "1", default: 1.0, description: "Diagnostic, not a physical model - a factor g on every friction force and moment of the dynamics (g μ_j; the friction table, Fig. 6 and the friction-dependent stiffness stay at μ). With Coulomb friction and the friction-free stiffness, g at μ0 is exactly the model at μ0' = g μ0. It measures how much stronger friction would have to be for the paper's friction effect (target friction_gain, docs/model.md#friction-gain); 1 = the model."}
  sliding:
    type: string
    enum: [rigid, dynamic]
    unit: "1"
    default: rigid
    description: "Sign of the friction force of each tooth pair in the dynamics (docs/model.md#friction-models). rigid = λ_j of the rigid-body kinematics, reversal at the pitch point (eq. (10), the paper); dynamic = tanh(v_j/v_ε) of the pair's sliding velocity from the dynamic state (rigid sliding + vibratory rotations + friction-direction translations), so friction does work on the vibration."
  sliding_velocity_scale: {type: number, exclusiveMinimum: 0, maximum: 100, unit: m s-1, default: 0.05, description: "Velocity scale v_ε of the regularised sign tanh(v_j/v_ε) of friction.sliding dynamic (default - the sliding speed at which the EHL traction curve of the friction table saturates, slide-to-roll ratio ~1 % at 5 m/s entrainment)."}
  empirical:
    type: object
    additionalProperties: false
    default: {}
    description: Parameters of the empirical formulas (Xu et al. 2007, Benedict-Kelley).
    properties:
      roughness_rms: {type: number, minimum: 0, maximum: 1.0e-5, unit: m, default: 0.0, description: "Composite RMS surface roughness R_rms of Xu's formula (0 = smooth, as the paper's EHL)."}
      roughness_factor: {type: number, exclusiveMinimum: 0, maximum: 10.0, unit: "1", default: 1.0, description: "Benedict-Kelley roughness factor C_R (1 for smooth surfaces)."}
  ehl:
    type: object
    additionalProperties: false
    default: {}
    description: "Line-contact EHL solver grid and convergence (geardyn.friction.ehl; docs/friction.md). Dimensionless X = x/b."
    properties:
      nodes: {type: integer, minimum: 21, maximum: 4001, unit: "1", default: 201, description: "Grid nodes on the default domain [-inlet, outlet]."}
      inlet: {type: number, exclusiveMinimum: 1, maximum: 50, unit: "1", default: 1.5, description: "Inlet X_in <= -inlet in Hertz half-widths (the shortest inlet; see inlet_film_factor)."}
      outlet: {type: number, exclusiveMinimum: 1, maximum: 20, unit: "1", default: 1.25, description: "Outlet X_out >= outlet in Hertz half-widths."}
      inlet_film_factor: {type: number, minimum: 0, maximum: 50, unit: "1", default: 10.0, description: "Fully flooded inlet X_in = -(1 + f H_c^(2/3)) and outlet 1 + (f/2) H_c^(2/3), H_c the Moes estimate in hR/b² (about 3x the Wedeven-Evans-Cameron 1971 flooded inlet distance)."}
      max_nodes: {type: integer, minimum: 21, maximum: 8001, unit: "1", default: 601, description: "Largest node count (wide domains of thick films, refined grids of short inlets)."}
      inlet_cells: {type: number, minimum: 0, maximum: 100, unit: "1", default: 12.0, description: "Refine the uniform grid so that the inlet zone, of length H_c^(2/3) half-widths, spans at least this many cells (high loads); 0 = off."}
      pressure_tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.01, unit: "1", default: 1.0e-8, description: Convergence when the relative L1 change of the pressure in a full Newton step is below this.}
      load_tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.01, unit: "1", default: 1.0e-8, description: "Convergence also needs |∫p dx − w|/w below this."}
      max_iterations: {type: integer, minimum: 1, maximum: 1000, unit: "1", default: 60, description: Newton iterations allowed per attempt (direct start and each continuation step).}
      max_step: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "1", default: 0.5, description: Damping - largest nodal pressure change per Newton step in units of p_h.}
      wedge_scheme: {type: string, enum: [upwind2, upwind1], unit: "1", default: upwind2, description: "Discretisation of the wedge term d(ρH)/dX - second-order upwind (default) or first-order upwind."}
      continuation_steps: {type: integer, minimum: 1, maximum: 100, unit: "1", default: 8, description: "Steps θ = 1/n ... 1 of the continuation in ln(η/η0) used when the direct start fails."}
  table:
    type: object
    additionalProperties: false
    default: {}
    description: "Grid of the friction table over (S_r, u_sp, w, R). The Newtonian Reynolds solution does not depend on S_r, so one EHL solve serves every slide-to-roll ratio."
    properties:
      slide_roll:
        type: array
        items: {type: number, minimum: 0, maximum: 2}
        minItems: 2
        uniqueItems: true
        unit: "1"
        default: [0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 1.75, 2.0]
        description: "Slide-to-roll ratios |S_r| = |u_s - u_p|/u_sp of the table, increasing."
      entrainment_speed:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 2
        uniqueItems: true
        unit: m s-1
        default: [0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 18.0, 30.0]
        description: "Entrainment (mean) speeds u_sp = (u_s + u_p)/2, increasing."
      load_per_width:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
        minItems: 2
        uniqueItems: true
        unit: N m-1
        default: [20000.0, 50000.0, 100000.0, 150000.0, 250000.0, 400000.0]
        description: "Normal loads per unit face width w of one tooth pair, increasing."
      radius_points: {type: integer, minimum: 1, maximum: 20, unit: "1", default: 3, description: "Reduced radii R of the table, evenly spaced between the smallest and largest R on the path of contact (1 = the pitch point only)."}
      path_points: {type: integer, minimum: 3, maximum: 10001, unit: "1", default: 101, description: "Mesh-phase samples of the μ(φ) curves along the path at the operating point."}
      workers: {type: integer, minimum: 1, maximum: 64, unit: "1", default: 2, description: "Worker processes of the table build (the rule passes its threads)."}
  fig06:
    type: object
    additionalProperties: false
    default: {}
    description: "Fig. 6 curves: μ against S_r at the operating point (operating.power, operating.pinion_speed; full load on one pair, pitch-point radius)."
    properties:
      entrainment_speeds:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 1
        unit: m s-1
        default: [1.0, 2.0, 3.0]
        description: Entrainment speeds u_sp of the curves (paper - 1, 2, 3 m/s).
      slide_roll_max: {type: number, exclusiveMinimum: 0, maximum: 2, unit: "1", default: 2.0, description: Largest S_r of the curves (2 = one surface at rest).}
      slide_roll_points: {type: integer, minimum: 3, maximum: 2001, unit: "1", default: 81, description: S_r samples of the curves (from 0).}
      coulomb_coefficients:
        type: array
        items: {type: number, minimum: 0, maximum: 2}
        unit: "1"
        default: [0.05, 0.09]
        description: Coulomb μ0 levels drawn for comparison (paper - 0.05, 0.09).
