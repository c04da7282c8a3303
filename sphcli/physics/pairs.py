"""Helpers shared by the pair loops of every physics module.

The pair loops visit, for particle i in cell (cx, cy, cz), the (2 K + 1)^d cells
around it, K the grid's reach in cells (a cell's edge is at least support / K,
solver/neighbours.py). This is the one place that loop is written: every pair kernel
runs

    for row in range(rows.shape[0]):
        ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(row, cx, cy, cz, grid, cell_start)
        if not ok:
            continue
        for part in range(2):
            lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
            for slot in range(lo, hi):
                j = cell_order[slot]      # r_ij = x_i - x_j + (sx, sy, sz)

``neighbour_row`` gives a row of 2 K + 1 neighbour cells along x ((2 K + 1)^(d-1)
rows) as slot ranges; on a periodic axis it returns the shift to add to the separation
x_i - x_j so that the nearest image is used (``wrap_cell``, per axis).

Arguments that travel together are tuples built once (``SolverConfig``): a kernel gets
``kern = (kernel tag, h, sigma_d / h^d, support radius)`` and ``grid = (ncell, period,
rows)`` (``stencil_offsets``).
Two numba 0.68 pitfalls of tuples of arrays in parallel kernels, both seen here (the
writes inside ``prange`` are silently lost; reads are fine): an output must not travel
in a tuple whose members all have one type (a UniTuple), and an output tuple must be
unpacked before the ``prange`` loop, not inside it. Tuples of outputs here mix ranks,
e.g. (drho, acc), and are unpacked at the top; a lone output, such as dH/dt beside
the (T, k) tuple, is its own argument. A third: a tuple that holds a tuple, such as
``kern`` with its kernel tag (physics/kernels.py ``kernel_tag``), cannot be used whole
inside a ``prange`` loop (numba raises "scalar type ... given for non scalar
argument"); unpack it before the loop.

Every pair kernel takes ``axes = tuple(range(d))`` as its first argument. Its length
is part of its numba type, so each kernel is compiled once per dimension with
``three = len(axes) == 3`` a compile-time constant: the 2D specialisation carries no
z arithmetic or z branches in its pair loop (measured on benchmark case a: the fluid
pass is 18 % faster than with ``three`` read from the array shape at run time).
"""

import numpy as np
from numba import njit

#: the spread order of parallel loops over wall particles (``spread_index``): runs of
#: SPREAD_RUN consecutive particles, dealt out SPREAD runs apart
SPREAD = 16
SPREAD_RUN = 32


def pair_axes(dim: int) -> tuple[int, ...]:
    """The ``axes`` argument of the pair kernels for ``dim`` dimensions."""
    return tuple(range(dim))


def stencil_offsets(dim: int, reach: int = 1) -> np.ndarray:
    """The ((2 reach + 1)^(d-1), 2) int64 (y, z) offsets, -reach .. reach, of the rows
    of a neighbourhood (z = 0 in 2D): the third member of the ``grid`` tuple
    (``neighbour_row``). Its last row is (reach, reach) in 3D and (reach, 0) in 2D, so
    that ``stencil_reach`` reads the reach back from it."""
    ys = tuple(range(-reach, reach + 1))
    zs = ys if dim == 3 else (0,)
    return np.array([(oy, oz) for oz in zs for oy in ys], dtype=np.int64)


@njit(cache=True, inline="always")
def stencil_reach(rows):
    """The reach K in cells of the rows ``stencil_offsets`` made: the y offset of the
    last."""
    return rows[rows.shape[0] - 1, 0]


@njit(cache=True, inline="always")
def neighbour_row(r, cx, cy, cz, grid, cell_start):
    """Row ``r`` of the neighbourhood of cell (cx, cy, cz): the cells x = cx - K ..
    cx + K at the row's y and z offset (K = ``stencil_reach``), as slot ranges of
    ``cell_start``.

    Returns (inside, shift y, shift z, lo0, hi0, shift x0, lo1, hi1, shift x1): the
    row's cells are contiguous in the cell list, so one range covers them, except on
    a periodic x axis within K cells of its ends, where the wrapped cells are a second
    range with their own shift (lo1 = hi1 when there is none; a periodic axis holds at
    least 2 K + 1 cells, so that no cell is visited twice). Visiting a row as one or
    two ranges, not cell by cell, is what keeps the loop as fast as the three nested
    loops it replaced (one range per neighbour cell cost 10 % of the fluid pass of
    benchmark case a, at K = 1).
    """
    ncell, period, rows = grid
    ky, sy, oky = wrap_cell(cy + rows[r, 0], ncell[1], period[1])
    kz, sz, okz = wrap_cell(cz + rows[r, 1], ncell[2], period[2])
    nx = ncell[0]
    reach = stencil_reach(rows)
    base = nx * (ky + ncell[1] * kz)
    first = max(cx - reach, 0)
    last = min(cx + reach, nx - 1)
    lo0 = cell_start[base + first]
    hi0 = cell_start[base + last + 1]
    lo1 = 0
    hi1 = 0
    sx1 = 0.0
    if period[0] > 0.0:
        if cx < reach:
            lo1 = cell_start[base + nx + cx - reach]
            hi1 = cell_start[base + nx]
            sx1 = period[0]
        elif cx + reach > nx - 1:
            lo1 = cell_start[base]
            hi1 = cell_start[base + cx + reach - nx + 1]
            sx1 = -period[0]
    return oky and okz, sy, sz, lo0, hi0, 0.0, lo1, hi1, sx1


@njit(cache=True, inline="always")
def symmetric_cofactors(m00, m01, m02, m11, m12, m22, three):
    """(c00, c01, c02, c11, c12, c22, det) of the symmetric matrix M with upper
    triangle m: its cofactors and determinant, so that M^-1 = C / det (in 2D those of
    the upper 2 x 2 block, with c02 = c12 = c22 = 0). The moment matrices of the
    kernel-gradient corrections are inverted with it (physics/solid.py, physics/fluid.py)."""
    if not three:
        return m11, -m01, 0.0, m00, 0.0, 0.0, m00 * m11 - m01 * m01
    c00 = m11 * m22 - m12 * m12
    c01 = m02 * m12 - m01 * m22
    c02 = m01 * m12 - m02 * m11
    det = m00 * c00 + m01 * c01 + m02 * c02
    return c00, c01, c02, m00 * m22 - m02 * m02, m01 * m02 - m00 * m12, m00 * m11 - m01 * m01, det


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


@njit(cache=True, inline="always")
def spread_slots(n):
    """(rows, slots) of a loop over ``n`` particles in spread order (``spread_index``):
    rows = ceil(runs / SPREAD) for the ceil(n / SPREAD_RUN) runs of the set, and
    ``slots`` = rows x SPREAD x SPREAD_RUN >= n."""
    runs = (n + SPREAD_RUN - 1) // SPREAD_RUN
    rows = (runs + SPREAD - 1) // SPREAD
    return rows, rows * SPREAD * SPREAD_RUN


@njit(cache=True, inline="always")
def spread_index(slot, rows):
    """The particle that ``slot`` of a spread-order loop visits, or one at or past the
    end, to skip. The set is cut into runs of SPREAD_RUN consecutive particles (kept
    together for the caches) and the runs are visited as the transpose of a rows x
    SPREAD table: run r rows + j of the loop is run j SPREAD + r of the set.

    numba splits a ``prange`` into one contiguous range of slots per thread, which in
    spread order covers the whole set, a run every SPREAD runs, not one part of it. A
    wall set lists its bodies one after another and only some of it meets fluid: in
    index order one thread did all the wall continuity of benchmark case a on 2 threads
    (all 3,334 fluid neighbours in the first half of the tank), and of case c (3D,
    300k) 89 % of it. (numba's ``parallel_chunksize`` would deal out chunks instead;
    numba 0.68 with the omp and workqueue layers ignores it, measured.)"""
    turn = slot // SPREAD_RUN
    run = (turn % rows) * SPREAD + turn // rows
    return run * SPREAD_RUN + slot % SPREAD_RUN
