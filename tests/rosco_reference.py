"""Helpers for the ROSCO agreement tests: drive NREL ROSCO's compiled DISCON and discon_py with the
same avrSWAP input sequence.

ROSCO (PyPI ``rosco``, a test-only dependency) ships ``rosco/lib/libdiscon.so``.  It keeps its
state in Fortran SAVE variables and refuses a second initialisation in one process, prints
banners to stdout and writes files next to avcOUTNAME, so every run happens in a fresh
subprocess (this file run as a script) with a temporary working directory.

The built discon_py library is driven the same way (its own subprocess, through its DISCON entry
point, :class:`discon_py.harness.library.Library`).

An input sequence is a float array shaped (steps, len(COLUMNS)); column ``c`` is written to
avrSWAP record ``COLUMNS[c].record`` (blade pitch also to records 33 and 34).  Both sides see
the values rounded to float32, as the avrSWAP array holds them.
"""
from __future__ import annotations

import ctypes
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Column:
    name: str      # discon_py input signal
    record: int    # avrSWAP record (1-based)


COLUMNS = (
    Column("time", 2),
    Column("dt", 3),
    Column("blade_pitch", 4),
    Column("generator_power", 15),
    Column("generator_speed", 20),
    Column("rotor_speed", 21),
    Column("generator_torque", 23),
    Column("hub_wind_speed", 27),
    Column("tower_top_acceleration", 53),
    Column("nacelle_pitch_acceleration", 83),
    Column("blade_root_moment_1", 30),
    Column("blade_root_moment_2", 31),
    Column("blade_root_moment_3", 32),
    Column("azimuth", 60),
    Column("nacelle_vane", 24),
    Column("nacelle_heading", 37),
)
C = {c.name: k for k, c in enumerate(COLUMNS)}
N_RECORDS = 3300
BLADE_PITCH_RECORDS = (33, 34)


def rosco_paths() -> tuple[Path, Path]:
    """(libdiscon.so, Examples/Test_Cases) of the installed rosco wheel."""
    import rosco
    root = Path(rosco.__file__).resolve().parent
    return root / "lib" / "libdiscon.so", root.parent / "Examples" / "Test_Cases"


def as_float32(seq: np.ndarray) -> np.ndarray:
    return np.asarray(seq, dtype=np.float32).astype(np.float64)


def write_discon_in(source: Path, dest: Path, changes: dict[str, str] | None = None) -> Path:
    """Copy a DISCON.IN with some values replaced (key -> new value text, keys any case) and its
    PerfFileName made absolute, so the copy works from any folder."""
    pending = {k.upper(): v for k, v in (changes or {}).items()}
    out = []
    for line in source.read_text().splitlines():
        value, bang, comment = line.partition("!")
        words = comment.split()
        if bang and value.strip() and words:
            key = words[0].upper()
            if key in pending:
                line = f"{pending.pop(key):<19} !{comment}"  # a space before the comment, whatever the length
            elif key == "PERFFILENAME":
                table = (source.parent / value.strip().strip('"')).resolve()
                line = f'"{table}"   !{comment}'
        out.append(line)
    if pending:
        raise KeyError(f"keys not found in {source}: {', '.join(pending)}")
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_text("\n".join(out) + "\n")
    return dest


# ------------------------------------------------------------- DISCON libraries
def run_rosco(discon_in: Path, seq: np.ndarray, workdir: Path) -> dict[str, np.ndarray]:
    """Step ROSCO's libdiscon.so through ``seq`` in a fresh subprocess."""
    return _run_library("rosco", rosco_paths()[0], discon_in, seq, workdir)


def run_discon_py_library(library: Path, discon_in: Path, seq: np.ndarray, workdir: Path,
                          n_records: int = N_RECORDS) -> dict[str, np.ndarray]:
    """Step the built discon_py DISCON library through ``seq`` in a fresh subprocess, with an avrSWAP
    of ``n_records`` records (record 129)."""
    return _run_library("discon_py", library, discon_in, seq, workdir, n_records)


def _run_library(kind: str, library: Path, discon_in: Path, seq: np.ndarray, workdir: Path,
                 n_records: int = N_RECORDS) -> dict[str, np.ndarray]:
    """Returns pitch (record 45), torque (47), aviFAIL, the blade pitch commands (42-44, ``blade_pitch``
    shaped (steps, 3)) and the flap commands (120-122 converted from degrees to rad, ``flap``) per step,
    the first message and the stdout."""
    workdir.mkdir(parents=True, exist_ok=True)
    np.save(workdir / "inputs.npy", np.asarray(seq, dtype=np.float64))
    proc = subprocess.run([sys.executable, str(Path(__file__).resolve()), kind, str(library), str(discon_in),
                           str(workdir / "case.SrvD"), str(workdir / "inputs.npy"), str(workdir / "outputs.npy"),
                           str(n_records)],
                          cwd=workdir, capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"{kind} subprocess failed ({proc.returncode}):\n{proc.stdout[-2000:]}\n"
                           f"{proc.stderr[-2000:]}")
    out = np.load(workdir / "outputs.npy")
    msg = (workdir / "message.txt").read_text() if (workdir / "message.txt").exists() else ""
    return {"pitch": out[:, 0], "torque": out[:, 1], "fail": out[:, 2], "blade_pitch": out[:, 3:6],
            "flap": np.radians(out[:, 6:9]), "yaw_rate": out[:, 9], "message": msg, "stdout": proc.stdout}


def _rosco_caller(lib_path: str):
    lib = ctypes.CDLL(lib_path)
    discon = lib.DISCON
    discon.argtypes = [ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_int), ctypes.c_char_p,
                       ctypes.c_char_p, ctypes.c_char_p]
    discon.restype = None
    msg = ctypes.create_string_buffer(1025)
    fail = ctypes.c_int(0)

    def call(swap: np.ndarray, istatus: int, infile: str, outname: str) -> tuple[int, str]:
        infile_b, outname_b = infile.encode(), outname.encode()
        swap[0] = istatus
        swap[49 - 1] = 1024               # avcMSG capacity
        swap[50 - 1] = len(infile_b)      # accINFILE length
        swap[51 - 1] = len(outname_b)     # avcOUTNAME length
        fail.value = 0
        discon(swap.ctypes.data_as(ctypes.POINTER(ctypes.c_float)), ctypes.byref(fail), infile_b, outname_b, msg)
        return fail.value, msg.value.decode(errors="replace").strip()

    return call


def _subprocess_main(kind: str, lib_path: str, discon_in: str, outname: str, inputs_path: str,
                     outputs_path: str, n_records: str = str(N_RECORDS)) -> None:
    seq = np.load(inputs_path)
    if kind == "rosco":
        call = _rosco_caller(lib_path)
    else:
        from discon_py.harness.library import Library
        call = Library(lib_path).call
    swap = np.zeros(int(n_records), dtype=np.float32)
    swap[129 - 1] = int(n_records)
    swap[61 - 1] = 3              # number of blades
    swap[28 - 1] = 1              # individual pitch control available (ROSCO refuses IPC without it)
    out = np.full((seq.shape[0], 10), np.nan)
    first_message = ""
    for k in range(seq.shape[0]):
        for c, col in enumerate(COLUMNS):
            swap[col.record - 1] = seq[k, c]
        for r in BLADE_PITCH_RECORDS:
            swap[r - 1] = seq[k, C["blade_pitch"]]
        fail, msg = call(swap, 0 if k == 0 else 1, discon_in, outname)
        out[k, :3] = (swap[45 - 1], swap[47 - 1], fail)
        out[k, 3:6] = swap[42 - 1:45 - 1]
        out[k, 6:9] = swap[120 - 1:123 - 1]
        out[k, 9] = swap[48 - 1]
        if fail != 0 and not first_message:
            first_message = msg
        if fail < 0:
            break
    np.save(outputs_path, out)
    Path(outputs_path).with_name("message.txt").write_text(first_message)


# --------------------------------------------------------------- discon_py side
def run_discon_py(params, seq: np.ndarray) -> dict[str, np.ndarray]:
    """Step discon_py's per-step law (the Numba law the Controller and the library run) through ``seq``."""
    from discon_py.law import step as law
    from discon_py.law.signals import N_INPUTS, N_OUTPUTS, I, O
    from discon_py.law.state import new_state

    record = params.record() if hasattr(params, "record") else params
    state, outputs, inputs = new_state(), np.zeros(N_OUTPUTS), np.zeros(N_INPUTS)
    n = seq.shape[0]
    res = {"pitch": np.zeros(n), "torque": np.zeros(n), "fault": np.zeros(n, dtype=int), "region": np.zeros(n),
           "blade_pitch": np.zeros((n, 3)), "flap": np.zeros((n, 3)), "yaw_rate": np.zeros(n)}
    idx = [int(I[c.name]) for c in COLUMNS]
    for k in range(n):
        inputs[idx] = seq[k]
        res["fault"][k] = law.step(record, state, inputs, outputs)
        res["pitch"][k] = outputs[O.blade_pitch_command_1]   # record 45: blade 1's command, as ROSCO
        res["blade_pitch"][k] = outputs[O.blade_pitch_command_1:O.blade_pitch_command_1 + 3]
        res["flap"][k] = outputs[O.flap_command_1:O.flap_command_1 + 3]
        res["torque"][k] = outputs[O.torque_command]
        res["region"][k] = outputs[O.region]
        res["yaw_rate"][k] = outputs[O.yaw_rate_command]
    return res


if __name__ == "__main__":
    _subprocess_main(*sys.argv[1:8])
