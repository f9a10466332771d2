"""Parameter packs: a turbine's validated parameter record, compiled ahead for a host without Python.

``discon-py pack FILE -o FILE.dpk`` reads a discon_py YAML parameter file or a
ROSCO ``DISCON.IN`` with the reader the library's first call uses
(:func:`discon_py.discon.controller_input.load_controller_input`), validates it,
packs the float64 parameter record (:mod:`discon_py.params.record`) and writes
it with what the first call needs besides (the log layout) into a small
binary file.  Given such a file in accINFILE, the C shim (``csrc/pack_reader.c``)
recognises it by its magic, reads and checks it by itself and steps the law
with the compiled step linked into the library: no Python is started.

The format (version :data:`FORMAT_VERSION`, little-endian; docs/howto/deployment.md):

====== ======================== ==============================================
offset field                    meaning
====== ======================== ==============================================
0      ``char[8]`` magic        :data:`MAGIC` (``DPYPACK`` and a NUL)
8      ``uint32`` version       :data:`FORMAT_VERSION`
12     ``uint32`` n_params      float64 slots of the record
16     ``uint32`` log_decimation a log row every this many calls, 0: no log
20     ``uint32`` n_log_columns logged columns (their io slots follow)
24     ``uint32`` name_len      bytes of the turbine's name
28     ``uint32`` source_len    bytes of the source file's path
32     ``uint32`` log_header_len bytes of the log's two header lines
36     ``uint32`` reserved      0
40     ``char[48]`` layout_hash the record and state layout (NUL-padded)
88     ``char[48]`` build_hash  the sources the library's compiled step was built from
136    ``char[24]`` tables_hash the fault and signal tables of the library
160    name, source, log header (UTF-8, no NUL), ``int32[n_log_columns]``,
       ``float64[n_params]`` the record
end-8  ``uint64`` checksum      FNV-1a (64 bit) of every byte before it
====== ======================== ==============================================

The hashes are those the library was built with (``discon_py_tables.h``): a
pack written for another build, or by a discon_py with other declarations, is
refused by the library with the reason; :func:`write_pack` refuses to write a
pack the built library would refuse.
"""
from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .pack_format import FORMAT_VERSION, HEAD, MAGIC, MAX_BYTES, SUFFIX  # noqa: F401  (re-exported)

_FNV_OFFSET, _FNV_PRIME = 14695981039346656037, 1099511628211


def fnv1a(data: bytes, h: int = _FNV_OFFSET) -> int:
    """64-bit FNV-1a of ``data`` (as checkpoints use, csrc/checkpoint.c)."""
    for b in data:
        h = ((h ^ b) * _FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h



class PackError(Exception):
    """A pack cannot be written (the library would refuse it) or read."""


@dataclass(frozen=True)
class Pack:
    """The content of a pack (:func:`read_pack`)."""

    version: int
    layout_hash: str
    build_hash: str
    tables_hash: str
    name: str
    source: str
    log_decimation: int
    log_header: str
    log_columns: np.ndarray
    record: np.ndarray


def library_hashes(library: str | os.PathLike | None = None) -> dict[str, str]:
    """The layout, build and tables hashes of the built library (from its
    generated header next to it): what a pack must carry to be accepted."""
    from .build import HEADER_NAME, library_path
    lib = Path(library) if library is not None else library_path()
    header = lib.with_name(HEADER_NAME)
    try:
        text = header.read_text()
    except OSError as e:
        raise PackError(f"{header}: cannot read the library's generated header ({e.strerror}): build the "
                        f"library first with `discon-py build`") from e
    import re
    found = {}
    for key, define in (("layout_hash", "DISCON_PY_LAYOUT_HASH"), ("build_hash", "DISCON_PY_COMPILED_STEP_SOURCES"),
                        ("tables_hash", "DISCON_PY_TABLES_HASH")):
        m = re.search(rf'^#define {define} "([^"]*)"', text, re.M)
        if m is None:
            raise PackError(f"{header}: no {define}: the library is older than packs; rebuild it with "
                            f"`discon-py build`")
        found[key] = m.group(1)
    return found


def pack_bytes(parameter_file: str | os.PathLike, hashes: dict[str, str]) -> bytes:
    """The pack of one parameter file (YAML or DISCON.IN), for a library with ``hashes``."""
    from .controller_input import load_controller_input
    return pack_of(load_controller_input(parameter_file), Path(parameter_file).resolve(), hashes)


def pack_of(ps, source: str | os.PathLike, hashes: dict[str, str], record: np.ndarray | None = None) -> bytes:
    """The pack of the validated parameter set ``ps`` (its ``record()``, unless given) read from the file
    ``source`` (a resolved path), for a library with ``hashes``."""
    from .log_layout import log_columns, log_header
    from ..law.state import S
    record = np.ascontiguousarray(ps.record() if record is None else record, dtype="<f8")
    cols = log_columns(ps)
    columns = np.array([c - int(S.inputs) for c, _, _ in cols], dtype="<i4")
    decimation = int(ps.values["log_decimation"]) if ps.values["log_enabled"] else 0
    name = str(ps.values.get("name", "")).encode("utf-8", "replace")
    source = os.fsencode(str(source))
    header = log_header(cols).encode("utf-8", "replace")
    head = HEAD.pack(MAGIC, FORMAT_VERSION, record.size, decimation, columns.size, len(name), len(source),
                     len(header), 0, hashes["layout_hash"].encode(), hashes["build_hash"].encode(),
                     hashes["tables_hash"].encode())
    body = head + name + source + header + columns.tobytes() + record.tobytes()
    return body + struct.pack("<Q", fnv1a(body))


def write_pack(parameter_file: str | os.PathLike, output: str | os.PathLike,
               library: str | os.PathLike | None = None) -> Path:
    """Validate ``parameter_file`` and write its pack to ``output`` for the built
    library (default :func:`discon_py.discon.build.library_path`); returns the path.

    Raises :class:`~discon_py.errors.ParameterError` for a bad parameter file and
    :class:`PackError` when the library could not run the pack: built without a
    compiled step, or from other sources or declarations than this package's."""
    from ..law.state import layout_hash
    from .build import build_info, tables_digest
    from .numba_cache import imported_source_hash
    hashes = library_hashes(library)
    if not hashes["build_hash"]:
        reason = build_info(library).get("compiled_step_missing", "") or "see `discon-py build`"
        raise PackError(f"the library was built without a compiled step ({reason}); a pack runs only on the "
                        f"compiled step linked into the library: rebuild it where Numba can emit it")
    ours = {"layout_hash": layout_hash(), "build_hash": imported_source_hash(), "tables_hash": tables_digest()}
    for key, what in (("layout_hash", "parameter and state layout"), ("build_hash", "sources"),
                      ("tables_hash", "fault and signal tables")):
        if hashes[key] != ours[key]:
            raise PackError(f"the library was built from other {what} than the installed discon_py package "
                            f"({hashes[key][:16]}, the package has {ours[key][:16]}): rebuild it with "
                            f"`discon-py build`, then pack again")
    data = pack_bytes(parameter_file, hashes)
    out = Path(output)
    staged = out.with_name(f".{out.name}.{os.getpid()}.tmp")
    staged.write_bytes(data)
    os.replace(staged, out)
    return out


def read_pack(path: str | os.PathLike) -> Pack:
    """Read a pack back (its checksum and layout checked): for tests and inspection."""
    data = Path(path).read_bytes()
    if len(data) < HEAD.size + 8 or data[:8] != MAGIC:
        raise PackError(f"{path}: not a discon_py pack (no {MAGIC[:7].decode()} magic)")
    body, (stored,) = data[:-8], struct.unpack("<Q", data[-8:])
    if fnv1a(body) != stored:
        raise PackError(f"{path}: checksum mismatch")
    (_, version, n_params, decimation, n_cols, name_len, source_len, header_len, _,
     layout, build, tables) = HEAD.unpack_from(data)
    p = HEAD.size
    name = data[p:p + name_len].decode()
    p += name_len
    source = data[p:p + source_len].decode()
    p += source_len
    header = data[p:p + header_len].decode()
    p += header_len
    columns = np.frombuffer(data, dtype="<i4", count=n_cols, offset=p).copy()
    p += 4 * n_cols
    record = np.frombuffer(data, dtype="<f8", count=n_params, offset=p).copy()
    p += 8 * n_params
    if p != len(body):
        raise PackError(f"{path}: {len(body) - p} bytes after the record")
    strip = lambda b: b.rstrip(b"\0").decode()  # noqa: E731
    return Pack(version, strip(layout), strip(build), strip(tables), name, source, decimation, header, columns,
                record)
