# geardyn study pipeline: the index. Rules live in workflow/rules/<stage>.smk.
from snakemake.utils import min_version

min_version("9.11")


configfile: "config/config.yaml"


from geardyn.config import validate_config

# Validate (and fill defaults) before any job is scheduled; errors name key, value, allowed.
validate_config(config)


include: "workflow/rules/common.smk"


rule all:
    input:
        all_targets,
    default_target: True


include: "workflow/rules/dynamics.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/archive.smk"
include: "workflow/rules/backlash.smk"
include: "workflow/rules/stiffness.smk"
include: "workflow/rules/friction.smk"
include: "workflow/rules/continuation.smk"
