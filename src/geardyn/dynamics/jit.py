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
"""

from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path

from numba.core import caching, config

# Strict IEEE arithmetic (no fastmath): a trajectory's bits do not depend on its batch
# position, batch size or thread count, so any decomposition of a sweep gives the same data.
_JIT = dict(nogil=True, cache=True, error_model="numpy")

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
        stamp = hashlib.sha256("\0".join(self.get_source_stamp()).encode()).hexdigest()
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


if _UserDirLocator not in caching.CacheImpl._locator_classes:
    caching.CacheImpl._locator_classes[:0] = [_UserDirLocator, _InTreeLocator]
