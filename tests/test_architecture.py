"""The package's imports go one way (docs/architecture.md): no cycle, and no layer reaching up.

Read from the source with ``ast`` (nothing is imported): every ``import`` counts, at module level
or inside a function (a lazy import is still a dependency), except those under
``if TYPE_CHECKING:`` (annotations only). The package checked is the one imported, so the test
reads whichever tree is on the path.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import hexa_check

PACKAGE = Path(hexa_check.__file__).resolve().parent


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


MODULES = _modules()


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports(name: str, source: str, is_package: bool = False) -> set[str]:
    """The hexa_check modules ``name`` (of text ``source``) imports (``from M import N`` of a submodule N: M.N)."""
    package = name if is_package else name.rpartition(".")[0]
    found: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            for alias in node.names:
                sub = f"{module}.{alias.name}"
                found.add(sub if sub in MODULES else module)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(ast.parse(source))
    return {m for m in found if m in MODULES and m != name}


GRAPH = {
    name: _imports(name, path.read_text(encoding="utf-8"), path.name == "__init__.py") for name, path in MODULES.items()
}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, edges = work[-1]
            for nxt in edges:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            else:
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
                    if len(component) > 1:
                        found.append(sorted(component))
    return found


def _reach(name: str) -> set[str]:
    """Every module ``name`` imports, directly or through others."""
    seen: set[str] = set()
    todo = [name]
    while todo:
        for nxt in GRAPH[todo.pop()]:
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def _under(module: str, prefixes: tuple[str, ...]) -> bool:
    return any(module == p or module.startswith(p + ".") for p in prefixes)


def test_the_cycle_finder_finds_a_cycle_and_a_lazy_one() -> None:
    """The finder itself: a three-module loop, a lazy (function-level) import, a TYPE_CHECKING one."""
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []
    source = (
        "from . import terminal\n"  # relative, a submodule
        "def f():\n    from hexa_check.sampling import Piece\n"  # lazy: counts
        "if TYPE_CHECKING:\n    import hexa_check.cli\n"  # annotations only: does not
    )
    assert _imports("hexa_check.report.core", source) == {"hexa_check.report.terminal", "hexa_check.sampling"}


def test_no_import_cycle_among_hexa_check_modules() -> None:
    cycles = _cycles(GRAPH)
    assert not cycles, "import cycles (lazy imports count; TYPE_CHECKING ones do not):\n" + "\n".join(
        " <-> ".join(c) for c in cycles
    )


@pytest.mark.parametrize(
    ("layer", "forbidden"),
    [
        # reporters only read results: they never run a command, a pipeline or a proposal
        (
            "hexa_check.report",
            ("hexa_check.cli", "hexa_check.proposals", "hexa_check.pipeline", "hexa_check.validation"),
        ),
        # the pure check: no proposals, no reports, no CLI, not the pipeline above it
        (
            "hexa_check.check",
            (
                "hexa_check.proposals",
                "hexa_check.report",
                "hexa_check.cli",
                "hexa_check.pipeline",
                "hexa_check.validation",
            ),
        ),
        # the result types are plain data: they import no computation at all
        ("hexa_check.results", ("hexa_check.check", "hexa_check.pipeline", "hexa_check.report", "hexa_check.cli")),
    ],
)
def test_layers_do_not_reach_up(layer: str, forbidden: tuple[str, ...]) -> None:
    """Through any chain of imports, not only directly."""
    members = [m for m in MODULES if _under(m, (layer,))]
    assert members, layer
    wrong = sorted(
        f"{m} -> {target}"
        for m in members
        for target in _reach(m)
        if _under(target, forbidden) and not _under(target, (layer,))
    )
    assert not wrong, "\n".join(wrong)


def test_only_the_commands_import_the_commands_and_the_pipeline() -> None:
    """cli/ and the Python API (hexa_check.api) are the top: no other module reaches cli/; the pipeline
    is reached only from them (and the validation module kept for old imports)."""
    top = ("hexa_check.cli", "hexa_check.__main__", "hexa_check.api")
    wrong = sorted(
        f"{m} -> {target}"
        for m in MODULES
        if not _under(m, top)
        for target in GRAPH[m]
        if _under(target, ("hexa_check.cli",))
        or (_under(target, ("hexa_check.pipeline",)) and m != "hexa_check.validation")
    )
    assert not wrong, "\n".join(wrong)
