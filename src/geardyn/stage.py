"""The stage contract: one declaration per stage, read by the workflow and the CLI.

A stage (``geardyn/<stage>/stage.py``) declares, in one :class:`Stage`:

* ``sections`` — the config sections its result depends on (``select`` narrows them
  further and adds the wildcard's entry, e.g. one sweep);
* ``inputs`` — the upstream datasets it reads for a given config (names of other
  stages' outputs);
* ``outputs`` — each output's path under ``results/{run}`` and its dataset title;
* ``entry`` — ``"geardyn.<module>:<function>"``, the one entry point
  ``function(config, inputs, outputs, **options)``, called through :meth:`Stage.run` by
  the workflow script (:func:`geardyn.jobs.run_rule`) and by the stage's ``cli.py``.

**The digest rule.** A stage's code digest (a rule's ``params.code``) is the SHA-256 of
the source files in the import closure of the entry's module — every ``geardyn`` import,
function-level ones included, ``if TYPE_CHECKING:`` blocks excluded, with the parent
packages an import executes — and of the output titles.  So editing any code that runs
for a stage reruns it, and editing code that does not (CLI helpers, figures, another
stage's entry) reruns nothing.  A rule's ``params.config`` is canonical
(:func:`geardyn.schema.canonical`: keys sorted, ``number`` keys floats), so a config with
the same values in another order or spelling reruns nothing either.

Declarations are parse-safe: a ``stage.py`` imports only this module and the config
slices (:mod:`geardyn.dynamics.slices`), never the code it runs, so the Snakefile's parse
imports no science.  docs/architecture.md has the recipe for a new stage.
"""

from __future__ import annotations

import ast
import hashlib
import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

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
    outputs: Mapping[str, Output]
    entry: str
    inputs: Callable[[Mapping], tuple[str, ...]] = _no_inputs
    select: Callable[..., dict] | None = None
    help: str = ""

    def __post_init__(self):
        module, _, function = self.entry.partition(":")
        if not function or not (module == PACKAGE or module.startswith(PACKAGE + ".")):
            raise ValueError(f"stage {self.name}: entry {self.entry!r}; allowed: "
                             "'geardyn.<module>:<function>'")

    @property
    def module(self) -> str:
        """The dotted name of the module that holds the entry point."""
        return self.entry.partition(":")[0]

    def function(self) -> Callable[..., Any]:
        """The entry point, imported on first use (a declaration imports no science)."""
        module, _, name = self.entry.partition(":")
        return getattr(importlib.import_module(module), name)

    def run(self, config: Mapping, inputs: Mapping, outputs: Mapping, **options) -> Any:
        """Run the stage: ``outputs`` maps output names to paths (absent: not written);
        the entry point receives them with the declared titles
        (:class:`geardyn.jobs.StageOutputs`).  An output path naming a device, FIFO or
        socket is refused before the computation, not after it
        (:func:`geardyn.io.refuse_special`; a directory is some stages' output, so the
        writers refuse it for a file)."""
        from .io import refuse_special
        from .jobs import StageOutputs

        for name, path in outputs.items():
            if isinstance(path, (str, Path)) and str(path):
                refuse_special(path, f"output {name}", directory_ok=True)
        titles = {k: o.title for k, o in self.outputs.items()}
        return self.function()(config, inputs, StageOutputs(outputs, titles), **options)

    def config(self, config: Mapping, **wildcards) -> dict:
        """The config slice this stage's result depends on (a rule's ``params.config``):
        the declared sections, narrowed by ``select`` if declared, in canonical form."""
        from .schema import canonical, subtree

        if self.select is not None:
            return canonical(self.select(config, **wildcards))
        return subtree(config, *self.sections)

    def title(self, output: str, **fields) -> str:
        return self.outputs[output].title.format(**fields)

    def code_files(self, package_dir: Path | None = None) -> list[Path]:
        """The source files the stage's digest covers (the digest rule)."""
        return import_closure([self.module], package_dir)

    def code_digest(self, package_dir: Path | None = None) -> str:
        """SHA-256 (16 hex digits) of :meth:`code_files` and of the output titles."""
        titles = "\n".join(f"{k}={o.title}" for k, o in sorted(self.outputs.items()))
        return files_digest(self.code_files(package_dir), package_dir, extra=titles)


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


def module_imports(name: str, path: Path) -> set[str]:
    """geardyn modules imported anywhere in one module (function-level imports too,
    ``if TYPE_CHECKING:`` blocks not: they never run)."""
    st = path.stat()
    key = (name, str(path), st.st_mtime_ns, st.st_size)
    if key not in _IMPORTS:
        _IMPORTS[key] = frozenset(_parse_imports(name, path))
    return set(_IMPORTS[key])


def _is_type_checking(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return isinstance(node, ast.If) and (
        (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING")
        or (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"))


def _walk(node: ast.AST):
    """:func:`ast.walk` without the bodies of ``if TYPE_CHECKING:``."""
    todo = [node]
    while todo:
        node = todo.pop()
        yield node
        if _is_type_checking(node):
            todo.extend(node.orelse)
        else:
            todo.extend(ast.iter_child_nodes(node))


def _parse_imports(name: str, path: Path) -> set[str]:
    is_package = path.name == "__init__.py"
    here = name.split(".") if is_package else name.split(".")[:-1]
    found: set[str] = set()
    for node in _walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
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


def module_name(path: Path, package_dir: Path | None = None) -> str:
    """The dotted name of a source file of the package."""
    rel = Path(path).relative_to(Path(package_dir or PACKAGE_DIR)).with_suffix("")
    parts = [PACKAGE, *rel.parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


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
        todo.extend(([parent] if parent else []) + sorted(module_imports(name, path)))
    return sorted(files)


def files_digest(files: Iterable[Path], package_dir: Path | None = None, extra: str = "") -> str:
    root = Path(package_dir or PACKAGE_DIR)
    h = hashlib.sha256()
    for f in sorted(files):
        h.update(Path(f).relative_to(root).as_posix().encode())
        h.update(Path(f).read_bytes())
    h.update(extra.encode())
    return h.hexdigest()[:16]


def module_digest(*modules: str, package_dir: Path | None = None) -> str:
    """Code digest of a rule that is not a stage (figures): the import closure of
    ``modules``."""
    return files_digest(import_closure(modules, package_dir), package_dir)


# ---- every stage -------------------------------------------------------------------------
def stage_packages(package_dir: Path | None = None) -> tuple[str, ...]:
    """The stage packages: every subpackage with a ``stage.py`` (it lists its stages in
    ``STAGES``), found on disk, never listed by hand."""
    root = Path(package_dir or PACKAGE_DIR)
    return tuple(sorted(p.parent.name for p in root.glob("*/stage.py")))


def all_stages() -> list[Stage]:
    return [s for p in stage_packages()
            for s in importlib.import_module(f"{PACKAGE}.{p}.stage").STAGES]


def match_output(path: str) -> tuple[Stage, str, dict[str, str]] | None:
    """The stage, output name and wildcards of a run-relative ``path`` (e.g.
    ``datasets/bifurcation_fig09a.nc`` -> assemble_sweep, bifurcation, {sweep: fig09a}),
    or None if no stage declares it; what tells the archive which config slice a
    dataset must have been computed from (:meth:`Stage.config`)."""
    import re

    for stage in all_stages():
        for name, output in stage.outputs.items():
            pattern = "".join(f"(?P<{part[1:-1]}>[^/]+)" if part.startswith("{") else
                              re.escape(part)
                              for part in re.split(r"(\{\w+\})", output.path))
            found = re.fullmatch(pattern, path)
            if found:
                return stage, name, found.groupdict()
    return None

