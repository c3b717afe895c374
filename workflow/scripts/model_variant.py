"""The study sweeps of one model variant, integrated and labelled (rule model_variant)."""
from geardyn.dynamics.simulate import solver_settings
from geardyn.dynamics.variant_study import study_sweep, variant_config
from geardyn.io import read_named, write_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    variant = snakemake.wildcards.variant
    config = variant_config({**snakemake.params.model, **snakemake.params.study}, variant)
    stiffness, friction = read_named(snakemake.input, "mesh_stiffness", "friction_table")
    for name, path in zip(config["model_variants"]["sweeps"], snakemake.output):
        ds = study_sweep(config, name, mesh_stiffness=stiffness, friction_table=friction)
        log.info("variant %s, sweep %s: %d values x %d directions, indicators agree on "
                 "%.1f %%", variant, name, ds.sizes[ds.attrs["parameter"]], ds.sizes["direction"],
                 100 * float(ds["indicators_agree"].mean()))
        write_dataset(ds, path, title=f"Model variant {variant}: labelled sweep {name}",
                      config={**config, "model_variant": variant},
                      solver=solver_settings(config))
