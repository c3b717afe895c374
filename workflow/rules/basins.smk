# Basins of attraction (docs/basins.md): per study of `basins`, the labelled grid and
# samples of initial conditions datasets/basins_{basin}.nc and its figure.
# Not in `all` (a paper study integrates 44 096 initial conditions): run `snakemake basins`.
# Params, inputs and code digests come from geardyn.basins.stage through common.smk.

BASINS = config["basins"]


rule basins_study:
    message:
        "Basins {wildcards.basin}: integrating and labelling the initial conditions"
    input:
        unpack(stage_inputs("basins")),
    output:
        basins=stage_output("basins", "basins"),
    params:
        config=stage_config("basins"),
        code=stage_code("basins"),
    log:
        f"{OUT}/logs/basins/{{basin}}.log",
    benchmark:
        f"{OUT}/benchmarks/basins/{{basin}}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=600,
    script:
        "../scripts/basins.py"


for _basin in BASINS:

    rule:
        name:
            f"basins_figure_{_basin}"
        message:
            f"Basins {_basin}: basin image"
        input:
            stage_output("basins", "basins").format(basin=_basin),
        output:
            pdf=f"{OUT}/figures/basins_{_basin}.pdf",
            png=f"{OUT}/figures/basins_{_basin}.png",
        params:
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.basins"),
        log:
            log_path(f"basins_figure_{_basin}"),
        benchmark:
            bench_path(f"basins_figure_{_basin}"),
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1500,
            runtime=10,
        script:
            "../scripts/basins_figure.py"


rule basins:
    input:
        [stage_output("basins", "basins").format(basin=b) for b in BASINS],
        [f for b in BASINS for f in (f"{OUT}/figures/basins_{b}.pdf", f"{OUT}/figures/basins_{b}.png")],
