# Model-variant study (docs/model.md#friction-models): the friction-sensitive sweeps of the
# paper for every friction model of model_variants.variants, and their comparison with the
# paper. Not in `all` (six variants x four sweeps); run `snakemake model_variants`.
from geardyn.dynamics.parameters import model_config
from geardyn.dynamics.variant_study import variant_config, variant_inputs

VARIANTS = config["model_variants"]["variants"]
# The study repeats sweeps of the config; a config without them (a user's own study) has
# no variant study, and asking for the target says which sweeps are missing.
VARIANT_SWEEPS_MISSING = [s for s in config["model_variants"]["sweeps"] if s not in SWEEPS]
# every variant's config is validated before any job runs (errors name the key)
for _v in VARIANTS if not VARIANT_SWEEPS_MISSING else ():
    variant_config(config, _v)
VARIANT_CODE = code_digest("geardyn.dynamics.variant_study")


if not VARIANT_SWEEPS_MISSING:

    rule model_variant:
        message:
            "Model variant {wildcards.variant}: the study sweeps"
        input:
            unpack(lambda wildcards: {n: f"{OUT}/{STAGE_OUTPUTS[n]}" for n in variant_inputs(config)}),
        output:
            [f"{OUT}/model_variants/{{variant}}/{s}.nc" for s in config["model_variants"]["sweeps"]],
        params:
            model=model_config(config),
            # only the study's sweeps (their labels match them to the paper's statements):
            # editing another sweep does not rerun the variants
            study={**section("analysis", "model_variants"),
                   "sweeps": {s: section("sweeps")["sweeps"][s]
                              for s in config["model_variants"]["sweeps"]}},
            code=VARIANT_CODE,
        log:
            f"{OUT}/logs/model_variants/{{variant}}.log",
        benchmark:
            f"{OUT}/benchmarks/model_variants/{{variant}}.tsv"
        threads: 1
        resources:
            mem_mb=1500,
            runtime=120,
        script:
            "../scripts/model_variant.py"


    rule model_variants_table:
        message:
            "Model variants against the paper: table and figure"
        input:
            [f"{OUT}/model_variants/{v}/{s}.nc" for v in VARIANTS
             for s in config["model_variants"]["sweeps"]],
        output:
            table=f"{OUT}/tables/model_variants_vs_paper.csv",
            pdf=f"{OUT}/figures/model_variants_chaos.pdf",
            png=f"{OUT}/figures/model_variants_chaos.png",
        params:
            variants=list(VARIANTS),
            figures=config["figures"],
            code=code_digest("geardyn.dynamics.variant_study", "geardyn.plotting.model_variants"),
        log:
            log_path("model_variants"),
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        script:
            "../scripts/model_variants_table.py"


    rule model_variants:
        input:
            rules.model_variants_table.output,

else:

    rule model_variants:
        message:
            "Model variants: not available for this config"
        params:
            missing=" ".join(VARIANT_SWEEPS_MISSING),
        shell:
            "echo 'geardyn: key model_variants.sweeps: {params.missing} not among the "
            "sweeps of this config; list sweeps of the config there to run the variant study' >&2; "
            "exit 2"
