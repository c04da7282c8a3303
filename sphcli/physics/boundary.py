"""Wall boundaries: the fluid-wall relation.

Wall particles sit on the lattice behind a wall's surface, in as many layers as the
kernel support needs. Three methods (case key ``boundary.method``, default
``numerics.boundary``):

``wall_force`` (the seed: "solid boundaries are typically implemented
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
limit resolves. Wall particles carry no pressure. Not the default: next to a repulsive
wall the truncated kernel pulls the first fluid rows toward it with several hundred
m/s^2 at 0.6 m depth, which only this force balances, and a resting tank settles far
more slowly than with dynamic particles (10 % pressure error at t = 2 s against 0.2 %).

``dynamic_particles`` (Crespo et al., CMC 5 (2007) 173; DualSPHysics' default):
wall particles obey continuity and the equation of state like fluid, are fixed (or
moved by prescribed motion), and push back through the pressure term. Their density is
floored at the rest density (as DualSPHysics does for its boundary particles): a wall
particle that fluid only leaves, such as the wall next to an inlet, would otherwise
fall far below rho0 and suck fluid through the wall with its negative pressure (seen:
rho = 150 kg/m^3 and fluid breaking out of an inlet channel at t = 0.5 s).

``mdbc`` (modified dynamic boundary, English et al., Comput. Part. Mech. 9 (2022) 1):
wall particles push back through the pressure term as dynamic particles do, but each
rate evaluation takes their density from the fluid at the wall particle's ghost node
x_g = x_k + 2 d_k n_k, mirrored through the wall surface, by a first-order corrected
interpolation continued back to x_k (``mdbc_wall_density``). Where the ghost node has
no fluid around it (a splash, fluid arriving at a corner) the particle uses the
density its continuity integrates, ``rho_continuity``, as a dynamic particle does
(every pressured wall particle integrates it; ``rho`` is the density the rates use).
The wall's pressure is then the fluid's own, extrapolated: fluid rests on the wall
with its lattice's half-spacing offset instead of the gap of about a spacing that a
dynamic wall's density rise holds open where fluid arrives (measured, the inlet
channel of tests/validation/inlet_channel: 451 particles of the filled 450 at
0.985 m/s and a wall gap of 0.003 dx, against 314 particles at 1.46 m/s and 1.9 dx on
dynamic particles). The density is floored at rho0 as for dynamic particles. A
two-sided particle of a thin wall has fluid on both sides and one ghost node cannot
serve both: those particles are dynamic (setup.build_walls).

Thin walls (a plate, a baffle, a shell thinner than the layers the kernel support
needs, down to one particle layer) hold fluid on both sides: their particles are
two-sided. Each knows, besides its normal n_k and depth d_k, the depth b_k behind the
far surface (``back``, 0 for one-sided particles; geometry.lattice.wall_back_depth).
A fluid particle behind it, (x_a - x_k) . n_k < 0, sees it with normal -n_k and depth
b_k (``wall_side``), so the wall force pushes fluid back on whichever side it is,
and the no-slip extrapolation uses the distance to the near surface. Dynamic
particles of a thin wall need nothing more: the pressure term is isotropic, and a
30 m/s jet against a one-spacing plate stays in front of it
(tests/validation/no_leak). Fluid on both sides of a plate thinner than the kernel
support still interacts through it in the fluid-fluid pass (weakly: the pair is
at least two spacings apart).

All three: the artificial viscosity of a fluid-wall pair acts on the wall-normal
part of the relative velocity only, so it damps impacts but is no friction along a
wall (``fluid_wall_pair``). No-slip walls enter the viscous terms with the velocity
Morris, Fox & Zhu (JCP 136 (1997) 214) extrapolate for each fluid-wall pair from the
fluid particle a at distance d_a from the surface to wall particle k at depth d_k
behind it,

    v_k = v_w - (d_k / d_a) (v_a - v_w),   so   v_a - v_k = beta (v_a - v_w),
    beta = 1 + d_k / max(d_a, r0 / 2),

with v_w the wall's velocity at its surface in front of k: v_k + d_k Omega x n_k for a
wall turning at Omega (``DV_DN``; Morris' term, physics/fluid.py). On a turning wall
the particle's own velocity is that of a point d_k behind the surface, and with it a
liquid spun up in a drum turned 3.5 % faster than the drum (0.32 % with v_w; Cleary's
central term, along r_ak, does not see it: (Omega x r_ak) . r_ak = 0, and keeps v_k),

which continues a linear velocity profile through the wall exactly, so the discrete
shear stress is that of a no-slip surface at the wall and not half a spacing behind it
(the floor on d_a, a quarter spacing, keeps beta bounded for a particle pressed onto
the wall; with it the Poiseuille and Couette validations are stable at the viscous
time-step limit of integrator.py). Free-slip walls leave out the viscous terms. The
wall-gathers-fluid pass computes d rho_k / dt for dynamic particles.

The wall kernels are compiled without fastmath. With it, the code numba compiled afresh
and the code it loaded from its cache summed differently, so a run's result depended
on whether its kernels were cached: d rho / dt of the walls 1 ulp apart after one step
of benchmark case a (``wall_continuity``), and in case m (``mdbc_wall_density``) and
3D case c (``fluid_wall_rates``) within 60 and 30 steps. With the Tait pressure's
P / rho^2 written as P (1 / rho)^2 (tried), the corner throw of tests/validation/no_leak
leaked one particle of 512 when compiled afresh and none from the cache. Without it
every field agrees over those steps in cases a, m and c (n, h and s agreed with
fastmath left in their kernels). It costs the fluid-wall pass about a third of its
time, 1.5 % of case a's step (2026-12-25).
"""

import numpy as np
from numba import njit, prange

from sphcli.physics.fluid import tait_pressure
from sphcli.physics.kernels import kernel_wf
from sphcli.physics.module import FieldSpec, PhysicsModule
from sphcli.physics.pairs import cell_coords, neighbour_row, spread_index, spread_slots
from sphcli.physics.shifting import NEAR_WALL
from sphcli.solver.neighbours import CellList, wrap_periodic

WALL_FORCE = 0
DYNAMIC_PARTICLES = 1
MDBC = 2
BOUNDARY_METHODS = {
    "wall_force": WALL_FORCE,
    "dynamic_particles": DYNAMIC_PARTICLES,
    "mdbc": MDBC,
}
#: below this Shepard sum sum_j V_j W_gj a ghost node has no fluid around it
MDBC_MIN_KERNEL_SUM = 0.1
#: below this determinant of the ghost node's moment matrix (dimensionless: each
#: row scaled by h has its column scaled by 1 / h) the first-order solution is ill
#: posed and the ghost node takes the Shepard density
MDBC_MIN_DETERMINANT = 1.0e-3


@njit(cache=True, inline="always")
def wall_side(proj, depth_k, back_k):
    """(side, depth) of wall particle k as seen by a fluid particle a.

    ``proj`` = (x_a - x_k) . n_k. One-sided particles (``back_k`` = 0) always face
    along n_k at depth d_k. A two-sided particle of a thin wall (``back_k`` > 0,
    geometry.lattice.wall_back_depth) seen from behind (proj < 0) faces along -n_k at
    depth b_k behind the far surface.
    """
    if back_k > 0.0 and proj < 0.0:
        return -1.0, back_k
    return 1.0, depth_k


@njit(cache=True, inline="always")
def weighted_wall_force(w, dist, r0, force_d):
    """W psi(s) of the module docstring's wall force at the distance ``dist`` from the
    wall surface: D [(r0 / s)^12 - (r0 / s)^4] / s below r0 (s floored at r0 / 20),
    else 0. Shared by the fluid-wall relation and the solids' wall contact."""
    if dist >= r0:
        return 0.0
    s = max(dist, 0.05 * r0)
    q = r0 / s
    q4 = q * q * q * q
    return w * force_d * (q4 * q4 * q4 - q4) / s


@njit(cache=True, inline="always")
def coulomb_friction(ux, uy, uz, nx, ny, nz, an, mu, dt):
    """The Coulomb friction acceleration (tx, ty, tz) of a particle sliding at the
    velocity u relative to a wall whose contact pushes it with |a_n| = ``an`` along
    the unit normal n: a_t = -min(mu |a_n|, |u_t| / dt) u_t / |u_t|, u_t = u - (u . n) n
    (the cap stops a sliding particle within one step, and never reverses it). Shared by
    the solids' and the rigid bodies' wall contact."""
    un = ux * nx + uy * ny + uz * nz
    tx = ux - un * nx
    ty = uy - un * ny
    tz = uz - un * nz
    ut = np.sqrt(tx * tx + ty * ty + tz * tz)
    if ut <= 0.0 or mu <= 0.0 or an <= 0.0:
        return 0.0, 0.0, 0.0
    at = min(mu * an, ut / dt)
    return -at * tx / ut, -at * ty / ut, -at * tz / ut


@njit(cache=True, inline="always")
def fluid_wall_pair(
    dynamic,
    no_slip,
    pr_a,
    pr_k,
    rho_a,
    rho_k,
    c_a,
    visc_a,
    depth_k,
    dist,
    ur,
    ur_normal,
    inv,
    w,
    r0,
    force_d,
    alpha,
    xi,
    morris,
    h,
):
    """The terms of one fluid-wall pair, shared by ``fluid_wall_rates`` and
    ``wall_reaction`` so the fluid's accelerations and the wall's reaction stay equal.

    Returns (C, w psi, rho_k', M): the fluid particle a gets -m_k C grad_a W_ak
    + m_k M F_ak (v_a - v_w), v_w the wall's velocity at its surface (``DV_DN``). C
    holds the pressure (dynamic particles), artificial viscosity and Cleary's no-slip
    viscosity; M is Morris' no-slip viscosity when ``morris`` (physics/fluid.py; else
    0); a wall-force particle adds w psi(s_ak) n_k to the kernel-weighted mean of the
    module docstring. rho_k' is the wall density the pair uses (its own for dynamic
    particles, the fluid's for wall-force ones). ``visc_a`` is 2 mu_a. ``ur`` is
    (v_a - v_k) . r_ak and ``ur_normal`` its wall-normal part ((v_a - v_k) . n_k)
    (r_ak . n_k): the artificial viscosity acts on that alone, so that it damps the
    approach to a wall but is no friction along it. On the full ur it held back the
    dam-break front of tests/validation/dam_break on mDBC walls, which the fluid
    touches: 5.7 % behind Martin & Moyce at T = 2.95, against 3.2 % on the normal part.
    The tangential shear of a no-slip wall is the physical viscosity's.
    """
    coef = 0.0
    wpsi = 0.0
    if dynamic:
        rhok = rho_k
        coef += pr_a + pr_k
    else:
        rhok = rho_a
        wpsi = weighted_wall_force(w, dist, r0, force_d)
    # approaching pairs only, branch-free (see fluid.py)
    coef -= alpha * c_a * h * min(ur_normal, 0.0) * inv * 2.0 / (rho_a + rhok)
    along = 0.0
    if no_slip:
        # Morris' extrapolated wall velocity: v_a - v_k = beta (v_a - v_w)
        beta = 1.0 + depth_k / max(dist, 0.5 * r0)
        if morris:
            along = visc_a / (rho_a * rhok) * beta
        else:
            coef -= xi * visc_a / (rho_a * rhok) * beta * ur * inv
    return coef, wpsi, rhok, along


@njit(parallel=True, cache=True)
def floor_wall_density(rho, material, rho0):
    """rho_k = max(rho_k, rho0) for dynamic wall particles (module docstring)."""
    for k in prange(rho.shape[0]):
        r0 = rho0[material[k]]
        if rho[k] < r0:
            rho[k] = r0


@njit(parallel=True, cache=True)
def wall_continuity(axes, wall, fluid, cells, grid, kern, drho_w):
    """Dynamic and mDBC wall particles: d rho_k / dt = sum_f m_f (v_k - v_f) . grad_k W_kf
    (0 for wall-force particles, which carry no density; mDBC particles keep the
    integrated density only where their ghost node has no fluid, ``mdbc_wall_density``).

    ``wall`` = (x, v, method) of the walls, ``fluid`` = (x, v, mass), ``cells`` = (cell_of of
    the walls, cell_start and cell_order of the fluid); ``grid``, ``kern`` as in
    physics/pairs.py."""
    xw, vw, method = wall
    xf, vf, massf = fluid
    cell_of_w, fcell_start, fcell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    n = xw.shape[0]
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    rows, slots = spread_slots(n)
    for turn in prange(slots):
        k = spread_index(turn, rows)
        if k >= n:
            continue
        if method[k] == WALL_FORCE:
            drho_w[k] = 0.0
            continue
        cx, cy, cz = cell_coords(cell_of_w[k], ncell)
        dr = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, fcell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    i = fcell_order[slot]
                    rx = xw[k, 0] - xf[i, 0] + sx
                    ry = xw[k, 1] - xf[i, 1] + sy
                    rz = (xw[k, 2] - xf[i, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    _, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    ux = vw[k, 0] - vf[i, 0]
                    uy = vw[k, 1] - vf[i, 1]
                    uz = (vw[k, 2] - vf[i, 2]) if three else 0.0
                    dr += massf[i] * (ux * rx + uy * ry + uz * rz) * f
        drho_w[k] = dr


@njit(cache=True)
def _first_order_density(a, b, n, arm, min_det):
    """rho_g + (x_k - x_g) . grad rho from the moment system a [rho_g, grad rho] = b
    of ``mdbc_wall_density`` (n = dim + 1 unknowns), by Gaussian elimination with
    partial pivoting; the Shepard density b_0 / a_00 where |det a| < ``min_det``."""
    det = 1.0
    shepard = b[0] / a[0, 0]
    for col in range(n):
        pivot = col
        for row in range(col + 1, n):
            if abs(a[row, col]) > abs(a[pivot, col]):
                pivot = row
        if pivot != col:
            det = -det
            for q in range(n):
                a[col, q], a[pivot, q] = a[pivot, q], a[col, q]
            b[col], b[pivot] = b[pivot], b[col]
        det *= a[col, col]
        if a[col, col] == 0.0:
            return shepard
        for row in range(col + 1, n):
            factor = a[row, col] / a[col, col]
            for q in range(col, n):
                a[row, q] -= factor * a[col, q]
            b[row] -= factor * b[col]
    if abs(det) < min_det:
        return shepard
    for row in range(n - 1, -1, -1):
        acc = b[row]
        for q in range(row + 1, n):
            acc -= a[row, q] * b[q]
        b[row] = acc / a[row, row]
    rho = b[0]
    for d in range(n - 1):
        rho += arm[d] * b[d + 1]
    return rho


@njit(cache=True, inline="always")
def _gather_moments(point, cell, three, fluid, cells, grid, kern, a, b):
    """Add into ``a`` and ``b`` the moment system of ``mdbc_wall_density`` at ``point``
    (in cell ``cell``) from the fluid particles within the kernel support."""
    xf, massf, rhof = fluid
    fcell_start, fcell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    n = b.shape[0]
    support2 = support * support
    inv_h = 1.0 / h
    cx, cy, cz = cell_coords(cell, ncell)
    for row in range(offsets.shape[0]):
        ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(row, cx, cy, cz, grid, fcell_start)
        if not ok:
            continue
        for part in range(2):
            lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
            for slot in range(lo, hi):
                j = fcell_order[slot]
                rx = point[0] - xf[j, 0] + sx
                ry = point[1] - xf[j, 1] + sy
                rz = (point[2] - xf[j, 2] + sz) if three else 0.0
                r2 = rx * rx + ry * ry + rz * rz
                if r2 >= support2:
                    continue
                w, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                vol = massf[j] / rhof[j]
                # phi = [W, grad W] against [1, -r]: rho_j = rho_g - grad rho . r
                for p in range(n):
                    if p == 0:
                        phi = w
                    elif p == 1:
                        phi = rx * f
                    elif p == 2:
                        phi = ry * f
                    else:
                        phi = rz * f
                    b[p] += massf[j] * phi
                    a[p, 0] += vol * phi
                    a[p, 1] -= vol * phi * rx
                    a[p, 2] -= vol * phi * ry
                    if three:
                        a[p, 3] -= vol * phi * rz


@njit(parallel=True, cache=True)
def mdbc_wall_density(axes, ghost, fluid, cells, grid, kern, limits, scratch, rho_w):
    """mDBC walls: the density of each wall particle k extrapolated from its ghost node.

    The ghost node x_g = x_k + 2 d_k n_k is the wall particle mirrored through the
    wall surface into the fluid. There the fluid density and its gradient come from
    the first-order corrected interpolation of Liu & Liu (2006) (English et al., Comput.
    Part. Mech. 9 (2022) 1): with V_j = m_j / rho_j, r = x_g - x_j and
    grad_g W_gj = r f_gj,

        sum_j V_j phi_j [1, -(r)^T] [rho_g; grad rho] = sum_j m_j phi_j,
        phi_j = [W_gj; grad_g W_gj],

    which is exact for a linear density field however the neighbours are truncated
    (at a free surface, at a corner). The wall particle takes the value continued
    along the normal, rho_k = rho_g + (x_k - x_g) . grad rho. Where the moment matrix
    is singular (MDBC_MIN_DETERMINANT) the ghost node takes the Shepard density
    sum m W / sum V W. Where no fluid is near the ghost (MDBC_MIN_KERNEL_SUM: a splash
    of a few particles, fluid arriving at a corner, a face resting on another wall
    such as a paddle's bottom on a floor) the particle keeps the density its continuity
    integrates (``wall_continuity``), as a dynamic particle does: it rises as fluid
    arrives and pushes it back. (Taking the Shepard density at x_k there instead, a
    lone particle's own, left the wall without pressure: water thrown at 5 m/s into
    the corner of an STL cube, tests/validation/no_leak, had 30 of 512 particles
    outside the cube by t = 0.08 s.)

    ``ghost`` = (x_g, its cell_of, x_k - x_g, wall index k) per ghost node; ``fluid`` =
    (x, mass, rho); ``cells`` = (cell_start, cell_order) of the fluid; ``limits`` =
    (MDBC_MIN_KERNEL_SUM, MDBC_MIN_DETERMINANT); ``scratch`` = (n_ghost, dim + 1,
    dim + 2) work array of the moment systems (one per ghost node, so the parallel loop
    allocates nothing).
    """
    min_sum, min_det = limits
    xg, cell_of_g, arm, target = ghost
    # unpacked here and rebuilt in the loop: a tuple holding the kernel tag cannot
    # enter a parallel loop whole (physics/pairs.py)
    kernel, h, norm, support = kern
    three = len(axes) == 3
    n = 4 if three else 3
    rows, slots = spread_slots(xg.shape[0])
    for turn in prange(slots):
        g = spread_index(turn, rows)
        if g >= xg.shape[0]:
            continue
        a = scratch[g, :, :n]
        b = scratch[g, :, n]
        a[:, :] = 0.0
        b[:] = 0.0
        _gather_moments(
            xg[g], cell_of_g[g], three, fluid, cells, grid, (kernel, h, norm, support), a, b
        )
        if a[0, 0] >= min_sum:
            rho_w[target[g]] = _first_order_density(a, b, n, arm[g], min_det)


@njit(parallel=True, cache=True)
def fluid_wall_rates(
    axes, fluid, wall, cells, grid, kern, wall_consts, mats, scheme, out, shift_out, grad_v, mu
):
    """Fluid particles gather from wall particles; adds into ``drho`` and ``acc``
    (and, when ``shifting``, the wall's share of ``kernel_sum`` and ``grad_gamma``, and
    the NEAR_WALL bit of ``near_surface``), and
    stores sum_k W_ak over wall-force particles in ``wall_weight`` (for wall_reaction).

    ``method[k]`` is WALL_FORCE, DYNAMIC_PARTICLES or MDBC (module docstring) and ``slip[k]``
    is 1 for free-slip wall particles, per wall particle so bodies may differ. No-slip
    walls are the viscous partner with Morris' extrapolated velocity and the viscosity
    of the fluid particle. Only the fluid particles ``near`` are visited: those in cells
    with a wall particle in their stencil (``CellList.neighbourhood_occupied``), which in
    a tank leaves most of the fluid out of this pass; the others get no wall terms. The
    parallel loop runs over that list, not over all fluid particles, so both threads
    get wall work (in cell order the particles near walls bunch in a few index ranges).

    Tuples: ``fluid`` = (x, v, rho, P/rho^2, material); ``wall`` = (x, v, rho, P/rho^2,
    mass, slip, method, normal, depth, back, dv_dn); ``cells`` = (cell_start, cell_order of the
    walls, the ``near`` fluid indices, cell_of of the fluid); ``wall_consts`` = (r0,
    D); ``mats`` = (c_s, mu) per material; ``scheme`` as for fluid_fluid_rates;
    ``out`` = (drho, acc, wall_weight); ``shift_out`` = (grad_gamma, kernel_sum,
    near_surface).
    """
    x, v, rho, p_over_rho2, material = fluid
    xw, vw, rhow, p_over_rho2_w, massw, slip, method, normal, depth, back, dv_dn = wall
    wcell_start, wcell_order, near, cell_of = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    r0, force_d = wall_consts
    sound_speed, viscosity = mats
    xi, eta2, alpha, morris = scheme[0], scheme[1], scheme[2], scheme[5]
    drho, acc, wall_weight = out
    if shift_out is not None:
        # outside prange (physics/pairs.py)
        grad_gamma, kernel_sum, near_surface = shift_out
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    wall_weight[:] = 0.0
    for near_slot in prange(near.shape[0]):
        i = near[near_slot]
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        mi = material[i]
        rhoi = rho[i]
        ci = sound_speed[mi]
        visc = 2.0 * viscosity[mi]
        if mu is not None:
            visc = 2.0 * mu[i]
        dr = 0.0
        g00 = 0.0
        g01 = 0.0
        g02 = 0.0
        g10 = 0.0
        g11 = 0.0
        g12 = 0.0
        g20 = 0.0
        g21 = 0.0
        g22 = 0.0
        ax = 0.0
        ay = 0.0
        az = 0.0
        wsum = 0.0
        ks = 0.0
        fx = 0.0
        fy = 0.0
        fz = 0.0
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
                    rx = x[i, 0] - xw[k, 0] + sx
                    ry = x[i, 1] - xw[k, 1] + sy
                    rz = (x[i, 2] - xw[k, 2] + sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    w, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    mk = massw[k]
                    inv = 1.0 / (r2 + eta2)
                    # relative velocity to the wall itself (continuity, artificial viscosity)
                    ux = v[i, 0] - vw[k, 0]
                    uy = v[i, 1] - vw[k, 1]
                    uz = (v[i, 2] - vw[k, 2]) if three else 0.0
                    ur = ux * rx + uy * ry + uz * rz
                    nz = normal[k, 2] if three else 0.0
                    proj = rx * normal[k, 0] + ry * normal[k, 1] + rz * nz
                    ur_normal = (ux * normal[k, 0] + uy * normal[k, 1] + uz * nz) * proj
                    side, depth_k = wall_side(proj, depth[k], back[k])
                    dist = side * proj - depth_k
                    dynamic = method[k] != WALL_FORCE
                    coef, wpsi, rhok, along = fluid_wall_pair(
                        dynamic,
                        slip[k] == 0,
                        p_over_rho2[i],
                        p_over_rho2_w[k],
                        rhoi,
                        rhow[k],
                        ci,
                        visc,
                        depth_k,
                        dist,
                        ur,
                        ur_normal,
                        inv,
                        w,
                        r0,
                        force_d,
                        alpha,
                        xi,
                        morris,
                        h,
                    )
                    if dynamic:
                        dr += mk * ur * f
                    else:
                        wsum += w
                        fx += side * wpsi * normal[k, 0]
                        fy += side * wpsi * normal[k, 1]
                        fz += side * wpsi * nz
                    g = mk * coef * f
                    # Morris' term against the wall's velocity at its surface
                    mv = mk * along * f
                    sd = side * depth_k
                    ax += mv * (ux - sd * dv_dn[k, 0]) - g * rx
                    ay += mv * (uy - sd * dv_dn[k, 1]) - g * ry
                    if three:
                        az += mv * (uz - sd * dv_dn[k, 2]) - g * rz
                    if shift_out is not None:
                        # the wall's share of Gamma and its gradient; the gradient is
                        # summed in the array, as three more scalar sums beside the
                        # wall force's four made this loop 4.6 times slower (numba 0.68,
                        # 3D hydrostatic tank)
                        vk = mk / rhok
                        ks += vk * w
                        grad_gamma[i, 0] += vk * f * rx
                        grad_gamma[i, 1] += vk * f * ry
                        if three:
                            grad_gamma[i, 2] += vk * f * rz
                    if grad_v is not None and slip[k] == 0:
                        # v_k - v_a = -beta (v_a - v_w), u = v_a - v_w
                        vb = -(1.0 + depth_k / max(dist, 0.5 * r0)) * mk / rhok * f
                        g00 += vb * ux * rx
                        g01 += vb * ux * ry
                        g02 += vb * ux * rz
                        g10 += vb * uy * rx
                        g11 += vb * uy * ry
                        g12 += vb * uy * rz
                        g20 += vb * uz * rx
                        g21 += vb * uz * ry
                        g22 += vb * uz * rz
        if grad_v is not None:
            grad_v[i, 0, 0] += g00
            grad_v[i, 0, 1] += g01
            grad_v[i, 1, 0] += g10
            grad_v[i, 1, 1] += g11
            if three:
                grad_v[i, 0, 2] += g02
                grad_v[i, 1, 2] += g12
                grad_v[i, 2, 0] += g20
                grad_v[i, 2, 1] += g21
                grad_v[i, 2, 2] += g22
        if shift_out is not None and ks > 0.0:
            # a wall particle within the support: shifting leaves this one in place
            near_surface[i] |= NEAR_WALL
            kernel_sum[i] += ks
        wall_weight[i] = wsum
        if wsum > 0.0:
            ax += fx / wsum
            ay += fy / wsum
            az += fz / wsum
        drho[i] += dr
        acc[i, 0] += ax
        acc[i, 1] += ay
        if three:
            acc[i, 2] += az


@njit(parallel=True, cache=True)
def wall_reaction(axes, wall, fluid, cells, grid, kern, wall_consts, mats, scheme, mu, force):
    """Force of the fluid on each wall particle [N]: minus the mass times the pair
    accelerations that ``fluid_wall_rates`` gives the fluid, gathered by the wall.

    Pair terms: the fluid particle a gets -m_k C_ak grad_a W_ak (pressure for dynamic
    particles, artificial and no-slip viscosity) and W_ak psi(s_ak) n_k / sum_k W_ak
    (wall force), so wall particle k feels
    F_k = sum_a m_a [m_k C_ak grad_a W_ak - W_ak psi(s_ak) n_k / sum_k W_ak].
    Used for body probes only; tests check sum_k F_k = -sum_a m_a a_a(walls).
    ``fluid`` = (x, v, rho, P/rho^2, mass, material, wall_weight); ``cells`` = (cell_of
    of the walls, cell_start and cell_order of the fluid); the rest as in
    fluid_wall_rates (``mu``: the per-particle viscosity, or None).
    """
    xw, vw, rhow, p_over_rho2_w, massw, slip, method, normal, depth, back, dv_dn = wall
    x, v, rho, p_over_rho2, mass, material, wall_weight = fluid
    cell_of_w, fcell_start, fcell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    r0, force_d = wall_consts
    sound_speed, viscosity = mats
    xi, eta2, alpha, morris = scheme[0], scheme[1], scheme[2], scheme[5]
    n = xw.shape[0]
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    rows, slots = spread_slots(n)
    for turn in prange(slots):
        k = spread_index(turn, rows)
        if k >= n:
            continue
        cx, cy, cz = cell_coords(cell_of_w[k], ncell)
        nz = normal[k, 2] if three else 0.0
        mk = massw[k]
        fx = 0.0
        fy = 0.0
        fz = 0.0
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, fcell_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    i = fcell_order[slot]
                    # r_ak = x_a - x_k, as seen from the fluid particle
                    rx = x[i, 0] - xw[k, 0] - sx
                    ry = x[i, 1] - xw[k, 1] - sy
                    rz = (x[i, 2] - xw[k, 2] - sz) if three else 0.0
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= support2:
                        continue
                    w, f = kernel_wf(kernel, np.sqrt(r2) * inv_h, norm, h)
                    mi = material[i]
                    rhoi = rho[i]
                    visc = 2.0 * viscosity[mi]
                    if mu is not None:
                        visc = 2.0 * mu[i]
                    inv = 1.0 / (r2 + eta2)
                    ux = v[i, 0] - vw[k, 0]
                    uy = v[i, 1] - vw[k, 1]
                    uz = (v[i, 2] - vw[k, 2]) if three else 0.0
                    ur = ux * rx + uy * ry + uz * rz
                    proj = rx * normal[k, 0] + ry * normal[k, 1] + rz * nz
                    ur_normal = (ux * normal[k, 0] + uy * normal[k, 1] + uz * nz) * proj
                    side, depth_k = wall_side(proj, depth[k], back[k])
                    dist = side * proj - depth_k
                    coef, wpsi, _, along = fluid_wall_pair(
                        method[k] != WALL_FORCE,
                        slip[k] == 0,
                        p_over_rho2[i],
                        p_over_rho2_w[k],
                        rhoi,
                        rhow[k],
                        sound_speed[mi],
                        visc,
                        depth_k,
                        dist,
                        ur,
                        ur_normal,
                        inv,
                        w,
                        r0,
                        force_d,
                        alpha,
                        xi,
                        morris,
                        h,
                    )
                    if wpsi != 0.0 and wall_weight[i] > 0.0:
                        share = side * mass[i] * wpsi / wall_weight[i]
                        fx -= share * normal[k, 0]
                        fy -= share * normal[k, 1]
                        fz -= share * nz
                    g = mass[i] * mk * coef * f
                    mv = mass[i] * mk * along * f
                    sd = side * depth_k
                    fx += g * rx - mv * (ux - sd * dv_dn[k, 0])
                    fy += g * ry - mv * (uy - sd * dv_dn[k, 1])
                    if three:
                        fz += g * rz - mv * (uz - sd * dv_dn[k, 2])
        force[k, 0] = fx
        force[k, 1] = fy
        if three:
            force[k, 2] = fz


#: the density a wall particle's continuity integrates (its rate is ``drho``)
RHO_CONTINUITY = FieldSpec("rho_continuity", unit="kg/m^3", rate="drho")
#: the rate of change of the wall's velocity along the particle's normal, Omega x n
#: (zero for walls that do not turn): the wall's velocity at the surface in front of
#: a particle at depth d is v + d Omega x n (solver/motion.py, physics/rigid.py set it)
DV_DN = FieldSpec("dv_dn", vector=True, unit="1/s")
#: fields of the wall set (x0: reference position for prescribed motion; back: depth
#: behind the far surface of a thin wall, 0 for one-sided particles)
WALL_FIELDS = (
    FieldSpec("x0", vector=True, unit="m"),
    FieldSpec("normal", vector=True),
    FieldSpec("normal0", vector=True),
    FieldSpec("depth", unit="m"),
    FieldSpec("back", unit="m"),
    RHO_CONTINUITY,
    DV_DN,
    FieldSpec("drho", unit="kg/m^3/s"),
    FieldSpec("p_over_rho2", unit="Pa m^6/kg^2"),
    FieldSpec("slip", dtype=np.int64),
    FieldSpec("method", dtype=np.int64),
    FieldSpec("force", vector=True, unit="N"),
)


class WallModule(PhysicsModule):
    """The fluid-wall relation on the seam (physics/module.py): dynamic wall particles'
    density floor, pressure and continuity, the fluid-wall pass, and the fluid's force
    on each wall particle for body probes. The loop moves and bins the walls; this
    module is in the list only when the case has wall particles."""

    name = "walls"

    def __init__(self, config, wall):
        # wall particles never change method, so which methods are present is fixed
        #: the mDBC wall particles, whose density comes from their ghost nodes
        self.mdbc = np.flatnonzero(wall["method"] == MDBC)
        #: per wall particle, whether its density is the one its continuity integrates
        #: (``rho_continuity``) at every moment: the dynamic particles
        self.dynamic = wall["method"] == DYNAMIC_PARTICLES
        #: whether any wall particle carries a pressure and integrates its density
        #: (dynamic particles; mDBC ones use it where their ghost node has no fluid)
        self.pressured = bool(np.any(wall["method"] != WALL_FORCE))
        if "rho_continuity" not in wall.arrays:
            # a checkpoint written before the field: the density was the integrated one
            wall.add_field(RHO_CONTINUITY)
            wall["rho_continuity"][:] = wall["rho"]
        if "dv_dn" not in wall.arrays:
            # a checkpoint written before the field; moving walls set it before each use
            wall.add_field(DV_DN)
        #: the ghost nodes' tuple of ``mdbc_wall_density`` (kept while walls stay put)
        self.ghosts = None
        #: the work array of ``mdbc_wall_density``'s moment systems
        self.scratch = None

    def fields(self):
        return {"wall": WALL_FIELDS, "fluid": (FieldSpec("wall_weight"),)}

    def integrated(self):
        return (("wall", "rho_continuity", "drho"),) if self.pressured else ()

    def prepare(self, sim, time):
        if not self.pressured:
            return
        wall = sim.state.wall
        mats = sim.config.materials
        floor_wall_density(wall["rho_continuity"], wall["material"], mats.rho0)
        wall["rho"][:] = wall["rho_continuity"]
        if len(self.mdbc):
            self.ghost_density(sim)
            floor_wall_density(wall["rho"], wall["material"], mats.rho0)
        tait_pressure(
            wall["rho"],
            wall["material"],
            mats.rho0,
            mats.b_coef,
            mats.gamma,
            mats.p_background,
            wall["p"],
            wall["p_over_rho2"],
        )

    def rates(self, sim, time):
        fluid = sim.state.fluid
        wall = sim.state.wall
        if self.pressured:
            wall_continuity(
                sim.axes,
                (wall["x"], wall["v"], wall["method"]),
                (fluid["x"], fluid["v"], fluid["mass"]),
                (sim.wall_cells.cell_of, sim.fluid_cells.cell_start, sim.fluid_cells.cell_order),
                sim.grid_tuple,
                sim.config.kern,
                wall["drho"],
            )
        fm = sim.fluid_module
        shifting = fm.shifting_arrays(fluid)
        self.fluid_wall_pass(
            sim,
            fluid["p_over_rho2"],
            wall["p_over_rho2"],
            fluid["drho"],
            fluid["acc"],
            fluid["wall_weight"],
            # (grad_gamma, kernel_sum, near_surface) of shifting.SHIFTING_FIELDS
            shifting[1:3] + shifting[4:] if shifting is not None else None,
            fm.velocity_gradient(fluid),
        )

    def ghost_density(self, sim) -> None:
        """The mDBC wall particles' density from their ghost nodes at the current
        positions (``mdbc_wall_density``); where a ghost node has no fluid near, the
        particle keeps the density in ``rho`` (prepare: the integrated one)."""
        wall = sim.state.wall
        fluid = sim.state.fluid
        if self.ghosts is None or sim.walls_moving:
            k = self.mdbc
            arm = (-2.0 * wall["depth"][k])[:, None] * wall["normal"][k]
            ghosts = wall["x"][k] - arm
            wrap_periodic(ghosts, sim.grid.lo, sim.grid.period)
            cells = CellList(sim.grid)
            cells.update(ghosts)
            # fixed walls: the ghost nodes never move, so they are placed and binned once
            self.ghosts = (ghosts, cells.cell_of, arm, k)
        if self.scratch is None:
            self.scratch = np.empty((len(self.mdbc), sim.config.dim + 1, sim.config.dim + 2))
        mdbc_wall_density(
            sim.axes,
            self.ghosts,
            (fluid["x"], fluid["mass"], fluid["rho"]),
            (sim.fluid_cells.cell_start, sim.fluid_cells.cell_order),
            sim.grid_tuple,
            sim.config.kern,
            (MDBC_MIN_KERNEL_SUM, MDBC_MIN_DETERMINANT),
            self.scratch,
            wall["rho"],
        )

    def finish(self, sim):
        if self.pressured:
            # the integrated wall density too, not only the midpoint one of prepare:
            # else it drifts below rho0 unseen and the wall goes soft (module docstring)
            wall = sim.state.wall
            floor_wall_density(wall["rho_continuity"], wall["material"], sim.config.materials.rho0)
            # dynamic particles show (and body probes use) the step's end density;
            # mDBC particles keep the one of their ghost nodes
            np.copyto(wall["rho"], wall["rho_continuity"], where=self.dynamic)

    def _wall_tuple(self, wall, p_over_rho2_w):
        return (
            wall["x"],
            wall["v"],
            wall["rho"],
            p_over_rho2_w,
            wall["mass"],
            wall["slip"],
            wall["method"],
            wall["normal"],
            wall["depth"],
            wall["back"],
            wall["dv_dn"],
        )

    def _consts(self, sim):
        cfg = sim.config
        return (0.5 * cfg.spacing, cfg.wall_force_d), (
            cfg.materials.sound_speed,
            cfg.materials.viscosity,
        )

    def fluid_wall_pass(
        self, sim, p_over_rho2, p_over_rho2_w, drho, acc, wall_weight, shift_out, grad_v
    ) -> None:
        """fluid_wall_rates on the current cell lists, into the given arrays;
        ``shift_out`` = (grad_gamma, kernel_sum, near_surface) and ``grad_v``,
        or None (fluid_wall_rates)."""
        cfg = sim.config
        fluid = sim.state.fluid
        wall = sim.state.wall
        near = sim.fluid_near_walls
        wall_consts, mats = self._consts(sim)
        fluid_wall_rates(
            sim.axes,
            (fluid["x"], fluid["v"], fluid["rho"], p_over_rho2, fluid["material"]),
            self._wall_tuple(wall, p_over_rho2_w),
            (sim.wall_cells.cell_start, sim.wall_cells.cell_order, near, sim.fluid_cells.cell_of),
            sim.grid_tuple,
            cfg.kern,
            wall_consts,
            mats,
            cfg.scheme,
            (drho, acc, wall_weight),
            shift_out,
            grad_v,
            sim.fluid_module.particle_viscosity(fluid),
        )

    def wall_forces(self, sim) -> None:
        """The fluid's force on every wall particle, ``wall["force"]`` [N], at the
        current positions and velocities (the loop has binned both sets).

        Works on scratch arrays: the rates, densities and pressures the next step
        starts from are left untouched, so output never changes the run.
        """
        cfg = sim.config
        fluid = sim.state.fluid
        wall = sim.state.wall
        mats = cfg.materials
        pressures = []
        for ps in (fluid, wall):
            p = np.empty(len(ps))
            pr = np.empty(len(ps))
            tait_pressure(
                ps["rho"],
                ps["material"],
                mats.rho0,
                mats.b_coef,
                mats.gamma,
                mats.p_background,
                p,
                pr,
            )
            pressures.append(pr)
        pr_f, pr_w = pressures
        weight = np.zeros(len(fluid))
        dim = cfg.dim
        self.fluid_wall_pass(
            sim,
            pr_f,
            pr_w,
            np.zeros(len(fluid)),
            np.zeros((len(fluid), dim)),
            weight,
            None,
            None,
        )
        wall_consts, mats_t = self._consts(sim)
        wall_reaction(
            sim.axes,
            self._wall_tuple(wall, pr_w),
            (fluid["x"], fluid["v"], fluid["rho"], pr_f, fluid["mass"], fluid["material"], weight),
            (sim.wall_cells.cell_of, sim.fluid_cells.cell_start, sim.fluid_cells.cell_order),
            sim.grid_tuple,
            cfg.kern,
            wall_consts,
            mats_t,
            cfg.scheme,
            sim.fluid_module.particle_viscosity(fluid),
            wall["force"],
        )
