"""The binary format of a parameter pack: its constants, shared by the writer
(:mod:`discon_py.discon.pack`) and the build, which compiles them into the
shim's generated header for ``csrc/pack_reader.c``.  The layout of the fields
is documented in :mod:`discon_py.discon.pack` and docs/howto/deployment.md."""
from __future__ import annotations

import struct

#: the first 8 bytes of every pack (the shim recognises a pack by them, whatever the file's name)
MAGIC = b"DPYPACK\0"
#: version of the format written by discon_py.discon.pack and the only one the shim reads
FORMAT_VERSION = 1
#: the fixed header: magic, 8 uint32, three hash fields (160 bytes)
HEAD = struct.Struct("<8s8I48s48s24s")
#: largest pack the shim reads (a record is about 45 kB)
MAX_BYTES = 1 << 22
#: the suffix `discon-py pack` gives a pack by default
SUFFIX = ".dpk"
