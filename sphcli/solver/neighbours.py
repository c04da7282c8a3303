"""Cell lists for the neighbour search.

The domain is covered by a grid of cells whose edge is at least the kernel support
radius over the grid's reach K, so every neighbour of a particle lies in its own cell
or one of the (2 K + 1)^d cells around it. The list is rebuilt every step by a
counting sort (O(n)):

    cell_start[c] .. cell_start[c + 1]   slots of cell c in cell_order
    cell_order[slot]                     particle index

On a periodic axis the cell count divides the period exactly and the pair loops
wrap the cell index, adding the period to the separation of wrapped pairs. Particles
are re-sorted by cell from time to time (``cell_sort_permutation``) so that the
neighbours of a particle are near it in memory.
"""

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sphcli.physics.pairs import cell_coords, stencil_offsets, stencil_reach, wrap_cell

#: the reach K of the solver's grid: cells of half the kernel support, searched 5^d
#: around a particle. The cells tested cover 2.5^d support^d instead of 3^d: 31 % fewer
#: candidate pairs in 2D and 42 % in 3D (of which 28 % and 10 % lie within the support
#: at K = 1, benchmark cases n and c). Against K = 1, stepping both alternately in one
#: process (scripts/bench.py's cases, one / two threads): case a +12 % / +8 %, case n
#: +4 % / +5 %, case c at 101k particles +13 % / +13 %; K = 3 gave a +6 % / +3 % and
#: n +7 % / +8 %. The grid holds 4 (2D) or 8 (3D) times the cells of K = 1: at most 15
#: per particle in the shipped cases, and 3D runs grow by 251 bytes per added particle
#: (220-231 at K = 1, case c).
SOLVER_REACH = 2


@dataclass
class CellGrid:
    """Geometry of the cell grid; padded to three axes (a 2D grid has one z cell)."""

    lo: np.ndarray  # (3,) lower corner [m]
    cell_size: np.ndarray  # (3,) cell edge per axis [m]
    ncell: np.ndarray  # (3,) int64 cell counts
    period: np.ndarray  # (3,) period length per axis, 0 where not periodic [m]
    offsets: np.ndarray  # ((2 K + 1)^(d-1), 2) int64 row offsets (physics/pairs.py)
    radius: float  # every point within this distance of a particle is in its stencil [m]

    @property
    def kernel_tuple(self) -> tuple:
        """The ``grid`` argument of the pair kernels: (ncell, period, offsets)."""
        return (self.ncell, self.period, self.offsets)

    @classmethod
    def build(cls, lo, hi, support: float, periodic, reach: int = 1) -> "CellGrid":
        """A grid over [lo, hi] with cells no smaller than ``support / reach``, searched
        ``reach`` cells around a particle's (physics/pairs.py ``neighbour_row``).

        On a periodic axis [lo, hi] is one period; elsewhere the grid is padded by
        ``support`` so particles just outside the bounds still bin correctly.
        """
        dim = len(lo)
        lo3 = np.zeros(3)
        size3 = np.ones(3)
        n3 = np.ones(3, dtype=np.int64)
        per3 = np.zeros(3)
        for d in range(dim):
            length = float(hi[d] - lo[d])
            if periodic[d]:
                n = max(int(np.floor(length * reach / support)), 1)
                lo3[d] = lo[d]
                size3[d] = length / n
                n3[d] = n
                per3[d] = length
            else:
                n = int(np.ceil(length * reach / support)) + 2 * reach
                lo3[d] = lo[d] - support
                size3[d] = support / reach
                n3[d] = n
        radius = reach * float(size3[:dim].min())
        return cls(lo3, size3, n3, per3, stencil_offsets(dim, reach), radius)

    @property
    def reach(self) -> int:
        """K: the cells searched on each side of a particle's."""
        return int(self.offsets[-1, 0])

    @property
    def total(self) -> int:
        return int(np.prod(self.ncell))


@njit(parallel=True, cache=True)
def _cell_index(x, lo, cell_size, ncell, out):
    n, dim = x.shape
    for i in prange(n):
        c = 0
        stride = 1
        for d in range(dim):
            k = int(np.floor((x[i, d] - lo[d]) / cell_size[d]))
            if k < 0:
                k = 0
            elif k >= ncell[d]:
                k = ncell[d] - 1
            c += k * stride
            stride *= ncell[d]
        out[i] = c


@njit(cache=True)
def _counting_sort(cell_of, ncells, cell_start, cell_order):
    """Stable counting sort: counts per cell, their running sum (the end of each
    cell's slots), then the particles placed from the last one down, each cell's end
    moving back to its start (no fill array to allocate and copy)."""
    cell_start[:] = 0
    n = cell_of.shape[0]
    for i in range(n):
        cell_start[cell_of[i]] += 1
    for c in range(1, ncells):
        cell_start[c] += cell_start[c - 1]
    cell_start[ncells] = n
    for i in range(n - 1, -1, -1):
        c = cell_of[i]
        slot = cell_start[c] - 1
        cell_start[c] = slot
        cell_order[slot] = i


@njit(cache=True)
def particles_in_marked_cells(cell_of, marked):
    """Indices of the particles whose cell is marked (``marked[cell] != 0``), ascending:
    numpy's ``flatnonzero(marked[cell_of])`` in one loop without its temporary (6 us
    against 42 us for the 20k fluid particles of benchmark case a, every step)."""
    out = np.empty(cell_of.shape[0], dtype=np.int64)
    count = 0
    for i in range(cell_of.shape[0]):
        if marked[cell_of[i]]:
            out[count] = i
            count += 1
    return out[:count].copy()


class CellList:
    """The cell list of one particle set on a shared ``CellGrid``; arrays are reused."""

    def __init__(self, grid: CellGrid):
        self.grid = grid
        self.cell_start = np.zeros(grid.total + 1, dtype=np.int64)
        self.cell_of = np.zeros(0, dtype=np.int64)
        self.cell_order = np.zeros(0, dtype=np.int64)

    def update(self, x: np.ndarray) -> None:
        """Bin the positions ``x`` (n, dim)."""
        n = x.shape[0]
        if self.cell_of.shape[0] != n:
            self.cell_of = np.zeros(n, dtype=np.int64)
            self.cell_order = np.zeros(n, dtype=np.int64)
        g = self.grid
        _cell_index(x, g.lo, g.cell_size, g.ncell, self.cell_of)
        _counting_sort(self.cell_of, g.total, self.cell_start, self.cell_order)

    def neighbourhood_occupied(self) -> np.ndarray:
        """Per cell, 1 where this list has a particle in the stencil around it (or in
        it): a pair loop of another set may skip particles in cells marked 0."""
        g = self.grid
        out = np.zeros(g.total, dtype=np.uint8)
        _mark_neighbourhoods(self.cell_start, g.kernel_tuple, out)
        return out

    def sort_permutation(self) -> np.ndarray:
        """Particle order that makes cells contiguous in memory (after ``update``)."""
        return self.cell_order.copy()


@njit(cache=True)
def _mark_neighbourhoods(cell_start, grid, out):
    """out[c] = 1 for every cell c within the stencil's reach (wrapped on periodic axes)
    of a cell that holds a particle; ``grid`` = (ncell, period, rows)."""
    ncell, period, rows = grid
    reach = stencil_reach(rows)
    for c in range(cell_start.shape[0] - 1):
        if cell_start[c + 1] == cell_start[c]:
            continue
        cx, cy, cz = cell_coords(c, ncell)
        for r in range(rows.shape[0]):
            ky, _, oky = wrap_cell(cy + rows[r, 0], ncell[1], period[1])
            kz, _, okz = wrap_cell(cz + rows[r, 1], ncell[2], period[2])
            if not (oky and okz):
                continue
            for ox in range(-reach, reach + 1):
                kx, _, okx = wrap_cell(cx + ox, ncell[0], period[0])
                if okx:
                    out[kx + ncell[0] * (ky + ncell[1] * kz)] = 1


@njit(parallel=True, cache=True)
def wrap_periodic(x, lo, period):
    """Map positions on periodic axes back into [lo, lo + period)."""
    n, dim = x.shape
    for i in prange(n):
        for d in range(dim):
            if period[d] > 0.0:
                s = x[i, d] - lo[d]
                if s < 0.0 or s >= period[d]:
                    x[i, d] = lo[d] + s - np.floor(s / period[d]) * period[d]


@njit(parallel=True, cache=True)
def outside_box(x, lo, hi, period):
    """Mask of particles outside [lo, hi] on non-periodic axes."""
    n, dim = x.shape
    out = np.zeros(n, dtype=np.bool_)
    for i in prange(n):
        for d in range(dim):
            if period[d] == 0.0 and (x[i, d] < lo[d] or x[i, d] > hi[d]):
                out[i] = True
    return out


@njit(parallel=True, cache=True)
def count_outside_box(x, lo, hi, period):
    """How many particles lie outside [lo, hi] on non-periodic axes (``outside_box``
    without its mask: most steps lose none)."""
    n, dim = x.shape
    count = 0
    for i in prange(n):
        gone = 0
        for d in range(dim):
            if period[d] == 0.0 and (x[i, d] < lo[d] or x[i, d] > hi[d]):
                gone = 1
        count += gone
    return count
