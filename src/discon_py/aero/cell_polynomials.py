"""Compiled evaluation of the bicubic cell polynomials of a
:class:`~discon_py.aero.surfaces.BicubicSurface`: the one evaluator that the
surfaces (tuning) and the simulator's plant kernels share.

A surface on grids ``x[0..nx-1]``, ``y[0..ny-1]`` holds one polynomial per
cell, ``f = sum_pq c[4 p + q] t^p u^q`` with ``t, u`` the position in the
cell scaled to [0, 1].  :func:`locate` finds the cell (the index clamped to
the table, the position not: outside the table the edge cell's polynomial
continues), :func:`cell_value` and :func:`cell_slopes` evaluate a cell's 16
coefficients stored from offset ``o`` of a flat vector (the plant keeps Cp
and Ct of a cell side by side, at offsets 0 and 16).
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def locate(grid, inv_step, x):
    """(cell index, position in the cell) of ``x`` on the grid, the index clamped to the table;
    O(1) on a uniform grid (``inv_step`` = 1 / spacing > 0), else a binary search (``inv_step`` 0)."""
    n = grid.size
    if inv_step > 0.0:
        f = (x - grid[0]) * inv_step
        i = int(f)
        if i < 0:
            i = 0
        elif i > n - 2:
            i = n - 2
        return i, f - i
    i = np.searchsorted(grid, x, side="right") - 1
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    return i, (x - grid[i]) / (grid[i + 1] - grid[i])


@njit(cache=True, inline="always", error_model="numpy")
def cell_value(c, o, t, u):
    """sum_pq c[o + 4 p + q] t^p u^q (Horner in both variables)."""
    r0 = c[o + 0] + u * (c[o + 1] + u * (c[o + 2] + u * c[o + 3]))
    r1 = c[o + 4] + u * (c[o + 5] + u * (c[o + 6] + u * c[o + 7]))
    r2 = c[o + 8] + u * (c[o + 9] + u * (c[o + 10] + u * c[o + 11]))
    r3 = c[o + 12] + u * (c[o + 13] + u * (c[o + 14] + u * c[o + 15]))
    return r0 + t * (r1 + t * (r2 + t * r3))


@njit(cache=True, error_model="numpy")
def cell_slopes(c, o, t, u):
    """(df/dt, df/du) of the cell polynomial at offset ``o``."""
    tp = (1.0, t, t * t, t * t * t)
    dtp = (0.0, 1.0, 2.0 * t, 3.0 * t * t)
    up = (1.0, u, u * u, u * u * u)
    dup = (0.0, 1.0, 2.0 * u, 3.0 * u * u)
    ft = 0.0
    fu = 0.0
    for p in range(4):
        for q in range(4):
            ft += c[o + 4 * p + q] * dtp[p] * up[q]
            fu += c[o + 4 * p + q] * tp[p] * dup[q]
    return ft, fu


@njit(cache=True, error_model="numpy")
def evaluate(x_grid, y_grid, coefficients, xs, ys, values, x_slopes, y_slopes, with_slopes):
    """Values (and, if ``with_slopes``, df/dx and df/dy) of the surface at the points
    ``(xs[k], ys[k])`` into the output vectors; ``coefficients`` shaped (nx-1, ny-1, 16)."""
    for k in range(xs.size):
        i, t = locate(x_grid, 0.0, xs[k])
        j, u = locate(y_grid, 0.0, ys[k])
        c = coefficients[i, j]
        values[k] = cell_value(c, 0, t, u)
        if with_slopes:
            ft, fu = cell_slopes(c, 0, t, u)
            x_slopes[k] = ft / (x_grid[i + 1] - x_grid[i])
            y_slopes[k] = fu / (y_grid[j + 1] - y_grid[j])
