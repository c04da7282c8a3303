"""Elastoplastic solids: the seed's SPH for solid stress (Gray, Monaghan & Swift 2001).

Solid particles are their own set (``solid``) and carry the deviatoric stress S. Per
particle (``solid_state``, before the pair pass and after each step):

    P_s = c0^2 (rho - rho0),   c0 = sqrt(K / rho0) by default     (seed; Gray et al.)
    sigma = -P_s I + S        (with damage D: -P_D I + (1 - D) S, physics/damage.py)

The solid-solid pass (``solid_solid_rates``) gathers, for each solid particle a,

continuity
    d rho_a / dt = sum_b m_b v_ab . grad_a W_ab
momentum (pairs of one body)
    d v_a / dt = g + sum_b m_b [ sigma_a B_a / rho_a^2 + sigma_b B_b / rho_b^2
                                 + (R_a + R_b) f_ab^n - Pi_ab I ] . grad_a W_ab
stress rate (the seed's Hooke law with the Jaumann terms)
    d S / dt = 2 G (eps_dot - tr(eps_dot) I / 3) + S Omega^T + Omega S
    eps_dot = (L + L^T) / 2,  Omega = (L - L^T) / 2,  L_kl = d v_k / d x_l

L is the SPH velocity gradient sum_b V_b (v_b - v_a)_k (grad_a W_ab)_l of the pairs of
one body, corrected by the kernel's own moment matrix, L <- L B_a with B_a = M_a^-1,
M_kl = sum_b V_b (x_b - x_a)_k (grad_a W_ab)_l (Randles & Libersky 1996; Bonet & Lok
1999), so it is exact for a linear velocity field on any particle arrangement: at a
free surface, where M loses a third of its weight, and in the interior, where with
h = 1.3 dx the plain sum reads a linear field 2.6 % low (a 5 % softer solid). Where M
is nearly singular (a particle with few neighbours) B is the identity. The momentum
sum takes the same correction in the symmetric form sigma_a B_a + sigma_b B_b (as in
SPHinXsys' solid dynamics), which still conserves linear momentum pair by pair; the
cantilever of tests/validation/solid at 5 particles across came out with a period 27 %
long with only L corrected, 22 % with the momentum sum corrected too. Each pass
renews B for the next one: the momentum terms T = sigma B / rho^2 are formed per
particle before the pass (``solid_state``) from the B of the last pass, which saves a
second neighbour pass (40 % of the solid step in 3D); B is part of the state, so a
restart continues it.

In 2D the body is in plane strain: eps_zz = 0, and S_zz = -(S_xx + S_yy) (S stays
traceless; the Jaumann terms have no zz part), so only the in-plane S is stored and
S_zz enters the equivalent stress.

Tensile instability: Monaghan's (2000) artificial stress (Gray et al. 2001 sec. 4),
R_a = -epsilon sum_i max(sigma_i, 0) / rho_a^2 n_i n_i^T over the principal stresses
sigma_i and directions n_i of sigma_a, weighted by f_ab = W(r_ab) / W(dx) to the
power n (epsilon = ``numerics.artificial_stress``, default 0.3, n = 4), less its mean
on the initial lattice: the pair weight is f_ab^n - kappa (``lattice_mean_weight``).
Monaghan's sum_b m_b (R_a + R_b) f_ab^n grad_a W_ab tends to kappa div R as dx -> 0
(f does not depend on the resolution), a fixed softening of every tensile stress
field by about kappa epsilon = 14 %: the cantilever's period came out 8.1 % long at
10 particles across and 5.0 % at 20 with it, against 3.6 % and 0.25 % for the elastic
operator alone. With kappa removed the term vanishes on smooth fields and keeps its
short-range repulsion (its derivative in r is Monaghan's): 4.5 % at 10 across, and
the plate is as stable as with Monaghan's form (without any artificial stress it is
not: +29 % and noise at 10 across). Pi_ab is
Monaghan's artificial viscosity -alpha c0 mu_ab / rho_ab for approaching pairs,
mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2) (``numerics.solid_artificial_viscosity``).

Plasticity (after the integrator, ``radial_return``): von Mises with linear isotropic
hardening H (seed). With J2 = S : S / 2 and the trial stress sigma_tr = sqrt(3 J2),
if sigma_tr > sigma_y = sigma_y0 + H eps_p:

    d eps_p = (sigma_tr - sigma_y) / (3 G + H),   S <- S (sigma_tr - 3 G d eps_p) / sigma_tr,
    eps_p <- eps_p + d eps_p

which puts the stress back on the hardened yield surface (sigma_tr - 3 G d eps_p =
sigma_y + H d eps_p). Perfectly plastic when H = 0.

Internal energy (``internal_energy`` u [J/kg], integrated like the density when the
case reads it, ``SolidConfig.energy``; zero at the start, where the solids are
unstressed): the work of the solid-solid pairs, so that the pairs conserve kinetic
plus internal energy, sum_a m_a (v_a . a_a + du_a / dt) = 0 in every rate evaluation.
A pair's acceleration is m_b (X_a + X_b + Y_ab) . grad_a W_ab, with X_a = T_a the
particle's own term and Y_ab = Y_ba the shared one (-Pi_ab I plus the artificial
stress f^n (R_a + R_b); for two bodies X = -max(P, 0) / rho^2 I and Y = -Pi_ab I), and

    du_a / dt = - sum_b m_b [ v_ab . (X_a grad_a W_ab) + v_ab . (Y_ab grad_a W_ab) / 2 ]

(the energy equation of Gray et al. 2001, split by pairs; for a pressure alone it is
P / rho^2 d rho / dt). Where nothing dissipates, sum m u is the stored elastic energy
(``elastic_energy``; tests/unit/test_solid_internal_energy.py). The difference is the
heat of the artificial viscosity, the work of the artificial stress and of plastic flow
(the radial return lowers S, not u) and, with damage, the energy released by cracking.
The wall contact, fluids, gravity and held particles act from outside the solid-solid
relation and do not enter u.

Bodies. Pairs of two different solid bodies carry no shear and no tension: only their
pressures where compressive and the artificial viscosity, so bodies touch, push and
bounce but never weld (two colliding rings separate). Bodies joined by ``bonded_to``
are one piece (the ``piece`` field, solid_setup.solid_pieces): their pairs interact in
full, as within one body. Continuity takes every pair, so
the density of touching surfaces rises and their pressure keeps them apart.

Walls (``solid_wall_contact``): a solid particle a meets wall particle k at the
distance s_ak = (x_a - x_k) . n_k - d_k from the wall surface; the wall pushes it with
the kernel-weighted mean of the repulsive force of physics/boundary.py,

    a_n = sum_k W_ak psi(s_ak) n_k / sum_k W_ak,
    psi(s) = D [(r0 / s)^12 - (r0 / s)^4] / s  for s < r0,  D = K c_l^2,

(r0 = dx / 2, where the lattice puts the first row; K = ``numerics.wall_force_strength``;
wall particles whose face lies more than r0 beyond the particle are left out: past a
convex corner the particle faces the other face, and counting the first face's planes
gave it the force of a deep penetration, 1e23 m/s^2),
and Coulomb friction opposes the sliding velocity u_t relative to the wall,
a_t = -min(mu |a_n|, |u_t| / dt) u_t / |u_t| (``friction`` of the body; the cap stops
a sliding particle, and never reverses it, within one step).

Fluids (``solid_gathers_fluid``, ``fluid_gathers_solid``): a solid particle b next to
fluid takes the fluid's pressure extrapolated to it, with the hydrostatic part
(Adami, Hu & Adams, JCP 231 (2012) 7057), and the density of that pressure from the
fluid's Tait equation; the fluid then sees it as a particle of mass rho_b V_b at that
pressure, moving with the solid (continuity, pressure and artificial viscosity: free
slip), and the solid takes the equal and opposite force, so the pair conserves
momentum. Shifting and heat do not cross the fluid-solid relation yet.

Held particles (``held`` > 0) follow a prescribed motion of their reference positions
``x0`` (none: clamped); they keep integrating density and stress, so a clamp or a
shaken base is part of the body it holds.

The step limit is h / (c_l + |v|) and sqrt(h / |a|) with the longitudinal wave speed
c_l = sqrt((K + 4 G / 3) / rho0), not c0.
"""

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from sphcli.physics.boundary import coulomb_friction, wall_side, weighted_wall_force
from sphcli.physics.kernels import kernel_wf
from sphcli.physics.module import FieldSpec, PhysicsModule
from sphcli.physics.pairs import cell_coords, neighbour_row, symmetric_cofactors
from sphcli.physics.timestep import max_norms


@dataclass
class SolidMaterials:
    """Per-material constants of the solid model, indexed by the particle's ``material``
    id (every material of the case has a row; fluid rows are zero)."""

    rho0: np.ndarray  # rest density [kg/m^3]
    sound_speed: np.ndarray  # c0 of P_s = c0^2 (rho - rho0) [m/s]; default sqrt(K / rho0)
    bulk_modulus: np.ndarray  # K [Pa]
    shear_modulus: np.ndarray  # G (mu_s) [Pa]
    yield_stress: np.ndarray  # sigma_y0 [Pa]; inf without plasticity
    hardening: np.ndarray  # linear isotropic hardening modulus H [Pa]; 0 = perfectly plastic

    @property
    def longitudinal_speed(self) -> np.ndarray:
        """c_l = sqrt((K + 4 G / 3) / rho0) [m/s], the elastic wave speed that sets dt."""
        safe = np.where(self.rho0 > 0.0, self.rho0, 1.0)
        return np.sqrt((self.bulk_modulus + 4.0 * self.shear_modulus / 3.0) / safe)


@dataclass
class SolidConfig:
    """Everything the solid module needs besides the state.

    ``held``: one entry per held group g (the particles with ``held`` = g + 1 in the
    solid set): the motion they follow from their reference positions ``x0``, a
    callable (x0, t) -> (x, v) (set-up binds ``solver.motion.move_particles`` to the
    group's motion), or None (clamped). ``friction``: the Coulomb coefficient per body
    index (walls and other solids against this body). ``energy``: integrate the
    internal energy (module docstring), which the case reads (set-up: a ``totals``
    probe or an ``internal_energy`` field); otherwise ``internal_energy`` stays 0 and
    the pass skips its sums (about 10-20 % of the solid pass in 3D: bench case e).
    """

    materials: SolidMaterials
    artificial_stress: float = 0.3  # Monaghan (2000) epsilon; 0 = off
    artificial_stress_power: float = 4.0  # n of f_ab^n
    alpha: float = 1.0  # artificial viscosity of solid pairs
    contact_strength: float = 0.05  # K of the wall contact force D = K c_l^2
    friction: np.ndarray = field(default_factory=lambda: np.zeros(0))
    held: list = field(default_factory=list)
    energy: bool = True


def lattice_mean_weight(config, power: float) -> float:
    """kappa = sum_b f_ab^n r_ab^2 F_ab / sum_b r_ab^2 F_ab over the neighbours b of a
    point a of the initial lattice, f = W(r) / W(dx), F = W'(r) / r: the weight that
    makes sum_b V_b (f_ab^n - kappa) r_ab (x) grad_a W_ab vanish there, so the artificial
    stress no longer acts on a smooth stress field (module docstring). 0.474 for
    Wendland C2 at h = 1.3 dx, n = 4, in 2D."""
    dx = config.spacing
    reach = int(math.ceil(config.support / dx))
    w_dx, _ = kernel_wf(config.kernel, dx / config.h, config.norm, config.h)
    num = 0.0
    den = 0.0
    ranges = [range(-reach, reach + 1)] * config.dim
    for offset in np.array(np.meshgrid(*ranges)).reshape(config.dim, -1).T:
        r = dx * float(np.sqrt((offset**2).sum()))
        if r == 0.0 or r >= config.support:
            continue
        w, f = kernel_wf(config.kernel, r / config.h, config.norm, config.h)
        num += (w / w_dx) ** power * r * r * f
        den += r * r * f
    return num / den


def longitudinal_dt(h: float, c_l: float) -> float:
    """h / c_l [s]: the acoustic limit of an elastic solid before the CFL factor."""
    return h / c_l if c_l > 0.0 else math.inf


# ---------------------------------------------------------------------------- per particle


@njit(cache=True)
def _jacobi_eigen3(a, vecs):
    """Eigen-decomposition of the symmetric 3x3 ``a`` in place by cyclic Jacobi
    rotations: on return the diagonal of ``a`` holds the eigenvalues and the columns
    of ``vecs`` the eigenvectors (Golub & Van Loan, sec. 8.5)."""
    for i in range(3):
        for j in range(3):
            vecs[i, j] = 1.0 if i == j else 0.0
    for _sweep in range(12):
        off = a[0, 1] * a[0, 1] + a[0, 2] * a[0, 2] + a[1, 2] * a[1, 2]
        scale = a[0, 0] * a[0, 0] + a[1, 1] * a[1, 1] + a[2, 2] * a[2, 2]
        if off <= 1e-30 * scale or off == 0.0:
            return
        for p in range(2):
            for q in range(p + 1, 3):
                apq = a[p, q]
                if apq == 0.0:
                    continue
                theta = (a[q, q] - a[p, p]) / (2.0 * apq)
                t = 1.0 / (abs(theta) + math.sqrt(theta * theta + 1.0))
                if theta < 0.0:
                    t = -t
                c = 1.0 / math.sqrt(t * t + 1.0)
                s = t * c
                for k in range(3):
                    akp = a[k, p]
                    akq = a[k, q]
                    a[k, p] = c * akp - s * akq
                    a[k, q] = s * akp + c * akq
                for k in range(3):
                    apk = a[p, k]
                    aqk = a[q, k]
                    a[p, k] = c * apk - s * aqk
                    a[q, k] = s * apk + c * aqk
                for k in range(3):
                    vkp = vecs[k, p]
                    vkq = vecs[k, q]
                    vecs[k, p] = c * vkp - s * vkq
                    vecs[k, q] = s * vkp + c * vkq


@njit(parallel=True, cache=True)
def solid_state(axes, rho, material, dev, rho0, c0, epsilon, correction, out, damage=None):
    """P_s = c0^2 (rho - rho0), sigma = -P_s I + S, the von Mises stress
    sqrt(3/2 S : S) (2D: S_zz = -(S_xx + S_yy) included), the momentum term
    T = sigma B / rho^2 with the correction B of the last pass, and, when ``epsilon`` >
    0, the artificial stress R = -epsilon sum_i max(sigma_i, 0) / rho^2 n_i n_i^T
    [Pa m^6/kg^2] (module docstring). ``out`` = (P, sigma, sigma_vm, T, R).

    ``damage``: D per particle, or None without the damage module (the branch is then
    compiled out). With it, P, sigma and sigma_vm are those the damaged material
    carries (physics/damage.py): P_D = P in compression and (1 - D) P in tension,
    sigma_D = -P_D I + (1 - D) S; T and R follow from sigma_D."""
    p, stress, von_mises, term, art = out
    dim = len(axes)
    for i in prange(rho.shape[0]):
        m = material[i]
        pi = c0[m] * c0[m] * (rho[i] - rho0[m])
        intact = 1.0
        if damage is not None:
            intact = 1.0 - damage[i]
            if pi < 0.0:
                pi *= intact
        p[i] = pi
        ss = 0.0
        for k in range(dim):
            for q in range(dim):
                s = intact * dev[i, k, q]
                ss += s * s
                stress[i, k, q] = s - pi if k == q else s
        if dim == 2:
            szz = intact * (dev[i, 0, 0] + dev[i, 1, 1])
            ss += szz * szz
        von_mises[i] = math.sqrt(1.5 * ss)
        inv_rho2 = 1.0 / (rho[i] * rho[i])
        for k in range(dim):
            for q in range(dim):
                t = 0.0
                for m in range(dim):
                    t += stress[i, k, m] * correction[i, m, q]
                term[i, k, q] = t * inv_rho2
        if epsilon <= 0.0:
            continue
        scale = -epsilon * inv_rho2
        if dim == 2:
            a = stress[i, 0, 0]
            b = stress[i, 0, 1]
            c = stress[i, 1, 1]
            mean = 0.5 * (a + c)
            rad = math.sqrt(0.25 * (a - c) * (a - c) + b * b)
            s1 = mean + rad
            s2 = mean - rad
            theta = 0.5 * math.atan2(2.0 * b, a - c)
            cs = math.cos(theta)
            sn = math.sin(theta)
            r1 = scale * s1 if s1 > 0.0 else 0.0
            r2 = scale * s2 if s2 > 0.0 else 0.0
            art[i, 0, 0] = r1 * cs * cs + r2 * sn * sn
            art[i, 0, 1] = (r1 - r2) * cs * sn
            art[i, 1, 0] = (r1 - r2) * cs * sn
            art[i, 1, 1] = r1 * sn * sn + r2 * cs * cs
        else:
            # Gershgorin: every principal stress compressive, nothing to correct
            top = -math.inf
            for k in range(3):
                row = stress[i, k, k]
                for q in range(3):
                    if q != k:
                        row += abs(stress[i, k, q])
                top = max(top, row)
            for k in range(3):
                for q in range(3):
                    art[i, k, q] = 0.0
            if top <= 0.0:
                continue
            a = stress[i].copy()
            vecs = np.empty((3, 3))
            _jacobi_eigen3(a, vecs)
            for e in range(3):
                sig = a[e, e]
                if sig <= 0.0:
                    continue
                r = scale * sig
                for k in range(3):
                    for q in range(3):
                        art[i, k, q] += r * vecs[k, e] * vecs[q, e]


@njit(parallel=True, cache=True)
def radial_return(axes, dev, plastic_strain, material, shear, yield_stress, hardening):
    """Von Mises radial return with linear isotropic hardening, in place (module
    docstring); returns nothing. Materials with an infinite yield stress stay elastic."""
    dim = len(axes)
    for i in prange(dev.shape[0]):
        m = material[i]
        y0 = yield_stress[m]
        if not y0 < math.inf:
            continue
        ss = 0.0
        for k in range(dim):
            for q in range(dim):
                ss += dev[i, k, q] * dev[i, k, q]
        if dim == 2:
            szz = dev[i, 0, 0] + dev[i, 1, 1]
            ss += szz * szz
        trial = math.sqrt(1.5 * ss)
        hard = hardening[m]
        yield_now = y0 + hard * plastic_strain[i]
        if trial <= yield_now:
            continue
        g = shear[m]
        increment = (trial - yield_now) / (3.0 * g + hard)
        factor = (trial - 3.0 * g * increment) / trial
        for k in range(dim):
            for q in range(dim):
                dev[i, k, q] *= factor
        plastic_strain[i] += increment


# ---------------------------------------------------------------------------- pair passes


@njit(cache=True, inline="always")
def inverse_moments(m00, m01, m02, m11, m12, m22, three):
    """B = M^-1 of the symmetric moment matrix M (module docstring) as (b00, b01, b02,
    b11, b12, b22), or the identity where M is nearly singular: det M is 1 inside a
    body, about 0.2 at a corner of a 2D lattice and 0.03 in 3D; below 0.01 (2D) or
    0.001 (3D) the neighbours nearly lie on a line or a plane."""
    c00, c01, c02, c11, c12, c22, det = symmetric_cofactors(m00, m01, m02, m11, m12, m22, three)
    if not abs(det) > (0.001 if three else 0.01):
        return 1.0, 0.0, 0.0, 1.0, 0.0, 1.0
    if not three:
        return c00 / det, c01 / det, 0.0, c11 / det, 0.0, 1.0
    return c00 / det, c01 / det, c02 / det, c11 / det, c12 / det, c22 / det


@njit(parallel=True, fastmath=True, cache=True)
def solid_correction(axes, solid, cells, grid, kern, correction):
    """The kernel-gradient correction B_a = M_a^-1 of every solid particle (module
    docstring); the solid-solid pass renews it, this pass only gives it its first value.

    Tuples: ``solid`` = (x, rho, mass, piece); ``cells`` as for ``solid_solid_rates``."""
    x, rho, mass, piece = solid
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for i in prange(x.shape[0]):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        bi = piece[i]
        m00 = 0.0
        m01 = 0.0
        m02 = 0.0
        m11 = 0.0
        m12 = 0.0
        m22 = 0.0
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
                    if j == i or piece[j] != bi:
                        continue
                    rx = x[i, 0] - x[j, 0] + sx
                    ry = x[i, 1] - x[j, 1] + sy
                    rz = (x[i, 2] - x[j, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    # M_kl = sum_b V_b (x_b - x_a)_k (grad_a W)_l, x_b - x_a = -r
                    vf = mass[j] / rho[j] * f
                    m00 -= vf * rx * rx
                    m01 -= vf * rx * ry
                    m11 -= vf * ry * ry
                    if three:
                        m02 -= vf * rx * rz
                        m12 -= vf * ry * rz
                        m22 -= vf * rz * rz
        b00, b01, b02, b11, b12, b22 = inverse_moments(m00, m01, m02, m11, m12, m22, three)
        correction[i, 0, 0] = b00
        correction[i, 0, 1] = b01
        correction[i, 1, 0] = b01
        correction[i, 1, 1] = b11
        if three:
            correction[i, 0, 2] = b02
            correction[i, 2, 0] = b02
            correction[i, 1, 2] = b12
            correction[i, 2, 1] = b12
            correction[i, 2, 2] = b22


@njit(parallel=True, fastmath=True, cache=True)
def solid_solid_rates(axes, solid, cells, grid, kern, mats, scheme, gravity, out, grad_v, du=None):
    """The solid-solid pass of the module docstring: overwrites ``drho``, ``acc``
    (gravity included), ``dstress``, the corrected velocity gradient ``grad_v`` and,
    unless ``du`` is None (the branch is then compiled out), the pairs' work on the
    internal energy ``du``.

    Tuples: ``solid`` = (x, v, rho, p, S, T, B, R, mass, material, piece) with
    T = sigma B / rho^2 of ``solid_state`` and B, which this pass renews; ``cells`` = (cell_of,
    cell_start, cell_order) of the solids; ``mats`` = (c0, G) per material;
    ``scheme`` = (alpha, eta^2, spacing, n, epsilon, kappa); ``out`` = (drho, acc,
    dstress)."""
    x, v, rho, p, dev, term, correction, art, mass, material, piece = solid
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    c0, shear = mats
    alpha, eta2, spacing, power, epsilon, kappa = scheme
    drho, acc, dstress = out
    energy = du is not None
    n = x.shape[0]
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    w_dx, _ = kernel_wf(kernel, spacing / h, norm, h)
    stressed = epsilon > 0.0
    for i in prange(n):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        mi = material[i]
        bi = piece[i]
        rhoi = rho[i]
        ci = c0[mi]
        pi_pos = max(p[i], 0.0) / (rhoi * rhoi)
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2] if three else 0.0
        vi0 = v[i, 0]
        vi1 = v[i, 1]
        vi2 = v[i, 2] if three else 0.0
        t00 = term[i, 0, 0]
        t01 = term[i, 0, 1]
        t10 = term[i, 1, 0]
        t11 = term[i, 1, 1]
        t02 = term[i, 0, 2] if three else 0.0
        t12 = term[i, 1, 2] if three else 0.0
        t20 = term[i, 2, 0] if three else 0.0
        t21 = term[i, 2, 1] if three else 0.0
        t22 = term[i, 2, 2] if three else 0.0
        dr = 0.0
        work = 0.0
        ax = gravity[0]
        ay = gravity[1]
        az = gravity[2]
        l00 = 0.0
        l01 = 0.0
        l02 = 0.0
        l10 = 0.0
        l11 = 0.0
        l12 = 0.0
        l20 = 0.0
        l21 = 0.0
        l22 = 0.0
        m00 = 0.0
        m01 = 0.0
        m02 = 0.0
        m11 = 0.0
        m12 = 0.0
        m22 = 0.0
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
                    if j == i:
                        continue
                    rx = xi0 - x[j, 0] + sx
                    ry = xi1 - x[j, 1] + sy
                    rz = (xi2 - x[j, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    w, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    mj = mass[j]
                    rhoj = rho[j]
                    ux = vi0 - v[j, 0]
                    uy = vi1 - v[j, 1]
                    uz = (vi2 - v[j, 2]) if three else 0.0
                    ur = ux * rx + uy * ry + uz * rz
                    dr += mj * ur * f
                    # artificial viscosity, approaching pairs only
                    cbar = 0.5 * (ci + c0[material[j]])
                    visc = -alpha * cbar * h * min(ur, 0.0) / (r2 + eta2) * 2.0 / (rhoi + rhoj)
                    gx = rx * f
                    gy = ry * f
                    gz = rz * f
                    if piece[j] != bi:
                        # contact of two bodies: compressive pressure only
                        coef = pi_pos + max(p[j], 0.0) / (rhoj * rhoj) + visc
                        ax -= mj * coef * gx
                        ay -= mj * coef * gy
                        az -= mj * coef * gz
                        if energy:
                            work += mj * (pi_pos + 0.5 * visc) * ur * f
                        continue
                    s00 = t00 + term[j, 0, 0] - visc
                    s01 = t01 + term[j, 0, 1]
                    s10 = t10 + term[j, 1, 0]
                    s11 = t11 + term[j, 1, 1] - visc
                    s02 = 0.0
                    s12 = 0.0
                    s20 = 0.0
                    s21 = 0.0
                    s22 = 0.0
                    if three:
                        s02 = t02 + term[j, 0, 2]
                        s12 = t12 + term[j, 1, 2]
                        s20 = t20 + term[j, 2, 0]
                        s21 = t21 + term[j, 2, 1]
                        s22 = t22 + term[j, 2, 2] - visc
                    # the pair's work on u_a: v_ab . (T_a g) + v_ab . (Y_ab g) / 2 with
                    # Y_ab = -Pi_ab I + f^n (R_a + R_b), R symmetric (module docstring)
                    shared = -visc * ur * f
                    if stressed:
                        fr = w / w_dx
                        fn = fr * fr
                        fn = fn * fn if power == 4.0 else fr**power
                        fn -= kappa
                        r00 = fn * (art[i, 0, 0] + art[j, 0, 0])
                        r01 = fn * (art[i, 0, 1] + art[j, 0, 1])
                        r11 = fn * (art[i, 1, 1] + art[j, 1, 1])
                        s00 += r00
                        s01 += r01
                        s10 += r01
                        s11 += r11
                        if energy:
                            shared += ux * (r00 * gx + r01 * gy) + uy * (r01 * gx + r11 * gy)
                        if three:
                            r02 = fn * (art[i, 0, 2] + art[j, 0, 2])
                            r12 = fn * (art[i, 1, 2] + art[j, 1, 2])
                            r22 = fn * (art[i, 2, 2] + art[j, 2, 2])
                            s02 += r02
                            s12 += r12
                            s20 += r02
                            s21 += r12
                            s22 += r22
                            if energy:
                                shared += (ux * r02 + uy * r12) * gz
                                shared += uz * (r02 * gx + r12 * gy + r22 * gz)
                    ax += mj * (s00 * gx + s01 * gy + s02 * gz)
                    ay += mj * (s10 * gx + s11 * gy + s12 * gz)
                    az += mj * (s20 * gx + s21 * gy + s22 * gz)
                    if energy:
                        own = ux * (t00 * gx + t01 * gy + t02 * gz)
                        own += uy * (t10 * gx + t11 * gy + t12 * gz)
                        if three:
                            own += uz * (t20 * gx + t21 * gy + t22 * gz)
                        work -= mj * (own + 0.5 * shared)
                    # velocity gradient; v_b - v_a = -u
                    vj = mj / rhoj
                    l00 -= vj * ux * gx
                    l01 -= vj * ux * gy
                    l10 -= vj * uy * gx
                    l11 -= vj * uy * gy
                    m00 -= vj * rx * gx
                    m01 -= vj * rx * gy
                    m11 -= vj * ry * gy
                    if three:
                        l02 -= vj * ux * gz
                        l12 -= vj * uy * gz
                        l20 -= vj * uz * gx
                        l21 -= vj * uz * gy
                        l22 -= vj * uz * gz
                        m02 -= vj * rx * gz
                        m12 -= vj * ry * gz
                        m22 -= vj * rz * gz
        drho[i] = dr
        if energy:
            du[i] = work
        acc[i, 0] = ax
        acc[i, 1] = ay
        if three:
            acc[i, 2] = az
        # L = (sum) B_a with B_a of this pass, kept for the next one (the momentum
        # terms T of this pass took the last B: T_j is read for every neighbour j)
        b00, b01, b02, b11, b12, b22 = inverse_moments(m00, m01, m02, m11, m12, m22, three)
        b10 = b01
        b20 = b02
        b21 = b12
        correction[i, 0, 0] = b00
        correction[i, 0, 1] = b01
        correction[i, 1, 0] = b01
        correction[i, 1, 1] = b11
        if three:
            correction[i, 0, 2] = b02
            correction[i, 2, 0] = b02
            correction[i, 1, 2] = b12
            correction[i, 2, 1] = b12
            correction[i, 2, 2] = b22
        g00 = l00 * b00 + l01 * b10 + l02 * b20
        g01 = l00 * b01 + l01 * b11 + l02 * b21
        g10 = l10 * b00 + l11 * b10 + l12 * b20
        g11 = l10 * b01 + l11 * b11 + l12 * b21
        g02 = l00 * b02 + l01 * b12 + l02 * b22
        g12 = l10 * b02 + l11 * b12 + l12 * b22
        g20 = l20 * b00 + l21 * b10 + l22 * b20
        g21 = l20 * b01 + l21 * b11 + l22 * b21
        g22 = l20 * b02 + l21 * b12 + l22 * b22
        grad_v[i, 0, 0] = g00
        grad_v[i, 0, 1] = g01
        grad_v[i, 1, 0] = g10
        grad_v[i, 1, 1] = g11
        if three:
            grad_v[i, 0, 2] = g02
            grad_v[i, 1, 2] = g12
            grad_v[i, 2, 0] = g20
            grad_v[i, 2, 1] = g21
            grad_v[i, 2, 2] = g22
        # Hooke with the Jaumann terms: 2 G dev(eps_dot) + S Omega^T + Omega S, where
        # S Omega^T + Omega S = A + A^T with A = S Omega^T (Omega antisymmetric)
        g2 = 2.0 * shear[mi]
        third = (g00 + g11 + g22) / 3.0
        w01 = 0.5 * (g01 - g10)
        w02 = 0.5 * (g02 - g20)
        w12 = 0.5 * (g12 - g21)
        s00 = dev[i, 0, 0]
        s01 = dev[i, 0, 1]
        s11 = dev[i, 1, 1]
        s02 = dev[i, 0, 2] if three else 0.0
        s12 = dev[i, 1, 2] if three else 0.0
        s22 = dev[i, 2, 2] if three else 0.0
        d01 = g2 * 0.5 * (g01 + g10) + (s11 - s00) * w01 + s02 * w12 + s12 * w02
        dstress[i, 0, 0] = g2 * (g00 - third) + 2.0 * (s01 * w01 + s02 * w02)
        dstress[i, 1, 1] = g2 * (g11 - third) + 2.0 * (s12 * w12 - s01 * w01)
        dstress[i, 0, 1] = d01
        dstress[i, 1, 0] = d01
        if three:
            d02 = g2 * 0.5 * (g02 + g20) + (s22 - s00) * w02 - s01 * w12 + s12 * w01
            d12 = g2 * 0.5 * (g12 + g21) + (s22 - s11) * w12 - s01 * w02 - s02 * w01
            dstress[i, 2, 2] = g2 * (g22 - third) - 2.0 * (s02 * w02 + s12 * w12)
            dstress[i, 0, 2] = d02
            dstress[i, 2, 0] = d02
            dstress[i, 1, 2] = d12
            dstress[i, 2, 1] = d12


@njit(parallel=True, fastmath=True, cache=True)
def solid_wall_contact(axes, solid, wall, cells, grid, kern, consts, out):
    """Solid particles near walls gather the wall's contact force and friction (module
    docstring); adds into ``acc`` and stores the contact part in ``contact_acc``.

    Tuples: ``solid`` = (x, v, body); ``wall`` = (x, v, normal, depth, back);
    ``cells`` = (cell_start, cell_order of the walls, the ``near`` solid indices,
    cell_of of the solids); ``consts`` = (r0, D, dt, friction per body); ``out`` =
    (acc, contact_acc)."""
    xs, vs, body = solid
    xw, vw, normal, depth, back = wall
    wcell_start, wcell_order, near, cell_of = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    r0, force_d, dt, friction = consts
    acc, contact_acc = out
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    contact_acc[:] = 0.0
    for near_slot in prange(near.shape[0]):
        i = near[near_slot]
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        wsum = 0.0
        fx = 0.0
        fy = 0.0
        fz = 0.0
        wvx = 0.0
        wvy = 0.0
        wvz = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, wcell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    k = wcell_order[slot]
                    rx = xs[i, 0] - xw[k, 0] + sx
                    ry = xs[i, 1] - xw[k, 1] + sy
                    rz = (xs[i, 2] - xw[k, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    w, _ = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    nz = normal[k, 2] if three else 0.0
                    proj = rx * normal[k, 0] + ry * normal[k, 1] + rz * nz
                    side, depth_k = wall_side(proj, depth[k], back[k])
                    dist = side * proj - depth_k
                    if dist < -r0:
                        # more than r0 behind this particle's face: the particle faces
                        # another face of the wall (past a convex corner, or a thin
                        # wall's far side), not this one
                        continue
                    wsum += w
                    wvx += w * vw[k, 0]
                    wvy += w * vw[k, 1]
                    wvz += w * vw[k, 2] if three else 0.0
                    if dist < r0:
                        wpsi = weighted_wall_force(w, dist, r0, force_d)
                        fx += side * wpsi * normal[k, 0]
                        fy += side * wpsi * normal[k, 1]
                        fz += side * wpsi * nz
        if wsum <= 0.0:
            continue
        anx = fx / wsum
        any_ = fy / wsum
        anz = fz / wsum
        an = math.sqrt(anx * anx + any_ * any_ + anz * anz)
        cax = anx
        cay = any_
        caz = anz
        mu = friction[body[i]]
        if mu > 0.0 and an > 0.0:
            tx, ty, tz = coulomb_friction(
                vs[i, 0] - wvx / wsum,
                vs[i, 1] - wvy / wsum,
                (vs[i, 2] - wvz / wsum) if three else 0.0,
                anx / an,
                any_ / an,
                anz / an,
                an,
                mu,
                dt,
            )
            cax += tx
            cay += ty
            caz += tz
        contact_acc[i, 0] = cax
        contact_acc[i, 1] = cay
        acc[i, 0] += cax
        acc[i, 1] += cay
        if three:
            contact_acc[i, 2] = caz
            acc[i, 2] += caz


@njit(cache=True, inline="always")
def _fluid_solid_pair(pr_a, rho_a, c_a, p_b, rho_b, ur, r2, eta2, alpha, h):
    """C_ab of one fluid-solid pair (fluid a, solid b seen with the fluid's pressure
    p_b and density rho_b extrapolated to it): P_a / rho_a^2 + P_b / rho_b^2 + Pi_ab.
    Shared by both sides of the relation so the forces are equal and opposite."""
    visc = -alpha * c_a * h * min(ur, 0.0) / (r2 + eta2) * 2.0 / (rho_a + rho_b)
    return pr_a + p_b / (rho_b * rho_b) + visc


@njit(parallel=True, fastmath=True, cache=True)
def solid_gathers_fluid(axes, solid, fluid, cells, grid, kern, consts, out):
    """The solid side of the fluid-solid relation (module docstring): for every solid
    particle b in ``near`` the fluid pressure extrapolated to it (Adami et al. 2012),

        P_b = [sum_a P_a W_ab + g . sum_a rho_a (x_b - x_a) W_ab] / sum_a W_ab,

    its density rho_b from the inverse Tait equation of the nearest fluid's material,
    and the fluid's force on it, a_b += sum_a m_a (rho_b / rho_s,b) C_ab grad_a W_ab
    (rho_s,b its own density), the reaction of ``fluid_gathers_solid``.

    Tuples: ``solid`` = (x, v, rho, mass); ``fluid`` = (x, v, rho, p, P/rho^2, mass,
    material); ``cells`` = (cell_start, cell_order of the fluid, ``near`` solid indices,
    cell_of of the solids); ``consts`` = (gravity, rho0, B, gamma, P_b, c_s per
    material, alpha, eta^2); ``out`` = (acc, wet pressure, wet density) of the solids."""
    xs, vs, rhos, masss = solid
    xf, vf, rhof, pf, prf, massf, matf = fluid
    fcell_start, fcell_order, near, cell_of = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    gravity, rho0, b_coef, gamma, p_back, sound, alpha, eta2 = consts
    acc, wet_p, wet_rho = out
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for slot_b in prange(near.shape[0]):
        b = near[slot_b]
        cx, cy, cz = cell_coords(cell_of[b], ncell)
        wsum = 0.0
        psum = 0.0
        hsum = 0.0
        wmax = 0.0
        mat = -1
        # defined before the sweeps (set in the second): numba 0.68 compiled the use of
        # these in the second sweep as undefined (NaN accelerations) when they were
        # first assigned inside it
        pb = 0.0
        rhob = 0.0
        ratio = 0.0
        ax = 0.0
        ay = 0.0
        az = 0.0
        for sweep in range(2):
            if sweep == 1:
                if wsum <= 0.0:
                    break
                pb = (psum + hsum) / wsum
                base = 1.0 + (pb - p_back[mat]) / b_coef[mat]
                rhob = rho0[mat] * max(base, 1e-6) ** (1.0 / gamma[mat])
                wet_p[b] = pb
                wet_rho[b] = rhob
                ratio = rhob / rhos[b]
            for row in range(offsets.shape[0]):
                ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                    row, cx, cy, cz, grid, fcell_start
                )
                if not ok:
                    continue
                for part in range(2):
                    lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                    for slot in range(lo, hi):
                        a = fcell_order[slot]
                        # r_ab = x_a - x_b
                        rx = xf[a, 0] - xs[b, 0] - sx
                        ry = xf[a, 1] - xs[b, 1] - sy
                        rz = (xf[a, 2] - xs[b, 2] - sz) if three else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        if r2 >= support2:
                            continue
                        w, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                        if sweep == 0:
                            wsum += w
                            psum += pf[a] * w
                            grh = gravity[0] * rx + gravity[1] * ry + gravity[2] * rz
                            hsum -= rhof[a] * grh * w
                            if w > wmax:
                                wmax = w
                                mat = matf[a]
                            continue
                        ux = vf[a, 0] - vs[b, 0]
                        uy = vf[a, 1] - vs[b, 1]
                        uz = (vf[a, 2] - vs[b, 2]) if three else 0.0
                        ur = ux * rx + uy * ry + uz * rz
                        coef = _fluid_solid_pair(
                            prf[a], rhof[a], sound[matf[a]], pb, rhob, ur, r2, eta2, alpha, h
                        )
                        g = massf[a] * ratio * coef * f
                        ax += g * rx
                        ay += g * ry
                        az += g * rz
        if wsum > 0.0:
            acc[b, 0] += ax
            acc[b, 1] += ay
            if three:
                acc[b, 2] += az


@njit(parallel=True, cache=True)
def fluid_gathers_solid(axes, fluid, solid, cells, grid, kern, consts, out):
    """The fluid side of the fluid-solid relation: each fluid particle a in ``near``
    sees solid particle b as a particle of mass rho_b V_b (V_b = m_b / rho_s,b) at the
    wet pressure and density of ``solid_gathers_fluid``, moving with the solid:

        d rho_a / dt += sum_b rho_b V_b v_ab . grad_a W_ab,
        d v_a / dt  -= sum_b rho_b V_b C_ab grad_a W_ab.

    Tuples: ``fluid`` = (x, v, rho, P/rho^2, material); ``solid`` = (x, v, rho, mass,
    wet pressure, wet density); ``cells`` = (cell_start, cell_order of the solids,
    ``near`` fluid indices, cell_of of the fluid); ``consts`` = (c_s per material,
    alpha, eta^2); ``out`` = (drho, acc) of the fluid.

    Compiled without fastmath, as the wall kernels are (physics/boundary.py): with it,
    the elastic gate's fluid rates from a fresh compile and from the cache differed
    within 40 steps (tests/regression/test_cache_determinism.py)."""
    xf, vf, rhof, prf, matf = fluid
    xs, vs, rhos, masss, wet_p, wet_rho = solid
    scell_start, scell_order, near, cell_of = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    sound, alpha, eta2 = consts
    drho, acc = out
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for slot_a in prange(near.shape[0]):
        a = near[slot_a]
        cx, cy, cz = cell_coords(cell_of[a], ncell)
        dr = 0.0
        ax = 0.0
        ay = 0.0
        az = 0.0
        ca = sound[matf[a]]
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, scell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    b = scell_order[slot]
                    rx = xf[a, 0] - xs[b, 0] + sx
                    ry = xf[a, 1] - xs[b, 1] + sy
                    rz = (xf[a, 2] - xs[b, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    ux = vf[a, 0] - vs[b, 0]
                    uy = vf[a, 1] - vs[b, 1]
                    uz = (vf[a, 2] - vs[b, 2]) if three else 0.0
                    ur = ux * rx + uy * ry + uz * rz
                    mb = wet_rho[b] * masss[b] / rhos[b]
                    coef = _fluid_solid_pair(
                        prf[a], rhof[a], ca, wet_p[b], wet_rho[b], ur, r2, eta2, alpha, h
                    )
                    dr += mb * ur * f
                    g = mb * coef * f
                    ax -= g * rx
                    ay -= g * ry
                    az -= g * rz
        drho[a] += dr
        acc[a, 0] += ax
        acc[a, 1] += ay
        if three:
            acc[a, 2] += az


@njit(parallel=True, cache=True)
def hold_still(held, acc):
    """acc = 0 for held particles (``held`` > 0): they follow their motion only."""
    n, dim = acc.shape
    for i in prange(n):
        if held[i] > 0:
            for d in range(dim):
                acc[i, d] = 0.0


# ---------------------------------------------------------------------------- module

#: fields of the solid set (the set-up gives ``held``, ``x0`` and the initial stress)
SOLID_FIELDS = (
    FieldSpec("acc", vector=True, unit="m/s^2"),
    FieldSpec("drho", unit="kg/m^3/s"),
    FieldSpec("deviatoric_stress", tensor=True, unit="Pa", rate="dstress"),
    FieldSpec("dstress", tensor=True, unit="Pa/s"),
    FieldSpec("stress", tensor=True, unit="Pa"),
    FieldSpec("von_mises", unit="Pa"),
    FieldSpec("plastic_strain"),
    FieldSpec("internal_energy", unit="J/kg", rate="du"),
    FieldSpec("du", unit="J/kg/s"),
    FieldSpec("grad_v", tensor=True, unit="1/s"),
    FieldSpec("artificial_stress", tensor=True, unit="Pa m^6/kg^2"),
    FieldSpec("correction", tensor=True),
    FieldSpec("stress_term", tensor=True, unit="Pa m^6/kg^2"),
    FieldSpec("contact_acc", vector=True, unit="m/s^2"),
    FieldSpec("wet_pressure", unit="Pa"),
    FieldSpec("wet_density", unit="kg/m^3"),
    FieldSpec("held", dtype=np.int64),
    FieldSpec("x0", vector=True, unit="m"),
)


class SolidModule(PhysicsModule):
    """Elastoplastic solids on the seam (physics/module.py; equations in the module
    docstring): the solid state before the pass, the solid-solid pass and the wall
    contact, radial return and held particles after the step, the longitudinal-wave
    step limit."""

    name = "solid"

    def __init__(self, config, state):
        self.solid = config.solid
        mats = self.solid.materials
        present = np.unique(state.sets["solid"]["material"]) if "solid" in state.sets else []
        speeds = mats.longitudinal_speed
        #: the largest longitudinal wave speed of the solids [m/s]
        self.c_l = float(max((speeds[m] for m in present), default=0.0))
        #: the lattice mean of f^n, removed from the artificial stress's weight
        self.kappa = lattice_mean_weight(config, self.solid.artificial_stress_power)
        #: wall-contact strength D = K c_l^2 [m^2/s^2]
        self.contact_d = self.solid.contact_strength * self.c_l**2
        self._primed = False

    def fields(self):
        return {"solid": SOLID_FIELDS}

    def integrated(self):
        fields = (("solid", "rho", "drho"), ("solid", "deviatoric_stress", "dstress"))
        # u only when the case reads it (SolidConfig.energy); otherwise it stays 0
        return (*fields, ("solid", "internal_energy", "du")) if self.solid.energy else fields

    def moves(self):
        return ("solid",)

    def _state(self, sim):
        solid = sim.state.sets["solid"]
        mats = self.solid.materials
        solid_state(
            sim.axes,
            solid["rho"],
            solid["material"],
            solid["deviatoric_stress"],
            mats.rho0,
            mats.sound_speed,
            self.solid.artificial_stress,
            solid["correction"],
            (
                solid["p"],
                solid["stress"],
                solid["von_mises"],
                solid["stress_term"],
                solid["artificial_stress"],
            ),
            solid.get("damage"),
        )

    def prepare(self, sim, time):
        solid = sim.state.sets["solid"]
        if not self._primed and len(solid) and not solid["correction"].any():
            # the first pass of a run: B from the positions (later passes renew it;
            # a restart reads it from the checkpoint, so it is never recomputed there)
            cells = sim.cells["solid"]
            solid_correction(
                sim.axes,
                (solid["x"], solid["rho"], solid["mass"], solid["piece"]),
                (cells.cell_of, cells.cell_start, cells.cell_order),
                sim.grid_tuple,
                sim.config.kern,
                solid["correction"],
            )
        self._primed = True
        self._state(sim)

    def rates(self, sim, time):
        cfg = sim.config
        solid = sim.state.sets["solid"]
        mats = self.solid.materials
        cells = sim.cells["solid"]
        cell_tuple = (cells.cell_of, cells.cell_start, cells.cell_order)
        solid_solid_rates(
            sim.axes,
            (
                solid["x"],
                solid["v"],
                solid["rho"],
                solid["p"],
                solid["deviatoric_stress"],
                solid["stress_term"],
                solid["correction"],
                solid["artificial_stress"],
                solid["mass"],
                solid["material"],
                solid["piece"],
            ),
            cell_tuple,
            sim.grid_tuple,
            cfg.kern,
            (mats.sound_speed, mats.shear_modulus),
            (
                self.solid.alpha,
                cfg.eta2,
                cfg.spacing,
                self.solid.artificial_stress_power,
                self.solid.artificial_stress,
                self.kappa,
            ),
            cfg.gravity_at(time),
            (solid["drho"], solid["acc"], solid["dstress"]),
            solid["grad_v"],
            solid["du"] if self.solid.energy else None,
        )
        wall = sim.state.wall
        near = sim.near_walls.get("solid")
        if len(wall) and near is not None and len(near):
            wcells = sim.wall_cells
            solid_wall_contact(
                sim.axes,
                (solid["x"], solid["v"], solid["body"]),
                (wall["x"], wall["v"], wall["normal"], wall["depth"], wall["back"]),
                (wcells.cell_start, wcells.cell_order, near, cells.cell_of),
                sim.grid_tuple,
                cfg.kern,
                (0.5 * cfg.spacing, self.contact_d, sim.state.dt, self.solid.friction),
                (solid["acc"], solid["contact_acc"]),
            )
        else:
            solid["contact_acc"][:] = 0.0
        if len(sim.state.fluid):
            self._fluid_solid(sim, time)
        if self.solid.held:
            hold_still(solid["held"], solid["acc"])

    def _fluid_solid(self, sim, time):
        """The fluid-solid relation: both sides, for the particles with one of the other
        set in their stencil (module docstring)."""
        cfg = sim.config
        solid = sim.state.sets["solid"]
        fluid = sim.state.fluid
        fcells = sim.fluid_cells
        scells = sim.cells["solid"]
        wet = np.flatnonzero(fcells.neighbourhood_occupied()[scells.cell_of])
        if not len(wet):
            return
        near_fluid = np.flatnonzero(scells.neighbourhood_occupied()[fcells.cell_of])
        mats = cfg.materials
        solid_gathers_fluid(
            sim.axes,
            (solid["x"], solid["v"], solid["rho"], solid["mass"]),
            (
                fluid["x"],
                fluid["v"],
                fluid["rho"],
                fluid["p"],
                fluid["p_over_rho2"],
                fluid["mass"],
                fluid["material"],
            ),
            (fcells.cell_start, fcells.cell_order, wet, scells.cell_of),
            sim.grid_tuple,
            cfg.kern,
            (
                cfg.gravity_at(time),
                mats.rho0,
                mats.b_coef,
                mats.gamma,
                mats.p_background,
                mats.sound_speed,
                cfg.alpha,
                cfg.eta2,
            ),
            (solid["acc"], solid["wet_pressure"], solid["wet_density"]),
        )
        fluid_gathers_solid(
            sim.axes,
            (fluid["x"], fluid["v"], fluid["rho"], fluid["p_over_rho2"], fluid["material"]),
            (
                solid["x"],
                solid["v"],
                solid["rho"],
                solid["mass"],
                solid["wet_pressure"],
                solid["wet_density"],
            ),
            (scells.cell_start, scells.cell_order, near_fluid, fcells.cell_of),
            sim.grid_tuple,
            cfg.kern,
            (mats.sound_speed, cfg.alpha, cfg.eta2),
            (fluid["drho"], fluid["acc"]),
        )

    def finish(self, sim):
        solid = sim.state.sets["solid"]
        mats = self.solid.materials
        radial_return(
            sim.axes,
            solid["deviatoric_stress"],
            solid["plastic_strain"],
            solid["material"],
            mats.shear_modulus,
            mats.yield_stress,
            mats.hardening,
        )
        self._move_held(sim)
        self._state(sim)

    def _move_held(self, sim):
        solid = sim.state.sets["solid"]
        held = solid["held"]
        for group, motion in enumerate(self.solid.held):
            sel = held == group + 1
            if not sel.any():
                continue
            if motion is None:
                solid["x"][sel] = solid["x0"][sel]
                solid["v"][sel] = 0.0
            else:
                x, v = motion(solid["x0"][sel], sim.state.time)
                solid["x"][sel] = x
                solid["v"][sel] = v

    def dt_limit(self, sim):
        solid = sim.state.sets["solid"]
        if not len(solid):
            return math.inf
        vmax, amax, _ = max_norms(solid["v"], solid["acc"])
        h = sim.config.h
        limit = h / (self.c_l + vmax) if self.c_l + vmax > 0.0 else math.inf
        if amax > 0.0:
            limit = min(limit, math.sqrt(h / amax))
        return limit


def elastic_energy(solid, materials: SolidMaterials, dim: int) -> float:
    """Stored elastic energy of the solid set [J] (2D: per metre of depth),

        E = sum_a (m_a / rho_a) [ S_a : S_a / (4 G) + P_a^2 / (2 K) ],

    the deviatoric and volumetric strain energies of linear elasticity with
    S = 2 G e_dev and P = -K tr(e); in 2D (plane strain) S : S includes
    S_zz = -(S_xx + S_yy). With damage D (physics/damage.py) the material carries
    (1 - D) of the stress at a given strain in shear and tension, so it stores (1 - D)
    of the energy there (Lemaitre's strain equivalence):

        E = sum_a V_a [ (1 - D_a) S_a : S_a / (4 G) + f_a P0_a^2 / (2 K) ],

    f = 1 in compression and 1 - D in tension, with P0 = c0^2 (rho - rho0) the undamaged
    pressure (the set's ``p`` is the damaged one); S stays the undamaged deviator, which
    a fully damaged particle goes on integrating without storing anything."""
    if not len(solid):
        return 0.0
    s = solid["deviatoric_stress"]
    mat = solid["material"]
    ss = np.einsum("nij,nij->n", s, s)
    if dim == 2:
        ss = ss + (s[:, 0, 0] + s[:, 1, 1]) ** 2
    g = materials.shear_modulus[mat]
    k = materials.bulk_modulus[mat]
    volume = solid["mass"] / solid["rho"]
    p0 = materials.sound_speed[mat] ** 2 * (solid["rho"] - materials.rho0[mat])
    dev = np.where(g > 0.0, ss / (4.0 * np.where(g > 0.0, g, 1.0)), 0.0)
    vol = np.where(k > 0.0, p0**2 / (2.0 * np.where(k > 0.0, k, 1.0)), 0.0)
    if "damage" in solid:
        intact = 1.0 - solid["damage"]
        dev = intact * dev
        vol = np.where(p0 < 0.0, intact * vol, vol)
    return float(np.sum(volume * (dev + vol)))
