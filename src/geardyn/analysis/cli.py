"""``geardyn agreement`` (indicator agreement of existing sweeps, read-only) and
``geardyn validation`` (the analysis tools against closed forms and the literature)."""

from __future__ import annotations

from ..commands import add_command, print_json


def register(sub) -> None:
    p = add_command(sub, "agreement", "recompute the indicator agreement of sweep datasets "
                    "(read-only)")
    p.add_argument("datasets", nargs="+", help="bifurcation_*.nc sweep datasets")
    p.add_argument("--observable", default="x_sp", help="0-1 test observable (state name)")
    p.add_argument("--json", action="store_true", help="print one JSON line per sweep")
    p.set_defaults(func=_run_agreement)

    v = add_command(sub, "validation", "print the validation table of the analysis tools "
                    "and the cost of tangent propagation")
    v.set_defaults(func=_run_validation)


def _run_agreement(args) -> int:
    from pathlib import Path

    from ..errors import GeardynError
    from ..io import read_dataset
    from .agreement import agreement_summary, print_agreement

    for path in args.datasets:   # one-line error before any output
        if not Path(path).is_file():
            raise GeardynError(f"dataset {path}: no such file; allowed: bifurcation_*.nc")
    if not args.json:
        print_agreement(args.datasets, args.observable)
        return 0
    for path in args.datasets:
        print_json(agreement_summary(read_dataset(path), observable=args.observable),
                   one_line=True)
    return 0


def _run_validation(args) -> int:
    from .validation import print_validation

    print_validation()
    return 0
