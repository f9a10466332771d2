"""Import the modules a paired benchmark needs from a copy of discon_py of any revision: the
subpackage layout (from 2026-12-17), else the flat one of earlier revisions."""
from __future__ import annotations

import importlib

#: module -> its place in the subpackage layout (the flat layout names it by itself)
SUBPACKAGE_PATHS = {"law": "law.step", "parameter_file": "params.parameter_file", "signals": "law.signals",
                    "state": "law.state", "simulator": "sim.simulator", "plant": "sim.plant"}


def modules(package: str, names) -> dict:
    """{name: module} of ``names`` in package ``package``, in whichever layout it has."""
    for layout in (SUBPACKAGE_PATHS, {n: n for n in names}):
        try:
            return {n: importlib.import_module(f"{package}.{layout[n]}") for n in names}
        except ModuleNotFoundError:
            continue
    raise ModuleNotFoundError(f"{package}: neither the subpackage nor the flat layout of discon_py")
