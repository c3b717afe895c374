"""``geardyn archive`` (the archive stage without Snakemake), ``geardyn verify-archive``
and ``geardyn describe-dataset``."""

from __future__ import annotations

from pathlib import Path

from ..errors import GeardynError
from ..commands import add_command, add_config_arguments, cli_config, print_json
from .bundle import ArchiveError, cf_compliance_failures, dataset_markdown, run_files, verify_archive
from .stage import STAGE, archive_datasets


def register(sub) -> None:
    p = add_command(sub, "verify-archive", "check every file of an archive against its "
                    "SHA256SUMS and MANIFEST.json and name every changed, missing, extra or "
                    "out-of-place file")
    p.add_argument("directory", help="archive directory, e.g. results/paper/archive")
    p.add_argument("--cf", action="store_true",
                   help="also open every .nc file (its data checksum) and run the CF-1.11 "
                        "compliance checker on it")
    p.add_argument("--signature", metavar="ALLOWED_SIGNERS",
                   help="also check MANIFEST.json.sig against this OpenSSH allowed-signers "
                        "file (ssh-keygen -Y verify)")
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
    q.add_argument("--sign", metavar="KEY",
                   help="sign MANIFEST.json with this SSH private key (ssh-keygen -Y sign): "
                        "MANIFEST.json.sig")
    add_config_arguments(q)
    q.set_defaults(func=_run_archive)


def _run_describe(args) -> int:
    for f in args.files:   # one-line error before any output
        if not Path(f).is_file():
            raise GeardynError(f"dataset {f}: no such file; allowed: a NetCDF file written "
                               "by geardyn")
    print("\n".join(dataset_markdown(f) for f in args.files))
    return 0


def _cf_failures(directory: Path, names: list[str]) -> dict[str, list[str]]:
    """``--cf``: every verified ``.nc`` file opened (its data checksum) and CF-checked;
    a file that does not open is a failure of its own, never a traceback."""
    from ..io import read_dataset

    cf = {}
    for name in names:
        if not name.endswith(".nc"):
            continue
        path = directory / name
        try:
            read_dataset(path)
            fails = cf_compliance_failures(path)
        except ArchiveError:
            raise
        except Exception as exc:  # noqa: BLE001 - any failure to open is the finding
            reason = " ".join(str(exc).split())[:300] or type(exc).__name__
            fails = [f"cannot be read: {reason}"]
        if fails:
            cf[name] = fails
    return cf


def _run_verify(args) -> int:
    result = verify_archive(args.directory, allowed_signers=args.signature)
    cf = _cf_failures(Path(args.directory), result.verified) if args.cf else {}
    ok = result.ok and not cf
    if args.json:
        print_json({"ok": ok, "verified": len(result.verified), "changed": result.changed,
                    "missing": result.missing, "extra": result.extra,
                    "malformed": result.malformed, "wrong_sums_lines": result.wrong_sums,
                    "unlike_manifest": result.unlike_manifest,
                    "not_regular": result.not_regular, "outside": result.outside,
                    "duplicated": result.duplicated,
                    "not_in_manifest": result.not_in_manifest,
                    "not_in_sums": result.not_in_sums, "unreadable": result.unreadable,
                    "manifest": result.manifest_problem or "ok",
                    "signature": result.signature or None, "cf_failures": cf})
    else:
        for line in result.lines():
            print(line)
        for name, fails in cf.items():
            for f in fails:
                print(f"CF       {name}: {f}")
        print(f"{'OK' if ok else 'FAILED'}: {len(result.verified)} of {result.listed} listed "
              f"files verified in {args.directory}"
              + (" (signature good)" if args.signature and result.signature_ok else ""))
    return 0 if ok else 1


def _run_archive(args) -> int:
    config = cli_config(args)
    if Path(args.run_dir).resolve().name != config["run"]:
        raise ArchiveError(f"run directory {args.run_dir} does not belong to the config's run "
                           f"{config['run']!r}; allowed: the config of that run (--config) or "
                           f"--set run={Path(args.run_dir).resolve().name}")
    if args.sign is not None and not Path(args.sign).is_file():
        raise ArchiveError(f"--sign {args.sign}: no such key file; allowed: an SSH private "
                           "key (ssh-keygen -t ed25519 -f KEY)")
    files = run_files(args.run_dir)
    if not files:
        raise ArchiveError(f"run directory {args.run_dir}: no datasets or figures found")
    missing = [n for n in archive_datasets(config) if n not in files]
    if missing:   # what the workflow's archive rule takes as inputs (workflow/rules/common.smk)
        raise ArchiveError(f"run directory {args.run_dir}: dataset(s) of the config missing: "
                           f"{', '.join(missing)}; allowed: a complete run (run the workflow "
                           "for them first)")
    req = Path(args.requirements)
    out = STAGE.run(STAGE.config(config), {"files": [str(p) for p in files.values()],
                                           "requirements": [req] if req.is_file() else []},
                    {"archive": args.out or Path(args.run_dir) / "archive"},
                    run_dir=args.run_dir, command="geardyn archive", sign_key=args.sign)
    print(f"archived {len(files)} products to {out}" + (" (signed)" if args.sign else ""))
    return 0
