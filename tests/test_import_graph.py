"""The import graph of ``src/geardyn`` (function-level imports included, as in the code
digests of :mod:`geardyn.stage`): no cycle between modules or between subpackages, and no
module importing one of a higher layer of the order docs/architecture.md states."""

from __future__ import annotations

import pytest

from geardyn.stage import PACKAGE_DIR, module_imports, module_name

# docs/architecture.md, "Layers": a module may import its own layer and those below.
LAYERS = (
    ("geardyn", "geardyn.errors", "geardyn.sweepable", "geardyn.geometry", "geardyn.schema",
     "geardyn.io", "geardyn.logs", "geardyn.stage", "geardyn.jobs"),
    ("geardyn.stiffness", "geardyn.friction", "geardyn.backlash"),
    ("geardyn.config",),
    ("geardyn.dynamics",),
    ("geardyn.analysis",),
    ("geardyn.continuation", "geardyn.maps", "geardyn.basins", "geardyn.calibration",
     "geardyn.model_variants", "geardyn.archive", "geardyn.accounting"),
    ("geardyn.plotting",),
    ("geardyn.commands", "geardyn.api", "geardyn.cli", "geardyn.precompile", "geardyn.configfiles",
     "*.cli"),
)


def _layer(module: str) -> int:
    if module.endswith(".cli"):
        return len(LAYERS) - 1
    best = None
    for k, names in enumerate(LAYERS):
        for n in names:
            if (module == n or module.startswith(n + ".")) and n != "geardyn":
                best = k
    if best is None and module in ("geardyn", "geardyn.__init__"):
        best = 0
    return best


def _graph() -> dict[str, set[str]]:
    files = sorted(PACKAGE_DIR.rglob("*.py"))
    names = {module_name(f): f for f in files}
    graph = {}
    for name, path in names.items():
        # ``from . import x`` names the own package too: an ancestor runs first, no edge
        graph[name] = {m for m in module_imports(name, path)
                       if m in names and m != name and not name.startswith(m + ".")}
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` (a list of nodes, first repeated last), or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def _subpackage(module: str) -> str:
    """The subpackage node of a module; a stage's ``cli.py`` belongs to the CLI on top."""
    if module.endswith(".cli"):
        return "geardyn.cli"
    parts = module.split(".")
    return ".".join(parts[:2])


def test_every_module_has_a_layer():
    missing = [m for m in _graph() if _layer(m) is None]
    assert not missing, f"modules outside the layer order of docs/architecture.md: {missing}"


def test_no_module_cycle():
    assert _cycle(_graph()) is None, f"import cycle: {' -> '.join(_cycle(_graph()))}"


def test_no_subpackage_cycle():
    graph: dict[str, set[str]] = {}
    for a, targets in _graph().items():
        for b in targets:
            if _subpackage(a) != _subpackage(b) and b != "geardyn":
                graph.setdefault(_subpackage(a), set()).add(_subpackage(b))
    found = _cycle(graph)
    assert found is None, f"subpackage cycle: {' -> '.join(found)}"


def test_no_import_into_a_higher_layer():
    bad = sorted(f"{a} (layer {_layer(a)}) imports {b} (layer {_layer(b)})"
                 for a, targets in _graph().items() for b in targets
                 if b != "geardyn" and _layer(b) > _layer(a))
    assert not bad, "imports into a higher layer:\n" + "\n".join(bad)


def test_stage_declarations_import_only_declarations():
    """A ``stage.py`` is parse-safe: it imports the contract, the schema, the config slices
    and its own package's modules only lazily (inside functions), never another stage's."""
    import ast

    allowed = {"geardyn.stage", "geardyn.schema", "geardyn.dynamics.slices",
               "geardyn.calibration.sections"}
    for path in sorted(PACKAGE_DIR.glob("*/stage.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        name = module_name(path)
        for node in tree.body:   # module level only
            if isinstance(node, ast.ImportFrom) and node.level:
                base = name.split(".")[:-node.level]
                target = ".".join(base + ([node.module] if node.module else []))
                assert target in allowed, f"{path.relative_to(PACKAGE_DIR)} imports {target}"


@pytest.mark.parametrize("probe", ["geardyn.dynamics.slices", "geardyn.jobs"])
def test_the_checks_can_fail(probe):
    """The checker finds a planted cycle and a planted upward import."""
    graph = _graph()
    graph[probe] = graph[probe] | {"geardyn.plotting.common"}
    graph["geardyn.plotting.common"] = graph["geardyn.plotting.common"] | {probe}
    assert _cycle(graph) is not None
    assert _layer("geardyn.plotting.common") > _layer(probe)
