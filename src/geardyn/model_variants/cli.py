"""``geardyn model-variant``: one model variant's study sweeps without Snakemake, through
the stage's entry point."""

from __future__ import annotations

from ..commands import cli_config, named_entry, stage_command, upstream_datasets
from .stage import MODEL_VARIANT

UPSTREAM = ("mesh_stiffness", "friction_table")


def register(sub) -> None:
    p = stage_command(sub, "model-variant", MODEL_VARIANT.help, inputs=UPSTREAM,
                      out="output directory: one labelled sweep dataset SWEEP.nc per study "
                          "sweep")
    p.add_argument("--variant", required=True,
                   help="variant name (config key under 'model_variants.variants')")
    p.set_defaults(func=run_model_variant)


def run_model_variant(args) -> int:
    from pathlib import Path

    config = cli_config(args)
    named_entry(config, "model_variants.variants", args.variant, "--variant")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    paths = [str(out / f"{s}.nc") for s in config["model_variants"]["sweeps"]]
    MODEL_VARIANT.run(MODEL_VARIANT.config(config, variant=args.variant),
                      upstream_datasets(MODEL_VARIANT, config, vars(args)),
                      {"variant_sweep": paths}, variant=args.variant)
    print("\n".join(paths))
    return 0
