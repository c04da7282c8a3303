"""Heat: the energy equation in enthalpy form, with latent heat and thermal walls.

Enthalpy per unit mass (Cleary's SPH, seed presentation; Cleary, Ha, Alguine & Nguyen,
Appl. Math. Model. 26 (2002) 171 for die casting)

    H(T) = int_0^T c(T') dT' + L (1 - f_s(T))          [J/kg]

with c the specific heat [J/kg/K] (a number, or a table of T), L the latent heat and
f_s the solid fraction (linear between solidus and liquidus, or a table; 1 below the
solidus, 0 above the liquidus). H is the integrated field; T and f_s follow from H by
inverting H(T), which is strictly increasing since c > 0. Each material's H(T) is a
piecewise-linear table (``EnthalpyTable``) with knots at the solidus, the liquidus
and every table row (subdivided where c varies), so the inversion is exact for
constant c with a linear f_s; beyond the ends it continues with slope c.

Conduction (Cleary & Monaghan, JCP 148 (1999) 227): for particle a and neighbours b,

    dH_a/dt = sum_b (m_b / (rho_a rho_b)) 4 k_a k_b / (k_a + k_b) (T_a - T_b)
              r_ab . grad_a W_ab / (r_ab^2 + eta^2)

The harmonic mean keeps the heat flux continuous across a jump in conductivity; with
equal k it is 2k and the sum is (k / rho) laplacian T (Brookshaw 1985: the second
moment of the kernel, see physics/fluid.py). The pair term is antisymmetric, so
sum m H is conserved to round-off in a closed adiabatic box.

Thermal walls (case key ``thermal`` of a wall body), one kind per wall particle:

``adiabatic`` (default): no heat through the wall.

``held`` at T_w: the wall particle takes the temperature Morris' extrapolation gives
it across the wall surface (as for the no-slip velocity, physics/boundary.py),
T_a - T_k = beta (T_a - T_w) with beta = 1 + d_k / max(d_a, r0 / 2), and the
conductivity of the fluid particle, so a linear profile continues through the surface
and the wall holds T_w at the surface itself, not half a spacing behind it.

``heat_transfer`` with coefficient h_c to T_w: a surface flux q = h_c (T_a - T_w)
[W/m^2] spread over the fluid near the wall by the kernel's surface delta,

    dH_a/dt = -(2 / rho_a) h_c (T_a - T_w) S_a,
    S_a = -sum_k V_k (r_ak . n_k) F_ak  ~  W_1(s_a),

where W_1 is the kernel integrated over the wall plane, which integrates to 1/2 over
the fluid side (hence the 2), so the fluid loses h_c int (T - T_w) dA.

``conducting``: the wall particles are a die of their own conductivity, specific heat
and density (no phase change), H_k = c_k T_k; they exchange heat with the fluid and
with each other by the conduction sum above, and heat up. The die's far side is
adiabatic.

Frozen particles: with ``phase_change.rigid_above``, a fluid particle whose solid
fraction exceeds it stops moving (velocity and acceleration zero); it still conducts,
carries pressure like a dynamic wall particle and counts no more in the CFL.

The conductivity may be a table of T (``ConductivityTable``; a phase's own k, as in the
two-phase Neumann problem): each particle's k is then set from its T before the pair
passes, together with its Kirchhoff potential (Kirchhoff's transformation; Carslaw &
Jaeger, Conduction of Heat in Solids, 2nd ed., Oxford 1959)

    phi(T) = int_{T_0}^T k(T') dT'   [W/m],   so   k grad T = grad phi,
                                             div (k grad T) = laplacian phi,

and two particles of one such material exchange Brookshaw's Laplacian of phi,

    dH_a/dt <- sum_b (m_b / (rho_a rho_b)) 2 (phi_a - phi_b) r_ab . grad_a W_ab / (r_ab^2 + eta^2).

("Kirchhoff pairs"). That is the form above with the pair conductivity
k_ab = (phi_a - phi_b) / (T_a - T_b), the mean of k(T) over [T_b, T_a]: the exact
conductance of steady one-dimensional conduction between two points at T_a and T_b for
any k(T). The harmonic mean is exact instead for a jump in k halfway between the
particles, each particle's own k on its side; inside one material at a phase front
that is wrong. The freezing particle sits in its mushy range, where its k lies between
the phases', and the harmonic mean with its solid neighbour throttles the path of the
latent heat through the solid (at f_s = 0 for ice/water, 2 k_s k_l / (k_s + k_l) =
0.40 k_s), although that heat crosses solid only: phi_a - phi_b spans the solid's range
of T, so the Kirchhoff pair conducts with k_s there. Measured on the two-phase Neumann
problem (tests/validation/heat/neumann.yaml, ice/water, k_s / k_l = 4): lambda 9.7 %
short with the harmonic mean, 2.5 % short with phi at dx = 0.01 (2.2 % at 0.005),
the error of the same case with one k and c for both phases (2.3 %).
Pairs of two materials keep the harmonic mean (their potentials have different
origins, and k may jump at their contact). A held wall extrapolates phi as it does T,
phi_a - phi_k = beta (phi_a - phi(T_w)) with phi of the fluid particle's material, so
it exchanges 2 beta (phi_a - phi(T_w)) in place of 2 k_a beta (T_a - T_w): a cold wall
against liquid then conducts with the k of the range T_w .. T_a, not the liquid's.
For a constant k, phi = k T and the forms agree; phi is only computed (and passed to
the fluid pass) when some material's k varies.

Step limit: dt <= h^2 / (6 alpha_max), alpha = k / (rho c) (the form of the viscous
limit, physics/timestep.py); the latent heat only makes the effective c larger.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sphcli.physics.boundary import wall_side
from sphcli.physics.kernels import kernel_wf
from sphcli.physics.module import FieldSpec, PhysicsModule
from sphcli.physics.pairs import cell_coords, neighbour_row

ADIABATIC = 0
HELD = 1
HEAT_TRANSFER = 2
CONDUCTING = 3
WALL_KINDS = {
    "adiabatic": ADIABATIC,
    "held": HELD,
    "heat_transfer": HEAT_TRANSFER,
    "conducting": CONDUCTING,
}

#: subdivisions of each table interval where c varies (H is quadratic there)
_SUBDIVISIONS = 16


@dataclass
class EnthalpyTable:
    """H(T) and f_s(T) of every material as flattened piecewise-linear tables: the
    knots of material m are ``T[offsets[m]:offsets[m + 1]]``; ``c_lo``/``c_hi`` the
    specific heat below the first and above the last knot [J/kg/K]."""

    offsets: np.ndarray
    T: np.ndarray
    H: np.ndarray
    fs: np.ndarray
    c_lo: np.ndarray
    c_hi: np.ndarray

    def enthalpy(self, material: int, temperature) -> np.ndarray:
        """H [J/kg] of ``material`` at ``temperature`` [K] (numpy, for set-up)."""
        sl = slice(self.offsets[material], self.offsets[material + 1])
        T, H = self.T[sl], self.H[sl]
        t = np.asarray(temperature, dtype=float)
        out = np.interp(t, T, H)
        out = np.where(t < T[0], H[0] + self.c_lo[material] * (t - T[0]), out)
        return np.where(t > T[-1], H[-1] + self.c_hi[material] * (t - T[-1]), out)


def material_enthalpy(
    specific_heat,
    latent_heat: float,
    solidus: float | None,
    liquidus: float | None,
    solid_fraction=None,
    span: tuple[float, float] = (1.0, 5000.0),
):
    """Knots (T, H, f_s) and end slopes of one material's H(T) (module docstring).

    ``specific_heat``: a number, or (T, c) arrays (linear between rows, constant beyond);
    ``solid_fraction``: None for linear between ``solidus`` and ``liquidus``, or (T, f_s)
    arrays; ``span``: the temperatures [K] the table must cover (beyond it H continues
    linearly, exact where c is constant there).
    """
    if np.isscalar(specific_heat):
        c_T = np.array([span[0], span[1]])
        c_v = np.array([float(specific_heat)] * 2)
    else:
        c_T, c_v = (np.asarray(a, dtype=float) for a in specific_heat)
    knots = {span[0], span[1], *c_T.tolist()}
    if solidus is not None:
        knots |= {solidus, liquidus}
    if solid_fraction is not None:
        fs_T, fs_v = (np.asarray(a, dtype=float) for a in solid_fraction)
        knots |= set(fs_T.tolist())
    base = np.array(sorted(knots))
    varying = not np.isscalar(specific_heat)
    if varying:
        fine = [
            np.linspace(a, b, _SUBDIVISIONS + 1)[:-1]
            for a, b in zip(base[:-1], base[1:], strict=True)
        ]
        T = np.concatenate([*fine, base[-1:]])
    else:
        T = base
    c = np.interp(T, c_T, c_v)
    # sensible part: c held at its first value below the first knot, trapezoids after
    sensible = np.concatenate(
        [[c[0] * T[0]], c[0] * T[0] + np.cumsum(0.5 * (c[1:] + c[:-1]) * np.diff(T))]
    )
    if solidus is None:
        fs = np.zeros_like(T)
    elif solid_fraction is None:
        fs = np.clip((liquidus - T) / (liquidus - solidus), 0.0, 1.0)
    else:
        fs = np.interp(T, fs_T, fs_v)
    H = sensible + latent_heat * (1.0 - fs)
    return T, H, fs, float(c[0]), float(c[-1])


def build_enthalpy_table(materials: list[tuple]) -> EnthalpyTable:
    """One ``EnthalpyTable`` from the ``material_enthalpy`` results of every material
    (a material without heat passes None and gets a placeholder row)."""
    Ts, Hs, fss, lo, hi, offsets = [], [], [], [], [], [0]
    for entry in materials:
        T, H, fs, c_lo, c_hi = (
            entry
            if entry is not None
            else (np.array([0.0, 1.0]), np.array([0.0, 1.0]), np.zeros(2), 1.0, 1.0)
        )
        Ts.append(T)
        Hs.append(H)
        fss.append(fs)
        lo.append(c_lo)
        hi.append(c_hi)
        offsets.append(offsets[-1] + len(T))
    return EnthalpyTable(
        np.array(offsets, dtype=np.int64),
        np.concatenate(Ts),
        np.concatenate(Hs),
        np.concatenate(fss),
        np.array(lo),
        np.array(hi),
    )


@njit(cache=True, inline="always")
def bracket(x, lo, hi, value):
    """The index k in [lo, hi) with x[k] <= value < x[k + 1], by bisection of the
    increasing ``x``; requires x[lo] < value < x[hi]."""
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if x[mid] <= value:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, inline="always")
def conductivity_and_potential(offsets, Tk, kk, pk, m, t):
    """(k, phi) of material ``m`` at ``t`` [K] from the table (offsets, T, k, phi at the
    knots) of ``ConductivityTable``: k linear between rows and held beyond the ends,
    phi = int k dT its exact integral (quadratic within a row interval, linear beyond
    the ends). The table travels as four arrays: a tuple handed to a function inside
    ``prange`` does not compile (numba 0.68)."""
    lo = offsets[m]
    hi = offsets[m + 1] - 1
    if t <= Tk[lo]:
        return kk[lo], pk[lo] + kk[lo] * (t - Tk[lo])
    if t >= Tk[hi]:
        return kk[hi], pk[hi] + kk[hi] * (t - Tk[hi])
    lo = bracket(Tk, lo, hi, t)
    d = t - Tk[lo]
    slope = (kk[lo + 1] - kk[lo]) / (Tk[lo + 1] - Tk[lo])
    return kk[lo] + d * slope, pk[lo] + d * (kk[lo] + 0.5 * d * slope)


@njit(parallel=True, cache=True)
def temperature_from_enthalpy(H, material, table, T_out, fs_out):
    """T and f_s of every particle from its H by inverting the material's H(T) table
    (binary search, linear within a segment, slope c beyond the ends).
    ``table`` = (offsets, T knots, H knots, f_s knots, c_lo, c_hi)."""
    offsets, Tk, Hk, fsk, c_lo, c_hi = table
    for i in prange(H.shape[0]):
        m = material[i]
        lo = offsets[m]
        hi = offsets[m + 1] - 1
        h = H[i]
        if h <= Hk[lo]:
            T_out[i] = Tk[lo] + (h - Hk[lo]) / c_lo[m]
            fs_out[i] = fsk[lo]
            continue
        if h >= Hk[hi]:
            T_out[i] = Tk[hi] + (h - Hk[hi]) / c_hi[m]
            fs_out[i] = fsk[hi]
            continue
        lo = bracket(Hk, lo, hi, h)
        hi = lo + 1
        t = (h - Hk[lo]) / (Hk[hi] - Hk[lo])
        T_out[i] = Tk[lo] + t * (Tk[hi] - Tk[lo])
        fs_out[i] = fsk[lo] + t * (fsk[hi] - fsk[lo])


@njit(parallel=True, cache=True)
def wall_temperature_from_enthalpy(H, kind, heat_capacity, held_temperature, T_out):
    """Wall temperatures: T = H / c for conducting particles, T_w for held and
    heat-transfer ones (adiabatic ones keep T_w too; it enters nothing)."""
    for k in prange(H.shape[0]):
        if kind[k] == CONDUCTING:
            T_out[k] = H[k] / heat_capacity[k]
        else:
            T_out[k] = held_temperature[k]


@njit(parallel=True, fastmath=True, cache=True)
def conduction(axes, a, b, cells, grid, kern, eta2, same, accumulate, dH):
    """Cleary-Monaghan conduction into set a from set b (module docstring).

    ``a`` = (x, rho, T, k) of the gathering set, ``b`` = (x, mass, rho, T, k);
    ``cells`` = (cell_of of a, cell_start and cell_order of b); ``same``: a and b are
    one set (the self pair is skipped). Writes dH_a/dt into ``dH`` [W/kg], or adds to
    it when ``accumulate``. A particle with k = 0 exchanges nothing."""
    xa, rhoa, Ta, ka = a
    xb, mb, rhob, Tb, kb = b
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for i in prange(xa.shape[0]):
        total = 0.0
        ki = ka[i]
        if ki > 0.0:
            cx, cy, cz = cell_coords(cell_of[i], ncell)
            Ti = Ta[i]
            for row in range(offsets.shape[0]):
                ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                    row, cx, cy, cz, grid, cell_start
                )
                if not ok:
                    continue
                for part in range(2):
                    lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                    for slot in range(lo, hi):
                        j = cell_order[slot]
                        if same and j == i:
                            continue
                        kj = kb[j]
                        if kj <= 0.0:
                            continue
                        rx = xa[i, 0] - xb[j, 0] + sx
                        ry = xa[i, 1] - xb[j, 1] + sy
                        rz = (xa[i, 2] - xb[j, 2] + sz) if three else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        if r2 >= support2:
                            continue
                        _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                        kab = 4.0 * ki * kj / (ki + kj)
                        total += mb[j] / rhob[j] * kab * (Ti - Tb[j]) * f * r2 / (r2 + eta2)
            total /= rhoa[i]
        if accumulate:
            dH[i] += total
        else:
            dH[i] = total


@njit(parallel=True, fastmath=True, cache=True)
def fluid_wall_heat(axes, fluid, wall, cells, grid, kern, eta2, r0, kirchhoff, dH, lost):
    """Heat from held and heat-transfer wall particles into the fluid (module
    docstring); adds into ``dH`` [W/kg] and writes into ``lost`` (one entry per ``near``
    particle) the power each loses to the walls, m_a (-dH_a/dt from walls) [W].
    Conducting walls are not seen here (``conduction`` between the sets handles them).

    ``fluid`` = (x, mass, rho, T, k); ``wall`` = (x, mass, rho, kind, T_w, h_c, normal,
    depth, back); ``cells`` = (cell_start, cell_order of the walls, the ``near`` fluid
    indices, cell_of of the fluid); ``kirchhoff``: None, or (material, phi of the fluid,
    and the four arrays of ``ConductivityTable.as_tuple``, flat: a nested tuple does not
    compile in ``prange``) when k varies with T: a held wall then exchanges
    2 beta (phi_a - phi(T_w)) in place of 2 k_a beta (T_a - T_w) (module docstring)."""
    x, mass, rho, T, k = fluid
    if kirchhoff is not None:
        kmat, kphi, k_off, k_T, k_k, k_phi = kirchhoff
    xw, massw, rhow, kind, Tw, hc, normal, depth, back = wall
    wcell_start, wcell_order, near, cell_of = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for slot_a in prange(near.shape[0]):
        i = near[slot_a]
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        Ti = T[i]
        ki = k[i]
        total = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, wcell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    j = wcell_order[slot]
                    kind_j = kind[j]
                    if kind_j != HELD and kind_j != HEAT_TRANSFER:
                        continue
                    rx = x[i, 0] - xw[j, 0] + sx
                    ry = x[i, 1] - xw[j, 1] + sy
                    rz = (x[i, 2] - xw[j, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    nz = normal[j, 2] if three else 0.0
                    proj = rx * normal[j, 0] + ry * normal[j, 1] + rz * nz
                    side, depth_j = wall_side(proj, depth[j], back[j])
                    vol = massw[j] / rhow[j]
                    if kind_j == HELD:
                        dist = side * proj - depth_j
                        beta = 1.0 + depth_j / max(dist, 0.5 * r0)
                        if kirchhoff is not None:
                            _, phi_w = conductivity_and_potential(
                                k_off, k_T, k_k, k_phi, kmat[i], Tw[j]
                            )
                            drop = kphi[i] - phi_w
                        else:
                            drop = ki * (Ti - Tw[j])
                        total += vol * 2.0 * beta * drop * f * r2 / (r2 + eta2)
                    else:
                        # -(2 / rho_a) h_c (T_a - T_w) S_a, S_a = -sum_k V_k (r_ak . n_k) F_ak
                        total += 2.0 * hc[j] * (Ti - Tw[j]) * vol * side * proj * f
        dH[i] += total / rho[i]
        lost[slot_a] = -mass[i] * total / rho[i]


@njit(parallel=True, cache=True)
def freeze(fs, material, rigid_above, v, acc):
    """Particles whose solid fraction exceeds their material's ``rigid_above`` stop:
    velocity and acceleration zero."""
    n, dim = v.shape
    for i in prange(n):
        if fs[i] > rigid_above[material[i]]:
            for d in range(dim):
                v[i, d] = 0.0
                acc[i, d] = 0.0


#: the fields of heat, by particle set (``thermal_density``, ``heat_capacity``:
#: the die's rho and c; ``held_temperature``: T_w of held and heat-transfer walls)
HEAT_FIELDS = {
    "fluid": (
        FieldSpec("enthalpy", unit="J/kg", rate="denthalpy"),
        FieldSpec("denthalpy", unit="W/kg"),
        FieldSpec("temperature", unit="K"),
        FieldSpec("solid_fraction"),
        FieldSpec("conductivity", unit="W/m/K"),
        FieldSpec("kirchhoff", unit="W/m"),
    ),
    "wall": (
        FieldSpec("enthalpy", unit="J/kg", rate="denthalpy"),
        FieldSpec("denthalpy", unit="W/kg"),
        FieldSpec("temperature", unit="K"),
        FieldSpec("conductivity", unit="W/m/K"),
        FieldSpec("heat_capacity", unit="J/kg/K"),
        FieldSpec("thermal_density", unit="kg/m^3"),
        FieldSpec("held_temperature", unit="K"),
        FieldSpec("heat_transfer", unit="W/m^2/K"),
        FieldSpec("thermal_kind", dtype=np.int64),
    ),
}


@dataclass
class ConductivityTable:
    """k(T) of every material, flattened like ``EnthalpyTable`` (linear between rows,
    held beyond the ends; two equal rows for a constant k, k = 0 without heat);
    ``varies``: some material's k changes with T.

    ``phi`` holds the Kirchhoff potential at the knots, phi(T) = int_{T_0}^T k(T') dT'
    [W/m] from each material's first knot T_0 (trapezoids, exact for the linear k);
    beyond the ends it continues with slope k (module docstring, "Kirchhoff pairs")."""

    offsets: np.ndarray
    T: np.ndarray
    k: np.ndarray
    varies: bool
    phi: np.ndarray

    @classmethod
    def build(cls, rows: list) -> "ConductivityTable":
        """From one entry per material: a number, or (T, k) arrays."""
        Ts, ks, phis, offsets = [], [], [], [0]
        varies = False
        for row in rows:
            if np.isscalar(row):
                T, k = np.array([0.0, 1.0]), np.array([float(row)] * 2)
            else:
                T, k = (np.asarray(a, dtype=float) for a in row)
                varies = varies or bool(np.ptp(k) > 0.0)
            Ts.append(T)
            ks.append(k)
            phis.append(np.concatenate([[0.0], np.cumsum(0.5 * (k[1:] + k[:-1]) * np.diff(T))]))
            offsets.append(offsets[-1] + len(T))
        return cls(
            np.array(offsets, dtype=np.int64),
            np.concatenate(Ts),
            np.concatenate(ks),
            varies,
            np.concatenate(phis),
        )

    def at(self, material: int, temperature) -> np.ndarray:
        """k [W/m/K] of ``material`` at ``temperature`` [K] (numpy, for set-up)."""
        sl = slice(self.offsets[material], self.offsets[material + 1])
        return np.interp(np.asarray(temperature, dtype=float), self.T[sl], self.k[sl])

    def potential(self, material: int, temperature) -> np.ndarray:
        """The Kirchhoff potential phi [W/m] of ``material`` at ``temperature`` [K]
        (numpy, for set-up and tests; ``conductivity_from_temperature`` in the loop)."""
        sl = slice(self.offsets[material], self.offsets[material + 1])
        T, k, phi = self.T[sl], self.k[sl], self.phi[sl]
        t = np.asarray(temperature, dtype=float)
        lo = np.clip(np.searchsorted(T, t, side="right") - 1, 0, len(T) - 2)
        d = np.clip(t, T[0], T[-1]) - T[lo]
        slope = (k[lo + 1] - k[lo]) / (T[lo + 1] - T[lo])
        inside = phi[lo] + k[lo] * d + 0.5 * slope * d * d
        return (
            inside
            + np.where(t < T[0], k[0] * (t - T[0]), 0.0)
            + np.where(t > T[-1], k[-1] * (t - T[-1]), 0.0)
        )

    def as_tuple(self):
        return (self.offsets, self.T, self.k, self.phi)


@njit(parallel=True, cache=True)
def conductivity_from_temperature(T, material, table, k_out, phi_out):
    """k and the Kirchhoff potential phi of every particle from its material's k(T)
    table (``conductivity_and_potential``)."""
    offsets, Tk, kk, pk = table
    for i in prange(T.shape[0]):
        k, phi = conductivity_and_potential(offsets, Tk, kk, pk, material[i], T[i])
        k_out[i] = k
        phi_out[i] = phi


@dataclass
class HeatConfig:
    """The resolved heat settings: enthalpy tables and conductivities k(T) per material
    (rows of the material table; k = 0 for materials without heat), ``rigid_above``
    per material (> 1: never frozen), and the largest diffusivity [m^2/s]."""

    table: EnthalpyTable
    conductivity: ConductivityTable
    rigid_above: np.ndarray
    alpha_max: float

    @property
    def freezing(self) -> bool:
        """Whether any material freezes (``rigid_above`` <= 1)."""
        return bool(np.any(self.rigid_above <= 1.0))

    def frozen(self, solid_fraction: np.ndarray, material: np.ndarray) -> np.ndarray:
        """Which particles ``freeze`` holds: solid fraction above their material's
        ``rigid_above``."""
        return solid_fraction > self.rigid_above[material]

    def table_tuple(self):
        t = self.table
        return (t.offsets, t.T, t.H, t.fs, t.c_lo, t.c_hi)


class HeatModule(PhysicsModule):
    """Heat on the seam (physics/module.py): T and f_s from H before the pair passes,
    conduction fluid-wall (held, heat-transfer and conducting walls) and within
    conducting dies, frozen particles, and the diffusion step limit. The fluid-fluid
    conduction term runs fused in the fluid pass (``fluid_fluid_rates``: it shares its
    neighbour loop; as a pass of its own it cost 40 % of a step), which overwrites
    dH/dt before this module's rates add the wall terms. Counts
    ``heat_into_walls`` [J], the heat the fluid has given to the walls."""

    name = "heat"

    def __init__(self, heat: HeatConfig, config, state):
        self.heat = heat
        wall = state.wall
        self.conducting = "thermal_kind" in wall and bool(
            np.any(wall["thermal_kind"] == CONDUCTING)
        )
        #: held or heat-transfer wall particles exist (fluid_wall_heat)
        self.wall_terms = "thermal_kind" in wall and bool(
            np.any((wall["thermal_kind"] == HELD) | (wall["thermal_kind"] == HEAT_TRANSFER))
        )
        self.freezing = heat.freezing
        self._table = heat.table_tuple()
        self._conductivity = heat.conductivity.as_tuple()
        self._power = 0.0
        state.counters.setdefault("heat_into_walls", 0.0)

    def fields(self):
        return HEAT_FIELDS

    def _kirchhoff(self, fluid):
        """``fluid_wall_heat``'s (material, phi, the table's four arrays), or None when no
        k varies."""
        if not self.heat.conductivity.varies:
            return None
        return (fluid["material"], fluid["kirchhoff"], *self._conductivity)

    def integrated(self):
        out = (("fluid", "enthalpy", "denthalpy"),)
        if self.conducting:
            out += (("wall", "enthalpy", "denthalpy"),)
        return out

    def prepare(self, sim, time):
        fluid = sim.state.fluid
        temperature_from_enthalpy(
            fluid["enthalpy"],
            fluid["material"],
            self._table,
            fluid["temperature"],
            fluid["solid_fraction"],
        )
        if self.heat.conductivity.varies:
            conductivity_from_temperature(
                fluid["temperature"],
                fluid["material"],
                self._conductivity,
                fluid["conductivity"],
                fluid["kirchhoff"],
            )
        if self.conducting:
            wall = sim.state.wall
            wall_temperature_from_enthalpy(
                wall["enthalpy"],
                wall["thermal_kind"],
                wall["heat_capacity"],
                wall["held_temperature"],
                wall["temperature"],
            )

    def rates(self, sim, time):
        cfg = sim.config
        fluid = sim.state.fluid
        wall = sim.state.wall
        fc = sim.fluid_cells
        f_gather = (fluid["x"], fluid["rho"], fluid["temperature"], fluid["conductivity"])
        f_source = (
            fluid["x"],
            fluid["mass"],
            fluid["rho"],
            fluid["temperature"],
            fluid["conductivity"],
        )
        # fluid-fluid conduction ran in the fluid pass (physics/fluid.py, fused)
        self._power = 0.0
        if self.wall_terms and len(fluid):
            wc = sim.wall_cells
            near = sim.fluid_near_walls
            lost = np.empty(len(near))
            fluid_wall_heat(
                sim.axes,
                (
                    fluid["x"],
                    fluid["mass"],
                    fluid["rho"],
                    fluid["temperature"],
                    fluid["conductivity"],
                ),
                (
                    wall["x"],
                    wall["mass"],
                    wall["rho"],
                    wall["thermal_kind"],
                    wall["held_temperature"],
                    wall["heat_transfer"],
                    wall["normal"],
                    wall["depth"],
                    wall["back"],
                ),
                (wc.cell_start, wc.cell_order, near, fc.cell_of),
                sim.grid_tuple,
                cfg.kern,
                cfg.eta2,
                0.5 * cfg.spacing,
                self._kirchhoff(fluid),
                fluid["denthalpy"],
                lost,
            )
            self._power = float(lost.sum())
        if self.conducting:
            wc = sim.wall_cells
            w_gather = (
                wall["x"],
                wall["thermal_density"],
                wall["temperature"],
                wall["conductivity"],
            )
            w_source = (
                wall["x"],
                wall["mass"],
                wall["rho"],
                wall["temperature"],
                wall["conductivity"],
            )
            # the die's volume per particle is mass / rho of the wall set (dx^d)
            before = float(np.dot(fluid["mass"], fluid["denthalpy"]))
            conduction(
                sim.axes,
                f_gather,
                w_source,
                (fc.cell_of, wc.cell_start, wc.cell_order),
                sim.grid_tuple,
                cfg.kern,
                cfg.eta2,
                False,
                True,
                fluid["denthalpy"],
            )
            self._power -= float(np.dot(fluid["mass"], fluid["denthalpy"])) - before
            conduction(
                sim.axes,
                w_gather,
                f_source,
                (wc.cell_of, fc.cell_start, fc.cell_order),
                sim.grid_tuple,
                cfg.kern,
                cfg.eta2,
                False,
                False,
                wall["denthalpy"],
            )
            conduction(
                sim.axes,
                w_gather,
                w_source,
                (wc.cell_of, wc.cell_start, wc.cell_order),
                sim.grid_tuple,
                cfg.kern,
                cfg.eta2,
                True,
                True,
                wall["denthalpy"],
            )
        if self.freezing:
            freeze(
                fluid["solid_fraction"],
                fluid["material"],
                self.heat.rigid_above,
                fluid["v"],
                fluid["acc"],
            )

    def finish(self, sim):
        st = sim.state
        st.counters["heat_into_walls"] += self._power * st.dt
        if self.freezing:
            fluid = st.fluid
            freeze(
                fluid["solid_fraction"],
                fluid["material"],
                self.heat.rigid_above,
                fluid["v"],
                fluid["acc"],
            )

    def dt_limit(self, sim):
        if self.heat.alpha_max <= 0.0:
            return math.inf
        h = sim.config.h
        return h * h / (6.0 * self.heat.alpha_max)
