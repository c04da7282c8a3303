"""Damage growth and its effect (physics/damage.py): the rate kernel at fixed stress
against independently computed numbers, validation 2 of issue 14 (a patch held at a
constant strain above all its flaws reaches D = 1 in the time its ODE integrates to,
within 2 %), the cap, the effect of D on the stress, the 3D principal stress."""

import math
from pathlib import Path
from types import SimpleNamespace as NS

import numpy as np
import pytest

from sphcli.case import load_case
from sphcli.physics.damage import (
    FLAWS_KEY,
    DamageMaterials,
    damage_rates,
    damage_update,
    largest_principal,
)
from sphcli.physics.solid import elastic_energy, solid_state
from sphcli.setup import build_simulation

PATCH = Path(__file__).resolve().parents[1] / "data" / "damage_patch_2d.yaml"
# the patch's material: E = 1e7 Pa, nu = 0.25, rho0 = 1000 kg/m^3
K, G, RHO0 = 1.0e7 / 1.5, 1.0e7 / 2.5, 1000.0
MODULUS = K + 4.0 * G / 3.0
C_G = 0.012 * math.sqrt(MODULUS / RHO0)
WEIBULL_K, WEIBULL_M = 1.0e20, 6.0


def _grady_kipp_rate(eps: float, c_g: float = C_G) -> float:
    """((m + 3) / 3) alpha^(1/3) eps^(m/3), alpha = 8 pi c_g^3 k / ((m+1)(m+2)(m+3))."""
    m = WEIBULL_M
    alpha = 8.0 * math.pi * c_g**3 * WEIBULL_K / ((m + 1.0) * (m + 2.0) * (m + 3.0))
    return (m + 3.0) / 3.0 * alpha ** (1.0 / 3.0) * eps ** (m / 3.0)


def _materials(growth: int) -> DamageMaterials:
    return DamageMaterials(
        growth=np.array([growth], dtype=np.int64),
        weibull_k=np.array([WEIBULL_K]),
        weibull_m=np.array([WEIBULL_M]),
        crack_speed=np.array([C_G]),
        modulus=np.array([MODULUS]),
        seed=np.array([1], dtype=np.int64),
    )


def _rates(growth, rho, dev, flaws, damage=None, h=0.013):
    """damage_rates on particles that each hold all of ``flaws``."""
    n = len(rho)
    mats = _materials(growth)
    a, power = mats.grady_kipp_rate
    out = (np.zeros(n), np.zeros(n, dtype=np.int64), np.zeros(n))
    damage_rates(
        tuple(range(dev.shape[1])),
        (
            np.asarray(rho, dtype=float),
            np.zeros(n, dtype=np.int64),
            dev,
            np.zeros(n, dtype=np.int64),
            np.full(n, len(flaws), dtype=np.int64),
            np.zeros(n) if damage is None else damage,
        ),
        np.asarray(flaws, dtype=float),
        (
            np.array([RHO0]),
            np.array([math.sqrt(K / RHO0)]),
            mats.growth,
            mats.modulus,
            a,
            power,
            mats.crack_speed,
        ),
        h,
        out,
    )
    return out


# ---------------------------------------------------------------------------- rates


@pytest.mark.parametrize("dim", [2, 3])
def test_local_strain_is_the_largest_principal_stress_over_the_p_wave_modulus(dim):
    # sigma = -P I + S with P = K (rho / rho0 - 1) and shear (2D: in-plane values)
    rho = RHO0 * (1.0 - 1e-3)
    b = np.random.default_rng(dim).normal(size=(dim, dim)) * 5e3
    dev = (b + b.T)[None]
    strain, _, _ = _rates(1, [rho], dev, [1.0])
    p = K * (rho / RHO0 - 1.0)
    top = np.linalg.eigvalsh(dev[0] - p * np.eye(dim)).max()
    assert strain[0] == pytest.approx(top / MODULUS, rel=1e-12)


def test_rates_at_fixed_stress_against_the_two_laws():
    flaws = [1e-3, 2e-3, 3e-3, 4e-3]
    eps = np.array([-1e-3, 5e-4, 1.5e-3, 3.5e-3, 5e-3])  # compression, below, 1, 3, all
    rho = RHO0 * (1.0 - eps * MODULUS / K)  # S = 0: sigma_max = -P
    dev = np.zeros((len(eps), 2, 2))
    strain, active, gk = _rates(1, rho, dev, flaws)
    assert np.allclose(strain, eps, rtol=1e-9)
    assert list(active) == [0, 0, 1, 3, 4]
    expected = [0.0, 0.0] + [_grady_kipp_rate(e) for e in eps[2:]]
    assert np.allclose(gk, expected, rtol=1e-12, atol=0.0)
    _, _, ba = _rates(2, rho, dev, flaws, h=0.013)
    assert np.allclose(ba, np.array([0, 0, 1, 3, 4]) * C_G / 0.013, rtol=1e-14)
    # fully damaged particles grow no more
    _, _, done = _rates(1, rho, dev, flaws, damage=np.ones(len(eps)))
    assert not done.any()


@pytest.mark.parametrize(("dim", "law"), [(2, 2), (3, 2), (2, 1)])
def test_cap_and_floor_after_a_step(dim, law):
    axes = tuple(range(dim))
    active = np.array([1, 8, 3], dtype=np.int64)
    number = np.array([8, 8, 6], dtype=np.int64)
    root = np.array([0.9, 0.9, 0.1])
    damage = np.array([0.0, 0.0, 0.3])  # the third was pre-damaged
    damage_update(
        axes, np.zeros(3, dtype=np.int64), np.array([law]), (active, number), root, damage
    )
    if law == 2:  # benz_asphaug: D^(1/d) <= (n_act / n_flaws)^(1/d)
        assert damage[0] == pytest.approx(1.0 / 8.0, rel=1e-14)
        assert root[0] == pytest.approx((1.0 / 8.0) ** (1.0 / dim), rel=1e-14)
        assert damage[1] == pytest.approx(0.9**dim, rel=1e-14)
    else:  # grady_kipp: D = root^3, capped at 1 only
        assert damage[0] == pytest.approx(0.9**3, rel=1e-14)
    assert damage[2] == pytest.approx(0.3, rel=1e-14)  # never below its start


# ---------------------------------------------------------------------------- validation 2


def _time_to_full_damage(growth: str):
    """Run the clamped patch at a constant tensile strain 1.5 x its largest flaw
    threshold; per particle the time its root of D extrapolates to 1 from the last two
    steps before the cap (the ODE's time to D = 1), and what the ODE gives."""
    case = load_case(PATCH, [f"materials.rock.damage.growth={growth}"])
    sim = build_simulation(case)
    solid = sim.state.sets["solid"]
    eps = 1.5 * sim.state.extra[FLAWS_KEY].max()
    solid["rho"][:] = RHO0 * (1.0 - eps * MODULUS / K)
    # in id order: the sets are reordered every numerics.reorder_interval steps
    times, roots = [0.0], [solid["damage_root"][np.argsort(solid["id"])]]
    while (solid["damage"] < 1.0).any() and sim.state.time < 0.05:
        sim.step()
        times.append(sim.state.time)
        roots.append(solid["damage_root"][np.argsort(solid["id"])])
    assert (solid["damage"] == 1.0).all()
    assert sim.state.step > case.numerics.reorder_interval
    times, roots = np.array(times), np.array(roots)
    reached = []
    for i in range(roots.shape[1]):
        k = int(np.argmax(roots[:, i] >= 1.0))
        slope = (roots[k - 1, i] - roots[k - 2, i]) / (times[k - 1] - times[k - 2])
        reached.append(times[k - 1] + (1.0 - roots[k - 1, i]) / slope)
    return np.array(reached), eps, solid, sim


def test_patch_reaches_full_damage_in_the_grady_kipp_time():
    reached, eps, _, _ = _time_to_full_damage("grady_kipp")
    expected = 1.0 / _grady_kipp_rate(eps)
    error = np.abs(reached / expected - 1.0)
    assert error.max() < 0.02, (expected, reached.min(), reached.max())


def test_patch_reaches_full_damage_in_h_over_n_flaws_c_g():
    reached, _, solid, sim = _time_to_full_damage("benz_asphaug")
    # in id order, as the extrapolation returns them
    number = solid["flaw_count"][np.argsort(solid["id"])]
    expected = sim.config.h / (number * C_G)
    error = np.abs(reached / expected - 1.0)
    assert error.max() < 0.02, error.max()
    # a particle with a single flaw takes R_s / c_g
    assert (number == 1).any()


# ---------------------------------------------------------------------------- effect


def _state(dev, rho, damage, epsilon=0.3):
    n, dim = dev.shape[0], dev.shape[1]
    out = (
        np.zeros(n),
        np.zeros((n, dim, dim)),
        np.zeros(n),
        np.zeros((n, dim, dim)),
        np.zeros((n, dim, dim)),
    )
    solid_state(
        tuple(range(dim)),
        np.asarray(rho, dtype=float),
        np.zeros(n, dtype=np.int64),
        dev,
        np.array([RHO0]),
        np.array([math.sqrt(K / RHO0)]),
        epsilon,
        np.broadcast_to(np.eye(dim), (n, dim, dim)).copy(),
        out,
        damage,
    )
    return out


@pytest.mark.parametrize("dim", [2, 3])
def test_fully_damaged_material_carries_pressure_in_compression_only(dim):
    rng = np.random.default_rng(dim)
    b = rng.normal(size=(dim, dim)) * 1e4
    s = b + b.T - np.trace(b + b.T) / dim * np.eye(dim)
    dev = np.stack([s, s, s, s])
    rho = RHO0 * np.array([1.0 - 1e-3, 1.0 + 1e-3, 1.0 - 1e-3, 1.0 + 1e-3])
    damage = np.array([1.0, 1.0, 0.5, 0.5])
    p, sigma, vm, _, art = _state(dev, rho, damage)
    p0 = K * (rho / RHO0 - 1.0)
    eye = np.eye(dim)
    # D = 1: no tension, no shear; compression kept
    assert p[0] == 0.0 and np.all(sigma[0] == 0.0) and vm[0] == 0.0
    assert np.all(art[0] == 0.0)
    assert p[1] == pytest.approx(p0[1], rel=1e-12)
    assert np.allclose(sigma[1], -p0[1] * eye, rtol=1e-12, atol=0.0)
    # D = 1/2: half the deviator, half the tension, all the compression
    assert np.allclose(sigma[2], 0.5 * s - 0.5 * p0[2] * eye, rtol=1e-12)
    assert np.allclose(sigma[3], 0.5 * s - p0[3] * eye, rtol=1e-12)
    # D = 0 is the undamaged state, bit for bit
    undamaged = _state(dev, rho, None)
    zero = _state(dev, rho, np.zeros(4))
    for a, z in zip(undamaged, zero, strict=True):
        assert np.array_equal(a, z)


def test_largest_principal_in_3d_against_numpy():
    rng = np.random.default_rng(5)
    for scale in (1.0, 1e6):
        for _ in range(200):
            b = rng.normal(size=(3, 3))
            a = scale * (b + b.T)
            got = largest_principal(a[0, 0], a[0, 1], a[0, 2], a[1, 1], a[1, 2], a[2, 2], True)
            assert got == pytest.approx(np.linalg.eigvalsh(a).max(), rel=1e-10, abs=1e-12 * scale)
    assert largest_principal(1.0, 0.0, 0.0, -2.0, 0.0, 3.0, True) == 3.0
    assert largest_principal(-5.0, 0.0, 0.0, -5.0, 0.0, -5.0, True) == -5.0


def test_elastic_energy_of_damaged_particles():
    """physics/solid.elastic_energy with damage: (1 - D) of the deviatoric energy, and
    of the volumetric one in tension only (strain equivalence), against hand numbers."""
    mats = NS(
        shear_modulus=np.array([G]),
        bulk_modulus=np.array([K]),
        sound_speed=np.array([math.sqrt(K / RHO0)]),
        rho0=np.array([RHO0]),
    )
    s = np.zeros((3, 2, 2))
    s[:, 0, 1] = s[:, 1, 0] = 1.0e4  # S : S = 2e8, S_zz = 0
    rho = RHO0 * np.array([1.001, 0.999, 0.999])  # compressed, stretched, stretched
    solid = {
        "deviatoric_stress": s,
        "material": np.zeros(3, dtype=np.int64),
        "mass": rho * 1.0e-6,  # V = 1e-6 m^3 each
        "rho": rho,
        "damage": np.array([1.0, 1.0, 0.25]),
    }
    p2 = (K * 0.001) ** 2
    dev = 2.0e8 / (4.0 * G)
    expected = 1.0e-6 * (p2 / (2.0 * K) + 0.75 * (dev + p2 / (2.0 * K)))
    assert elastic_energy(solid, mats, 2) == pytest.approx(expected, rel=1e-12)
    undamaged = dict(solid, damage=np.zeros(3))
    assert elastic_energy(undamaged, mats, 2) == pytest.approx(
        3.0e-6 * (dev + p2 / (2.0 * K)), rel=1e-12
    )
