"""Cell lists and the per-step particle loops of the time loop against plain numpy."""

import numpy as np
import pytest
from numba import njit

from sphcli.physics.pairs import (
    SPREAD,
    SPREAD_RUN,
    cell_coords,
    neighbour_row,
    spread_index,
    spread_slots,
)
from sphcli.physics.timestep import max_norms
from sphcli.solver.neighbours import (
    CellGrid,
    CellList,
    count_outside_box,
    outside_box,
    particles_in_marked_cells,
)


def _points(n: int, dim: int, seed: int = 3) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-0.05, 1.05, size=(n, dim))


def test_cell_list_is_a_stable_sort_by_cell():
    for dim in (2, 3):
        x = _points(5000, dim)
        grid = CellGrid.build(np.zeros(dim), np.ones(dim), 0.07, [False] * dim)
        cells = CellList(grid)
        cells.update(x)
        order = np.argsort(cells.cell_of, kind="stable")
        np.testing.assert_array_equal(cells.cell_order, order)
        counts = np.bincount(cells.cell_of, minlength=grid.total)
        np.testing.assert_array_equal(np.diff(cells.cell_start), counts)
        assert cells.cell_start[0] == 0 and cells.cell_start[-1] == len(x)


@njit
def _stencil_neighbour_counts(x, cells, grid, support):
    """Per particle, how many particles (itself included) the pair loop of
    physics/pairs.py finds within ``support``, with the nearest image on periodic axes."""
    cell_of, cell_start, cell_order = cells
    ncell, period, rows = grid
    n, dim = x.shape
    out = np.zeros(n, dtype=np.int64)
    for i in range(n):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        for row in range(rows.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, cell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    j = cell_order[slot]
                    r2 = (x[i, 0] - x[j, 0] + sx) ** 2 + (x[i, 1] - x[j, 1] + sy) ** 2
                    if dim == 3:
                        r2 += (x[i, 2] - x[j, 2] + sz) ** 2
                    if r2 < support * support:
                        out[i] += 1
    return out


@pytest.mark.parametrize("reach", [1, 2, 3])
@pytest.mark.parametrize("dim", [2, 3])
def test_stencil_finds_every_pair_within_the_support_once(dim, reach):
    """At every reach, open and periodic axes, the cell-list pair loop finds exactly the
    pairs within the support that an all-pairs search does (nearest images)."""
    support = 0.13 if dim == 2 else 0.2
    count = 1500 if dim == 2 else 1200
    x = np.random.default_rng(11).uniform(0.0, 1.0, size=(count, dim))
    for periodic in ([False] * dim, [True] + [False] * (dim - 1), [True] * dim):
        grid = CellGrid.build(np.zeros(dim), np.ones(dim), support, periodic, reach)
        assert np.all(grid.cell_size[:dim] >= support / reach)
        assert grid.reach == reach and grid.radius >= support
        cells = CellList(grid)
        cells.update(x)
        found = _stencil_neighbour_counts(
            x, (cells.cell_of, cells.cell_start, cells.cell_order), grid.kernel_tuple, support
        )
        sep = x[:, None, :] - x[None, :, :]
        for d in range(dim):
            if periodic[d]:
                sep[..., d] -= np.round(sep[..., d])
        expected = ((sep * sep).sum(axis=2) < support * support).sum(axis=1)
        np.testing.assert_array_equal(found, expected)


def test_particles_in_marked_cells_matches_numpy():
    rng = np.random.default_rng(5)
    cell_of = rng.integers(0, 400, size=3000)
    marked = (rng.random(400) < 0.3).astype(np.uint8)
    np.testing.assert_array_equal(
        particles_in_marked_cells(cell_of, marked), np.flatnonzero(marked[cell_of])
    )
    assert len(particles_in_marked_cells(cell_of, np.zeros(400, dtype=np.uint8))) == 0


def test_count_outside_box_counts_the_mask():
    x = _points(4000, 3)
    lo, hi = np.zeros(3), np.ones(3)
    for period in (np.zeros(3), np.array([1.0, 0.0, 0.0])):
        mask = outside_box(x, lo, hi, period)
        assert 0 < mask.sum() < len(x)
        assert count_outside_box(x, lo, hi, period) == mask.sum()


def test_max_norms_flags_non_finite_values():
    rng = np.random.default_rng(7)
    v = rng.normal(size=(1000, 2))
    acc = rng.normal(size=(1000, 2))
    vmax, amax, finite = max_norms(v, acc)
    assert finite
    assert vmax == np.sqrt((v * v).sum(axis=1)).max()
    assert amax == np.sqrt((acc * acc).sum(axis=1)).max()
    acc[500, 1] = np.nan
    assert not max_norms(v, acc)[2]
    acc[500, 1] = np.inf
    assert not max_norms(v, acc)[2]


def test_spread_order_visits_every_particle_once():
    """``spread_index`` over ``spread_slots`` is a permutation of the particles (plus
    slots past the end), in runs of SPREAD_RUN consecutive ones."""
    for n in (0, 1, SPREAD_RUN - 1, SPREAD * SPREAD_RUN + 1, 3618, 20_011):
        rows, slots = spread_slots(n)
        visited = np.array([spread_index(s, rows) for s in range(slots)], dtype=np.int64)
        kept = visited[visited < n]
        np.testing.assert_array_equal(np.sort(kept), np.arange(n))
        if n > SPREAD_RUN:
            # the first half of the slots (one thread's share of two) reaches the last run
            assert visited[: slots // 2].max() >= n - SPREAD_RUN
