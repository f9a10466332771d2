"""Controller input files of either format: a discon_py YAML parameter file or a ROSCO DISCON.IN.

:func:`load_controller_input` is what the DISCON library's initialisation
calls with accINFILE: it looks at the content (not the file name) and reads
a ROSCO ``DISCON.IN`` with :func:`discon_py.rosco.convert.read` (with its
companion file, if present), anything else with
:func:`discon_py.params.parameter_file.load`.
"""
from __future__ import annotations

import os

from ..errors import read_text
from ..params import parameter_file
from ..params.parameter_file import ParameterSet
from ..rosco import convert, discon_in


def is_rosco_input(path: str | os.PathLike) -> bool:
    """True if the file at ``path`` is a ROSCO DISCON.IN (judged by its content)."""
    return discon_in.looks_like_discon_in(read_text(path, "controller input file", errors="replace"))


def load_controller_input(path: str | os.PathLike) -> ParameterSet:
    """Read a discon_py YAML parameter file or a ROSCO DISCON.IN into a validated ParameterSet."""
    if is_rosco_input(path) or discon_in.foreign_controller_input(
            read_text(path, "controller input file", errors="replace")) is not None:
        return convert.read(path)
    return parameter_file.load(path)
