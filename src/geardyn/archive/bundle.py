"""Self-checking archive of a run: datasets, figures, resolved config, environment.

Layout of ``results/{run}/archive/`` (built by ``snakemake archive`` or ``geardyn
archive``)::

    SHA256SUMS            one "<sha256>  <path>" line per file (``sha256sum -c`` format)
    MANIFEST.json         run name, geardyn version, git commit, file sizes and
                          SHA-256s, and a SHA-256 of itself (``manifest_sha256``)
    config.yaml           the resolved configuration (defaults filled)
    envs/requirements.txt the pinned environment (copied when the project has it)
    environment.txt       the packages actually installed where the archive was built
    <run-relative paths>  intermediate/*.nc, datasets/*.nc, figures/*, tables/*, ...

:func:`verify_archive` (``geardyn verify-archive DIR``) recomputes every checksum and
names each file that changed, disappeared or was added; a line of ``SHA256SUMS`` that
no longer matches a file which still matches the (intact) manifest blames
``SHA256SUMS``, not the file.  :func:`cf_compliance_failures`
runs the IOOS compliance-checker (CF-1.11) on a NetCDF file, offline, with the
standard-name table packaged with the checker.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Iterable, Mapping

import yaml

from .. import __version__
from ..errors import GeardynError
from ..io import git_commit

SUMS = "SHA256SUMS"
MANIFEST = "MANIFEST.json"
_SELF = "manifest_sha256"
# Written by Snakemake into every directory() output after the job; not archive content.
IGNORED = {".snakemake_timestamp"}
# Products of a run that an archive made from a run directory collects (sweep chunks
# are left out: the assembled datasets hold their data).
RUN_PATTERNS = ("intermediate/*.nc", "datasets/*.nc", "figures/*", "tables/*", "report.html")


class ArchiveError(GeardynError):
    """An archive cannot be built or read (the message names the file)."""


def sha256(path: str | Path, block: int = 1 << 20) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while chunk := fh.read(block):
            h.update(chunk)
    return h.hexdigest()


def _copy_hashed(src: Path, target: Path, block: int = 1 << 20) -> str:
    """Copy ``src`` to ``target`` and return the SHA-256 of the bytes copied (one read)."""
    h = hashlib.sha256()
    with open(src, "rb") as fin, open(target, "wb") as fout:
        while chunk := fin.read(block):
            h.update(chunk)
            fout.write(chunk)
    return h.hexdigest()


def installed_packages() -> list[str]:
    """``name==version`` of every distribution in the running environment, sorted."""
    seen = {}
    for dist in metadata.distributions():
        name = dist.metadata["Name"]
        if name:
            seen.setdefault(name.lower(), f"{name}=={dist.version}")
    return [seen[k] for k in sorted(seen)]


def _check_relative(name: str) -> str:
    p = Path(name)
    if p.is_absolute() or ".." in p.parts or not p.parts:
        raise ArchiveError(f"archive member {name!r}: allowed: a relative path inside the archive")
    return p.as_posix()


def build_archive(dest: str | Path, files: Mapping[str, str | Path], *, config: Mapping,
                  requirements: str | Path | None = None, command: str | None = None) -> Path:
    """Copy ``files`` (archive name -> source path) into ``dest`` with the resolved
    ``config``, the pinned ``requirements`` file, the installed environment, a manifest
    and ``SHA256SUMS``.

    The archive is assembled in a temporary sibling directory and renamed to ``dest``
    at the end, so an interrupted build never leaves a directory that looks complete.
    An existing ``dest`` is replaced.
    """
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    members = {_check_relative(k): Path(v) for k, v in files.items()}
    reserved = {SUMS, MANIFEST, "config.yaml", "environment.txt", "envs/requirements.txt"}
    clash = sorted(reserved & set(members))
    if clash:
        raise ArchiveError(f"archive member(s) {clash}: these names are reserved")
    missing = sorted(f"{k} <- {v}" for k, v in members.items() if not v.is_file())
    if missing:
        raise ArchiveError("archive input file(s) missing: " + ", ".join(missing))

    tmp = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", suffix=".part", dir=dest.parent))
    try:
        digests = {}   # each file is read once: copied and hashed together
        for name, src in sorted(members.items()):
            target = tmp / name
            target.parent.mkdir(parents=True, exist_ok=True)
            digests[name] = _copy_hashed(src, target)
        (tmp / "config.yaml").write_text(
            "# Resolved configuration of this run (defaults filled by geardyn.config).\n"
            + yaml.safe_dump(json.loads(json.dumps(dict(config))), sort_keys=True),
            encoding="utf-8")
        (tmp / "environment.txt").write_text(
            f"# Installed where the archive was built (Python {sys.version.split()[0]}).\n"
            + "\n".join(installed_packages()) + "\n", encoding="utf-8")
        if requirements is not None:
            (tmp / "envs").mkdir(exist_ok=True)
            shutil.copyfile(requirements, tmp / "envs" / "requirements.txt")
        listed = sorted(p.relative_to(tmp).as_posix() for p in tmp.rglob("*") if p.is_file())
        manifest = {
            "run": config.get("run"),
            "geardyn_version": __version__,
            "git_commit": git_commit(),
            "command": command if command is not None else " ".join(sys.argv),
            "files": {name: (tmp / name).stat().st_size for name in listed},
            "sha256": {name: digests.get(name) or sha256(tmp / name) for name in listed},
        }
        manifest[_SELF] = hashlib.sha256(_manifest_text(manifest).encode()).hexdigest()
        text = _manifest_text(manifest)
        (tmp / MANIFEST).write_text(text, encoding="utf-8")
        sums = {**manifest["sha256"], MANIFEST: hashlib.sha256(text.encode()).hexdigest()}
        (tmp / SUMS).write_text("".join(f"{sums[n]}  {n}\n" for n in sorted(sums)),
                                encoding="utf-8")
        for p in [tmp, *tmp.rglob("*")]:
            os.chmod(p, 0o755 if p.is_dir() else 0o644)
        if dest.exists():
            shutil.rmtree(dest)
        os.replace(tmp, dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return dest


def _manifest_text(manifest: Mapping) -> str:
    return json.dumps(manifest, indent=2, sort_keys=True) + "\n"


def _intact_manifest(path: Path) -> dict | None:
    """The manifest if its bytes are exactly as written (its own SHA-256 matches)."""
    try:
        text = path.read_text(encoding="utf-8")
        manifest = json.loads(text)
        rest = {k: v for k, v in manifest.items() if k != _SELF}
    except (OSError, ValueError, AttributeError):
        return None
    digest = hashlib.sha256(_manifest_text(rest).encode()).hexdigest()
    return manifest if text == _manifest_text(manifest) and manifest.get(_SELF) == digest else None


def run_files(run_dir: str | Path, patterns: Iterable[str] = RUN_PATTERNS) -> dict[str, Path]:
    """Archive name -> path of the products found in a run directory ``results/{run}``."""
    run_dir = Path(run_dir)
    found = {}
    for pattern in patterns:
        for p in sorted(run_dir.glob(pattern)):
            if p.is_file() and not p.name.startswith("."):
                found[p.relative_to(run_dir).as_posix()] = p
    return found


@dataclass
class Verification:
    """Outcome of :func:`verify_archive`; ``ok`` when nothing changed."""

    directory: Path
    verified: list[str] = field(default_factory=list)
    changed: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    extra: list[str] = field(default_factory=list)
    malformed: list[str] = field(default_factory=list)
    # files whose SHA256SUMS line changed (the file itself matches the intact manifest)
    wrong_sums: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not (self.changed or self.missing or self.extra or self.malformed
                    or self.wrong_sums)

    def lines(self) -> list[str]:
        out = [f"CHANGED  {SUMS} (its line for {n} no longer matches that file, which "
               f"matches {MANIFEST})" for n in self.wrong_sums]
        out += [f"CHANGED  {n}" for n in self.changed]
        out += [f"MISSING  {n}" for n in self.missing]
        out += [f"EXTRA    {n} (not listed in {SUMS})" for n in self.extra]
        out += [f"MALFORMED {SUMS} line: {n}" for n in self.malformed]
        return out


def read_sums(path: str | Path) -> tuple[dict[str, str], list[str]]:
    """Parse a ``sha256sum`` file: (name -> hex digest, malformed lines)."""
    sums, bad = {}, []
    for raw in Path(path).read_text(encoding="utf-8").splitlines():
        if not raw.strip():
            continue
        digest, sep, name = raw.partition("  ")
        name = name.lstrip("*")
        if (not sep or len(digest) != 64 or any(c not in "0123456789abcdef" for c in digest)
                or not name):
            bad.append(raw)
            continue
        sums[name] = digest
    return sums, bad


def verify_archive(directory: str | Path) -> Verification:
    """Recompute the SHA-256 of every file listed in ``SHA256SUMS`` of ``directory``.

    Reports files whose bytes changed, files that are listed but gone, files present
    but not listed (everything except ``SHA256SUMS`` itself and Snakemake's
    ``.snakemake_timestamp`` must be listed), and malformed lines.  Raises :class:`ArchiveError` when there is no ``SHA256SUMS``.
    """
    directory = Path(directory)
    sums_file = directory / SUMS
    if not sums_file.is_file():
        raise ArchiveError(f"{directory}: no {SUMS}; allowed: a directory written by "
                           f"'snakemake archive' or 'geardyn archive'")
    sums, bad = read_sums(sums_file)
    result = Verification(directory, malformed=bad)
    manifest = _intact_manifest(directory / MANIFEST)
    recorded = dict(manifest.get("sha256", {})) if manifest else {}
    if manifest:
        recorded[MANIFEST] = sha256(directory / MANIFEST)
    for name, digest in sorted(sums.items()):
        p = directory / name
        if not p.is_file():
            result.missing.append(name)
            continue
        actual = sha256(p)
        if actual == digest:
            result.verified.append(name)
        elif recorded.get(name) == actual:
            result.wrong_sums.append(name)
        else:
            result.changed.append(name)
    present = {p.relative_to(directory).as_posix() for p in directory.rglob("*") if p.is_file()}
    result.extra = sorted(present - set(sums) - {SUMS} - IGNORED)
    return result


def cf_compliance_failures(path: str | Path, criteria: str = "normal",
                           version: str = "1.11") -> list[str]:
    """Failed CF checks of one NetCDF file, as ``"<section>: <message>"`` strings.

    Runs ``compliance-checker`` (``cf:<version>``) in-process.  ``criteria`` is the
    checker's: ``normal`` fails on HIGH and MEDIUM priority checks, ``strict`` also on
    LOW.  Works offline: geardyn datasets set no ``standard_name_vocabulary``, so the
    checker uses the standard-name table it ships with (it downloads one only when a
    file asks for another version).  An exception inside the checker is a failure too.
    """
    try:
        from compliance_checker.runner import CheckSuite
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ArchiveError("the CF check needs the 'compliance-checker' package "
                           "(pip install compliance-checker)") from exc
    limit = {"strict": 1, "normal": 2, "lenient": 3}[criteria]
    suite = CheckSuite()
    suite.load_all_available_checkers()
    ds = suite.load_dataset(str(path))
    try:
        groups, errors = suite.run_all(ds, [f"cf:{version}"], skip_checks=[])[f"cf:{version}"]
    finally:
        close = getattr(ds, "close", None)
        if close:
            close()
    failures = [f"checker exception in {name}: {err[0]}" for name, err in errors.items()]

    def walk(results, section=""):
        for r in results:
            name = r.name if isinstance(r.name, str) else " ".join(map(str, r.name))
            if r.children:
                walk(r.children, name)
            value = r.value if isinstance(r.value, tuple) else (int(bool(r.value)), 1)
            if r.weight >= limit and value[0] != value[1]:
                msgs = "; ".join(dict.fromkeys(map(str, r.msgs))) or "failed"
                failures.append(f"{section or name}: {msgs}")

    walk(groups)
    return sorted(set(failures))


def dataset_markdown(path: str | Path, heading: str | None = None) -> str:
    """Markdown description of one geardyn dataset: title, dimensions, and a table of
    every coordinate and variable with its dimensions, type, ``units`` and ``long_name``
    (used to write ``docs/datasets.md`` from real files)."""
    from ..io import read_dataset

    ds = read_dataset(path)
    dims = ", ".join(f"{k} = {v}" for k, v in ds.sizes.items()) or "none (scalars only)"
    out = [f"### {heading or Path(path).name}", "",
           f"{ds.attrs.get('title', '')}. Dimensions: {dims}.", "",
           "| name | dims | type | units | long_name |", "|---|---|---|---|---|"]
    for kind, group in (("coord", ds.coords), ("var", ds.data_vars)):
        for name, var in group.items():
            label = f"`{name}`" + (" (coord)" if kind == "coord" else "")
            extra = ""
            if var.dtype.kind in "US":
                extra = " (labels: " + ", ".join(map(str, var.values.ravel()[:12])) + ")"
            if "flag_meanings" in var.attrs:
                extra = f" (flags: {var.attrs['flag_meanings']})"
            ln = str(var.attrs.get("long_name", "")).replace("|", "\\|")
            out.append(f"| {label} | {', '.join(var.dims) or '-'} | {var.dtype} | "
                       f"`{var.attrs.get('units', '')}` | {ln}{extra} |")
    return "\n".join(out) + "\n"


def run_archive(config, inputs, outputs, *, run_dir=None, log=None, command=None, **_):
    """Entry point of the archive stage: archive ``inputs['files']`` (paths under
    ``run_dir``, default the parent of ``outputs['archive']``) with ``config`` and
    ``inputs['requirements']`` if given."""
    dest = Path(outputs["archive"])
    run_dir = Path(run_dir) if run_dir is not None else dest.parent
    files = {}
    for f in inputs["files"]:
        p = Path(f)
        name = p.relative_to(run_dir) if p.is_relative_to(run_dir) else Path("other") / p.name
        files[name.as_posix()] = f
    requirements = list(inputs.get("requirements") or [])
    out = build_archive(dest, files, config=config,
                        requirements=requirements[0] if requirements else None,
                        command=command or "snakemake archive")
    if log:
        log.info("archived %d products to %s", len(files), out)
    return out
