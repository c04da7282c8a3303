"""Fluid pair terms against independent numbers: Cleary's viscous constant, Morris'
viscous term against the lattice's second moment, the two-particle pressure force, and
the cell list against brute force."""

import numpy as np
import pytest

from sphcli.physics import kernels as K
from sphcli.physics.fluid import fluid_fluid_rates, tait_pressure, viscous_xi
from sphcli.physics.pairs import pair_axes
from sphcli.solver.neighbours import CellGrid, CellList


def _rates(
    x,
    v,
    rho,
    mass,
    kind=K.QUINTIC_SPLINE,
    h=2.0,
    mu=1.0,
    c=10.0,
    period=None,
    lo=None,
    hi=None,
    gravity=(0.0, 0.0, 0.0),
    morris=False,
):
    n, dim = x.shape
    material = np.zeros(n, dtype=np.int64)
    rho0 = np.array([1.0])
    b = rho0 * c * c / 7.0
    p = np.zeros(n)
    pr = np.zeros(n)
    tait_pressure(rho, material, rho0, b, np.array([7.0]), np.array([0.0]), p, pr)
    support = K.support_radius(kind, h)
    lo = x.min(axis=0) if lo is None else lo
    hi = x.max(axis=0) + 1e-9 if hi is None else hi
    periodic = [False] * dim if period is None else period
    grid = CellGrid.build(lo, hi, support, periodic)
    cells = CellList(grid)
    cells.update(x)
    drho = np.zeros(n)
    acc = np.zeros((n, dim))
    visc_pair = np.array([[2.0 * mu]])
    fluid_fluid_rates(
        pair_axes(dim),
        (x, v, rho, p, pr, mass, material, mass / rho),
        (cells.cell_of, cells.cell_start, cells.cell_order),
        grid.kernel_tuple,
        (kind, h, K.normalisation(kind, dim, h), support),
        (rho0, np.array([c]), visc_pair),
        (viscous_xi(dim), 1e-8 * h * h, 0.0, 0.0, 1.0, morris),
        np.array(gravity, dtype=float),
        (drho, acc),
        None,
        None,
        None,
        None,
        None,
        None,
    )
    return drho, acc, p


def test_cleary_viscosity_reproduces_laplacian_2d():
    """u = (y^2, 0) on a lattice: (mu / rho) laplacian u = 2 mu; xi = d + 2 is derived,
    not fitted, so this holds to the lattice error of the fourth moment (quintic, h = 2dx)."""
    dx = 1.0
    g = np.arange(-12, 13) * dx
    X, Y = np.meshgrid(g, g, indexing="ij")
    x = np.stack([X.ravel(), Y.ravel()], axis=1)
    v = np.zeros_like(x)
    v[:, 0] = x[:, 1] ** 2
    n = len(x)
    rho = np.ones(n)
    _, acc, _ = _rates(x, v, rho, np.full(n, dx * dx), mu=0.5)
    centre = np.argmin(np.linalg.norm(x, axis=1))
    assert acc[centre, 0] == pytest.approx(2.0 * 0.5, rel=0.02)
    assert abs(acc[centre, 1]) < 1e-9


def _shear_lattice(dim):
    """A unit lattice around the origin with u = (y^2, 0, ...): laplacian u_x = 2."""
    g = np.arange(-8, 9, dtype=float)
    x = np.stack([a.ravel() for a in np.meshgrid(*[g] * dim, indexing="ij")], axis=1)
    v = np.zeros_like(x)
    v[:, 0] = x[:, 1] ** 2
    return x, v, int(np.argmin(np.linalg.norm(x, axis=1)))


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("ratio", [1.3, 1.5, 2.0])
def test_morris_viscosity_reads_the_second_moment(dim, ratio):
    """Morris' term at the centre of the lattice is exactly 2 mu m2 with the lattice's
    second moment m2 = -sum_b y_b^2 F(r_b) (1 in the continuum), summed here by brute
    force; at h = 1.5 dx and above m2 is within 0.3 % of 1, where Cleary's term reads
    the fourth moment (0.886 of its value for Wendland C2 at 1.5 dx in 2D)."""
    kind = K.WENDLAND_C2
    x, v, centre = _shear_lattice(dim)
    n = len(x)
    mu = 0.5
    _, acc, _ = _rates(x, v, np.ones(n), np.ones(n), kind=kind, h=ratio, mu=mu, morris=True)
    norm = K.normalisation(kind, dim, ratio)
    r = np.linalg.norm(x, axis=1)
    inside = (r > 0.0) & (r < K.support_radius(kind, ratio))
    f = np.array([K.kernel_wf(kind, ri / ratio, norm, ratio)[1] for ri in r[inside]])
    m2 = -np.sum(x[inside, 1] ** 2 * f)
    assert acc[centre, 0] == pytest.approx(2.0 * mu * m2, rel=1e-12)
    assert np.all(np.abs(acc[centre, 1:]) < 1e-12)
    if ratio >= 1.5:
        assert acc[centre, 0] == pytest.approx(2.0 * mu, rel=0.003)


def test_two_particle_pressure_force():
    """Two particles at rest, one compressed: a_a = -m (P_a/rho_a^2 + P_b/rho_b^2) grad W."""
    h = 1.0
    kind = K.WENDLAND_C2
    x = np.array([[0.0, 0.0], [0.8, 0.0]])
    rho = np.array([1.01, 1.0])
    mass = np.array([1.0, 1.0])
    _, acc, p = _rates(x, np.zeros_like(x), rho, mass, kind=kind, h=h, mu=0.0, c=10.0)
    b = 100.0 / 7.0
    pa = b * (1.01**7 - 1.0)
    assert p[0] == pytest.approx(pa, rel=1e-12)
    q = 0.8 / h
    dwdr = K.normalisation(kind, 2, h) * (-5.0 * q * (1.0 - q / 2) ** 3) / h
    expected = -(pa / 1.01**2) * dwdr * (-1.0)  # grad_a W = dW/dr * (x_a - x_b)/r = -dW/dr e_x
    assert acc[0, 0] == pytest.approx(expected, rel=1e-12)
    assert acc[1, 0] == pytest.approx(-expected, rel=1e-12)  # equal masses: equal and opposite


@pytest.mark.parametrize("morris", [False, True])
def test_momentum_conserved_by_pair_terms(morris):
    rng = np.random.default_rng(3)
    dim = 3
    x = rng.uniform(0.0, 6.0, size=(300, dim))
    v = rng.normal(size=(300, dim))
    rho = 1.0 + 0.01 * rng.normal(size=300)
    mass = rng.uniform(0.5, 1.5, size=300)
    _, acc, _ = _rates(x, v, rho, mass, kind=K.CUBIC_SPLINE, h=0.8, morris=morris)
    total = (mass[:, None] * acc).sum(axis=0)
    scale = (mass[:, None] * np.abs(acc)).sum()
    assert np.all(np.abs(total) < 1e-12 * scale)


@pytest.mark.parametrize("periodic", [(False, False), (True, True)])
def test_cell_list_finds_every_neighbour(periodic):
    """Continuity with unit velocities counts pairs; compare with brute force."""
    rng = np.random.default_rng(5)
    lo, hi = np.zeros(2), np.array([5.0, 4.0])
    x = rng.uniform(lo, hi, size=(400, 2))
    h = 0.4
    kind = K.WENDLAND_C2
    v = rng.normal(size=x.shape)
    rho = np.ones(len(x))
    mass = np.ones(len(x))
    drho, _, _ = _rates(
        x, v, rho, mass, kind=kind, h=h, mu=0.0, period=list(periodic), lo=lo, hi=hi
    )
    norm = K.normalisation(kind, 2, h)
    expected = np.zeros(len(x))
    for i in range(len(x)):
        r = x[i] - x
        if periodic[0]:
            r -= hi * np.round(r / hi)
        d = np.linalg.norm(r, axis=1)
        for j in np.nonzero((d < 2 * h) & (d > 0))[0]:
            f = K.kernel_wf(kind, d[j] / h, norm, h)[1]
            expected[i] += mass[j] * np.dot(v[i] - v[j], r[j]) * f
    assert np.allclose(drho, expected, rtol=1e-10, atol=1e-12)
