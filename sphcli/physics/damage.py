"""Brittle tensile damage of solids: the seed's modified Grady-Kipp model with a Weibull
flaw distribution (Benz & Asphaug 1994), on the solid module (physics/solid.py).

Flaws (Benz & Asphaug, Icarus 107 (1994) 98, sec. 3; VALIDATION.md sec. 8). Each
damaged body of N particles and volume V = sum_a m_a / rho0 (2D: its area times 1 m,
so k keeps m^-3) gets N_f = floor(N ln N) flaws with the activation strains

    eps_j = (j / (k V))^(1/m),   j = 1 .. N_f,

so that the number of flaws activated below eps is the Weibull n(eps) = k V eps^m
exactly. Flaw j goes to a particle drawn uniformly by a numpy Generator seeded with
(``seed``, body index); the particles left without a flaw then get the next flaws
j = N_f + 1, ... in id order (the practice of miluphcuda and Spheral), so every
particle holds at least one. The thresholds live in ``state.extra["damage_flaws"]``,
grouped by particle and ascending within each; a particle holds its group's
``flaw_start`` and ``flaw_count``, which travel with it when the sets are reordered.
The draw is made once, when the module meets a state without flaws (a new run); a
checkpoint stores them, so a restart reads the same flaws back bit for bit (also after
particles have left the domain, which a fresh draw could not reproduce).

Local strain (Melosh, Ryan & Asphaug, JGR 97 (1992) 14735, the seed's closure):

    eps = sigma_max / (K + 4 G / 3)

with sigma_max the largest principal value of the undamaged stress sigma = -P I + S,
P = c0^2 (rho - rho0) (2D, plane strain: the largest in-plane principal value; 3D: the
largest eigenvalue in closed form, Smith, CACM 4 (1961) 168). n_act is the number of
the particle's flaws with eps_j < eps. Damage grows only while eps exceeds the
particle's weakest threshold eps_min (its first flaw), and never in compression.

Growth, per material (``growth``), of a root of D that the integrator advances:

``grady_kipp`` (the default): the seed's form of Grady & Kipp (Int. J. Rock Mech. Min.
Sci. 17 (1980) 147),

    d D^(1/3) / dt = ((m + 3) / 3) alpha^(1/3) eps^(m/3),
    alpha = 8 pi c_g^3 k / ((m + 1) (m + 2) (m + 3))      [alpha: s^-3]

``benz_asphaug``: per active flaw (Benz & Asphaug, Comput. Phys. Commun. 87 (1995) 253,
as in miluphcuda),

    d D^(1/d) / dt = n_act c_g / h,   D^(1/d) <= (n_act / n_flaws)^(1/d)

with h the smoothing length (R_s) and d the dimension. Both take the crack speed
c_g = ``crack_speed`` c_l, c_l = sqrt((K + 4 G / 3) / rho0) (default 0.4 c_l).
grady_kipp is the default because the seed's equations are the specification of the
physics (DESIGN.md); its rate depends on the strain itself, not only on the count of
activated flaws, and its D^(1/3) does not depend on the dimension.

After each step (``damage_update``) the root is capped (1, or the active-flaw cap) and
held at least at its value before the step, so D lies in [0, 1] and never decreases
(a crack does not heal when unloaded, nor does a pre-damaged band of ``initial.damage``
lose damage to the cap); D = root^3 (grady_kipp) or root^d (benz_asphaug).

Effect (physics/solid.solid_state, which takes ``damage``): the stress that enters the
momentum equation is sigma_D = -P_D I + (1 - D) S with P_D = P in compression (P >= 0)
and (1 - D) P in tension, so a fully damaged particle carries pressure in compression
only; the artificial stress and the momentum terms follow from sigma_D. The D that
acts in a step is the one of its start (it changes in ``finish`` only).

Time step: none of its own (``dt_limit`` is inf). The root grows by at most
n_act c_g dt / h per step, which the cap absorbs, and the growth does not feed back
into the elastic wave speed that sets the solid's step.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sphcli.physics.module import FieldSpec, PhysicsModule

#: growth laws by their code in ``DamageMaterials.growth`` (0: no damage)
GROWTH_LAWS = ("none", "grady_kipp", "benz_asphaug")
#: the key of the flaw thresholds in ``state.extra``
FLAWS_KEY = "damage_flaws"


@dataclass
class DamageMaterials:
    """Per-material constants of the damage model, indexed by the particle's
    ``material`` id (every material has a row; growth 0: no damage)."""

    growth: np.ndarray  # index into GROWTH_LAWS (int64)
    weibull_k: np.ndarray  # k [m^-3]
    weibull_m: np.ndarray  # m [-]
    crack_speed: np.ndarray  # c_g [m/s]
    modulus: np.ndarray  # K + 4 G / 3 [Pa], the closure's longitudinal modulus
    seed: np.ndarray  # seed of the flaw draw (int64)

    @property
    def grady_kipp_rate(self) -> tuple[np.ndarray, np.ndarray]:
        """(A, m / 3) of d D^(1/3)/dt = A eps^(m/3), A = ((m + 3) / 3) alpha^(1/3) [1/s]."""
        m = self.weibull_m
        safe = np.where(m > 0.0, m, 1.0)
        alpha = 8.0 * math.pi * self.crack_speed**3 * self.weibull_k
        alpha = alpha / ((safe + 1.0) * (safe + 2.0) * (safe + 3.0))
        return (safe + 3.0) / 3.0 * np.cbrt(alpha), safe / 3.0


def damage_exponent(growth: int, dim: int) -> int:
    """e of the integrated root D^(1/e): 3 for grady_kipp (the seed's D^(1/3)), d for
    benz_asphaug."""
    return 3 if GROWTH_LAWS[growth] == "grady_kipp" else dim


def draw_flaws(
    count: int, volume: float, k: float, m: float, seed: int, body: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The flaws of one body of ``count`` particles (in id order) and ``volume`` [m^3]
    (module docstring): (start, number) of each particle's group in the thresholds, and
    the thresholds eps_j = (j / (k V))^(1/m), grouped by particle, ascending in each."""
    n_f = int(math.floor(count * math.log(count)))
    rng = np.random.default_rng([int(seed), int(body)])
    owners = rng.integers(0, count, size=n_f)
    empty = np.flatnonzero(np.bincount(owners, minlength=count) == 0)
    owners = np.concatenate([owners, empty])
    j = np.arange(1, len(owners) + 1, dtype=np.float64)
    thresholds = (j / (k * volume)) ** (1.0 / m)
    order = np.argsort(owners, kind="stable")
    number = np.bincount(owners, minlength=count).astype(np.int64)
    start = np.concatenate([[0], np.cumsum(number)[:-1]]).astype(np.int64)
    return start, number, np.ascontiguousarray(thresholds[order])


# ---------------------------------------------------------------------------- kernels


@njit(cache=True, inline="always")
def largest_principal(a00, a01, a02, a11, a12, a22, three):
    """The largest eigenvalue of the symmetric stress (a00, a01, a02, a11, a12, a22);
    in 2D of its in-plane part. 3D in closed form (Smith 1961): with q = tr/3,
    p = sqrt(|A - q I|^2 / 6) and r = det((A - q I) / p) / 2, it is
    q + 2 p cos(acos(r) / 3)."""
    if not three:
        mean = 0.5 * (a00 + a11)
        return mean + math.sqrt(0.25 * (a00 - a11) * (a00 - a11) + a01 * a01)
    off = a01 * a01 + a02 * a02 + a12 * a12
    if off == 0.0:
        return max(a00, a11, a22)
    q = (a00 + a11 + a22) / 3.0
    b00 = a00 - q
    b11 = a11 - q
    b22 = a22 - q
    p = math.sqrt((b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) / 6.0)
    det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
    det += a02 * (a01 * a12 - b11 * a02)
    r = det / (2.0 * p * p * p)
    r = min(max(r, -1.0), 1.0)
    return q + 2.0 * p * math.cos(math.acos(r) / 3.0)


@njit(parallel=True, cache=True)
def damage_rates(axes, solid, flaws, mats, h, out):
    """The local strain eps = sigma_max / (K + 4 G / 3) of the undamaged stress, the
    active flaws n_act (eps_j < eps) and the rate of the root of D (module docstring):
    grady_kipp A eps^(m/3), benz_asphaug n_act c_g / h, both 0 unless eps > eps_min and
    D < 1; particles of materials without damage get 0.

    Tuples: ``solid`` = (rho, material, S, flaw_start, flaw_count, D); ``mats`` = (rho0,
    c0, growth, K + 4 G / 3, A, m / 3, c_g) per material; ``out`` = (local_strain,
    active_flaws, d root / dt)."""
    rho, material, dev, flaw_start, flaw_count, damage = solid
    rho0, c0, growth, modulus, gk_rate, gk_power, crack_speed = mats
    # indexed, not unpacked: numba 0.68.1's parfor drops the writes into arrays
    # unpacked from a tuple argument in some prange bodies (this one unpacked gave
    # all zeros; tests/unit/test_damage_growth.py catches it)
    strain = out[0]
    active = out[1]
    droot = out[2]
    three = len(axes) == 3
    for i in prange(rho.shape[0]):
        mi = material[i]
        law = growth[mi]
        if law == 0:
            strain[i] = 0.0
            active[i] = 0
            droot[i] = 0.0
            continue
        p = c0[mi] * c0[mi] * (rho[i] - rho0[mi])
        s02 = dev[i, 0, 2] if three else 0.0
        s12 = dev[i, 1, 2] if three else 0.0
        s22 = dev[i, 2, 2] if three else 0.0
        top = largest_principal(
            dev[i, 0, 0] - p, dev[i, 0, 1], s02, dev[i, 1, 1] - p, s12, s22 - p, three
        )
        eps = top / modulus[mi]
        strain[i] = eps
        first = flaw_start[i]
        n = flaw_count[i]
        n_act = 0
        while n_act < n and flaws[first + n_act] < eps:
            n_act += 1
        active[i] = n_act
        if n_act == 0 or damage[i] >= 1.0:
            droot[i] = 0.0
        elif law == 1:  # grady_kipp
            droot[i] = gk_rate[mi] * eps ** gk_power[mi]
        else:  # benz_asphaug
            droot[i] = n_act * crack_speed[mi] / h


@njit(parallel=True, cache=True)
def damage_update(axes, material, growth, counts, root, damage):
    """After a step: root <- max(min(root, cap), D^(1/e)) with cap 1 (grady_kipp) or
    (n_act / n_flaws)^(1/d) (benz_asphaug), then D = root^e (module docstring), in place.

    ``counts`` = (active_flaws, flaw_count)."""
    active = counts[0]
    number = counts[1]
    dim = len(axes)
    for i in prange(root.shape[0]):
        law = growth[material[i]]
        if law == 0:
            continue
        e = 3.0 if law == 1 else float(dim)
        cap = 1.0 if law == 1 else (active[i] / number[i]) ** (1.0 / e)
        r = min(root[i], cap, 1.0)
        r = max(r, damage[i] ** (1.0 / e))
        root[i] = r
        damage[i] = min(r**e, 1.0)


# ---------------------------------------------------------------------------- module

#: fields of the solid set (set-up gives ``damage`` and ``damage_root`` at t = 0)
DAMAGE_FIELDS = (
    FieldSpec("damage"),
    FieldSpec("damage_root", rate="ddamage_root"),
    FieldSpec("ddamage_root", unit="1/s"),
    FieldSpec("local_strain"),
    FieldSpec("active_flaws", dtype=np.int64),
    FieldSpec("flaw_count", dtype=np.int64),
    FieldSpec("flaw_start", dtype=np.int64),
)


class DamageModule(PhysicsModule):
    """Brittle damage of the solids on the seam (physics/module.py; equations in the
    module docstring): the flaws at the start of a run, the local strain and the rate of
    D^(1/e) in the pair stage, the cap and D after the step. Listed before the solid
    module, whose ``solid_state`` takes the ``damage`` field: its rates need only the
    density and S, and its update after the step then comes before the solid module's
    ``solid_state`` there, so the stress of a frame carries the step's D."""

    name = "damage"

    def __init__(self, materials: DamageMaterials, config, state):
        self.materials = materials
        self.solid = config.solid.materials
        self.h = config.h
        self.gk_rate, self.gk_power = materials.grady_kipp_rate
        solid = state.sets["solid"]
        for spec in DAMAGE_FIELDS:
            solid.add_field(spec)
        if FLAWS_KEY not in state.extra:
            state.extra[FLAWS_KEY] = self._draw(solid)

    def _draw(self, solid) -> np.ndarray:
        """Draw the flaws of every damaged body (``draw_flaws``) into ``flaw_start`` and
        ``flaw_count``; returns the thresholds of all bodies, body after body."""
        mats = self.materials
        damaged = mats.growth[solid["material"]] > 0
        parts = []
        offset = 0
        for body in np.unique(solid["body"][damaged]):
            sel = np.flatnonzero(damaged & (solid["body"] == body))
            sel = sel[np.argsort(solid["id"][sel], kind="stable")]
            mat = solid["material"][sel]
            volume = float(np.sum(solid["mass"][sel] / self.solid.rho0[mat]))
            m0 = int(mat[0])
            start, number, thresholds = draw_flaws(
                len(sel),
                volume,
                float(mats.weibull_k[m0]),
                float(mats.weibull_m[m0]),
                int(mats.seed[m0]),
                int(body),
            )
            solid["flaw_start"][sel] = offset + start
            solid["flaw_count"][sel] = number
            parts.append(thresholds)
            offset += len(thresholds)
        return np.concatenate(parts) if parts else np.zeros(0)

    def fields(self):
        return {"solid": DAMAGE_FIELDS}

    def integrated(self):
        return (("solid", "damage_root", "ddamage_root"),)

    def rates(self, sim, time):
        solid = sim.state.sets["solid"]
        mats = self.materials
        damage_rates(
            sim.axes,
            (
                solid["rho"],
                solid["material"],
                solid["deviatoric_stress"],
                solid["flaw_start"],
                solid["flaw_count"],
                solid["damage"],
            ),
            sim.state.extra[FLAWS_KEY],
            (
                self.solid.rho0,
                self.solid.sound_speed,
                mats.growth,
                mats.modulus,
                self.gk_rate,
                self.gk_power,
                mats.crack_speed,
            ),
            self.h,
            (solid["local_strain"], solid["active_flaws"], solid["ddamage_root"]),
        )

    def finish(self, sim):
        solid = sim.state.sets["solid"]
        damage_update(
            sim.axes,
            solid["material"],
            self.materials.growth,
            (solid["active_flaws"], solid["flaw_count"]),
            solid["damage_root"],
            solid["damage"],
        )


def damaged_fraction(solid, damaged_materials) -> float:
    """The damaged volume fraction sum_a V_a D_a / sum_a V_a, V_a = m_a / rho_a, over
    the given solid particles of the materials ``damaged_materials`` (ids); NaN when
    there are none."""
    sel = np.isin(solid["material"], list(damaged_materials))
    volume = solid["mass"][sel] / solid["rho"][sel]
    total = float(volume.sum())
    return float(volume @ solid["damage"][sel]) / total if total > 0.0 else math.nan
