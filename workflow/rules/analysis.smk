# Analysis stage (MODEL §7-§8): regime intervals per sweep and the comparison with the paper.


rule regimes:
    message:
        "Regime intervals of every sweep and the comparison with the paper's statements"
    input:
        [f"{OUT}/datasets/bifurcation_{s}.nc" for s in SWEEPS],
    output:
        regimes=report(f"{OUT}/tables/regimes.csv", caption="../report/regimes.rst",
                       category="Tables"),
        paper=report(f"{OUT}/tables/regimes_vs_paper.csv",
                     caption="../report/regimes_vs_paper.rst", category="Tables"),
        disagreements=report(f"{OUT}/tables/indicator_disagreements.csv",
                             caption="../report/indicator_disagreements.rst", category="Tables"),
    params:
        code=code_digest("analysis"),
    log:
        log_path("regimes"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/regimes.py"


if SWEEPS:
    register_target("regimes", [f"{OUT}/tables/regimes.csv", f"{OUT}/tables/regimes_vs_paper.csv",
                                f"{OUT}/tables/indicator_disagreements.csv"])
