"""Step the built DISCON library from Python, as a Bladed-style host would.

>>> from discon_py.harness.library import Library, LibraryTurbine
>>> lib = Library()                                   # the built libdiscon_py.so
>>> wt = LibraryTurbine(lib, "params/usflowt.yaml", "out/T1")
>>> out = wt.step(time=0.0, dt=0.02, generator_speed=50.25, blade_pitch=0.1)
>>> out["pitch_command"], out["torque_command"], out["fail"], out["message"]
>>> wt.close()

:class:`Library` loads a library with cffi (ABI mode) and calls ``DISCON``
with an avrSWAP array the caller owns.  Loaded into this process, the
library attaches to the running interpreter (it does not start a second
one) and must have been built for it.  :class:`LibraryTurbine` steps one
turbine with named inputs like :class:`discon_py.harness.controller.Controller` and
reads the commands back from the records the library writes: the first call
is iStatus = 0, later ones 1.  Inputs reach the library as float32, the
commands come back as float32.

Tests that may crash the host (hostile inputs) drive the library from the C
test host ``tests/c/host.c`` in a subprocess instead (``tests/host_runner.py``).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..discon.controller_input import load_controller_input
from ..discon.record_map import ballast_force_record, cable_records
from ..law.signals import INPUTS, OUTPUTS, O

#: ServoDyn's avcMSG size (record 49) and avrSWAP size (record 129)
MESSAGE_SIZE = 8197
RECORDS = 3300

_INPUT_RECORDS = {s.name: s.record for s in INPUTS}


def command_records(values: dict) -> list[tuple[str, int]]:
    """(output name, avrSWAP record) of every command the library writes for
    these parameter values: pitch (45; 42-44 repeat it, or with individual pitch
    control 45 and 42-44 are the blades' commands), torque (47), then the cable
    DeltaL / DeltaLdot and the ballast column forces when enabled.  (The flap
    records 120-122 hold degrees, the flap outputs radians: not listed.)"""
    if values.get("ipc_mode", "none") != "none":
        out = [("blade_pitch_command_1", OUTPUTS[O.pitch_command].record)]
        out += [(f"blade_pitch_command_{k + 1}", OUTPUTS[O.blade_pitch_command_1 + k].record) for k in range(1, 3)]
        out.append(("torque_command", OUTPUTS[O.torque_command].record))
    else:
        out = [("pitch_command", OUTPUTS[O.pitch_command].record),
               ("torque_command", OUTPUTS[O.torque_command].record)]
    if values["cable_control"]:
        for k in range(values["cable_count"]):
            dl, dldot = cable_records(values["cable_first_channel"], k)
            out += [(f"cable_delta_length_{k + 1}", dl), (f"cable_delta_length_rate_{k + 1}", dldot)]
    if values["ballast_control"]:
        for k in range(values["ballast_columns"]):
            out.append((f"ballast_force_{k + 1}",
                        ballast_force_record(values["ballast_first_stc_group"], values["stc_group_size"], k)))
    return out


class Library:
    """A Bladed-style DISCON library loaded into this process."""

    def __init__(self, path: str | os.PathLike | None = None):
        import cffi
        if path is None:
            from ..discon.build import library_path
            path = library_path()
        self.path = Path(path)
        self._ffi = cffi.FFI()
        self._ffi.cdef("void DISCON(float *avrSWAP, int *aviFAIL, const char *accINFILE, char *avcOUTNAME, "
                       "char *avcMSG);")
        # cffi's ABI-mode calls release the GIL, which the library's initialisation takes in
        # this process (ctypes.CDLL would too; with ctypes.PyDLL, which keeps it, two calling threads
        # could deadlock: one holding the GIL waits for the library's lock, held by one waiting for the GIL)
        self._lib = self._ffi.dlopen(str(self.path))

    def call(self, swap: np.ndarray, istatus: int, infile: str, outname: str,
             message_size: int = MESSAGE_SIZE, set_sizes: bool = True) -> tuple[int, str]:
        """One DISCON call; returns (aviFAIL, avcMSG).

        ``swap`` is the turbine's float32 avrSWAP array (keep passing the same
        one: the library identifies a turbine by its avcOUTNAME root and array).
        Record 1 is set to ``istatus``; with ``set_sizes`` records 49-51 are
        set from the string sizes and record 129 from ``swap.size`` if zero.
        """
        if swap.dtype != np.float32 or not swap.flags.c_contiguous:
            raise TypeError("avrSWAP must be a contiguous float32 array")
        ffi = self._ffi
        infile_b, outname_b = os.fsencode(infile), os.fsencode(outname)
        swap[0] = istatus
        if set_sizes:
            swap[48] = message_size
            swap[49] = len(infile_b) + 1
            swap[50] = len(outname_b) + 1
            if swap[128] == 0:
                swap[128] = swap.size
        fail = ffi.new("int *")
        msg = ffi.new("char[]", max(message_size, 1))
        self._lib.DISCON(ffi.from_buffer("float[]", swap), fail, ffi.new("char[]", infile_b),
                         ffi.new("char[]", outname_b), msg)
        return int(fail[0]), ffi.string(msg).decode("utf-8", "replace")


class LibraryTurbine:
    """One turbine stepped through the library with named inputs (like Controller)."""

    def __init__(self, library: Library, parameter_file: str | os.PathLike, root: str | os.PathLike,
                 records: int = RECORDS, extension: str = ".SrvD"):
        self.library = library
        self.parameter_file = str(parameter_file)
        self.root = str(root)
        self.outname = self.root + extension
        self.swap = np.zeros(records, dtype=np.float32)
        self.swap[128] = records
        self.started = False
        self._outputs = command_records(load_controller_input(parameter_file).values)

    def call(self, istatus: int) -> tuple[int, str]:
        return self.library.call(self.swap, istatus, self.parameter_file, self.outname)

    def step(self, **signals: float) -> dict:
        """Set the named inputs' records, call (iStatus 0 the first time, then 1),
        return the commands read back plus ``fail`` (aviFAIL) and ``message``."""
        for name, value in signals.items():
            try:
                self.swap[_INPUT_RECORDS[name] - 1] = value
            except KeyError:
                raise TypeError(f"unknown input signal {name!r}; known: {', '.join(_INPUT_RECORDS)}") from None
        fail, msg = self.call(1 if self.started else 0)
        self.started = True
        out: dict = {name: float(self.swap[rec - 1]) for name, rec in self._outputs}
        out["fail"] = fail
        out["message"] = msg
        return out

    def checkpoint(self) -> tuple[int, str]:
        return self.call(-8)

    def restart(self) -> tuple[int, str]:
        fail, msg = self.call(-9)
        if fail >= 0:
            self.started = True
        return fail, msg

    def close(self) -> tuple[int, str]:
        fail, msg = self.call(-1)
        self.started = False
        return fail, msg
