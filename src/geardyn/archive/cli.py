"""``geardyn archive`` (the archive stage without Snakemake), ``geardyn verify-archive``
and ``geardyn describe-dataset``."""

from __future__ import annotations

from pathlib import Path

from ..errors import GeardynError
from ..commands import add_command, add_config_arguments, cli_config, print_json
from .bundle import ArchiveError, cf_compliance_failures, dataset_markdown, run_files, verify_archive
from .stage import STAGE


def register(sub) -> None:
    p = add_command(sub, "verify-archive", "check an archive's SHA256SUMS and name every "
                    "changed, missing or extra file")
    p.add_argument("directory", help="archive directory, e.g. results/paper/archive")
    p.add_argument("--cf", action="store_true",
                   help="also run the CF-1.11 compliance checker on every .nc file")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=_run_verify)

    d = add_command(sub, "describe-dataset",
                    "print a Markdown table of a dataset's variables, units, long names")
    d.add_argument("files", nargs="+", help="NetCDF files written by geardyn")
    d.set_defaults(func=_run_describe)

    q = add_command(sub, "archive", STAGE.help)
    q.add_argument("run_dir", help="run directory, e.g. results/test")
    q.add_argument("--out", help="archive directory (default: RUN_DIR/archive)")
    q.add_argument("--requirements", default="envs/requirements.txt",
                   help="pinned environment file to include (skipped if absent)")
    add_config_arguments(q)
    q.set_defaults(func=_run_archive)


def _run_describe(args) -> int:
    for f in args.files:   # one-line error before any output
        if not Path(f).is_file():
            raise GeardynError(f"dataset {f}: no such file; allowed: a NetCDF file written "
                               "by geardyn")
    print("\n".join(dataset_markdown(f) for f in args.files))
    return 0


def _run_verify(args) -> int:
    result = verify_archive(args.directory)
    cf = {}
    if args.cf:
        for p in sorted(Path(args.directory).rglob("*.nc")):
            fails = cf_compliance_failures(p)
            if fails:
                cf[p.relative_to(args.directory).as_posix()] = fails
    ok = result.ok and not cf
    if args.json:
        print_json({"ok": ok, "verified": len(result.verified), "changed": result.changed,
                    "missing": result.missing, "extra": result.extra,
                    "malformed": result.malformed, "wrong_sums_lines": result.wrong_sums,
                    "cf_failures": cf})
    else:
        for line in result.lines():
            print(line)
        for name, fails in cf.items():
            for f in fails:
                print(f"CF       {name}: {f}")
        print(f"{'OK' if ok else 'FAILED'}: {len(result.verified)} of "
              f"{len(result.verified) + len(result.changed) + len(result.missing) + len(result.wrong_sums)} listed "
              f"files verified in {args.directory}")
    return 0 if ok else 1


def _run_archive(args) -> int:
    config = cli_config(args)
    if Path(args.run_dir).resolve().name != config["run"]:
        raise ArchiveError(f"run directory {args.run_dir} does not belong to the config's run "
                           f"{config['run']!r}; allowed: the config of that run (--config) or "
                           f"--set run={Path(args.run_dir).resolve().name}")
    files = run_files(args.run_dir)
    if not files:
        raise ArchiveError(f"run directory {args.run_dir}: no datasets or figures found")
    req = Path(args.requirements)
    out = STAGE.run(STAGE.config(config), {"files": [str(p) for p in files.values()],
                                           "requirements": [req] if req.is_file() else []},
                    {"archive": args.out or Path(args.run_dir) / "archive"},
                    run_dir=args.run_dir, command="geardyn archive")
    print(f"archived {len(files)} products to {out}")
    return 0
