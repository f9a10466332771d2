"""The package layout is the architecture: no module imports another in a circle, and each
subpackage imports only the stages before it in the flow params -> tuning -> law -> discon
(with aero and the plant's physics below params, which checks a file against the plant's mass matrix
and line model, and harness, sim, study, rosco and openfast beside the flow)."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "discon_py"

#: which subpackages (and top-level modules) each one may import; anything else is a layering error
ALLOWED = {
    "errors": set(),
    "quantities": set(),
    "cli_values": set(),
    "aero": {"errors"},
    "plant": {"aero", "errors"},
    "params": {"aero", "plant", "errors"},
    "law": {"params", "quantities"},
    "tuning": {"aero", "plant", "params", "errors"},
    "rosco": {"aero", "params", "errors"},
    "discon": {"law", "params", "rosco", "errors"},
    "harness": {"discon", "law", "params"},
    "sim": {"aero", "law", "params", "plant", "harness", "tuning", "errors", "quantities"},
    "study": {"sim", "openfast", "plant", "tuning", "params", "harness", "law", "errors", "quantities", "cli_values"},
    "openfast": {"aero", "discon", "harness", "rosco", "sim", "plant", "tuning", "params", "law", "errors",
                 "cli_values"},
    "identify": {"aero", "openfast", "rosco", "sim", "plant", "params", "errors"},
    # the controller designed on the identified plant: tuning's rules, then the built-in simulator in the loop
    "design": {"aero", "identify", "openfast", "rosco", "harness", "law", "sim", "plant", "tuning", "params",
               "dlc", "errors"},
    # the whole-range evaluation: OpenFAST cases on the study's executors
    "dlc": {"openfast", "study", "sim", "discon", "params", "errors", "cli_values"},
    "cli": {"params", "plant", "tuning", "discon", "sim", "study", "rosco", "openfast", "identify", "design", "dlc",
            "errors", "cli_values"},
    # the documentation's generated reference pages read the stages they describe
    "reference_pages": {"discon", "law", "params", "errors", "study", "openfast", "plant"},
    "__init__": {"discon"},
}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def import_graph() -> dict[str, set[str]]:
    """Module -> the package modules it imports, anywhere in its body (lazy imports included)."""
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package[:len(package) - (node.level - 1)]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                for alias in node.names:
                    candidate = f"{target}.{alias.name}"
                    deps.add(candidate if candidate in modules else target)
            elif isinstance(node, ast.Import):
                deps.update(a.name for a in node.names)
        # a module's own parent packages are imported with it, not by it
        graph[name] = {d for d in deps if d in modules and d != name and not name.startswith(d + ".")}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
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

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def _stage(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_no_module_imports_in_a_circle():
    assert cycles(import_graph()) == []


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_each_subpackage_imports_only_the_stages_before_it():
    graph = import_graph()
    stages = {_stage(m) for m in graph}
    assert stages <= set(ALLOWED), f"a new subpackage needs its place in ALLOWED: {stages - set(ALLOWED)}"
    wrong = sorted(f"{m} imports {d}" for m, deps in graph.items() for d in deps
                   if _stage(d) != _stage(m) and _stage(d) not in ALLOWED[_stage(m)])
    assert wrong == []


@pytest.mark.parametrize("stage", ["params", "aero", "plant", "law", "tuning", "discon", "sim", "study", "rosco",
                                   "harness", "openfast", "dlc"])
def test_every_stage_is_a_subpackage_with_a_docstring(stage):
    init = PACKAGE / stage / "__init__.py"
    assert init.exists(), f"{stage}/ is not a package"
    assert ast.get_docstring(ast.parse(init.read_text())), f"{stage}/__init__.py says nothing of what it holds"


def test_reading_a_parameter_file_does_not_load_the_compiled_plant():
    """params sits above the plant's pure-Python physics (mass matrix, line model) only: loading a file
    must not import Numba or the plant's compiled kernels."""
    import subprocess
    import sys
    path = PACKAGE.parents[1] / "params" / "usflowt.yaml"
    code = (f"import sys; from discon_py.params import parameter_file; parameter_file.load({str(path)!r}); "
            "print(sorted(m for m in sys.modules if m == 'numba' or m.startswith('discon_py.plant.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == str(sorted(["discon_py.plant.frame", "discon_py.plant.layout", "discon_py.plant.mooring",
                                      "discon_py.plant.structure_mass"]))
