"""Compile options of the kernel and the validity of its numba cache.

The kernel's jitted functions inline each other across modules (:mod:`.rhs`,
:mod:`.crossing`, :mod:`.scalar_driver`, :mod:`.simd`, :mod:`.friction_models` and
``continuation.gear``), but numba invalidates a cached function only when its own source
file changes: an edit of the right-hand side would leave the drivers' cached machine code
running the old one.  So the cache entries of functions in ``geardyn/dynamics`` and
``geardyn/continuation`` are stamped with a digest of every source file of
``geardyn/dynamics`` as well; any edit there recompiles them.

Their stamp is content, not numba's (mtime, size) of the file: a fresh clone or a copy of
the tree with the same sources finds the entries, one with other sources misses.  Under
``NUMBA_CACHE_DIR`` the entries of every compiled function of ``geardyn`` are filed by
package directory (``geardyn.dynamics``, ``geardyn.analysis``), not by absolute path, so
every clone and copy of the tree shares one cache: ``scripts/numba-cache.sh`` keeps it in
the user's cache directory, so a clone whose kernel sources are unchanged compiles nothing.
A tree imported under another package name (``geardyn_before``, benchmarks' ``--before``)
gets folders of its own.
Each version of the sources has entries of its own (the stamp is part of their file names),
so switching between versions recompiles each only once (~5 MB of entries per version).

A cache entry is machine code that a process loads and runs unchecked: numba reads a
truncated or bit-flipped ``.nbi``/``.nbc`` either with a traceback (``UnpicklingError``,
``EOFError``, LLVM's "Invalid abbrev number") on every later run, or, for a flip inside
the object code, silently (measured: a flipped byte in the middle of an ``.nbc`` loaded and
ran).  So every entry of a ``geardyn`` function carries a SHA-256 of its bytes
(:class:`_VerifiedCacheFile`), and an entry that fails it or fails to load is removed with a
one-line notice on stderr and compiled afresh (:class:`_GuardedFunctionCache`); a cache
that cannot be written is a notice too, never a failed command.  This entry format is part
of the entries' file names (``_ENTRY_FORMAT``), so trees without it (numba's own format)
never read or remove these entries, nor these trees theirs.
"""

from __future__ import annotations

import functools
import glob
import hashlib
import os
import pickle
import sys
from pathlib import Path

from numba.core import caching, config, dispatcher

# Strict IEEE arithmetic (no fastmath): a trajectory's bits do not depend on its batch
# position, batch size or thread count, so any decomposition of a sweep gives the same data.
_JIT = dict(nogil=True, cache=True, error_model="numpy")

# In every entry's file name (the disambiguator): entries are SHA-256-prefixed pickles
# (_VerifiedCacheFile), which numba's own reader would take for corrupt pickles.
_ENTRY_FORMAT = "sha256-prefixed-1"

_DYNAMICS = Path(__file__).resolve().parent
_STAMPED = (_DYNAMICS, _DYNAMICS.parent / "continuation")


@functools.cache
def sources_digest() -> str:
    """SHA-256 of the contents of every ``*.py`` file of ``geardyn/dynamics``."""
    h = hashlib.sha256()
    for path in sorted(_DYNAMICS.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


_PACKAGE = _DYNAMICS.parent


@functools.cache
def _content_digest(py_file: str) -> str:
    return hashlib.sha256(Path(py_file).read_bytes()).hexdigest()


class _ContentStamp:
    """Stamp: SHA-256 of the file, and for the kernel's files the digest of all of
    ``geardyn/dynamics``; for the files of the ``geardyn`` package (``_serves``)."""

    @staticmethod
    def _serves(folder: Path) -> bool:
        return folder == _PACKAGE or _PACKAGE in folder.parents

    def get_source_stamp(self):
        path = Path(self._py_file).resolve()
        own = _content_digest(str(path))
        return (own, sources_digest()) if path.parent in _STAMPED else (own,)

    def get_disambiguator(self):
        # the stamp in the entry's file names: numba keeps one stamp per index file and
        # drops the entries of any other on its next save, so two versions of the sources
        # (a branch, a --before tree) would evict each other's compilations
        stamp = hashlib.sha256("\0".join((*self.get_source_stamp(), _ENTRY_FORMAT))
                               .encode()).hexdigest()
        return f"{super().get_disambiguator()}-{stamp[:16]}"

    @classmethod
    def from_function(cls, py_func, py_file):
        if not cls._serves(Path(py_file).resolve().parent):
            return None
        return super().from_function(py_func, py_file)


class _UserDirLocator(_ContentStamp, caching.UserProvidedCacheLocator):
    """NUMBA_CACHE_DIR, with the content stamp, in a folder named by the importing package
    and the package directory (``geardyn.dynamics``)."""

    def __init__(self, py_func, py_file):
        super().__init__(py_func, py_file)
        # a second tree imported beside this one (a benchmark's --before tree, as package
        # geardyn_before) files its entries apart: their index keys pickle its types by
        # module name, and this tree's processes could no longer read a shared index
        package = py_func.__module__.partition(".")[0]
        self._cache_path = os.path.join(os.path.abspath(config.CACHE_DIR),
                                        self.get_suitable_cache_subpath(py_file, package))

    @classmethod
    def get_suitable_cache_subpath(cls, py_file, package="geardyn"):
        return f"{package}." + Path(py_file).resolve().parent.name


class _InTreeLocator(_ContentStamp, caching.InTreeCacheLocator):
    """``__pycache__`` next to the source, with the content stamp (the kernel's files
    only; the others keep numba's own locator)."""

    @staticmethod
    def _serves(folder: Path) -> bool:
        return folder in _STAMPED


class CorruptCacheEntry(Exception):
    """A cache file whose bytes no longer match the SHA-256 written with them."""


class _VerifiedCacheFile(caching.IndexDataCacheFile):
    """numba's index and data files, each pickle prefixed with the SHA-256 of its bytes,
    verified before it is unpickled: a truncated or altered entry is never loaded (nor
    its machine code run), it raises :class:`CorruptCacheEntry` naming the file."""

    _DIGEST_SIZE = hashlib.sha256().digest_size

    def _dump(self, obj):
        payload = super()._dump(obj)
        return hashlib.sha256(payload).digest() + payload

    @classmethod
    def _verified(cls, data: bytes, path: str) -> bytes:
        digest, payload = data[:cls._DIGEST_SIZE], data[cls._DIGEST_SIZE:]
        if len(digest) < cls._DIGEST_SIZE or hashlib.sha256(payload).digest() != digest:
            raise CorruptCacheEntry(f"{os.path.basename(path)} is truncated or altered (its "
                                    "SHA-256 does not match its bytes)")
        return payload

    def _load_index(self):
        # numba's _load_index, with the payload verified before it is unpickled
        try:
            with open(self._index_path, "rb") as f:
                version = pickle.load(f)
                data = f.read()
        except FileNotFoundError:
            return {}
        if version != self._version:
            return {}
        stamp, overloads = pickle.loads(self._verified(data, self._index_path))
        caching._cache_log("[cache] index loaded from %r", self._index_path)
        return overloads if stamp == self._source_stamp else {}

    def _load_data(self, name):
        path = self._data_path(name)
        with open(path, "rb") as f:
            data = f.read()
        tup = pickle.loads(self._verified(data, path))
        caching._cache_log("[cache] data loaded from %r", path)
        return tup


class _GuardedFunctionCache(caching.FunctionCache):
    """numba's per-function cache; for the functions of ``geardyn`` (content-stamped
    locators) with verified entries, and a load or save failure is a notice, not an error.

    A failed load removes the function's index and data files (they are all suspect, and
    a corrupt index would fail the next save as well) and returns a miss, so numba
    compiles afresh and saves a good entry: the next run loads it without a notice.
    """

    def __init__(self, py_func):
        super().__init__(py_func)
        self._guarded = isinstance(self._impl.locator, _ContentStamp)
        if self._guarded:
            self._cache_file = _VerifiedCacheFile(
                cache_path=self._cache_path, filename_base=self._impl.filename_base,
                source_stamp=self._impl.locator.get_source_stamp())

    def _function(self) -> str:
        return f"{self._py_func.__module__}.{self._py_func.__qualname__}"

    def load_overload(self, sig, target_context):
        if not self._guarded:
            return super().load_overload(sig, target_context)
        try:
            return super().load_overload(sig, target_context)
        except Exception as exc:  # noqa: BLE001 - any failure to load is a bad entry
            removed = self._remove_entries()
            _notice(f"numba cache entry of {self._function()} in {self._cache_path} is "
                    f"unreadable ({_reason(exc)}): removed {len(removed)} file(s) "
                    f"{' '.join(removed)}; compiling it afresh")
            return None

    def save_overload(self, sig, data):
        if not self._guarded:
            return super().save_overload(sig, data)
        try:
            return super().save_overload(sig, data)
        except Exception as exc:  # noqa: BLE001 - the compiled code runs all the same
            _notice(f"numba cache entry of {self._function()} not saved in "
                    f"{self._cache_path} ({_reason(exc)}); it is compiled again next run")

    def _remove_entries(self) -> list[str]:
        base = os.path.join(self._cache_path, glob.escape(self._impl.filename_base))
        removed = []
        for path in sorted(glob.glob(base + ".nbi") + glob.glob(base + ".*.nbc")):
            try:
                os.unlink(path)
                removed.append(os.path.basename(path))
            except FileNotFoundError:
                pass   # another process removed it first
            except OSError as exc:
                _notice(f"numba cache file {path} cannot be removed ({_reason(exc)})")
        return removed


def _reason(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text[:200]}" if text else type(exc).__name__


def _notice(message: str) -> None:
    print(f"geardyn: {message}", file=sys.stderr, flush=True)


if _UserDirLocator not in caching.CacheImpl._locator_classes:
    caching.CacheImpl._locator_classes[:0] = [_UserDirLocator, _InTreeLocator]
# Dispatcher.enable_caching (what ``cache=True`` calls when a function is decorated) looks
# the class up here; this module is imported before any geardyn function is decorated.
dispatcher.FunctionCache = _GuardedFunctionCache
