# Dynamics stage (MODEL §6-§7): chunked sweeps with continuation, assembly, trajectories.
# Helpers (SWEEPS, CASES, model_params, dynamics_inputs, chunk_files): common.smk.

rule sweep_chunk:
    message:
        "Sweep {wildcards.sweep}: integrating chunk {wildcards.chunk}"
    input:
        unpack(dynamics_inputs),
    output:
        f"{OUT}/sweeps/{{sweep}}/chunk{{chunk}}.nc",
    wildcard_constraints:
        chunk="[0-9]{3}",
    params:
        model=model_params(),
        sweep=lambda w: SWEEPS[w.sweep],
        code=DYNAMICS_CODE,
    log:
        f"{OUT}/logs/sweeps/{{sweep}}/chunk{{chunk}}.log",
    benchmark:
        f"{OUT}/benchmarks/sweeps/{{sweep}}/chunk{{chunk}}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/sweep_chunk.py"


rule analyse_chunk:
    message:
        "Sweep {wildcards.sweep}: regime indicators of chunk {wildcards.chunk}"
    input:
        unpack(dynamics_inputs),
        chunk=f"{OUT}/sweeps/{{sweep}}/chunk{{chunk}}.nc",
    output:
        f"{OUT}/sweeps/{{sweep}}/indicators{{chunk}}.nc",
    wildcard_constraints:
        chunk="[0-9]{3}",
    params:
        model=model_params(),
        sweep=lambda w: SWEEPS[w.sweep],
        analysis=config["analysis"],
        code=ANALYSIS_CODE,
    log:
        f"{OUT}/logs/sweeps/{{sweep}}/indicators{{chunk}}.log",
    benchmark:
        f"{OUT}/benchmarks/sweeps/{{sweep}}/indicators{{chunk}}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/analyse_chunk.py"


rule assemble_sweep:
    message:
        "Sweep {wildcards.sweep}: assembling chunks into the bifurcation dataset"
    input:
        chunks=lambda w: chunk_files(w.sweep),
        indicators=lambda w: chunk_files(w.sweep, "indicators"),
    output:
        f"{OUT}/datasets/bifurcation_{{sweep}}.nc",
    params:
        sweep=lambda w: SWEEPS[w.sweep],
        code=code_digest("dynamics/sweep.py", "dynamics/analyse.py", "io.py"),
    log:
        f"{OUT}/logs/assemble_{{sweep}}.log",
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
        unpack(dynamics_inputs),
    output:
        f"{OUT}/datasets/trajectory_{{case}}.nc",
    params:
        model=model_params(),
        case=lambda w: CASES[w.case],
        code=DYNAMICS_CODE,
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


register_target("bifurcation", [f"{OUT}/datasets/bifurcation_{s}.nc" for s in SWEEPS])
register_target("trajectories", [f"{OUT}/datasets/trajectory_{c}.nc" for c in CASES])
