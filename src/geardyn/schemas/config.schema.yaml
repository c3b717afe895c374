$schema: "https://json-schema.org/draft/2020-12/schema"
title: geardyn study configuration
description: >
  The whole study, complete on its own: a key left out takes its default here, never a
  value from another config file. Every physical key is in SI units (its `unit` says
  which). Each section lives in its own file beside this one. Unknown keys, duplicate
  keys, NaN and infinities are rejected; 2.1e11 and 2.1e+11 both read as numbers.
type: object
additionalProperties: false
properties:
  run:
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    unit: "1"
    description: Name of the run; every output goes under results/{run}/.
    default: paper
  allow_large:
    type: boolean
    unit: "1"
    default: false
    description: "Run a study whose estimated work exceeds the limits of `geardyn config --cost` (2e12 RK4 steps in one part, or an 8 GiB record in one job); false = such a study is refused before any job, with the estimate and the keys that set it."
  gear: {$ref: gear.schema.yaml, default: {}}
  material: {$ref: material.schema.yaml, default: {}}
  operating: {$ref: operating.schema.yaml, default: {}}
  lubricant: {$ref: lubricant.schema.yaml, default: {}}
  friction: {$ref: friction.schema.yaml, default: {}}
  stiffness: {$ref: stiffness.schema.yaml, default: {}}
  backlash: {$ref: backlash.schema.yaml, default: {}}
  dynamics: {$ref: dynamics.schema.yaml, default: {}}
  solver: {$ref: solver.schema.yaml, default: {}}
  sweeps: {$ref: sweeps.schema.yaml, default: {}}
  cases: {$ref: cases.schema.yaml, default: {}}
  analysis: {$ref: analysis.schema.yaml, default: {}}
  figures: {$ref: figures.schema.yaml, default: {}}
  model_variants: {$ref: model_variants.schema.yaml, default: {}}
  maps: {$ref: maps.schema.yaml, default: {}}
  basins: {$ref: basins.schema.yaml, default: {}}
  calibration: {$ref: calibration.schema.yaml, default: {}}
  accounting: {$ref: accounting.schema.yaml, default: {}}
