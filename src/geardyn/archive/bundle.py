"""Self-checking archive of a run: datasets, figures, resolved config, environment.

Layout of ``results/{run}/archive/`` (built by ``snakemake archive`` or ``geardyn
archive``)::

    SHA256SUMS            one "<sha256>  <path>" line per file (``sha256sum -c`` format)
    MANIFEST.json         run name, geardyn version, git commit, file sizes and
                          SHA-256s, each dataset's provenance, and a SHA-256 of itself
                          (``manifest_sha256``)
    MANIFEST.json.sig     optional: an SSH signature of MANIFEST.json (``ssh-keygen -Y``)
    config.yaml           the resolved configuration (defaults filled)
    envs/requirements.txt the pinned environment (copied when the project has it)
    environment.txt       the packages actually installed where the archive was built
    <run-relative paths>  intermediate/*.nc, datasets/*.nc, figures/*, tables/*, ...

An archive proves what it holds only if what went in was sound, so :func:`build_archive`
opens every dataset it packs (``geardyn.io.read_dataset``: the data digest of its
provenance) and refuses, by name, a member that is missing, empty, not a regular file,
unreadable or without geardyn provenance; :func:`run_archive` also refuses a run that
lacks a dataset of its config (:func:`geardyn.archive.stage.archive_datasets`) or holds
one computed from another config.  A refusal leaves no archive behind.

:func:`verify_archive` (``geardyn verify-archive DIR``) trusts neither list alone: every
file is checked against both ``SHA256SUMS`` and the manifest, which must list the same
files; it names each file that changed, disappeared or was added, a symlink, a listed
path outside the archive (never read), a duplicated line, and blames ``SHA256SUMS`` for a
line that no longer matches a file which still matches the (intact) manifest.  Both lists
can be rewritten together by anyone: only a signature (:func:`sign_manifest`,
:func:`verify_signature`) ties an archive to its maker.  :func:`cf_compliance_failures`
runs the IOOS compliance-checker (CF-1.11) on a NetCDF file, offline, with the
standard-name table packaged with the checker.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field, fields
from importlib import metadata
from pathlib import Path
from typing import Iterable, Mapping

import yaml

from .. import __version__
from ..errors import DatasetError, GeardynError, OutputError
from ..io import git_commit, output_failure, refuse_special

SUMS = "SHA256SUMS"
MANIFEST = "MANIFEST.json"
SIGNATURE = MANIFEST + ".sig"
# ssh-keygen -Y namespace of the signature: a signature made for another purpose (git
# commits, files) does not verify as an archive's
SIGNATURE_NAMESPACE = "geardyn-archive"
_SELF = "manifest_sha256"
# Provenance every geardyn dataset carries (geardyn.io.write_dataset); a dataset without
# it was not written by geardyn, or was rewritten since
PROVENANCE = ("geardyn_version", "git_commit", "config_json", "command",
              "geardyn_data_sha256")
# Written by Snakemake into every directory() output after the job; not archive content.
IGNORED = {".snakemake_timestamp"}
# Files of an archive that SHA256SUMS does not list (itself; the signature of the manifest)
UNLISTED = {SUMS, SIGNATURE} | IGNORED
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


def _safe_name(name: str) -> bool:
    """A listed name that stays inside the archive: relative, no ``..``, ``.`` or empty
    component, no backslash (``sha256sum`` escapes), as the archive writes them."""
    parts = name.split("/")
    return bool(name) and not name.startswith("/") and "\\" not in name and \
        all(part not in ("", ".", "..") for part in parts)


def check_member(name: str, src: Path, config: Mapping | None = None) -> dict | None:
    """Refuse an archive member that is missing, not a regular file, empty or (a ``.nc``)
    an unreadable dataset, one without geardyn provenance or, given the ``config`` slice
    it must have been computed from, one computed from another; returns a dataset's
    provenance for the manifest (None for other files).  The dataset is opened with
    :func:`geardyn.io.read_dataset`, which recomputes its data digest."""
    what = f"archive member {name} ({src})"
    try:
        st = os.stat(src)
    except FileNotFoundError:
        raise ArchiveError(f"{what}: no such file; allowed: a product of the run (run the "
                           "workflow for it first)") from None
    except OSError as exc:
        raise ArchiveError(f"{what}: cannot be read ({exc.strerror})") from None
    if not stat.S_ISREG(st.st_mode):
        raise ArchiveError(f"{what}: not a regular file; allowed: a product of the run")
    if st.st_size == 0:
        raise ArchiveError(f"{what}: is empty (0 bytes); delete it and run the workflow "
                           "again")
    if not name.endswith(".nc"):
        return None
    from ..io import read_dataset

    try:
        ds = read_dataset(src)
    except DatasetError as exc:   # names the file and what to do already
        raise ArchiveError(f"archive member {name}: {exc}") from None
    except OSError as exc:
        raise ArchiveError(f"{what}: cannot be read ({exc})") from None
    lacking = [k for k in PROVENANCE if not ds.attrs.get(k)]
    if lacking:
        raise ArchiveError(f"{what}: no geardyn provenance ({', '.join(lacking)} missing); "
                           "allowed: a dataset written by geardyn (rerun its stage)")
    try:
        stored = json.loads(ds.attrs["config_json"])
    except ValueError:
        raise ArchiveError(f"{what}: its provenance's config_json is not JSON; allowed: "
                           "a dataset written by geardyn (rerun its stage)") from None
    if config is not None and stored != config:
        raise ArchiveError(f"{what}: computed from another config than this run's "
                           f"({_first_difference(stored, dict(config))}); rerun its stage "
                           "with this config")
    return {"title": ds.attrs.get("title", ""), "git_commit": ds.attrs["git_commit"],
            "geardyn_version": ds.attrs["geardyn_version"],
            "data_sha256": ds.attrs["geardyn_data_sha256"]}


def _check_destination(dest: Path) -> None:
    """An archive replaces a directory or takes a new name; anything else there (a
    file, a device, a symlink) is refused untouched."""
    if dest.is_symlink():
        raise OutputError(f"archive directory {dest}: is a symlink, left untouched; "
                          "allowed: a directory (replaced) or a new path")
    refuse_special(dest, "archive directory", directory_ok=True)
    if dest.exists() and not dest.is_dir():
        raise OutputError(f"archive directory {dest}: is a file, left untouched; allowed: "
                          "a directory (replaced) or a new path")


def build_archive(dest: str | Path, files: Mapping[str, str | Path], *, config: Mapping,
                  requirements: str | Path | None = None, command: str | None = None,
                  sign_key: str | Path | None = None,
                  configs: Mapping[str, Mapping] | None = None) -> Path:
    """Copy ``files`` (archive name -> source path) into ``dest`` with the resolved
    ``config``, the pinned ``requirements`` file, the installed environment, a manifest
    and ``SHA256SUMS``; with ``sign_key`` (an SSH private key) also ``MANIFEST.json.sig``.

    Every member is checked first (:func:`check_member`, with ``configs[name]``, the
    config slice a dataset must have been computed from, where given): one that is
    missing, empty or an unreadable dataset is refused by name before anything is written.  The archive
    is assembled in a temporary sibling directory and renamed to ``dest`` at the end, so
    an interrupted or failed build (a full disk: one-line
    :class:`~geardyn.errors.OutputError`) never leaves a directory that looks complete.
    An existing ``dest`` directory is replaced.
    """
    dest = Path(dest)
    members = {_check_relative(k): Path(v) for k, v in files.items()}
    reserved = {SUMS, MANIFEST, SIGNATURE, "config.yaml", "environment.txt",
                "envs/requirements.txt"}
    clash = sorted(reserved & set(members))
    if clash:
        raise ArchiveError(f"archive member(s) {clash}: these names are reserved")
    provenance = {}
    for name, src in sorted(members.items()):
        record = check_member(name, src, (configs or {}).get(name))
        if record is not None:
            provenance[name] = record
    _check_destination(dest)
    try:
        dest.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", suffix=".part", dir=dest.parent))
    except OSError as exc:
        raise output_failure(dest, exc, "archive directory") from None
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
            "datasets": provenance,
        }
        manifest[_SELF] = hashlib.sha256(_manifest_text(manifest).encode()).hexdigest()
        text = _manifest_text(manifest)
        (tmp / MANIFEST).write_text(text, encoding="utf-8")
        sums = {**manifest["sha256"], MANIFEST: hashlib.sha256(text.encode()).hexdigest()}
        (tmp / SUMS).write_text("".join(f"{sums[n]}  {n}\n" for n in sorted(sums)),
                                encoding="utf-8")
        if sign_key is not None:
            sign_manifest(tmp, sign_key)
        for p in [tmp, *tmp.rglob("*")]:
            os.chmod(p, 0o755 if p.is_dir() else 0o644)
        _replace_directory(tmp, dest)
    except BaseException as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if isinstance(exc, OSError) and not isinstance(exc, GeardynError) and exc.errno:
            raise output_failure(dest, exc, "archive directory") from None
        raise
    return dest


def _replace_directory(new: Path, dest: Path) -> None:
    """Put the directory ``new`` at ``dest``: an old ``dest`` is renamed aside first and
    removed after, so ``dest`` is at each moment the old archive, the new one, or absent."""
    old = None
    if dest.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", suffix=".old", dir=dest.parent))
        os.replace(dest, old / dest.name)
    os.replace(new, dest)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def _manifest_text(manifest: Mapping) -> str:
    return json.dumps(manifest, indent=2, sort_keys=True) + "\n"


def _intact_manifest(text: str | None) -> dict | None:
    """The manifest if its bytes are exactly as written (its own SHA-256 matches)."""
    if text is None:
        return None
    try:
        manifest = json.loads(text)
        rest = {k: v for k, v in manifest.items() if k != _SELF}
    except (ValueError, AttributeError):
        return None
    digest = hashlib.sha256(_manifest_text(rest).encode()).hexdigest()
    if text != _manifest_text(manifest) or manifest.get(_SELF) != digest:
        return None
    listed = manifest.get("sha256")
    ok = isinstance(listed, dict) and all(isinstance(k, str) and isinstance(v, str)
                                          for k, v in listed.items())
    return manifest if ok else None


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
    # files that match their SHA256SUMS line but not the manifest (both edited?)
    unlike_manifest: list[str] = field(default_factory=list)
    # listed paths that are symlinks or other non-regular files (never read)
    not_regular: list[str] = field(default_factory=list)
    # listed paths that would leave the archive (never read)
    outside: list[str] = field(default_factory=list)
    duplicated: list[str] = field(default_factory=list)
    # listed in SHA256SUMS but not in the manifest, and the other way round
    not_in_manifest: list[str] = field(default_factory=list)
    not_in_sums: list[str] = field(default_factory=list)
    unreadable: list[str] = field(default_factory=list)
    # what is wrong with MANIFEST.json itself (absent, edited, unlisted), if anything
    manifest_problem: str = ""
    # the signature check: "" (none asked), else its one-line outcome
    signature: str = ""
    signature_ok: bool = True

    @property
    def ok(self) -> bool:
        """No problem found: every field but the verified list and the signature's text is
        a kind of problem (so a field added for a new check counts without more code)."""
        quiet = {"directory", "verified", "signature", "signature_ok"}
        return self.signature_ok and not any(getattr(self, f.name) for f in fields(self)
                                             if f.name not in quiet)

    @property
    def listed(self) -> int:
        return (len(self.verified) + len(self.changed) + len(self.missing)
                + len(self.wrong_sums) + len(self.unlike_manifest) + len(self.not_regular)
                + len(self.unreadable))

    def lines(self) -> list[str]:
        out = [f"MANIFEST {self.manifest_problem}"] if self.manifest_problem else []
        out += [f"CHANGED  {SUMS} (its line for {n} no longer matches that file, which "
                f"matches {MANIFEST})" for n in self.wrong_sums]
        out += [f"CHANGED  {n}" for n in self.changed]
        out += [f"CHANGED  {n} (matches its {SUMS} line but not the SHA-256 in {MANIFEST}: "
                f"the file and its line were both rewritten)" for n in self.unlike_manifest]
        out += [f"MISSING  {n}" for n in self.missing]
        out += [f"EXTRA    {n} (not listed in {SUMS})" for n in self.extra]
        out += [f"SYMLINK  {n} (not a regular file: never read)" for n in self.not_regular]
        out += [f"OUTSIDE  {SUMS} line for {n!r} (a path outside the archive: never read)"
                for n in self.outside]
        out += [f"DUPLICATE {SUMS} lines for {n}" for n in self.duplicated]
        out += [f"UNLISTED {n} (in {SUMS}, not in {MANIFEST})" for n in self.not_in_manifest]
        out += [f"UNLISTED {n} (in {MANIFEST}, not in {SUMS})" for n in self.not_in_sums]
        out += [f"UNREADABLE {n}" for n in self.unreadable]
        out += [f"MALFORMED {SUMS} line: {n}" for n in self.malformed]
        if self.signature:
            out.append(f"SIGNATURE {self.signature}")
        return out


def read_sums(path: str | Path) -> tuple[dict[str, str], list[str]]:
    """Parse a ``sha256sum`` file: (name -> hex digest, malformed lines)."""
    sums, bad, _ = _parse_sums(Path(path).read_text(encoding="utf-8"))
    return sums, bad


def _parse_sums(text: str) -> tuple[dict[str, str], list[str], list[str]]:
    """(name -> hex digest, malformed lines, names listed more than once)."""
    sums, bad, duplicated = {}, [], []
    for raw in text.splitlines():
        if not raw.strip():
            continue
        digest, sep, name = raw.partition("  ")
        name = name.lstrip("*")
        if (not sep or len(digest) != 64 or any(c not in "0123456789abcdef" for c in digest)
                or not name):
            bad.append(raw)
            continue
        if name in sums:
            duplicated.append(name)
        sums[name] = digest
    return sums, bad, sorted(set(duplicated))


def _tree(directory: Path) -> dict[str, str]:
    """Every entry below ``directory`` (never following a symlink): name -> "file",
    "symlink" or "other" (FIFO, device, socket); directories only as their contents."""
    found = {}
    for root, dirs, files in os.walk(directory, followlinks=False):
        base = Path(root).relative_to(directory)
        for name in [*dirs, *files]:
            rel = (base / name).as_posix()
            mode = os.lstat(Path(root) / name).st_mode
            if stat.S_ISLNK(mode):
                found[rel] = "symlink"
            elif stat.S_ISREG(mode):
                found[rel] = "file"
            elif not stat.S_ISDIR(mode):
                found[rel] = "other"
    return found


def _read_listed(directory: Path, name: str) -> bytes:
    """The bytes of a listed regular file (its last component not a symlink)."""
    fd = os.open(directory / name, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    with os.fdopen(fd, "rb") as fh:
        return fh.read()


def _sha256_listed(directory: Path, name: str, block: int = 1 << 20) -> str:
    h = hashlib.sha256()
    fd = os.open(directory / name, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    with os.fdopen(fd, "rb") as fh:
        while chunk := fh.read(block):
            h.update(chunk)
    return h.hexdigest()


def verify_archive(directory: str | Path, *, allowed_signers: str | Path | None = None
                   ) -> Verification:
    """Check every file of the archive ``directory`` against both ``SHA256SUMS`` and
    ``MANIFEST.json`` (and, with ``allowed_signers``, the manifest's signature).

    Reports files whose bytes changed, files listed but gone, files present but not
    listed (everything except ``SHA256SUMS``, the signature and Snakemake's
    ``.snakemake_timestamp`` must be listed, in both lists), symlinks and other
    non-regular files, listed paths outside the archive, duplicated and malformed lines,
    and a missing, edited or unlisted manifest.  No listed path outside the archive,
    symlink or FIFO is ever opened.  Raises :class:`ArchiveError` when there is no
    ``SHA256SUMS``.
    """
    directory = Path(directory)
    sums_file = directory / SUMS
    if not sums_file.is_file() or sums_file.is_symlink():
        raise ArchiveError(f"{directory}: no {SUMS} (a regular file); allowed: a directory "
                           f"written by 'snakemake archive' or 'geardyn archive'")
    try:
        text = _read_listed(directory, SUMS).decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ArchiveError(f"{sums_file}: cannot be read as a {SUMS} file ({exc})") from None
    sums, bad, duplicated = _parse_sums(text)
    result = Verification(directory, malformed=bad, duplicated=duplicated)
    result.outside = sorted(n for n in sums if not _safe_name(n))
    sums = {n: d for n, d in sums.items() if _safe_name(n)}
    tree = _tree(directory)

    manifest_text = None
    if tree.get(MANIFEST) == "file":
        try:
            manifest_text = _read_listed(directory, MANIFEST).decode("utf-8")
        except (OSError, UnicodeDecodeError):
            manifest_text = None
    manifest = _intact_manifest(manifest_text)
    if MANIFEST not in tree:
        result.manifest_problem = f"{MANIFEST} is missing: nothing to check the files against"
    elif manifest is None:
        result.manifest_problem = (f"{MANIFEST} is not as written (its own SHA-256, "
                                   f"{_SELF}, does not match)")
    elif MANIFEST not in sums:
        result.manifest_problem = f"{MANIFEST} is not listed in {SUMS}"
    recorded = {n: d for n, d in (manifest or {}).get("sha256", {}).items() if _safe_name(n)}
    if manifest is not None:
        recorded[MANIFEST] = hashlib.sha256(manifest_text.encode()).hexdigest()
        result.not_in_manifest = sorted(set(sums) - set(recorded))
        result.not_in_sums = sorted(set(recorded) - set(sums) - {MANIFEST})
        result.outside += sorted(n for n in manifest.get("sha256", {}) if not _safe_name(n)
                                 and n not in result.outside)

    for name in sorted(set(sums) | set(result.not_in_sums)):
        kind = tree.get(name)
        if kind is None:
            result.missing.append(name)
            continue
        if kind != "file":
            result.not_regular.append(name)
            continue
        try:
            actual = _sha256_listed(directory, name)
        except OSError as exc:
            result.unreadable.append(f"{name} ({exc.strerror or exc})")
            continue
        line, kept = sums.get(name), recorded.get(name)
        if line is None:              # listed in the manifest only (named already)
            if actual != kept:
                result.changed.append(name)
        elif manifest is None:        # nothing to cross-check against (named already)
            if actual != line:
                result.changed.append(name)
            elif name != MANIFEST:
                result.verified.append(name)
        elif actual == line == kept:
            result.verified.append(name)
        elif actual == kept:
            result.wrong_sums.append(name)
        elif actual == line and kept is not None:
            result.unlike_manifest.append(name)
        elif kept is not None or actual != line:
            result.changed.append(name)
        else:                         # in SHA256SUMS only (named already), matches it
            result.verified.append(name)
    listed = set(sums) | set(recorded) | UNLISTED
    for name, kind in sorted(tree.items()):
        if name in listed:
            continue
        (result.not_regular if kind != "file" else result.extra).append(name)
    if allowed_signers is not None:
        result.signature, result.signature_ok = verify_signature(directory, allowed_signers)
    return result


# ---- signatures (OpenSSH's ssh-keygen -Y sign / verify) -----------------------------

def _ssh_keygen() -> str:
    path = shutil.which("ssh-keygen")
    if path is None:
        raise ArchiveError("signing and checking a signature need ssh-keygen (OpenSSH); "
                           "install openssh-client")
    return path


def sign_manifest(directory: str | Path, key: str | Path) -> Path:
    """Sign ``MANIFEST.json`` of ``directory`` with the SSH private key ``key``: writes
    ``MANIFEST.json.sig`` (``ssh-keygen -Y sign``, namespace ``geardyn-archive``).  The
    manifest holds the SHA-256 of every file, so the signature covers the whole archive."""
    directory, key = Path(directory), Path(key)
    if not key.is_file():
        raise ArchiveError(f"--sign {key}: no such key file; allowed: an SSH private key "
                           "(ssh-keygen -t ed25519 -f KEY)")
    proc = subprocess.run([_ssh_keygen(), "-Y", "sign", "-q", "-f", str(key), "-n",
                           SIGNATURE_NAMESPACE, str(directory / MANIFEST)],
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=60)
    if proc.returncode != 0 or not (directory / SIGNATURE).is_file():
        reason = " ".join(proc.stderr.split())[:300] or f"exit status {proc.returncode}"
        raise ArchiveError(f"--sign {key}: ssh-keygen cannot sign with it ({reason})")
    return directory / SIGNATURE


def verify_signature(directory: str | Path, allowed_signers: str | Path) -> tuple[str, bool]:
    """Check ``MANIFEST.json.sig`` against ``allowed_signers`` (OpenSSH's format, "one
    principal and public key a line": ssh-keygen(1), ALLOWED SIGNERS); returns the
    one-line outcome and whether it is good.  The signer is the principal the file
    names for the signing key (``ssh-keygen -Y find-principals``)."""
    directory, signers = Path(directory), Path(allowed_signers)
    if not signers.is_file():
        raise ArchiveError(f"--signature {signers}: no such file; allowed: an OpenSSH "
                           "allowed-signers file ('<principal> <public key>' lines)")
    sig, manifest = directory / SIGNATURE, directory / MANIFEST
    if sig.is_symlink() or not sig.is_file():
        return f"{SIGNATURE} is missing: the archive is not signed", False
    if manifest.is_symlink() or not manifest.is_file():
        return f"{MANIFEST} is missing: nothing to check {SIGNATURE} against", False
    keygen = _ssh_keygen()
    found = subprocess.run([keygen, "-Y", "find-principals", "-s", str(sig), "-f", str(signers)],
                           capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=60)
    principals = found.stdout.split()
    if found.returncode != 0 or not principals:
        return f"{SIGNATURE}: not made by a key of {signers}", False
    with open(manifest, "rb") as fh:
        proc = subprocess.run([keygen, "-Y", "verify", "-f", str(signers), "-I", principals[0],
                               "-n", SIGNATURE_NAMESPACE, "-s", str(sig)], stdin=fh,
                              capture_output=True, text=True, timeout=60)
    if proc.returncode != 0:
        reason = " ".join((proc.stderr or proc.stdout).split())[:200]
        return f"{SIGNATURE}: does not match {MANIFEST} ({reason})", False
    return f"good: {MANIFEST} signed by {principals[0]} ({signers})", True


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


def _first_difference(a, b, where: str = "") -> str:
    """The dotted key of the first difference between two JSON values, and both values."""
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if a.get(key, ...) != b.get(key, ...):
                if key not in a or key not in b:
                    return (f"{where}{key} is {'absent' if key not in a else 'set'} in the "
                            f"dataset and {'absent' if key not in b else 'set'} in the config")
                return _first_difference(a[key], b[key], f"{where}{key}.")
    return f"{where.rstrip('.') or 'the config'}: {json.dumps(a)[:80]} in the dataset, " \
           f"{json.dumps(b)[:80]} in the config"


def run_archive(config, inputs, outputs, *, run_dir=None, log=None, command=None,
                sign_key=None, **_):
    """Entry point of the archive stage: archive ``inputs['files']`` (paths under
    ``run_dir``, default the parent of ``outputs['archive']``) with ``config`` and
    ``inputs['requirements']`` if given (signed with ``sign_key`` if given).

    Each dataset a stage declares (:func:`geardyn.stage.match_output`) must have been
    computed from ``config``: its provenance's config is the slice its stage takes from
    this config (:meth:`geardyn.stage.Stage.config`), so a dataset left from another config
    (a stale file, a copy from another run) is refused by name.  (That the run holds every
    dataset of its config is the caller's: the workflow's inputs, or ``geardyn archive``.)
    """
    from ..stage import match_output

    dest = Path(outputs["archive"])
    run_dir = Path(run_dir) if run_dir is not None else dest.parent
    files = {}
    for f in inputs["files"]:
        p = Path(f)
        name = p.relative_to(run_dir) if p.is_relative_to(run_dir) else Path("other") / p.name
        files[name.as_posix()] = f
    slices = {}
    for name in files:
        found = match_output(name) if name.endswith(".nc") else None
        if found is None:
            continue
        stage, _, wildcards = found
        try:
            slices[name] = json.loads(json.dumps(stage.config(config, **wildcards)))
        except (KeyError, GeardynError) as exc:   # e.g. a sweep this config does not have
            raise ArchiveError(f"archive member {name} ({files[name]}): not a product of "
                               f"this config ({type(exc).__name__}: {exc}); remove it or "
                               "archive with the config it was made with") from None
    requirements = list(inputs.get("requirements") or [])
    out = build_archive(dest, files, config=config,
                        requirements=requirements[0] if requirements else None,
                        command=command or "snakemake archive", sign_key=sign_key,
                        configs=slices)
    if log:
        log.info("archived %d products to %s", len(files), out)
    return out
