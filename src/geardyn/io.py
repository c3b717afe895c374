"""The one NetCDF writer of the pipeline: CF-1.11 attributes, provenance, atomic write.

Every dataset geardyn produces goes through :func:`write_dataset`, which

* refuses a variable or coordinate without a non-empty string ``units`` and
  ``long_name`` (``"1"`` is the unit of a dimensionless quantity, CF-1.11 §3.1; string
  labels need only ``long_name``), so no dataset leaves without them;
* adds the global CF attributes (``Conventions``, ``title``, ``institution``, ``source``,
  ``history``, ``references``; CF-1.11 §2.6.2) and the provenance: geardyn version, git
  commit, the config subtree used (JSON), solver settings (JSON), package versions and
  the command;
* stores a *string* dimension coordinate (e.g. ``direction = ["up", "down"]``), which
  CF-1.11 §1.3/§5 does not allow as a coordinate variable (it must be numeric and
  monotonic), as a string-valued auxiliary coordinate (a CF label, §6.1) on the
  dimension ``<name>_index``: plain ``xarray.open_dataset`` then shows the labels
  (``da.plot(hue="direction")`` has the legend "up", "down") and :func:`read_dataset`
  makes them the dimension coordinate again;
* compresses every numeric array losslessly (zlib level 4 with byte shuffle) and adds
  HDF5 Fletcher-32 checksums, so corruption of a chunk is detected when it is read;
* stores a SHA-256 of every variable's values (``geardyn_data_sha256``) in the
  provenance; :func:`read_dataset` recomputes it, so a truncated or altered upstream
  dataset stops the reading stage with one line naming the file and what to do, instead
  of an HDF error or silently wrong data (the digest depends on the data only, so the
  write stays byte-reproducible);
* writes to a temporary file in the target directory, flushes it to disk (``fsync``)
  and renames it into place (``os.replace`` is atomic on POSIX), so a crash never
  leaves a partial file under the final name (:func:`atomic_output`, shared by every
  writer of the package).  The file gets the ordinary permissions of the umask.

Every output of the package (datasets, CSV and text, figures, JSON) is written through
:func:`atomic_output`, so all of them share one rule (:func:`check_output`): an output is a
regular file, new or existing, in a directory that can take a new file.  A device node
(``/dev/full``), a FIFO, a socket or a directory under the output's name is refused
without being opened or replaced (``os.replace`` would have put a regular file in place of
the device node); a failed write (no space, quota, read-only file system, file-size
limit, permission) is a :class:`~geardyn.errors.OutputError` naming the path and the
cause, and leaves no file behind.  The temporary's name holds its writer (host, pid
namespace, pid and a random token), so two writers of one target never share a temporary
and a writer removes another's only when that writer provably no longer runs (same host
and pid namespace, pid gone): two runs of a study side by side (which scripts/snakemake.sh
refuses, but a user may start snakemake twice) cannot delete each other's temporaries.

Nothing time-dependent is written unless ``SOURCE_DATE_EPOCH`` is set (then as
``date_created`` and as the timestamp of the ``history`` line): the same config gives
the same data and attributes.
"""

from __future__ import annotations

import errno
import glob
import hashlib
import json
import os
import secrets
import socket
import stat
import subprocess
import sys
from contextlib import contextmanager
from datetime import datetime, timezone
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator, Mapping

import numpy as np

if TYPE_CHECKING:  # imported where a dataset is opened: the Snakefile's parse reads none
    import xarray as xr

from . import __version__
from .errors import DatasetError, OutputError

CONVENTIONS = "CF-1.11"
PAPER_REFERENCE = (
    "Study reproduced: 'Influence of tooth surface friction on the non-linear bifurcation "
    "characteristics of a multi-clearance gear drive', Advances in Mechanical Engineering "
    "(2020), doi:10.1177/1687814020937500"
)
_PACKAGES = ("numpy", "scipy", "numba", "xarray", "netCDF4", "matplotlib", "snakemake")
# Dimension of a string label coordinate on disk (see module docstring).
LABEL_DIM_SUFFIX = "_index"
# Older files hold labels as integer CF flags marked by this attribute (still read).
_LEGACY_LABELS_ATTR = "geardyn_labels"
_COMPRESSION = {"zlib": True, "complevel": 4, "shuffle": True, "fletcher32": True}
_DIGEST_ATTR = "geardyn_data_sha256"
# errno values that an OSError of a write carries (netCDF4 also raises OSError with
# negative netCDF codes, e.g. -101 for an HDF error, which say nothing of the cause)
_ERRNOS = frozenset(errno.errorcode)


@lru_cache(maxsize=1)
def git_commit() -> str:
    """Commit of the source tree geardyn runs from, ``-dirty`` if src/ is modified,
    else 'unknown' (no git, or not a checkout).  Cached for the process."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                                text=True, timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "."], cwd=here.parent,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return commit + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def package_versions() -> dict[str, str]:
    """Versions of Python, geardyn and the numerical packages that shape the data, and
    numpy's SIMD code paths on this machine (``numpy_cpu_dispatch``: its baseline and the
    dispatch targets in use; their transcendental functions differ in the last bits, so
    the data do: docs/archive.md, "Rerunning elsewhere")."""
    out = {"python": sys.version.split()[0], "geardyn": __version__}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    out["numpy_cpu_dispatch"] = _numpy_cpu_dispatch()
    return out


def _numpy_cpu_dispatch() -> str:
    """e.g. "X86_V2 + X86_V3 X86_V4 AVX512_ICL" (NPY_DISABLE_CPU_FEATURES removes targets)."""
    try:
        from numpy._core._multiarray_umath import (__cpu_baseline__, __cpu_dispatch__,
                                                   __cpu_features__)
    except ImportError:   # numpy's private names moved: say so rather than guess
        return "unknown"
    active = [t for t in __cpu_dispatch__ if __cpu_features__.get(t)]
    return " ".join(__cpu_baseline__[-1:] + ["+"] + active)


def _jsonable(value: Any) -> Any:
    """``json.dumps`` fallback for numpy scalars/arrays and paths in config subtrees."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"config/solver value {value!r} of type {type(value).__name__} "
                    f"cannot be stored as JSON")


def _to_json(value: Mapping[str, Any] | None) -> str:
    return json.dumps(value or {}, sort_keys=True, default=_jsonable)


def _check_cf(ds: xr.Dataset) -> None:
    """Every variable and coordinate needs non-empty string ``units`` and ``long_name``
    (string labels only ``long_name``: a unit means nothing for them, CF-1.11 §3.1)."""
    problems = []
    for name, var in {**ds.coords, **ds.data_vars}.items():
        for attr in ("long_name",) if var.dtype.kind in "USO" else ("units", "long_name"):
            value = var.attrs.get(attr)
            if value is None:
                problems.append(f"{name}: no {attr}")
            elif not isinstance(value, str) or not value.strip():
                problems.append(f"{name}: {attr} = {value!r} (allowed: a non-empty string)")
    if problems:
        raise ValueError("dataset variables lack CF attributes (units '1' for dimensionless): "
                         + "; ".join(problems))


def _check_attr_value(owner: str, key: str, value: Any) -> None:
    ok = isinstance(value, (str, int, float, np.number, np.ndarray, list, tuple))
    if isinstance(value, (bool, np.bool_)) or not ok:
        raise ValueError(f"attribute '{key}' of {owner}: value {value!r} of type "
                         f"{type(value).__name__} cannot be stored in NetCDF; allowed: a "
                         f"string, a number or a list of numbers")


def default_command() -> str:
    """The command that is producing data: inside a Snakemake ``script:`` the rule, its
    wildcards and outputs (the script's own file name is a random temporary); else argv."""
    smk = getattr(sys.modules.get("__main__"), "snakemake", None)
    if smk is not None and getattr(smk, "rule", None):
        wildcards = ", ".join(f"{k}={v}" for k, v in dict(smk.wildcards.items()).items())
        return (f"snakemake rule {smk.rule}" + (f" ({wildcards})" if wildcards else "")
                + " -> " + " ".join(map(str, smk.output)))
    return " ".join([Path(sys.argv[0]).name, *sys.argv[1:]])


def provenance_attrs(*, config: Mapping[str, Any] | None, solver: Mapping[str, Any] | None,
                     command: str | None) -> dict[str, str]:
    """Provenance attributes (all strings) that travel inside every dataset."""
    cmd = command if command is not None else default_command()
    return {
        "geardyn_version": __version__,
        "git_commit": git_commit(),
        "config_json": _to_json(config),
        "solver_json": _to_json(solver),
        "package_versions_json": json.dumps(package_versions(), sort_keys=True),
        "command": cmd,
    }


def _encode_string_dims(ds: xr.Dataset) -> xr.Dataset:
    """String dimension coordinates -> CF label coordinates on ``<name>_index``."""
    for name in list(ds.dims):
        if name not in ds.coords or ds[name].dtype.kind not in "USO":
            continue
        labels = [str(v) for v in ds[name].values]
        if not all(labels) or len(set(labels)) != len(labels):
            raise ValueError(f"coordinate '{name}': labels {labels!r} must be distinct and "
                             f"non-empty")
        ds = ds.drop_indexes(name).rename_dims({name: name + LABEL_DIM_SUFFIX})
        ds[name] = ds[name].astype(object)   # variable-length strings, not char arrays
    return ds


def _decode_string_dims(ds: xr.Dataset) -> xr.Dataset:
    """Inverse of :func:`_encode_string_dims` (used by :func:`read_dataset`); also reads
    the integer index with ``flag_meanings`` that older geardyn files hold instead."""
    for name in list(ds.coords):
        dims = ds[name].dims
        if dims == (name + LABEL_DIM_SUFFIX,) and ds[name].dtype.kind in "USO":
            ds = ds.swap_dims({dims[0]: name})
            continue
        attrs = dict(ds[name].attrs)
        if attrs.pop(_LEGACY_LABELS_ATTR, None) is None:
            continue
        labels = np.array(attrs.pop("flag_meanings").split())
        attrs.pop("flag_values", None)
        ds = ds.assign_coords({name: (ds[name].dims, labels[ds[name].values], attrs)})
    return ds


def _encoding(ds: xr.Dataset) -> dict[str, dict]:
    encoding: dict[str, dict] = {}
    for name, var in {**ds.coords, **ds.data_vars}.items():
        enc: dict[str, Any] = {}
        if var.dtype.kind in "biuf" and var.ndim > 0:
            enc.update(_COMPRESSION)
        if var.dtype.kind == "f":
            # NaN marks "not computed / diverged"; no fill value is needed (CF §2.5.1).
            enc["_FillValue"] = None
        encoding[name] = enc
    return encoding


def _fsync_dir(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


# ---- outputs: one rule for every file the package writes -----------------------------

_SPECIAL = ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"),
            (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
            (stat.S_ISSOCK, "a socket"))
_ALLOWED = "allowed: a regular file (new or existing) in a writable directory"
# Bytes appended to a temporary whose write failed inside a library (netCDF-C/HDF5 say
# only "HDF error"), to learn the errno: more than any single write of a geardyn dataset.
_PROBE_BYTES = 16 << 20


def _kind(mode: int) -> str | None:
    return next((name for test, name in _SPECIAL if test(mode)), None)


def refuse_special(path: str | Path, what: str = "output", *,
                   directory_ok: bool = False) -> None:
    """Refuse an output path that names something other than a regular file (a device
    node, FIFO, socket or, unless ``directory_ok``, a directory; after symlinks): it is
    neither opened (a FIFO would block) nor replaced.  A missing path is fine.  Cheap:
    :meth:`geardyn.stage.Stage.run` runs it before the computation too, so a bad
    ``--out`` fails at once rather than after minutes of work."""
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return   # (a file above it: check_output names that)
    except OSError as exc:
        raise output_failure(path, exc, what) from None
    kind = _kind(mode)
    if kind and not (directory_ok and stat.S_ISDIR(mode)):
        raise OutputError(f"{what} {path}: is {kind}, left untouched; {_ALLOWED}")


def check_output(path: str | Path, what: str = "output") -> Path:
    """The output rule (see the module docstring): ``path`` is a regular file or absent
    (:func:`refuse_special`), and its directory exists (created if missing) and is a
    directory.  Whether the directory takes a file is learnt by creating the temporary,
    which gives the real cause (root passes every permission test)."""
    path = Path(path)
    refuse_special(path, what)
    parent = path.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise OutputError(f"{what} {path}: {parent} (or a folder above it) is not a "
                          f"directory; {_ALLOWED}") from None
    except OSError as exc:
        raise output_failure(parent, exc, f"directory of {what} {path}") from None
    return path


def output_failure(path: str | Path, exc: OSError, what: str = "output") -> OutputError:
    """One line for a failed write of ``path``: its cause by errno, and what to do."""
    path = Path(path)
    where = path.parent if str(path.parent) else Path(".")
    code = exc.errno
    name = errno.errorcode.get(code, str(code))
    if code == errno.ENOSPC:
        cause = f"no space left on {where} (ENOSPC); free space and run again"
    elif code == getattr(errno, "EDQUOT", None):
        cause = f"disk quota exceeded on {where} (EDQUOT); free space and run again"
    elif code == errno.EROFS:
        cause = f"{where} is on a read-only file system (EROFS); {_ALLOWED}"
    elif code == errno.EFBIG:
        import resource

        soft = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
        limit = ("unlimited" if soft == resource.RLIM_INFINITY else f"{soft} bytes")
        cause = (f"file too large (EFBIG): the process's file-size limit (ulimit -f: "
                 f"{limit}) or the file system's maximum; raise it or write elsewhere")
    elif code in (errno.EACCES, errno.EPERM):
        cause = f"permission denied in {where} ({name}); {_ALLOWED}"
    elif code == errno.ENOENT and where.is_dir():
        cause = (f"{where} takes no new files (ENOENT: a virtual file system such as "
                 f"/proc?); {_ALLOWED}")
    else:
        cause = f"{os.strerror(code) if code else exc} ({name}); {_ALLOWED}"
    return OutputError(f"{what} {path}: cannot be written: {cause}; nothing was written")


@lru_cache(maxsize=1)
def _writer_host() -> str:
    """This machine and pid namespace in a temporary's name: a pid means something only
    on the host and in the namespace that issued it."""
    host = "".join(c if c.isalnum() or c == "-" else "-" for c in socket.gethostname())
    try:
        ns = os.readlink("/proc/self/ns/pid").strip("pid:[]")
    except OSError:
        ns = "0"
    return f"{host or 'host'}.{ns}"


def temporary_path(path: str | Path) -> Path:
    """A fresh temporary name beside ``path``: ``.<name>.<host>.<pidns>.<pid>.<token>.part``."""
    path = Path(path)
    return path.parent / (f".{path.name}.{_writer_host()}.{os.getpid()}."
                          f"{secrets.token_hex(4)}.part")


def _stale(temporary: Path, target: Path) -> bool:
    """Whether ``temporary`` (a ``.<target>.*.part`` file) provably has no live writer:
    its name says this host and pid namespace and a pid that no longer runs.  Any other
    name (another host, an older geardyn's random name) is left alone."""
    middle = temporary.name[len(f".{target.name}."):-len(".part")]
    host, _, rest = middle.rpartition(".")        # rest: the token
    host, _, pid = host.rpartition(".")
    if host != _writer_host() or not pid.isdigit() or not rest or int(pid) == os.getpid():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except OSError:   # EPERM: it runs, as another user
        return False
    return False


def remove_stale_temporaries(path: str | Path) -> list[Path]:
    """Remove the temporaries of ``path`` left by writers that were killed (SIGKILL,
    power loss) and return them; a live writer's temporary is never touched."""
    path = Path(path)
    removed = []
    for temporary in path.parent.glob(f".{glob.escape(path.name)}.*.part"):
        if _stale(temporary, path):
            temporary.unlink(missing_ok=True)
            removed.append(temporary)
    return removed


def _errno_of_failed_write(temporary: Path) -> OSError | None:
    """The errno behind a write that failed inside a library which reports none (netCDF:
    "NetCDF: HDF error"): append zeros to the temporary until the kernel says why (a full
    disk, a quota, the file-size limit) or ``_PROBE_BYTES`` fit; None then."""
    block = bytes(1 << 20)
    try:
        fd = os.open(temporary, os.O_WRONLY | os.O_APPEND)
    except OSError as exc:
        return exc
    try:
        for _ in range(_PROBE_BYTES // len(block)):
            os.write(fd, block)
        os.fsync(fd)
    except OSError as exc:
        return exc
    finally:
        os.close(fd)
    return None


@contextmanager
def atomic_output(path: str | Path, what: str = "output") -> Iterator[Path]:
    """Write ``path`` atomically: yields a new, empty temporary file beside it (created
    here, permissions of the umask) for the caller to fill; on success it is flushed to
    disk and renamed onto ``path``, and killed writers' temporaries of ``path`` are removed
    (:func:`remove_stale_temporaries`).  On any failure the temporary is removed and
    ``path`` is as before; an ``OSError`` of the write becomes one
    :class:`~geardyn.errors.OutputError` naming ``path`` and the cause."""
    path = check_output(path, what)
    temporary = temporary_path(path)
    try:
        os.close(os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666))
    except OSError as exc:
        raise output_failure(path, exc, what) from None
    try:
        yield temporary
        with open(temporary, "rb") as fh:
            os.fsync(fh.fileno())
        refuse_special(path, what)   # nothing took its place meanwhile
        os.replace(temporary, path)
    except OSError as exc:
        temporary.unlink(missing_ok=True)
        if isinstance(exc, OutputError) or exc.errno not in _ERRNOS:
            raise
        raise output_failure(path, exc, what) from None
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
    _fsync_dir(path.parent)
    remove_stale_temporaries(path)


def write_text(path: str | Path, text: str, what: str = "output") -> Path:
    """Write ``text`` (UTF-8, newlines as given) to ``path`` by :func:`atomic_output`."""
    with atomic_output(path, what) as temporary:
        with open(temporary, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
    return Path(path)


def data_digest(ds: xr.Dataset) -> str:
    """SHA-256 over the names, shapes and values of every variable of ``ds``, as written
    (before :func:`read_dataset` restores string labels)."""
    h = hashlib.sha256()
    for name in sorted(map(str, ds.variables)):
        values = np.asarray(ds.variables[name].values)
        h.update(f"{name}\0{values.shape}\0".encode())
        if values.dtype.kind in "USO":
            h.update("\0".join(map(str, values.ravel())).encode())
        else:
            h.update(np.ascontiguousarray(values, dtype=values.dtype.newbyteorder("<")).tobytes())
    return h.hexdigest()


def write_dataset(ds: xr.Dataset, path: str | Path, *, title: str,
                  config: Mapping[str, Any] | None = None,
                  solver: Mapping[str, Any] | None = None,
                  command: str | None = None, comment: str | None = None) -> Path:
    """Write ``ds`` to ``path`` as CF-1.11 NetCDF-4 with provenance, atomically.

    Parameters
    ----------
    ds : dataset whose variables and coordinates all carry ``units`` and ``long_name``.
    path : final file name; its directory is created.
    title : one-line CF ``title``.
    config : the configuration subtree that determined the data (stored as JSON).
    solver : solver settings (stored as JSON).
    command : the command that produced the file (default: this process's argv).
    comment : optional CF ``comment``.

    Returns the path.  Raises ``ValueError`` naming the variable or attribute that
    cannot be written as CF (missing units/long_name, boolean or mapping attributes).
    """
    _check_cf(ds)
    if not isinstance(title, str) or not title.strip():
        raise ValueError(f"title {title!r}: allowed: a non-empty one-line string")
    for key, value in ds.attrs.items():
        _check_attr_value("the dataset", key, value)
    for name, var in {**ds.coords, **ds.data_vars}.items():
        for key, value in var.attrs.items():
            _check_attr_value(f"variable '{name}'", key, value)
    path = check_output(path)

    out = _encode_string_dims(ds.copy())
    for var in out.variables.values():
        var.encoding = {}  # encodings inherited from a source file must not leak in
    prov = provenance_attrs(config=config, solver=solver, command=command)
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    stamp = (datetime.fromtimestamp(int(epoch), timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
             if epoch else None)
    line = f"{stamp + ': ' if stamp else ''}geardyn {__version__}: {prov['command']}"
    previous = ds.attrs.get("history")
    out.attrs = {
        **ds.attrs,
        "Conventions": CONVENTIONS,
        "title": title,
        "institution": "geardyn study pipeline",
        "source": f"geardyn {__version__} (git {prov['git_commit']})",
        "history": f"{previous}\n{line}" if previous else line,
        "references": PAPER_REFERENCE,
        **prov,
    }
    if comment:
        out.attrs["comment"] = comment
    if stamp:
        out.attrs["date_created"] = stamp
    out.attrs[_DIGEST_ATTR] = data_digest(out)

    with atomic_output(path) as tmp:
        try:
            out.to_netcdf(tmp, format="NETCDF4", engine="netcdf4", encoding=_encoding(out))
        except (OSError, RuntimeError) as exc:
            # netCDF-C reports a failed write as "NetCDF: HDF error" without its errno, or
            # with a stale one (measured: EACCES for a full disk): a plain write finds it
            cause = _errno_of_failed_write(tmp)
            if cause is not None:
                raise cause from None
            if getattr(exc, "errno", None) in _ERRNOS:
                raise
            reason = " ".join(str(exc).split())[:200] or type(exc).__name__
            raise OutputError(f"output {path}: cannot be written ({reason}); nothing was "
                              "written") from None
    return path


def read_dataset(path: str | Path) -> xr.Dataset:
    """Open a geardyn dataset fully into memory (the file is closed on return).

    String label coordinates stored by :func:`write_dataset` on ``<name>_index`` come
    back as the dimension coordinate ``name``.  A file that does not open or whose data no
    longer match the digest in its provenance raises :class:`DatasetError` naming it
    (delete it and rerun).
    """
    import xarray as xr

    advice = "it is truncated or corrupt: delete it and run the same command again"
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except FileNotFoundError:
        raise
    except (OSError, RuntimeError, ValueError, KeyError) as exc:
        reason = " ".join(str(exc).split())[:200] or type(exc).__name__
        raise DatasetError(f"dataset {path} is not a readable NetCDF dataset ({reason}); "
                           f"{advice}") from None
    stored = ds.attrs.get(_DIGEST_ATTR)
    if stored is not None and stored != data_digest(ds):
        raise DatasetError(f"dataset {path} does not match the data checksum in its "
                           f"provenance ({_DIGEST_ATTR}); {advice}")
    return _decode_string_dims(ds)


def sweep_dim(ds: xr.Dataset) -> str:
    """Dimension of the swept values: the integer ``value`` index of a sweep chunk, else
    the swept parameter (attribute ``parameter``, e.g. ``omega``) of a bifurcation dataset."""
    return "value" if "value" in ds.dims else ds.attrs["parameter"]


def config_of(ds: xr.Dataset) -> dict:
    """The config subtree stored in a dataset's provenance."""
    return json.loads(ds.attrs.get("config_json", "{}"))


def solver_of(ds: xr.Dataset) -> dict:
    """The solver settings stored in a dataset's provenance."""
    return json.loads(ds.attrs.get("solver_json", "{}"))


def decoded(ds: xr.Dataset) -> xr.Dataset:
    """A geardyn dataset in the layout :func:`read_dataset` returns, whether it is that
    already (in memory, or read by it) or was opened by plain ``xarray.open_dataset``
    (string labels on ``<name>_index`` dimensions)."""
    return _decode_string_dims(ds)
