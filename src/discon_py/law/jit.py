"""How every per-step function is compiled: Numba's options, declared once.

Each block of the law (:mod:`discon_py.law.step` and the modules it composes) is
decorated with :data:`per_step`, or :data:`per_step_inline` for the few
one-line helpers worth inlining into their callers.

``error_model="numpy"``: a float division by zero gives inf or NaN, which
the law's finiteness checks catch (:mod:`discon_py.law.input_checks`, the record
map's command check), instead of raising ``ZeroDivisionError``.  With it no
per-step function can raise, so the compiled step contains no Python
exception machinery: the DISCON library links it ahead of time as plain
machine code (:mod:`discon_py.discon.compiled_step`), and the build verifies that no
raise site crept in.

``cache=True``: compiled code is kept in Numba's on-disk cache, kept
consistent with the sources by :mod:`discon_py.discon.numba_cache`.
"""
from __future__ import annotations

from numba import njit

#: options of every per-step function
OPTIONS = {"cache": True, "error_model": "numpy"}

#: decorator of a per-step function
per_step = njit(**OPTIONS)

#: decorator of a small per-step helper inlined into its callers at the Numba IR level
per_step_inline = njit(inline="always", **OPTIONS)
