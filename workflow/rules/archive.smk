# Archive of a run: `snakemake archive` (NOT part of `all`). See docs/archive.md.
# results/{run}/archive/ = every registered product (figures, tables), every dataset a
# rule of this workflow produces, the resolved config, the pinned environment and
# SHA256SUMS; `geardyn verify-archive results/{run}/archive` checks it.
# Helpers (archive_datasets, archive_files): common.smk.


rule archive:
    message:
        "Archiving run {RUN}: datasets, figures, config, environment, SHA256SUMS"
    input:
        files=archive_files,
        requirements=[p for p in ["envs/requirements.txt"] if Path(p).is_file()],
    output:
        archive=directory(stage_output("archive", "archive")),
    params:
        config=stage_config("archive"),
        code=stage_code("archive"),
    log:
        log_path("archive"),
    benchmark:
        bench_path("archive"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    script:
        "../scripts/archive.py"
