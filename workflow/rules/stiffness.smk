# Mesh-stiffness stage (docs/model.md#mesh-stiffness, docs/stiffness.md): LTCA + fit (29)-(31), Ishikawa, ISO 6336-1.


rule mesh_stiffness:
    message:
        "Mesh stiffness K(phase) by LTCA (potential energy + contact), Ishikawa and ISO 6336-1"
    output:
        mesh_stiffness=stage_output("mesh_stiffness", "mesh_stiffness"),
    params:
        config=stage_config("mesh_stiffness"),
        code=stage_code("mesh_stiffness"),
    log:
        log_path("mesh_stiffness"),
    benchmark:
        bench_path("mesh_stiffness")
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/mesh_stiffness.py"


rule fig08:
    message:
        "Fig. 8: mesh stiffness, LTCA against Ishikawa and with tooth friction"
    input:
        stage_output("mesh_stiffness", "mesh_stiffness"),
    output:
        pdf=f"{OUT}/figures/fig08_mesh_stiffness.pdf",
        png=report_item(f"{OUT}/figures/fig08_mesh_stiffness.png", "fig08"),
    params:
        figures=section("figures")["figures"],
        code=code_digest("geardyn.plotting.fig08"),
    log:
        log_path("fig08"),
    benchmark:
        bench_path("fig08"),
    priority: PRIORITY_PRODUCT
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/fig08.py"


register_target("mesh_stiffness", [stage_output("mesh_stiffness", "mesh_stiffness")])
register_target("fig08", [f"{OUT}/figures/fig08_mesh_stiffness.pdf",
                          f"{OUT}/figures/fig08_mesh_stiffness.png"])
