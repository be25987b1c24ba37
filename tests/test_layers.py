"""The package's import graph reads as the pipeline: every import, at module level or inside a
function, goes to the same layer or a lower one, and no modules import each other in a circle.

Layers, lowest first (docs/architecture.md): the shared modules at the package's top
(``prtar.errors``, ``prtar.fileio``, ``prtar.intrinsics``…); ``sg`` and ``materials``;
``lighting``; ``visibility``; ``render``; ``web`` and ``validate``; ``ar``; ``cli``. The graph
is read from the source with ``ast`` (every ``import`` statement, wherever it stands), so a
function-level import cannot hide an arrow.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import prtar

PACKAGE = Path(prtar.__file__).parent

#: Sub-package → layer (higher imports lower). Modules at the package's top are layer 0.
LAYERS = {
    "sg": 1,
    "materials": 1,
    "lighting": 2,
    "visibility": 3,
    "render": 4,
    "web": 5,
    "validate": 5,
    "ar": 6,
    "cli": 7,
}
#: The entry point above every layer (``python -m prtar``); the package's own ``__init__``
#: (its version and error type) is a shared module like the others at the top.
ENTRY_POINTS = {"prtar.__main__"}


def _modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        parts = ("prtar", *path.relative_to(PACKAGE).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _targets(module: str, path: Path, node, modules) -> list[str]:
    """The prtar modules an import statement loads (a name imported from a package counts as
    its submodule when there is one)."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        if node.level:
            base = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
            base = base[: len(base) - node.level + 1] + ([node.module] if node.module else [])
            package = ".".join(base)
        else:
            package = node.module or ""
        names = [f"{package}.{a.name}" for a in node.names]
        names = [n if n in modules else package for n in names]
    out = []
    for name in names:
        if not name.startswith("prtar"):
            continue
        while name not in modules and "." in name:
            name = name.rsplit(".", 1)[0]
        out.append(name)
    return out


def import_graph() -> dict[str, set[str]]:
    """module → the prtar modules it imports anywhere in its source."""
    modules = _modules()
    graph: dict[str, set[str]] = defaultdict(set)
    for module, path in modules.items():
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                graph[module].update(
                    t for t in _targets(module, path, node, modules) if t != module
                )
    return graph


def layer(module: str) -> int:
    if module in ENTRY_POINTS:
        return max(LAYERS.values()) + 1
    parts = module.split(".")
    return LAYERS.get(parts[1], 0) if len(parts) > 1 else 0


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in list(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_goes_up_a_layer():
    graph = import_graph()
    up = sorted(
        f"{a} → {b}" for a, targets in graph.items() for b in targets if layer(b) > layer(a)
    )
    assert not up, "imports from a lower layer to a higher one:\n" + "\n".join(up)


def test_no_modules_import_each_other_in_a_circle():
    found = cycles(import_graph())
    assert not found, "import circles:\n" + "\n".join(" ↔ ".join(c) for c in found)


def test_the_graph_sees_function_level_imports():
    # reference: prtar.cli's main() imports prtar.cli._common inside the function, and the
    # layer test would pass vacuously if such arrows were missed
    assert "prtar.cli._common" in import_graph()["prtar.cli"]
    assert layer("prtar.cli.render") > layer("prtar.render.reference") > layer("prtar.sg.core")
    assert layer("prtar.intrinsics") == layer("prtar") == 0
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
