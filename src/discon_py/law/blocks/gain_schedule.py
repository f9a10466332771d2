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


@per_step
def sigma(x, x0, x1, y0, y1):
    """ROSCO's cubic ramp from (x0, y0) to (x1, y1) with zero slope at both ends."""
    if x < x0:
        return y0
    if x > x1:
        return y1
    if x1 <= x0:
        return y1
    d3 = (x0 - x1) ** 3
    a3 = 2.0 / d3
    a2 = -3.0 * (x0 + x1) / d3
    a1 = 6.0 * x1 * x0 / d3
    a0 = (x0 - 3.0 * x1) * x0 * x0 / d3
    return (a3 * x ** 3 + a2 * x * x + a1 * x + a0) * (y1 - y0) + y0
