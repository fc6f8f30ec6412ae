"""The house rules of the layout: no import cycle, and every import goes down the data flow.

Imports are read from the sources (module level and inside functions; ``if TYPE_CHECKING:`` blocks
are annotations, not imports). Importing ``a.b.c`` runs the packages ``a`` and ``a.b`` first, so
those count as imported too.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import pytest
from helpers import ROOT

PACKAGES = ("uavmap", "sims", "planners")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))}


def _imports(path: Path) -> set[str]:
    """Modules of this repository that ``path`` imports."""
    tree = ast.parse(path.read_text())
    annotations_only = {id(n) for node in ast.walk(tree)
                        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)
                        for n in ast.walk(node)}
    names: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in annotations_only:
            continue
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
    out = set()
    for name in names:
        parts = name.split(".")
        out |= {".".join(parts[:i]) for i in range(1, len(parts) + 1)}
    return {m for m in out if m in MODULES}


@functools.cache
def _graph() -> dict[str, set[str]]:
    graph = {}
    for m, p in MODULES.items():
        ancestors = {".".join(m.split(".")[:i]) for i in range(1, m.count(".") + 1)}
        graph[m] = _imports(p) - ancestors - {m}  # a package's own __init__ is already running
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_layout_is_read_from_the_sources():
    graph = _graph()
    assert {"uavmap.movement", "uavmap.pddl.writer", "uavmap.planning.engines",
            "uavmap.mission.executor", "uavmap.readwrite.uai", "uavmap.campaign.tables"} <= set(graph)
    assert "uavmap.movement" in graph["uavmap.mission.state"]
    assert "uavmap.mrf" in graph["uavmap.readwrite.uai"]


def test_no_import_cycle_in_uavmap_and_sims():
    graph = _graph()
    # planners/ is left out: its search <-> siw cycle belongs to the SIW engine's own issue
    ours = {m: {d for d in deps if not d.startswith("planners")} for m, deps in graph.items()
            if not m.startswith("planners")}
    assert _cycles(ours) == []


# lower layers never import higher ones (docs/design.md, "How it is built")
BELOW = {
    "uavmap.errors": (),
    "uavmap.field": ("uavmap.errors",),
    "uavmap.mrf": ("uavmap.errors", "uavmap.field"),
    "uavmap.movement": ("uavmap.errors", "uavmap.field"),
    "uavmap.kernels": ("uavmap.errors",),
}
NOT_ABOVE = {
    "uavmap.readwrite": ("uavmap.belief", "uavmap.gains", "uavmap.pddl", "uavmap.planning", "uavmap.mission"),
    "uavmap.belief": ("uavmap.gains", "uavmap.pddl", "uavmap.planning", "uavmap.mission", "uavmap.readwrite"),
    "uavmap.sampling": ("uavmap.belief", "uavmap.pddl", "uavmap.planning", "uavmap.mission"),
    "uavmap.gains": ("uavmap.pddl", "uavmap.planning", "uavmap.mission"),
    "uavmap.pddl": ("uavmap.belief", "uavmap.gains", "uavmap.planning", "uavmap.mission"),
    "uavmap.planning": ("uavmap.belief", "uavmap.gains", "uavmap.mission", "uavmap.campaign"),
    "uavmap.mission": ("uavmap.campaign", "uavmap.cli", "uavmap.report"),
    "planners": ("uavmap",),
    "sims": ("uavmap.pddl", "uavmap.planning", "uavmap.mission", "uavmap.belief", "uavmap.gains"),
}


@pytest.mark.parametrize("low", sorted(BELOW))
def test_bottom_modules_import_only_what_is_below(low):
    assert _graph()[low] <= set(BELOW[low])


@pytest.mark.parametrize("layer", sorted(NOT_ABOVE))
def test_no_layer_imports_a_higher_one(layer):
    graph = _graph()
    wrong = {(m, d) for m, deps in graph.items() if m == layer or m.startswith(layer + ".")
             for d in deps for high in NOT_ABOVE[layer] if d == high or d.startswith(high + ".")}
    assert wrong == set()
