# Fractal backlash stage (MODEL §5, paper eq. (6), Fig. 3, Table 1). See docs/backlash.md.


rule fractal_backlash:
    message:
        "Fractal (W–M) backlash b_h(phase) per fractal dimension"
    output:
        f"{OUT}/intermediate/fractal_backlash.nc",
    params:
        config=section("backlash", "gear"),
        code=code_digest("backlash.py", "io.py"),
    log:
        log_path("fractal_backlash"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        CONDA_ENV
    script:
        "../scripts/fractal_backlash.py"


rule table1:
    message:
        "Table 1: mean backlash per fractal dimension"
    input:
        f"{OUT}/intermediate/fractal_backlash.nc",
    output:
        csv=report_item(f"{OUT}/tables/table1_mean_backlash.csv", "table1"),
        nc=f"{OUT}/tables/table1_mean_backlash.nc",
    params:
        code=code_digest("backlash.py"),
    log:
        log_path("table1"),
    threads: 1
    resources:
        mem_mb=300,
        runtime=5,
    conda:
        CONDA_ENV
    script:
        "../scripts/table1.py"


rule fig03:
    message:
        "Fig. 3: fractal backlash for each fractal dimension"
    input:
        f"{OUT}/intermediate/fractal_backlash.nc",
    output:
        pdf=f"{OUT}/figures/fig03_fractal_backlash.pdf",
        png=report_item(f"{OUT}/figures/fig03_fractal_backlash.png", "fig03"),
    params:
        figures=section("figures")["figures"],
        code=code_digest("plotting/fig03.py", "plotting/common.py"),
    log:
        log_path("fig03"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        CONDA_ENV
    script:
        "../scripts/fig03.py"


register_target("fractal_backlash", [f"{OUT}/intermediate/fractal_backlash.nc"])
register_target("table1", [f"{OUT}/tables/table1_mean_backlash.csv",
                           f"{OUT}/tables/table1_mean_backlash.nc"])
register_target("fig03", [f"{OUT}/figures/fig03_fractal_backlash.pdf",
                          f"{OUT}/figures/fig03_fractal_backlash.png"])
