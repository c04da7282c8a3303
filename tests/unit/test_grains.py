"""Grain contacts (physics/grains.py): the restitution damping, momentum of grain-grain
contacts, friction, and the wall's mean plane; the fluid coupling's samples and its
reaction (physics/dispersed.py)."""

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from click.testing import CliRunner

from sphcli.case import load_case
from sphcli.cli import main
from sphcli.grain_setup import STEP_FRACTION
from sphcli.physics import grains as gr
from sphcli.physics import rigid as rigid_module
from sphcli.physics.dispersed import (
    SCHILLER_NAUMANN,
    coupling_force,
    drag_factor,
    sample_fluid,
    scatter_reaction,
)
from sphcli.physics.pairs import pair_axes, stencil_offsets
from sphcli.setup import build_config, build_simulation, build_state
from sphcli.solver.neighbours import CellGrid, CellList
from sphcli.solver.state import ParticleSet

GLASS = {"density": 2500.0, "youngs": 1.0e7, "poisson": 0.3}


def tables(law=gr.HERTZ_MINDLIN, e=0.5, mu=0.3, d=1e-3, reach=2e-3, fraction=None, roll=0.0):
    if fraction is None:
        fraction = STEP_FRACTION["hertz_mindlin" if law == gr.HERTZ_MINDLIN else "linear"]
    return gr.grain_tables(
        law,
        [GLASS["density"]],
        [GLASS["youngs"]],
        [GLASS["poisson"]],
        [e],
        [mu],
        [d],
        reach,
        SCHILLER_NAUMANN,
        fraction,
        [roll],
    )


def floor(dx, n=8, layers=3):
    """Wall particles of a floor z < 0 over [-n dx, n dx]^2 (normal +z)."""
    side = (np.arange(-n, n) + 0.5) * dx
    depth = (np.arange(layers) + 0.5) * dx
    gx, gy, gz = np.meshgrid(side, side, -depth, indexing="ij")
    x = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    wall = ParticleSet.empty("wall", 3, len(x))
    wall["x"] = x
    wall.arrays["normal"] = np.tile([0.0, 0.0, 1.0], (len(x), 1))
    wall.arrays["depth"] = -x[:, 2].copy()
    wall.arrays["back"] = np.zeros(len(x))
    return wall


def grain_sim(x, v, t, wall=None, lo=(-0.02, -0.02, -0.02), hi=(0.02, 0.02, 0.02), length=0.0):
    """A bare simulation of grains ``x``, ``v`` (no fluid), with ``wall``."""
    if wall is None:
        wall = ParticleSet.empty("wall", 3, 0)
        wall.arrays.update(normal=np.zeros((0, 3)), depth=np.zeros(0), back=np.zeros(0))
    fluid = ParticleSet.empty("fluid", 3, 0)
    state = SimpleNamespace(
        extra={}, counters={}, wall=wall, fluid=fluid, sets={"fluid": fluid}, time=0.0
    )
    config = SimpleNamespace(
        dim=3,
        domain_lo=np.array(lo),
        domain_hi=np.array(hi),
        periodic=np.zeros(3, dtype=bool),
        integrator="predictor_corrector",
        gravity_at=lambda time: np.zeros(3),
    )
    n = len(x)
    initial = gr.initial_grains(
        np.array(x, dtype=float),
        np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)),
        np.array(v, dtype=float),
        np.full(n, 1e-3),
        np.full(n, length),
        np.zeros(n, dtype=np.int64),
        t.density,
    )
    module = gr.GrainModule(config, state, t, initial)
    sim = SimpleNamespace(state=state, config=config, walls_moving=False, module=lambda name: None)
    return sim, module


def run(sim, module, dt, steps):
    for _ in range(steps):
        module.correct(sim, dt)


@pytest.mark.parametrize("law", [gr.HERTZ_MINDLIN, gr.LINEAR])
@pytest.mark.parametrize("e", [0.3, 0.5, 0.9, 1.0])
def test_restitution_damping_gives_e(law, e):
    alpha = gr.restitution_damping(e, law)
    p, q = (1.5, 0.25) if law == gr.HERTZ_MINDLIN else (1.0, 0.0)
    assert gr._rebound(alpha, p, q, 40000) == pytest.approx(e, abs=1e-5)


def test_edem_closed_form_misses_e():
    """The closed form of EDEM and LIGGGHTS gives 0.55 for e = 0.5 (hence the solve)."""
    e = 0.5
    edem = math.sqrt(5.0) * math.log(1.0 / e) / math.sqrt(math.log(e) ** 2 + math.pi**2)
    assert gr._rebound(edem, 1.5, 0.25, 20000) == pytest.approx(0.5503, abs=1e-3)


@pytest.mark.parametrize("law", [gr.HERTZ_MINDLIN, gr.LINEAR])
@pytest.mark.parametrize("e", [0.5, 0.9])
def test_wall_impact_rebounds_at_e(law, e):
    """A 1 mm grain hits a flat floor of wall particles at 0.5 m/s: rebound ratio
    within 2 % of e (issue 16, validation 3)."""
    t = tables(law, e=e, mu=0.0)
    sim, module = grain_sim([[0.0, 0.0, 0.6e-3]], [[0.0, 0.0, -0.5]], t, floor(0.5e-3))
    run(sim, module, 2e-5, 400)
    v = sim.state.extra["grain_v"][0]
    assert v[2] / 0.5 == pytest.approx(e, rel=0.02)
    assert abs(v[0]) < 1e-12 and abs(v[1]) < 1e-12


@pytest.mark.parametrize("law", [gr.HERTZ_MINDLIN, gr.LINEAR])
def test_head_on_equal_masses_conserve_momentum(law):
    """Two equal grains head on, off-centre and spinning, with friction: momentum
    exact to round-off, and the normal rebound is e."""
    e = 0.7
    t = tables(law, e=e, mu=0.4)
    sim, module = grain_sim(
        [[-0.6e-3, 0.0, 0.0], [0.6e-3, 0.2e-3, 0.0]], [[0.3, 0.05, 0.0], [-0.2, 0.0, 0.01]], t
    )
    ex = sim.state.extra
    ex["grain_w"][0] = (0.0, 0.0, 50.0)
    ex["grain_momentum"][0] = ex["grain_inertia"][0] * ex["grain_w"][0]
    module.place(sim.state)
    m = sim.state.extra["grain_mass"]
    p0 = (m[:, None] * sim.state.extra["grain_v"]).sum(axis=0)
    run(sim, module, 1e-5, 300)
    p1 = (m[:, None] * sim.state.extra["grain_v"]).sum(axis=0)
    assert np.abs(p1 - p0).max() <= 1e-15 * np.abs(m[:, None] * 0.3).max()
    # they touched and parted
    assert (sim.state.extra["sphere_partner"] == -1).all()
    assert sim.state.extra["grain_v"][0, 0] < 0.0


def test_head_on_central_rebound_is_e():
    t = tables(gr.HERTZ_MINDLIN, e=0.6, mu=0.3)
    sim, module = grain_sim(
        [[-0.6e-3, 0.0, 0.0], [0.6e-3, 0.0, 0.0]], [[0.2, 0, 0], [-0.2, 0, 0]], t
    )
    run(sim, module, 1e-5, 300)
    v = sim.state.extra["grain_v"]
    assert (v[1, 0] - v[0, 0]) / 0.4 == pytest.approx(0.6, rel=0.02)


def test_sliding_on_the_floor_is_capped_by_coulomb():
    """A grain resting on the floor, sliding at 0.1 m/s: it decelerates at mu g' where
    g' = 9.81 (here the normal load from its weight) until it rolls (2/7 of the speed
    lost at the onset of rolling for a sphere: v_roll = 5/7 v0)."""
    g = np.array([0.0, 0.0, -9.81])
    t = tables(gr.HERTZ_MINDLIN, e=0.5, mu=0.3)
    sim, module = grain_sim([[0.0, 0.0, 0.5e-3]], [[0.0, 0.0, 0.0]], t, floor(0.5e-3, n=40))
    module.gravity = g
    run(sim, module, 1e-4, 200)  # settle
    sim.state.extra["grain_v"][0, 0] = 0.1
    module.place(sim.state)
    run(sim, module, 1e-4, 400)
    v = sim.state.extra["grain_v"][0]
    w = sim.state.extra["grain_w"][0]
    assert v[0] == pytest.approx(5.0 / 7.0 * 0.1, rel=0.01)
    # rolling without slip: v = -w_y R... w_y R = v_x
    assert w[1] * 0.5e-3 == pytest.approx(v[0], rel=0.01)


def test_rolling_friction_stops_a_rolling_sphere_and_then_holds_it():
    """A sphere rolling on the floor at 10 mm/s with mu_r = 0.1 stops under the full
    rolling torque mu_r R m g: a = mu_r g R^2 / (I + m R^2) = mu_r g / 1.4, so it rolls
    v0^2 / (2 a) = 71 um; at rest the rolling spring holds it (model C of Ai et al.)."""
    g = np.array([0.0, 0.0, -9.81])
    t = tables(gr.HERTZ_MINDLIN, e=0.5, mu=0.3, roll=0.1)
    sim, module = grain_sim([[0.0, 0.0, 0.5e-3]], [[0.0, 0.0, 0.0]], t, floor(0.5e-3, n=40))
    module.gravity = g
    run(sim, module, 1e-4, 200)  # settle
    ex = sim.state.extra
    x0 = ex["grain_x"][0, 0]
    v0 = 0.01
    ex["grain_v"][0, 0] = v0
    ex["grain_w"][0, 1] = v0 / 0.5e-3
    ex["grain_momentum"][0] = ex["grain_inertia"][0] * ex["grain_w"][0]
    module.place(sim.state)
    run(sim, module, 1e-4, 400)
    assert ex["grain_x"][0, 0] - x0 == pytest.approx(v0**2 / (2.0 * 0.1 * 9.81 / 1.4), rel=0.03)
    assert np.abs(ex["grain_v"][0]).max() < 1e-6
    # the spring torque at the floor is within its cap mu_r R F_n, F_n = m g
    held = np.linalg.norm(ex["sphere_wall_roll"][0], axis=1).max()
    assert 0.0 < held <= 0.1 * 0.5e-3 * ex["grain_mass"][0] * 9.81 * (1.0 + 1e-6)


def test_grains_out_of_reach_take_one_grain_step_per_fluid_step():
    """A fluid step in which no contact is possible is one grain step; near the floor
    or another grain it is sub-stepped at the grain step, and the rebounds stay at e."""
    t = tables(gr.HERTZ_MINDLIN, e=0.5, mu=0.0)
    dt = 1e-4
    full = math.ceil(dt / t.dt - 1e-9)
    sim, module = grain_sim(
        [[0.0, 0.0, 5e-3], [-8e-3, 0.0, 12e-3], [8e-3, 0.0, 12e-3]],
        [[0.0, 0.0, -0.5], [0.3, 0.0, 0.0], [-0.3, 0.0, 0.0]],
        t,
        floor(0.5e-3, n=20),
    )
    ex = sim.state.extra
    counts = []
    for _ in range(300):
        module.cells.update(ex["sphere_x"])
        counts.append(module.sub_steps(sim, np.zeros((3, 3)), np.zeros((3, 3)), dt))
        module.correct(sim, dt)
    assert counts[0] == 1 and full in counts and set(counts) == {1, full}
    v = ex["grain_v"]
    assert v[0, 2] / 0.5 == pytest.approx(0.5, rel=0.02)
    assert (v[2, 0] - v[1, 0]) / 0.6 == pytest.approx(0.5, rel=0.02)
    assert counts[-1] == 1


def test_mean_wall_plane_of_a_tilted_floor():
    """A floor tilted by 30 degrees: the grain rests on it at its radius, pushed along
    the floor's normal (no friction: the grain slides down at g sin 30)."""
    dx = 0.5e-3
    wall = floor(dx, n=30)
    angle = math.radians(30.0)
    rot = np.array(
        [[math.cos(angle), 0, -math.sin(angle)], [0, 1, 0], [math.sin(angle), 0, math.cos(angle)]]
    )
    wall["x"] = wall["x"] @ rot.T
    wall.arrays["normal"] = wall["normal"] @ rot.T
    normal = rot @ np.array([0.0, 0.0, 1.0])
    t = tables(gr.HERTZ_MINDLIN, e=0.3, mu=0.0)
    sim, module = grain_sim([normal * 0.5e-3], [[0.0, 0.0, 0.0]], t, wall)
    module.gravity = np.array([0.0, 0.0, -9.81])
    run(sim, module, 1e-4, 100)
    v = sim.state.extra["grain_v"][0]
    along = 9.81 * math.sin(angle) * 0.01
    assert float(v @ normal) == pytest.approx(0.0, abs=1e-4 * along)
    assert np.linalg.norm(v) == pytest.approx(along, rel=0.02)


def test_rod_of_spheres_lies_down_on_the_floor():
    """A rod of spheres (d = 1 mm, L = 2.5 mm: 4 spheres) released tilted by 20 degrees
    above the floor falls, turns and comes to rest lying flat, its centre one radius
    above the floor; momentum of a rod-rod collision is exact."""
    t = tables(gr.HERTZ_MINDLIN, e=0.3, mu=0.5)
    tilt = math.radians(20.0)
    q = [math.cos(0.5 * tilt), 0.0, math.sin(0.5 * tilt), 0.0]
    sim, module = grain_sim(
        [[0.0, 0.0, 1.2e-3]], [[0.0, 0.0, 0.0]], t, floor(0.5e-3, n=12), length=2.5e-3
    )
    ex = sim.state.extra
    ex["grain_q"][0] = q
    module.place(sim.state)
    assert len(ex["sphere_x"]) == 4
    np.testing.assert_allclose(np.ptp(ex["sphere_offset"][:, 0]), 1.5e-3)
    module.gravity = np.array([0.0, 0.0, -9.81])
    run(sim, module, 1e-4, 1500)
    assert ex["grain_x"][0, 2] == pytest.approx(0.5e-3, rel=0.01)
    np.testing.assert_allclose(ex["sphere_x"][:, 2], 0.5e-3, rtol=0.01)
    assert np.linalg.norm(ex["grain_v"][0]) < 1e-4
    # mass and inertia of the 1 x 2.5 mm cylinder
    mass = 2500.0 * math.pi * 0.25e-6 * 2.5e-3
    assert ex["grain_mass"][0] == pytest.approx(mass)
    np.testing.assert_allclose(
        ex["grain_inertia"][0], mass * np.array([1e-6 / 8, (0.75e-6 + 6.25e-6) / 12, 7e-6 / 12])
    )


def test_rods_colliding_conserve_momentum():
    t = tables(gr.HERTZ_MINDLIN, e=0.5, mu=0.4)
    sim, module = grain_sim(
        [[-1.5e-3, 0.0, 0.0], [1.5e-3, 0.3e-3, 0.2e-3]],
        [[0.3, 0.0, 0.0], [-0.1, 0.0, 0.05]],
        t,
        length=2.5e-3,
    )
    ex = sim.state.extra
    ex["grain_q"][1] = [math.cos(0.4), 0.0, 0.0, math.sin(0.4)]
    module.place(sim.state)
    m = ex["grain_mass"]
    p0 = (m[:, None] * ex["grain_v"]).sum(axis=0)
    run(sim, module, 1e-5, 600)
    p1 = (m[:, None] * ex["grain_v"]).sum(axis=0)
    assert np.abs(p1 - p0).max() <= 1e-15 * float(np.abs(m[:, None] * 0.3).max())
    assert ex["grain_v"][0, 0] < 0.3 and np.abs(ex["grain_w"]).max() > 0.0


def test_grain_in_a_corner_touches_each_face():
    """A grain pushed into the corner of a floor and two side walls (gravity along the
    diagonal) rests one radius from each face: three planes, not their mean."""
    dx = 0.5e-3
    walls = [floor(dx, n=8)]
    for axis in (0, 1):
        # the face x = 0 (or y = 0) of the half-space x < 0, as a floor turned up
        w = floor(dx, n=8)
        turn = np.eye(3)
        turn[[2, axis]] = turn[[axis, 2]]
        w["x"] = w["x"] @ turn.T
        w.arrays["normal"] = w["normal"] @ turn.T
        walls.append(w)
    wall = ParticleSet.empty("wall", 3, sum(len(w) for w in walls))
    for key in ("x", "normal", "depth", "back"):
        wall.arrays[key] = np.concatenate([w[key] for w in walls])
    t = tables(gr.HERTZ_MINDLIN, e=0.3, mu=0.3)
    sim, module = grain_sim([[0.6e-3, 0.6e-3, 0.6e-3]], [[0.0, 0.0, 0.0]], t, wall)
    module.gravity = np.array([-9.81, -9.81, -9.81])
    run(sim, module, 1e-4, 300)
    x = sim.state.extra["grain_x"][0]
    np.testing.assert_allclose(x, 0.5e-3, rtol=2e-3)
    assert np.linalg.norm(sim.state.extra["grain_v"][0]) < 1e-5
    assert (np.abs(sim.state.extra["sphere_wall_spring"][0, :, 3:]).sum(axis=1) > 0).sum() == 3


def test_grains_leaving_the_domain_are_removed_and_counted():
    t = tables(gr.HERTZ_MINDLIN, e=0.5, mu=0.3)
    # the first is out of the domain after one step; the others touch (0.1 um overlap)
    x = [[0.0199, 0.0, 0.0], [0.0, 0.0, 0.0], [0.9999e-3, 0.0, 0.0]]
    sim, module = grain_sim(x, [[1.0, 0, 0], [0.0, 0, 0], [0.0, 0, 0]], t)
    run(sim, module, 2e-4, 1)
    ex = sim.state.extra
    assert len(ex["grain_x"]) == len(ex["sphere_x"]) == 2
    assert sim.state.counters["grains"] == 2 and sim.state.counters["grains_left"] == 1
    # the contact of the two that stay is kept, renumbered
    assert ex["sphere_partner"][0, 0] == 1
    np.testing.assert_array_equal(ex["sphere_start"], [0, 1, 2])


# ---------------------------------------------------------------------------- coupling


def fluid_lattice(dx, n, rho=1000.0, pressure=None, velocity=(0.0, 0.0, 0.0)):
    side = (np.arange(n) + 0.5) * dx - 0.5 * n * dx
    x = np.stack(np.meshgrid(side, side, side, indexing="ij"), axis=-1).reshape(-1, 3)
    m = np.full(len(x), rho * dx**3)
    p = pressure(x) if pressure is not None else np.zeros(len(x))
    v = np.tile(velocity, (len(x), 1))
    return x, v, np.full(len(x), rho), p, m


def kern(dx):
    from sphcli.physics import kernels

    h = 1.3 * dx
    return (0, h, kernels.normalisation(0, 3, h), 2.0 * h)


def bins(x, points, k, half):
    grid = CellGrid.build(np.full(3, -half), np.full(3, half), k[3], np.zeros(3, dtype=bool))
    fluid = CellList(grid)
    fluid.update(x)
    pts = CellList(grid)
    pts.update(points)
    return grid, fluid, pts


def test_sample_is_exact_for_a_linear_pressure_and_drag_is_schiller_naumann():
    dx = 1e-3
    grad = np.array([30.0, -20.0, 9810.0])
    x, v, rho, p, m = fluid_lattice(dx, 16, pressure=lambda x: 1e4 + x @ grad, velocity=(0, 0, 0.1))
    k = kern(dx)
    points = np.array([[0.0, 0.0, 0.0], [0.3e-3, -0.2e-3, 5.6e-3]])  # the second near the edge
    grid, fluid, pts = bins(x, points, k, 8.5 * dx)
    sample = np.zeros((2, 10))
    mu = np.full(len(x), 1e-3)
    sample_fluid(
        pair_axes(3),
        (points, pts.cell_of),
        (x, v, rho, p, m, mu),
        (fluid.cell_start, fluid.cell_order),
        grid.kernel_tuple,
        k,
        sample,
    )
    np.testing.assert_allclose(sample[:, 6:9], np.tile(grad, (2, 1)), rtol=1e-9)
    np.testing.assert_allclose(sample[:, 2], 1e4 + points @ grad, rtol=1e-12)
    np.testing.assert_allclose(sample[:, 3:6], np.tile([0, 0, 0.1], (2, 1)), atol=1e-14)
    d = np.array([1e-3, 1e-3])
    force = np.zeros((2, 3))
    vg = np.zeros((2, 3))
    coupling_force(SCHILLER_NAUMANN, vg, d, np.ones(2), sample, np.ones(2), force)
    re = 1000.0 * 1e-3 * 0.1 / 1e-3
    cd = 24.0 / re * (1.0 + 0.15 * re**0.687)
    drag = 0.5 * cd * 1000.0 * math.pi * 0.25e-6 * 0.01
    volume = math.pi * 1e-9 / 6.0
    np.testing.assert_allclose(force[0], [0, 0, drag] - volume * grad, rtol=1e-9)
    assert drag_factor(SCHILLER_NAUMANN, 0.0, 1.0) == 1.0


def test_reaction_returns_the_force_to_the_fluid_exactly():
    dx = 1e-3
    x, v, rho, p, m = fluid_lattice(dx, 12)
    rng = np.random.default_rng(3)
    x += rng.uniform(-0.2, 0.2, x.shape) * dx
    m *= rng.uniform(0.9, 1.1, len(m))
    k = kern(dx)
    points = rng.uniform(-4e-3, 4e-3, (20, 3))
    grid, fluid, pts = bins(x, points, k, 6.5 * dx)
    force = rng.normal(size=(20, 3)) * 1e-5
    acc = np.zeros_like(x)
    scatter_reaction(
        pair_axes(3),
        (points, pts.cell_of),
        force,
        (x, m),
        (fluid.cell_start, fluid.cell_order),
        grid.kernel_tuple,
        k,
        acc,
    )
    total = (m[:, None] * acc).sum(axis=0)
    np.testing.assert_allclose(total, -force.sum(axis=0), rtol=0, atol=1e-19)
    assert stencil_offsets(3).shape == (9, 2)


# ---------------------------------------------------------------------------- rigid bodies

RIGID_CASE = Path(__file__).resolve().parents[1] / "data" / "grains_rigid_3d.yaml"


def momenta(sim):
    """(linear momentum, angular momentum about the origin) of grains and rigid bodies."""
    ex = sim.state.extra
    rigid = sim.module("rigid")
    m = ex["grain_mass"][:, None]
    linear = (m * ex["grain_v"]).sum(axis=0)
    angular = (np.cross(ex["grain_x"], m * ex["grain_v"]) + ex["grain_momentum"]).sum(axis=0)
    for b, row in zip(rigid.bodies, ex["rigid"], strict=True):
        u = row[rigid_module.VELOCITY]
        linear = linear + b.mass * u
        angular = angular + np.cross(row[rigid_module.POSITION], b.mass * u)
        angular = angular + row[rigid_module.MOMENTUM]
    return linear, angular


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_grain_on_a_free_box_exchanges_momentum(integrator):
    """A grain thrown slanting onto a free box, off its centre (tests/data/
    grains_rigid_3d.yaml, gravity off): the box takes the opposite impulse and angular
    impulse of the wall contact, so the total linear momentum and the angular momentum
    about the origin stay as they were, to round-off (issue 16)."""
    case = load_case(RIGID_CASE, [f"numerics.integrator={integrator}"])
    sim = build_simulation(case)
    linear0, angular0 = momenta(sim)
    touched = 0
    while sim.state.time < case.time.end - 1e-12:
        sim.step()
        touched += bool(np.abs(sim.state.extra["sphere_wall_spring"]).any())
    linear, angular = momenta(sim)
    row = sim.state.extra["rigid"][0]
    # the grain rebounded over several fluid steps, and the box was pushed and turned
    assert touched > 5 and sim.state.extra["grain_v"][0, 2] > 0.0
    assert row[rigid_module.VELOCITY][2] < -0.01
    assert np.abs(row[rigid_module.MOMENTUM]).max() > 0.1 * np.abs(angular0).max()
    assert np.abs(linear - linear0).max() <= 1e-12 * np.abs(linear0).max()
    assert np.abs(angular - angular0).max() <= 1e-12 * np.abs(angular0).max()


def test_plane_of_a_rigid_body_is_owned_by_it():
    """A sphere on a floor whose left half belongs to a free rigid body (row 0) and
    right half to a fixed wall sees one plane, owned by row 0 with its half of the weight;
    a floor of two bodies' particles is marked -2 (``wall_planes``)."""
    dx = 0.5e-3
    wall = floor(dx)
    x = np.array([[0.0, 0.0, 0.4e-3]])
    grid = CellGrid.build(np.full(3, -0.01), np.full(3, 0.01), 2.5e-3, np.zeros(3, bool))
    cells = CellList(grid)
    cells.update(wall["x"])
    own = CellList(grid)
    own.update(x)
    left = np.where(wall["x"][:, 0] < 0.0, 0, -1).astype(np.int64)
    walls = (wall["x"], wall["v"], wall["normal"], wall["depth"], wall["back"])
    args = (own.cell_of[0], 0.5e-3, 1.5e-3, walls)
    rest = ((cells.cell_start, cells.cell_order), grid.kernel_tuple, (3, gr.ALIGNED, 0.7))
    out = gr.wall_planes(0, x, *args, left, *rest)
    chosen, planes, wsum, owned, owning = out[0], out[1], out[2], out[7], out[8]
    assert planes == 1 and owning[chosen[0]] == 0
    assert owned[chosen[0]] / wsum[chosen[0]] == pytest.approx(0.5, abs=1e-12)
    two = np.where(wall["x"][:, 0] < 0.0, 0, 1).astype(np.int64)
    out = gr.wall_planes(0, x, *args, two, *rest)
    assert out[8][out[0][0]] == -2


# ---------------------------------------------------------------------------- case input

RESTART_CASE = Path(__file__).resolve().parents[1] / "data" / "grains_restart_3d.yaml"


def validate(*overrides):
    args = ["validate", str(RESTART_CASE)]
    for o in overrides:
        args += ["--set", o]
    return CliRunner().invoke(main, args)


@pytest.mark.parametrize(
    ("override", "fragment"),
    [
        ("bodies.2.diameter=0.0", "bodies[2].diameter: must be greater than 0"),
        ("bodies.2.diameter=-0.003", "bodies[2].diameter: must be greater than 0"),
        ("materials.glass.restitution=0.0", "materials.glass.restitution: must be greater than 0"),
        ("materials.glass.restitution=1.2", "restitution: must be less than or equal to 1"),
        ("bodies.2.length=0.001", "length 0.001 m is below the diameter 0.003 m"),
        ("bodies.0.diameter=0.003", "only allowed on grains bodies (this one is a fluid body)"),
        ("bodies.2.material=water", "a grain material is needed here"),
    ],
)
def test_bad_grain_input_is_one_clear_error(override, fragment):
    result = validate(override)
    assert result.exit_code == 2, result.output
    assert fragment in result.output
    assert "Traceback" not in result.output
    assert len(result.output.strip().splitlines()) <= 3


def test_impossible_placement_says_how_many_fit():
    result = validate("bodies.2.count=5000")
    # random sequential addition jams near 38 % of the volume: about 1000 of these fit
    fitted = int(result.output.split("only ")[1].split(" of")[0])
    volume = 0.02 * 0.02 * 0.012
    assert 0.2 < fitted * math.pi * 0.003**3 / 6.0 / volume < 0.4


def test_rods_are_placed_without_overlap():
    case = load_case(RESTART_CASE, ["bodies.2.length=0.006", "bodies.2.count=20"])
    state = build_state(case, build_config(case))
    ex = state.extra
    assert len(ex["grain_x"]) == 20 and len(ex["sphere_x"]) == 20 * 3
    x, owner = ex["sphere_x"], ex["sphere_owner"]
    gaps = np.linalg.norm(x[:, None] - x[None], axis=-1)
    other = owner[:, None] != owner[None]
    assert gaps[other].min() >= 0.003
    assert (x >= 0.0015).all() and (x[:, :2] <= 0.0185).all() and (x[:, 2] <= 0.0105).all()
    np.testing.assert_allclose(np.linalg.norm(ex["grain_q"], axis=1), 1.0)


def test_total_mass_gives_the_count_and_placement_is_seeded():
    case = load_case(RESTART_CASE, ["bodies.2.total_mass=0.001", "bodies.2.count=null"])
    config = build_config(case)
    one = build_state(case, config)
    two = build_state(case, config)
    each = 2500.0 * math.pi * 0.003**3 / 6.0
    assert len(one.extra["grain_x"]) == round(0.001 / each) == 28
    np.testing.assert_array_equal(one.extra["grain_x"], two.extra["grain_x"])
    other = build_state(load_case(RESTART_CASE, ["bodies.2.seed=9"]), config)
    assert not np.array_equal(other.extra["grain_x"][:28], one.extra["grain_x"])
    x = one.extra["grain_x"]
    gaps = np.linalg.norm(x[:, None] - x[None], axis=-1) + np.eye(len(x))
    assert gaps.min() >= 0.003
