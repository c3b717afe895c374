# Continuation stage (docs/continuation.md): per sweep, the periodic orbits continued from
# the period-1 orbit at the sweep's first value, with multipliers and bifurcation points.
# Not part of `all`: run `snakemake continuation` (every sweep), one dataset, or
# `snakemake results/{run}/tables/bifurcation_points.csv`.

rule continuation_sweep:
    message:
        "Sweep {wildcards.sweep}: continuing its periodic orbits"
    input:
        unpack(dynamics_inputs),
    output:
        f"{OUT}/datasets/continuation_{{sweep}}.nc",
    params:
        model=model_params(),
        sweep=lambda w: SWEEPS[w.sweep],
        code=code_digest(*DYNAMICS_MODULES, "continuation"),
    log:
        log_path("continuation_{sweep}"),
    benchmark:
        bench_path("continuation_{sweep}")
    threads: 1
    resources:
        mem_mb=1000,
        runtime=60,
    conda:
        CONDA_ENV
    script:
        "../scripts/continuation.py"


rule continuation:
    input:
        [f"{OUT}/datasets/continuation_{s}.nc" for s in SWEEPS],


rule bifurcation_points:
    message:
        "Bifurcation points of every sweep's continuation beside the brute-force boundaries"
    input:
        continuation=[f"{OUT}/datasets/continuation_{s}.nc" for s in SWEEPS],
        sweeps=[f"{OUT}/datasets/bifurcation_{s}.nc" for s in SWEEPS],
    output:
        f"{OUT}/tables/bifurcation_points.csv",
    params:
        code=code_digest("continuation/tables.py", "analysis"),
    log:
        log_path("bifurcation_points"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        CONDA_ENV
    script:
        "../scripts/bifurcation_points.py"
