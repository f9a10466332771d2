"""Import the modules a paired benchmark needs from a copy of discon_py of any revision: the plant as
a layer of its own (plant/, issue 26), else the subpackage layout (from 2026-12-17) with the plant in
sim/, else the flat one of earlier revisions."""
from __future__ import annotations

import importlib
from pathlib import Path

#: module -> its place in the subpackage layout (the flat layout names it by itself)
SUBPACKAGE_PATHS = {"law": "law.step", "parameter_file": "params.parameter_file", "signals": "law.signals",
                    "state": "law.state", "simulator": "sim.simulator", "plant": "sim.plant"}
#: the same with the plant in its own layer (``plant`` names the module that holds ``Plant``)
PLANT_LAYER_PATHS = dict(SUBPACKAGE_PATHS, plant="plant.model")


def modules(package: str, names) -> dict:
    """{name: module} of ``names`` in package ``package``, in whichever layout it has."""
    for layout in (PLANT_LAYER_PATHS, SUBPACKAGE_PATHS, {n: n for n in names}):
        try:
            return {n: importlib.import_module(f"{package}.{layout[n]}") for n in names}
        except ModuleNotFoundError:
            continue
    raise ModuleNotFoundError(f"{package}: none of the plant-layer, subpackage and flat layouts of discon_py")


def known_keys_only(path: Path, package: str, ps) -> Path:
    """The case file for ``package``: without the keys its declarations do not know.  A key that
    holds its default leaves the case unchanged; one that does not is reported, and the earlier
    package flies the case with its own model of what that key describes (the series then differ)."""
    import importlib

    import yaml
    try:
        declarations = importlib.import_module(f"{package}.params.declarations")
    except ImportError:
        declarations = importlib.import_module(f"{package}.declarations")
    from discon_py.params.declarations import BY_KEY
    known = set(declarations.BY_KEY)
    data = yaml.safe_load(path.read_text())
    for key, p in BY_KEY.items():
        if key in known:
            continue
        if ps[p.name] != p.default:
            print(f"note: {key} = {ps[p.name]!r} (default {p.default!r}) is unknown to {package}: left out there")
        *parents, leaf = key.split(".")
        chain = [data]
        for part in parents:
            chain.append(chain[-1].get(part, {}))
        chain[-1].pop(leaf, None)
        for parent, part in zip(reversed(chain[:-1]), reversed(parents)):  # sections left empty go too
            if parent.get(part) == {}:
                parent.pop(part)
    out = path.with_name(f"case_{package}.yaml")
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out
