"""Wall boundaries: the fluid-wall relation.

Wall particles sit on the lattice behind a wall's surface, in as many layers as the
kernel support needs. Two methods (case key ``boundary.method``):

``wall_force`` (default; the seed: "solid boundaries are typically implemented
using wall forces"): the wall repels fluid along its normal with a Lennard-Jones-type
force in the distance s from the wall surface (Monaghan, JCP 110 (1994) 399),

    psi(s) = D [(r0 / s)^12 - (r0 / s)^4] / s       for s < r0,  D = K c_s^2,

with r0 = half a spacing (where the first fluid row rests) and
K = ``numerics.wall_force_strength``. Each wall particle k knows its inward normal n_k
and its depth d_k behind the surface, so it sees fluid particle a at
s_ak = (x_a - x_k) . n_k - d_k; the force on a is the kernel-weighted mean

    a_a += sum_k W_ak psi(s_ak) n_k / sum_k W_ak,

which is the same everywhere along a flat wall (no ripple between wall particles,
unlike a force summed per particle, see Monaghan & Kajtar, CPC 180 (2009) 1811) and
grows without bound as s -> 0, so no particle crosses a wall at any speed the time-step
limit resolves. Wall particles carry no pressure.

``dynamic_particles`` (Crespo et al., CMC 5 (2007) 173; the DualSPHysics default):
wall particles obey continuity and the equation of state like fluid, are fixed (or
moved by prescribed motion), and push back through the pressure term.

Both: no-slip walls enter the viscous terms with the velocity 2 v_wall - v~_k, where
v~_k is the Shepard average of the fluid velocity around wall particle k (Adami, Hu &
Adams, JCP 231 (2012) 7057), so the discrete shear stress vanishes at the wall surface
and not half a spacing behind it; free-slip walls leave out the viscous terms. The
wall-gathers-fluid pass computes v~_k (and, for dynamic particles, d rho_k / dt).
"""

import numpy as np
from numba import njit, prange

from sphcli.physics.kernels import kernel_wf
from sphcli.physics.pairs import cell_coords, wrap_cell

WALL_FORCE = 0
DYNAMIC_PARTICLES = 1
BOUNDARY_METHODS = {"wall_force": WALL_FORCE, "dynamic_particles": DYNAMIC_PARTICLES}


@njit(parallel=True, fastmath=True, cache=True)
def wall_gather_fluid(
    xw,
    vw,
    drho_w,
    xf,
    vf,
    rhof,
    massf,
    cell_of_w,
    fcell_start,
    fcell_order,
    ncell,
    period,
    kernel,
    h,
    norm,
    support,
    with_continuity,
    v_shepard,
):
    """Per wall particle: Shepard fluid velocity v~ (``v_shepard``) and, when
    ``with_continuity``, d rho / dt = sum_f m_f (v_w - v_f) . grad W (``drho_w``).
    A wall particle with no fluid neighbour gets v~ = its own velocity."""
    n, dim = xw.shape
    three = dim == 3
    zlo = -1 if three else 0
    zhi = 2 if three else 1
    support2 = support * support
    for k in prange(n):
        cx, cy, cz = cell_coords(cell_of_w[k], ncell)
        wsum = 0.0
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        dr = 0.0
        for oz in range(zlo, zhi):
            kz, sz, okz = wrap_cell(cz + oz, ncell[2], period[2])
            if not okz:
                continue
            for oy in range(-1, 2):
                ky, sy, oky = wrap_cell(cy + oy, ncell[1], period[1])
                if not oky:
                    continue
                for ox in range(-1, 2):
                    kx, sx, okx = wrap_cell(cx + ox, ncell[0], period[0])
                    if not okx:
                        continue
                    c = kx + ncell[0] * (ky + ncell[1] * kz)
                    for s in range(fcell_start[c], fcell_start[c + 1]):
                        i = fcell_order[s]
                        rx = xw[k, 0] - xf[i, 0] + sx
                        ry = xw[k, 1] - xf[i, 1] + sy
                        rz = (xw[k, 2] - xf[i, 2] + sz) if three else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        if r2 >= support2:
                            continue
                        w, f = kernel_wf(kernel, np.sqrt(r2) / h, norm, h)
                        vol = massf[i] / rhof[i]
                        wsum += vol * w
                        s0 += vol * w * vf[i, 0]
                        s1 += vol * w * vf[i, 1]
                        if three:
                            s2 += vol * w * vf[i, 2]
                        if with_continuity:
                            ux = vw[k, 0] - vf[i, 0]
                            uy = vw[k, 1] - vf[i, 1]
                            uz = (vw[k, 2] - vf[i, 2]) if three else 0.0
                            dr += massf[i] * (ux * rx + uy * ry + uz * rz) * f
        if wsum > 0.0:
            v_shepard[k, 0] = s0 / wsum
            v_shepard[k, 1] = s1 / wsum
            if three:
                v_shepard[k, 2] = s2 / wsum
        else:
            for d in range(dim):
                v_shepard[k, d] = vw[k, d]
        if with_continuity:
            drho_w[k] = dr


@njit(parallel=True, fastmath=True, cache=True)
def fluid_wall_rates(
    x,
    v,
    rho,
    p_over_rho2,
    material,
    xw,
    vw,
    v_shepard,
    rhow,
    p_over_rho2_w,
    massw,
    slip,
    method,
    normal,
    depth,
    wcell_start,
    wcell_order,
    cell_of,
    ncell,
    period,
    kernel,
    h,
    norm,
    support,
    r0,
    force_d,
    sound_speed,
    viscosity,
    xi,
    eta2,
    alpha,
    drho,
    acc,
):
    """Fluid particles gather from wall particles; adds into ``drho`` and ``acc``.

    ``method[k]`` is WALL_FORCE or DYNAMIC_PARTICLES (module docstring) and ``slip[k]``
    is 1 for free-slip wall particles, per wall particle so bodies may differ. The
    wall's viscous partner velocity is 2 v_w - v~ (Adami et al. 2012) and its viscosity
    that of the fluid particle.
    """
    n, dim = x.shape
    three = dim == 3
    zlo = -1 if three else 0
    zhi = 2 if three else 1
    support2 = support * support
    s_min = 0.05 * r0
    for i in prange(n):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        mi = material[i]
        rhoi = rho[i]
        ci = sound_speed[mi]
        visc = 2.0 * viscosity[mi]
        dr = 0.0
        ax = 0.0
        ay = 0.0
        az = 0.0
        wsum = 0.0
        fx = 0.0
        fy = 0.0
        fz = 0.0
        for oz in range(zlo, zhi):
            kz, sz, okz = wrap_cell(cz + oz, ncell[2], period[2])
            if not okz:
                continue
            for oy in range(-1, 2):
                ky, sy, oky = wrap_cell(cy + oy, ncell[1], period[1])
                if not oky:
                    continue
                for ox in range(-1, 2):
                    kx, sx, okx = wrap_cell(cx + ox, ncell[0], period[0])
                    if not okx:
                        continue
                    c = kx + ncell[0] * (ky + ncell[1] * kz)
                    for slot in range(wcell_start[c], wcell_start[c + 1]):
                        k = wcell_order[slot]
                        rx = x[i, 0] - xw[k, 0] + sx
                        ry = x[i, 1] - xw[k, 1] + sy
                        rz = (x[i, 2] - xw[k, 2] + sz) if three else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        if r2 >= support2:
                            continue
                        w, f = kernel_wf(kernel, np.sqrt(r2) / h, norm, h)
                        mk = massw[k]
                        inv = 1.0 / (r2 + eta2)
                        # relative velocity to the wall itself (continuity, artificial viscosity)
                        ux = v[i, 0] - vw[k, 0]
                        uy = v[i, 1] - vw[k, 1]
                        uz = (v[i, 2] - vw[k, 2]) if three else 0.0
                        ur = ux * rx + uy * ry + uz * rz
                        coef = 0.0
                        if method[k] == 1:
                            rhok = rhow[k]
                            dr += mk * ur * f
                            coef += p_over_rho2[i] + p_over_rho2_w[k]
                        else:
                            rhok = rhoi
                            nz = normal[k, 2] if three else 0.0
                            dist = rx * normal[k, 0] + ry * normal[k, 1] + rz * nz - depth[k]
                            wsum += w
                            if dist < r0:
                                q = r0 / max(dist, s_min)
                                q4 = q * q * q * q
                                fr = w * force_d * (q4 * q4 * q4 - q4) / max(dist, s_min)
                                fx += fr * normal[k, 0]
                                fy += fr * normal[k, 1]
                                fz += fr * nz
                        if ur < 0.0:
                            coef -= alpha * ci * h * ur * inv * 2.0 / (rhoi + rhok)
                        if slip[k] == 0:
                            # no-slip: mirrored velocity 2 v_w - v~ as viscous partner
                            wx = v[i, 0] - (2.0 * vw[k, 0] - v_shepard[k, 0])
                            wy = v[i, 1] - (2.0 * vw[k, 1] - v_shepard[k, 1])
                            wz = (v[i, 2] - (2.0 * vw[k, 2] - v_shepard[k, 2])) if three else 0.0
                            wr = wx * rx + wy * ry + wz * rz
                            coef -= xi * visc / (rhoi * rhok) * wr * inv
                        g = mk * coef * f
                        ax -= g * rx
                        ay -= g * ry
                        az -= g * rz
        if wsum > 0.0:
            ax += fx / wsum
            ay += fy / wsum
            az += fz / wsum
        drho[i] += dr
        acc[i, 0] += ax
        acc[i, 1] += ay
        if three:
            acc[i, 2] += az
