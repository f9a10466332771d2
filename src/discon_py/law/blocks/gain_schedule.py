"""Gain schedules: piecewise-linear lookup on the packed record (Numba).

A schedule is a set of arrays in the parameter record that share one
breakpoint array (the steady blade pitch of each operating point, as ROSCO
indexes its PI gains on pitch rather than on an estimated wind speed;
eq:pi_gains is evaluated at each operating point by tuning).  Outside the
breakpoints the end values are held.
"""
from ..jit import per_step, per_step_inline
from ..record_arrays import array_item, array_length


@per_step
def bracket(params, x_base, x, hint):
    """Locate ``x`` in the breakpoints at ``params[x_base]`` (count, then values).

    Returns ``(k, w)``: interpolate as ``(1 - w) y[k] + w y[k + 1]``; ``w`` is
    0 or 1 at and beyond the ends.  ``hint`` (the last ``k``) makes the search
    O(1) for slowly moving ``x``.
    """
    n = array_length(params, x_base)
    if n <= 1 or x <= array_item(params, x_base, 0):
        return 0, 0.0
    if x >= array_item(params, x_base, n - 1):
        return n - 2, 1.0
    k = hint
    if k < 0 or k > n - 2:
        k = 0
    while k > 0 and x < array_item(params, x_base, k):
        k -= 1
    while k < n - 2 and x >= array_item(params, x_base, k + 1):
        k += 1
    x0 = array_item(params, x_base, k)
    x1 = array_item(params, x_base, k + 1)
    return k, (x - x0) / (x1 - x0)


@per_step_inline
def value(params, y_base, k, w):
    """The scheduled value of the array at ``params[y_base]`` for bracket ``(k, w)``."""
    if array_length(params, y_base) == 1:
        return array_item(params, y_base, 0)
    return (1.0 - w) * array_item(params, y_base, k) + w * array_item(params, y_base, k + 1)
