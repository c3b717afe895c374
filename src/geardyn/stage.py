"""The stage contract: one declaration per stage, read by the workflow and the CLI.

A stage (``geardyn/<stage>/stage.py``) declares, in one :class:`Stage`:

* ``sections`` — the config sections its result depends on (``select`` narrows them
  further and adds the wildcard's entry, e.g. one sweep);
* ``inputs`` — the upstream datasets it reads for a given config (names of other
  stages' outputs);
* ``outputs`` — each output's path under ``results/{run}`` and its dataset title;
* ``modules`` — the geardyn modules that compute it; the code digest is their import
  closure (:func:`import_closure`), computed from the source, never listed by hand;
* ``run(config, inputs, outputs, **options)`` — the one entry point, called by the
  workflow script (:func:`run_rule`) and by the stage's ``cli.py`` (built from
  :mod:`geardyn.commands`, which no stage's code digest includes).

``workflow/rules/common.smk`` derives every rule's params, code digest and inputs from
these declarations; docs/architecture.md has the recipe for a new stage.
"""

from __future__ import annotations

import ast
import hashlib
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from .errors import DatasetError, GeardynError

PACKAGE = "geardyn"
PACKAGE_DIR = Path(__file__).resolve().parent


@dataclass(frozen=True)
class Output:
    """One product of a stage: its path under ``results/{run}`` (may hold wildcards
    such as ``{sweep}``) and, for a dataset, its title."""

    path: str
    title: str = ""


def _no_inputs(config: Mapping) -> tuple[str, ...]:
    return ()


@dataclass(frozen=True)
class Stage:
    """The declaration of one stage (see the module docstring)."""

    name: str
    sections: tuple[str, ...]
    modules: tuple[str, ...]
    outputs: Mapping[str, Output]
    run: Callable[..., Any]
    inputs: Callable[[Mapping], tuple[str, ...]] = _no_inputs
    select: Callable[..., dict] | None = None
    help: str = ""

    def config(self, config: Mapping, **wildcards) -> dict:
        """The config slice this stage's result depends on (a rule's ``params.config``):
        the declared sections as plain builtins, narrowed by ``select`` if declared."""
        from .config import subtree

        if self.select is not None:
            return self.select(config, **wildcards)
        return subtree(config, *self.sections)

    def title(self, output: str, **fields) -> str:
        return self.outputs[output].title.format(**fields)

    def code_digest(self, package_dir: Path | None = None) -> str:
        """SHA-256 (16 hex digits) of the source files in the import closure of
        ``modules``: editing that code, and only that code, reruns the stage."""
        return files_digest(import_closure(self.modules, package_dir), package_dir)


# ---- code digests from the import graph --------------------------------------------------
def _module_file(name: str, root: Path) -> Path | None:
    parts = name.split(".")[1:]
    base = root.joinpath(*parts)
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


# (module, file, mtime, size) -> its geardyn imports: one parse of the workflow digests
# ~30 closures over the same files, and parsing them is most of its time.
_IMPORTS: dict[tuple, frozenset[str]] = {}


def _imports(name: str, path: Path) -> set[str]:
    """geardyn modules imported anywhere in one module (function-level imports too)."""
    st = path.stat()
    key = (name, str(path), st.st_mtime_ns, st.st_size)
    if key not in _IMPORTS:
        _IMPORTS[key] = frozenset(_parse_imports(name, path))
    return set(_IMPORTS[key])


def _parse_imports(name: str, path: Path) -> set[str]:
    is_package = path.name == "__init__.py"
    here = name.split(".") if is_package else name.split(".")[:-1]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            found.add(mod)
            # ``from pkg import sub`` may name a submodule
            found.update(f"{mod}.{a.name}" for a in node.names)
    return {m for m in found if m == PACKAGE or m.startswith(PACKAGE + ".")}


def import_closure(modules: Iterable[str], package_dir: Path | None = None) -> list[Path]:
    """Source files of ``modules`` (dotted geardyn names) and of every geardyn module
    they import, directly or not, including the parent packages an import executes."""
    root = Path(package_dir or PACKAGE_DIR)
    modules = list(modules)
    for name in modules:   # a path or a typo would digest nothing: refuse it
        if not (name == PACKAGE or name.startswith(PACKAGE + ".")) or _module_file(name, root) is None:
            raise ValueError(f"module {name!r}: not a module of {root}; allowed: a dotted "
                             f"name such as 'geardyn.dynamics.sweep'")
    todo, seen, files = modules, set(), set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = _module_file(name, root)
        if path is None:
            continue
        files.add(path)
        parent = name.rpartition(".")[0]
        todo.extend(([parent] if parent else []) + sorted(_imports(name, path)))
    return sorted(files)


def files_digest(files: Iterable[Path], package_dir: Path | None = None) -> str:
    root = Path(package_dir or PACKAGE_DIR)
    h = hashlib.sha256()
    for f in sorted(files):
        h.update(Path(f).relative_to(root).as_posix().encode())
        h.update(Path(f).read_bytes())
    return h.hexdigest()[:16]


def module_digest(*modules: str, package_dir: Path | None = None) -> str:
    """Code digest of a rule that is not a stage (figures): the import closure of
    ``modules``."""
    return files_digest(import_closure(modules, package_dir), package_dir)


# ---- reading inputs, writing outputs ------------------------------------------------------
def open_input(path: str | Path, what: str):
    """Read one input dataset; a missing or unreadable file is a one-line error."""
    from .io import read_dataset

    if not isinstance(path, (str, Path)):   # already a dataset (the CLI chains stages)
        return path
    p = Path(path)
    if not p.is_file():
        raise GeardynError(f"{what} {p}: no such file; allowed: a NetCDF dataset written by "
                           "geardyn")
    try:
        return read_dataset(p)
    except DatasetError as exc:   # names the file and what to do already
        raise DatasetError(f"{what}: {exc}") from None
    except (OSError, ValueError) as exc:
        raise GeardynError(f"{what} {p}: not a readable NetCDF dataset ({exc}); rebuild it or "
                           "remove it") from None


def open_inputs(inputs: Mapping[str, Any], *names: str) -> tuple:
    """The named input datasets (None where absent; a list for a list of files)."""
    def one(name):
        value = inputs.get(name)
        if value is None:
            return None
        if isinstance(value, (list, tuple)):
            return [open_input(v, name) for v in value]
        return open_input(value, name)

    return tuple(one(n) for n in names)


def write_output(stage: Stage, output: str, value, outputs: Mapping[str, str], *,
                 config: Mapping, solver: Mapping | None = None, **fields) -> None:
    """Write one result to ``outputs[output]`` if a path is given: a dataset with the
    declared title and its config as provenance, or text as it is."""
    path = outputs.get(output)
    if not path:
        return
    if isinstance(value, str):
        Path(path).write_text(value, encoding="utf-8")
        return
    from .io import write_dataset

    write_dataset(value, path, title=stage.title(output, **fields), config=config,
                  solver=solver)


def run_rule(stage: Stage, smk) -> Any:
    """The body of every stage's workflow script: the rule's config slice, inputs and
    outputs into the stage's entry point, in :func:`workflow_job`."""
    with workflow_job(smk.log[0]) as log:
        inputs = {k: (list(v) if not isinstance(v, str) else v) for k, v in smk.input.items()}
        return stage.run(smk.params.config, inputs, dict(smk.output.items()), log=log,
                         threads=smk.threads, **dict(smk.wildcards.items()))


@contextmanager
def workflow_job(log_path: str):
    """The body of a workflow script (a stage's, through :func:`run_rule`, or a
    figure's): logging to the rule's log file; once the body succeeded, the job's process
    ends without shutdown collections (:func:`skip_exit_collection`)."""
    from .logs import log_to

    with log_to(log_path) as log:
        yield log
    skip_exit_collection()


def skip_exit_collection() -> None:
    """Spare a process that is about to end the garbage collections of interpreter
    shutdown, which traverse the whole heap of numba, xarray and pandas (0.5–0.9 s of
    every job: benchmarks/RESULTS.md, "Job path"): :func:`gc.freeze` moves every object to
    the permanent generation, which collections skip.  Objects are still freed by
    reference counting and atexit handlers still run; only cyclic garbage is left to the
    operating system.  For a process's last act only, never in a long-lived process."""
    import gc

    gc.freeze()


# ---- every stage -------------------------------------------------------------------------
STAGE_PACKAGES = ("stiffness", "friction", "backlash", "dynamics", "analysis", "archive",
                  "continuation", "maps", "calibration")
"""The stage packages; each ``geardyn.<name>.stage`` lists its stages in ``STAGES``."""


def all_stages() -> list[Stage]:
    import importlib

    return [s for p in STAGE_PACKAGES
            for s in importlib.import_module(f"{PACKAGE}.{p}.stage").STAGES]
