"""The Body base class declares what the framework calls: no code probes a body with getattr/hasattr."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "torchgrow"


def _probes(tree: ast.AST) -> list[int]:
    lines = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("getattr", "hasattr"):
            target = ast.unparse(node.args[0]) if node.args else ""
            if "body" in target.lower():
                lines.append(node.lineno)
    return lines


def test_no_module_probes_a_body_for_attributes():
    found = {}
    for path in PACKAGE.rglob("*.py"):
        lines = _probes(ast.parse(path.read_text()))
        if lines:
            found[str(path.relative_to(PACKAGE))] = lines
    assert not found, f"getattr/hasattr on a body (declare it on torchgrow.bodies.base.Body instead): {found}"


def test_the_check_finds_a_probe():
    assert _probes(ast.parse("x = getattr(body, 'actuator', None)\ny = hasattr(self.body, 'legs')")) == [1, 2]
