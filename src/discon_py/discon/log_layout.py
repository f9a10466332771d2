"""The columns of a turbine's log file: which io slots are logged, and the two header lines.

Shared by the Python path's first call (:func:`discon_py.discon.entry.open_turbine`), which hands
them to the shim, and by the packs (:mod:`discon_py.discon.pack`, and through it the pack cache),
which carry them for the C side: declared once, so that a pack's turbine logs what the YAML file's does.
"""
from __future__ import annotations

from ..law.signals import INPUTS, OUTPUTS
from ..law.state import S
from ..params.parameter_file import ParameterSet


def log_columns(ps: ParameterSet) -> list[tuple[int, str, str]]:
    """(state slot, name, unit) of each logged column: every input, then the
    outputs of the enabled features (unused actuator channels left out)."""
    v = ps.values
    cols = [(int(S.inputs) + k, s.name, s.unit) for k, s in enumerate(INPUTS)]
    skip = set()
    for i in range(len(OUTPUTS)):
        name = OUTPUTS[i].name
        if name.startswith("ballast_force_"):
            if not v["ballast_control"] or int(name.rsplit("_", 1)[1]) > v["ballast_columns"]:
                skip.add(i)
        elif name.startswith("cable_delta_length"):
            if not v["cable_control"] or int(name.rsplit("_", 1)[1]) > v["cable_count"]:
                skip.add(i)
    cols += [(int(S.outputs) + k, s.name, s.unit) for k, s in enumerate(OUTPUTS) if k not in skip]
    return cols


def log_header(columns: list[tuple[int, str, str]]) -> str:
    """Two tab-separated header lines: names, then units (read with
    ``pandas.read_csv(path, sep="\\t", header=[0, 1])``)."""
    return "\t".join(n for _, n, _ in columns) + "\n" + "\t".join(u for _, _, u in columns) + "\n"
