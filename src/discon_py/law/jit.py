"""How every per-step function is compiled: Numba's options, declared once.

Each block of the law (:mod:`discon_py.law.step` and the modules it composes) is
decorated with :data:`per_step`, or :data:`per_step_inline` for the one-line
helpers and the step's own blocks, which are inlined into their callers.

``error_model="numpy"``: a float division by zero gives inf or NaN, which
the law's finiteness checks catch (:mod:`discon_py.law.input_checks`, the record
map's command check), instead of raising ``ZeroDivisionError``.  With it no
per-step function can raise, so the compiled step contains no Python
exception machinery: the DISCON library links it ahead of time as plain
machine code (:mod:`discon_py.discon.compiled_step`), and the build verifies that no
raise site crept in.

``_nrt=False``: no Numba reference counting in the law.  The law allocates
nothing (with NRT off an allocation does not compile, so the rule is checked
by the compiler) and only borrows its caller's arrays for one call, so the
counts it would keep on them are pure cost: with NRT on, every block that
takes an array increments and decrements its count atomically (Numba's
reference-count pruning cannot remove the pairs around a call whose status
it must check), which made the block-by-block step
(:func:`discon_py.law.step.advance`) twice as slow, and cost the
single-body step most of its time too (bench/bench_law_ab.py).

``cache=True``: compiled code is kept in Numba's on-disk cache, kept
consistent with the sources by :mod:`discon_py.discon.numba_cache`.
"""
from __future__ import annotations

from numba import njit

#: options of every per-step function and of the record map's cfunc
#: (:mod:`discon_py.discon.record_map`, whose ``carray`` views need Numba's runtime to type)
OPTIONS = {"cache": True, "error_model": "numpy"}

#: the per-step functions' options: :data:`OPTIONS` without Numba's runtime (NRT) and its reference counts
LAW_OPTIONS = {**OPTIONS, "_nrt": False}

#: decorator of a per-step function
per_step = njit(**LAW_OPTIONS)

#: decorator of a per-step block inlined into its caller at the Numba IR level (one compiled body)
per_step_inline = njit(inline="always", **LAW_OPTIONS)
