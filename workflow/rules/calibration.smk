# The calibration of the lost parameters to the paper's regime boundaries
# (docs/calibration.md). Not in `all`; run `snakemake calibration`. One job per design
# point (cached, resumable, parallel), one refinement job (its evaluation cache sits in
# calibration/cache/ beside its output, so a killed refinement resumes), one report job.
from geardyn.calibration.space import check_space
from geardyn.calibration.stage import point_name

# The calibration repeats sweeps of the config; a config without them (a user's own study)
# has no calibration, and asking for the target says which sweeps are missing.
CALIBRATION_SWEEPS_MISSING = [s for s in config["calibration"]["sweeps"] if s not in SWEEPS]
if not CALIBRATION_SWEEPS_MISSING:
    # every range end and choice is validated before any job runs (errors name the key)
    check_space(config)
CALIBRATION_POINTS = [point_name(k) for k in range(config["calibration"]["design_points"])]
CALIBRATION_DESIGN = [stage_output("calibration_point", "evaluation").format(point=p)
                      for p in CALIBRATION_POINTS]


if not CALIBRATION_SWEEPS_MISSING:

    rule calibration_point:
        message:
            "Calibration: design point {wildcards.point} on the coarse sweeps"
        input:
            unpack(stage_inputs("calibration_point")),
        output:
            evaluation=stage_output("calibration_point", "evaluation"),
        params:
            config=stage_config("calibration_point"),
            code=stage_code("calibration_point"),
        wildcard_constraints:
            point=r"\d{4}",
        log:
            f"{OUT}/logs/calibration/point{{point}}.log",
        benchmark:
            f"{OUT}/benchmarks/calibration/point{{point}}.tsv"
        threads: 1
        resources:
            mem_mb=1500,
            runtime=30,
        script:
            "../scripts/calibration_point.py"


    rule calibration_refine:
        message:
            "Calibration: refinement of the best design points of every fit on the fine sweeps"
        input:
            unpack(stage_inputs("calibration_refine")),
            design=CALIBRATION_DESIGN,
        output:
            refinement=stage_output("calibration_refine", "refinement"),
        params:
            config=stage_config("calibration_refine"),
            code=stage_code("calibration_refine"),
        log:
            log_path("calibration_refine"),
        benchmark:
            bench_path("calibration_refine")
        threads: 1
        resources:
            mem_mb=2000,
            runtime=240,
        script:
            "../scripts/calibration_refine.py"


    rule calibration_report:
        message:
            "Calibration: tables, score landscape and the calibrated config"
        input:
            design=CALIBRATION_DESIGN,
            refinement=stage_output("calibration_refine", "refinement"),
        output:
            **{k: stage_output("calibration", k) for k in STAGES["calibration"].outputs},
        params:
            config=stage_config("calibration"),
            code=stage_code("calibration"),
        log:
            log_path("calibration"),
        benchmark:
            bench_path("calibration_report"),
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        script:
            "../scripts/calibration.py"


    rule calibration_figure:
        message:
            "Calibration: the score landscape"
        input:
            design=CALIBRATION_DESIGN,
            refinement=stage_output("calibration_refine", "refinement"),
        output:
            pdf=f"{OUT}/figures/calibration_landscape.pdf",
            png=f"{OUT}/figures/calibration_landscape.png",
        params:
            config=stage_config("calibration"),
            code=code_digest("geardyn.plotting.calibration"),
        log:
            log_path("calibration_figure"),
        benchmark:
            bench_path("calibration_figure"),
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        script:
            "../scripts/calibration_figure.py"


    rule calibration:
        input:
            rules.calibration_report.output,
            rules.calibration_figure.output,

else:

    rule calibration:
        message:
            "Calibration: not available for this config"
        params:
            missing=" ".join(CALIBRATION_SWEEPS_MISSING),
        shell:
            "echo 'geardyn: key calibration.sweeps: {params.missing} not among the sweeps "
            "of this config; list sweeps of the config there to run the calibration' >&2; "
            "exit 2"
