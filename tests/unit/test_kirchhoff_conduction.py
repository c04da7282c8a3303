"""Conduction with k(T) (physics/thermal.py, "Kirchhoff pairs"): the Kirchhoff potential
phi = int k dT of the conductivity table against quadrature, and the fused fluid pass
(physics/fluid.py) with phi: a steady profile of k(T) conduction (phi linear in x) gives
no heating, the pair term conserves sum m H, and a constant k gives the harmonic form."""

import numpy as np
import pytest
from scipy.integrate import quad

from sphcli.physics import kernels as K
from sphcli.physics.fluid import fluid_fluid_rates, tait_pressure, viscous_xi
from sphcli.physics.pairs import pair_axes
from sphcli.physics.thermal import ConductivityTable, conductivity_from_temperature
from sphcli.solver.neighbours import CellGrid, CellList

#: ice/water as in tests/validation/heat/tables/ice_water_k.csv
ICE_WATER = (np.array([250.0, 273.05, 273.15, 300.0]), np.array([2.22, 2.22, 0.56, 0.56]))


def _k(t):
    return np.interp(t, *ICE_WATER)


def _table():
    return ConductivityTable.build([3.0, ICE_WATER])


def test_potential_is_the_integral_of_k():
    table = _table()
    T0 = ICE_WATER[0][0]
    temps = np.array([240.0, 250.0, 262.0, 273.05, 273.1, 273.15, 290.0, 300.0, 310.0])
    phi = table.potential(1, temps)
    for t, p in zip(temps, phi, strict=True):
        if t >= T0:
            expected = quad(_k, T0, t, points=[273.05, 273.15], limit=200)[0]
        else:
            expected = -ICE_WATER[1][0] * (T0 - t)  # k held below the first row
        assert p == pytest.approx(expected, rel=1e-12, abs=1e-12)
    # a constant k: phi = k (T - T_0) with T_0 = 0 for a number
    assert table.potential(0, np.array([300.0]))[0] == pytest.approx(900.0, rel=1e-14)
    # the kernel gives what the set-up gives
    material = np.ones(len(temps), dtype=np.int64)
    k_out, phi_out = np.zeros(len(temps)), np.zeros(len(temps))
    conductivity_from_temperature(temps, material, table.as_tuple(), k_out, phi_out)
    assert np.allclose(phi_out, phi, rtol=1e-13, atol=1e-12)
    assert np.allclose(k_out, table.at(1, temps), rtol=1e-14)


def _heat_rates(x, temperature, table, kirchhoff, kind=K.QUINTIC_SPLINE, h=2.0, material=None):
    """dH/dt of the fused fluid pass for particles at rest (unit mass and density)."""
    n, dim = x.shape
    material = np.zeros(n, dtype=np.int64) if material is None else material
    k_out, phi = np.zeros(n), np.zeros(n)
    conductivity_from_temperature(temperature, material, table.as_tuple(), k_out, phi)
    nmat = int(material.max()) + 1
    rho = np.ones(n)
    rho0 = np.ones(nmat)
    c = np.full(nmat, 10.0)
    p, pr = np.zeros(n), np.zeros(n)
    tait_pressure(
        rho, material, rho0, rho0 * c * c / 7.0, np.full(nmat, 7.0), np.zeros(nmat), p, pr
    )
    support = K.support_radius(kind, h)
    grid = CellGrid.build(x.min(axis=0), x.max(axis=0) + 1e-9, support, [False] * dim)
    cells = CellList(grid)
    cells.update(x)
    dH = np.zeros(n)
    fluid_fluid_rates(
        pair_axes(dim),
        (x, np.zeros_like(x), rho, p, pr, np.ones(n), material, 1.0 / rho),
        (cells.cell_of, cells.cell_start, cells.cell_order),
        grid.kernel_tuple,
        (kind, h, K.normalisation(kind, dim, h), support),
        (rho0, c, np.zeros((nmat, nmat))),
        (viscous_xi(dim), 1e-8 * h * h, 0.0, 0.0, 1.0, False),
        np.zeros(3),
        (np.zeros(n), np.zeros((n, dim))),
        None,
        None,
        None,
        (temperature, k_out, phi if kirchhoff else np.zeros(0)),
        dH,
        None,
    )
    return dH


def _lattice(n=24):
    g = np.arange(n) * 1.0
    X, Y = np.meshgrid(g, g, indexing="ij")
    return np.stack([X.ravel(), Y.ravel()], axis=1)


def test_steady_profile_of_k_of_T_is_steady():
    """phi linear in x is the steady state of div(k(T) grad T) = 0, across the mushy
    range too: the Kirchhoff pairs give no heating in the interior; the harmonic mean
    of the particles' own k does, next to the kink in T."""
    table = _table()
    x = _lattice()
    # phi linear in x, the middle of the mushy range on the particles at x = 12,
    # ice on the left, water on the right; T from phi by inverting phi(T) on a fine grid
    fine = np.linspace(255.0, 330.0, 400001)
    phi_fine = table.potential(1, fine)
    centre = table.potential(1, np.array([273.1]))[0]
    slope = (centre - table.potential(1, np.array([262.0]))[0]) / 12.0
    phi = centre + slope * (x[:, 0] - 12.0)
    temperature = np.interp(phi, phi_fine, fine)
    material = np.ones(len(x), dtype=np.int64)
    interior = (np.abs(x[:, 0] - 11.5) < 6.0) & (np.abs(x[:, 1] - 11.5) < 5.0)
    flux_scale = slope  # k dT/dx [W/m^2], per unit length of the lattice
    kirchhoff = _heat_rates(x, temperature, table, True, material=material)
    harmonic = _heat_rates(x, temperature, table, False, material=material)
    assert np.abs(kirchhoff[interior]).max() < 1e-4 * flux_scale
    assert np.abs(harmonic[interior]).max() > 1e-2 * flux_scale


def test_kirchhoff_pairs_conserve_energy_and_match_constant_k():
    rng = np.random.default_rng(7)
    x = rng.uniform(0.0, 10.0, size=(300, 2))
    temperature = rng.uniform(265.0, 280.0, size=300)
    material = rng.integers(0, 2, size=300)
    dH = _heat_rates(x, temperature, _table(), True, kind=K.WENDLAND_C2, h=1.0, material=material)
    assert abs(dH.sum()) < 1e-12 * np.abs(dH).sum()
    # a constant k: phi = k T, and the Kirchhoff pairs are the harmonic form
    const = ConductivityTable.build([2.0, (np.array([250.0, 300.0]), np.array([2.0, 2.0]))])
    a = _heat_rates(x, temperature, const, True, kind=K.WENDLAND_C2, h=1.0, material=material)
    b = _heat_rates(x, temperature, const, False, kind=K.WENDLAND_C2, h=1.0, material=material)
    assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(b).max())
