"""What flies in a case: the discon_py library with a parameter file, or ROSCO's own library.

A :class:`ControllerSetup` is what ServoDyn needs (``DLL_FileName``,
``DLL_InFile``) plus what the metrics need (the rated generator speed) and
the parameters of a discon_py controller (its initial conditions).

* :func:`discon_py_controller`: a discon_py YAML parameter file or a ROSCO
  ``DISCON.IN`` (recognised by content, as the library does), read with
  :func:`discon_py.discon.controller_input.load_controller_input` and written complete into
  the case folder (``discon_py.yaml``, the rotor table path made relative to
  it; optionally with ``interface.log`` on), so the case records exactly what
  flew and the user's file is never touched.  The library is the built
  discon_py library (``discon-py build``).
* :func:`rosco_controller`: ROSCO's ``libdiscon.so`` from the installed
  ``rosco`` package with a ``DISCON.IN`` (by default the model's own), passed
  by absolute path so its relative references (the Cp/Ct/Cq table) resolve.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

DISCON_PY, ROSCO = "discon_py", "rosco"
PARAMETER_COPY = "discon_py.yaml"


class ControllerError(ValueError):
    """A controller cannot be set up (library not built, unreadable input)."""


@dataclass(frozen=True)
class ControllerSetup:
    """A controller for ServoDyn's Bladed interface."""

    kind: str  # DISCON_PY or ROSCO
    library: Path  # DLL_FileName
    input_file: Path  # DLL_InFile
    rated_generator_speed: float  # rad/s, for the metrics
    source: Path  # the file the user named
    parameters: object = None  # discon_py ParameterSet (None for ROSCO)

    @property
    def label(self) -> str:
        return "discon_py" if self.kind == DISCON_PY else "ROSCO"


def discon_py_library() -> Path:
    """The built discon_py DISCON library (an error says how to build it)."""
    from ..discon.build import library_path
    path = Path(library_path())
    if not path.is_file():
        raise ControllerError(f"the discon_py library is not built yet ({path}); run `discon-py build`")
    return path


def discon_py_controller(controller_file: str | os.PathLike, case_dir: str | os.PathLike,
                         log: bool = False, log_decimation: int = 1) -> ControllerSetup:
    """The discon_py library with ``controller_file`` (YAML or DISCON.IN), copied complete into
    ``case_dir``; ``log`` turns on the library's log (``<root>.discon_py.tsv``)."""
    from ..discon.controller_input import is_rosco_input, load_controller_input

    source = Path(controller_file).resolve()
    ps = load_controller_input(source)
    if log:
        ps = ps.replace(log_enabled=True, log_decimation=int(log_decimation))
    case_dir = Path(case_dir)
    case_dir.mkdir(parents=True, exist_ok=True)
    copy = case_dir / PARAMETER_COPY
    kind = "ROSCO DISCON.IN" if is_rosco_input(source) else "parameter file"
    ps.write(copy, header=f"discon_py parameters of this OpenFAST case, from the {kind} {source}")
    rated = float(ps["rated_rotor_speed"]) * float(ps["gearbox_ratio"])
    return ControllerSetup(DISCON_PY, discon_py_library(), copy.resolve(), rated, source, ps)


def controller_digest(ps) -> str:
    """SHA-256 of the controller a parameter set gives the library: its packed record (the
    simulator's own parameters, e.g. the platform's surge and tower mode, do not enter it).
    Used to reuse an OpenFAST run of the same controller on the same wind."""
    import hashlib
    return hashlib.sha256(ps.record().tobytes()).hexdigest()


def rosco_controller(discon_in: str | os.PathLike, library: str | os.PathLike | None = None) -> ControllerSetup:
    """ROSCO's library (default: the installed ``rosco`` package's) with ``discon_in``."""
    from ..discon.controller_input import is_rosco_input
    from ..rosco.discon_in import parse
    from . import rosco_files

    path = Path(discon_in).resolve()
    if not path.is_file():
        raise ControllerError(f"ROSCO's DISCON.IN {path} does not exist")
    if not is_rosco_input(path):
        raise ControllerError(f"{path} is not a ROSCO DISCON.IN (ROSCO's library reads only that format)")
    lib = Path(library).resolve() if library is not None else rosco_files.library()
    rated = parse(path).number("PC_RefSpd", expected="ROSCO's rated generator speed (rad/s)")
    return ControllerSetup(ROSCO, lib, path, rated, path)
