"""Python side of the DISCON library: what the C shim calls once per turbine.

``discon/csrc/discon_shim.c`` calls :func:`open_turbine` (through cffi's embedding,
see :mod:`discon_py.discon.build`) on a turbine's first call (iStatus = 0)
or on a restart (-9), :func:`check_checkpoint` on a restart (the checkpoint's
parameters must be the turbine's own, its state must pass the law's checks),
and :func:`close_turbine` on its final call (-1).  Nothing here runs on the
time step.

:func:`open_turbine` loads the parameter file named by accINFILE, packs its
record, allocates a fresh state vector (:func:`discon_py.law.state.new_state`),
keeps both alive in a registry keyed by the turbine's avcOUTNAME root, and
hands the shim raw pointers to them, their sizes, which compiled record map
to call (:func:`step_choice`), the state offsets the shim reads for fault
messages, the log layout and the hashes a checkpoint is checked against.

Which step: the record map linked into the library ahead of time
(:mod:`discon_py.discon.compiled_step`) when it was built from the package's
current sources, so that a start-up imports neither Numba nor its cache;
otherwise the JIT-compiled :data:`discon_py.discon.record_map.discon_step` (compiled, or
loaded from Numba's cache).  The environment variable ``DISCON_PY_STEP``
overrides the choice: ``jit`` always takes the JIT-compiled step,
``compiled`` requires the linked one (an error if it is missing or stale).

After a successful load that chose the linked step, :func:`open_turbine` writes
the file's pack cache entry (:mod:`discon_py.discon.pack_cache`): a later first
call of the same, unchanged file starts from it in C, without Python.  A cached
turbine's restart is checked here too (:func:`check_cached_checkpoint`), with
the same checks and messages as :func:`check_checkpoint`.

Return codes (the shim's contract): 1 ok; -1 this turbine cannot start (the
message names the file, key and reason); -2 the library cannot start at all
(Numba or the package failed; permanent).
"""
from __future__ import annotations

import os
import stat
import sys
import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from ..law.faults import STEP_COMPLETED
from ..law.signals import IO_OUTPUTS, IO_SIZE, O
from ..law.state import STATE_SIZE, S, layout_hash, new_state
from ..params.parameter_file import ParameterSet
from .log_layout import log_columns, log_header  # noqa: F401  (re-exported)

OK, TURBINE_ERROR, STARTUP_ERROR = 1, -1, -2

LOG_SUFFIX = ".discon_py.tsv"
CHECKPOINT_SUFFIX = ".discon_py.chkp"




#: parameter sets loaded by :func:`load_parameters`: (path as given, absolute path) ->
#: (the files the load read or looked for, with their identities; the ParameterSet)
_LOADED: OrderedDict = OrderedDict()
#: how many parameter files' validated sets are kept
LOADED_MAX = 32


def load_parameters(path: str | os.PathLike) -> ParameterSet:
    """The parameters of one turbine from ServoDyn's DLL_InFile.

    A discon_py YAML parameter file or a ROSCO ``DISCON.IN`` (recognised by
    its content, read with its optional companion file); see
    :func:`discon_py.discon.controller_input.load_controller_input`.

    A file this process loaded before is not parsed again while every file
    that load read (the file, its rotor performance table, a companion file)
    and the companion file it looked for are unchanged
    (:func:`discon_py.errors.file_identity`: the same inode, size, modification
    and change times): the turbines of a farm sharing a parameter file, or a
    host opening case after case, start in a millisecond instead of the YAML
    parse's quarter second.  Only successful loads are kept, the last
    :data:`LOADED_MAX` files.
    """
    return loaded(path)[1]


def loaded(path: str | os.PathLike) -> tuple[tuple, ParameterSet]:
    """:func:`load_parameters`, with what the load looked at: (absolute path, identity) of every file it read
    and of the companion file it looked for (identity None: absent), as the pack cache records them
    (:mod:`discon_py.discon.pack_cache`)."""
    from ..errors import file_identity, recorded_reads
    from ..rosco.convert import default_companion_path
    from .controller_input import load_controller_input
    key = (os.fspath(path), os.path.abspath(os.fspath(path)))
    hit = _LOADED.get(key)
    if hit is not None and all(file_identity(p) == identity for p, identity in hit[0]):
        _LOADED.move_to_end(key)
        return hit
    with recorded_reads() as reads:
        ps = load_controller_input(path)
    companion = os.path.abspath(default_companion_path(key[1]))
    depends = list(reads)
    if companion not in (p for p, _ in reads):
        depends.append((companion, file_identity(companion)))
    _LOADED[key] = (tuple(depends), ps)
    _LOADED.move_to_end(key)
    while len(_LOADED) > LOADED_MAX:
        _LOADED.popitem(last=False)
    return _LOADED[key]


@dataclass
class _Turbine:
    """Everything one turbine's C side points into: kept alive until its close."""

    root: str
    parameters: ParameterSet
    record: np.ndarray
    state: np.ndarray
    columns: np.ndarray
    keep: list = field(default_factory=list)


class _Registry:
    """Open turbines by avcOUTNAME root (the shim serialises calls; the lock guards direct use)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._turbines: dict[str, _Turbine] = {}

    def add(self, turbine: _Turbine) -> bool:
        with self._lock:
            if turbine.root in self._turbines:
                return False
            self._turbines[turbine.root] = turbine
            return True

    def remove(self, root: str) -> bool:
        with self._lock:
            return self._turbines.pop(root, None) is not None

    def get(self, root: str) -> _Turbine | None:
        with self._lock:
            return self._turbines.get(root)

    def __len__(self) -> int:
        with self._lock:
            return len(self._turbines)


TURBINES = _Registry()


#: at most this many characters of a root are quoted in a message (as the C side's QUOTE_MAX)
QUOTE_MAX = 200


def quoted(text: str) -> str:
    """``text``, cut to :data:`QUOTE_MAX` characters and "..." if longer."""
    return text if len(text) <= QUOTE_MAX else text[:QUOTE_MAX] + "..."


def _write_message(ffi, message, size: int, text: str) -> None:
    if size <= 0:
        return
    data = text.encode("utf-8", "replace")[:size - 1]
    ffi.memmove(message, data + b"\0", len(data) + 1)


STEP_VARIABLE = "DISCON_PY_STEP"


def step_choice(linked_sources: str, environ=os.environ) -> bool:
    """True to step with the record map linked into the library (built from
    ``linked_sources``), False for the JIT-compiled one; raises ValueError
    for a ``DISCON_PY_STEP`` that cannot be honoured."""
    from .numba_cache import imported_source_hash
    wanted = environ.get(STEP_VARIABLE, "")
    if wanted not in ("", "jit", "compiled"):
        raise ValueError(f"{STEP_VARIABLE} = '{wanted}': expected 'jit', 'compiled' or unset")
    if wanted == "jit":
        return False
    current = bool(linked_sources) and linked_sources == imported_source_hash()
    if wanted == "compiled" and not current:
        why = "was built without a compiled step" if not linked_sources else \
            "was built from other sources than the installed package's"
        raise ValueError(f"{STEP_VARIABLE} = 'compiled', but the library {why}: rebuild it with `discon-py build`")
    return current


def _record_map():
    """The JIT-compiled record map (compiled or loaded from Numba's cache on first use)."""
    from . import record_map
    return record_map


#: the kinds of file a root may not name: the files derived from it would be written beside a device
_NOT_A_ROOT = ((stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
               (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"))


def root_problem(root: str) -> str | None:
    """Why ``root`` (avcOUTNAME without its extension) cannot be the root of the files the library derives
    from it (``<root>.discon_py.tsv``, ``<root>.discon_py.chkp``, beside the root in its folder), or None.
    A root naming a device, FIFO or socket (avcOUTNAME ``/dev/null``) is refused: its derived files would
    be written into ``/dev`` or beside a pipe.  A root that does not exist yet, a regular file or a folder
    (its derived files are its siblings) is accepted."""
    try:
        mode = os.stat(root).st_mode
    except (OSError, ValueError):
        return None  # not there (the usual case), or a name the file system cannot hold: writing will say
    kind = next((name for test, name in _NOT_A_ROOT if test(mode)), None)
    if kind is None:
        return None
    return (f"avcOUTNAME's root '{quoted(root)}' is {kind}: the files the library derives from it "
            f"('{quoted(root)}{LOG_SUFFIX}', '.discon_py.chkp') would be written beside it in "
            f"'{quoted(os.path.dirname(root) or '.')}'; give an output root in a folder of the simulation's own")


def open_turbine(ffi, parameter_file, root, info, message, message_size: int) -> int:
    """Initialise one turbine for the shim; see the module docstring."""
    try:
        linked = ffi.string(info.compiled_step_sources).decode() if info.compiled_step_sources else ""
        use_linked = step_choice(linked)
    except ValueError as e:
        _write_message(ffi, message, message_size, str(e))
        return STARTUP_ERROR
    except BaseException as e:  # noqa: BLE001 - e.g. a library older than the package's struct
        _write_message(ffi, message, message_size,
                       f"the library does not match the installed discon_py package ({type(e).__name__}: {e}); "
                       f"rebuild it with `discon-py build`")
        return STARTUP_ERROR
    if linked and not use_linked and os.environ.get(STEP_VARIABLE, "") != "jit":
        print("discon_py: the library's compiled step was built from other sources than the installed "
              "package's; stepping with the JIT-compiled law (slower start-up) until `discon-py build`",
              file=sys.stderr)
    try:
        step_address = 0 if use_linked else _record_map().discon_step.address
    except BaseException as e:  # noqa: BLE001 - every failure must reach avcMSG
        _write_message(ffi, message, message_size,
                       f"Numba could not compile the record map (discon_py.discon.record_map): {type(e).__name__}: {e}")
        return STARTUP_ERROR
    try:
        from .tables import tables_digest
        tables = tables_digest()
    except BaseException as e:  # noqa: BLE001
        _write_message(ffi, message, message_size,
                       f"discon_py could not read its fault and signal tables: {type(e).__name__}: {e}")
        return STARTUP_ERROR
    path = os.fsdecode(ffi.string(parameter_file))
    key = os.fsdecode(ffi.string(root))
    refused = root_problem(key)
    if refused is not None:
        _write_message(ffi, message, message_size, refused)
        return TURBINE_ERROR
    try:
        looked_at, ps = loaded(path)
        record = np.ascontiguousarray(ps.record(), dtype=np.float64)
        state = new_state()
        cols = log_columns(ps)
        columns = np.array([c - int(S.inputs) for c, _, _ in cols], dtype=np.int32)  # slots of a log row
        turbine = _Turbine(key, ps, record, state, columns)
        strings = {name: ffi.new("char[]", os.fsencode(text)) for name, text in (
            ("log_header", log_header(cols)), ("log_path", key + LOG_SUFFIX), ("layout_hash", layout_hash()),
            ("tables_hash", tables), ("parameter_file", str(Path(path).resolve())))}
        turbine.keep.extend(strings.values())
    except ParameterError as e:
        _write_message(ffi, message, message_size, str(e))
        return TURBINE_ERROR
    except Exception as e:  # noqa: BLE001
        _write_message(ffi, message, message_size, f"{path}: {type(e).__name__}: {e}")
        return TURBINE_ERROR
    if not TURBINES.add(turbine):
        _write_message(ffi, message, message_size,
                       f"turbine '{quoted(key)}' is already open in this process (another copy of the library "
                       f"serves it); give each turbine its own output file root")
        return TURBINE_ERROR

    info.params = ffi.cast("double *", record.ctypes.data)
    info.state = ffi.cast("double *", state.ctypes.data)
    info.n_params = record.size
    info.n_state = STATE_SIZE
    info.use_compiled_step = 1 if use_linked else 0
    info.step = ffi.cast("void *", step_address)
    info.step_completed = STEP_COMPLETED
    info.io_first = int(S.inputs)  # the io vector's home; a logged call's step writes a log row instead
    info.io_size = IO_SIZE
    info.io_outputs = IO_OUTPUTS
    info.state_fault_detail = int(S.fault_detail)
    info.output_fault_input = int(O.fault_input)
    info.log_decimation = int(ps.values["log_decimation"]) if ps.values["log_enabled"] else 0
    info.log_columns_count = columns.size
    info.log_columns = ffi.cast("int32_t *", columns.ctypes.data)
    for name, c in strings.items():
        setattr(info, name, c)
    if use_linked:  # the step a pack runs: the next first call of this file may start from its pack
        try:
            from . import pack_cache
            pack_cache.store(path, ps, record, looked_at,
                             {"layout_hash": layout_hash(), "build_hash": linked, "tables_hash": tables})
        except Exception:  # noqa: BLE001 - the cache never changes a start-up (store says why on stderr)
            pass
    return OK


def record_difference(checkpoint: np.ndarray, record: np.ndarray) -> str | None:
    """The first parameter whose slots differ (bit for bit) between two packed
    records, as "<key> = <checkpoint's> (the parameter file has <ours>)"; None if equal."""
    from ..params.record import DERIVED, PACKED, P
    if checkpoint.shape != record.shape:
        return f"{checkpoint.size} parameter slots, this discon_py has {record.size}"
    differ = checkpoint.view(np.uint64) != record.view(np.uint64)
    if not differ.any():
        return None
    k = int(np.flatnonzero(differ)[0])
    names = [(int(P[p.name]), p.size, p.key) for p in PACKED] + [(int(P[n]), 1, f"{n} (derived)") for n in DERIVED]
    first, size, key = next(x for x in names if x[0] <= k < x[0] + x[1])
    where = "" if size == 1 else f"[{k - first}]"
    return f"{key}{where} = {float(checkpoint[k])!r} (the parameter file has {float(record[k])!r})"


def check_checkpoint(ffi, root, checkpoint, params, n_params: int, state, n_state: int, message,
                     message_size: int) -> int:
    """Whether the turbine ``root`` (open, with its validated parameters) may
    restore the parameter record and state of a checkpoint: the record must be
    the turbine's own, bit for bit (the checkpoint's parameters are never used:
    they are those of the parameter file, read again and validated, or the
    restore is refused), and the state must pass :func:`discon_py.law.state.check_state`.
    1, or -1 with the message naming the checkpoint and the parameter's key or
    the state slot."""
    key = os.fsdecode(ffi.string(root))
    path = os.fsdecode(ffi.string(checkpoint))
    try:
        turbine = TURBINES.get(key)
        if turbine is None:
            raise RuntimeError("the turbine is not open")
        ck_params = np.frombuffer(ffi.buffer(params, 8 * n_params), dtype=np.float64).copy()
        ck_state = np.frombuffer(ffi.buffer(state, 8 * n_state), dtype=np.float64).copy()
        problem = checkpoint_problem(path, ck_params, ck_state, turbine.record, turbine.parameters.source)
        if problem is not None:
            _write_message(ffi, message, message_size, problem)
            return TURBINE_ERROR
    except Exception as e:  # noqa: BLE001 - every failure must reach avcMSG
        _write_message(ffi, message, message_size, f"{path}: refused: {type(e).__name__}: {e}")
        return TURBINE_ERROR
    return OK


def checkpoint_problem(path: str, ck_params: np.ndarray, ck_state: np.ndarray, record: np.ndarray,
                       source: str) -> str | None:
    """Why a restart of a turbine whose validated record is ``record`` (read from ``source``) may not
    restore a checkpoint's parameters and state (the message, naming the checkpoint ``path`` and the key
    or slot), or None: the record must be the turbine's own, bit for bit (the checkpoint's parameters
    are never used), and the state must pass :func:`discon_py.law.state.check_state`."""
    from ..law.state import check_state
    diff = record_difference(ck_params, record)
    if diff is not None:
        return (f"{path}: refused: the checkpoint's parameter {diff}: a restart takes the parameters "
                f"of {source}, validated, and they must be the checkpoint's (the "
                f"file changed since the checkpoint was written, or the checkpoint was altered)")
    problem = check_state(ck_state, record)
    if problem is not None:
        return f"{path}: refused: {problem}"
    return None


def check_cached_checkpoint(ffi, source, checkpoint, record, n_record: int, params, n_params: int, state,
                            n_state: int, message, message_size: int) -> int:
    """:func:`check_checkpoint` for a turbine the library opened from the pack cache
    (:mod:`discon_py.discon.pack_cache`), which this registry does not hold: its validated ``record`` and
    the ``source`` its load named are given; the same checks and messages as for the YAML path's turbine."""
    path = os.fsdecode(ffi.string(checkpoint))
    try:
        own = np.frombuffer(ffi.buffer(record, 8 * n_record), dtype=np.float64).copy()
        ck_params = np.frombuffer(ffi.buffer(params, 8 * n_params), dtype=np.float64).copy()
        ck_state = np.frombuffer(ffi.buffer(state, 8 * n_state), dtype=np.float64).copy()
        problem = checkpoint_problem(path, ck_params, ck_state, own, ffi.string(source).decode("utf-8",
                                                                                               "surrogateescape"))
    except Exception as e:  # noqa: BLE001 - every failure must reach avcMSG
        problem = f"{path}: refused: {type(e).__name__}: {e}"
    if problem is not None:
        _write_message(ffi, message, message_size, problem)
        return TURBINE_ERROR
    return OK


def close_turbine(ffi, root) -> int:
    """Forget a turbine: its record and state are freed once the shim stops using them."""
    return OK if TURBINES.remove(os.fsdecode(ffi.string(root))) else TURBINE_ERROR
