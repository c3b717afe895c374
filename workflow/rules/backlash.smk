# Fractal backlash stage (docs/model.md#fractal-backlash, paper eq. (6), Fig. 3, Table 1). See docs/backlash.md.


rule fractal_backlash:
    message:
        "Fractal (W–M) backlash b_h(phase) per fractal dimension"
    output:
        fractal_backlash=stage_output("fractal_backlash", "fractal_backlash"),
    params:
        config=stage_config("fractal_backlash"),
        code=stage_code("fractal_backlash"),
    log:
        log_path("fractal_backlash"),
    benchmark:
        bench_path("fractal_backlash"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/fractal_backlash.py"


rule table1:
    message:
        "Table 1: mean backlash per fractal dimension"
    input:
        unpack(stage_inputs("table1")),
    output:
        csv=report_item(stage_output("table1", "csv"), "table1"),
        nc=stage_output("table1", "nc"),
    params:
        config=stage_config("table1"),
        code=stage_code("table1"),
    log:
        log_path("table1"),
    benchmark:
        bench_path("table1"),
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=300,
        runtime=5,
    script:
        "../scripts/table1.py"


rule fig03:
    message:
        "Fig. 3: fractal backlash for each fractal dimension"
    input:
        stage_output("fractal_backlash", "fractal_backlash"),
    output:
        pdf=f"{OUT}/figures/fig03_fractal_backlash.pdf",
        png=report_item(f"{OUT}/figures/fig03_fractal_backlash.png", "fig03"),
    params:
        figures=section("figures")["figures"],
        code=code_digest("geardyn.plotting.fig03"),
    log:
        log_path("fig03"),
    benchmark:
        bench_path("fig03"),
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/fig03.py"


register_target("fractal_backlash", [stage_output("fractal_backlash", "fractal_backlash")])
register_target("table1", [stage_output("table1", k) for k in STAGES["table1"].outputs])
register_target("fig03", [f"{OUT}/figures/fig03_fractal_backlash.pdf",
                          f"{OUT}/figures/fig03_fractal_backlash.png"])
