"""The packed record's arrays as the per-step law reads them (Numba).

An array parameter (a gain schedule, the notch lists, the rotor table's axes)
is packed at its offset ``P.<name>`` as its length, then its values
(:data:`discon_py.params.record.ARRAY_LENGTH`, :data:`~discon_py.params.record.ARRAY_VALUES`).
The law reads it only through these two accessors, never by an offset of
its own, so the layout is stated once, in :mod:`discon_py.params.record`.
Both are inlined into their callers: the same loads as a literal offset.
"""
from ..params.record import ARRAY_LENGTH, ARRAY_VALUES
from .jit import per_step_inline


@per_step_inline
def array_length(params, array):
    """The number of values of the array at offset ``array`` (``P.<name>``)."""
    return int(params[array + ARRAY_LENGTH])


@per_step_inline
def array_item(params, array, n):
    """Value ``n`` (from 0) of the array at offset ``array`` (``P.<name>``)."""
    return params[array + ARRAY_VALUES + n]
