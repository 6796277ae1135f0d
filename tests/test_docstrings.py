"""Docstrings stay short (issue 24, item 5): a domain spec belongs in docs/, the docstring points there."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LONGEST = 14
"""The most lines a module, class or function docstring of ``torchgrow/`` may run to."""


def long_docstrings(root: Path, longest: int = LONGEST) -> list[str]:
    """Every docstring under ``root`` of more than ``longest`` lines, as ``path:name (lines)``."""
    out = []
    for path in sorted(root.rglob("*.py")):
        tree = ast.parse(path.read_text())
        kinds = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)
        nodes = [tree, *(n for n in ast.walk(tree) if isinstance(n, kinds))]
        for node in nodes:
            doc = ast.get_docstring(node, clean=False)
            lines = doc.count("\n") + 1 if doc else 0
            if lines > longest:
                out.append(f"{path.relative_to(root.parent)}:{getattr(node, 'name', '<module>')} ({lines})")
    return out


def test_no_docstring_in_the_package_runs_past_the_limit():
    assert long_docstrings(ROOT / "torchgrow") == []


def test_the_check_finds_a_long_docstring(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    lines = "\n".join(f"line {k}" for k in range(LONGEST))
    (pkg / "spec.py").write_text(f'"""Summary.\n{lines}\n"""\n\n\ndef f():\n    """Short."""\n')
    assert long_docstrings(pkg) == [f"pkg/spec.py:<module> ({LONGEST + 2})"]
