# Every number of the paper accounted for (docs/accounting.md): the friction-gain
# measurement (target friction_gain: the Fig. 9 sweeps at mu0 > 0 per gain g, one job
# each) and the accounting table and figure (target paper_accounting: reads the study's
# tables, the calibration and the friction-gain table). Neither is in `all`.
from geardyn.accounting.friction_gain import gain_name

GAIN_CONFIG = config["accounting"]["friction_gain"]
GAINS = [gain_name(g) for g in GAIN_CONFIG["gains"]]
# The measurement repeats speed sweeps of the config with a chaos onset of the paper; a
# config without them (a user's own study, a relabelled panel) has no measurement, and
# asking for the target says why (a one-line error, as for the calibration).
GAIN_SWEEPS_MISSING = [s for s in (*GAIN_CONFIG["sweeps"], GAIN_CONFIG["reference"])
                       if s not in SWEEPS]
GAIN_ERROR = (f"key accounting.friction_gain: {' '.join(GAIN_SWEEPS_MISSING)} not among the "
              "sweeps of this config; name speed sweeps of the config there"
              if GAIN_SWEEPS_MISSING else "")
if not GAIN_ERROR:
    try:
        STAGES["friction_gain"].config(config, gain=GAIN_CONFIG["gains"][0])
    except ConfigError as _exc:
        GAIN_ERROR = str(_exc)
GAIN_FILES = {g: [stage_output("friction_gain", "gain_sweep").format(gain=g, sweep=s)
                  for s in GAIN_CONFIG["sweeps"]] for g in [*GAINS, "{gain}"]}


if not GAIN_ERROR:

    rule friction_gain_sweeps:
        message:
            "Friction gain {wildcards.gain}: the Fig. 9 sweeps at mu0 > 0"
        input:
            unpack(stage_inputs("friction_gain")),
        output:
            gain_sweep=GAIN_FILES["{gain}"],
        params:
            config=stage_config("friction_gain"),
            code=stage_code("friction_gain"),
        wildcard_constraints:
            gain=r"[0-9.e+-]+",
        log:
            f"{OUT}/logs/friction_gain/g{{gain}}.log",
        benchmark:
            f"{OUT}/benchmarks/friction_gain/g{{gain}}.tsv"
        threads: 1
        resources:
            mem_mb=1500,
            runtime=60,
        script:
            "../scripts/friction_gain.py"


    rule friction_gain_table:
        message:
            "Friction gain: the chaos onset's shift per gain against the paper's"
        input:
            gain_sweep=[f for g in GAINS for f in GAIN_FILES[g]],
            bifurcation=stage_output("assemble_sweep", "bifurcation").format(
                sweep=GAIN_CONFIG["reference"]),
        output:
            gain_table=stage_output("friction_gain_table", "gain_table"),
        params:
            config=stage_config("friction_gain_table"),
            code=stage_code("friction_gain_table"),
        log:
            log_path("friction_gain_table"),
        benchmark:
            bench_path("friction_gain_table")
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        script:
            "../scripts/friction_gain_table.py"


    rule friction_gain:
        input:
            rules.friction_gain_table.output,

else:

    rule friction_gain:
        message:
            "Friction gain: not available for this config"
        params:
            error=GAIN_ERROR,
        shell:
            "echo 'geardyn: {params.error}' >&2; exit 2"


if not GAIN_ERROR and not CALIBRATION_SWEEPS_MISSING:

    rule paper_accounting_table:
        message:
            "Every number of the paper: the default, the fits, the calibration's reach, a verdict"
        input:
            paper=stage_output("regimes", "paper"),
            regimes=stage_output("regimes", "regimes"),
            csv=stage_output("table1", "csv"),
            mesh_stiffness=stage_output("mesh_stiffness", "mesh_stiffness"),
            evaluation=CALIBRATION_DESIGN,
            refinement=stage_output("calibration_refine", "refinement"),
            gain_table=stage_output("friction_gain_table", "gain_table"),
        output:
            accounting=report_item(stage_output("paper_accounting", "accounting"),
                                   "paper_accounting"),
        params:
            config=stage_config("paper_accounting"),
            code=stage_code("paper_accounting"),
        log:
            log_path("paper_accounting"),
        benchmark:
            bench_path("paper_accounting")
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        script:
            "../scripts/paper_accounting.py"


    rule paper_accounting_figure:
        message:
            "Every number of the paper: the figure"
        input:
            table=stage_output("paper_accounting", "accounting"),
        output:
            pdf=f"{OUT}/figures/paper_accounting.pdf",
            png=report_item(f"{OUT}/figures/paper_accounting.png", "paper_accounting_figure"),
        params:
            fits=list(config["calibration"]["fits"]),
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.accounting"),
        log:
            log_path("paper_accounting_figure"),
        benchmark:
            bench_path("paper_accounting_figure")
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        script:
            "../scripts/paper_accounting_figure.py"


    rule paper_accounting:
        input:
            rules.paper_accounting_table.output,
            rules.paper_accounting_figure.output,

else:

    rule paper_accounting:
        message:
            "Paper accounting: not available for this config"
        params:
            error=GAIN_ERROR or (f"key calibration.sweeps: {' '.join(CALIBRATION_SWEEPS_MISSING)} "
                                 "not among the sweeps of this config"),
        shell:
            "echo 'geardyn: {params.error}' >&2; exit 2"
