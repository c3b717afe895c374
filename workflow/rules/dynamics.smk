# Dynamics stage (docs/model.md#dynamics, #analysis): chunked sweeps with continuation, assembly, trajectories.
# Params, inputs and code digests come from the stage declarations (geardyn.dynamics.stage,
# geardyn.analysis.stage) through common.smk; a sweep's figure labels are not params here.

rule sweep_chunk:
    message:
        "Sweep {wildcards.sweep}: integrating chunk {wildcards.chunk}"
    input:
        unpack(stage_inputs("sweep_chunk")),
    output:
        chunk=stage_output("sweep_chunk", "chunk"),
    wildcard_constraints:
        chunk="[0-9]{3}",
    params:
        config=stage_config("sweep_chunk"),
        code=stage_code("sweep_chunk"),
    log:
        f"{OUT}/logs/sweeps/{{sweep}}/chunk{{chunk}}.log",
    benchmark:
        f"{OUT}/benchmarks/sweeps/{{sweep}}/chunk{{chunk}}.tsv"
    threads: 1
    priority: PRIORITY_SWEEP
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/sweep_chunk.py"


rule analyse_chunk:
    message:
        "Sweep {wildcards.sweep}: regime indicators of chunk {wildcards.chunk}"
    input:
        unpack(stage_inputs("analyse_chunk")),
    output:
        indicators=stage_output("analyse_chunk", "indicators"),
    wildcard_constraints:
        chunk="[0-9]{3}",
    params:
        config=stage_config("analyse_chunk"),
        code=stage_code("analyse_chunk"),
    log:
        f"{OUT}/logs/sweeps/{{sweep}}/indicators{{chunk}}.log",
    benchmark:
        f"{OUT}/benchmarks/sweeps/{{sweep}}/indicators{{chunk}}.tsv"
    threads: 1
    priority: PRIORITY_ANALYSIS
    resources:
        mem_mb=2000,
        runtime=120,
    script:
        "../scripts/analyse_chunk.py"


rule assemble_sweep:
    message:
        "Sweep {wildcards.sweep}: assembling chunks into the bifurcation dataset"
    input:
        chunks=lambda w: chunk_files(w.sweep),
        indicators=lambda w: chunk_files(w.sweep, "indicators"),
    output:
        bifurcation=stage_output("assemble_sweep", "bifurcation"),
    params:
        config=stage_config("assemble_sweep"),
        code=stage_code("assemble_sweep"),
    log:
        f"{OUT}/logs/assemble_{{sweep}}.log",
    benchmark:
        bench_path("assemble_{sweep}")
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/assemble_sweep.py"


rule trajectory:
    message:
        "Case {wildcards.case}: integrating the time history"
    input:
        unpack(stage_inputs("trajectory")),
    output:
        trajectory=stage_output("trajectory", "trajectory"),
    params:
        config=stage_config("trajectory"),
        code=stage_code("trajectory"),
    log:
        f"{OUT}/logs/trajectory_{{case}}.log",
    benchmark:
        f"{OUT}/benchmarks/trajectory_{{case}}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/trajectory.py"


register_target("bifurcation", [stage_output("assemble_sweep", "bifurcation").format(sweep=s)
                                for s in SWEEPS])
register_target("trajectories", [stage_output("trajectory", "trajectory").format(case=c)
                                 for c in CASES])
