"""Helpers shared by the pair loops of every physics module.

The pair loops visit, for particle i in cell (cx, cy, cz), the 3^d cells around it.
This is the one place that loop is written: every pair kernel runs

    for o in range(offsets.shape[0]):
        c, sx, sy, sz, ok = neighbour_cell(o, cx, cy, cz, grid)
        if not ok:
            continue
        for slot in range(cell_start[c], cell_start[c + 1]):
            j = cell_order[slot]          # r_ij = x_i - x_j + (sx, sy, sz)

``neighbour_cell`` turns stencil offset ``o`` (0 .. 3^d - 1) into the flat index of
that neighbour cell, or reports that it lies outside a non-periodic grid; on a periodic
axis it returns the shift to add to the separation x_i - x_j so that the nearest image
is used (``wrap_cell``, per axis).

Arguments that travel together are tuples built once (``SolverConfig``): a kernel gets
``kern = (kernel id, h, sigma_d / h^d, support radius)`` and ``grid = (ncell, period,
offsets)`` (``stencil_offsets``).
Two numba 0.68 pitfalls of tuples of arrays in parallel kernels, both seen here (the
writes inside ``prange`` are silently lost; reads are fine): an output must not travel
in a tuple whose members all have one type (a UniTuple), and an output tuple must be
unpacked before the ``prange`` loop, not inside it. Tuples of outputs here mix ranks,
e.g. (drho, acc), and are unpacked at the top; a lone output, such as dH/dt beside
the (T, k) tuple, is its own argument.

Every pair kernel takes ``axes = tuple(range(d))`` as its first argument. Its length
is part of its numba type, so each kernel is compiled once per dimension with
``three = len(axes) == 3`` a compile-time constant: the 2D specialisation carries no
z arithmetic or z branches in its pair loop (measured on benchmark case a: the fluid
pass is 18 % faster than with ``three`` read from the array shape at run time).
"""

import numpy as np
from numba import njit


def pair_axes(dim: int) -> tuple[int, ...]:
    """The ``axes`` argument of the pair kernels for ``dim`` dimensions."""
    return tuple(range(dim))


def stencil_offsets(dim: int) -> np.ndarray:
    """The (3^d, 3) int64 cell offsets of a neighbourhood, x fastest (z = 0 in 2D): the
    third member of the ``grid`` tuple, so ``neighbour_cell`` reads its offsets instead
    of dividing the stencil index (integer division in this loop cost 12 % of the fluid
    pass of benchmark case a)."""
    zs = (-1, 0, 1) if dim == 3 else (0,)
    rows = [(ox, oy, oz) for oz in zs for oy in (-1, 0, 1) for ox in (-1, 0, 1)]
    return np.array(rows, dtype=np.int64)


@njit(cache=True, inline="always")
def neighbour_cell(o, cx, cy, cz, grid):
    """(flat cell index, shift x, shift y, shift z [m], inside) of stencil offset ``o``
    of cell (cx, cy, cz); ``grid`` = (ncell, period, offsets), o < len(offsets)."""
    ncell, period, offsets = grid
    kx, sx, okx = wrap_cell(cx + offsets[o, 0], ncell[0], period[0])
    ky, sy, oky = wrap_cell(cy + offsets[o, 1], ncell[1], period[1])
    kz, sz, okz = wrap_cell(cz + offsets[o, 2], ncell[2], period[2])
    return kx + ncell[0] * (ky + ncell[1] * kz), sx, sy, sz, okx and oky and okz


@njit(cache=True, inline="always")
def wrap_cell(k, n, period):
    """(cell coordinate, separation shift [m], inside) for coordinate ``k`` of ``n``."""
    if k < 0:
        if period > 0.0:
            return k + n, period, True
        return k, 0.0, False
    if k >= n:
        if period > 0.0:
            return k - n, -period, True
        return k, 0.0, False
    return k, 0.0, True


@njit(cache=True, inline="always")
def cell_coords(c, ncell):
    """(cx, cy, cz) of the flat cell index ``c``."""
    nx = ncell[0]
    ny = ncell[1]
    cx = c % nx
    rest = c // nx
    return cx, rest % ny, rest // ny
