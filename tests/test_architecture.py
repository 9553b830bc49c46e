"""The core is pure geometry: importing it never loads Qt, pyvista or matplotlib."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

CORE = Path(__file__).resolve().parent.parent / "embryo_viewer" / "core"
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
    for path in CORE.glob("*.py"):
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
        "for m in pkgutil.iter_modules(c.__path__):\n"
        "    importlib.import_module('embryo_viewer.core.' + m.name)\n"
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
