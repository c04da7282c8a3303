"""Grains: discrete spheres (DEM) in contact with each other and with the walls.

A ``grains`` body is a set of rigid grains: spheres of diameter d (mass
rho pi d^3 / 6, moment of inertia m d^2 / 10), or rods of spheres (clumps, e.g.
Favier et al., Eng. Comput. 16 (1999) 467) standing for a cylinder of diameter d and
length L: k spheres of diameter d along the rod's axis (``rod_offsets``), moving as
one rigid body with the cylinder's mass and principal moments
(``grain_mass_properties``). A grain's state is its centre x, velocity v,
orientation quaternion q and angular momentum L about x (world axes; w = R I^-1 R^T L);
its spheres s sit at x + R r_s and move with v + w x R r_s. Contacts act between the
spheres of different grains and between spheres and walls; a grain gathers the
forces and torques of its spheres about its centre (``clump_step``). Grains are not
SPH particles: they carry no kernel, have their own cell list (of their spheres, cells
no smaller than the largest contact reach) and their own time step, sub-stepped
inside the fluid step (``GrainModule`` advances them).

Contact of a pair of spheres i, j (n = (x_i - x_j) / |x_i - x_j|, overlap
delta = R_i + R_j - |x_i - x_j| > 0; R* = R_i R_j / (R_i + R_j), m* = m_i m_j /
(m_i + m_j) with m the mass of the sphere's grain,
1/E* = (1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j, 1/G* = 2 (2 - nu_i)(1 + nu_i) / E_i +
2 (2 - nu_j)(1 + nu_j) / E_j), with the relative velocity of the contact points
v_r = v_i - v_j - (R_i w_i + R_j w_j) x n and its normal part v_n = v_r . n:

``hertz_mindlin`` (Hertz 1882; Mindlin 1949; the form of Tsuji, Tanaka & Ishida,
Powder Technol. 71 (1992) 239, and of EDEM / LIGGGHTS):

    F_n = k delta^(3/2) - c_n delta^(1/4) v_n,   k = (4/3) E* sqrt(R*),  F_n >= 0
    c_n = alpha(e) sqrt(m* k)
    k_t = 8 G* sqrt(R* delta),   c_t = alpha(e) sqrt(m* k_t / 1.5)

``linear`` (spring-dashpot, Cundall & Strack, Geotechnique 29 (1979) 47):

    F_n = k delta - c_n v_n,   k = 2 E* R*,   c_n = alpha(e) sqrt(m* k),   F_n >= 0
    k_t = 2 k / 7,             c_t = alpha(e) sqrt(m* k_t)

The tangential force is Mindlin's spring on the tangential displacement xi of the
contact, kept for the life of the contact (turned into the current tangent plane,
xi <- xi - (xi . n) n, then xi <- xi + v_t dt), capped by Coulomb friction:

    F_t = -k_t xi - c_t v_t;   if |F_t| > mu F_n:  F_t <- mu F_n F_t / |F_t|,  xi = -F_t / k_t

The force on i is F_n n + F_t at its contact point -R_i n (torque -R_i n x F_t); j
takes the opposite force (torque -R_j n x F_t), so contacts conserve momentum to
round-off. Rolling resistance (``rolling_friction`` mu_r; the elastic-plastic
spring-dashpot, model C of Ai, Chen, Rotter & Ooi, Powder Technol. 206 (2011) 269)
resists the relative rotation w_r = w_i - w_j (its twist about n included) with a
spring torque M^k kept for the life of the contact (world axes) and capped at full
mobilisation, and a dashpot below the cap:

    M^k <- M^k - k_r w_r dt,   k_r = 2.25 k_n mu_r^2 R*^2;
    if |M^k| >= mu_r R* F_n:  M^k <- mu_r R* F_n M^k / |M^k|,  M = M^k
    else:                     M = M^k - C_r w_r,  C_r = eta_r 2 sqrt(I_r k_r),
                              |M| capped at mu_r R* F_n

on i, -M on j; k_n = dF_n / d delta of the normal spring (2 E* sqrt(R* delta), or k),
I_r = ((I_i + m_i R_i^2)^-1 + (I_j + m_j R_j^2)^-1)^-1 with I = 2 m R^2 / 5 of a
sphere, eta_r = 0.3 (``ROLL_DAMPING``, Ai et al.). The last cap is not Ai's: while the
spring loads, their dashpot alone can exceed the limit torque (a 1 mm sphere set
rolling at 10 mm/s then rolled 7 % short of v^2 / 2a at the limit torque,
tests/unit/test_grains.py). A sphere rolling on a floor stops instead of rolling for
ever, as ideal spheres do, and one at rest holds a torque up to mu_r R* F_n without
turning. (The constant torque of their model A, -min(mu_r R* F_n, I* |w_r| / dt)
w_r / |w_r|, stops each contact's relative rotation within a step, but a grain's
contacts add up: in a packed bed grains of several contacts reversed their spin by
0.1-0.2 rad/s every step, for ever, and the bed crept at 3.5e-3 d/s;
tests/validation/grains/bed.yaml.)

Damping from the restitution coefficient e: with F_n = k delta^p + c delta^q delta',
the scaling delta = L s, t = T tau turns the contact into s'' = -s^p - alpha s^q s'
with alpha = c / sqrt(m* k), the same for every impact speed when q = (p - 1) / 2
(Tsuji et al. 1992, hence delta^(1/4)). ``restitution_damping`` solves that equation
(with the force floored at zero, as the contact force is) for the alpha whose
rebound -s'(end) / s'(0) is e, so the restitution is e exactly at every speed. The
closed form of EDEM and LIGGGHTS, alpha = sqrt(5) ln(1/e) / sqrt(ln^2 e + pi^2),
misses it (Antypov & Elliott, EPL 94 (2011) 50004: the rebound of that damped Hertz
spring is not e); here it is e within the integration tolerance for both laws.

Walls: a sphere sees the case's wall particles k within ``reach`` = R + 2 dx of its
centre (weight w_k = (1 - r^2 / reach^2)^2), facing along s_k n_k at depth d_k (the
side and depth of physics/boundary.wall_side: thin walls seen from behind face the
other way). They are grouped by normal (a particle joins the first group whose first
normal is within 10 degrees of its own, ``ALIGNED``), and the heaviest groups, each
more than 45 degrees from a heavier one (``SAME_PLANE``), are the sphere's wall planes
(up to ``WALL_SLOTS``: the three faces of a box's corner; the band behind a box's edge
carries normals fanned between its two faces, whose light groups are left out, as is
a second group of a curved wall). Each plane is the weighted mean of its group: unit
normal n_w = sum w_k s_k n_k / |...|, distance of the centre from it
h = sum w_k (s_k (x - x_k) . n_k - d_k) / sum w_k, moving with
v_w = sum w_k v_k / sum w_k (an impeller's wall particles carry their velocity). On a
flat face the plane is exact, and a sphere in a corner touches each face on its own.
A plane counts only where a particle of its group lies within
sqrt((R + dx / 2)^2 + (d - 1) (dx / 2)^2) of the centre (the farthest the nearest
particle of a first wall layer can be from a sphere touching that face): the tangent
planes of a convex wall's farther groups (the sides of an impeller's shaft) come
closer to the centre than the wall itself, and would push a sphere that does not
touch it. The particles of a box's edge carry the normal of one of its two faces, so
the other face's group ends a spacing short of the edge; where a plane the sphere
overlaps has no particle of its group within that distance, a particle of another
group that lies on the plane's first layer (0 to dx behind it) counts for it
(``first_layer_nearest``). Without it a bubble rising under a block within a spacing
of its edge passed 8 % of its radius into the block (measured with h = 1.5 dx,
tests/regression/test_restart_bubbles.py). The tangent plane of a curved wall's group
45 degrees away lies less than dx in front of the nearer particles only on a wall
curved tighter than a radius of 2.2 dx.
The contact is that of a sphere with a half-space of infinite mass and of the grain's
own material: R* = R, m* = m, E* and G* of two bodies of that material, I_r = I + m R^2;
the tangential and rolling springs of each plane are kept with its normal and found
again by it.

Reaction on free rigid bodies (physics/rigid.py): a plane's group of wall particles
may hold particles of a free rigid body (``wall_planes``). For the force F on the
sphere (F_n n + F_t) and its rolling torque M, the body takes the share
s = sum_{k of the body} w_k / sum_k w_k of the opposite force and torque about its
centre of mass c, at the sphere's contact point x - R n:

    F_body = -s F,   T_body = -s ((x - R n - c) x F + M)

(the rest, the share of fixed or moving walls, is taken by walls of infinite mass; a
group that holds two bodies' particles is an error). The grain takes F at x - R n and M
about its centre, so grain and body exchange linear and angular momentum exactly. The
grains sub-step inside a fluid step dt while the body moves once per step: the body
takes the mean of the sub-steps' reactions, held over dt, as one kick at the end of
the grains' sub-steps, u += F_mean dt / M, L += T_mean dt (``RigidModule.take_loads``),
which is their summed impulse; during the sub-steps the body's particles stay where
the step put them, moving with its velocity then. The kick is applied after the body's
own step (impulse-conserving, first order in dt in the body's trajectory, like
symplectic Euler); c is the same for the torque and the kick, so angular momentum about
any fixed point is kept too. The contact's damping still takes the grain's mass alone
(m* = m, a wall of infinite mass), so against a light body the rebound is damped a
little more than e gives. In 2D the body's mass is per metre of depth, and a grain's
reaction counts as that of one grain per metre, as its reaction on the fluid does
(physics/dispersed.py).

The time step (``grain_time_step``): Hertz, a fraction of the Rayleigh time
T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766) of the smallest grain (EDEM advises
20-40 %); linear, a fraction of the contact time pi sqrt(m* / k). A fluid step in which
no sphere can come within reach of another grain or a wall (``GrainModule.sub_steps``,
``contact_possible``: from a bound on each sphere's displacement under its weight and
the fluid's force, held over the step) is one grain step: only contacts need the short
step, and a grain in free flight moves as it would in sub-steps, its velocity exactly
(the force is constant), its position within a dt^2 term of the fluid step's order.

Kernels are serial where they scatter (the pair loop writes into both grains; the
sums are then fixed in order and exact in momentum), which is cheap next to the
fluid pass at the grain counts of a mixing tank.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sphcli.physics.boundary import wall_side
from sphcli.physics.dispersed import (
    DI_FELICE,
    EPS_MIN,
    coupling_force,
    fluid_fraction,
    sample_fluid,
    scatter_shared,
)
from sphcli.physics.module import PhysicsError, PhysicsModule
from sphcli.physics.pairs import cell_coords, neighbour_row
from sphcli.physics.rigid import POSITION as RIGID_POSITION
from sphcli.solver.neighbours import CellGrid, CellList, wrap_periodic

HERTZ_MINDLIN = 0
LINEAR = 1
CONTACT_LAWS = {"hertz_mindlin": HERTZ_MINDLIN, "linear": LINEAR}

#: contact slots per sphere: the partners j > i of sphere i kept with their spring
CONTACT_SLOTS = 16
#: wall planes per sphere (three: a box's corner)
WALL_SLOTS = 3
#: the rolling damping as a fraction eta_r of its critical value (Ai et al. 2011)
ROLL_DAMPING = 0.3
#: a fluid step is one grain step where no sphere comes within this many times the
#: farthest it can move in the step of another grain or a wall (``GrainModule.sub_steps``)
CLEARANCE = 2.0
#: wall particles whose normals are within this cosine (10 degrees) of a group's
#: first normal join the group ...
ALIGNED = math.cos(math.radians(10.0))
#: ... and a group within this cosine (45 degrees) of a heavier one is no plane
SAME_PLANE = 0.7


# ---------------------------------------------------------------------------- damping


@njit(cache=True, inline="always")
def _contact_acc(s, u, alpha, p, q):
    """s'' = -max(s^p + alpha s^q s', 0) for s > 0, else 0 (``_rebound``)."""
    if s <= 0.0:
        return 0.0
    f = s**p + alpha * s**q * u
    return -f if f > 0.0 else 0.0


@njit(cache=True)
def _rebound(alpha, p, q, steps):
    """-s'(end) / s'(0) of s'' = -max(s^p + alpha s^q s', 0), s(0) = 0, s'(0) = 1
    (classical RK4 at a step of ``1 / steps``, until s returns to 0)."""
    s = 0.0
    u = 1.0
    dt = 1.0 / steps
    for _ in range(100 * steps):
        k1s, k1u = u, _contact_acc(s, u, alpha, p, q)
        k2s = u + 0.5 * dt * k1u
        k2u = _contact_acc(s + 0.5 * dt * k1s, k2s, alpha, p, q)
        k3s = u + 0.5 * dt * k2u
        k3u = _contact_acc(s + 0.5 * dt * k2s, k3s, alpha, p, q)
        k4s = u + dt * k3u
        k4u = _contact_acc(s + dt * k3s, k4s, alpha, p, q)
        s_new = s + dt / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s)
        u_new = u + dt / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u)
        if s_new <= 0.0 and u_new < 0.0:
            return -u_new
        s, u = s_new, u_new
    return 0.0


def restitution_damping(e: float, law: int) -> float:
    """alpha(e) of the module docstring: the dimensionless damping whose rebound is the
    restitution ``e`` in (0, 1] (bisection on the contact equation, to 1e-9 in e)."""
    if e >= 1.0:
        return 0.0
    p, q = (1.5, 0.25) if law == HERTZ_MINDLIN else (1.0, 0.0)
    lo, hi = 0.0, 1.0
    while _rebound(hi, p, q, 20000) > e:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _rebound(mid, p, q, 20000) > e:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-10:
            break
    return 0.5 * (lo + hi)


# ---------------------------------------------------------------------------- tables


def effective_moduli(youngs, poisson):
    """(E*, G*) per material pair [Pa] of the module docstring (tables (n, n))."""
    e = np.asarray(youngs, dtype=float)
    nu = np.asarray(poisson, dtype=float)
    inv_e = (1.0 - nu * nu) / e
    inv_g = 2.0 * (2.0 - nu) * (1.0 + nu) / e
    return 1.0 / (inv_e[:, None] + inv_e[None, :]), 1.0 / (inv_g[:, None] + inv_g[None, :])


def grain_time_step(law, density, youngs, poisson, radius_min, mass_min, stiffness, fraction):
    """The grain step [s]: ``fraction`` of the Rayleigh time of the smallest grain
    (Hertz), or of the contact time pi sqrt(m* / k) of the lightest pair (linear,
    m* = m / 2 of two equal grains, k the linear stiffness)."""
    if law == HERTZ_MINDLIN:
        shear = youngs / (2.0 * (1.0 + poisson))
        rayleigh = math.pi * radius_min * math.sqrt(density / shear) / (0.1631 * poisson + 0.8766)
        return fraction * rayleigh
    return fraction * math.pi * math.sqrt(0.5 * mass_min / stiffness)


# ---------------------------------------------------------------------------- contact


@njit(cache=True, inline="always")
def _pair_force(law, delta, rstar, mstar, estar, gstar, alpha, mu, vn, vt, xi, dt):
    """(F_n, k_n, F_t (3), new spring xi (3)) of one contact (module docstring):
    ``vn`` the normal relative velocity, ``vt`` (3) the tangential one, ``xi`` the
    turned spring; k_n = dF_n / d delta of the spring (2 E* sqrt(R* delta) for Hertz)."""
    if law == HERTZ_MINDLIN:
        k = 4.0 / 3.0 * estar * math.sqrt(rstar)
        root = math.sqrt(delta)
        fn = k * delta * root - alpha * math.sqrt(mstar * k) * math.sqrt(root) * vn
        kn = 1.5 * k * root
        kt = 8.0 * gstar * math.sqrt(rstar * delta)
        ct = alpha * math.sqrt(mstar * kt / 1.5)
    else:
        k = 2.0 * estar * rstar
        fn = k * delta - alpha * math.sqrt(mstar * k) * vn
        kn = k
        kt = 2.0 * k / 7.0
        ct = alpha * math.sqrt(mstar * kt)
    if fn < 0.0:
        fn = 0.0
    sx = xi[0] + vt[0] * dt
    sy = xi[1] + vt[1] * dt
    sz = xi[2] + vt[2] * dt
    tx = -kt * sx - ct * vt[0]
    ty = -kt * sy - ct * vt[1]
    tz = -kt * sz - ct * vt[2]
    tmag = math.sqrt(tx * tx + ty * ty + tz * tz)
    cap = mu * fn
    if tmag > cap:
        scale = cap / tmag if tmag > 0.0 else 0.0
        tx *= scale
        ty *= scale
        tz *= scale
        if kt > 0.0:
            sx = -tx / kt
            sy = -ty / kt
            sz = -tz / kt
    return fn, kn, tx, ty, tz, sx, sy, sz


@njit(cache=True, inline="always")
def _rolling(mu_r, eta_r, rstar, fn, kn, inertia, wr, spring, dt):
    """(M (3), new spring torque M^k (3)) of the rolling resistance (module docstring,
    model C of Ai et al. 2011) against the relative angular velocity ``wr`` (3), from
    the contact's spring torque ``spring`` (3) of the last step; ``kn`` the normal
    stiffness, ``inertia`` I_r."""
    if mu_r == 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    kr = 2.25 * kn * mu_r * mu_r * rstar * rstar
    kx = spring[0] - kr * wr[0] * dt
    ky = spring[1] - kr * wr[1] * dt
    kz = spring[2] - kr * wr[2] * dt
    size = math.sqrt(kx * kx + ky * ky + kz * kz)
    cap = mu_r * rstar * fn
    if size >= cap:
        # fully mobilised: the limit torque, undamped
        scale = cap / size if size > 0.0 else 0.0
        kx *= scale
        ky *= scale
        kz *= scale
        return kx, ky, kz, kx, ky, kz
    cr = eta_r * 2.0 * math.sqrt(inertia * kr)
    mx = kx - cr * wr[0]
    my = ky - cr * wr[1]
    mz = kz - cr * wr[2]
    total = math.sqrt(mx * mx + my * my + mz * mz)
    if total > cap:
        scale = cap / total
        mx *= scale
        my *= scale
        mz *= scale
    return mx, my, mz, kx, ky, kz


@njit(cache=True, inline="always")
def _turned(spring, nx, ny, nz):
    """The spring turned into the tangent plane of n, its length kept (module docstring)."""
    sx, sy, sz = spring[0], spring[1], spring[2]
    length = math.sqrt(sx * sx + sy * sy + sz * sz)
    if length == 0.0:
        return 0.0, 0.0, 0.0
    dot = sx * nx + sy * ny + sz * nz
    sx -= dot * nx
    sy -= dot * ny
    sz -= dot * nz
    now = math.sqrt(sx * sx + sy * sy + sz * sz)
    if now == 0.0:
        return 0.0, 0.0, 0.0
    f = length / now
    return sx * f, sy * f, sz * f


@njit(cache=True)
def grain_contacts(axes, grains, history, cells, grid, tables, dt, out):
    """Grain-grain contact forces and torques (module docstring), serial.

    ``grains`` = (x (n, dim), v (n, dim), w (n, 3), radius, mass, material, owner)
    of the spheres (the spheres of one grain, of one ``owner``, do not touch);
    ``history`` = (partner (n, SLOTS) int64, -1 for none, tangential spring
    (n, SLOTS, 3), rolling spring torque (n, SLOTS, 3)), the contacts of the last
    evaluation, replaced in place by this one's; ``cells`` = (cell_of, cell_start,
    cell_order) of the grains on the grain ``grid``; ``tables`` = (law, E*, G*, alpha,
    mu, mu_r per material pair, eta_r); ``out`` = (force (n, 3), torque (n, 3)), added
    into. Returns -1, or a grain whose contacts overflowed."""
    x, v, w, radius, mass, material, owner = grains
    partner, spring, roll_spring = history
    cell_of, cell_start, cell_order = cells
    law, estar, gstar, alpha, mu, roll, eta_r = tables
    force, torque = out
    ncell, period, offsets = grid
    three = len(axes) == 3
    slots = partner.shape[1]
    new_partner = np.full(slots, -1, dtype=np.int64)
    new_spring = np.zeros((slots, 3))
    new_roll = np.zeros((slots, 3))
    xi = np.zeros(3)
    vt = np.zeros(3)
    mk = np.zeros(3)
    wr = np.zeros(3)
    overflow = -1
    for i in range(x.shape[0]):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        used = 0
        new_partner[:] = -1
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2] if three else 0.0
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
                    if j <= i or owner[j] == owner[i]:
                        continue
                    rx = xi0 - x[j, 0] + sx
                    ry = xi1 - x[j, 1] + sy
                    rz = (xi2 - x[j, 2] + sz) if three else 0.0
                    reach = radius[i] + radius[j]
                    r2 = rx * rx + ry * ry + rz * rz
                    if r2 >= reach * reach or r2 == 0.0:
                        continue
                    r = math.sqrt(r2)
                    nx = rx / r
                    ny = ry / r
                    nz = rz / r
                    delta = reach - r
                    ri = radius[i]
                    rj = radius[j]
                    # relative velocity of the contact points
                    wx = ri * w[i, 0] + rj * w[j, 0]
                    wy = ri * w[i, 1] + rj * w[j, 1]
                    wz = ri * w[i, 2] + rj * w[j, 2]
                    ux = v[i, 0] - v[j, 0] - (wy * nz - wz * ny)
                    uy = v[i, 1] - v[j, 1] - (wz * nx - wx * nz)
                    uz = ((v[i, 2] - v[j, 2]) if three else 0.0) - (wx * ny - wy * nx)
                    vn = ux * nx + uy * ny + uz * nz
                    vt[0] = ux - vn * nx
                    vt[1] = uy - vn * ny
                    vt[2] = uz - vn * nz
                    xi[:] = 0.0
                    mk[:] = 0.0
                    for s in range(slots):
                        if partner[i, s] == j:
                            xi[0], xi[1], xi[2] = _turned(spring[i, s], nx, ny, nz)
                            mk[:] = roll_spring[i, s]
                            break
                    mi = material[i]
                    mj = material[j]
                    mstar = mass[i] * mass[j] / (mass[i] + mass[j])
                    rstar = ri * rj / (ri + rj)
                    fn, kn, tx, ty, tz, kx, ky, kz = _pair_force(
                        law,
                        delta,
                        rstar,
                        mstar,
                        estar[mi, mj],
                        gstar[mi, mj],
                        alpha[mi, mj],
                        mu[mi, mj],
                        vn,
                        vt,
                        xi,
                        dt,
                    )
                    # rolling resistance: +M on i, -M on j (I_r of two spheres turning
                    # about their contact points, I + m R^2 = 1.4 m R^2 each)
                    ii = 1.4 * mass[i] * ri * ri
                    ij = 1.4 * mass[j] * rj * rj
                    wr[0] = w[i, 0] - w[j, 0]
                    wr[1] = w[i, 1] - w[j, 1]
                    wr[2] = w[i, 2] - w[j, 2]
                    mx, my, mz, qx, qy, qz = _rolling(
                        roll[mi, mj], eta_r, rstar, fn, kn, ii * ij / (ii + ij), wr, mk, dt
                    )
                    if used < slots:
                        new_partner[used] = j
                        new_spring[used, 0] = kx
                        new_spring[used, 1] = ky
                        new_spring[used, 2] = kz
                        new_roll[used, 0] = qx
                        new_roll[used, 1] = qy
                        new_roll[used, 2] = qz
                        used += 1
                    else:
                        overflow = i
                    fx = fn * nx + tx
                    fy = fn * ny + ty
                    fz = fn * nz + tz
                    force[i, 0] += fx
                    force[i, 1] += fy
                    force[i, 2] += fz
                    force[j, 0] -= fx
                    force[j, 1] -= fy
                    force[j, 2] -= fz
                    # -R n x F_t on each (the tangential force on j is -F_t at +R_j n)
                    cxn = ny * tz - nz * ty
                    cyn = nz * tx - nx * tz
                    czn = nx * ty - ny * tx
                    torque[i, 0] -= ri * cxn
                    torque[i, 1] -= ri * cyn
                    torque[i, 2] -= ri * czn
                    torque[j, 0] -= rj * cxn
                    torque[j, 1] -= rj * cyn
                    torque[j, 2] -= rj * czn
                    torque[i, 0] += mx
                    torque[i, 1] += my
                    torque[i, 2] += mz
                    torque[j, 0] -= mx
                    torque[j, 1] -= my
                    torque[j, 2] -= mz
        partner[i, :] = new_partner
        spring[i, :, :] = new_spring
        roll_spring[i, :, :] = new_roll
    return overflow


@njit(cache=True, inline="always")
def face_touch2(radius, extra, dim):
    """The squared distance from a sphere's centre within which a face it touches has
    a particle of its first layer (dx / 2 behind the face, dx = extra / 2 apart; module
    docstring): (R + dx / 2)^2 + (dim - 1) (dx / 2)^2, to a relative 1e-9."""
    return ((radius + 0.25 * extra) ** 2 + (dim - 1) * (0.25 * extra) ** 2) * (1.0 + 1e-9)


@njit(cache=True)
def contact_possible(axes, spheres, cells, walls, grid, consts):
    """Whether any sphere may touch another grain's sphere or a wall within a step in
    which each sphere moves at most ``bound``: a pair of spheres closer than
    R_i + R_j + b_i + b_j, or a wall particle within sqrt(``face_touch2``) + b_i of a
    centre (no wall plane counts without one, ``wall_contacts``). Serial, it stops at
    the first such sphere.

    ``spheres`` = (x (ns, dim), radius, owner, bound (ns,) [m]); ``cells`` = (cell_of,
    cell_start, cell_order) of the spheres on the grain ``grid``; ``walls`` = (x,
    cell_start, cell_order) of the wall particles on it; ``consts`` = (the wall reach
    beyond the radius [m], the grid's stencil radius [m], ``CellGrid.radius``): a reach
    wider than that is beyond the neighbour stencil, and counts as a possible contact."""
    x, radius, owner, bound = spheres
    cell_of, cell_start, cell_order = cells
    wall_x, wall_start, wall_order = walls
    extra, size = consts
    ncell, period, offsets = grid
    three = len(axes) == 3
    dim = len(axes)
    widest = radius.max() + bound.max()
    if 2.0 * widest > size:
        return True
    walled = wall_x.shape[0] > 0
    if walled and math.sqrt(face_touch2(radius.max(), extra, dim)) + bound.max() > size:
        return True
    for i in range(x.shape[0]):
        cx, cy, cz = cell_coords(cell_of[i], ncell)
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2] if three else 0.0
        wall_reach = math.sqrt(face_touch2(radius[i], extra, dim)) + bound[i]
        for row in range(offsets.shape[0]):
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, cell_start
            )
            if ok:
                for part in range(2):
                    lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                    for slot in range(lo, hi):
                        j = cell_order[slot]
                        if j <= i or owner[j] == owner[i]:
                            continue
                        rx = xi0 - x[j, 0] + sx
                        ry = xi1 - x[j, 1] + sy
                        rz = (xi2 - x[j, 2] + sz) if three else 0.0
                        reach = radius[i] + radius[j] + bound[i] + bound[j]
                        if rx * rx + ry * ry + rz * rz < reach * reach:
                            return True
            if not walled:
                continue
            ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(
                row, cx, cy, cz, grid, wall_start
            )
            if not ok:
                continue
            for part in range(2):
                lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
                for slot in range(lo, hi):
                    k = wall_order[slot]
                    rx = xi0 - wall_x[k, 0] + sx
                    ry = xi1 - wall_x[k, 1] + sy
                    rz = (xi2 - wall_x[k, 2] + sz) if three else 0.0
                    if rx * rx + ry * ry + rz * rz < wall_reach * wall_reach:
                        return True
    return False


@njit(cache=True)
def first_layer_nearest(i, x, cell, reach, walls, cells, grid, plane, spacing):
    """The squared distance from the centre ``x[i]`` to the nearest wall particle on
    the first layer of ``plane`` = (nx, ny, nz, h) (the unit normal toward the centre
    and the centre's distance from the face): 0 < (x_i - x_k) . n - h <= ``spacing``,
    among the particles within ``reach``; inf for none (module docstring, "Walls").
    ``walls``, ``cells`` and ``grid`` as for ``wall_planes``."""
    wx_ = walls[0]
    cell_start, cell_order = cells
    ncell, period, offsets = grid
    three = wx_.shape[1] == 3
    nx, ny, nz, h = plane
    cx, cy, cz = cell_coords(cell, ncell)
    best = np.inf
    for row in range(offsets.shape[0]):
        ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(row, cx, cy, cz, grid, cell_start)
        if not ok:
            continue
        for part in range(2):
            lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
            for slot in range(lo, hi):
                k = cell_order[slot]
                rx = x[i, 0] - wx_[k, 0] + sx
                ry = x[i, 1] - wx_[k, 1] + sy
                rz = (x[i, 2] - wx_[k, 2] + sz) if three else 0.0
                r2 = rx * rx + ry * ry + rz * rz
                if r2 >= reach * reach or r2 >= best:
                    continue
                behind = rx * nx + ry * ny + rz * nz - h
                if 0.0 < behind <= spacing:
                    best = r2
    return best


@njit(cache=True, inline="always")
def wall_planes(i, x, cell, radius, reach, walls, owner, cells, grid, consts):
    """The wall planes a sphere of ``radius`` [m] at ``x[i]`` (on the grid's ``cell``)
    sees among the wall particles within ``reach`` [m] of its centre (module docstring,
    "Walls"), and which free rigid body owns each.

    The particles in front of the sphere (not behind their face by more than the
    radius) are grouped by normal (within ``aligned`` of the group's first one), with
    the weight (1 - r^2 / reach^2)^2; the planes are the heaviest groups, each more than
    the angle of ``same_plane`` from a heavier one (a box's faces; not the fanned normals
    behind its edges, nor a second group of a curved wall), at most ``slots``.
    ``walls`` = (x, v, normal, depth, back) of the wall particles; ``cells`` =
    (cell_start, cell_order) of the walls on ``grid``; ``consts`` = (slots, aligned,
    same_plane); ``owner`` = the rigid-state row of each wall particle's body, -1 off the
    free rigid bodies (empty: none). Returns (the chosen groups (slots,), how many, and
    per group the weight, sum w h (h the centre's distance from the face), sum w n,
    sum w v, the nearest particle's squared distance, the weight of its rigid-body
    particles and their row: -1 for none, -2 where two bodies' particles share it)."""
    wx_, wv, normal, depth, back = walls
    cell_start, cell_order = cells
    slots, aligned, same_plane = consts
    ncell, period, offsets = grid
    three = wx_.shape[1] == 3
    groups = 4 * slots
    cx, cy, cz = cell_coords(cell, ncell)
    reach2 = reach * reach
    first = np.zeros((groups, 3))
    wsum = np.zeros(groups)
    hsum = np.zeros(groups)
    nsum = np.zeros((groups, 3))
    vsum = np.zeros((groups, 3))
    nearest = np.full(groups, np.inf)
    owned = np.zeros(groups)
    owning = np.full(groups, -1, dtype=np.int64)
    owners = owner.shape[0] > 0
    found = 0
    for row in range(offsets.shape[0]):
        ok, sy, sz, lo0, hi0, sx0, lo1, hi1, sx1 = neighbour_row(row, cx, cy, cz, grid, cell_start)
        if not ok:
            continue
        for part in range(2):
            lo, hi, sx = (lo0, hi0, sx0) if part == 0 else (lo1, hi1, sx1)
            for slot in range(lo, hi):
                k = cell_order[slot]
                rx = x[i, 0] - wx_[k, 0] + sx
                ry = x[i, 1] - wx_[k, 1] + sy
                rz = (x[i, 2] - wx_[k, 2] + sz) if three else 0.0
                r2 = rx * rx + ry * ry + rz * rz
                if r2 >= reach2:
                    continue
                nkz = normal[k, 2] if three else 0.0
                proj = rx * normal[k, 0] + ry * normal[k, 1] + rz * nkz
                side, depth_k = wall_side(proj, depth[k], back[k])
                dist = side * proj - depth_k
                if dist < -radius:
                    # behind this face: the sphere faces another one
                    continue
                mx = side * normal[k, 0]
                my = side * normal[k, 1]
                mz = side * nkz
                c = -1
                for p in range(found):
                    if mx * first[p, 0] + my * first[p, 1] + mz * first[p, 2] > aligned:
                        c = p
                        break
                if c < 0:
                    if found == groups:
                        continue
                    c = found
                    found += 1
                    first[c, 0], first[c, 1], first[c, 2] = mx, my, mz
                fall = 1.0 - r2 / reach2
                wk = fall * fall
                nearest[c] = min(nearest[c], r2)
                wsum[c] += wk
                hsum[c] += wk * dist
                nsum[c, 0] += wk * mx
                nsum[c, 1] += wk * my
                nsum[c, 2] += wk * mz
                vsum[c, 0] += wk * wv[k, 0]
                vsum[c, 1] += wk * wv[k, 1]
                vsum[c, 2] += wk * wv[k, 2] if three else 0.0
                if owners and owner[k] >= 0:
                    owned[c] += wk
                    if owning[c] == -1:
                        owning[c] = owner[k]
                    elif owning[c] != owner[k]:
                        owning[c] = -2
    chosen = np.full(slots, -1, dtype=np.int64)
    planes = 0
    taken = np.zeros(groups, dtype=np.bool_)
    for _ in range(found):
        best = -1
        for c in range(found):
            if not taken[c] and (best < 0 or wsum[c] > wsum[best]):
                best = c
        taken[best] = True
        near = False
        for p in range(planes):
            o = chosen[p]
            dot = nsum[best, 0] * nsum[o, 0] + nsum[best, 1] * nsum[o, 1]
            dot += nsum[best, 2] * nsum[o, 2]
            lb = math.sqrt(nsum[best, 0] ** 2 + nsum[best, 1] ** 2 + nsum[best, 2] ** 2)
            lo_ = math.sqrt(nsum[o, 0] ** 2 + nsum[o, 1] ** 2 + nsum[o, 2] ** 2)
            if dot > same_plane * lb * lo_:
                near = True
                break
        if not near and planes < slots:
            chosen[planes] = best
            planes += 1
    return chosen, planes, wsum, hsum, nsum, vsum, nearest, owned, owning


@njit(parallel=True, cache=True)
def wall_contacts(axes, grains, wall_history, walls, rigid, cells, grid, tables, consts, out):
    """Sphere-wall contact forces and torques against each sphere's wall planes
    (module docstring, "Walls" and "Reaction on free rigid bodies"); gathers only, so
    parallel over the spheres.

    ``grains`` = (x, v, w, radius, mass, material) of the spheres as in
    ``grain_contacts``; ``wall_history`` = (the tangential spring and the plane normal
    (n, WALL_SLOTS, 6), the rolling spring torque (n, WALL_SLOTS, 3)) of each of a
    sphere's wall contacts (updated in place, zero for none); ``walls`` = (x, v, normal,
    depth, back) of the wall particles; ``rigid`` = (the rigid-state row of each wall
    particle's body, -1 off the free rigid bodies (nw,) int64; each row's centre of mass
    c (rows, 3)); ``cells`` = (cell of each sphere on the grain ``grid``, cell_start,
    cell_order of the walls); ``tables`` = (law, E*, G*, alpha, mu, mu_r per material
    pair: a sphere's material with itself, eta_r); ``consts`` = (reach beyond the radius
    [m], the cosines ``SAME_PLANE`` and ``ALIGNED``, dt); ``out`` = (force, torque)
    (n, 3), added into, and per wall slot the reaction on a free rigid body: its row
    (n, WALL_SLOTS) int64 (-1 for none, -2 for a plane of two bodies' particles), force
    (n, WALL_SLOTS, 3) [N] and torque about its c (n, WALL_SLOTS, 3) [N m], replaced."""
    x, v, w, radius, mass, material = grains
    grain_cell, cell_start, cell_order = cells
    wall_spring, wall_roll = wall_history
    owner, centre = rigid
    law, estar, gstar, alpha, mu, roll, eta_r = tables
    extra, same_plane, aligned, dt = consts
    force, torque, body_row, body_force, body_torque = out
    period = grid[1]
    three = len(axes) == 3
    slots = wall_spring.shape[1]
    planes_consts = (slots, aligned, same_plane)
    for i in prange(x.shape[0]):
        ri = radius[i]
        chosen, planes, wsum, hsum, nsum, vsum, nearest, owned, owning = wall_planes(
            i,
            x,
            grain_cell[i],
            ri,
            ri + extra,
            walls,
            owner,
            (cell_start, cell_order),
            grid,
            planes_consts,
        )
        new = np.zeros((slots, 6))
        new_roll = np.zeros((slots, 3))
        new_row = np.full(slots, -1, dtype=np.int64)
        new_force = np.zeros((slots, 3))
        new_torque = np.zeros((slots, 3))
        used = 0
        vt = np.empty(3)
        xi = np.empty(3)
        mk = np.empty(3)
        m = material[i]
        # the tangent planes of a convex wall's farther groups (a shaft's sides) have
        # no particle within the touch distance
        touch2 = face_touch2(ri, extra, len(axes))
        for p in range(planes):
            c = chosen[p]
            nlen = math.sqrt(nsum[c, 0] ** 2 + nsum[c, 1] ** 2 + nsum[c, 2] ** 2)
            if wsum[c] <= 0.0 or nlen <= 0.0:
                continue
            delta = ri - hsum[c] / wsum[c]
            if delta <= 0.0:
                continue
            nx = nsum[c, 0] / nlen
            ny = nsum[c, 1] / nlen
            nz = nsum[c, 2] / nlen
            if nearest[c] > touch2:
                # a box's edge: the face's last particles carry the other face's normal
                plane = (nx, ny, nz, hsum[c] / wsum[c])
                near2 = first_layer_nearest(
                    i,
                    x,
                    grain_cell[i],
                    ri + extra,
                    walls,
                    (cell_start, cell_order),
                    grid,
                    plane,
                    0.5 * extra,
                )
                if near2 > touch2:
                    continue
            # the sphere's contact point -R n against the wall's velocity
            ux = v[i, 0] - vsum[c, 0] / wsum[c] - ri * (w[i, 1] * nz - w[i, 2] * ny)
            uy = v[i, 1] - vsum[c, 1] / wsum[c] - ri * (w[i, 2] * nx - w[i, 0] * nz)
            uz = ((v[i, 2] - vsum[c, 2] / wsum[c]) if three else 0.0) - ri * (
                w[i, 0] * ny - w[i, 1] * nx
            )
            vn = ux * nx + uy * ny + uz * nz
            vt[0] = ux - vn * nx
            vt[1] = uy - vn * ny
            vt[2] = uz - vn * nz
            xi[:] = 0.0
            mk[:] = 0.0
            for old in range(slots):
                s = wall_spring[i, old]
                if s[3] * nx + s[4] * ny + s[5] * nz > same_plane:
                    xi[0], xi[1], xi[2] = _turned(s[:3], nx, ny, nz)
                    mk[:] = wall_roll[i, old]
                    break
            fn, kn, tx, ty, tz, kx, ky, kz = _pair_force(
                law,
                delta,
                ri,
                mass[i],
                estar[m, m],
                gstar[m, m],
                alpha[m, m],
                mu[m, m],
                vn,
                vt,
                xi,
                dt,
            )
            mx, my, mz, qx, qy, qz = _rolling(
                roll[m, m], eta_r, ri, fn, kn, 1.4 * mass[i] * ri * ri, w[i], mk, dt
            )
            new[used, 0], new[used, 1], new[used, 2] = kx, ky, kz
            new[used, 3], new[used, 4], new[used, 5] = nx, ny, nz
            new_roll[used, 0], new_roll[used, 1], new_roll[used, 2] = qx, qy, qz
            fx = fn * nx + tx
            fy = fn * ny + ty
            fz = fn * nz + tz
            b = owning[c]
            new_row[used] = b
            if b >= 0:
                # the body's share of the reaction, at the contact point x - R n
                share = owned[c] / wsum[c]
                ax = x[i, 0] - ri * nx - centre[b, 0]
                ay = x[i, 1] - ri * ny - centre[b, 1]
                az = (x[i, 2] - ri * nz - centre[b, 2]) if three else 0.0
                if period[0] > 0.0:
                    ax -= period[0] * np.round(ax / period[0])
                if period[1] > 0.0:
                    ay -= period[1] * np.round(ay / period[1])
                if three and period[2] > 0.0:
                    az -= period[2] * np.round(az / period[2])
                new_force[used, 0] = -share * fx
                new_force[used, 1] = -share * fy
                new_force[used, 2] = -share * fz
                new_torque[used, 0] = -share * (ay * fz - az * fy + mx)
                new_torque[used, 1] = -share * (az * fx - ax * fz + my)
                new_torque[used, 2] = -share * (ax * fy - ay * fx + mz)
            used += 1
            force[i, 0] += fx
            force[i, 1] += fy
            force[i, 2] += fz
            torque[i, 0] -= ri * (ny * tz - nz * ty)
            torque[i, 1] -= ri * (nz * tx - nx * tz)
            torque[i, 2] -= ri * (nx * ty - ny * tx)
            torque[i, 0] += mx
            torque[i, 1] += my
            torque[i, 2] += mz
        # whole-slice stores: ``a[i] = new`` into an array unpacked from a tuple is lost
        # inside prange (numba 0.68)
        wall_spring[i, :, :] = new
        wall_roll[i, :, :] = new_roll
        body_row[i, :] = new_row
        body_force[i, :, :] = new_force
        body_torque[i, :, :] = new_torque


@njit(cache=True, inline="always")
def quaternion_rotation(q):
    """The rotation matrix of the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    r = np.empty((3, 3))
    r[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    r[0, 1] = 2.0 * (x * y - w * z)
    r[0, 2] = 2.0 * (x * z + w * y)
    r[1, 0] = 2.0 * (x * y + w * z)
    r[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    r[1, 2] = 2.0 * (y * z - w * x)
    r[2, 0] = 2.0 * (x * z - w * y)
    r[2, 1] = 2.0 * (y * z + w * x)
    r[2, 2] = 1.0 - 2.0 * (x * x + y * y)
    return r


@njit(cache=True, inline="always")
def _angular_velocity(q, momentum, inertia):
    """w = R I^-1 R^T L (I the principal moments in the body frame) [rad/s]."""
    r = quaternion_rotation(q)
    out = np.zeros(3)
    for a in range(3):
        lb = r[0, a] * momentum[0] + r[1, a] * momentum[1] + r[2, a] * momentum[2]
        wb = lb / inertia[a]
        for d in range(3):
            out[d] += r[d, a] * wb
    return out


@njit(parallel=True, cache=True)
def clump_step(grains, spheres, dt):
    """One grain sub-step (symplectic Euler): the forces and torques of each grain's
    spheres gathered about its centre, F = F_0 + sum_s F_s and
    T = sum_s (R r_s) x F_s + T_s (F_0 its weight), then v += F dt / m, x += v dt,
    L += T dt, and the turn q <- exp(w dt) q with w = R I^-1 R^T L (a sphere's
    isotropic I makes w = L / I).

    ``grains`` = (x (n, dim), v, w (n, 3), L (n, 3), q (n, 4), mass, principal moments
    (n, 3), F_0 (n, 3)); ``spheres`` = (first sphere of each grain (n + 1), arm
    R r_s (ns, 3), force (ns, 3), torque (ns, 3))."""
    x, v, w, momentum, quat, mass, inertia, base = grains
    start, arm, force, torque = spheres
    dim = x.shape[1]
    for c in prange(x.shape[0]):
        fx, fy, fz = base[c, 0], base[c, 1], base[c, 2]
        tx = 0.0
        ty = 0.0
        tz = 0.0
        for s in range(start[c], start[c + 1]):
            gx, gy, gz = force[s, 0], force[s, 1], force[s, 2]
            fx += gx
            fy += gy
            fz += gz
            ax, ay, az = arm[s, 0], arm[s, 1], arm[s, 2]
            tx += ay * gz - az * gy + torque[s, 0]
            ty += az * gx - ax * gz + torque[s, 1]
            tz += ax * gy - ay * gx + torque[s, 2]
        f = (fx, fy, fz)
        for d in range(dim):
            v[c, d] += f[d] * dt / mass[c]
            x[c, d] += v[c, d] * dt
        if dim == 2:
            tx = 0.0
            ty = 0.0
        momentum[c, 0] += tx * dt
        momentum[c, 1] += ty * dt
        momentum[c, 2] += tz * dt
        q = quat[c]
        wn = _angular_velocity(q, momentum[c], inertia[c])
        # q <- (cos(|w| dt / 2), sin(|w| dt / 2) w / |w|) q
        speed = math.sqrt(wn[0] * wn[0] + wn[1] * wn[1] + wn[2] * wn[2])
        if speed > 0.0:
            half = 0.5 * speed * dt
            cw = math.cos(half)
            sw = math.sin(half) / speed
            ex, ey, ez = sw * wn[0], sw * wn[1], sw * wn[2]
            q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
            n0 = cw * q0 - ex * q1 - ey * q2 - ez * q3
            n1 = cw * q1 + ex * q0 + ey * q3 - ez * q2
            n2 = cw * q2 - ex * q3 + ey * q0 + ez * q1
            n3 = cw * q3 + ex * q2 - ey * q1 + ez * q0
            norm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3)
            q[0], q[1], q[2], q[3] = n0 / norm, n1 / norm, n2 / norm, n3 / norm
            wn = _angular_velocity(q, momentum[c], inertia[c])
        w[c, 0], w[c, 1], w[c, 2] = wn[0], wn[1], wn[2]


@njit(parallel=True, cache=True)
def place_spheres(grains, spheres):
    """Every sphere at its grain's pose: x_s = x + R r_s, v_s = v + w x R r_s and w_s = w.

    ``grains`` = (x, v, w, q); ``spheres`` = (owner, body-frame offset r_s (ns, 3),
    out: x_s, v_s, w_s, arm R r_s (ns, 3))."""
    x, v, w, quat = grains
    owner, offset, xs, vs, ws, arm = spheres
    dim = x.shape[1]
    for s in prange(owner.shape[0]):
        c = owner[s]
        r = quaternion_rotation(quat[c])
        for d in range(3):
            arm[s, d] = r[d, 0] * offset[s, 0] + r[d, 1] * offset[s, 1] + r[d, 2] * offset[s, 2]
        cross = (
            w[c, 1] * arm[s, 2] - w[c, 2] * arm[s, 1],
            w[c, 2] * arm[s, 0] - w[c, 0] * arm[s, 2],
            w[c, 0] * arm[s, 1] - w[c, 1] * arm[s, 0],
        )
        for d in range(dim):
            xs[s, d] = x[c, d] + arm[s, d]
            vs[s, d] = v[c, d] + cross[d]
        for d in range(3):
            ws[s, d] = w[c, d]


# ---------------------------------------------------------------------------- grains

#: the grains' arrays in ``state.extra``: all of their state, so a checkpoint carries
#: it. Per grain (a sphere, or a rod of spheres moving as one rigid clump):
GRAIN_KEYS = (
    "grain_x",  # centre of mass (n, dim) [m]
    "grain_v",  # its velocity (n, dim) [m/s]
    "grain_q",  # orientation quaternion (n, 4)
    "grain_momentum",  # angular momentum about the centre, world axes (n, 3) [kg m^2/s]
    "grain_w",  # the angular velocity of q and L (n, 3) [rad/s]
    "grain_mass",  # (n,) [kg]
    "grain_inertia",  # principal moments, body axes (the rod along x) (n, 3) [kg m^2]
    "grain_material",  # row of the grain tables (n,) int64
    "grain_body",  # the case body (n,) int64
    "grain_id",  # (n,) int64
    # per sphere, ordered by grain (``sphere_start``: each grain's first)
    "sphere_start",  # (n + 1,) int64
    "sphere_owner",  # its grain (ns,) int64
    "sphere_offset",  # its centre in the grain's body frame (ns, 3) [m]
    "sphere_diameter",  # (ns,) [m]
    "sphere_drag",  # the drag diameter of its grain (volume-equivalent sphere) (ns,) [m]
    "sphere_share",  # its share of its grain's drag and volume, 1 / spheres (ns,)
    "sphere_x",  # its centre (ns, dim) [m], and velocity (ns, dim) [m/s]
    "sphere_v",
    "sphere_partner",  # contact partners j > i (ns, CONTACT_SLOTS) int64, -1 for none
    "sphere_spring",  # their tangential springs (ns, CONTACT_SLOTS, 3) [m]
    "sphere_roll",  # their rolling spring torques (ns, CONTACT_SLOTS, 3) [N m]
    "sphere_wall_spring",  # spring [m] and normal of its wall contacts (ns, WALL_SLOTS, 6)
    "sphere_wall_roll",  # their rolling spring torques (ns, WALL_SLOTS, 3) [N m]
    "sphere_coupling",  # the fluid's force of the last rate evaluation (ns, dim) [N]
    "sphere_coupling_prev",  # ... and of the one before (ns, dim) [N]
)


@dataclass
class GrainTables:
    """Contact constants per pair of grain materials (module docstring): the law,
    E* and G* [Pa], alpha(e), the friction coefficient mu and the rolling friction
    coefficient mu_r, (n, n) each; the rolling damping ratio eta_r; the
    density [kg/m^3] per material; the grain step [s] and the wall reach beyond a
    grain's radius [m]; the drag closure (physics/dispersed.py)."""

    law: int
    estar: np.ndarray
    gstar: np.ndarray
    alpha: np.ndarray
    mu: np.ndarray
    roll: np.ndarray
    roll_damping: float
    density: np.ndarray
    dt: float
    wall_reach: float
    closure: int

    @property
    def kernel_tuple(self) -> tuple:
        return (
            self.law,
            self.estar,
            self.gstar,
            self.alpha,
            self.mu,
            self.roll,
            self.roll_damping,
        )


def grain_tables(
    law,
    density,
    youngs,
    poisson,
    restitution,
    friction,
    diameter,
    wall_reach,
    closure,
    fraction,
    rolling=None,
) -> GrainTables:
    """The ``GrainTables`` of grain materials (one entry per material in each list;
    ``rolling`` the rolling friction, default none): a pair of materials takes the mean
    of their restitutions and frictions; the step
    is ``fraction`` of ``grain_time_step`` of the smallest grain of ``diameter``."""
    density = np.asarray(density, dtype=float)
    estar, gstar = effective_moduli(youngs, poisson)
    e = np.asarray(restitution, dtype=float)
    f = np.asarray(friction, dtype=float)
    e_pair = 0.5 * (e[:, None] + e[None, :])
    alpha = np.vectorize(lambda value: restitution_damping(float(value), law))(e_pair)
    mu = 0.5 * (f[:, None] + f[None, :])
    r = np.zeros(len(f)) if rolling is None else np.asarray(rolling, dtype=float)
    roll = 0.5 * (r[:, None] + r[None, :])
    radius = 0.5 * float(np.min(diameter))
    mass = float(np.min(density)) * math.pi * (2.0 * radius) ** 3 / 6.0
    k = 2.0 * float(np.max(estar)) * 0.5 * radius
    stiff = int(np.argmax(youngs))
    dt = grain_time_step(
        law, density[stiff], youngs[stiff], poisson[stiff], radius, mass, k, fraction
    )
    return GrainTables(
        law, estar, gstar, alpha, mu, roll, ROLL_DAMPING, density, dt, wall_reach, closure
    )


def rod_offsets(diameter: float, length: float | None) -> np.ndarray:
    """Body-frame centres (k, 3) of the spheres of a grain: one sphere at the origin,
    or for a rod of ``length`` > ``diameter`` the fewest spheres along x, evenly from
    -(L - d) / 2 to (L - d) / 2, no more than d / 2 apart (so that the rod's surface
    dips by at most 1 - sqrt(3) / 2 = 13 % of its radius between two spheres)."""
    if length is None or length <= diameter:
        return np.zeros((1, 3))
    k = math.ceil((length - diameter) / (0.5 * diameter) - 1e-9) + 1
    out = np.zeros((k, 3))
    out[:, 0] = np.linspace(-0.5 * (length - diameter), 0.5 * (length - diameter), k)
    return out


def grain_mass_properties(density: float, diameter: float, length: float | None):
    """(mass [kg], principal moments (3,) [kg m^2], volume [m^3]): a sphere, or for a
    rod the solid cylinder of that diameter and length it stands for (axis x):
    m = rho pi d^2 L / 4, I_x = m d^2 / 8, I_y = I_z = m (3 d^2 / 4 + L^2) / 12."""
    if length is None or length <= diameter:
        volume = math.pi * diameter**3 / 6.0
        mass = density * volume
        return mass, np.full(3, 0.1 * mass * diameter**2), volume
    volume = 0.25 * math.pi * diameter**2 * length
    mass = density * volume
    across = mass * (0.75 * diameter**2 + length**2) / 12.0
    return mass, np.array([mass * diameter**2 / 8.0, across, across]), volume


def initial_grains(x, q, v, diameter, length, material, density, body=None) -> dict:
    """The ``state.extra`` entries (GRAIN_KEYS) of grains at ``x`` (n, dim) turned by
    ``q`` (n, 4) moving at ``v`` (n, dim), of ``diameter`` and ``length`` (n,; 0 or
    NaN for spheres) and ``material`` (n,) rows of the grain ``density`` table."""
    x = np.ascontiguousarray(x, dtype=float)
    n, dim = x.shape
    lengths = [None if not (lv > 0.0) else float(lv) for lv in np.asarray(length, dtype=float)]
    offsets, owner, diam, drag, share = [], [], [], [], []
    mass = np.zeros(n)
    inertia = np.zeros((n, 3))
    for c in range(n):
        d = float(diameter[c])
        off = rod_offsets(d, lengths[c])
        mass[c], inertia[c], volume = grain_mass_properties(
            float(density[material[c]]), d, lengths[c]
        )
        offsets.append(off)
        owner.append(np.full(len(off), c))
        diam.append(np.full(len(off), d))
        drag.append(np.full(len(off), (6.0 * volume / math.pi) ** (1.0 / 3.0)))
        share.append(np.full(len(off), 1.0 / len(off)))
    ns = sum(len(o) for o in offsets)
    start = np.zeros(n + 1, dtype=np.int64)
    start[1:] = np.cumsum([len(o) for o in offsets])
    out = {
        "grain_x": x,
        "grain_v": np.array(v, dtype=float).reshape(n, dim),
        "grain_q": np.array(q, dtype=float).reshape(n, 4),
        "grain_momentum": np.zeros((n, 3)),
        "grain_w": np.zeros((n, 3)),
        "grain_mass": mass,
        "grain_inertia": inertia,
        "grain_material": np.asarray(material, dtype=np.int64),
        "grain_body": np.zeros(n, dtype=np.int64) if body is None else np.asarray(body, np.int64),
        "grain_id": np.arange(n, dtype=np.int64),
        "sphere_start": start,
        "sphere_owner": np.concatenate(owner).astype(np.int64) if n else np.zeros(0, np.int64),
        "sphere_offset": np.concatenate(offsets) if n else np.zeros((0, 3)),
        "sphere_diameter": np.concatenate(diam) if n else np.zeros(0),
        "sphere_drag": np.concatenate(drag) if n else np.zeros(0),
        "sphere_share": np.concatenate(share) if n else np.zeros(0),
        "sphere_x": np.zeros((ns, dim)),
        "sphere_v": np.zeros((ns, dim)),
        "sphere_partner": np.full((ns, CONTACT_SLOTS), -1, dtype=np.int64),
        "sphere_spring": np.zeros((ns, CONTACT_SLOTS, 3)),
        "sphere_roll": np.zeros((ns, CONTACT_SLOTS, 3)),
        "sphere_wall_spring": np.zeros((ns, WALL_SLOTS, 6)),
        "sphere_wall_roll": np.zeros((ns, WALL_SLOTS, 3)),
        "sphere_coupling": np.zeros((ns, dim)),
        "sphere_coupling_prev": np.zeros((ns, dim)),
    }
    place_spheres(
        (out["grain_x"], out["grain_v"], out["grain_w"], out["grain_q"]),
        (
            out["sphere_owner"],
            out["sphere_offset"],
            out["sphere_x"],
            out["sphere_v"],
            np.zeros((ns, 3)),
            np.zeros((ns, 3)),
        ),
    )
    return out


class GrainModule(PhysicsModule):
    """Grains on the seam (physics/module.py): at every rate evaluation the fluid's
    force on their spheres and its reaction on the fluid (physics/dispersed.py); after
    it (``correct``) their own sub-steps over the fluid step, with the fluid's force
    held at what the fluid took over that step (the midpoint force of the predictor-
    corrector, the mean of the two end forces of the leapfrog), so that fluid and
    grains exchange momentum exactly; then the free rigid bodies take the sub-steps'
    mean reaction of the grains' wall contacts over the step (module docstring,
    "Reaction on free rigid bodies").

    ``gravity`` overrides the case's gravity on the grains (a test's, e.g. gravity on
    the grains alone)."""

    name = "grains"

    def __init__(
        self, config, state, tables: GrainTables, initial: dict | None = None, gravity=None
    ):
        self.tables = tables
        self.dim = config.dim
        self.gravity = None if gravity is None else np.asarray(gravity, dtype=float)
        ex = state.extra
        for key, value in (initial or {}).items():
            ex.setdefault(key, value)
        state.counters["grains"] = len(ex["grain_x"])
        self.axes = tuple(range(config.dim))
        #: the grains' own cell grid: cells as wide as a contact's reach
        diameters = ex["sphere_diameter"]
        d_max = float(diameters.max()) if len(diameters) else 0.0
        size = max(d_max, 0.5 * d_max + tables.wall_reach)
        lo = np.array(config.domain_lo, dtype=float)
        hi = np.array(config.domain_hi, dtype=float)
        wall_x = state.wall["x"]
        for d in range(config.dim):
            if not config.periodic[d] and len(wall_x):
                lo[d] = min(lo[d], wall_x[:, d].min())
                hi[d] = max(hi[d], wall_x[:, d].max())
        self.grid = CellGrid.build(lo, hi, size, config.periodic)
        for d in range(config.dim):
            if config.periodic[d] and self.grid.ncell[d] < 3:
                raise ValueError(
                    f"periodic axis {d} is shorter than three grain contact reaches ({size:g} m)"
                )
        self.cells = CellList(self.grid)
        self.wall_cells = CellList(self.grid)
        self._walls_binned = False
        self._fluid_bins = None
        #: R r_s of every sphere (set by ``place``)
        self.arm = np.zeros((len(diameters), 3))
        self._w = np.zeros((len(diameters), 3))
        self.place(state)

    def place(self, state) -> None:
        """The spheres at their grains' poses (``place_spheres``)."""
        ex = state.extra
        place_spheres(
            (ex["grain_x"], ex["grain_v"], ex["grain_w"], ex["grain_q"]),
            (
                ex["sphere_owner"],
                ex["sphere_offset"],
                ex["sphere_x"],
                ex["sphere_v"],
                self._w,
                self.arm,
            ),
        )
        wrap_periodic(ex["sphere_x"], self.grid.lo, self.grid.period)

    # --- coupling ---------------------------------------------------------------
    def rates(self, sim, time):
        ex = sim.state.extra
        x = ex["sphere_x"]
        force = np.zeros_like(ex["sphere_v"])
        fluid = sim.state.fluid
        if len(x) and len(fluid):
            cfg = sim.config
            if self._fluid_bins is None:
                self._fluid_bins = CellList(sim.grid)
            bins = self._fluid_bins
            bins.update(x)
            drag = ex["sphere_drag"]
            share = ex["sphere_share"]
            eps = np.ones(len(x))
            if self.tables.closure == DI_FELICE:
                fluid_fraction(
                    sim.axes,
                    x,
                    share * math.pi * drag**3 / 6.0,
                    (bins.cell_of, bins.cell_start, bins.cell_order),
                    sim.grid_tuple,
                    cfg.kern,
                    EPS_MIN,
                    eps,
                )
            mu = sim.fluid_module.particle_viscosity(fluid)
            if mu is None:
                mu = cfg.materials.viscosity[fluid["material"]]
            sample = np.zeros((len(x), 4 + 2 * self.dim))
            fcells = (sim.fluid_cells.cell_start, sim.fluid_cells.cell_order)
            sample_fluid(
                sim.axes,
                (x, bins.cell_of),
                (fluid["x"], fluid["v"], fluid["rho"], fluid["p"], fluid["mass"], mu),
                fcells,
                sim.grid_tuple,
                cfg.kern,
                sample,
            )
            coupling_force(self.tables.closure, ex["sphere_v"], drag, share, sample, eps, force)
            scatter_shared(
                sim.axes,
                (x, bins.cell_of),
                force,
                np.ascontiguousarray(sample[:, -1]),
                (fluid["x"], fluid["mass"]),
                fcells,
                sim.grid_tuple,
                cfg.kern,
                fluid["acc"],
            )
        ex["sphere_coupling_prev"] = ex["sphere_coupling"]
        ex["sphere_coupling"] = force

    # --- the grains' own steps --------------------------------------------------
    def correct(self, sim, dt):
        st = sim.state
        ex = st.extra
        if not len(ex["grain_x"]) or dt <= 0.0:
            return
        cfg = sim.config
        if cfg.integrator == "symplectic":
            fluid_force = 0.5 * (ex["sphere_coupling_prev"] + ex["sphere_coupling"])
        else:
            fluid_force = ex["sphere_coupling"].copy()
        g = self.gravity if self.gravity is not None else cfg.gravity_at(st.time)
        mass = ex["grain_mass"]
        weight = np.zeros((len(mass), 3))
        weight[:, : self.dim] = mass[:, None] * g[: self.dim]
        ns = len(ex["sphere_x"])
        coupling = np.zeros((ns, 3))
        coupling[:, : self.dim] = fluid_force
        owner = ex["sphere_owner"]
        sphere_mass = mass[owner]
        radius = 0.5 * ex["sphere_diameter"]
        wall = st.wall
        if len(wall) and (sim.walls_moving or not self._walls_binned):
            self.wall_cells.update(wall["x"])
            self._walls_binned = True
        self.cells.update(ex["sphere_x"])
        steps = self.sub_steps(sim, coupling, weight, dt)
        sub = dt / steps
        force = np.empty((ns, 3))
        torque = np.empty((ns, 3))
        spheres = (ex["sphere_x"], ex["sphere_v"], self._w, radius, sphere_mass)
        spheres += (ex["grain_material"][owner], owner)
        clumps = (ex["grain_x"], ex["grain_v"], ex["grain_w"], ex["grain_momentum"])
        clumps += (ex["grain_q"], mass, ex["grain_inertia"], weight)
        history = (ex["sphere_partner"], ex["sphere_spring"], ex["sphere_roll"])
        tables = self.tables.kernel_tuple
        grid = self.grid.kernel_tuple
        rigid = sim.module("rigid")
        wall_owner, centre = self.rigid_owners(sim, rigid)
        reaction = (
            np.full((ns, WALL_SLOTS), -1, dtype=np.int64),
            np.zeros((ns, WALL_SLOTS, 3)),
            np.zeros((ns, WALL_SLOTS, 3)),
        )
        loads = np.zeros((len(centre), 3))
        moments = np.zeros((len(centre), 3))
        for step in range(steps):
            if step:
                self.cells.update(ex["sphere_x"])
            force[:] = coupling
            torque[:] = 0.0
            cells = (self.cells.cell_of, self.cells.cell_start, self.cells.cell_order)
            over = grain_contacts(
                self.axes, spheres, history, cells, grid, tables, sub, (force, torque)
            )
            if over >= 0:
                raise PhysicsError(
                    f"a sphere of grain {int(ex['grain_id'][owner[over]])} touches more than"
                    f" {CONTACT_SLOTS} others at once (overlapping placement?)"
                )
            if len(wall):
                wall_contacts(
                    self.axes,
                    spheres[:6],
                    (ex["sphere_wall_spring"], ex["sphere_wall_roll"]),
                    (wall["x"], wall["v"], wall["normal"], wall["depth"], wall["back"]),
                    (wall_owner, centre),
                    (self.cells.cell_of, self.wall_cells.cell_start, self.wall_cells.cell_order),
                    grid,
                    tables,
                    (self.tables.wall_reach, SAME_PLANE, ALIGNED, sub),
                    (force, torque, *reaction),
                )
                if rigid is not None:
                    self.gather_reaction(ex, reaction, loads, moments)
            clump_step(clumps, (ex["sphere_start"], self.arm, force, torque), sub)
            wrap_periodic(ex["grain_x"], self.grid.lo, self.grid.period)
            self.place(st)
        if rigid is not None and (loads.any() or moments.any()):
            rigid.take_loads(st, loads / steps, moments / steps, dt)
        self.remove_exits(sim)

    def rigid_owners(self, sim, rigid):
        """(the rigid-state row of each wall particle's body, -1 off the free rigid
        bodies, empty where the case has none; each row's centre of mass (rows, 3)) for
        ``wall_contacts``."""
        wall = sim.state.wall
        if rigid is None:
            return np.zeros(0, dtype=np.int64), np.zeros((0, 3))
        rows = rigid.table(sim.state)
        return rigid.row_of[wall["body"]], np.ascontiguousarray(rows[:, RIGID_POSITION])

    def gather_reaction(self, ex, reaction, loads, moments) -> None:
        """Adds a sub-step's reaction of the spheres' wall contacts on each free rigid
        body (``wall_contacts``) into ``loads`` and ``moments`` (rows, 3), in sphere
        order (so a restart sums them alike)."""
        row, force, torque = reaction
        if (row == -2).any():
            sphere = int(np.flatnonzero((row == -2).any(axis=1))[0])
            grain = int(ex["grain_id"][ex["sphere_owner"][sphere]])
            raise PhysicsError(
                f"a sphere of grain {grain} meets a wall plane made of the particles of two"
                " free rigid bodies at once (their faces flush side by side); its reaction"
                " cannot be shared between them"
            )
        hit = row >= 0
        if hit.any():
            np.add.at(loads, row[hit], force[hit])
            np.add.at(moments, row[hit], torque[hit])

    def sub_steps(self, sim, coupling, weight, dt) -> int:
        """The grain sub-steps of a fluid step ``dt``: ceil(dt / grain step), or one
        where no sphere touched anything at the last evaluation and no contact is
        possible within the step (``contact_possible``), from the bound on each
        sphere's displacement over dt with no contact force, ``CLEARANCE`` times
        dt (|v| + |F| dt / m + (|L| + T dt) |R r_s| / I_min): F the grain's weight and
        fluid force (``weight`` (n, 3), ``coupling`` (ns, 3)), held over the step,
        T = sum_s |R r_s| |F_s| the most their torque can be, I_min its least
        principal moment; with moving walls, plus ``CLEARANCE`` dt times the fastest
        wall particle's speed. Every input is in the checkpointed state, so a restart
        takes the same sub-steps. The spheres' cells must be current."""
        full = max(1, math.ceil(dt / self.tables.dt - 1e-9))
        if full == 1:
            return 1
        ex = sim.state.extra
        # a contact of the last evaluation (a partner, a wall plane's normal) may last
        if (ex["sphere_partner"][:, 0] >= 0).any() or ex["sphere_wall_spring"][:, 0, 3:].any():
            return full
        start = ex["sphere_start"][:-1]
        owner = ex["sphere_owner"]
        arm = np.sqrt((self.arm * self.arm).sum(axis=1))
        force = weight + np.add.reduceat(coupling, start, axis=0)
        lever = np.add.reduceat(arm * np.sqrt((coupling * coupling).sum(axis=1)), start)
        momentum = np.sqrt((ex["grain_momentum"] ** 2).sum(axis=1))
        spin = (momentum + lever * dt) / ex["grain_inertia"].min(axis=1)
        v = ex["grain_v"]
        speed = np.sqrt((v * v).sum(axis=1))
        speed += np.sqrt((force * force).sum(axis=1)) / ex["grain_mass"] * dt
        bound = CLEARANCE * dt * (speed[owner] + spin[owner] * arm)
        wall = sim.state.wall
        if sim.walls_moving and len(wall):
            # a moving wall (an impeller) closes the gap from its side too
            bound += CLEARANCE * dt * float(np.sqrt((wall["v"] * wall["v"]).sum(axis=1)).max())
        possible = contact_possible(
            self.axes,
            (ex["sphere_x"], 0.5 * ex["sphere_diameter"], owner, bound),
            (self.cells.cell_of, self.cells.cell_start, self.cells.cell_order),
            (wall["x"], self.wall_cells.cell_start, self.wall_cells.cell_order),
            self.grid.kernel_tuple,
            (self.tables.wall_reach, self.grid.radius),
        )
        return full if possible else 1

    def remove_exits(self, sim) -> None:
        """Grains whose centre left the domain (on an axis that is not periodic) are
        removed with their spheres and contacts, and counted (``grains_left``)."""
        st = sim.state
        ex = st.extra
        cfg = sim.config
        x = ex["grain_x"]
        lo = np.asarray(cfg.domain_lo, dtype=float)
        hi = np.asarray(cfg.domain_hi, dtype=float)
        closed = ~np.asarray(cfg.periodic, dtype=bool)
        gone = (((x < lo) | (x > hi)) & closed).any(axis=1)
        if not gone.any():
            return
        keep = ~gone
        owner = ex["sphere_owner"]
        kept = keep[owner]
        # old sphere index -> new, -1 for a removed one
        renumber = np.full(len(owner) + 1, -1, dtype=np.int64)
        renumber[:-1][kept] = np.arange(int(kept.sum()))
        per_grain = np.diff(ex["sphere_start"])[keep]
        for key in GRAIN_KEYS:
            if key.startswith("grain_"):
                ex[key] = np.ascontiguousarray(ex[key][keep])
            elif key != "sphere_start":
                ex[key] = np.ascontiguousarray(ex[key][kept])
        ex["sphere_start"] = np.concatenate([[0], np.cumsum(per_grain)]).astype(np.int64)
        ex["sphere_owner"] = np.repeat(np.arange(len(per_grain)), per_grain).astype(np.int64)
        ex["sphere_partner"] = renumber[ex["sphere_partner"]]
        self.arm = self.arm[kept].copy()
        self._w = self._w[kept].copy()
        st.counters["grains"] = len(ex["grain_x"])
        st.counters["grains_left"] = st.counters.get("grains_left", 0) + int(gone.sum())

    def dt_limit(self, sim):
        """h / |v| of the fastest sphere (the fluid's force on it is then sampled within
        a kernel of where it acts), and the drag relaxation time m / (3 pi mu d f) of
        the quickest grain (the fluid's force is held over a fluid step)."""
        ex = sim.state.extra
        v = ex["sphere_v"]
        if not len(v):
            return math.inf
        limit = math.inf
        speed = float(np.sqrt((v * v).sum(axis=1)).max())
        if speed > 0.0:
            limit = sim.config.h / speed
        mu = float(np.max(sim.config.materials.viscosity))
        rho = float(np.max(sim.config.materials.rho0))
        if mu > 0.0:
            d = ex["sphere_drag"]
            re = rho * d * speed / mu
            factor = 1.0 + 0.15 * re**0.687
            tau = ex["grain_mass"][ex["sphere_owner"]] / (3.0 * math.pi * mu * d * factor)
            limit = min(limit, float(tau.min()))
        return limit
