description: Lubricant (Mobil DTE 24, ISO VG 32; typical values, reconstruction of Table 3, docs/model.md#friction). Rheology models in geardyn.friction.rheology.
type: object
additionalProperties: false
properties:
  name: {type: string, unit: "1", default: Mobil DTE 24, description: Name of the oil (metadata only).}
  viscosity: {type: number, exclusiveMinimum: 6.31e-05, maximum: 100.0, unit: Pa s, default: 0.027, description: "Dynamic viscosity η0 at ambient pressure and the inlet temperature (must exceed Roelands' η_∞ = 6.31e-5 Pa s)."}
  pressure_viscosity_coefficient: {type: number, exclusiveMinimum: 0, maximum: 1.0e-07, unit: m2 N-1, default: 2.2e-08, description: "Barus pressure-viscosity coefficient α (also sets the Roelands index z and the Cameron C_d = α/15)."}
  density: {type: number, exclusiveMinimum: 0, maximum: 3000.0, unit: kg m-3, default: 871.0, description: Density ρ0 at ambient pressure.}
  eyring_stress: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9, unit: Pa, default: 5.0e+6, description: Ree-Eyring reference shear stress τ0.}
  viscosity_model:
    type: string
    enum: [roelands, barus, cameron]
    unit: "1"
    default: roelands
    description: "Pressure-viscosity law of the EHL solver: roelands η0 exp{(ln η0 + 9.67)[(1 + p/1.96e8)^z − 1]}, barus η0 exp(α p), cameron η0 (1 + α p/15)^16 (paper eq. (17)-(18))."
  roelands_index:
    type: [number, "null"]
    exclusiveMinimum: 0
    exclusiveMaximum: 2
    unit: "1"
    default: null
    description: "Roelands pressure-viscosity index z; null = α p_r/(ln η0 + 9.67), the z with the Barus low-pressure slope (0.71 for the defaults)."
  density_model:
    type: string
    enum: [dowson_higginson, incompressible]
    unit: "1"
    default: dowson_higginson
    description: "Pressure-density law: Dowson-Higginson ρ/ρ0 = (5.9e8 + 1.34 p)/(5.9e8 + p) (paper eq. (19)) or incompressible (for the Moes-fit comparison)."
  thermal_conductivity: {type: number, exclusiveMinimum: 0, maximum: 10.0, unit: W m-1 K-1, default: 0.13, description: "Oil thermal conductivity k (typical mineral oil), used by the film-temperature correction of the Eyring traction."}
  temperature_viscosity_coefficient: {type: number, minimum: 0, maximum: 0.2, unit: K-1, default: 0.0297, description: "Viscosity-temperature coefficient β of η ∝ exp(−β ΔT) in the traction's film-temperature correction; 0.0297 = ln(31.5/5.3)/60 K from the ISO VG 32 kinematic viscosities at 40 and 100 °C (docs/friction.md#equations). 0 = isothermal traction."}
