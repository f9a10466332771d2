"""The binary format of a pack cache entry: its constants, shared by the writer
(:mod:`discon_py.discon.pack_cache`, where the format and the reasons for each
field are documented) and the build, which compiles them into the shim's
generated header for ``csrc/pack_cache.c`` (as :mod:`discon_py.discon.pack_format`
does for packs)."""
from __future__ import annotations

import enum
import struct

#: the variable naming the cache's folder, or turning it off
CACHE_VARIABLE = "DISCON_PY_PACK_CACHE"
OFF = ("off", "0", "no", "false")
#: the first 8 bytes of every entry
MAGIC = b"DPYPKC1\0"
#: the entry format's version (the only one the library reads)
VERSION = 1
SUFFIX = ".dpkc"
HEAD = struct.Struct("<8s8I32s")
DEPENDENCY = struct.Struct("<II48s")


class Kind(enum.IntEnum):
    """How a dependency is checked (the C side's DISCON_PY_PACK_CACHE_<NAME>)."""

    CONTENT = 1   #: a file read: the SHA-256 of its bytes
    ABSENT = 2    #: a file looked for and not there: still not there
    REGULAR = 3   #: a file checked to be a regular file, not read: still one
    IDENTITY = 4  #: a package source or folder: its stat identity
