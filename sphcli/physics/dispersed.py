"""Two-way coupling of dispersed points (grains, bubbles) with the SPH fluid.

A dispersed point i (centre x_i, velocity v_i, diameter d_i, volume V_i) is smaller
than the fluid's kernel and is not resolved by it (unresolved CFD-DEM in SPH form;
e.g. Robinson, Ramaioli & Luding, Int. J. Multiphase Flow 59 (2014) 121). At every
rate evaluation the fluid is sampled at the points with the fluid's kernel W and cell
list (``sample_fluid``), over the fluid particles j (V_j = m_j / rho_j):

    rho_f, u_f, mu_f = sum_j V_j W_ij (rho, v, mu)_j / sum_j V_j W_ij        (Shepard)
    (p_i, grad p_i)  = the kernel-weighted linear fit of p: the minimiser of
                       sum_j V_j W_ij (p_j - p_i - grad p_i . (x_j - x_i))^2,
                       exact for a linear pressure (hydrostatic) next to walls and the
                       free surface alike; the plain Shepard mean, grad p = 0, where the
                       fit is singular (fewer neighbours than unknowns)

and the local fluid fraction from the points themselves,
eps_i = 1 - sum_k V_k W(x_i - x_k), floored at ``EPS_MIN`` (``fluid_fraction``).

The force on a point (``coupling_force``) is drag plus the pressure-gradient
(buoyancy) force, F_i = F_d - V_i grad p_i, with the drag of the relative velocity
u_r = u_f - v_i:

``schiller_naumann`` (Schiller & Naumann, Z. Ver. Dtsch. Ing. 77 (1933) 318):
    F_d = (pi d^2 / 8) C_d rho_f |u_r| u_r,  C_d = 24 / Re (1 + 0.15 Re^0.687)
    (Re < 1000, else 0.44),  Re = rho_f d |u_r| / mu_f
``di_felice`` (Di Felice, Int. J. Multiphase Flow 20 (1994) 153; the voidage
function with the Schiller-Naumann C_d, so that eps = 1 is Schiller-Naumann):
    F_d = (pi d^2 / 8) C_d(Re) rho_f eps^2 |u_r| u_r eps^(-chi),  Re = eps rho_f d |u_r| / mu_f
    chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)

Both are written as F_d = 3 pi mu d f u_r with f = C_d Re / 24 so that u_r = 0 is
no special case.

The fluid takes the reaction -F_i (``scatter_reaction``), shared among the fluid
particles around the point with the normalised weights W_ij / sum_k W_ik: particle j
gains the acceleration -F_i W_ij / (m_j sum_k W_ik), so sum_j m_j a_j = -F_i to
round-off and fluid plus points conserve momentum (a point with no fluid in its
kernel takes no force). The scatter is serial (several points share fluid particles);
the samples are gathers, parallel over the points.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from sphcli.physics.kernels import kernel_wf
from sphcli.physics.pairs import cell_coords, neighbour_row

SCHILLER_NAUMANN = 0
DI_FELICE = 1
DRAG_CLOSURES = {"schiller_naumann": SCHILLER_NAUMANN, "di_felice": DI_FELICE}

#: the floor of the fluid fraction of a dense packing (eps^-chi grows without bound)
EPS_MIN = 0.2

#: columns of a sample: rho_f, mu_f, p, then u_f (dim), grad p (dim) and the kernel sum
RHO, MU, PRESSURE, VELOCITY = 0, 1, 2, 3


@njit(parallel=True, cache=True)
def sample_fluid(axes, points, fluid, cells, grid, kern, out):
    """The fluid at the points (module docstring): each row of ``out`` (n, 4 + 2 dim)
    holds rho_f, mu_f, p, u_f and grad p (columns ``RHO``, ``MU``, ``PRESSURE``,
    ``VELOCITY``, then grad p from 3 + dim) and last the kernel sum sum_j W_ij (0: no
    fluid around the point).

    ``points`` = (x (n, dim), cell of each point on the fluid ``grid``); ``fluid`` =
    (x, v, rho, p, mass, mu per particle); ``cells`` = (cell_start, cell_order) of
    the fluid."""
    px, pcell = points
    fx, fv, frho, fp, fmass, fmu = fluid
    cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    dim = len(axes)
    support2 = support * support
    inv_h = 1.0 / h
    for i in prange(px.shape[0]):
        cx, cy, cz = cell_coords(pcell[i], ncell)
        a = np.zeros((dim + 1, dim + 1))
        b = np.zeros(dim + 1)
        wsum = 0.0
        vw = 0.0
        rho = 0.0
        mu = 0.0
        u = np.zeros(dim)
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
                    # x_j - x_i (nearest image)
                    dx = fx[j, 0] - px[i, 0] - sx
                    dy = fx[j, 1] - px[i, 1] - sy
                    dz = (fx[j, 2] - px[i, 2] - sz) if three else 0.0
                    r2 = dx * dx + dy * dy + dz * dz
                    if r2 >= support2:
                        continue
                    w, _ = kernel_wf(kernel, math.sqrt(r2) * inv_h, norm, h)
                    vol = fmass[j] / frho[j]
                    vwj = vol * w
                    wsum += w
                    vw += vwj
                    rho += vwj * frho[j]
                    mu += vwj * fmu[j]
                    for d in range(dim):
                        u[d] += vwj * fv[j, d]
                    # the weighted linear fit: rows (1, x_j - x_i)
                    basis = (1.0, dx * inv_h, dy * inv_h, dz * inv_h)
                    for r in range(dim + 1):
                        b[r] += vwj * basis[r] * fp[j]
                        for c in range(dim + 1):
                            a[r, c] += vwj * basis[r] * basis[c]
        out[i, :] = 0.0
        out[i, out.shape[1] - 1] = wsum
        if vw <= 0.0:
            continue
        out[i, RHO] = rho / vw
        out[i, MU] = mu / vw
        for d in range(dim):
            out[i, VELOCITY + d] = u[d] / vw
        out[i, PRESSURE] = b[0] / vw
        # a is scaled by h, so its determinant is dimensionless (order 1 in the bulk)
        if abs(np.linalg.det(a / vw)) > 1.0e-6:
            sol = np.linalg.solve(a, b)
            out[i, PRESSURE] = sol[0]
            for d in range(dim):
                out[i, VELOCITY + dim + d] = sol[d + 1] * inv_h


@njit(parallel=True, cache=True)
def fluid_fraction(axes, x, volume, cells, grid, kern, eps_min, out):
    """eps_i = max(1 - sum_k V_k W(x_i - x_k), ``eps_min``) of the points ``x`` binned
    in ``cells`` = (cell_of, cell_start, cell_order) on the fluid ``grid``."""
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for i in prange(x.shape[0]):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        solid = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, cell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    k = cell_order[slot]
                    rx = x[i, 0] - x[k, 0] + sx
                    ry = x[i, 1] - x[k, 1] + sy
                    rz = (x[i, 2] - x[k, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    w, _ = kernel_wf(kernel, math.sqrt(r2) * inv_h, norm, h)
                    solid += volume[k] * w
        out[i] = max(1.0 - solid, eps_min)


@njit(cache=True, inline="always")
def drag_factor(closure, re, eps):
    """f = C_d Re / 24 times the voidage factor eps^(1 - chi) of ``di_felice`` (module
    docstring), so that F_d = 3 pi mu d f u_r."""
    f = 1.0 + 0.15 * re**0.687 if re < 1000.0 else 0.44 * re / 24.0
    if closure == DI_FELICE:
        chi = 3.7
        if re > 0.0:
            t = 1.5 - math.log10(re)
            chi = 3.7 - 0.65 * math.exp(-0.5 * t * t)
        f *= eps ** (1.0 - chi)
    return f


@njit(parallel=True, cache=True)
def coupling_force(closure, v, diameter, share, sample, eps, out):
    """F_i = s_i (3 pi mu d f u_r - V_i grad p) (module docstring) [N] of every point
    from its ``sample`` (``sample_fluid``) and fluid fraction ``eps``; 0 for a point
    without fluid around it. ``share`` s_i is the point's part of a body that several
    points stand for (the spheres of a rod of spheres, each 1 / k of the drag and
    volume of the rod's volume-equivalent sphere of ``diameter``; 1 for a lone point).
    ``out`` (n, dim)."""
    dim = v.shape[1]
    grad = VELOCITY + dim
    for i in prange(v.shape[0]):
        out[i, :] = 0.0
        if sample[i, sample.shape[1] - 1] <= 0.0:
            continue
        d = diameter[i]
        rho = sample[i, RHO]
        mu = sample[i, MU]
        speed = 0.0
        for k in range(dim):
            ur = sample[i, VELOCITY + k] - v[i, k]
            speed += ur * ur
        speed = math.sqrt(speed)
        e = eps[i] if closure == DI_FELICE else 1.0
        re = e * rho * d * speed / mu if mu > 0.0 else 0.0
        coef = 3.0 * math.pi * mu * d * drag_factor(closure, re, e)
        if mu <= 0.0:
            # an inviscid fluid: the quadratic drag alone
            coef = math.pi * d * d / 8.0 * 0.44 * rho * speed
        volume = math.pi * d * d * d / 6.0
        for k in range(dim):
            ur = sample[i, VELOCITY + k] - v[i, k]
            out[i, k] = share[i] * (coef * ur - volume * sample[i, grad + k])


@njit(cache=True)
def scatter_reaction(axes, points, force, fluid, cells, grid, kern, acc):
    """The reaction -F_i of every point to the fluid particles around it with the
    normalised weights of the module docstring: adds into the fluid's ``acc``.

    ``points`` = (x, cell on the fluid grid); ``fluid`` = (x, mass); ``cells`` =
    (cell_start, cell_order) of the fluid. Serial: points share fluid particles. The
    kernel sums sum_k W_ik are those of ``sample_fluid``'s last column, bit for bit;
    ``scatter_shared`` takes them from there."""
    n = points[0].shape[0]
    wsum = np.zeros(n)
    _sweep(axes, points, force, wsum, fluid, cells, grid, kern, acc, True)
    _sweep(axes, points, force, wsum, fluid, cells, grid, kern, acc, False)


@njit(cache=True)
def scatter_shared(axes, points, force, wsum, fluid, cells, grid, kern, acc):
    """``scatter_reaction`` with the kernel sums ``wsum`` (n,) sum_k W_ik of the points
    given (``sample_fluid``'s last column): one neighbour sweep instead of two."""
    _sweep(axes, points, force, wsum, fluid, cells, grid, kern, acc, False)


@njit(cache=True)
def _sweep(axes, points, force, wsum, fluid, cells, grid, kern, acc, sums):
    """One sweep of ``scatter_reaction``: the kernel sums into ``wsum`` (``sums``), or
    the shares -F_i W_ij / (m_j wsum_i) into ``acc``."""
    px, pcell = points
    fx, fmass = fluid
    cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    three = len(axes) == 3
    dim = len(axes)
    support2 = support * support
    inv_h = 1.0 / h
    for i in range(px.shape[0]):
        if not sums and wsum[i] <= 0.0:
            continue
        cx, cy, cz = cell_coords(pcell[i], ncell)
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
                    dx = px[i, 0] - fx[j, 0] + sx
                    dy = px[i, 1] - fx[j, 1] + sy
                    dz = (px[i, 2] - fx[j, 2] + sz) if three else 0.0
                    r2 = dx * dx + dy * dy + dz * dz
                    if r2 >= support2:
                        continue
                    w, _ = kernel_wf(kernel, math.sqrt(r2) * inv_h, norm, h)
                    if sums:
                        wsum[i] += w
                        continue
                    share = w / (wsum[i] * fmass[j])
                    for d in range(dim):
                        acc[j, d] -= force[i, d] * share
