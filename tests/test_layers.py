"""The package's import graph reads as the pipeline: every import, at module level or inside a
function, goes to the same layer or a lower one, and no modules import each other in a circle.

Layers, lowest first (docs/architecture.md): the shared modules at the package's top
(``prtar.errors``, ``prtar.fileio``, ``prtar.intrinsics``…); ``sg`` and ``materials``;
``lighting``; ``visibility``; ``render``; ``web`` and ``validate``; ``ar``; ``cli``. The graph
is read from the source with ``ast`` (every ``import`` statement, wherever it stands), so a
function-level import cannot hide an arrow; the command line's lazy loaders
(``prtar.cli.command_module``, ``options_module``) count with the arrows of their table,
``prtar.cli.COMMANDS``.

Imports stand at module level, where they show the graph. A function imports only an optional
dependency (:data:`LAZY_MODULES`) or a deliberate lazy load (:data:`LAZY_LOADS`, each with its
reason).
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import prtar
import prtar.cli

PACKAGE = Path(prtar.__file__).parent

#: What a function may import: pyproject.toml's optional dependencies (a user may not have
#: installed them; mitsuba brings drjit), and glfw, which needs a display when it loads on
#: some systems.
LAZY_MODULES = {
    "mitsuba",
    "drjit",
    "skimage",
    "mikktspace",
    "fast_simplification",
    "dask",
    "distributed",
    "psutil",
    "cryptography",
    "playwright",
    "glfw",
}
#: Deliberate lazy loads: importing module → the modules its functions may import.
LAZY_LOADS = {
    # prtar.cli imports fileio before main() sets OPENBLAS_NUM_THREADS and OPENCV_LOG_LEVEL,
    # which numpy and cv2 read when they load
    "prtar.fileio": {"cv2", "numpy"},
    # numba's import (0.3 s) for the compiled kernels: a precompute's, not every render's
    "prtar.visibility.raycast": {"prtar.visibility._ray_kernel"},
    "prtar.visibility.bounce": {"prtar.visibility._ray_kernel"},
    "prtar.visibility.ssdf": {"prtar.visibility._ssdf_kernel"},
    # pyplot loads after matplotlib.use("Agg"), which a library may not call at its import
    "prtar.visibility.figures": {"matplotlib", "matplotlib.pyplot"},
}
#: The functions that may import a module by name (importlib): the command line's loaders,
#: which import a command's run module only when that command runs and its parser module only
#: when it is named (``prtar --help`` and ``prtar COMMAND --help`` stay fast).
LAZY_LOADERS = {("prtar.cli", "command_module"), ("prtar.cli", "options_module")}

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
    """module → the prtar modules it imports anywhere in its source (and the command line →
    the command modules its loaders import)."""
    modules = _modules()
    graph: dict[str, set[str]] = defaultdict(set)
    for module, path in modules.items():
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                graph[module].update(
                    t for t in _targets(module, path, node, modules) if t != module
                )
    for m, _ in prtar.cli.COMMANDS.values():
        graph["prtar.cli"].update((f"prtar.cli.{m}", f"prtar.cli.options.{m}"))
    return graph


def _function_imports(tree: ast.AST):
    """(function's qualified name, node) for every import statement inside a function, and
    every call of ``importlib.import_module`` or ``__import__`` there."""
    out = []

    def visit(node, scope: list[str], in_function: bool):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                visit(
                    child,
                    [*scope, child.name],
                    in_function or not isinstance(child, ast.ClassDef),
                )
                continue
            if in_function and isinstance(child, (ast.Import, ast.ImportFrom)):
                out.append((".".join(scope), child))
            if in_function and isinstance(child, ast.Call):
                name = ast.unparse(child.func)
                if name in ("importlib.import_module", "import_module", "__import__"):
                    out.append((".".join(scope), child))
            visit(child, scope, in_function or isinstance(child, ast.Lambda))

    visit(tree, [], False)
    return out


def _imported(module: str, path: Path, node) -> list[str]:
    """The module names an import statement inside a function names (relative ones made
    absolute)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:
        base = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
        base = base[: len(base) - node.level + 1] + ([node.module] if node.module else [])
        return [".".join(base)]
    return [node.module or ""]


def unexpected_function_imports() -> list[str]:
    """``file:line: statement`` for each function-level import that is neither an optional
    dependency nor a deliberate lazy load."""
    found = []
    for module, path in sorted(_modules().items()):
        for function, node in _function_imports(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Call):
                ok = (module, function) in LAZY_LOADERS
            else:
                ok = all(
                    name.split(".")[0] in LAZY_MODULES or name in LAZY_LOADS.get(module, ())
                    for name in _imported(module, path, node)
                )
            if not ok:
                where = path.relative_to(PACKAGE.parent.parent)
                found.append(f"{where}:{node.lineno}: {ast.unparse(node)} (in {function})")
    return found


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


def test_imports_stand_at_module_level():
    found = unexpected_function_imports()
    assert not found, (
        "function-level imports (move them to module level, or name an optional dependency "
        "in LAZY_MODULES or a deliberate lazy load, with its reason, in LAZY_LOADS):\n"
        + "\n".join(found)
    )


def test_the_graph_sees_function_level_imports():
    # reference: prtar.visibility.ssdf imports its numba kernel inside a function, and the
    # layer test would pass vacuously if such arrows were missed; the command line's loader
    # imports the command modules by name
    graph = import_graph()
    assert "prtar.visibility._ssdf_kernel" in graph["prtar.visibility.ssdf"]
    assert {"prtar.cli.render", "prtar.cli.options.render"} <= graph["prtar.cli"]
    source = "import os\n\ndef f():\n    import numpy\n    class C:\n        def g(self):\n" + (
        "            from prtar.sg import core\n            importlib.import_module('x')\n"
    )
    found = [(f, ast.unparse(n)) for f, n in _function_imports(ast.parse(source))]
    assert found == [
        ("f", "import numpy"),
        ("f.C.g", "from prtar.sg import core"),
        ("f.C.g", "importlib.import_module('x')"),
    ]
    assert layer("prtar.cli.render") > layer("prtar.render.reference") > layer("prtar.sg.core")
    assert layer("prtar.intrinsics") == layer("prtar") == 0
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
