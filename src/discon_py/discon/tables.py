"""The fault and input tables the DISCON library's C side names faults and records by.

:mod:`discon_py.discon.build` writes them into the generated header
(``discon_py_tables.h``) with their digest; :func:`discon_py.discon.entry.open_turbine`
hands the digest of the installed package's tables to the shim, which refuses a
package whose tables differ from the library's (a stale library).  A module of its
own, with nothing but the law's tables to import, so that a turbine's first call does
not import the build machinery (shutil, tempfile, sysconfig) to compute it.
"""
from __future__ import annotations

import hashlib
import json


def fault_and_input_tables() -> tuple[list[tuple[int, str, str]], list[tuple[str, str, int]]]:
    """(code, name, text) of every fault and (name, unit, record) of every law input."""
    from ..law.faults import DESCRIPTIONS, Fault
    from ..law.signals import INPUTS
    faults = [(int(f), f.name, DESCRIPTIONS[f]) for f in Fault]
    inputs = [(s.name, s.unit, s.record) for s in INPUTS]
    return faults, inputs


def tables_digest() -> str:
    """Digest of the tables compiled into the header; the shim refuses to run
    with a package whose tables differ (a stale library)."""
    faults, inputs = fault_and_input_tables()
    return hashlib.sha256(json.dumps([faults, inputs]).encode()).hexdigest()[:16]
