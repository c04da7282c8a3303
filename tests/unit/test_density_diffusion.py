"""delta-SPH's linear part (physics/fluid.py): the renormalised pressure gradient is
exact for a linear pressure field on a disordered arrangement, its free edges
included, and with it psi diffuses no linear field, while the hydrostatic form rho g
diffuses any other."""

import numpy as np
import pytest

from sphcli.physics import kernels as K
from sphcli.physics.fluid import fluid_fluid_rates, renormalised_pressure_gradient
from sphcli.physics.pairs import pair_axes
from sphcli.solver.neighbours import CellGrid, CellList

H = 1.5
KIND = K.WENDLAND_C2


def _disordered_block(dim, n=10, jitter=0.15, seed=3):
    rng = np.random.default_rng(seed)
    axes = [np.arange(n, dtype=float)] * dim
    x = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, dim)
    return x + rng.uniform(-jitter, jitter, x.shape)


def _cells(x):
    support = K.support_radius(KIND, H)
    grid = CellGrid.build(x.min(axis=0) - 1e-9, x.max(axis=0) + 1e-9, support, [False] * x.shape[1])
    cells = CellList(grid)
    cells.update(x)
    return (cells.cell_of, cells.cell_start, cells.cell_order), grid.kernel_tuple, support


def _kern(dim, support):
    return (KIND, H, K.normalisation(KIND, dim, H), support)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_renormalised_gradient_of_a_linear_field_is_exact(dim):
    x = _disordered_block(dim, n=10 if dim == 2 else 7)
    slope = np.array([3.0, -2.0, 0.5][:dim])
    p = 100.0 + x @ slope
    rho = np.full(len(x), 1.0)
    mass = np.full(len(x), 1.0)
    cells, grid, support = _cells(x)
    grad_p = np.zeros((len(x), dim))
    renormalised_pressure_gradient(
        pair_axes(dim), (x, p, rho, mass), cells, grid, _kern(dim, support), np.zeros(3), grad_p
    )
    # every particle, the block's faces and corners included
    assert np.abs(grad_p - slope).max() < 1e-9 * np.abs(slope).max()


def test_an_isolated_particle_falls_back_to_the_hydrostatic_gradient():
    x = np.array([[0.0, 0.0], [50.0, 50.0], [50.5, 50.0]])
    cells, grid, support = _cells(x)
    grad_p = np.zeros((3, 2))
    rho = np.array([2.0, 1.0, 1.0])
    g = np.array([0.0, -9.81, 0.0])
    renormalised_pressure_gradient(
        pair_axes(2),
        (x, np.zeros(3), rho, np.ones(3)),
        cells,
        grid,
        _kern(2, support),
        g,
        grad_p,
    )
    np.testing.assert_allclose(grad_p[0], rho[0] * g[:2])


def _diffusion_rate(x, p, gravity, renormalised):
    """d rho / dt of a fluid at rest: delta-SPH's term alone."""
    n, dim = x.shape
    c = 10.0
    rho = 1.0 + (p / (c * c))
    mass = rho.copy()
    cells, grid, support = _cells(x)
    kern = _kern(dim, support)
    grad_p = None
    if renormalised:
        grad_p = np.zeros((n, dim))
        renormalised_pressure_gradient(
            pair_axes(dim), (x, p, rho, mass), cells, grid, kern, gravity, grad_p
        )
    drho = np.zeros(n)
    fluid_fluid_rates(
        pair_axes(dim),
        (x, np.zeros((n, dim)), rho, p, p / rho**2, mass, np.zeros(n, dtype=np.int64), mass / rho),
        cells,
        grid,
        kern,
        (np.array([1.0]), np.array([c]), np.zeros((1, 1))),
        (4.0, 0.01 * H * H, 0.0, 0.1, 1.0, True),
        gravity,
        (drho, np.zeros((n, dim))),
        None,
        None,
        None,
        None,
        None,
        grad_p,
    )
    return drho


def test_psi_diffuses_no_linear_pressure_field_when_renormalised():
    x = _disordered_block(2, n=12)
    # a pressure gradient that gravity does not make (a rotating or accelerated liquid)
    p = 5.0 + 0.8 * x[:, 0] - 0.3 * x[:, 1]
    g = np.zeros(3)
    assert np.abs(_diffusion_rate(x, p, g, True)).max() < 1e-12
    # the hydrostatic form (G = rho g = 0 here) diffuses it: mass leaves the edges
    assert np.abs(_diffusion_rate(x, p, g, False)).max() > 1e-4


def test_both_forms_leave_a_hydrostatic_column_alone_in_its_interior():
    x = _disordered_block(2, n=12)
    g = np.array([0.0, -0.5, 0.0])
    depth = x[:, 1].max() - x[:, 1]
    p = 1.0 * 0.5 * depth
    interior = np.all((x > 3.0) & (x < 8.0), axis=1)
    for renormalised in (True, False):
        rate = _diffusion_rate(x, p, g, renormalised)
        # rho_ab g . r_ab against the renormalised G differ by O(p / c^2) here
        assert np.abs(rate[interior]).max() < 1e-4, renormalised
