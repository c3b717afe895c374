# Analysis stage (MODEL §7-§8): regime intervals per sweep and the comparison with the paper.


rule regimes:
    message:
        "Regime intervals of every sweep and the comparison with the paper's statements"
    input:
        [f"{OUT}/datasets/bifurcation_{s}.nc" for s in SWEEPS],
    output:
        regimes=report_item(f"{OUT}/tables/regimes.csv", "regimes"),
        paper=report_item(f"{OUT}/tables/regimes_vs_paper.csv", "regimes_vs_paper"),
        disagreements=report_item(f"{OUT}/tables/indicator_disagreements.csv", "indicator_disagreements"),
    params:
        code=code_digest("analysis"),
    log:
        log_path("regimes"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        CONDA_ENV
    script:
        "../scripts/regimes.py"


if SWEEPS:
    register_target("regimes", [f"{OUT}/tables/regimes.csv", f"{OUT}/tables/regimes_vs_paper.csv",
                                f"{OUT}/tables/indicator_disagreements.csv"])
