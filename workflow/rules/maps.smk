# Two-parameter regime maps (docs/maps.md): per map, tiles of (outer block, inner chunk)
# integrated and labelled, the assembled dataset datasets/map_{map}.nc and its figure.
# Not in `all` (the paper maps integrate 160 000 values, benchmarks/RESULTS.md): run `snakemake maps`.
# Params, inputs and code digests come from geardyn.maps.stage through common.smk.
from geardyn.maps.grid import sweeps_in_plane, tiles

MAPS = config["maps"]
# the map shown in the HTML report (the first of the config)
REPORT_MAP = next(iter(MAPS), None)
REPORT_ITEMS["map"] = ("Maps", "Figs. 09, 13 (two parameters)",
                       "regime and hysteresis map over two parameters")


rule map_tile:
    message:
        "Map {wildcards.map}: integrating and labelling block {wildcards.block}, chunk {wildcards.chunk}"
    input:
        unpack(stage_inputs("map_tile")),
    output:
        tile=stage_output("map_tile", "tile"),
    wildcard_constraints:
        block="[0-9]{3}",
        chunk="[0-9]{3}",
    params:
        config=stage_config("map_tile"),
        code=stage_code("map_tile"),
    log:
        f"{OUT}/logs/maps/{{map}}/tile{{block}}_{{chunk}}.log",
    benchmark:
        f"{OUT}/benchmarks/maps/{{map}}/tile{{block}}_{{chunk}}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    script:
        "../scripts/map_tile.py"


rule assemble_map:
    message:
        "Map {wildcards.map}: assembling the tiles into the map dataset"
    input:
        tiles=lambda w: [stage_output("map_tile", "tile").format(
            map=w.map, block=f"{b:03d}", chunk=f"{k:03d}") for b, k in tiles(MAPS[w.map])],
    output:
        map=stage_output("assemble_map", "map"),
    params:
        config=stage_config("assemble_map"),
        code=stage_code("assemble_map"),
    log:
        f"{OUT}/logs/maps/assemble_{{map}}.log",
    benchmark:
        f"{OUT}/benchmarks/maps/assemble_{{map}}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/map_assemble.py"


for _map in MAPS:

    rule:
        name:
            f"map_figure_{_map}"
        message:
            f"Map {_map}: regime, Lyapunov and hysteresis maps"
        input:
            stage_output("assemble_map", "map").format(map=_map),
        output:
            pdf=f"{OUT}/figures/map_{_map}.pdf",
            png=(report_item(f"{OUT}/figures/map_{_map}.png", "map") if _map == REPORT_MAP
                 else f"{OUT}/figures/map_{_map}.png"),
        params:
            name=_map,
            # the paper's sweeps in the map's plane, drawn as lines (and for the caption)
            sweeps=canonical(sweeps_in_plane(config, _map)),
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.maps"),
        log:
            log_path(f"map_figure_{_map}"),
        benchmark:
            bench_path(f"map_figure_{_map}"),
        threads: 1
        resources:
            mem_mb=1500,
            runtime=10,
        script:
            "../scripts/map_figure.py"


rule maps:
    input:
        [stage_output("assemble_map", "map").format(map=m) for m in MAPS],
        [f for m in MAPS for f in (f"{OUT}/figures/map_{m}.pdf", f"{OUT}/figures/map_{m}.png")],
