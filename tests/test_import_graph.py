"""No cycle in torchgrow's import graph, imports inside functions included (issue 16: bodies never import figures).

Every ``.py`` file under ``torchgrow/`` is parsed; each ``import`` and
``from ... import`` anywhere in it (module level, inside functions and methods;
relative imports resolved) that names a torchgrow module is an edge.  Imports
under ``if TYPE_CHECKING:`` never run and are left out.  ``import a.b.c`` is an
edge to ``a.b.c`` only, and ``from a.b import c`` an edge to the submodule
``a.b.c`` when ``c`` is one, else to the package ``a.b`` (its ``__init__``):
a package's ``__init__`` re-exporting its submodules and a submodule importing
a sibling by its full name make no false cycle.

Importing ``a.b.c`` from outside the package ``a.b`` also runs ``a/b/__init__.py``
first: ``with_packages`` adds those edges (to every package above the target that
the importer is not inside; the root package ``torchgrow``, the public facade
that imports everything, is left out: the layering test forbids importing it
from inside).  Issue 24: ``engine -> bodies.base`` runs ``bodies/__init__``, which
imports the integration body, which imported the engine inside a function: a
cycle only these edges show.  On top of that the package is drawn in layers
(``LAYERS``): no module imports a module of a higher layer.
"""

from __future__ import annotations

import ast
from collections import deque
from collections.abc import Iterator, Mapping
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

Graph = dict[str, set[str]]


def _modules(root: Path, package: str) -> dict[str, Path]:
    """Dotted module name -> file, for every ``.py`` under ``root / package`` (a package's name for its __init__).

    A folder of modules without an ``__init__.py`` (a namespace package) maps to the folder itself.
    """
    out = {}
    for path in sorted((root / package).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
        for n in range(1, len(parts)):
            out.setdefault(".".join(parts[:n]), root.joinpath(*parts[:n]))
    return out


def _is_type_checking(test: ast.expr) -> bool:
    """``if TYPE_CHECKING:`` or ``if typing.TYPE_CHECKING:``."""
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports(tree: ast.AST) -> Iterator[ast.Import | ast.ImportFrom]:
    """Every import statement in ``tree``, at any depth, except those under ``if TYPE_CHECKING:``."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        elif isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
        else:
            stack.extend(ast.iter_child_nodes(node))


def _known(name: str, modules: Mapping[str, Path]) -> str | None:
    """The longest prefix of the dotted ``name`` that is a module of the package, or None."""
    parts = name.split(".")
    for n in range(len(parts), 0, -1):
        prefix = ".".join(parts[:n])
        if prefix in modules:
            return prefix
    return None


def _targets(node: ast.Import | ast.ImportFrom, module: str, is_package: bool, modules: Mapping[str, Path]) -> set[str]:
    """The package's modules one import statement in ``module`` loads (see the module docstring)."""
    if isinstance(node, ast.Import):
        return {t for alias in node.names if (t := _known(alias.name, modules))}
    base = node.module or ""
    if node.level:
        here = module.split(".") if is_package else module.split(".")[:-1]
        anchor = here[: len(here) - (node.level - 1)]
        base = ".".join(anchor + ([base] if base else []))
    out = set()
    for alias in node.names:
        sub = f"{base}.{alias.name}"
        target = sub if sub in modules else _known(base, modules)
        if target:
            out.add(target)
    return out


def import_graph(root: Path = ROOT, package: str = "torchgrow") -> Graph:
    """Module -> the package's modules it imports anywhere in its file (no self-edges)."""
    modules = _modules(root, package)
    graph: Graph = {}
    for module, path in modules.items():
        is_package = path.is_dir() or path.name == "__init__.py"
        edges: set[str] = set()
        tree = ast.Module(body=[], type_ignores=[]) if path.is_dir() else ast.parse(path.read_text(), str(path))
        for node in _imports(tree):
            edges |= _targets(node, module, is_package, modules)
        graph[module] = edges - {module}
    return graph


def with_packages(graph: Mapping[str, set[str]], root: str = "torchgrow") -> Graph:
    """``graph`` plus, for each edge, an edge to every package above its target that the importer is outside of."""
    out = {module: set(edges) for module, edges in graph.items()}
    for module, edges in graph.items():
        for target in edges:
            parts = target.split(".")
            for n in range(2, len(parts)):
                package = ".".join(parts[:n])
                if package in graph and package != root and not f"{module}.".startswith(f"{package}."):
                    out[module].add(package)
    return out


LAYERS = (
    ("files", "bodies"),
    ("network",),
    ("evolve",),
    ("engine", "evaluator", "figures"),
    ("config",),
    ("growth",),
    ("report", "baselines", "bench", "run"),
    ("cli",),
    ("",),
)
"""torchgrow's units (subpackages and the loose ``engine``), bottom layer first; ``""`` is the facade ``torchgrow``.

Foundations that import no other unit (writing files; the bodies: a body knows no network, engine or file
format); the network (neurons, modules, placement, its file and tables); evolving a module (genome, ES);
simulating and scoring; configuration; growth; what is built on growth (the run, the results page, the
peers, the benchmarks); the command lines; the public names.  A unit may import its own layer's or lower ones.
"""


def _unit(module: str) -> str:
    return module.split(".")[1] if "." in module else ""


def upward_arrows(graph: Mapping[str, set[str]], layers: tuple[tuple[str, ...], ...] = LAYERS) -> list[str]:
    """Every edge from a unit to a unit of a higher layer, and every unit no layer lists, as lines."""
    layer = {unit: k for k, units in enumerate(layers) for unit in units}
    found = sorted({f"{_unit(m) or 'torchgrow'}: in no layer of LAYERS" for m in graph if _unit(m) not in layer})
    for module, edges in sorted(graph.items()):
        for target in sorted(edges):
            a, b = _unit(module), _unit(target)
            if a in layer and b in layer and layer[b] > layer[a]:
                found.append(f"{module} -> {target} (layer {layer[a]} imports layer {layer[b]})")
    return found


def _components(graph: Mapping[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of ``graph`` (Tarjan's algorithm, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph.get(start, ()))))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    out.append(sorted(component))
            elif child not in index:
                index[child] = low[child] = len(index)
                stack.append(child)
                on_stack.add(child)
                work.append((child, iter(sorted(graph.get(child, ())))))
            elif child in on_stack:
                low[node] = min(low[node], index[child])
    return out


def find_cycles(graph: Mapping[str, set[str]]) -> list[list[str]]:
    """One shortest cycle ``[a, b, ..., a]`` through the first module of each cyclic component of ``graph``."""
    cycles = []
    for component in _components(graph):
        start, members = component[0], set(component)
        if len(component) == 1 and start not in graph.get(start, ()):
            continue
        came: dict[str, str] = {}
        queue = deque([start])
        while queue:
            node = queue.popleft()
            if start in graph.get(node, ()):
                path = [node]
                while path[-1] != start:
                    path.append(came[path[-1]])
                cycles.append([*reversed(path), start])
                break
            for child in sorted(graph.get(node, ())):
                if child in members and child not in came and child != start:
                    came[child] = node
                    queue.append(child)
    return sorted(cycles)


def _package(tmp_path: Path, files: Mapping[str, str]) -> Graph:
    """The import graph of a synthetic package ``pkg`` written under ``tmp_path``."""
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return import_graph(tmp_path, "pkg")


def test_torchgrow_has_no_import_cycle_package_inits_included():
    graph = with_packages(import_graph())
    assert len(graph) >= len(list((ROOT / "torchgrow").rglob("*.py"))) > 50
    assert "torchgrow.figures" in graph["torchgrow.run.runner"] and "torchgrow.bodies.base" in graph["torchgrow.bodies"]
    assert "torchgrow.bodies" in graph["torchgrow.engine"]  # engine imports bodies.base: bodies/__init__ runs
    cycles = find_cycles(graph)
    assert not cycles, "import cycles in torchgrow:\n" + "\n".join(" -> ".join(c) for c in cycles)


def test_no_module_imports_a_higher_layer_and_the_bodies_import_no_other_unit():
    graph = with_packages(import_graph())
    arrows = upward_arrows(graph)
    assert not arrows, "upward arrows in torchgrow's import graph:\n" + "\n".join(arrows)
    outside = {t for m, e in graph.items() if _unit(m) == "bodies" for t in e if _unit(t) != "bodies"}
    assert not outside, f"the bodies import {sorted(outside)}"


def test_the_layer_check_finds_an_upward_arrow_and_an_unplaced_unit():
    graph = {"torchgrow.bodies.integration": {"torchgrow.engine"}, "torchgrow.engine": set(), "torchgrow.new": set()}
    assert upward_arrows(graph) == [
        "new: in no layer of LAYERS",
        "torchgrow.bodies.integration -> torchgrow.engine (layer 0 imports layer 3)",
    ]


def test_a_cycle_through_a_package_init_is_found_only_with_its_edges(tmp_path):
    graph = _package(
        tmp_path,
        {
            "pkg/__init__.py": "from pkg.engine import run\n",
            "pkg/engine.py": "from pkg.bodies.base import Body\n",
            "pkg/bodies/__init__.py": "from pkg.bodies.base import Body\nfrom pkg.bodies.integration import Integ\n",
            "pkg/bodies/base.py": "class Body: ...\n",
            "pkg/bodies/integration.py": (
                "from pkg.bodies.base import Body\n\nclass Integ(Body):\n    def bind(self):\n"
                "        from pkg.engine import run\n"
            ),
        },
    )
    assert find_cycles(graph) == []  # the cycle runs through bodies/__init__, which no edge reaches
    full = with_packages(graph, root="pkg")
    assert full["pkg.engine"] == {"pkg.bodies.base", "pkg.bodies"} and "pkg.bodies" not in full["pkg.bodies.base"]
    assert find_cycles(full) == [["pkg.bodies", "pkg.bodies.integration", "pkg.engine", "pkg.bodies"]]


def test_the_figures_import_the_bodies_and_no_body_imports_the_vision_figure():
    graph = import_graph()
    assert "torchgrow.bodies.vision" in graph["torchgrow.figures.vision"]
    assert not {m for m in graph["torchgrow.bodies.vision"] if m.startswith("torchgrow.figures")}


def test_the_cycle_finder_finds_cycles_and_self_loops_and_passes_a_dag():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set(), "e": {"a", "e"}, "f": {"g"}, "g": {"f"}}
    assert find_cycles(graph) == [["a", "b", "c", "a"], ["e", "e"], ["f", "g", "f"]]
    assert find_cycles({"a": {"b", "c"}, "b": {"c"}, "c": set()}) == []
    chain = {f"m{i}": {f"m{i + 1}"} for i in range(3000)}  # deep: no recursion limit
    assert find_cycles(chain) == [] and find_cycles({**chain, "m3000": {"m0"}})[0][:2] == ["m0", "m1"]


def test_a_cycle_through_a_function_level_import_is_found_as_in_the_old_figures(tmp_path):
    graph = _package(
        tmp_path,
        {
            "pkg/__init__.py": "",
            "pkg/bodies/__init__.py": "from pkg.bodies.base import Body\nfrom pkg.bodies.vision import VisionBody\n",
            "pkg/bodies/base.py": "import torch\n",
            "pkg/bodies/vision.py": (
                "from pkg.bodies.base import Body\n\n"
                "class VisionBody(Body):\n    def figure(self):\n        from pkg.figures import vision_figure\n"
            ),
            "pkg/figures.py": (
                "from pkg.bodies.base import Body\n\ndef vision_figure(body):\n    from pkg.bodies.vision import LEGS\n"
            ),
        },
    )
    assert graph["pkg.bodies.vision"] == {"pkg.bodies.base", "pkg.figures"}
    assert find_cycles(graph) == [["pkg.bodies.vision", "pkg.figures", "pkg.bodies.vision"]]


def test_relative_imports_resolve_and_a_package_reexporting_its_submodules_is_no_cycle(tmp_path):
    graph = _package(
        tmp_path,
        {
            "pkg/__init__.py": "from pkg.figs import trace\n",
            "pkg/figs/__init__.py": "from .legs import trace\nfrom . import save\nfrom pkg.figs.body import draw\n",
            "pkg/figs/legs.py": "from pkg.figs import save\nfrom ..figs.save import write\nimport pkg.util\n",
            "pkg/figs/save.py": "import typing\nif typing.TYPE_CHECKING:\n    from pkg.figs.body import draw\n",
            "pkg/figs/body.py": "from .legs import trace\nfrom pkg import util\n",
            "pkg/util.py": "import os\n",
            "pkg/ns/leaf.py": "from ..util import os\n",  # a folder without __init__.py
        },
    )
    assert graph["pkg.ns.leaf"] == {"pkg.util"} and graph["pkg.ns"] == set()
    assert graph["pkg.figs"] == {"pkg.figs.legs", "pkg.figs.save", "pkg.figs.body"}
    assert graph["pkg.figs.legs"] == {"pkg.figs.save", "pkg.util"}
    assert graph["pkg.figs.body"] == {"pkg.figs.legs", "pkg.util"} and graph["pkg.figs.save"] == set()
    assert graph["pkg"] == {"pkg.figs"} and find_cycles(graph) == []
    graph["pkg.figs.save"].add("pkg.figs")  # a submodule importing a name its package re-exports: a real cycle
    assert find_cycles(graph) == [["pkg.figs", "pkg.figs.save", "pkg.figs"]]
