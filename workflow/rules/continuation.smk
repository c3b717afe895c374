# Continuation stage (docs/continuation.md): per sweep, the periodic orbits continued from
# the period-1 orbit at the sweep's first value, with multipliers and bifurcation points,
# and the table of those points beside the brute-force boundaries.
# Params, inputs and code digests come from geardyn.continuation.stage through common.smk.

rule continuation_sweep:
    message:
        "Sweep {wildcards.sweep}: continuing its periodic orbits"
    input:
        unpack(stage_inputs("continuation_sweep")),
    output:
        continuation=stage_output("continuation_sweep", "continuation"),
    params:
        config=stage_config("continuation_sweep"),
        code=stage_code("continuation_sweep"),
    log:
        log_path("continuation_{sweep}"),
    benchmark:
        bench_path("continuation_{sweep}")
    threads: 1
    resources:
        mem_mb=1000,
        runtime=60,
    script:
        "../scripts/continuation_sweep.py"


rule bifurcation_points:
    message:
        "Bifurcation points of every sweep's continuation beside the brute-force boundaries"
    input:
        continuation=[stage_output("continuation_sweep", "continuation").format(sweep=s)
                      for s in SWEEPS],
        bifurcation=[stage_output("assemble_sweep", "bifurcation").format(sweep=s) for s in SWEEPS],
    output:
        table=stage_output("bifurcation_points", "table"),
    params:
        config=stage_config("bifurcation_points"),
        code=stage_code("bifurcation_points"),
    log:
        log_path("bifurcation_points"),
    benchmark:
        bench_path("bifurcation_points"),
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/bifurcation_points.py"


rule continuation:
    input:
        [stage_output("continuation_sweep", "continuation").format(sweep=s) for s in SWEEPS],


register_target("continuation", [stage_output("continuation_sweep", "continuation").format(sweep=s)
                                 for s in SWEEPS])
if SWEEPS:
    register_target("bifurcation_points", [stage_output("bifurcation_points", "table")])
