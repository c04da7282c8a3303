"""Discrete bubbles (sphcli/physics/bubbles.py) on their own: drag closures against the
formulas written out here, the drag-implicit step's momentum balance, coalescence and
breakup conserving gas volume and momentum, bounces at the restitution, emitters
restarting bit for bit, escape at the surface; and the case keys (case/bubbles.py).
The terminal rise velocities are in tests/validation/bubbles."""

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from click.testing import CliRunner

from sphcli.case import CaseError, case_from_dict, load_case
from sphcli.case.bubbles import bubble_parameters
from sphcli.cli import main
from sphcli.io.checkpoints import read_checkpoint, write_checkpoint
from sphcli.physics import kernels
from sphcli.physics.bubbles import (
    BOUNCED,
    DRAG_CLOSURES,
    EMITTED,
    ESCAPED,
    MERGED,
    SPLIT,
    SPLIT_GAP,
    BubbleModule,
    BubbleParameters,
    BubbleState,
    BubbleSystem,
    Emitter,
    NucleationSites,
    Sample,
    drag_phi,
    sphere_volume,
    wall_sites,
)
from sphcli.physics.dispersed import sample_fluid, scatter_reaction, scatter_shared
from sphcli.physics.grains import initial_grains
from sphcli.physics.pairs import pair_axes
from sphcli.setup import build_simulation
from sphcli.solver.neighbours import CellGrid, CellList
from sphcli.solver.state import ParticleSet, SimulationState

WATER = {"liquid_density": 998.2, "liquid_viscosity": 1.002e-3}
AIR = {"gas_density": 1.2, "surface_tension": 0.0728}
G = (0.0, -9.81, 0.0)


def system(**kw) -> BubbleSystem:
    return BubbleSystem(BubbleParameters(**WATER, **AIR, gravity=G, **kw))


def still(n: int) -> Sample:
    """Water at rest: u = 0, a_p = -grad p / rho_l = -g, Du/Dt = 0."""
    return Sample(np.zeros((n, 3)), np.tile(-np.array(G), (n, 1)), np.zeros((n, 3)))


def state_of(x, v, d) -> BubbleState:
    st = BubbleState.empty(0)
    st.add(np.array(x, float), np.array(v, float), sphere_volume(np.array(d, float)))
    return st


@pytest.mark.parametrize("re", [1e-3, 0.5, 20.0, 300.0, 999.0, 2000.0])
@pytest.mark.parametrize("eo", [0.01, 1.21, 10.0])
def test_drag_closures_match_their_formulas(re, eo):
    viscous = 1.0 + 0.15 * re**0.687
    shape = 8.0 / 3.0 * eo / (eo + 4.0)
    cd = {
        "schiller_naumann": 24.0 / re * viscous if re < 1000 else 0.44,
        "tomiyama_pure": max(min(16.0 / re * viscous, 48.0 / re), shape),
        "tomiyama_contaminated": max(24.0 / re * viscous, shape),
    }
    for name, closure in DRAG_CLOSURES.items():
        phi, dphi = drag_phi(closure, re, eo)
        assert phi == pytest.approx(cd[name] * re * re, rel=1e-13)
        step = 1e-6 * re
        numeric = (drag_phi(closure, re + step, eo)[0] - drag_phi(closure, re - step, eo)[0]) / (
            2 * step
        )
        assert dphi == pytest.approx(numeric, rel=1e-5)


def test_step_balances_momentum_with_the_reaction_to_round_off():
    """rho_g V (v' - v) + dt R = dt V (rho_g g + rho_l a_p): what the bubble gains from
    drag and added mass, the liquid loses (R the reaction on the liquid)."""
    rng = np.random.default_rng(3)
    n = 50
    sysm = system(closure="tomiyama_contaminated")
    st = state_of(
        rng.uniform(0, 0.1, (n, 3)), rng.normal(0, 0.2, (n, 3)), rng.uniform(1e-4, 5e-3, n)
    )
    sample = Sample(rng.normal(0, 0.3, (n, 3)), rng.normal(0, 10, (n, 3)), rng.normal(0, 2, (n, 3)))
    dt = 1e-3
    v0 = st.v.copy()
    reaction = sysm.advance(st, sample, dt)
    rho_g, rho_l = AIR["gas_density"], WATER["liquid_density"]
    vol = st.volume[:, None]
    lhs = rho_g * vol * (st.v - v0) + dt * reaction
    rhs = dt * vol * (rho_g * np.array(G) + rho_l * sample.pressure_acc)
    scale = dt * (vol * rho_l * np.abs(sample.pressure_acc)).max()
    assert np.abs(lhs - rhs).max() < 1e-12 * scale


def test_bubble_starts_at_the_added_mass_acceleration():
    """From rest, before drag builds up: dv/dt = (rho_l - rho_g) g / (rho_g + C_am rho_l)
    = 19.55 m/s^2, about 2 g (the drag at 2e-5 m/s is 1e-4 of the buoyancy)."""
    sysm = system()
    st = state_of([[0, 0, 0]], [[0, 0, 0]], [1e-3])
    sysm.advance(st, still(1), 1e-6)
    rho_l, rho_g = WATER["liquid_density"], AIR["gas_density"]
    expected = (rho_l - rho_g) * 9.81 / (rho_g + 0.5 * rho_l)
    assert st.v[0, 1] / 1e-6 == pytest.approx(expected, rel=3e-4)


def test_small_bubble_is_stable_at_a_step_far_above_its_relaxation_time():
    """10 um: drag relaxation ~3e-6 s; at dt = 1e-3 the explicit step would blow up."""
    sysm = system(closure="tomiyama_pure")
    st = state_of([[0, 0, 0]], [[0.5, -0.3, 0.0]], [1e-5])
    for _ in range(5):
        sysm.advance(st, still(1), 1e-3)
    stokes_hr = (WATER["liquid_density"] - 1.2) * 9.81 * 1e-10 / (12 * WATER["liquid_viscosity"])
    assert abs(st.v[0, 0]) < 1e-11  # backward Euler: x (1 + dt / tau)^-1 per step
    # Hadamard-Rybczynski's 16 / Re, less 0.15 Re^0.687 = 0.1 % at Re = 8e-4
    assert st.v[0, 1] == pytest.approx(stokes_hr, rel=2e-3)


def test_coalescence_keeps_gas_volume_and_momentum():
    sysm = system(coalescence=True)
    st = state_of([[0, 0, 0], [1.5e-3, 0, 0]], [[0.1, 0.2, 0], [-0.1, 0.25, 0.05]], [2e-3, 1e-3])
    volume, momentum = st.volume.sum(), (st.volume[:, None] * st.v).sum(axis=0)
    centre = (st.volume[:, None] * st.x).sum(axis=0) / volume
    sysm.collide(st)
    assert len(st) == 1 and st.counts[MERGED] == 1
    assert st.volume[0] == pytest.approx(volume, rel=1e-15)
    np.testing.assert_allclose(st.volume[0] * st.v[0], momentum, rtol=1e-15, atol=1e-25)
    np.testing.assert_allclose(st.x[0], centre, rtol=1e-15, atol=1e-18)
    assert st.diameter[0] == pytest.approx((2e-3**3 + 1e-3**3) ** (1 / 3), rel=1e-14)


def test_fast_pairs_bounce_above_the_critical_velocity_at_the_restitution():
    sysm = system(coalescence=True, coalescence_velocity=0.1, restitution=0.6)
    st = state_of([[0, 0, 0], [1.9e-3, 0, 0]], [[0.2, 0.0, 0], [-0.1, 0.0, 0]], [2e-3, 2e-3])
    momentum = (st.volume[:, None] * st.v).sum(axis=0)
    sysm.collide(st)
    assert len(st) == 2 and st.counts[MERGED] == 0
    assert st.v[1, 0] - st.v[0, 0] == pytest.approx(0.6 * 0.3, rel=1e-13)
    np.testing.assert_allclose((st.volume[:, None] * st.v).sum(axis=0), momentum, atol=1e-22)


def test_many_bubbles_merge_into_one_keeping_the_gas():
    """A cloud of 200 bubbles rushing to a point: the cell list finds the pairs, and the
    volume and momentum are kept through every merge."""
    rng = np.random.default_rng(7)
    x = rng.uniform(-2e-3, 2e-3, (200, 3))
    st = state_of(x, -x * 100.0, rng.uniform(0.5e-3, 1.5e-3, 200))
    volume, momentum = st.volume.sum(), (st.volume[:, None] * st.v).sum(axis=0)
    sysm = system()
    for _ in range(20):
        sysm.collide(st)
    assert len(st) < 20 and st.counts[MERGED] == 200 - len(st)
    assert st.volume.sum() == pytest.approx(volume, rel=1e-14)
    np.testing.assert_allclose((st.volume[:, None] * st.v).sum(axis=0), momentum, atol=1e-22)


def test_breakup_above_the_weber_number_conserves_volume_and_momentum():
    sysm = system(breakup_weber=3.0)
    u = np.zeros((2, 3))
    # We = 998.2 * 1.0^2 * 4e-3 / 0.0728 = 54.8 (splits), and 0.05 m/s at 1 mm: 0.034
    st = state_of([[0, 0, 0], [0.1, 0, 0]], [[0, 1.0, 0], [0, 0.05, 0]], [4e-3, 1e-3])
    volume, momentum = st.volume.sum(), (st.volume[:, None] * st.v).sum(axis=0)
    assert sysm.breakup(st, u) == 1
    assert len(st) == 3 and st.counts[SPLIT] == 1
    assert st.volume.sum() == volume  # halves are exact
    np.testing.assert_array_equal((st.volume[:, None] * st.v).sum(axis=0), momentum)
    child = [0, 2]
    np.testing.assert_allclose(st.diameter[child], 4e-3 / 2 ** (1 / 3), rtol=1e-14)
    gap = np.linalg.norm(st.x[0] - st.x[2])
    # apart by SPLIT_GAP daughter diameters between their surfaces
    assert gap == pytest.approx((1.0 + SPLIT_GAP) * st.diameter[0], rel=1e-12)
    sysm.collide(st)  # side by side at equal velocity: they do not merge again
    assert len(st) == 3


def emitting_system() -> BubbleSystem:
    n = 40
    sites = NucleationSites(
        name="heater",
        points=np.column_stack([np.linspace(0.2, 0.8, n), np.zeros(n), np.zeros(n)]),
        normals=np.tile([0.0, 1.0, 0.0], (n, 1)),
        areas=np.linspace(1.0, 2.0, n) * 1e-3,
        rate_per_area=2.0e3,
        diameter=1e-3,
    )
    emitters = (
        Emitter("sparger", (0.4, 0.05, 0.0), (0.6, 0.07, 0.0), 300.0, 2e-3, 0.01, 0.3),
        Emitter("late", (0.1, 0.05, 0.0), (0.2, 0.06, 0.0), 77.7, 3e-3, 0.05),
    )
    return system(dim=2, row_spacing=5e-3, emitters=emitters, sites=(sites,), breakup_weber=2.0)


def test_nucleation_sites_on_a_floor_bear_rate_per_area_on_its_surface():
    """A 2D floor y < 0 of 3 layers, 40 particles wide at dx = 1 mm: sites on y = 0,
    40 mm of wall x 500 /(s m^2) = 20 spheres/s per metre of depth, born as rows 0.1 m
    apart along z: 2 rows/s, born touching."""
    dx, n = 1e-3, 40
    gx, gy = np.meshgrid((np.arange(n) + 0.5) * dx, -(np.arange(3) + 0.5) * dx, indexing="ij")
    x = np.column_stack([gx.ravel(), gy.ravel()])
    sites = wall_sites(
        "heater", (x, np.tile([0.0, 1.0], (len(x), 1)), -x[:, 1]), dx, 0.1, 500.0, 2e-4
    )
    assert len(sites.points) == n and np.abs(sites.points[:, 1]).max() < 1e-18
    assert sites.areas.sum() == pytest.approx(n * dx * 0.1, rel=1e-14)
    sysm = system(dim=2, row_spacing=0.1, sites=(sites,))
    st = sysm.initial_state(seed=5)
    for k in range(10000):
        sysm.emit(st, k * 1e-3, 1e-3)
    assert len(st) == 20
    np.testing.assert_allclose(st.x[:, 1], 1e-4, rtol=1e-12)
    assert (st.x[:, 0] > 0).all() and (st.x[:, 0] < n * dx).all()


def surface(x):
    return x[:, 1] < 0.5


def run(sysm, st, steps, first=0, dt=7.3e-4):
    for k in range(first, first + steps):
        sysm.step(st, k * dt, dt, lambda x: still(len(x)), lambda x: x[:, 1] < 0.12)


def test_emitters_restart_bit_for_bit(tmp_path):
    """Emitting, splitting, merging and escaping for 270 steps, through a checkpoint
    file, then 330 more equals 600 straight through."""
    sysm = emitting_system()
    straight = sysm.initial_state(seed=11)
    run(sysm, straight, 600)
    part = sysm.initial_state(seed=11)
    run(sysm, part, 270)
    state = SimulationState(dim=2, sets={})
    part.save(state.extra)
    write_checkpoint(tmp_path / "bubbles.h5", state, {})
    restarted = BubbleState.load(read_checkpoint(tmp_path / "bubbles.h5")[0].extra)
    run(sysm, restarted, 330, first=270)
    assert straight.counts[EMITTED] > 100
    assert (straight.counts[[ESCAPED, MERGED, SPLIT]] > 100).all()  # all of it exercised
    for a, b in zip(
        (straight.x, straight.v, straight.volume, straight.id, straight.phase, straight.rng),
        (restarted.x, restarted.v, restarted.volume, restarted.id, restarted.phase, restarted.rng),
        strict=True,
    ):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(straight.counts, restarted.counts)
    assert (straight.x[:, 2] == 0).all()  # 2D: the bubbles stay in the plane


def test_emitters_bear_their_rate_inside_their_box():
    sysm = system(emitters=(Emitter("e", (0, 0, 0), (0.1, 0.2, 0.3), 250.0, 1e-3, 0.1, 0.5),))
    st = sysm.initial_state()
    dt = 1e-3
    for k in range(1000):
        sysm.emit(st, k * dt, dt)
    assert len(st) == round(250.0 * 0.4)
    assert (st.x >= 0).all() and (st.x <= [0.1, 0.2, 0.3]).all()
    np.testing.assert_allclose(st.diameter, 1e-3, rtol=1e-14)


def test_bubbles_reaching_the_surface_are_removed_and_counted():
    sysm = system(closure="tomiyama_pure")
    st = state_of([[0, 0.49, 0], [0.1, 0.3, 0], [0.2, 0.495, 0]], np.zeros((3, 3)), [2e-3] * 3)
    gas = st.volume.sum()
    for k in range(200):  # 0.2 s at about 0.29 m/s: the two top bubbles leave
        sysm.step(st, k * 1e-3, 1e-3, lambda x: still(len(x)), surface)
    assert len(st) == 1 and st.counts[ESCAPED] == 2
    assert st.escaped_volume[0] + st.gas_volume() == pytest.approx(gas, rel=1e-15)


# ---------------------------------------------------------------------------- case keys


def case_dict(**bubbles):
    return {
        "name": "column",
        "dimensions": 2,
        "domain": {"min": [0, 0], "max": [0.2, 0.5]},
        "particles": {"spacing": 0.01},
        "gravity": [0, -9.81],
        "materials": {
            "water": {"type": "fluid", "density": 998.2, "viscosity": 1.002e-3, "sound_speed": 20}
        },
        "bodies": [
            {
                "name": "water",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": [0, 0], "max": [0.2, 0.4]},
            }
        ],
        "time": {"end": 1.0},
        "output": {"interval": 0.1},
        "bubbles": {
            "gas": {"density": 1.2, "surface_tension": 0.0728},
            "drag": "tomiyama_pure",
            "emitters": [
                {
                    "name": "sparger",
                    "region": {"type": "box", "min": [0.09, 0.01], "max": [0.11, 0.02]},
                    "rate": 200.0,
                    "diameter": 2e-3,
                    "start": 0.0,
                    "stop": 0.5,
                }
            ],
            "coalescence": True,
            "breakup_weber": 3.0,
            **bubbles,
        },
    }


def test_case_keys_give_the_physics_parameters():
    case = case_from_dict(case_dict())
    p = bubble_parameters(case)
    assert p.liquid_density == 998.2 and p.liquid_viscosity == 1.002e-3
    assert p.closure == "tomiyama_pure" and p.dim == 2 and p.gravity == (0, -9.81, 0.0)
    assert p.emitters[0].lo == (0.09, 0.01, 0.0) and p.emitters[0].stop == 0.5
    assert p.breakup_weber == 3.0 and math.isinf(p.coalescence_velocity)
    # 2D: a bubble stands for a row of spheres, by default a particle spacing apart
    assert p.row_spacing == 0.01
    assert bubble_parameters(case_from_dict(case_dict(row_spacing=0.02))).row_spacing == 0.02
    assert BubbleSystem(p).per_depth == pytest.approx(100.0, rel=1e-15)


def test_row_spacing_is_refused_in_3d():
    data = case_dict(row_spacing=0.01)
    data.update(dimensions=3, domain={"min": [0, 0, 0], "max": [0.2, 0.5, 0.2]})
    data["gravity"] = [0, -9.81, 0]
    data["bodies"][0]["shape"] = {"type": "box", "min": [0, 0, 0], "max": [0.2, 0.4, 0.2]}
    data["bubbles"]["emitters"][0]["region"] = {
        "type": "box",
        "min": [0.09, 0.01, 0.09],
        "max": [0.11, 0.02, 0.11],
    }
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == "bubbles.row_spacing"
    assert "2D cases only" in str(info.value)
    del data["bubbles"]["row_spacing"]
    assert bubble_parameters(case_from_dict(data)).row_spacing is None


@pytest.mark.parametrize(
    ("change", "path", "fragment"),
    [
        ({"drag": "tomiyama"}, "bubbles.drag", "did you mean 'tomiyama_pure'"),
        ({"emitters": [{"diameter": 0.0}]}, "bubbles.emitters[0].diameter", "greater than 0"),
        ({"emitters": [{"region": {"max": [0.3, 0.02]}}]}, "bubbles.emitters[0].region", "outside"),
        ({"emitters": [{"stop": 0.0}]}, "bubbles.emitters[0].stop", "greater than 0"),
        ({"liquid": "oil"}, "bubbles.liquid", "not a fluid material"),
        (
            {"nucleation": [{"body": "water", "rate_per_area": 1.0, "diameter": 1e-3}]},
            "bubbles.nucleation[0].body",
            "not a wall body",
        ),
        ({"restitution": 1.5}, "bubbles.restitution", "less than or equal to 1"),
        ({"row_spacing": 0.0}, "bubbles.row_spacing", "greater than 0"),
    ],
)
def test_bad_bubble_keys_are_refused_with_one_message(change, path, fragment):
    data = case_dict()
    for key, value in change.items():
        if key == "emitters":
            emitter = data["bubbles"]["emitters"][0]
            for k, val in value[0].items():
                emitter[k] = {**emitter[k], **val} if isinstance(val, dict) else val
        else:
            data["bubbles"][key] = value
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == path
    assert fragment in str(info.value)
    assert len(str(info.value).splitlines()) <= 6


# ---------------------------------------------------------------------------- coupled


def coupled_sim(dx=2e-3, n=14, rho=998.2, dim=3):
    """A bare simulation of water at rest in a cube (a square in 2D) of n^dim particles
    (p = rho g (H - z), z the last axis, the fluid not advanced), with the fluid sampled
    by physics/dispersed.py."""
    side = (np.arange(n) + 0.5) * dx
    x = np.stack(np.meshgrid(*[side] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    fluid = ParticleSet.empty("fluid", dim, len(x))
    fluid["x"] = x
    fluid["rho"] = np.full(len(x), rho)
    fluid["mass"] = np.full(len(x), rho * dx**dim)
    fluid.arrays["p"] = rho * 9.81 * (n * dx - x[:, -1])
    fluid.arrays["acc"] = np.zeros((len(x), dim))
    mu = np.full(len(x), WATER["liquid_viscosity"])
    h = 1.3 * dx
    kern = (0, h, kernels.normalisation(0, dim, h), 2.0 * h)
    grid = CellGrid.build(np.zeros(dim), np.full(dim, n * dx), kern[3], np.zeros(dim, dtype=bool))
    cells = CellList(grid)
    cells.update(x)
    config = SimpleNamespace(
        dim=dim,
        domain_lo=np.zeros(dim),
        domain_hi=np.full(dim, n * dx),
        kern=kern,
        spacing=dx,
        integrator="predictor_corrector",
    )
    state = SimpleNamespace(fluid=fluid, wall=(), dt=1e-3, time=0.0, extra={}, counters={})
    return SimpleNamespace(
        state=state,
        config=config,
        grid=grid,
        grid_tuple=grid.kernel_tuple,
        axes=pair_axes(dim),
        fluid_cells=cells,
        fluid_module=SimpleNamespace(particle_viscosity=lambda f: mu),
    )


def test_coupled_bubble_rises_at_terminal_velocity_and_returns_its_drag_to_the_fluid():
    """One 1 mm bubble in the sampled hydrostatic water: the linear fit gives grad p
    exactly, so it rises at Tomiyama's 0.2711 m/s; the fluid's mass-weighted
    accelerations sum to the reaction, and the reaction at rest is the buoyancy minus
    the weight, (rho_l - rho_g) V |g| up."""
    sim = coupled_sim()
    sysm = BubbleSystem(BubbleParameters(**WATER, **AIR, gravity=(0.0, 0.0, -9.81)))
    module = BubbleModule(sim.config, sim.state, sysm)
    module.bubbles.add(np.array([[0.014, 0.014, 0.008]]), np.zeros((1, 3)), sphere_volume([1e-3]))
    fluid = sim.state.fluid
    volume = float(sphere_volume(1e-3))
    for _ in range(150):
        fluid["acc"][:] = 0.0
        module.bubbles.x[0, 2] = 0.008  # stay in the bulk of the small cube
        v0 = module.bubbles.v.copy()
        module.rates(sim, sim.state.time)
        module.correct(sim, sim.state.dt)
        gained = 1.2 * volume * (module.bubbles.v - v0)[0] / sim.state.dt
        pushed = (fluid["mass"][:, None] * fluid["acc"]).sum(axis=0)
        # what the fluid took and the gas gained add up to buoyancy and weight
        np.testing.assert_allclose(
            pushed + gained, [0, 0, (998.2 - 1.2) * volume * 9.81], rtol=1e-10, atol=1e-18
        )
    assert module.bubbles.v[0, 2] == pytest.approx(0.27114, rel=1e-4)
    module.store(sim)
    again = BubbleModule(sim.config, sim.state, sysm)
    np.testing.assert_array_equal(again.bubbles.v, module.bubbles.v)


def test_coupled_2d_bubble_row_gives_the_fluid_its_reaction_per_metre_of_depth():
    """2D: a 1 mm bubble standing for a row of spheres 4 mm apart along z in hydrostatic
    water rises at the same 0.2711 m/s as in 3D; the fluid (masses per metre of depth)
    takes the row's reaction, 250 spheres per metre: sum m a = (buoyancy - weight -
    the gas's momentum gain) / s, and the gas per metre of depth is V / s."""
    sim = coupled_sim(dim=2, n=20)
    spacing = 4e-3
    params = BubbleParameters(**WATER, **AIR, gravity=G, dim=2, row_spacing=spacing)
    module = BubbleModule(sim.config, sim.state, BubbleSystem(params))
    module.bubbles.add(np.array([[0.02, 0.016, 0.0]]), np.zeros((1, 3)), sphere_volume([1e-3]))
    fluid = sim.state.fluid
    volume = float(sphere_volume(1e-3))
    for _ in range(150):
        fluid["acc"][:] = 0.0
        module.bubbles.x[0, 1] = 0.016
        v0 = module.bubbles.v.copy()
        module.rates(sim, sim.state.time)
        module.correct(sim, sim.state.dt)
        gained = 1.2 * volume * (module.bubbles.v - v0)[0, :2] / sim.state.dt
        pushed = (fluid["mass"][:, None] * fluid["acc"]).sum(axis=0)
        np.testing.assert_allclose(
            pushed + gained / spacing,
            [0, (998.2 - 1.2) * volume * 9.81 / spacing],
            rtol=1e-10,
            atol=1e-15,
        )
    assert module.bubbles.v[0, 1] == pytest.approx(0.27114, rel=1e-4)
    assert sim.state.counters["gas_volume"] == pytest.approx(volume / spacing, rel=1e-15)


def test_coupled_bubble_above_the_water_leaves():
    """0.5 mm above the surface z = 0.028 m the fluid's kernel is 35 % covered."""
    sim = coupled_sim()
    sysm = BubbleSystem(BubbleParameters(**WATER, **AIR, gravity=(0.0, 0.0, -9.81)))
    module = BubbleModule(sim.config, sim.state, sysm)
    module.bubbles.add(np.array([[0.014, 0.014, 0.0285]]), np.zeros((1, 3)), sphere_volume([1e-3]))
    module.rates(sim, 0.0)
    module.correct(sim, sim.state.dt)
    assert len(module.bubbles) == 0 and module.bubbles.counts[ESCAPED] == 1


# ---------------------------------------------------------------------------- set-up

COLUMN = Path(__file__).resolve().parents[2] / "cases" / "bubble_column_2d.yaml"


@pytest.mark.parametrize(
    ("overrides", "path", "fragment"),
    [
        (
            [
                "bubbles.emitters[0].region.min=[0.09, 0.42]",
                "bubbles.emitters[0].region.max=[0.11, 0.45]",
            ],
            "bubbles.emitters[0].region",
            "holds no fluid at t = 0",
        ),
        (
            [
                "bubbles.nucleation=[{body: tank, rate_per_area: 10.0, diameter: 1.0e-3}]",
                "bodies[1].motion={type: linear, velocity: [0.0, 0.1]}",
            ],
            "bubbles.nucleation[0].body",
            "moving body",
        ),
        (["bubbles.drag=tomiyama"], "bubbles.drag", "tomiyama_pure"),
        (["bubbles.emitters[0].diameter=-1e-3"], "bubbles.emitters[0].diameter", "greater than 0"),
    ],
)
def test_bad_bubble_set_up_exits_2_with_one_message(overrides, path, fragment):
    """``sphcli validate`` of the bubble column with a bad bubble input: exit status 2,
    one message naming the file and the key."""
    args = ["validate", str(COLUMN), *[x for o in overrides for x in ("--set", o)]]
    result = CliRunner().invoke(main, args, prog_name="sphcli")
    assert result.exit_code == 2, result.output
    message = result.output.strip()
    assert message.startswith("error: ") and "Traceback" not in message
    assert path in message and fragment in message
    assert len(message.splitlines()) <= 6


def test_nucleation_sites_from_a_case_lie_on_the_heater_surface():
    """A heater block on the floor of the bubble column: its sites are its outer wall
    particles moved onto its surface, and the module bears rate_per_area times their
    area."""
    case = load_case(
        COLUMN,
        [
            "bodies=[{name: water, role: fluid, material: water, shape: {type: box, min: [0.0,"
            " 0.0], max: [0.2, 0.4]}}, {name: tank, role: wall, shape: {type: box, min: [0.0,"
            " 0.0], max: [0.2, 0.48]}, open_faces: [+y]}, {name: heater, role: wall, shape:"
            " {type: box, min: [0.05, 0.0], max: [0.15, 0.02]}, fluid_side: outside}]",
            "bubbles.nucleation=[{body: heater, rate_per_area: 100.0, diameter: 1.0e-3}]",
        ],
    )
    sim = build_simulation(case)
    module = sim.module("bubbles")
    (sites,) = module.system.params.sites
    top = sites.normals[:, 1] > 0.9
    np.testing.assert_allclose(sites.points[top, 1], 0.02, atol=1e-12)
    assert sites.points[:, 0].min() >= 0.05 and sites.points[:, 0].max() <= 0.15
    # 2D: each site is a spacing of wall times the row spacing (default the spacing)
    assert sites.areas.sum() == pytest.approx(len(sites.areas) * case.particles.spacing**2)


def test_validate_names_the_bubble_sources():
    result = CliRunner().invoke(main, ["validate", str(COLUMN)], prog_name="sphcli")
    assert result.exit_code == 0, result.output
    assert "bubbles: 1 emitters (200 bubbles/s), 0 nucleation sites, drag tomiyama_pure" in (
        result.output
    )


# ---------------------------------------------------------------------------- walls, grains


def plate_under(dx, y0, width, layers=3):
    """A 2D horizontal plate of wall particles above y0 (its lower surface), facing
    down: (x, v, normal, depth, back) and its cell list on a grid of cells 2.6 dx."""
    gx, gy = np.meshgrid(
        (np.arange(int(width / dx)) + 0.5) * dx, y0 + (np.arange(layers) + 0.5) * dx, indexing="ij"
    )
    x = np.column_stack([gx.ravel(), gy.ravel()])
    walls = (x, np.zeros_like(x), np.tile([0.0, -1.0], (len(x), 1)), x[:, 1] - y0, np.zeros(len(x)))
    grid = CellGrid.build(np.zeros(2), np.array([width, y0 + 0.02]), 2.6 * dx, np.zeros(2, bool))
    cells = CellList(grid)
    cells.update(x)
    return walls, cells, grid


def test_a_bubble_rising_under_a_plate_stops_below_it_and_stays_out():
    """A 2 mm bubble rising at its terminal velocity (0.288 m/s) under a plate at
    y = 0.05 (dx = 2 mm, steps of 1 ms): it bounces at e = 0.5, less each time, comes to
    rest with its top at the surface within 30 ms of the first contact, stays there,
    and never enters the plate."""
    dx, y0 = 2e-3, 0.05
    walls, cells, grid = plate_under(dx, y0, 0.04)
    sysm = system(dim=2, row_spacing=dx)
    st = state_of([[0.0203, 0.02, 0.0]], [[0.0, 0.0, 0.0]], [2e-3])
    bins = CellList(grid)
    dt, radius = 1e-3, 1e-3
    tops, hits = [], []
    for _ in range(300):
        sysm.advance(st, still(1), dt)
        bins.update(np.ascontiguousarray(st.x[:, :2]))
        cells_ = (bins.cell_of, cells.cell_start, cells.cell_order)
        hits.append(sysm.walls(st, walls, cells_, grid.kernel_tuple, dx, 2.6 * dx, dt))
        tops.append(st.x[0, 1] + radius)
    tops, hits = np.array(tops), np.array(hits)
    assert tops.max() <= y0 * (1 + 1e-15)  # never in the plate
    first, last = np.flatnonzero(hits)[[0, -1]]
    assert 2 <= hits.sum() <= 6 and last - first < 30  # a few bounces, dying out
    assert (tops[last:] == y0).all()  # then at rest against it
    assert st.v[0, 1] == 0.0 and st.x[0, 0] == 0.0203  # no sideways drift


def test_a_fast_bubble_bounces_off_a_wall_at_the_restitution():
    """A bubble that was clear of the plate at the start of the step and is in it at
    the end bounces with -e times its approach velocity, and is put back on the surface."""
    dx, y0 = 2e-3, 0.05
    walls, cells, grid = plate_under(dx, y0, 0.04)
    sysm = system(dim=2, row_spacing=dx, restitution=0.6)
    dt = 1e-3
    st = state_of([[0.011, y0 - 1e-3 + 2e-4, 0.0]], [[0.1, 0.5, 0.0]], [2e-3])  # moved 0.5 mm
    bins = CellList(grid)
    bins.update(np.ascontiguousarray(st.x[:, :2]))
    hits = sysm.walls(
        st,
        walls,
        (bins.cell_of, cells.cell_start, cells.cell_order),
        grid.kernel_tuple,
        dx,
        2.6 * dx,
        dt,
    )
    assert hits == 1 and st.counts[BOUNCED] == 1
    assert st.v[0, 1] == pytest.approx(-0.3, rel=1e-13) and st.v[0, 0] == 0.1
    assert st.x[0, 1] == pytest.approx(y0 - 1e-3, rel=1e-14)


@pytest.mark.parametrize("length", [None, 6e-3])
def test_a_bubble_against_a_grain_conserves_momentum(length):
    """A 3 mm bubble driven into a grain (a 4 mm glass sphere, or a rod of spheres 6 mm
    long, tilted and spinning): the bubble's inertia (rho_g + C_am rho_l) V and the
    grain exchange the impulse, so linear and angular momentum (about the origin: the
    grain's centre of mass and spin, the bubble's centre) are conserved to round-off,
    and the approach of the contact turns into -e times it."""
    q = np.array([[math.cos(0.3), 0.0, math.sin(0.3) * 0.6, math.sin(0.3) * 0.8]])
    extra = initial_grains(
        np.array([[0.01, 0.02, 0.005]]),
        q,
        np.array([[0.01, -0.02, 0.0]]),
        [4e-3],
        [np.nan if length is None else length],
        [0],
        [2500.0],
    )
    extra["grain_momentum"][:] = [[1e-9, -2e-9, 3e-9]]
    sysm = system(restitution=0.7)
    rho_l = WATER["liquid_density"]
    mass = (AIR["gas_density"] + 0.5 * rho_l) * float(sphere_volume(3e-3))
    sphere = extra["sphere_x"][-1]
    touch = sphere + np.array([0.6, 0.64, 0.48]) * 3.4e-3  # 0.1 mm overlap
    st = state_of([touch], [[-0.2, -0.3, 0.1]], [3e-3])

    def momenta():
        linear = mass * st.v[0] + extra["grain_mass"][0] * extra["grain_v"][0]
        angular = mass * np.cross(st.x[0], st.v[0]) + extra["grain_momentum"][0]
        angular += extra["grain_mass"][0] * np.cross(extra["grain_x"][0], extra["grain_v"][0])
        return linear, angular

    linear, angular = momenta()
    n = np.array([0.6, 0.64, 0.48])
    approach = (st.v[0] - extra["sphere_v"][-1]) @ n
    x_before = st.x[0].copy()
    assert sysm.grains(st, extra, 1e-3) == 1
    # the bubble is put back to touching along n: the angular momentum of its move is
    # that of a shift along the line of action, so compare at the old centre
    np.testing.assert_allclose(st.x[0] - sphere, n * 3.5e-3, rtol=1e-12)
    st.x[0] = x_before
    after_linear, after_angular = momenta()
    np.testing.assert_allclose(after_linear, linear, rtol=0, atol=1e-16 * np.abs(linear).max())
    np.testing.assert_allclose(after_angular, angular, rtol=0, atol=1e-15 * np.abs(angular).max())
    # the contact point's approach turns into -e times it (a rod's spheres follow the
    # grain's new angular velocity too)
    separation = (st.v[0] - extra["sphere_v"][-1]) @ n
    assert separation == pytest.approx(-0.7 * approach, rel=1e-12)


def test_scatter_with_the_samples_kernel_sums_is_the_two_sweep_scatter_bit_for_bit():
    """The bubbles scatter their reactions with the kernel sums their sample took
    (dispersed.scatter_shared): the same accelerations as dispersed.scatter_reaction,
    which sums the kernel again, bit for bit."""
    sim = coupled_sim()
    rng = np.random.default_rng(5)
    points = rng.uniform(0.0, 0.028, (40, 3))
    bins = CellList(sim.grid)
    bins.update(points)
    fluid = sim.state.fluid
    mu = np.full(len(fluid), 1e-3)
    sample = np.zeros((len(points), 10))
    fcells = (sim.fluid_cells.cell_start, sim.fluid_cells.cell_order)
    args = (sim.axes, (points, bins.cell_of))
    where = (fcells, sim.grid_tuple, sim.config.kern)
    fields = (fluid["x"], fluid["v"], fluid["rho"], fluid["p"], fluid["mass"], mu)
    sample_fluid(*args, fields, *where, sample)
    force = rng.normal(0.0, 1e-3, (len(points), 3))
    two, one = np.zeros_like(fluid["acc"]), np.zeros_like(fluid["acc"])
    scatter_reaction(*args, force, (fluid["x"], fluid["mass"]), *where, two)
    scatter_shared(*args, force, sample[:, -1].copy(), (fluid["x"], fluid["mass"]), *where, one)
    assert np.abs(two).max() > 0
    np.testing.assert_array_equal(one, two)
