"""Mooring tendons (issue 15, sphcli/physics/mooring.py on MoorDyn v2), a point body
integrated here with symplectic Euler and the cable force of ``Moorings.forces``:

1. A mass m = 1000 kg hanging in air (water density 0) from a vertical tendon anchored
   above it (L = 10 m, EA = 3.95e5 N, 10 segments, cable mass 5 kg = 0.5 % of m),
   released 0.05 m below its rest position, bounces with the period
   2 pi sqrt(m L / (EA)) = 1.000 s within 2 % (2-D and 3-D). The cable's own mass
   lengthens it by about m_c / (6 m) = 0.08 %; measured: 0.05 % long (2-D and 3-D alike).
2. A buoyant point (1 m^3, 500 kg) held under water by a taut vertical tendon (a near
   neutrally buoyant synthetic rope, 2.5 kg/m against 2.0 kg/m displaced) settles
   with the fairlead tension equal to its buoyancy minus weight, 5150 N, within 2 %;
   measured 0.05 % low: the half segment of wet rope at the fairlead node (2.4 N) is
   carried by the body, not the top segment. The anchor tension is less by the wet
   weight of the rope between the two end nodes (0.9 of it).

Runs in about a second."""

import math

import numpy as np
import pytest

from sphcli.physics.mooring import MooringLine, Moorings

G = 9.81


def vertical(dim: int, height: float) -> tuple[float, ...]:
    return (0.0, height) if dim == 2 else (0.0, 0.0, height)


def crossings(t: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Times of the upward zero crossings of ``z`` (linear interpolation)."""
    up = np.nonzero((z[:-1] < 0.0) & (z[1:] >= 0.0))[0]
    return t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])


@pytest.mark.parametrize("dim", [2, 3])
def test_hanging_mass_bounce_period(dim):
    m, length, ea, w = 1000.0, 10.0, 3.9478e5, 0.5
    d = 0.01
    k = ea / length
    expected = 2.0 * math.pi * math.sqrt(m * length / ea)
    rest = -(length + m * G / k)
    z0 = rest - 0.05
    line = MooringLine(
        "tendon", "mass", vertical(dim, z0), vertical(dim, 0.0), length,
        youngs_modulus=ea / (math.pi * d * d / 4.0), diameter=d, mass_per_length=w,
        segments=10,
    )  # fmt: skip
    moor = Moorings([line], dim=dim, gravity=G, water_density=0.0, water_level=None)
    dt, steps = 1.0e-3, 5000
    x = np.array([line.fairlead])
    v = np.zeros_like(x)
    t = np.arange(steps) * dt
    z = np.empty(steps)
    for i in range(steps):
        f = moor.forces(t[i], dt, x, v)
        v[0, -1] += dt * (f[0, -1] / m - G)
        x += dt * v
        z[i] = x[0, -1]
    assert moor.tensions()[0, 0] > 0.0
    tc = crossings(t, z - 0.5 * (z.max() + z.min()))
    period = float(np.mean(np.diff(tc)))
    err = period / expected - 1.0
    print(f"bounce period {period:.5f} s against {expected:.5f} s: {100 * err:+.3f} %")
    assert len(tc) >= 4
    assert abs(err) < 0.02


@pytest.mark.parametrize("dim", [2, 3])
def test_buoyant_body_static_tension(dim):
    rho, volume, m = 1025.0, 1.0, 500.0
    net = (rho * volume - m) * G
    length, d, e, w = 10.0, 0.05, 1.0e11, 2.5
    line = MooringLine(
        "tendon", "buoy", vertical(dim, -9.9), vertical(dim, -20.0), length,
        youngs_modulus=e, diameter=d, mass_per_length=w, segments=10, seabed=-20.0,
    )  # fmt: skip
    moor = Moorings([line], dim=dim, gravity=G, water_density=rho, water_level=0.0)
    k = line.spring_constant
    damping = math.sqrt(k * m)  # a damping ratio of 0.5 on the body: settled in 10 s
    dt, steps = 1.0e-3, 10000
    x = np.array([line.fairlead])
    v = np.zeros_like(x)
    for i in range(steps):
        f = moor.forces(i * dt, dt, x, v)
        v[0, -1] += dt * (f[0, -1] + net - damping * v[0, -1]) / m
        x += dt * v
    fair, anchor = moor.tensions()[0]
    err = fair / net - 1.0
    print(f"fairlead tension {fair:.2f} N against B - W = {net:.2f} N: {100 * err:+.3f} %")
    assert abs(err) < 0.02
    assert abs(v[0, -1]) < 1e-4
    wet = (w - rho * line.area) * G * length
    assert fair - anchor == pytest.approx(0.9 * wet, rel=0.05)
