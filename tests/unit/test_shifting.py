"""Particle shifting (physics/shifting.py): its free-surface treatment on a slab of
square lattice, periodic along x, with free surfaces above and below, through the fluid
pass and ``apply_shifting`` as the loop calls them; held particles and an inlet's
buffer."""

import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.physics import kernels as K
from sphcli.physics.fluid import fluid_fluid_rates, tait_pressure, viscous_xi
from sphcli.physics.pairs import pair_axes
from sphcli.physics.shifting import apply_shifting
from sphcli.setup import build_simulation
from sphcli.solver.neighbours import CellGrid, CellList

DX = 1.0
WIDTH = 12  # lattice columns, periodic along x
ROWS = 10  # lattice rows, free above and below


def _slab():
    xs = (np.arange(WIDTH) + 0.5) * DX
    ys = (np.arange(ROWS) + 0.5) * DX
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([X.ravel(), Y.ravel()], axis=1)


class _Slab:
    """The pass's shifting arrays for a slab, kept between steps as the loop keeps them."""

    def __init__(self, x, ratio):
        n = len(x)
        self.x = x
        self.h = ratio * DX
        self.kind = K.WENDLAND_C2
        self.support = K.support_radius(self.kind, self.h)
        self.shift = (
            np.zeros((n, 2)),
            np.zeros((n, 2)),
            np.zeros(n),
            np.zeros(n, dtype=np.int8),
            np.zeros(n, dtype=np.int8),
        )

    def step(self, coefficient):
        """One fluid pass, then shifting; returns each particle's displacement."""
        x = self.x
        n = len(x)
        rho = np.ones(n)
        material = np.zeros(n, dtype=np.int64)
        rho0 = np.array([1.0])
        p = np.zeros(n)
        pr = np.zeros(n)
        tait_pressure(
            rho, material, rho0, rho0 * 100.0 / 7.0, np.array([7.0]), np.array([0.0]), p, pr
        )
        grid = CellGrid.build(
            np.array([0.0, -5.0]),
            np.array([WIDTH * DX, ROWS * DX + 5.0]),
            self.support,
            [True, False],
        )
        cells = CellList(grid)
        cells.update(x)
        fluid_fluid_rates(
            pair_axes(2),
            (x, np.zeros_like(x), rho, p, pr, np.full(n, DX * DX), material, DX * DX / rho),
            (cells.cell_of, cells.cell_start, cells.cell_order),
            grid.kernel_tuple,
            (self.kind, self.h, K.normalisation(self.kind, 2, self.h), self.support),
            (rho0, np.array([10.0]), np.array([[0.0]])),
            (viscous_xi(2), 0.01 * self.h**2, 0.0, 0.0, DX, True),
            np.zeros(3),
            (np.zeros(n), np.zeros((n, 2))),
            None,
            self.shift,
            None,
            None,
            None,
            None,
        )
        before = x.copy()
        apply_shifting(x, self.shift, coefficient, self.h, np.zeros(0, dtype=bool))
        return x - before


@pytest.mark.parametrize("ratio", [1.3, 1.5])
def test_the_surface_layers_are_found_and_shift_only_along_the_surface(ratio):
    """The top and bottom rows are flagged as surface, the rows within the support of
    them as near it; a particle of the top row and one of the row below it, nudged
    sideways, move back along the surface only, and an interior one nudged moves by the
    full shift."""
    x = _slab()
    row = np.rint(x[:, 1] / DX - 0.5).astype(int)
    col = np.rint(x[:, 0] / DX - 0.5).astype(int)
    slab = _Slab(x, ratio)
    slab.step(0.0)
    surface = slab.shift[3].astype(bool)
    assert set(row[surface]) == {0, ROWS - 1}
    assert surface.sum() == 2 * WIDTH
    slab.step(0.0)
    near = slab.shift[4].astype(bool)
    reach = int(np.ceil(slab.support / DX)) - 1  # rows strictly inside the support
    expected_near = (row <= reach) | (row >= ROWS - 1 - reach)
    assert np.array_equal(near, expected_near)

    top = np.flatnonzero((row == ROWS - 1) & (col == 5))[0]
    below = np.flatnonzero((row == ROWS - 2) & (col == 5))[0]
    middle = np.flatnonzero((row == ROWS // 2) & (col == 5))[0]
    for k in (top, below):
        x[k, 0] += 0.2 * DX  # sideways, along the surface
    x[middle] += 0.2 * DX  # along x and y alike
    moved = slab.step(0.05)
    grad_c, grad_gamma = slab.shift[0], slab.shift[1]
    for k in (top, below):
        # back towards its lattice site along x, nothing along its normal grad Gamma,
        # and out of the slab (+y) at most a fifth of the plain shift -D grad_c (the
        # nudge tilts the normal, so the projection keeps a little of y)
        assert moved[k, 0] < -1e-4
        assert abs(np.dot(moved[k], grad_gamma[k])) < 1e-12 * np.linalg.norm(grad_gamma[k])
        assert -0.05 * grad_c[k, 1] > 0.0
        assert moved[k, 1] < 0.2 * (-0.05 * grad_c[k, 1])
    assert np.allclose(moved[middle], -0.05 * grad_c[middle], rtol=0, atol=1e-15)
    assert moved[middle, 0] < -1e-4
    assert moved[middle, 1] < -1e-4


def test_a_void_in_the_interior_is_not_a_surface():
    """A missing particle inside the slab drops its neighbours' kernel sum below
    SURFACE_KERNEL_SUM, but not their gradient above SURFACE_GRADIENT: the neighbours
    shift into the void in full."""
    x = _slab()
    row = np.rint(x[:, 1] / DX - 0.5).astype(int)
    col = np.rint(x[:, 0] / DX - 0.5).astype(int)
    x = x[~((row == ROWS // 2) & (col == 5))]
    void = np.array([5.5 * DX, (ROWS // 2 + 0.5) * DX])
    beside = np.flatnonzero(np.abs(np.linalg.norm(x - void, axis=1) - DX) < 1e-9)
    assert len(beside) == 4
    start = x.copy()
    slab = _Slab(x, 1.5)
    moved = slab.step(0.05)
    assert np.all(slab.shift[2][beside] < 0.95)  # the kernel sum alone would flag them
    flagged = slab.shift[3].astype(bool)
    interior = (start[:, 1] > 2 * DX) & (start[:, 1] < (ROWS - 2) * DX)
    assert not flagged[interior].any()
    for k in beside:
        towards = (void - start[k]) / DX
        assert np.dot(moved[k], towards) > 0.999 * np.linalg.norm(moved[k]) > 0.0


def test_held_particles_stay_and_an_inlets_buffer_is_held():
    """``apply_shifting`` leaves the particles it is told to hold where they are; the
    fluid module holds those in an inlet's buffer, the first ``buffer`` metres past its
    plane (their velocity is imposed)."""
    x = _slab()
    row = np.rint(x[:, 1] / DX - 0.5).astype(int)
    col = np.rint(x[:, 0] / DX - 0.5).astype(int)
    nudged = np.flatnonzero((row == ROWS // 2) & ((col == 4) | (col == 7)))
    x[nudged] += 0.2 * DX
    slab = _Slab(x, 1.5)
    slab.step(0.0)
    held = np.zeros(len(x), dtype=bool)
    held[nudged[0]] = True
    before = x.copy()
    apply_shifting(x, slab.shift, 0.05, slab.h, held)
    assert np.array_equal(x[nudged[0]], before[nudged[0]])
    assert np.linalg.norm(x[nudged[1]] - before[nudged[1]]) > 1e-4

    spacing = 0.01
    data = {
        "name": "shifted_inlet",
        "dimensions": 2,
        "domain": {"min": [0.0, -0.05], "max": [0.4, 0.15]},
        "particles": {"spacing": spacing},
        "materials": {
            "water": {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 10.0}
        },
        "bodies": [
            {
                "name": "channel",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0], "max": [0.4, 0.1]},
                "open_faces": ["-x", "+x"],
            }
        ],
        "inlets": [
            {
                "name": "feed",
                "material": "water",
                "shape": {"type": "box", "min": [0.05, 0.0], "max": [0.05, 0.1]},
                "velocity": [1.0, 0.0],
            }
        ],
        "time": {"end": 0.05},
        "output": {"interval": 0.05},
        "numerics": {"shifting": 6.0},
    }
    sim = build_simulation(case_from_dict(data, source="test"))
    sim.run(0.05)
    source = sim.config.inlets[0]
    held = sim.fluid_module.held(sim)
    x = sim.state.fluid["x"][:, 0]
    assert np.array_equal(held, x - 0.05 < source.buffer)
    assert held.sum() > 10 and (~held).sum() > 10
