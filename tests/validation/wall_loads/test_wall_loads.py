"""Forces of still water on its tank (issue 4, validation 3), through the body-probe path
``Simulation.update_wall_forces``: the thrust on a side wall within 5 % of
rho g H^2 / 2 and the vertical force on the tank within 3 % of the water's weight
(per unit depth in 2D). The case is the settled 2D hydrostatic tank of
tests/validation/hydrostatic (dx = 0.05, 18 particles deep, gravity ramped in over 1 s,
measured at t = 2 s). Also: the wall reaction balances the fluid's wall accelerations
to round-off, for every boundary method.

The loads on a still tank are checked on dynamic-particle and mDBC walls: both carry
the fluid's pressure. (Wall-force walls carry it only through the repulsion, at the
first row's distance, and settle more slowly: physics/boundary.py.)"""

import numpy as np
import pytest
from validation_bench import load

from sphcli.setup import build_simulation


def _settled(boundary: str, end: float = 2.0):
    case = load("hydrostatic", "hydrostatic_2d", [f"numerics.boundary={boundary}"])
    sim = build_simulation(case)
    sim.run(end)
    return case, sim


@pytest.mark.parametrize("boundary", ["dynamic_particles", "mdbc"])
def test_wall_loads_on_a_still_tank(boundary):
    case, sim = _settled(boundary)
    sim.update_wall_forces()
    wall = sim.state.wall
    fluid = sim.state.fluid
    rho0 = case.materials["water"].density
    g = abs(case.gravity[1])
    water = next(b for b in case.bodies if b.role == "fluid").shape
    tank = next(b for b in case.bodies if b.role == "wall").shape
    depth = water.max[1] - water.min[1]
    weight = float(fluid["mass"].sum()) * g
    right = wall["x"][:, 0] > tank.max[0]
    thrust = float(wall["force"][right, 0].sum())
    vertical = float(wall["force"][:, 1].sum())
    expected = 0.5 * rho0 * g * depth**2
    print(
        f"thrust {thrust:.2f} N/m vs rho g H^2/2 = {expected:.2f}; "
        f"vertical {vertical:.2f} N/m vs weight {weight:.2f}"
    )
    assert thrust == pytest.approx(expected, rel=0.05)
    assert -vertical == pytest.approx(weight, rel=0.03)


@pytest.mark.parametrize("boundary", ["dynamic_particles", "wall_force", "mdbc"])
def test_wall_reaction_balances_fluid_wall_accelerations(boundary):
    _, sim = _settled(boundary, end=0.3)
    sim.update_wall_forces()
    fluid = sim.state.fluid
    dim = sim.config.dim
    n = len(fluid)
    acc = np.zeros((n, dim))
    mats = sim.config.materials
    pressures = []
    for ps in (fluid, sim.state.wall):
        p = np.empty(len(ps))
        pr = np.empty(len(ps))
        from sphcli.physics.fluid import tait_pressure

        tait_pressure(
            ps["rho"], ps["material"], mats.rho0, mats.b_coef, mats.gamma, mats.p_background, p, pr
        )
        pressures.append(pr)
    sim.wall_module.fluid_wall_pass(
        sim,
        pressures[0],
        pressures[1],
        np.zeros(n),
        acc,
        np.zeros(n),
        None,
        None,
    )
    on_fluid = (fluid["mass"][:, None] * acc).sum(axis=0)
    on_wall = sim.state.wall["force"].sum(axis=0)
    scale = float(np.abs(fluid["mass"][:, None] * acc).sum())
    assert np.allclose(on_wall, -on_fluid, rtol=0.0, atol=1e-10 * scale)
