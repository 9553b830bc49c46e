"""The layers hold: the core is pure geometry (never Qt, pyvista or matplotlib, never the
layers above it), the file layer never reaches the app or the command line, the app's
document model is Qt-free, and no module imports itself through others (no cycle),
counting every import: at the top, inside functions and for type checking only."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "embryo_viewer"
CORE = PACKAGE / "core"
FORBIDDEN = (
    "PySide6",
    "PyQt5",
    "PyQt6",
    "pyvista",
    "pyvistaqt",
    "vtk",
    "matplotlib",
    "embryo_viewer.io",
    "embryo_viewer.app",
    "embryo_viewer.figures",
    "embryo_viewer.cli",
)


def test_core_imports_nothing_forbidden_statically() -> None:
    for path in CORE.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for name in names:
                assert not name.startswith(FORBIDDEN), f"{path.name} imports {name}"


def test_core_imports_nothing_forbidden_at_run_time() -> None:
    code = (
        "import sys, pkgutil, importlib, embryo_viewer.core as c\n"
        "for m in pkgutil.walk_packages(c.__path__, 'embryo_viewer.core.'):\n"
        "    importlib.import_module(m.name)\n"
        f"top = {[f.split('.')[0] for f in FORBIDDEN[:7]]!r}\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in top]\n"
        "print(','.join(bad))\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert res.stdout.strip() == "", res.stdout


def test_no_pickle_anywhere() -> None:
    root = CORE.parent
    for path in root.rglob("*.py"):
        text = path.read_text()
        assert "import pickle" not in text and "allow_pickle=True" not in text, path


def _modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


MODULES = _modules()


def _imports(name: str) -> set[str]:
    """The project's modules that module ``name`` imports, anywhere in it (a package's
    own submodules and parents are not counted: importing them is how packages work)."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*up, base] if base else up)
            targets = [base] + [f"{base}.{a.name}" for a in node.names]
        else:
            continue
        for target in targets:
            while target and target not in MODULES:
                target = target.rpartition(".")[0]
            if target and target != name and not name.startswith(target + "."):
                found.add(target)
    return found


GRAPH = {name: _imports(name) for name in MODULES}

#: what each layer may not import (beyond the core's rule above)
LAYERS = {
    "embryo_viewer.core": ("embryo_viewer.",),  # but embryo_viewer.core and .errors
    "embryo_viewer.io": (
        "embryo_viewer.app",
        "embryo_viewer.cli",
        "embryo_viewer.render",
        "embryo_viewer.builds",
    ),
    "embryo_viewer.validation": ("embryo_viewer.app", "embryo_viewer.cli"),
    "embryo_viewer.models": ("embryo_viewer.app", "embryo_viewer.cli"),
    "embryo_viewer.share": ("embryo_viewer.app", "embryo_viewer.cli"),
    "embryo_viewer.framing": ("embryo_viewer.app", "embryo_viewer.cli"),
}
ALLOWED_IN_CORE = ("embryo_viewer.core", "embryo_viewer.errors")
#: the app's document model: no Qt, no widgets (the package, and the cameras' geometry)
DOCUMENT = tuple(
    name for name in MODULES if name.startswith("embryo_viewer.app.document")
) + ("embryo_viewer.framing",)


def test_the_app_is_a_document_and_its_views() -> None:
    """Every module of the app is in its document or its views: the layout says which
    modules are Qt-free."""
    app = [n for n in MODULES if n.startswith("embryo_viewer.app.")]
    loose = [
        n for n in app
        if not n.startswith(("embryo_viewer.app.document", "embryo_viewer.app.qt"))
    ]
    assert loose == []
    assert len([n for n in DOCUMENT if ".app.document." in n]) >= 9


@pytest.mark.parametrize("layer", sorted(LAYERS))
def test_each_layer_imports_only_what_is_below_it(layer: str) -> None:
    for name, deps in GRAPH.items():
        if name != layer and not name.startswith(layer + "."):
            continue
        for dep in deps:
            if layer == "embryo_viewer.core" and dep.startswith(ALLOWED_IN_CORE):
                continue
            assert not dep.startswith(LAYERS[layer]), f"{name} imports {dep}"


def test_the_document_model_imports_no_qt_and_no_widgets() -> None:
    qt = ("PySide6", "pyvista", "pyvistaqt", "vtk", "matplotlib")
    for name in DOCUMENT:
        tree = ast.parse(MODULES[name].read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [node.module or ""]
            else:
                continue
            for mod in names:
                assert not mod.startswith(qt), f"{name} imports {mod}"
        for dep in GRAPH[name]:
            assert dep in DOCUMENT or not dep.startswith("embryo_viewer.app"), (
                f"{name} imports {dep}"
            )


#: the core in the order of the method: a step uses the ones before it, never after
CORE_STEPS = ("geometry", "warp", "evaluate", "correspond", "repair", "morph")
#: what each step may use besides itself (the criterion judges, it does not correspond)
CORE_USES = {
    "geometry": (),
    "warp": ("geometry",),
    "evaluate": ("geometry",),
    "correspond": ("geometry", "evaluate"),
    "repair": ("geometry", "warp", "evaluate", "correspond"),
    "morph": ("geometry", "warp", "evaluate", "correspond", "repair"),
}


def test_the_core_is_laid_out_by_the_steps_of_the_method() -> None:
    top = {p.name for p in CORE.iterdir() if p.suffix == ".py" and p.name != "__init__.py"}
    assert top == {"parallel.py"}, f"modules outside the steps' packages: {sorted(top)}"
    packages = {p.name for p in CORE.iterdir() if (p / "__init__.py").exists()}
    assert packages == set(CORE_STEPS)


@pytest.mark.parametrize("step", CORE_STEPS)
def test_each_step_of_the_core_uses_only_the_steps_below_it(step: str) -> None:
    prefix = f"embryo_viewer.core.{step}"
    for name, deps in GRAPH.items():
        if not name.startswith(prefix):
            continue
        for dep in deps:
            if not dep.startswith("embryo_viewer.core.") or dep.startswith(prefix):
                continue
            if dep == "embryo_viewer.core.parallel":  # the worker processes, for every step
                continue
            used = dep.split(".")[2]
            assert used in CORE_USES[step], f"{name} ({step}) imports {dep} ({used})"


def _cycle() -> list[str] | None:
    """One import cycle among the project's modules, or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(name: str) -> list[str] | None:
        state[name] = 1
        path.append(name)
        for dep in sorted(GRAPH[name]):
            if state.get(dep) == 1:
                return path[path.index(dep) :] + [dep]
            if dep not in state and (found := visit(dep)) is not None:
                return found
        path.pop()
        state[name] = 2
        return None

    for name in sorted(GRAPH):
        if name not in state and (found := visit(name)) is not None:
            return found
    return None


def test_no_import_cycle() -> None:
    cycle = _cycle()
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def test_the_cycle_check_sees_a_cycle() -> None:
    GRAPH["embryo_viewer.core.warp.basic"].add("embryo_viewer.core.warp.deform")
    try:
        assert _cycle() is not None
    finally:
        GRAPH["embryo_viewer.core.warp.basic"].discard("embryo_viewer.core.warp.deform")


#: the longest function the package may hold, in lines (one that fits on a screen)
LONGEST = 80


def test_every_function_fits_on_a_screen() -> None:
    long = []
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lines = node.end_lineno - node.lineno + 1  # type: ignore[operator]
                if lines > LONGEST:
                    long.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {node.name} ({lines})")
    assert long == []
