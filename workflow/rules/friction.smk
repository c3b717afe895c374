# Friction stage (docs/model.md#friction, docs/friction.md): EHL line contact + Xu + Benedict–Kelley table, Fig. 6.


rule friction_table:
    message:
        "Friction table: EHL (Newton, Roelands, Dowson–Higginson, Ree–Eyring), Xu, Benedict–Kelley"
    output:
        friction_table=stage_output("friction_table", "friction_table"),
    params:
        config=stage_config("friction_table"),
        code=stage_code("friction_table"),
    log:
        log_path("friction_table"),
    benchmark:
        bench_path("friction_table")
    priority: PRIORITY_FIRST
    threads: 2
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/friction_table.py"


rule fig06:
    message:
        "Fig. 6: friction coefficient against the slide-to-roll ratio (EHL, Xu, Benedict–Kelley, Coulomb)"
    input:
        stage_output("friction_table", "friction_table"),
    output:
        pdf=f"{OUT}/figures/fig06_friction.pdf",
        png=report_item(f"{OUT}/figures/fig06_friction.png", "fig06"),
    params:
        figures=section("figures")["figures"],
        code=code_digest("geardyn.plotting.fig06"),
    log:
        log_path("fig06"),
    benchmark:
        bench_path("fig06"),
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/fig06.py"


register_target("friction_table", [stage_output("friction_table", "friction_table")])
register_target("fig06", [f"{OUT}/figures/fig06_friction.pdf",
                          f"{OUT}/figures/fig06_friction.png"])
