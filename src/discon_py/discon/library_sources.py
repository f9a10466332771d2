"""The Python sources the DISCON library runs: the import closure of its entry module.

The library's embedded interpreter imports :mod:`discon_py.discon.entry` (:data:`ENTRY`) and nothing
else of the package by itself; what the entry needs it imports in turn.  :func:`library_files` follows
those imports through the package's sources without running them (:mod:`ast`): every ``import`` and
``from ... import`` of a discon_py module, at module level or inside a function (a lazy import counts:
the library may take that path), and each imported module's parent packages (Python runs their
``__init__``).  Modules named only at run time (``importlib.import_module``) are not seen; the library's
path has none, which the tests check against the modules a load really imports.

:func:`library_sources_digest` hashes those files (relative name and bytes).  It stands for the
library's Python in :mod:`discon_py.openfast.result_cache`'s keys: an edit of the simulator, the
design, the dlc or the documentation leaves an OpenFAST run of the discon_py library valid, an edit of
the law, the parameter declarations or the entry does not.  (A change of what the closure holds is an
edit of a file inside it, so the digest moves with it.)
"""
from __future__ import annotations

import ast
import hashlib
from pathlib import Path

#: the module the library's embedded Python imports (discon_py.discon.build's start-up code)
ENTRY = "discon_py.discon.entry"

_PACKAGE = Path(__file__).resolve().parents[1]


def _modules(package: Path) -> dict[str, Path]:
    """Dotted module name -> file of every ``*.py`` of the package rooted at ``package``."""
    out = {}
    for path in package.rglob("*.py"):
        if "__pycache__" in path.parts:
            continue
        parts = [package.name, *path.relative_to(package).with_suffix("").parts]
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imported(name: str, path: Path, modules: dict[str, Path], root: str) -> set[str]:
    """The package's modules that the module ``name`` (file ``path``) imports, anywhere in its body."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    targets: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
        if isinstance(node, ast.Import):
            targets.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            targets.add(module)
            targets.update(f"{module}.{a.name}" for a in node.names)  # a submodule imported by name
    found = set()
    for target in targets:
        if not (target == root or target.startswith(root + ".")):
            continue
        while target not in modules and "." in target:  # an attribute of a module: the module
            target = target.rpartition(".")[0]
        if target in modules:
            parts = target.split(".")
            found.update(".".join(parts[:i]) for i in range(1, len(parts) + 1) if ".".join(parts[:i]) in modules)
    return found


def library_files(package: Path | None = None, entry: str = ENTRY) -> list[str]:
    """The files (relative to the package folder, posix, sorted) of the import closure of ``entry``."""
    package = Path(package) if package is not None else _PACKAGE
    modules = _modules(package)
    if entry not in modules:
        raise ValueError(f"no module {entry} under {package}")
    seen: set[str] = set()
    todo = [entry] + [".".join(entry.split(".")[:i]) for i in range(1, entry.count(".") + 1)]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        todo.extend(_imported(name, modules[name], modules, package.name) - seen)
    return sorted(modules[m].relative_to(package).as_posix() for m in seen)


def library_sources_digest(package: Path | None = None) -> str:
    """SHA-256 of the :func:`library_files` (relative name and bytes, in order)."""
    package = Path(package) if package is not None else _PACKAGE
    h = hashlib.sha256()
    for rel in library_files(package):
        h.update(rel.encode() + b"\0")
        h.update(hashlib.sha256((package / rel).read_bytes()).digest())
    return h.hexdigest()
