"""``geardyn stiffness``: run the mesh-stiffness stage and print its key numbers."""

from __future__ import annotations

from ..commands import add_command, add_config_arguments, cli_config, print_json
from .stage import STAGE


def register(sub) -> None:
    p = add_command(sub, "stiffness", STAGE.help)
    add_config_arguments(p)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--output", help="also write the dataset (NetCDF) to this path")
    p.set_defaults(func=run)


def run(args) -> int:
    from .mesh import summary

    config = cli_config(args)
    ds = STAGE.run(STAGE.config(config), {}, {"mesh_stiffness": args.output})["mesh_stiffness"]
    out = summary(ds)
    if args.json:
        print_json(out)
    else:
        for k, v in out.items():
            print(f"{k:32s} {v:.6g}")
    return 0
