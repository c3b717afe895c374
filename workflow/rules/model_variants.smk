# Model-variant study (docs/model.md#friction-models): the friction-sensitive sweeps of the
# paper for every friction model of model_variants.variants, and their comparison with the
# paper. Not in `all` (six variants x four sweeps); run `snakemake model_variants`.
# Params, inputs and code digests come from geardyn.model_variants.stage through common.smk.

# the declared order (geardyn.schema.declared_order): the table reads the files in it
VARIANTS = declared_order(config["model_variants"]["variants"], "model_variants.variants")
VARIANT_SWEEPS = config["model_variants"]["sweeps"]
# The study repeats sweeps of the config; a config without them (a user's own study) has
# no variant study, and asking for the target says which sweeps are missing.
VARIANT_SWEEPS_MISSING = [s for s in VARIANT_SWEEPS if s not in SWEEPS]
# every variant's config is validated before any job runs (a one-line error naming the key)
for _v in VARIANTS if not VARIANT_SWEEPS_MISSING else ():
    try:
        STAGES["model_variant"].config(config, variant=_v)
    except ConfigError as _exc:
        sys.exit(f"Error: model variant {_v}: {_exc}")


# one file per study sweep and variant ("{variant}": the wildcard of rule model_variant)
VARIANT_SWEEP_FILES = {v: [stage_output("model_variant", "variant_sweep").format(variant=v, sweep=s)
                           for s in VARIANT_SWEEPS] for v in [*VARIANTS, "{variant}"]}


if not VARIANT_SWEEPS_MISSING:

    rule model_variant:
        message:
            "Model variant {wildcards.variant}: the study sweeps"
        input:
            unpack(stage_inputs("model_variant")),
        output:
            variant_sweep=VARIANT_SWEEP_FILES["{variant}"],
        params:
            config=stage_config("model_variant"),
            code=stage_code("model_variant"),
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
            "Model variants against the paper: the table"
        input:
            variant_sweeps=[f for v in VARIANTS for f in VARIANT_SWEEP_FILES[v]],
        output:
            variants_table=stage_output("model_variants_table", "variants_table"),
        params:
            config=stage_config("model_variants_table"),
            code=stage_code("model_variants_table"),
        log:
            log_path("model_variants"),
        benchmark:
            bench_path("model_variants_table"),
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        script:
            "../scripts/model_variants_table.py"


    rule model_variants_figure:
        message:
            "Model variants against the paper: the chaos window per variant"
        input:
            table=stage_output("model_variants_table", "variants_table"),
        output:
            pdf=f"{OUT}/figures/model_variants_chaos.pdf",
            png=f"{OUT}/figures/model_variants_chaos.png",
        params:
            variants=list(VARIANTS),
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.model_variants"),
        log:
            log_path("model_variants_figure"),
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        script:
            "../scripts/model_variants_figure.py"


    rule model_variants:
        input:
            rules.model_variants_table.output,
            rules.model_variants_figure.output,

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
