"""Compile options of the kernel and the validity of its numba cache.

The kernel's jitted functions inline each other across modules (:mod:`.rhs`,
:mod:`.crossing`, :mod:`.scalar_driver`, :mod:`.simd`, :mod:`.variants` and
``continuation.gear``), but numba invalidates a cached function only when its own source
file changes: an edit of the right-hand side would leave the drivers' cached machine code
running the old one.  So the cache entries of functions in ``geardyn/dynamics`` and
``geardyn/continuation`` are stamped with a digest of every source file of
``geardyn/dynamics`` as well; any edit there recompiles them.

Under ``NUMBA_CACHE_DIR`` their entries are filed by package directory
(``geardyn.dynamics``), not by absolute path, so copies of the tree with the same sources
(the test suite's repository copies, a second clone) compile the kernel once between them;
the stamps (numba's hash of the file's content, and the digest) keep a copy whose sources
differ from using them.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

from numba.core import caching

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


class _KernelStamp:
    def get_source_stamp(self):
        return super().get_source_stamp(), sources_digest()

    @classmethod
    def from_function(cls, py_func, py_file):
        if Path(py_file).resolve().parent not in _STAMPED:
            return None
        return super().from_function(py_func, py_file)


class _UserDirLocator(_KernelStamp, caching.UserProvidedCacheLocator):
    """NUMBA_CACHE_DIR, with the kernel stamp, in a folder named by the package directory."""

    @classmethod
    def get_suitable_cache_subpath(cls, py_file):
        return "geardyn." + Path(py_file).resolve().parent.name


class _InTreeLocator(_KernelStamp, caching.InTreeCacheLocator):
    """``__pycache__`` next to the source, with the kernel stamp."""


if _UserDirLocator not in caching.CacheImpl._locator_classes:
    caching.CacheImpl._locator_classes[:0] = [_UserDirLocator, _InTreeLocator]
