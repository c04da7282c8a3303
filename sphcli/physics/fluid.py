"""Weakly compressible fluid: Tait equation of state and the fused fluid-fluid pass.

Equations (Cleary's SPH, seed presentation; Monaghan, Rep. Prog. Phys. 68 (2005) 1703):

continuity
    d rho_a / dt = sum_b m_b v_ab . grad_a W_ab
                   + delta h c_a sum_b (m_b / rho_b) psi_ab r_ab . grad_a W_ab / (r_ab^2 + eta^2)
momentum
    d v_a / dt = g - sum_b m_b [ P_a / rho_a^2 + P_b / rho_b^2 + Pi_ab
                  - xi / (rho_a rho_b) * 4 mu_a mu_b / (mu_a + mu_b)
                    * v_ab . r_ab / (r_ab^2 + eta^2) ] grad_a W_ab
equation of state (Tait)
    P = P0 [ (rho / rho0)^gamma - 1 ] + P_background,   gamma P0 / rho0 = c_s^2

The viscous term is Cleary's (Cleary 1998, Appl. Math. Model. 22:981). To find xi, take
the continuum limit of the sum with s = r_b - r_a, F(s) = W'(s)/s and grad_a W = r_ab F:
v_ab . r_ab = s . (s . grad) v + (1/2) s_i s_k s_l d_k d_l v_i + ..., the odd
moments vanish, and the isotropic fourth moment
int s_i s_k s_l s_m F / s^2 dV = C (d_ik d_lm + d_il d_km + d_im d_kl) has
C = int s^2 F dV / (d (d + 2)) = -1 / (d + 2), because int s W'(s) dV = -d for a
normalised W (integration by parts). Hence

    sum_b (m_b / rho_b) (v_ab . r_ab / r_ab^2) grad_a W_ab
        ~ [laplacian v + 2 grad(div v)] / (2 (d + 2)).

The harmonic mean of equal viscosities is 4 mu^2 / (2 mu) = 2 mu, so the term equals
xi mu / (rho (d + 2)) laplacian v for a solenoidal field and reproduces
(mu / rho) laplacian v when

    xi = d + 2        (4 in 2D, 5 in 3D).

(Monaghan 2005 gives the same constant as the 2(d + 2) in nu = alpha h c / (2(d + 2)).)
The laminar validations confirmed it with the quintic spline at h = 2 dx, where the
lattice's fourth moment is within 1 % of the continuum's
(tests/unit/test_fluid_terms.py).

``numerics.viscous_term: morris`` replaces Cleary's term by that of Morris, Fox & Zhu
(JCP 136 (1997) 214),

    d v_a / dt |visc = sum_b m_b 4 mu_a mu_b / ((mu_a + mu_b) rho_a rho_b) F_ab v_ab,
    F_ab = (r_ab . grad_a W_ab) / r_ab^2 = W'(r_ab) / r_ab,

whose expansion reads the second moment sum_b V_b s_k s_l F = -delta_kl (the same
moment as the gradient of a linear field) where Cleary's reads the fourth. On a square
lattice the second moment is isotropic and within 2.6 % (2D, Wendland C2 at h = 1.3 dx;
0.3 % at 1.5 dx) of its continuum value, while the fourth is anisotropic: for a shear
flow along a lattice axis Cleary's term weighs sum x^2 y^2 F / r^2, 0.81 (1.3 dx), 0.886
(1.5 dx) and 0.959 (2 dx) of its continuum value, and a Poiseuille flow runs that much
too fast. F is finite at r = 0 for every kernel here, so the term goes without the
eta^2 of Morris' (r_ab^2 + eta^2): with eta^2 = 0.01 h^2 it weakens the lattice's
second moment by a further 1.2 % (Wendland C2 at 1.5 dx), which the Poiseuille flow
showed as +1.2 % at 20 across and +1.4 % at 40 (+0.2 % at both without it). The pair
force lies along v_ab, not r_ab: linear momentum is conserved pair by pair, angular
momentum is not (Cleary's central term conserves both). It is the default
(``numerics.viscous_term``); no-slip walls take it with Morris' extrapolated wall
velocity (physics/boundary.py).

Pi_ab is Monaghan's artificial viscosity, -alpha c_ab mu_ab / rho_ab with
mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2) for approaching pairs (Monaghan 1992).
psi_ab is the delta-SPH density diffusion of Molteni & Colagrossi (2009) written in
pressure, with the linear part of the pressure field removed, so that it diffuses only
the field's curvature and noise:

    psi_ab = [2 (P_a - P_b) - (G_a + G_b) . r_ab] / c_s^2.

For small density differences 2 (P_a - P_b) / c_s^2 ~ 2 (rho_a - rho_b), the
Molteni-Colagrossi term. G is, by ``numerics.density_diffusion_correction``:
- ``hydrostatic`` (the default; in the spirit of Fourtakas et al., Comput. Fluids 190
  (2019) 346, DualSPHysics' density diffusion): G = rho g. In hydrostatic equilibrium,
  P_a - P_b = rho_ab g . r_ab, psi vanishes to third order in r_ab (the density form
  with rho0 g . r_ab would diffuse the curvature of the Tait profile and drift the
  pressure of a resting column by a few per cent per second). It diffuses the
  curvature of any pressure that gravity does not make: in the rotating drum of
  tests/validation/rotating_drum (no gravity, P = rho omega^2 r^2 / 2) it moves mass
  inwards, the mean density falls 0.08 % in 1 s, and on mDBC walls, which the fluid
  touches, the outer ring creeps 0.11 dx behind the drum's surface;
- ``renormalised`` (Antuono et al., Comput. Phys. Commun. 181 (2010) 532, in
  pressure): the renormalised pressure gradient of a pass of its own before the fluid
  pass, G_a = -M_a^-1 sum_b V_b (P_b - P_a) grad_a W_ab, M_a = sum_b V_b grad_a W_ab
  r_ab^T (``renormalised_pressure_gradient``), exact for a linear field on any
  arrangement and at free surfaces; where M_a is small or singular (a splash particle)
  G_a = rho_a g. In the drum on mDBC walls the ring stays at least 0.012 dx inside
  the surface and the mean density rises 0.13 % (the lattice fill holds 0.6 % more
  particles than the drum's area); at R / dx = 40 a particle still gets 0.03 dx
  behind it in 1 s (0.12 dx with G = rho g), so the curved mDBC wall lets the fluid
  closer than a flat one does. Its pass costs a step 1.50 times as long as without it
  on benchmark case n at one thread, 1.27 at two (interleaved blocks, dx 0.01), and
  1.58 and 1.55 at the quick size (bench.py case j against n). Gathering G in the fluid
  pass for the next step instead (+12 %, +7 %) is unstable: a heated pour onto a floor
  (tests/data/heated_pour_2d.yaml) blew up within 30 steps, as the anti-diffusive part
  of psi, a step late, pumps the acoustic modes; with the particle's own G current
  and only its neighbours' a step late, it still did. A standing gravity wave
  (tests/validation/waves/standing_tank.yaml) decays no slower with it (0.038 1/s
  against 0.034).
"""

import math

import numpy as np
from numba import njit, prange

from sphcli.physics.kernels import kernel_wf
from sphcli.physics.module import FieldSpec, PhysicsModule
from sphcli.physics.pairs import cell_coords, neighbour_row, symmetric_cofactors
from sphcli.physics.shifting import (
    SHIFTING_FIELDS,
    apply_shifting,
    shifting_coefficient,
)
from sphcli.physics.timestep import max_norms, stable_dt_limit
from sphcli.solver.inlets import in_buffers


def viscous_xi(dim: int) -> float:
    """Cleary's viscous constant xi = d + 2 (derivation in the module docstring)."""
    return float(dim + 2)


@njit(parallel=True, cache=True)
def tait_pressure(
    rho, material, rho0, b_coef, gamma, p_background, p, p_over_rho2, mass=None, volume=None
):
    """P = B [(rho / rho0)^gamma - 1] + P_b, with B = rho0 c_s^2 / gamma; also P / rho^2,
    and the volume m / rho where ``volume`` is given (the fused pass reads it for every
    neighbour: one division per particle instead of one per pair)."""
    # gamma = 7 for every material (water, the usual case) is decided once, outside the
    # loop: tested per particle, LLVM evaluates the general power exp(gamma ln ratio)
    # for every particle (not ratio**gamma either: the pow call is speculated the same
    # way). Measured on 20,000 particles at one thread, volumes included: 66 us, against
    # 222 us with gamma tested per particle (2026-12-25).
    seventh = np.all(gamma == 7.0)
    for i in prange(rho.shape[0]):
        m = material[i]
        ratio = rho[i] / rho0[m]
        if seventh:
            r2 = ratio * ratio
            r7 = r2 * r2 * r2 * ratio
        else:
            r7 = np.exp(gamma[m] * np.log(ratio))
        pi = b_coef[m] * (r7 - 1.0) + p_background[m]
        p[i] = pi
        p_over_rho2[i] = pi / (rho[i] * rho[i])
        if volume is not None:
            volume[i] = mass[i] / rho[i]


#: -M_a is the identity for a full support; its mean eigenvalue tr(-M_a) / d is about
#: 1/2 at a flat free surface and above 0.24 at the corners of a disordered block in
#: 2D and 3D (tests/unit/test_density_diffusion.py). Below this mean the particle is
#: nearly alone and G_a falls back to rho_a g ...
MIN_RENORMALISATION_MEAN = 0.05
#: ... and so it does where det(-M_a) / (tr(-M_a) / d)^d, 1 for an isotropic support
#: and above 0.6 at those corners, falls below this: the neighbours nearly in a line
MIN_RENORMALISATION_ISOTROPY = 0.1


@njit(parallel=True, fastmath=True, cache=True)
def renormalised_pressure_gradient(axes, fluid, cells, grid, kern, gravity, grad_p):
    """G_a = -M_a^-1 sum_b V_b (P_b - P_a) grad_a W_ab with
    M_a = sum_b V_b grad_a W_ab r_ab^T over the fluid neighbours: the pressure gradient
    of delta-SPH's psi (module docstring; Antuono et al. 2010), exact for a linear
    pressure field on any particle arrangement. Where -M_a is small or nearly singular
    (MIN_RENORMALISATION_MEAN, MIN_RENORMALISATION_ISOTROPY), G_a = rho_a g. Overwrites
    ``grad_p``.

    ``fluid`` = (x, p, rho, mass); the rest as for ``fluid_fluid_rates``."""
    x, p, rho, mass = fluid
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for i in prange(x.shape[0]):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        pi_ = p[i]
        # -M (symmetric) and b = sum_b V_b (P_b - P_a) F r_ab, so G = -M^-1 b = (-M)^-1 b
        m00 = 0.0
        m01 = 0.0
        m02 = 0.0
        m11 = 0.0
        m12 = 0.0
        m22 = 0.0
        b0 = 0.0
        b1 = 0.0
        b2 = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, cell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for s in range(lo, hi):
                    j = cell_order[s]
                    if j == i:
                        continue
                    rx = x[i, 0] - x[j, 0] + sx
                    ry = x[i, 1] - x[j, 1] + sy
                    rz = (x[i, 2] - x[j, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    vf = mass[j] / rho[j] * f
                    dp = vf * (p[j] - pi_)
                    b0 += dp * rx
                    b1 += dp * ry
                    m00 -= vf * rx * rx
                    m01 -= vf * rx * ry
                    m11 -= vf * ry * ry
                    if three:
                        b2 += dp * rz
                        m02 -= vf * rx * rz
                        m12 -= vf * ry * rz
                        m22 -= vf * rz * rz
        # G = (-M)^-1 b by cofactors of the symmetric -M
        c00, c01, c02, c11, c12, c22, det = symmetric_cofactors(m00, m01, m02, m11, m12, m22, three)
        if three:
            mean = (m00 + m11 + m22) / 3.0
            isotropic = det > MIN_RENORMALISATION_ISOTROPY * mean * mean * mean
        else:
            mean = 0.5 * (m00 + m11)
            isotropic = det > MIN_RENORMALISATION_ISOTROPY * mean * mean
        posed = mean > MIN_RENORMALISATION_MEAN and isotropic
        if posed:
            inv = 1.0 / det
            grad_p[i, 0] = (c00 * b0 + c01 * b1 + c02 * b2) * inv
            grad_p[i, 1] = (c01 * b0 + c11 * b1 + c12 * b2) * inv
            if three:
                grad_p[i, 2] = (c02 * b0 + c12 * b1 + c22 * b2) * inv
        else:
            grad_p[i, 0] = rho[i] * gravity[0]
            grad_p[i, 1] = rho[i] * gravity[1]
            if three:
                grad_p[i, 2] = rho[i] * gravity[2]


@njit(parallel=True, fastmath=True, cache=True)
def fluid_fluid_rates(
    axes,
    fluid,
    cells,
    grid,
    kern,
    mats,
    scheme,
    gravity,
    out,
    grad_v,
    shift_out,
    mu,
    heat,
    dH,
    grad_p,
):
    """Fused fluid-fluid pass: continuity, delta-SPH, pressure, Cleary and artificial
    viscosity; overwrites ``drho`` and ``acc`` (gravity included).

    Arguments (tuples built once, physics/pairs.py): ``fluid`` = (x, v, rho, p, P/rho^2,
    mass, material, volume m / rho); ``cells`` = (cell_of, cell_start, cell_order) of the fluid;
    ``grid`` = (ncell, period); ``kern`` = (kernel tag, h, norm, support); ``mats`` =
    (rho0, c_s, pair viscosity 4 mu_a mu_b / (mu_a + mu_b)) per material (pair);
    ``scheme`` = (xi, eta^2, alpha, delta, spacing, Morris viscosity: Morris' term in
    place of Cleary's); ``out`` = (drho, acc).

    Optional parts, each None when off (numba then compiles the pass without them, so
    a physics that is off costs nothing; physics/pairs.py):
    - ``grad_v``: filled with (grad v_a)_kl = sum_b V_b (v_b - v_a)_k (grad_a W_ab)_l
      (viscosity laws);
    - ``shift_out`` = (grad_c, grad_gamma, kernel_sum, free_surface, near_surface): the
      shifting gradient sum_b V_b [1 + 0.2 (W_ab / W(spacing))^4] grad_a W_ab, the
      kernel sum's gradient sum_b V_b grad_a W_ab, the kernel sum sum_b V_b W_ab (self
      included), and near_surface_a = 1 where a neighbour was at the free surface at
      the last step (free_surface_b, physics/shifting.py);
    - ``mu``: per-particle viscosity (viscosity laws, physics/rheology.py); the pair
      viscosity is then 4 mu_a mu_b / (mu_a + mu_b) of the particles' own;
    - ``heat`` = (T, k, phi) per particle and ``dH``: the fluid-fluid conduction of
      physics/thermal.py, fused here because it shares the neighbour loop (a separate
      pass cost 40 % of the step of benchmark case h); overwrites dH/dt [W/kg]. phi is
      the Kirchhoff potential int k dT, or empty when no k varies with T: where given,
      pairs of one material exchange 2 (phi_a - phi_b) in place of
      4 k_a k_b / (k_a + k_b) (T_a - T_b) (thermal.py, "Kirchhoff pairs").
    - ``grad_p``: delta-SPH's renormalised pressure gradient G
      (``renormalised_pressure_gradient``, at the same positions and pressures); None:
      G = rho g (module docstring).
    Terms whose coefficient is zero (delta, every viscosity) are skipped."""
    x, v, rho, p, p_over_rho2, mass, material, volume = fluid
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    rho0, sound_speed, visc_pair = mats
    xi, eta2, alpha, delta, spacing, morris = scheme
    drho, acc = out
    if shift_out is not None:
        # unpacked here, not inside prange: arrays unpacked from a tuple inside the
        # parallel loop lose their writes (numba 0.68; physics/pairs.py)
        grad_c, grad_gamma, kernel_sum, free_surface, near_surface = shift_out
    n = x.shape[0]
    three = len(axes) == 3
    support2 = support * support
    w_self, _ = kernel_wf(kernel, 0.0, norm, h)
    viscous = xi * np.abs(visc_pair).max() > 0.0
    if mu is not None:
        viscous = True
    diffusive = delta > 0.0
    # one sound speed for every material (the usual case): the pair's mean is c_a, and
    # the pair loop skips the neighbour's material lookup (7 % of this pass, case a)
    one_sound_speed = sound_speed.min() == sound_speed.max()
    kirchhoff = False
    if heat is not None:
        kirchhoff = heat[2].shape[0] > 0
    inv_h = 1.0 / h
    w_dx, _ = kernel_wf(kernel, spacing / h, norm, h)
    inv_w_dx = 1.0 / w_dx
    for i in prange(n):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        mi = material[i]
        rhoi = rho[i]
        inv_rho_i = 1.0 / rhoi
        pri = p_over_rho2[i]
        pi_ = p[i]
        ci = sound_speed[mi]
        mui = 0.0
        if mu is not None:
            mui = mu[i]
        temp_i = 0.0
        cond_i = 0.0
        phi_i = 0.0
        if heat is not None:
            temp_i = heat[0][i]
            cond_i = heat[1][i]
            if kirchhoff:
                phi_i = heat[2][i]
        heat_sum = 0.0
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2] if three else 0.0
        vi0 = v[i, 0]
        vi1 = v[i, 1]
        vi2 = v[i, 2] if three else 0.0
        dr = 0.0
        ax = gravity[0]
        ay = gravity[1]
        az = gravity[2]
        diff = delta * h * ci
        inv_c2 = 1.0 / (ci * ci)
        ks = 0.0
        gcx = 0.0
        gcy = 0.0
        gcz = 0.0
        gnx = 0.0
        gny = 0.0
        gnz = 0.0
        near = 0
        g00 = 0.0
        g01 = 0.0
        g02 = 0.0
        g10 = 0.0
        g11 = 0.0
        g12 = 0.0
        g20 = 0.0
        g21 = 0.0
        g22 = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, cell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for s in range(lo, hi):
                    j = cell_order[s]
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
                    inv = 1.0 / (r2 + eta2)
                    dr += mj * ur * f
                    if diffusive:
                        # delta-SPH with the linear part of P removed: (G_a + G_b) . r_ab
                        if grad_p is None:
                            lin = (rhoi + rhoj) * (
                                gravity[0] * rx + gravity[1] * ry + gravity[2] * rz
                            )
                        else:
                            lin = (grad_p[i, 0] + grad_p[j, 0]) * rx + (
                                grad_p[i, 1] + grad_p[j, 1]
                            ) * ry
                            if three:
                                lin += (grad_p[i, 2] + grad_p[j, 2]) * rz
                        psi = (2.0 * (pi_ - p[j]) - lin) * inv_c2
                        dr += diff * volume[j] * psi * r2 * f * inv
                    if grad_v is not None or shift_out is not None:
                        vj = volume[j]
                        gx = vj * f * rx
                        gy = vj * f * ry
                        gz = vj * f * rz
                        if grad_v is not None:
                            # ux = v_a - v_b, so v_b - v_a = -u
                            g00 -= ux * gx
                            g01 -= ux * gy
                            g02 -= ux * gz
                            g10 -= uy * gx
                            g11 -= uy * gy
                            g12 -= uy * gz
                            g20 -= uz * gx
                            g21 -= uz * gy
                            g22 -= uz * gz
                        if shift_out is not None:
                            ks += vj * w
                            rr = w * inv_w_dx
                            anti = 1.0 + 0.2 * rr * rr * rr * rr
                            gcx += anti * gx
                            gcy += anti * gy
                            gcz += anti * gz
                            gnx += gx
                            gny += gy
                            gnz += gz
                            near = max(near, free_surface[j])  # NEAR_FREE_SURFACE
                    if heat is not None:
                        if kirchhoff and material[j] == mi:
                            # one material with k(T): 2 (phi_a - phi_b) (thermal.py)
                            heat_sum += volume[j] * 2.0 * (phi_i - heat[2][j]) * f * r2 * inv
                        else:
                            # Cleary & Monaghan (1999); 0 when either particle has k = 0
                            cond_j = heat[1][j]
                            cond_ij = 4.0 * cond_i * cond_j / max(cond_i + cond_j, 1e-300)
                            heat_sum += volume[j] * cond_ij * (temp_i - heat[0][j]) * f * r2 * inv
                    # pressure, artificial and Cleary viscosity
                    coef = pri + p_over_rho2[j]
                    # approaching pairs only, written without a branch: in a developed
                    # flow the sign of ur is random, and the mispredicted jump cost 26 %
                    # of this pass (benchmark case a after 700 steps)
                    cbar = ci if one_sound_speed else 0.5 * (ci + sound_speed[material[j]])
                    coef -= alpha * cbar * h * min(ur, 0.0) * inv * 2.0 / (rhoi + rhoj)
                    if viscous:
                        if mu is not None:
                            # the seed's harmonic mean of the particles' own viscosities
                            mu2 = 4.0 * mui * mu[j] / max(mui + mu[j], 1e-300)
                        else:
                            mu2 = visc_pair[mi, material[j]]
                        if morris:
                            # Morris et al. (1997), along v_ab (module docstring)
                            mv = volume[j] * mu2 * inv_rho_i * f
                            ax += mv * ux
                            ay += mv * uy
                            az += mv * uz
                        else:
                            coef -= xi * mu2 / (rhoi * rhoj) * ur * inv
                    g = mj * coef * f
                    ax -= g * rx
                    ay -= g * ry
                    az -= g * rz
        drho[i] = dr
        if dH is not None:
            dH[i] = heat_sum / rhoi
        acc[i, 0] = ax
        acc[i, 1] = ay
        if three:
            acc[i, 2] = az
        if grad_v is not None:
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
        if shift_out is not None:
            kernel_sum[i] = ks + mass[i] / rhoi * w_self
            near_surface[i] = near
            grad_c[i, 0] = gcx
            grad_c[i, 1] = gcy
            grad_gamma[i, 0] = gnx
            grad_gamma[i, 1] = gny
            if three:
                grad_c[i, 2] = gcz
                grad_gamma[i, 2] = gnz


class FluidModule(PhysicsModule):
    """The weakly compressible fluid on the seam (physics/module.py): Tait pressure
    before the pass, the fused fluid-fluid pass, particle shifting after the step, and
    the acoustic, force and viscous step limits (physics/timestep.py). With viscosity
    laws (``config.rheology``, physics/rheology.py) the pass takes the per-particle
    viscosity and fills the velocity gradient that the laws' shear rate comes from; the
    viscous step limit is then the rheology module's."""

    name = "fluid"

    def __init__(self, config):
        self.shifting = config.shifting > 0.0
        self.rheology = config.rheology is not None
        #: heat on: the fluid-fluid conduction runs in this pass (physics/thermal.py)
        self.heat = config.heat is not None
        #: some material's k varies with T: same-material pairs use the Kirchhoff form
        self.kirchhoff = self.heat and config.heat.conductivity.varies
        #: some material freezes: its frozen particles are not shifted (``held``)
        self.freezing = self.heat and config.heat.freezing
        #: delta-SPH takes G from ``renormalised_pressure_gradient`` (module docstring)
        self.renormalised = config.delta > 0.0 and config.renormalised_diffusion
        self._empty = np.zeros(0)
        self._empty_mask = np.zeros(0, dtype=bool)

    def fields(self):
        specs = (
            FieldSpec("acc", vector=True, unit="m/s^2"),
            FieldSpec("drho", unit="kg/m^3/s"),
            FieldSpec("p_over_rho2", unit="Pa m^6/kg^2"),
            FieldSpec("volume", unit="m^3 (m^2 in 2D)"),
        )
        if self.rheology:
            specs += (FieldSpec("grad_v", tensor=True, unit="1/s"),)
        if self.renormalised:
            specs += (FieldSpec("grad_p", vector=True, unit="Pa/m"),)
        if self.shifting:
            specs += (
                FieldSpec("grad_c", vector=True, unit="1/m"),
                FieldSpec("grad_gamma", vector=True, unit="1/m"),
                FieldSpec("kernel_sum"),
                FieldSpec("free_surface", dtype=np.int8),
                FieldSpec("near_surface", dtype=np.int8),
            )
        return {"fluid": specs}

    def integrated(self):
        return (("fluid", "rho", "drho"),)

    def moves(self):
        return ("fluid",)

    def velocity_gradient(self, fluid):
        """The velocity gradient the pair passes fill, or None when nothing needs it."""
        return fluid["grad_v"] if self.rheology else None

    def shifting_arrays(self, fluid):
        """(grad_c, grad_gamma, kernel_sum, free_surface, near_surface) of shifting, or
        None when it is off."""
        if self.shifting:
            return tuple(fluid[name] for name in SHIFTING_FIELDS)
        return None

    def heat_arrays(self, fluid):
        """(T, k, phi) of the fused conduction, phi empty unless k varies with T; or
        None when heat is off."""
        if not self.heat:
            return None
        phi = fluid["kirchhoff"] if self.kirchhoff else self._empty
        return fluid["temperature"], fluid["conductivity"], phi

    def particle_viscosity(self, fluid):
        """The per-particle viscosity [Pa s] with viscosity laws, else None."""
        return fluid["viscosity"] if self.rheology else None

    def prepare(self, sim, time):
        fluid = sim.state.fluid
        mats = sim.config.materials
        tait_pressure(
            fluid["rho"],
            fluid["material"],
            mats.rho0,
            mats.b_coef,
            mats.gamma,
            mats.p_background,
            fluid["p"],
            fluid["p_over_rho2"],
            fluid["mass"],
            fluid["volume"],
        )

    def rates(self, sim, time):
        cfg = sim.config
        fluid = sim.state.fluid
        mats = cfg.materials
        cells = sim.fluid_cells
        grad_p = None
        if self.renormalised:
            grad_p = fluid["grad_p"]
            renormalised_pressure_gradient(
                sim.axes,
                (fluid["x"], fluid["p"], fluid["rho"], fluid["mass"]),
                (cells.cell_of, cells.cell_start, cells.cell_order),
                sim.grid_tuple,
                cfg.kern,
                cfg.gravity_at(time),
                grad_p,
            )
        fluid_fluid_rates(
            sim.axes,
            (
                fluid["x"],
                fluid["v"],
                fluid["rho"],
                fluid["p"],
                fluid["p_over_rho2"],
                fluid["mass"],
                fluid["material"],
                fluid["volume"],
            ),
            (cells.cell_of, cells.cell_start, cells.cell_order),
            sim.grid_tuple,
            cfg.kern,
            (mats.rho0, mats.sound_speed, mats.visc_pair),
            cfg.scheme,
            cfg.gravity_at(time),
            (fluid["drho"], fluid["acc"]),
            self.velocity_gradient(fluid),
            self.shifting_arrays(fluid),
            self.particle_viscosity(fluid),
            self.heat_arrays(fluid),
            fluid["denthalpy"] if self.heat else None,
            grad_p,
        )

    def finish(self, sim):
        if not self.shifting:
            return
        fluid = sim.state.fluid
        if not len(fluid):
            return
        vmax, _, _ = max_norms(fluid["v"], fluid["acc"])
        coef = shifting_coefficient(sim.config.shifting, sim.config.h, vmax, sim.state.dt)
        apply_shifting(fluid["x"], self.shifting_arrays(fluid), coef, sim.config.h, self.held(sim))
        sim.remove_exits()

    def held(self, sim) -> np.ndarray:
        """The fluid particles that shifting leaves in place: those in an inlet's buffer
        (their velocity is imposed) and those frozen by solidification (physics/thermal.py
        ``freeze``); an empty array when there are none of either kind."""
        cfg = sim.config
        fluid = sim.state.fluid
        held = self._empty_mask
        if cfg.inlets:
            held = in_buffers(sim.state, cfg.inlets, sim.state.time)
        if self.freezing:
            frozen = cfg.heat.frozen(fluid["solid_fraction"], fluid["material"])
            held = frozen | held if len(held) else frozen
        return held

    def dt_limit(self, sim):
        cfg = sim.config
        fluid = sim.state.fluid
        if not len(fluid):
            # before an inlet's first layer: the acoustic step, so that the inlet emits
            # layer by layer (a heat limit alone let one step emit 54 layers)
            return cfg.h / cfg.c_max if cfg.c_max > 0.0 else math.inf
        vmax, amax = sim.fluid_norms
        nu_max = 0.0 if self.rheology else cfg.nu_max
        return stable_dt_limit(cfg.h, cfg.c_max, nu_max, vmax, amax)
