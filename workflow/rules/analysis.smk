# Analysis stage (docs/model.md#analysis, #paper-results): regime intervals per sweep and the comparison with the paper.


rule regimes:
    message:
        "Regime intervals of every sweep and the comparison with the paper's statements"
    input:
        bifurcation=[stage_output("assemble_sweep", "bifurcation").format(sweep=s) for s in SWEEPS],
    output:
        regimes=report_item(stage_output("regimes", "regimes"), "regimes"),
        paper=report_item(stage_output("regimes", "paper"), "regimes_vs_paper"),
        disagreements=report_item(stage_output("regimes", "disagreements"),
                                  "indicator_disagreements"),
    params:
        config=stage_config("regimes"),
        code=stage_code("regimes"),
    log:
        log_path("regimes"),
    benchmark:
        bench_path("regimes")
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/regimes.py"


if SWEEPS:
    register_target("regimes", [stage_output("regimes", k) for k in STAGES["regimes"].outputs])
