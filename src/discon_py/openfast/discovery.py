"""Finding the OpenFAST and TurbSim executables.

Users bring their own OpenFAST (built from source or from conda-forge).  An
executable is found, in order, through its environment variable (``$OPENFAST``,
``$TURBSIM``: a path to the executable) and then by its name on ``PATH``
(``openfast``, ``turbsim``).  When neither finds it, :class:`ExecutableNotFound`
says which variable to set.
"""
from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path


class ExecutableNotFound(FileNotFoundError):
    """An OpenFAST tool was not found; the message names the variable and the PATH name."""


@dataclass(frozen=True)
class Tool:
    """An external executable: its human name, environment variable and name on PATH."""

    label: str
    variable: str
    command: str

    def find(self) -> Path:
        """Absolute path of the executable (``$variable`` first, then ``command`` on PATH)."""
        value = os.environ.get(self.variable, "").strip()
        if value:
            path = Path(value).expanduser()
            if path.is_dir():
                path = path / self.command
            if path.is_file() and os.access(path, os.X_OK):
                return path.resolve()
            raise ExecutableNotFound(
                f"{self.label} not found: ${self.variable} is {value!r}, which is not an executable file")
        found = shutil.which(self.command)
        if found:
            return Path(found).resolve()
        raise ExecutableNotFound(
            f"{self.label} not found: set ${self.variable} to the executable or put {self.command} on PATH")

    def available(self) -> bool:
        """True when :meth:`find` would succeed."""
        try:
            self.find()
        except ExecutableNotFound:
            return False
        return True


OPENFAST = Tool("OpenFAST", "OPENFAST", "openfast")
TURBSIM = Tool("TurbSim", "TURBSIM", "turbsim")


def find_openfast() -> Path:
    """The OpenFAST executable ($OPENFAST, then ``openfast`` on PATH)."""
    return OPENFAST.find()


def find_turbsim() -> Path:
    """The TurbSim executable ($TURBSIM, then ``turbsim`` on PATH)."""
    return TURBSIM.find()
