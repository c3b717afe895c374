# geardyn study pipeline: the index. Rules live in workflow/rules/<stage>.smk.
from snakemake.utils import min_version

min_version("9.11")


import sys

from geardyn.config import module_config, workflow_config
from geardyn.errors import ConfigError

# The study is the one --configfile (config/config.yaml without one), complete on its own
# with the schema defaults and never merged with another file; --config values go on top.
# Read, validated and defaults filled by the function `geardyn config` uses, before any
# job is scheduled; errors name the key, the value and what is allowed.
# Used as a Snakemake module (`module geardyn: snakefile: ...; config: ...`), the config
# the host passes is the study instead, validated the same way; its keys outside geardyn's
# sections are the host's and ignored (docs/api.md, "As a Snakemake module").  Snakemake
# marks such a module's modifier `skip_configfile` (the top level's is a module too).
try:
    if workflow.modifier.skip_configfile:
        _study = module_config(config)
    else:
        _study = workflow_config(workflow.overwrite_configfiles,
                                 workflow.config_settings.overwrite_config)
except ConfigError as _exc:
    sys.exit(f"Error: {_exc}")
config.clear()
config.update(_study)

# The report's landing page (what the study is); captions: workflow/report/<name>.rst.
report: "workflow/report/workflow.rst"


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
include: "workflow/rules/model_variants.smk"
include: "workflow/rules/continuation.smk"
include: "workflow/rules/maps.smk"
include: "workflow/rules/basins.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/accounting.smk"
