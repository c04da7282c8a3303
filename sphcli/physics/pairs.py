"""Helpers shared by the pair loops of every physics module.

The pair loops visit, for particle i in cell (cx, cy, cz), the 3^d cells around it.
This is the one place that loop is written: every pair kernel runs

    for o in range(stencil_size(axes)):
        c, sx, sy, sz, ok = neighbour_cell(o, cx, cy, cz, ncell, period)
        if not ok:
            continue
        for slot in range(cell_start[c], cell_start[c + 1]):
            j = cell_order[slot]          # r_ij = x_i - x_j + (sx, sy, sz)

``neighbour_cell`` turns stencil offset ``o`` (0 .. 3^d - 1) into the flat index of
that neighbour cell, or reports that it lies outside a non-periodic grid; on a periodic
axis it returns the shift to add to the separation x_i - x_j so that the nearest image
is used (``wrap_cell``, per axis).

Arguments that travel together are tuples built once (``SolverConfig``): a kernel gets
``kern = (kernel id, h, sigma_d / h^d, support radius)`` and ``grid = (ncell, period)``.
An array a parallel kernel writes must not travel in a tuple whose members all have
one type (a numba UniTuple): with numba 0.68 the writes inside ``prange`` are lost
(reads are fine). Tuples of outputs here mix ranks, e.g. (drho, acc); a lone output,
such as dH/dt beside the (T, k) tuple, is its own argument.

Every pair kernel takes ``axes = tuple(range(d))`` as its first argument. Its length
is part of its numba type, so each kernel is compiled once per dimension with
``three = len(axes) == 3`` a compile-time constant: the 2D specialisation carries no
z arithmetic or z branches in its pair loop (measured on benchmark case a: the fluid
pass is 18 % faster than with ``three`` read from the array shape at run time).
"""

from numba import njit


def pair_axes(dim: int) -> tuple[int, ...]:
    """The ``axes`` argument of the pair kernels for ``dim`` dimensions."""
    return tuple(range(dim))


@njit(cache=True, inline="always")
def stencil_size(axes):
    """Cells in the neighbourhood of a cell: 3^d (a compile-time constant)."""
    return 27 if len(axes) == 3 else 9


@njit(cache=True, inline="always")
def neighbour_cell(o, cx, cy, cz, ncell, period):
    """(flat cell index, shift x, shift y, shift z [m], inside) of stencil offset ``o``
    of cell (cx, cy, cz): offsets (o % 3 - 1, o // 3 % 3 - 1, o // 9 - 1); a 2D grid
    (one z cell) uses o < 9 only."""
    kx, sx, okx = wrap_cell(cx + o % 3 - 1, ncell[0], period[0])
    ky, sy, oky = wrap_cell(cy + (o // 3) % 3 - 1, ncell[1], period[1])
    kz, sz, okz = wrap_cell(cz + o // 9 - (1 if ncell[2] > 1 else 0), ncell[2], period[2])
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
