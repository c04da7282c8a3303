"""Modified dynamic boundary (physics/boundary.py, ``mdbc``): the ghost-node density is
first-order consistent, it stays so where the ghost's support is cut by the floor or by
the free surface, a wall with no fluid near keeps the rest density, and a thin wall's
two-sided particles stay dynamic."""

import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.physics.boundary import BOUNDARY_METHODS
from sphcli.setup import build_simulation

DX = 0.05
DEPTH = 0.4


def _tank(dim, extra_bodies=()):
    lo, hi = [0.0] * dim, [1.0] * (dim - 1) + [0.7]
    fill = [1.0] * (dim - 1) + [DEPTH]
    data = {
        "name": "mdbc",
        "dimensions": dim,
        "domain": {"min": [-0.2] * dim, "max": [1.2] * (dim - 1) + [0.9]},
        "particles": {"spacing": DX},
        "gravity": [0.0] * (dim - 1) + [-9.81],
        "materials": {"water": {"type": "fluid", "density": 1000.0, "viscosity": 1.0e-3,
                            "sound_speed": 20.0}},
        "bodies": [
            {"name": "water", "role": "fluid", "material": "water",
             "shape": {"type": "box", "min": lo, "max": fill}},
            {"name": "tank", "role": "wall", "shape": {"type": "box", "min": lo, "max": hi},
             "open_faces": ["+z" if dim == 3 else "+y"], "boundary": {"method": "mdbc"}},
            *extra_bodies,
        ],
        "time": {"end": 0.1},
        "output": {"interval": 0.1},
    }  # fmt: skip
    return build_simulation(case_from_dict(data))


def _linear(x):
    """A linear density field, steep enough that a zeroth-order (Shepard) value at
    the ghost node would be off by several kg/m^3."""
    return 1000.0 + 10.0 * x[:, 0] + 30.0 * x[:, -1] + (5.0 * x[:, 1] if x.shape[1] == 3 else 0.0)


@pytest.mark.parametrize("dim", [2, 3])
def test_ghost_density_is_exact_for_a_linear_field(dim):
    """Bottom wall particles (ghosts cut by the floor) and side wall particles below the
    surface (ghosts cut by the free surface): rho_k = rho(x_k) to round-off."""
    sim = _tank(dim)
    fluid, wall = sim.state.fluid, sim.state.wall
    fluid["rho"][:] = _linear(fluid["x"])
    sim.wall_module.ghost_density(sim)
    x = wall["x"]
    inner = np.all((x[:, :-1] > 0.2) & (x[:, :-1] < 0.8), axis=1)
    bottom = inner & (x[:, -1] < 0.0)
    side = (x[:, 0] < 0.0) & (x[:, -1] > 0.1) & (x[:, -1] < DEPTH - DX)
    if dim == 3:
        side &= (x[:, 1] > 0.2) & (x[:, 1] < 0.8)
    for subset in (bottom, side):
        assert subset.sum() > 5
        np.testing.assert_allclose(wall["rho"][subset], _linear(x[subset]), rtol=1e-12)


def test_wall_above_the_fluid_keeps_the_rest_density():
    sim = _tank(2)
    fluid, wall = sim.state.fluid, sim.state.wall
    fluid["rho"][:] = 1010.0
    sim.wall_module.ghost_density(sim)
    high = (wall["x"][:, 0] < 0.0) & (wall["x"][:, 1] > DEPTH + 3 * DX)
    assert high.sum() > 0
    np.testing.assert_array_equal(wall["rho"][high], 1000.0)


def test_thin_wall_particles_stay_dynamic():
    """A baffle one spacing thick inside the tank has fluid on both sides: one ghost
    node cannot serve both, so its particles are dynamic, the tank's stay mDBC."""
    baffle = {
        "name": "baffle",
        "role": "wall",
        "shape": {"type": "box", "min": [0.5 - 0.5 * DX, 0.1], "max": [0.5 + 0.5 * DX, 0.3]},
        "fluid_side": "outside",
        "boundary": {"method": "mdbc"},
    }
    wall = _tank(2, [baffle]).state.wall
    tank, plate = (wall["method"][wall["body"] == i] for i in (1, 2))
    assert np.all(tank == BOUNDARY_METHODS["mdbc"])
    assert np.all(plate == BOUNDARY_METHODS["dynamic_particles"])
