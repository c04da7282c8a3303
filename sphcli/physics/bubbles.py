"""Discrete gas bubbles in a liquid: drag, buoyancy, added mass, collisions, coalescence,
breakup, emitters and escape at the free surface (issue 16, CASE_FORMAT.md "Particulates
and bubbles").

A bubble is a sphere of gas volume V [m^3] (diameter d = (6 V / pi)^(1/3)), position x
and velocity v, always with three components (z = 0 in a 2D case). The liquid is seen
only through what the caller samples at the bubbles (the fluid-coupling module
physics/dispersed.py in a run, an analytic field in the tests): its velocity u [m/s],
its pressure-gradient acceleration a_p = -grad p / rho_l [m/s^2] (-g in water at rest)
and, where known, its material acceleration A = Du/Dt [m/s^2] (zero otherwise).

Equation of motion (a point bubble; Magnaudet & Eames, Annu. Rev. Fluid Mech. 32 (2000)
659, eq. 4.1 with the history force left out), per unit bubble volume:

    (rho_g + C_am rho_l) dv/dt = rho_g g + rho_l a_p + C_am rho_l A + f_D
    f_D = -(3 / 4) rho_l C_d |w| w / d,   w = v - u,   Re = rho_l |w| d / mu_l

the weight, the liquid's pressure gradient (buoyancy: rho_l a_p = -grad p), the added
mass C_am rho_l (A - dv/dt) with C_am = 1/2 (a sphere) and the drag. The drag closures
(``drag_phi``; Eo = |g| (rho_l - rho_g) d^2 / sigma):

    schiller_naumann       C_d = 24 / Re (1 + 0.15 Re^0.687) for Re < 1000, else 0.44
                           (Schiller & Naumann, Z. Ver. Dtsch. Ing. 77 (1933) 318)
    tomiyama_pure          C_d = max(min(16 / Re (1 + 0.15 Re^0.687), 48 / Re),
                                     8/3 Eo / (Eo + 4))
    tomiyama_contaminated  C_d = max(24 / Re (1 + 0.15 Re^0.687), 8/3 Eo / (Eo + 4))
                           (Tomiyama, Kataoka, Zun & Sakaguchi, JSME Int. J. B 41
                           (1998) 472)

In still water a bubble rises at the U of (rho_l - rho_g) |g| d = (3 / 4) rho_l C_d U^2.

Integration (``advance_bubbles``): backward Euler in the drag, with the other forces
taken at the sampled liquid state, then x <- x + dt v'. Per bubble, w' = v' - u solves

    (m / dt) w' + K(|w'|) w' = (m / dt) (v - u) + S =: r,   m = rho_g + C_am rho_l,
    S = rho_g g + rho_l a_p + C_am rho_l A,   K(s) = (3 / 4) rho_l C_d(s) s / d,

so w' is parallel to r and its length solves a scalar equation in Re that is monotone
(C_d Re^2 increases with Re for every closure): safeguarded Newton to round-off. This is
stable for any dt, whereas the explicit step needs dt below the drag relaxation time
m d^2 / (18 mu_l C_d Re / 24): 3e-4 s for a 0.1 mm air bubble in water and 3e-6 s at
10 um, far below a fluid step; sub-stepping would cost hundreds of sub-steps there, and
would still move with the step of the slowest bubble. Its fixed point is the
exact force balance, so a bubble reaches its closure's terminal velocity exactly
whatever dt (the transient is first order in dt). The drag f_D and added mass the
bubble took are read back from the update itself, m (v' - v) / dt - S and
C_am rho_l (A - (v' - v) / dt), and the liquid takes -V (f_D + f_am) (``reaction``):
what the bubble's momentum gains from the liquid beyond its undisturbed stress, the
liquid loses, to round-off.

Collisions (``bubble_contacts``, a cell list of the bubbles' own): two bubbles closer
than r_i + r_j and approaching at v_app = -(v_j - v_i) . n > 0 merge when coalescence is
on and v_app is below the critical velocity (infinite: always), into V = V_i + V_j at
the volume-weighted centre with the volume-weighted velocity (gas volume, mass and
momentum conserved to round-off); otherwise they bounce as hard spheres with
restitution e (masses proportional to V, so the gas momentum is conserved exactly).

Walls and grains (``bubble_walls``, ``bubble_grains``, last in the step, after the
bubble-bubble collisions, whose merges and splits may reach into a wall): hard,
frictionless contacts. A bubble of radius R sees the wall particles k within R + dx of
its centre (at most the fluid grid's stencil radius, the support 2 h: a bubble over
2 (2 h - dx) wide finds its walls late), each giving the distance of the centre from
the surface in front of it, s_k (x - x_k) . n_k - d_k (side s_k and depth d_k of
physics/boundary.wall_side), and groups them into planes as the grains do
(physics/grains.py, "Walls": groups of normals within 10 degrees, weight
(1 - r^2 / reach^2)^2, the heaviest groups more than 45 degrees apart, up to three: a
box's corner; a plane counts only where a particle of its first layer lies within
sqrt((R + dx / 2)^2 + (dim - 1) (dx / 2)^2) of the centre).
At a plane of normal n_w, distance h < R and velocity v_w (the weighted mean of its
particles', for moving walls), the bubble is put back onto the surface,
x <- x + (R - h) n_w, and its approach v_n = (v - v_w) . n_w < 0 turns into -e v_n
(restitution e, ``restitution``) if the bubble was clear of the plane at the start of
the step (h - dt v_n > 1e-6 R, ``TOUCHING``), and into 0 if it was touching already:
it slides along the surface. The second rule is what lets a bubble come to rest under
a plate: its buoyancy brings it back against the plate in every step, and a rebound
from a contact that was there already would make it jitter at e times the speed it
gained in the step. A bubble that arrives from clear liquid bounces (a 2 mm bubble at
0.29 m/s under a plate, at e = 0.5 and steps of 1 ms: 4 times in 22 ms, then it rests;
tests/unit/test_bubbles.py). On a flat face the plane is exact. At a box's edge the
face's last particles carry the other face's normal, and a particle of another group
on the plane's first layer stands in for them (physics/grains.py, "Walls"): bubbles
resting under a block stay out of it to round-off up to its edge (4e-15 R;
tests/regression/test_restart_bubbles.py; before, one 3.4 mm from the edge rested
3e-4 R into it, and with h = 1.5 dx one within a spacing of the edge 8 % R).

A grain's sphere (centre x_s, radius R_s, velocity v_s, of a grain of mass M,
world inverse inertia I^-1 = R_q diag(1 / I_k) R_q^T and arm a = x_s - x_g) and a bubble
closer than R + R_s collide along n = (x - x_s) / |x - x_s| as two hard spheres: the
bubble is put back to touching, x <- x + (R + R_s - |x - x_s|) n (the grain is left
where it is), and when they approach, v_n = (v - v_s) . n < 0, they exchange the impulse

    J = -(1 + e) v_n / (1 / m_b + 1 / M + (a x n) . I^-1 (a x n)),   m_b = (rho_g + C_am rho_l) V

(e as at the walls, 0 for a resting contact): the bubble's velocity gains J n / m_b, the
grain's -J n / M, its angular momentum -J a x n and its angular velocity
-J I^-1 (a x n), and every sphere of the grain the velocity of that change, so linear
and angular momentum are conserved to round-off (the bubble's inertia m_b is what its
equation of motion moves: its gas and its added mass). Neither contact is periodic,
as the bubbles' own are not; impacts (not resting contacts) are counted with the
bounces (``BOUNCED``).

Breakup (``split_bubbles``): a bubble with We = rho_l |w|^2 d / sigma above the critical
Weber number splits into two of V / 2 (exact in floating point) and the parent's
velocity, side by side across w in the x-y plane (along x when w is along z), their
surfaces ``SPLIT_GAP`` times a daughter's diameter apart: volume and momentum are
conserved exactly. The gap keeps the two from merging again at once: touching, they
would, as soon as the liquid sampled at each (SPH noise of a few mm/s) gave them the
least approach, and a bubble at the breakup Weber number would split and merge every
step (measured in cases/bubble_column_2d.yaml: 10^4 of each in 3,700 steps, touching).

Emitters (``BubbleSystem.emit``): each has a phase accumulator p, p <- p + rate * (the
part of [t, t + dt) within [start, stop)), and emits floor(p) bubbles (p keeps the
rest) at rest, placed uniformly in its box by a splitmix64 generator (Steele, Lea &
Flood, OOPSLA 2014) whose 64-bit state is one word per emitter. Nucleation sites on a
wall (``NucleationSites``) do the same with rate_per_area times their area, and place
each bubble at a site drawn by area, touching the wall. Phases, generator words and
counters live in the ``BubbleState`` (``state.extra`` in a run), so a restart emits
the same bubbles at the same places, bit for bit.

2D: a bubble is a sphere whose centre moves in the x-y plane, and stands for a row of
such spheres a spacing s (``row_spacing``, default the particle spacing) apart along z,
all moving alike: 1 / s spheres per metre of depth. Its reaction on the liquid per
metre of depth (the fluid's masses are per metre in 2D) is that of the row, -V (f_D +
f_am) / s [N/m], and the gas per metre of depth is sum V / s [m^3/m]. Two rows merge
sphere by sphere (V = V_i + V_j) and split into two rows of V / 2, so coalescence and
breakup keep the gas per metre to round-off; an emitter's rate counts rows, and a
nucleation site of length l in the plane stands for the area l s. With s of the order
of the particle spacing the void fraction a row makes in the liquid around it,
V / (s dx^2), is what one such bubble per fluid particle makes in 3D, V / dx^3; with
s = 1 m (one bubble per metre of depth) the liquid would hardly feel them.

Escape: bubbles the caller finds out of the liquid (above a surface height, or with the
fluid's kernel less than half covered) are removed; their number and gas volume are
counted.

``BubbleSystem`` is the physics on its own (the liquid sampled by the caller, as the
tests do); ``BubbleModule`` puts it on the module seam with the fluid sampled and the
reactions scattered by physics/dispersed.py.

Measured (scripts/bench.py case p, NUMBA_NUM_THREADS=1, on a 2-core machine shared
with other work, so +-50 %): 10^4 bubbles of 2 mm in 99,828 fluid particles (156,399
with the walls) at dx = 16.9 mm, 3D: ``BubbleModule.rates`` 47-81 ms per step, of
which dispersed.sample_fluid 33-58 ms, dispersed.scatter_shared 19-35 ms (one sweep:
the kernel sums are the sample's) and the drag-implicit update 1-3 ms; ``correct``
4-7 ms (collisions 2 ms; the walls only for bubbles next to one); against the rest of
the step (0.17-0.27 s) the bubbles' share is 0.30-0.32 (0.302, 0.304, 0.302, 0.324 in
four runs; 0.38 with the two-sweep scatter), at the issue's target of 0.30.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from sphcli.physics.dispersed import RHO, VELOCITY, sample_fluid, scatter_shared
from sphcli.physics.grains import (
    ALIGNED,
    SAME_PLANE,
    face_touch2,
    first_layer_nearest,
    quaternion_rotation,
    wall_planes,
)
from sphcli.physics.module import PhysicsModule
from sphcli.solver.neighbours import CellList

#: drag closure name -> the enum the kernels switch on
DRAG_CLOSURES = {"schiller_naumann": 0, "tomiyama_pure": 1, "tomiyama_contaminated": 2}

#: entries of ``BubbleState.counts``
NEXT_ID, EMITTED, ESCAPED, MERGED, SPLIT, BOUNCED = range(6)
COUNT_NAMES = ("next_id", "emitted", "escaped", "merged", "split", "bounced")

#: wall planes per bubble (three: a box's corner)
WALL_PLANES = 3
#: a bubble whose gap to a wall or grain at the start of the step was below this
#: fraction of its radius was touching it: it slides rather than bounces
TOUCHING = 1e-6

#: the gap between the surfaces of the two halves of a split bubble, in daughter
#: diameters [-] (module docstring, "Breakup")
SPLIT_GAP = 0.2

#: the state's counters a ``BubbleModule`` keeps after every step (the totals probe's
#: columns, io/probes.py): the bubbles present, their gas volume [m^3], and how many
#: have left (at the free surface or out of the domain) since the start
BUBBLE_COUNTERS = ("bubbles", "gas_volume", "escaped_bubbles")

#: keys of a ``BubbleState`` in ``state.extra``
EXTRA_KEYS = (
    "bubbles_x",
    "bubbles_v",
    "bubbles_volume",
    "bubbles_id",
    "bubbles_phase",
    "bubbles_rng",
    "bubbles_counts",
    "bubbles_escaped_volume",
)


def sphere_volume(d):
    """pi d^3 / 6 [m^3] of a diameter d [m]."""
    return math.pi / 6.0 * np.asarray(d, dtype=np.float64) ** 3


def sphere_diameter(volume):
    """(6 V / pi)^(1/3) [m] of a volume V [m^3]."""
    return np.cbrt(6.0 / math.pi * np.asarray(volume, dtype=np.float64))


# ---------------------------------------------------------------------------- drag


@njit(cache=True)
def drag_phi(closure, re, eo):
    """phi(Re) = C_d Re^2 of a closure (module docstring) and dphi/dRe.

    The drag per unit bubble volume is (3 mu^2 / (4 rho_l d^3)) phi(Re), finite at
    Re = 0 where C_d itself is not. ``closure`` is a value of ``DRAG_CLOSURES``: 0
    schiller_naumann, 1 tomiyama_pure, 2 tomiyama_contaminated."""
    viscous = re * (1.0 + 0.15 * re**0.687)
    dviscous = 1.0 + 0.15 * 1.687 * re**0.687
    shape = 8.0 / 3.0 * eo / (eo + 4.0)
    if closure == 0:
        if re < 1000.0:
            return 24.0 * viscous, 24.0 * dviscous
        return 0.44 * re * re, 0.88 * re
    if closure == 1:
        phi, dphi = 16.0 * viscous, 16.0 * dviscous
        if 48.0 * re < phi:
            phi, dphi = 48.0 * re, 48.0
    else:
        phi, dphi = 24.0 * viscous, 24.0 * dviscous
    if shape * re * re > phi:
        return shape * re * re, 2.0 * shape * re
    return phi, dphi


@njit(cache=True)
def implicit_reynolds(closure, a, b, rhs, eo):
    """The Re >= 0 of a Re + b phi(Re) = rhs (a, b > 0, rhs >= 0): safeguarded Newton
    in the bracket [0, rhs / a] (the left side increases with Re)."""
    if rhs <= 0.0:
        return 0.0
    lo, hi = 0.0, rhs / a
    re = hi
    for _ in range(200):
        phi, dphi = drag_phi(closure, re, eo)
        resid = a * re + b * phi - rhs
        if resid == 0.0:
            return re
        if resid > 0.0:
            hi = re
        else:
            lo = re
        new = re - resid / (a + b * dphi)
        if abs(new - re) <= 1e-14 * re:
            return new
        if not lo < new < hi:
            new = 0.5 * (lo + hi)
        if hi - lo <= 1e-15 * hi:
            return new
        re = new
    return re


@njit(cache=True)
def advance_bubbles(x, v, volume, liquid, consts, closure, dt, reaction):
    """One backward-Euler-in-drag step of every bubble (module docstring), in place.

    x, v (n, 3) [m, m/s]; volume (n,) [m^3]; ``liquid`` = (u, a_p, A), each (n, 3), at
    the bubbles [m/s, m/s^2, m/s^2]; ``consts`` = (g (3,), rho_l, mu_l, rho_g, sigma,
    C_am) [m/s^2, kg/m^3, Pa s, kg/m^3, N/m, -]; ``reaction`` (n, 3) receives the
    force on the liquid -V (f_D + f_am) [N]."""
    u, ap, acc = liquid
    g, rho_l, mu_l, rho_g, sigma, c_am = consts
    gmag = math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
    m = rho_g + c_am * rho_l
    r = np.empty(3)
    s = np.empty(3)
    for i in range(len(volume)):
        d = (6.0 / math.pi * volume[i]) ** (1.0 / 3.0)
        eo = gmag * (rho_l - rho_g) * d * d / sigma
        a = m * mu_l / (dt * rho_l * d)
        b = 0.75 * mu_l * mu_l / (rho_l * d**3)
        for k in range(3):
            s[k] = rho_g * g[k] + rho_l * ap[i, k] + c_am * rho_l * acc[i, k]
            r[k] = m / dt * (v[i, k] - u[i, k]) + s[k]
        rmag = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
        re = implicit_reynolds(closure, a, b, rmag, eo)
        scale = mu_l * re / (rho_l * d * rmag) if rmag > 0.0 else 0.0
        for k in range(3):
            vnew = u[i, k] + scale * r[k]
            dvdt = (vnew - v[i, k]) / dt
            f_drag = m * dvdt - s[k]
            f_added = c_am * rho_l * (acc[i, k] - dvdt)
            reaction[i, k] = -volume[i] * (f_drag + f_added)
            v[i, k] = vnew
            x[i, k] += dt * vnew


# ---------------------------------------------------------------------------- contacts


@njit(cache=True)
def dense_cells(x, cell, cap):
    """A dense cell list of the points x (n, 3) over their bounding box: cells at least
    ``cell`` wide, widened by 1.5 at a time until there are at most ``cap`` of them (so
    a few points spread far apart cost no memory). Returns (lo (3,), the cell width,
    ncell (3,), each point's cell coordinates (n, 3), start, order): the points of flat
    cell c = cx + ncell_x (cy + ncell_y cz) are order[start[c]:start[c + 1]]."""
    n = x.shape[0]
    lo = np.empty(3)
    extent = np.empty(3)
    for k in range(3):
        lo[k] = x[:, k].min()
        extent[k] = x[:, k].max() - lo[k]
    ncell = np.empty(3, dtype=np.int64)
    while True:
        for k in range(3):
            ncell[k] = int(extent[k] / cell) + 1
        if ncell[0] * ncell[1] * ncell[2] <= cap:
            break
        cell *= 1.5
    coords = np.empty((n, 3), dtype=np.int64)
    key = np.empty(n, dtype=np.int64)
    for i in range(n):
        for k in range(3):
            coords[i, k] = min(int((x[i, k] - lo[k]) / cell), ncell[k] - 1)
        key[i] = coords[i, 0] + ncell[0] * (coords[i, 1] + ncell[1] * coords[i, 2])
    # counting sort
    start = np.zeros(ncell[0] * ncell[1] * ncell[2] + 1, dtype=np.int64)
    for i in range(n):
        start[key[i] + 1] += 1
    for c in range(len(start) - 1):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        order[fill[key[i]]] = i
        fill[key[i]] += 1
    return lo, cell, ncell, coords, start, order


@njit(cache=True)
def bubble_contacts(x, v, volume, alive, params, tally):
    """Bubble-bubble collisions and coalescence (module docstring), in place.

    ``params`` = (coalesce (bool), critical approach velocity [m/s] (inf: any),
    restitution e [-]); a merged bubble's partner gets ``alive`` False. The cell list
    (``dense_cells``) has cells at least the largest diameter wide and at most 8 n + 64
    of them. Pairs are taken in a fixed order (by index i, then j > i in cell order),
    so the result is reproducible; a bubble grown by a merge meets new neighbours in
    the next step. ``tally`` (2,) gains the merges and the bounces."""
    n = len(volume)
    if n < 2:
        return
    radius = np.empty(n)
    for i in range(n):
        radius[i] = 0.5 * (6.0 / math.pi * volume[i]) ** (1.0 / 3.0)
    _, _, ncell, coords, start, order = dense_cells(x, 2.0 * radius.max(), 8 * n + 64)
    for i in range(n):
        for dz in range(-1, 2):
            cz = coords[i, 2] + dz
            if cz < 0 or cz >= ncell[2]:
                continue
            for dy in range(-1, 2):
                cy = coords[i, 1] + dy
                if cy < 0 or cy >= ncell[1]:
                    continue
                # the three cells along x of a row are consecutive: one range
                row = ncell[0] * (cy + ncell[1] * cz)
                first = row + max(coords[i, 0] - 1, 0)
                last = row + min(coords[i, 0] + 1, ncell[0] - 1)
                for q in range(start[first], start[last + 1]):
                    j = order[q]
                    if j <= i or not alive[i] or not alive[j]:
                        continue
                    _collide_pair(i, j, x, v, volume, radius, alive, params, tally)


@njit(cache=True)
def _collide_pair(i, j, x, v, volume, radius, alive, params, tally):
    """Merge or bounce bubbles i and j if they touch and approach (``bubble_contacts``)."""
    coalesce, critical, restitution = params
    sx = x[j, 0] - x[i, 0]
    sy = x[j, 1] - x[i, 1]
    sz = x[j, 2] - x[i, 2]
    reach = radius[i] + radius[j]
    dist2 = sx * sx + sy * sy + sz * sz
    if dist2 >= reach * reach or dist2 == 0.0:
        return
    dist = math.sqrt(dist2)
    normal = (sx / dist, sy / dist, sz / dist)
    vn = 0.0
    for k in range(3):
        vn += (v[j, k] - v[i, k]) * normal[k]
    if vn >= 0.0:
        return
    if coalesce and -vn < critical:
        vi, vj = volume[i], volume[j]
        total = vi + vj
        for k in range(3):
            x[i, k] = (vi * x[i, k] + vj * x[j, k]) / total
            v[i, k] = (vi * v[i, k] + vj * v[j, k]) / total
        volume[i] = total
        radius[i] = 0.5 * (6.0 / math.pi * total) ** (1.0 / 3.0)
        alive[j] = False
        tally[0] += 1
        return
    impulse = -(1.0 + restitution) * vn / (1.0 / volume[i] + 1.0 / volume[j])
    for k in range(3):
        v[i, k] -= impulse / volume[i] * normal[k]
        v[j, k] += impulse / volume[j] * normal[k]
    tally[1] += 1


@njit(cache=True, inline="always")
def _restitution(gap_before, radius, restitution, touching):
    """The restitution of a contact whose gap at the start of the step was
    ``gap_before`` [m]: e for an impact, 0 for a bubble that was already touching,
    within ``touching`` of its radius (it slides, held against the surface by its
    buoyancy; module docstring, "Walls and grains")."""
    return restitution if gap_before > touching * radius else 0.0


@njit(parallel=True, cache=True)
def bubble_walls(x, v, radius, which, walls, cells, grid, consts, hits):
    """Bubble-wall contacts (module docstring, "Walls and grains"), in place; gathers
    only, parallel over the bubbles.

    x, v (n, 3) [m, m/s] after the step's move; radius (n,) [m]; ``which`` the indices
    of the bubbles to look at (those with a wall particle in the stencil); ``walls`` = (x, v,
    normal, depth, back) of the wall particles (m, dim); ``cells`` = (each bubble's cell
    on the fluid ``grid``, cell_start, cell_order of the walls); ``consts`` = (the
    wall particles' spacing dx [m], the largest reach (``CellGrid.radius``) [m], the
    planes kept per bubble, the cosines ``ALIGNED`` and ``SAME_PLANE``, restitution e
    [-], ``TOUCHING``, dt [s]); ``hits`` (n,) int64 gains each bubble's impacts (not
    the resting contacts)."""
    cell_of = cells[0]
    extra, cap, slots, aligned, same_plane, restitution, touching, dt = consts
    dim = walls[0].shape[1]
    planes_consts = (slots, aligned, same_plane)
    no_owners = np.zeros(0, dtype=np.int64)  # bubbles push no rigid body
    for q in prange(which.shape[0]):
        i = which[q]
        ri = radius[i]
        reach = min(ri + extra, cap)
        chosen, planes, wsum, hsum, nsum, vsum, nearest, _, _ = wall_planes(
            i, x, cell_of[i], ri, reach, walls, no_owners, cells[1:], grid, planes_consts
        )
        # a face the bubble touches has a particle of its first layer (dx / 2 behind it,
        # dx apart) within this distance of the centre; the tangent planes of a convex
        # wall's farther groups have none
        touch2 = face_touch2(ri, 2.0 * extra, dim)
        for p in range(planes):
            c = chosen[p]
            nlen = math.sqrt(nsum[c, 0] ** 2 + nsum[c, 1] ** 2 + nsum[c, 2] ** 2)
            if wsum[c] <= 0.0 or nlen <= 0.0:
                continue
            h = hsum[c] / wsum[c]
            if h >= ri:
                continue
            nx = nsum[c, 0] / nlen
            ny = nsum[c, 1] / nlen
            nz = nsum[c, 2] / nlen
            if nearest[c] > touch2:
                # a box's edge (physics/grains.py, "Walls")
                near2 = first_layer_nearest(
                    i, x, cell_of[i], reach, walls, cells[1:], grid, (nx, ny, nz, h), extra
                )
                if near2 > touch2:
                    continue
            ux = v[i, 0] - vsum[c, 0] / wsum[c]
            uy = v[i, 1] - vsum[c, 1] / wsum[c]
            uz = v[i, 2] - vsum[c, 2] / wsum[c]
            vn = ux * nx + uy * ny + uz * nz
            x[i, 0] += (ri - h) * nx
            x[i, 1] += (ri - h) * ny
            x[i, 2] += (ri - h) * nz
            if vn < 0.0:
                e = _restitution(h - ri - dt * vn, ri, restitution, touching)
                v[i, 0] -= (1.0 + e) * vn * nx
                v[i, 1] -= (1.0 + e) * vn * ny
                v[i, 2] -= (1.0 + e) * vn * nz
                if e > 0.0:
                    hits[i] += 1


@njit(cache=True)
def bubble_grains(x, v, radius, mass, spheres, grains, consts, hits):
    """Bubble-grain contacts (module docstring, "Walls and grains"), in place, serial
    (a grain takes the impulses of every bubble that meets it).

    x, v (n, 3) [m, m/s] of the bubbles after the step's move, radius (n,) [m], mass
    (n,) their inertia (rho_g + C_am rho_l) V [kg]; ``spheres`` = (x, v (ns, dim), radius
    (ns,), owner (ns,), body-frame offset (ns, 3)) of the grains' spheres; ``grains`` =
    (first sphere of each grain (ng + 1), v (ng, dim), angular momentum L (ng, 3),
    angular velocity w (ng, 3), quaternion q (ng, 4), mass (ng,), principal moments
    (ng, 3)), updated with the spheres' velocities; ``consts`` = (restitution e,
    ``TOUCHING``, dt); ``hits`` (n,) int64 gains each bubble's impacts."""
    sx, sv, sradius, owner, offset = spheres
    start, gv, momentum, w, quat, gmass, inertia = grains
    restitution, touching, dt = consts
    dim = sx.shape[1]
    ns = sx.shape[0]
    if ns == 0 or x.shape[0] == 0:
        return
    centres = np.zeros((ns, 3))
    centres[:, :dim] = sx
    lo, cell, ncell, coords, cstart, order = dense_cells(
        centres, sradius.max() + radius.max(), 8 * ns + 64
    )
    arm = np.empty(3)
    cross = np.empty(3)
    inv = np.empty((3, 3))
    d = np.empty(3)
    u = np.empty(3)
    n = np.empty(3)
    dv = np.empty(3)
    dl = np.empty(3)
    dw = np.empty(3)
    for i in range(x.shape[0]):
        c0 = int(math.floor((x[i, 0] - lo[0]) / cell))
        c1 = int(math.floor((x[i, 1] - lo[1]) / cell))
        c2 = int(math.floor((x[i, 2] - lo[2]) / cell))
        for dz in range(-1, 2):
            cz = c2 + dz
            if cz < 0 or cz >= ncell[2]:
                continue
            for dy in range(-1, 2):
                cy = c1 + dy
                if cy < 0 or cy >= ncell[1]:
                    continue
                first = max(c0 - 1, 0)
                last = min(c0 + 1, ncell[0] - 1)
                if first > last:
                    continue
                row = ncell[0] * (cy + ncell[1] * cz)
                for slot in range(cstart[row + first], cstart[row + last + 1]):
                    s = order[slot]
                    for k in range(3):
                        d[k] = x[i, k] - centres[s, k]
                        u[k] = v[i, k] - (sv[s, k] if k < dim else 0.0)
                    reach = radius[i] + sradius[s]
                    dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
                    if dist2 >= reach * reach or dist2 == 0.0:
                        continue
                    dist = math.sqrt(dist2)
                    for k in range(3):
                        n[k] = d[k] / dist
                    vn = u[0] * n[0] + u[1] * n[1] + u[2] * n[2]
                    for k in range(3):
                        x[i, k] += (reach - dist) * n[k]
                    if vn >= 0.0:
                        continue
                    g = owner[s]
                    r = quaternion_rotation(quat[g])
                    for a in range(3):
                        arm[a] = r[a, 0] * offset[s, 0] + r[a, 1] * offset[s, 1]
                        arm[a] += r[a, 2] * offset[s, 2]
                    # the world inverse inertia R I^-1 R^T
                    for a in range(3):
                        for b in range(3):
                            inv[a, b] = 0.0
                            for m in range(3):
                                inv[a, b] += r[a, m] * r[b, m] / inertia[g, m]
                    cross[0] = arm[1] * n[2] - arm[2] * n[1]
                    cross[1] = arm[2] * n[0] - arm[0] * n[2]
                    cross[2] = arm[0] * n[1] - arm[1] * n[0]
                    turn = 0.0
                    for a in range(3):
                        for b in range(3):
                            turn += cross[a] * inv[a, b] * cross[b]
                    e = _restitution(dist - reach - dt * vn, radius[i], restitution, touching)
                    impulse = -(1.0 + e) * vn / (1.0 / mass[i] + 1.0 / gmass[g] + turn)
                    if e > 0.0:
                        hits[i] += 1
                    for k in range(3):
                        v[i, k] += impulse / mass[i] * n[k]
                    # the grain takes -impulse n at its sphere's centre
                    for a in range(3):
                        dv[a] = -impulse / gmass[g] * n[a]
                        dl[a] = -impulse * cross[a]
                    for a in range(3):
                        momentum[g, a] += dl[a]
                        dw[a] = 0.0
                        for b in range(3):
                            dw[a] += inv[a, b] * dl[b]
                        w[g, a] += dw[a]
                    for k in range(dim):
                        gv[g, k] += dv[k]
                    for t in range(start[g], start[g + 1]):
                        for a in range(3):
                            arm[a] = r[a, 0] * offset[t, 0] + r[a, 1] * offset[t, 1]
                            arm[a] += r[a, 2] * offset[t, 2]
                        spin = (
                            dw[1] * arm[2] - dw[2] * arm[1],
                            dw[2] * arm[0] - dw[0] * arm[2],
                            dw[0] * arm[1] - dw[1] * arm[0],
                        )
                        for k in range(dim):
                            sv[t, k] += dv[k] + spin[k]


# ---------------------------------------------------------------------------- emission


@njit(cache=True)
def splitmix64(state):
    """Advance the one-word generator ``state`` (a uint64 array of one) and return a
    uniform number in [0, 1) from its top 53 bits (splitmix64, module docstring)."""
    state[0] += np.uint64(0x9E3779B97F4A7C15)
    z = state[0]
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return float(z >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def place_in_box(lo, hi, dim, count, state):
    """``count`` points uniform in the box [lo, hi] (3 components, z = 0 in 2D), drawn
    from the generator word ``state`` (advanced in place)."""
    out = np.zeros((count, 3))
    for i in range(count):
        for k in range(dim):
            out[i, k] = lo[k] + (hi[k] - lo[k]) * splitmix64(state)
    return out


@njit(cache=True)
def place_at_sites(points, normals, cumulative, offset, count, state):
    """``count`` points at sites drawn with probability proportional to their area
    (``cumulative`` the running sum of the areas), each ``offset`` [m] out along its
    site's normal, from the generator word ``state`` (advanced in place)."""
    out = np.empty((count, 3))
    total = cumulative[-1]
    for i in range(count):
        k = np.searchsorted(cumulative, splitmix64(state) * total, side="right")
        k = min(k, len(cumulative) - 1)
        for c in range(3):
            out[i, c] = points[k, c] + offset * normals[k, c]
    return out


def seed_words(seed: int, count: int) -> np.ndarray:
    """The initial generator words of ``count`` emitters from a case's ``seed``: the
    splitmix64 outputs of the seed, one per emitter, as uint64."""
    word = np.array([seed % 2**64], dtype=np.uint64)
    out = np.empty(count, dtype=np.uint64)
    for e in range(count):
        splitmix64(word)
        out[e] = word[0]
    return out


# ---------------------------------------------------------------------------- state


@dataclass
class BubbleState:
    """Everything that evolves: the bubbles (x, v (n, 3), volume (n,), id (n,)), the
    emitters' phases and generator words, the counters (``COUNT_NAMES``) and the gas
    volume that escaped [m^3]."""

    x: np.ndarray
    v: np.ndarray
    volume: np.ndarray
    id: np.ndarray
    phase: np.ndarray
    rng: np.ndarray
    counts: np.ndarray = field(default_factory=lambda: np.zeros(len(COUNT_NAMES), np.int64))
    escaped_volume: np.ndarray = field(default_factory=lambda: np.zeros(1))

    @classmethod
    def empty(cls, n_emitters: int, seed: int = 0) -> BubbleState:
        """No bubbles; emitters at phase 0 with words from ``seed``."""
        return cls(
            x=np.zeros((0, 3)),
            v=np.zeros((0, 3)),
            volume=np.zeros(0),
            id=np.zeros(0, dtype=np.int64),
            phase=np.zeros(n_emitters),
            rng=seed_words(seed, n_emitters),
        )

    def __len__(self) -> int:
        return len(self.volume)

    @property
    def diameter(self) -> np.ndarray:
        """Diameters [m]."""
        return sphere_diameter(self.volume)

    def gas_volume(self) -> float:
        """Gas volume of the bubbles present [m^3]."""
        return float(self.volume.sum())

    def add(self, x: np.ndarray, v: np.ndarray, volume: np.ndarray) -> None:
        """Append bubbles with new ids."""
        n = len(volume)
        first = int(self.counts[NEXT_ID])
        self.x = np.concatenate([self.x, x])
        self.v = np.concatenate([self.v, v])
        self.volume = np.concatenate([self.volume, volume])
        self.id = np.concatenate([self.id, np.arange(first, first + n, dtype=np.int64)])
        self.counts[NEXT_ID] += n

    def keep(self, mask: np.ndarray) -> None:
        """Keep only the bubbles where ``mask`` is True."""
        self.x, self.v = self.x[mask], self.v[mask]
        self.volume, self.id = self.volume[mask], self.id[mask]

    def save(self, extra: dict) -> None:
        """Copies of every array into ``extra`` (``EXTRA_KEYS``)."""
        values = (self.x, self.v, self.volume, self.id, self.phase, self.rng)
        for key, value in zip(EXTRA_KEYS, values + (self.counts, self.escaped_volume), strict=True):
            extra[key] = value.copy()

    @classmethod
    def load(cls, extra: dict) -> BubbleState:
        """The state ``save`` wrote (copies)."""
        return cls(*(np.array(extra[key]) for key in EXTRA_KEYS))


# ---------------------------------------------------------------------------- system


@dataclass(frozen=True)
class Emitter:
    """Bubbles of one diameter [m] born at ``rate`` [1/s] in the box [lo, hi] [m]
    between ``start`` and ``stop`` [s]."""

    name: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    rate: float
    diameter: float
    start: float = 0.0
    stop: float = math.inf


@dataclass(frozen=True, eq=False)
class NucleationSites:
    """Bubbles of one diameter [m] departing from a wall surface at ``rate_per_area``
    [1/(s m^2)]: its points (m, 3) [m], their unit normals into the liquid and the area
    each stands for (m,) [m^2] (2D: its length in the plane times the row spacing, so a
    site bears rows). A bubble is born touching its site, at points + d / 2 normals, at
    rest."""

    name: str
    points: np.ndarray
    normals: np.ndarray
    areas: np.ndarray
    rate_per_area: float
    diameter: float


def wall_sites(name, wall, spacing, row_spacing, rate_per_area, diameter) -> NucleationSites:
    """The nucleation sites of a wall body: its outer layer of particles (depth d_k
    behind the surface below one spacing), moved along their normals onto the surface,
    x_k + d_k n_k, each standing for spacing^2 of it [m^2] in 3D (``row_spacing`` None)
    and in 2D for spacing x ``row_spacing`` [m^2] (module docstring, "2D"): a site bears
    rows of spheres. ``wall`` = (x (m, dim), normal (m, dim),
    depth (m,)) of the body's particles."""
    x, normal, behind = wall
    dim = x.shape[1]
    outer = np.flatnonzero(behind < spacing)
    points = np.zeros((len(outer), 3))
    normals = np.zeros((len(outer), 3))
    normals[:, :dim] = normal[outer]
    points[:, :dim] = x[outer] + behind[outer, None] * normal[outer]
    areas = np.full(len(outer), spacing * (spacing if dim == 3 else row_spacing))
    return NucleationSites(name, points, normals, areas, rate_per_area, diameter)


@dataclass(frozen=True)
class BubbleParameters:
    """The fixed parameters of a bubble system (units in brackets).

    ``closure`` is a name of ``DRAG_CLOSURES``; ``coalescence_velocity`` the critical
    approach velocity below which touching bubbles merge [m/s] (inf: always);
    ``restitution`` that of bounces off bubbles, walls and grains [-]; ``breakup_weber``
    inf for no breakup; ``gravity`` has 3 components [m/s^2]; ``row_spacing`` [m] the
    spacing along z of the row of spheres a 2D bubble stands for (module docstring,
    "2D"), needed in 2D and None in 3D; the emitters' phases and words come first in
    the state, then the sites'."""

    liquid_density: float
    liquid_viscosity: float
    gas_density: float
    surface_tension: float
    gravity: tuple[float, float, float]
    closure: str = "tomiyama_pure"
    dim: int = 3
    added_mass: float = 0.5
    coalescence: bool = True
    coalescence_velocity: float = math.inf
    restitution: float = 0.5
    breakup_weber: float = math.inf
    row_spacing: float | None = None
    emitters: tuple[Emitter, ...] = ()
    sites: tuple[NucleationSites, ...] = ()


@dataclass
class Sample:
    """The liquid at the bubbles, (n, 3) each: velocity u [m/s], pressure-gradient
    acceleration a_p = -grad p / rho_l [m/s^2], material acceleration Du/Dt [m/s^2]."""

    u: np.ndarray
    pressure_acc: np.ndarray
    material_acc: np.ndarray


def _overlap(time: float, dt: float, start: float, stop: float) -> float:
    """The length of [time, time + dt) within [start, stop) [s]."""
    return max(0.0, min(time + dt, stop) - max(time, start))


def _births(phase: np.ndarray, k: int, expected: float) -> int:
    """Advance the phase accumulator k by the ``expected`` births and take out the whole
    bubbles it holds."""
    phase[k] += expected
    count = int(math.floor(phase[k]))
    phase[k] -= count
    return count


class BubbleSystem:
    """The bubble physics of ``BubbleParameters`` acting on a ``BubbleState``.

    ``step`` is one fluid step: ``emit`` the bubbles born in [t, t + dt), sample the
    liquid at every bubble, ``advance`` (drag-implicit), ``breakup``, ``collide``, then
    ``escape`` the ones out of the liquid. A coupled run calls the same pieces with the
    fluid-coupling module's samples and scatters the returned reactions, and then
    ``walls`` and ``grains`` with the simulation's wall particles and grains."""

    def __init__(self, params: BubbleParameters):
        self.params = params
        self.closure = DRAG_CLOSURES[params.closure]
        p = params
        if (p.dim == 2) != (p.row_spacing is not None) or (p.row_spacing or 1.0) <= 0.0:
            raise ValueError(
                f"row_spacing ({p.row_spacing}) must be a positive spacing in 2D and None"
                f" in 3D (dim = {p.dim})"
            )
        #: spheres per metre of depth a bubble stands for [1/m] (2D: 1 / row_spacing);
        #: 1 in 3D, where a bubble is one sphere
        self.per_depth = 1.0 / p.row_spacing if p.dim == 2 else 1.0
        self.consts = (
            np.asarray(p.gravity, dtype=np.float64),
            p.liquid_density,
            p.liquid_viscosity,
            p.gas_density,
            p.surface_tension,
            p.added_mass,
        )
        self._cumulative = [np.cumsum(site.areas) for site in p.sites]

    def initial_state(self, seed: int = 0) -> BubbleState:
        return BubbleState.empty(len(self.params.emitters) + len(self.params.sites), seed)

    def emit(self, state: BubbleState, time: float, dt: float) -> int:
        """Add the bubbles every emitter and nucleation site bears in [time, time + dt),
        at rest; returns how many."""
        total = 0
        for e, em in enumerate(self.params.emitters):
            count = _births(state.phase, e, em.rate * _overlap(time, dt, em.start, em.stop))
            if count:
                word = state.rng[e : e + 1]
                lo, hi = np.asarray(em.lo, np.float64), np.asarray(em.hi, np.float64)
                x = place_in_box(lo, hi, self.params.dim, count, word)
                state.add(x, np.zeros((count, 3)), np.full(count, sphere_volume(em.diameter)))
                total += count
        for s, site in enumerate(self.params.sites, start=len(self.params.emitters)):
            cumulative = self._cumulative[s - len(self.params.emitters)]
            count = _births(state.phase, s, site.rate_per_area * cumulative[-1] * dt)
            if count:
                word = state.rng[s : s + 1]
                args = (site.points, site.normals, cumulative, 0.5 * site.diameter)
                x = place_at_sites(*args, count, word)
                state.add(x, np.zeros((count, 3)), np.full(count, sphere_volume(site.diameter)))
                total += count
        state.counts[EMITTED] += total
        return total

    def advance(self, state: BubbleState, sample: Sample, dt: float) -> np.ndarray:
        """Move every bubble over dt in the sampled liquid; the reactions on the liquid
        [N], (n, 3), one per bubble at its position before the step."""
        reaction = np.zeros((len(state), 3))
        advance_bubbles(
            state.x,
            state.v,
            state.volume,
            (sample.u, sample.pressure_acc, sample.material_acc),
            self.consts,
            self.closure,
            dt,
            reaction,
        )
        return reaction

    def weber(self, state: BubbleState, u: np.ndarray) -> np.ndarray:
        """We = rho_l |v - u|^2 d / sigma of every bubble."""
        w = state.v - u
        rho_l, sigma = self.params.liquid_density, self.params.surface_tension
        return rho_l * (w * w).sum(axis=1) * state.diameter / sigma

    def breakup(self, state: BubbleState, u: np.ndarray) -> int:
        """Split every bubble above ``breakup_weber`` in the liquid velocity u (module
        docstring); returns how many split."""
        split = np.flatnonzero(self.weber(state, u) > self.params.breakup_weber)
        if not len(split):
            return 0
        w = state.v[split] - u[split]
        across = np.stack([-w[:, 1], w[:, 0], np.zeros(len(split))], axis=1)
        norm = np.linalg.norm(across, axis=1)
        flat = norm == 0.0
        across[flat] = (1.0, 0.0, 0.0)
        norm[flat] = 1.0
        half = 0.5 * state.volume[split]
        reach = 0.5 * (1.0 + SPLIT_GAP) * sphere_diameter(half)
        offset = across / norm[:, None] * reach[:, None]
        centre = state.x[split]
        state.volume[split] = half
        state.x[split] = centre - offset
        state.add(centre + offset, state.v[split].copy(), half.copy())
        state.counts[SPLIT] += len(split)
        return len(split)

    def collide(self, state: BubbleState) -> None:
        """Collisions and coalescence of the bubbles (``bubble_contacts``)."""
        alive = np.ones(len(state), dtype=np.bool_)
        tally = np.zeros(2, dtype=np.int64)
        p = self.params
        bubble_contacts(
            state.x,
            state.v,
            state.volume,
            alive,
            (p.coalescence, p.coalescence_velocity, p.restitution),
            tally,
        )
        state.counts[MERGED] += tally[0]
        state.counts[BOUNCED] += tally[1]
        if not alive.all():
            state.keep(alive)

    def walls(self, state: BubbleState, walls, cells, grid, spacing, cap, dt, which=None) -> int:
        """Bubbles that reached a wall over the step bounce off or slide along it
        (``bubble_walls``; ``walls`` = (x, v, normal, depth, back) of the wall particles,
        ``cells`` = (each bubble's cell on the fluid ``grid``, the walls' cell_start and
        cell_order), ``spacing`` theirs [m], ``cap`` the grid's cell [m]; ``which`` the
        bubbles that may touch a wall, default all); returns the impacts, counted with
        the bounces."""
        hits = np.zeros(len(state), dtype=np.int64)
        p = self.params
        consts = (spacing, cap, WALL_PLANES, ALIGNED, SAME_PLANE, p.restitution, TOUCHING, dt)
        if which is None:
            which = np.arange(len(state))
        radius = 0.5 * state.diameter
        bubble_walls(state.x, state.v, radius, which, walls, cells, grid, consts, hits)
        count = int(hits.sum())
        state.counts[BOUNCED] += count
        return count

    def grains(self, state: BubbleState, extra: dict, dt: float) -> int:
        """Bubbles that met a grain's sphere over the step bounce off it, and the grain
        takes the opposite impulse (``bubble_grains``; ``extra`` holds the grains as
        physics/grains.GRAIN_KEYS, updated in place); returns the impacts, counted with
        the bounces."""
        hits = np.zeros(len(state), dtype=np.int64)
        p = self.params
        bubble_grains(
            state.x,
            state.v,
            0.5 * state.diameter,
            (p.gas_density + p.added_mass * p.liquid_density) * state.volume,
            (
                extra["sphere_x"],
                extra["sphere_v"],
                0.5 * extra["sphere_diameter"],
                extra["sphere_owner"],
                extra["sphere_offset"],
            ),
            (
                extra["sphere_start"],
                extra["grain_v"],
                extra["grain_momentum"],
                extra["grain_w"],
                extra["grain_q"],
                extra["grain_mass"],
                extra["grain_inertia"],
            ),
            (p.restitution, TOUCHING, dt),
            hits,
        )
        count = int(hits.sum())
        state.counts[BOUNCED] += count
        return count

    def escape(self, state: BubbleState, in_liquid: np.ndarray) -> int:
        """Remove (and count, with their gas volume) the bubbles not ``in_liquid``."""
        out = ~np.asarray(in_liquid, dtype=np.bool_)
        n = int(out.sum())
        if n:
            state.counts[ESCAPED] += n
            state.escaped_volume[0] += state.volume[out].sum()
            state.keep(~out)
        return n

    def step(self, state: BubbleState, time: float, dt: float, sample, in_liquid):
        """One step (class docstring). ``sample(x)`` gives the ``Sample`` at the points
        x (n, 3), ``in_liquid(x)`` a bool per point; returns the points where the liquid
        was sampled and the reactions there [N]."""
        self.emit(state, time, dt)
        points = state.x.copy()
        liquid = sample(points)
        reaction = self.advance(state, liquid, dt)
        self.breakup(state, liquid.u)
        self.collide(state)
        self.escape(state, in_liquid(state.x))
        return points, reaction

    def dt_limit(self, state: BubbleState) -> float:
        """Half a radius per step for the fastest bubble relative to its size, so that
        collisions are not stepped over [s] (the drag sets no limit)."""
        if not len(state):
            return math.inf
        speed = np.linalg.norm(state.v, axis=1)
        moving = speed > 0.0
        if not moving.any():
            return math.inf
        return float((0.25 * state.diameter[moving] / speed[moving]).min())


# ---------------------------------------------------------------------------- seam


class BubbleModule(PhysicsModule):
    """Bubbles on the seam (physics/module.py), two-way coupled to the fluid through
    physics/dispersed.py.

    ``rates`` (once per step, where the integrator evaluates the fluid's rates): the
    fluid sampled at the bubbles (``sample_fluid``: Shepard velocity and density, and
    the pressure gradient of a kernel-weighted linear fit, exact for hydrostatics), so
    a_p = -grad p / rho_f and, for want of the fluid's acceleration at the bubble, the
    inviscid Du/Dt = a_p + g (zero at rest); the drag-implicit update of the bubbles'
    velocities over the step (kept until ``correct``) and its reaction, scattered onto
    the fluid particles around each bubble (``scatter_shared``, with the sample's
    kernel sums: their mass-weighted
    accelerations sum to the reaction to round-off). ``correct`` commits the update,
    removes (counting them) the bubbles whose sample found the fluid's kernel less than
    ``fill`` covered (sum_j W_ij dx^dim below it: the free surface) or that left the
    domain, then breakup, collisions and coalescence, the contacts with the walls (the
    simulation's wall particles and their cell list) and with the grains
    (``state.extra``, after the grain module's own sub-steps of the step), and the
    emissions of the step. It must come after the fluid module, which overwrites the fluid's
    accelerations, and after the grain module in the loop's list. The state is a
    ``BubbleState`` in ``state.extra`` (``store``), so a checkpoint restarts it bit
    for bit.

    The fluid takes each reaction over the time the integrator gives that rate
    evaluation's accelerations; the bubble over the step: the two agree at a constant
    step. 2D cases: a bubble stands for a row of spheres ``row_spacing`` apart along z
    (module docstring, "2D"), so the fluid, whose masses are per metre of depth, takes
    its reaction times ``per_depth`` = 1 / row_spacing [N/m], and the ``gas_volume``
    counter is per metre of depth [m^3/m].

    After every step (and when made) the bubbles are also in ``state.extra`` and their
    totals in the state's counters (``BUBBLE_COUNTERS``), where frames (their own point
    set, io/frames.py) and the totals probe read them."""

    name = "bubbles"

    def __init__(self, config, state, system: BubbleSystem, seed: int = 0, fill: float = 0.5):
        self.system = system
        self.dim = config.dim
        self.fill = fill
        self.lo = np.zeros(3)
        self.hi = np.zeros(3)
        self.lo[: self.dim] = config.domain_lo
        self.hi[: self.dim] = config.domain_hi
        if "bubbles_x" in state.extra:
            self.bubbles = BubbleState.load(state.extra)
        else:
            self.bubbles = system.initial_state(seed)
        self._publish(state)
        self._bins = None
        #: the update of the last rate evaluation: velocities, sampled liquid velocity
        #: and, per bubble, whether the fluid's kernel was covered
        self._pending: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def rates(self, sim, time):
        st = sim.state
        b = self.bubbles
        fluid = st.fluid
        self._pending = None
        if not len(b) or not len(fluid) or st.dt <= 0.0:
            return
        cfg = sim.config
        dim = self.dim
        if self._bins is None:
            self._bins = CellList(sim.grid)
        points = np.ascontiguousarray(b.x[:, :dim])
        self._bins.update(points)
        mu = sim.fluid_module.particle_viscosity(fluid)
        if mu is None:
            mu = cfg.materials.viscosity[fluid["material"]]
        sample = np.zeros((len(b), 4 + 2 * dim))
        fcells = (sim.fluid_cells.cell_start, sim.fluid_cells.cell_order)
        sample_fluid(
            sim.axes,
            (points, self._bins.cell_of),
            (fluid["x"], fluid["v"], fluid["rho"], fluid["p"], fluid["mass"], mu),
            fcells,
            sim.grid_tuple,
            cfg.kern,
            sample,
        )
        liquid = Sample(np.zeros((len(b), 3)), np.zeros((len(b), 3)), np.zeros((len(b), 3)))
        covered = sample[:, -1] * cfg.spacing**dim >= self.fill
        rho = np.where(sample[:, RHO] > 0.0, sample[:, RHO], 1.0)
        liquid.u[:, :dim] = sample[:, VELOCITY : VELOCITY + dim]
        liquid.pressure_acc[:, :dim] = (
            -sample[:, VELOCITY + dim : VELOCITY + 2 * dim] / rho[:, None]
        )
        liquid.material_acc[:] = liquid.pressure_acc + self.system.consts[0]
        moved = BubbleState(b.x.copy(), b.v.copy(), b.volume, b.id, b.phase, b.rng)
        reaction = self.system.advance(moved, liquid, st.dt)
        scatter_shared(
            sim.axes,
            (points, self._bins.cell_of),
            np.ascontiguousarray(-self.system.per_depth * reaction[:, :dim]),
            np.ascontiguousarray(sample[:, -1]),
            (fluid["x"], fluid["mass"]),
            fcells,
            sim.grid_tuple,
            cfg.kern,
            fluid["acc"],
        )
        self._pending = (moved.v, liquid.u, covered)

    def correct(self, sim, dt):
        b = self.bubbles
        system = self.system
        if len(b):
            if self._pending is None:  # no fluid to rise in: all leave
                system.escape(b, np.zeros(len(b), dtype=np.bool_))
            else:
                v, u, covered = self._pending
                b.v = v
                b.x += dt * v
                inside = covered & (b.x >= self.lo).all(axis=1) & (b.x <= self.hi).all(axis=1)
                u = u[inside]
                system.escape(b, inside)
                system.breakup(b, u)
                system.collide(b)
                if len(b):
                    self._contacts(sim, dt)
        self._pending = None
        # the step is [time, time + dt): the symplectic loop has advanced time already
        start = sim.state.time
        if sim.config.integrator == "symplectic":
            start -= dt
        system.emit(b, start, dt)
        self._publish(sim.state)

    def _contacts(self, sim, dt) -> None:
        """The bubbles' contacts with the walls and the grains after their move."""
        b = self.bubbles
        st = sim.state
        wall = st.wall
        if len(wall):
            dim = self.dim
            self._bins.update(np.ascontiguousarray(b.x[:, :dim]))
            # only bubbles with a wall particle in their cell's stencil can touch one
            near = np.flatnonzero(sim.wall_near[self._bins.cell_of])
            if len(near):
                self.system.walls(
                    b,
                    (wall["x"], wall["v"], wall["normal"], wall["depth"], wall["back"]),
                    (self._bins.cell_of, sim.wall_cells.cell_start, sim.wall_cells.cell_order),
                    sim.grid_tuple,
                    sim.config.spacing,
                    sim.grid.radius,
                    dt,
                    near,
                )
        if len(st.extra.get("sphere_x", ())):
            self.system.grains(b, st.extra, dt)

    def _publish(self, state) -> None:
        """The bubbles into ``state.extra`` (copies) and their totals into its counters
        (``BUBBLE_COUNTERS``)."""
        b = self.bubbles
        b.save(state.extra)
        state.counters["bubbles"] = len(b)
        state.counters["gas_volume"] = self.system.per_depth * b.gas_volume()
        state.counters["escaped_bubbles"] = int(b.counts[ESCAPED])

    def store(self, sim):
        self.bubbles.save(sim.state.extra)

    def dt_limit(self, sim):
        return self.system.dt_limit(self.bubbles)
