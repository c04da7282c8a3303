"""Rigid bodies driven by the fluid: floating boxes, platforms, failed dam sections.

A ``rigid`` body without ``motion`` is a set of wall particles on its surface (a band
inside its shape, with normals out into the fluid) that moves as one rigid body. Its
state is the centre of mass c, the orientation quaternion q (R = R(q) turns the body
from its pose at t = 0), the velocity u of c and the angular momentum L about c, in
world axes. Its particles k sit at x_k = c + R r_k with r_k = x_k(0) - c(0), move
with v_k = u + w x (x_k - c) and turn their normals with R, so the fluid sees the
body's true surface velocity in continuity, pressure and viscosity.

Forces and torques about c (``rates``, at every rate evaluation):

    F = sum_k f_k + sum_k F_k^contact + M g + sum_lines F_line
    T = sum_k (x_k - c) x (f_k + F_k^contact) + sum_lines (x_f - c) x F_line

where f_k is the fluid's force on wall particle k (minus the mass times the pair
accelerations the fluid takes from it: physics/boundary.wall_reaction, so fluid and
body exchange momentum exactly) and F^contact the contact with other walls and
bodies (below).

Integration (in step with the fluid integrator, ``predict`` before and ``correct``
after the rate evaluation): the translation as the fluid's particles (kick-drift-kick
for ``symplectic``, the midpoint of ``predictor_corrector``), u' = F / M, c' = u;
the rotation split into torque kicks L <- L + T dt/2 and a torque-free flight. The
free flight is the implicit midpoint rule of Euler's equations in the body frame,

    L_b = R^T L,   L_m = L_b + (dt / 2) L_m x (I0^-1 L_m),   w_m = I0^-1 L_m,
    R <- R cay(dt w_m),   cay(a) = (1 - [a]x / 2)^-1 (1 + [a]x / 2)

(I0 the inertia tensor about c at t = 0; the fixed point is iterated to round-off),
and L stays as it is: the Cayley rotation maps L_b to the midpoint rule's
L_b' = 2 L_m - L_b exactly, L_b' = cay(dt w_m)^T L_b, so the world angular momentum
is unchanged by the flight and |L| and the kinetic energy L_b . I0^-1 L_b / 2 (both
quadratic invariants, which the midpoint rule keeps) are conserved to round-off
(Austin, Krishnaprasad & Wang, J. Comput. Phys. 107 (1993) 105; as a quaternion,
cay(a) is (1, a / 2) / sqrt(1 + |a|^2 / 4)). In 2D and with one free rotation
axis e (``constraints``) the body turns about e at w = (L . e) / (e . I e), which is
exact. Fixed degrees of freedom (``constraints.fixed``) take no force or torque.

Contact (``rigid_contacts``): a body particle a near wall particles k of another body
(a fixed wall, a moving wall, another rigid body) gathers the wall-force repulsion of
physics/boundary.py from their faces, a_n = sum_k W_ak psi(s_ak) n_k / sum_k W_ak,
with s_ak the distance from k's face, and Coulomb friction against the mean velocity
of those particles, a_t = -min(mu |a_n|, |u_t| / dt) u_t / |u_t|; its force is its
share of the body's mass, M / N, times that acceleration, at x_a. A rigid partner
takes the opposite force at the same point (split over its particles by their part of
the normal force), so contact conserves momentum and angular momentum. Only the outer
layer of a body (half a spacing under its surface) reaches r0 = dx / 2 of a face:
two surfaces are pushed apart where they touch.

Mass properties (``mass_properties``): the shape filled on a grid finer than the
particles' (about 2 million points at most) that fits its bounding box, scaled to the
shape's exact volume where it has one (box, sphere, cylinder, polygon);
M = density x volume (2D: per metre of depth, as the fluid's particle masses), or a
given mass, centre and inertia.

The state lives in ``state.extra["rigid"]`` (one row per body: c, q, u, L, F, T and
the w of q and L), so a
checkpoint restarts it exactly; frames and probes read it from there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from sphcli.physics.boundary import (
    coulomb_friction,
    wall_reaction,
    wall_side,
    weighted_wall_force,
)
from sphcli.physics.kernels import kernel_wf
from sphcli.physics.module import PhysicsModule
from sphcli.physics.mooring import MOORING_TENSIONS
from sphcli.physics.pairs import cell_coords, neighbour_row
from sphcli.solver.motion import spin

#: columns of a body's row in ``state.extra["rigid"]``
POSITION = slice(0, 3)
QUATERNION = slice(3, 7)
VELOCITY = slice(7, 10)
MOMENTUM = slice(10, 13)
FORCE = slice(13, 16)
TORQUE = slice(16, 19)
#: the angular velocity w [rad/s] that goes with q and L (kept for probes and frames)
OMEGA = slice(19, 22)
ROW = 22

#: translation axes and rotation axes by constraint name
TRANSLATIONS = {"x": 0, "y": 1, "z": 2}
ROTATIONS = {"rotation_x": 0, "rotation_y": 1, "rotation_z": 2}


# ---------------------------------------------------------------------------- rotation


def quaternion_matrix(q: np.ndarray) -> np.ndarray:
    """The rotation matrix of the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    return np.array(
        [
            [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
            [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
            [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
        ]
    )


def quaternion_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Hamilton product a b (the rotation b, then a)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def axis_quaternion(axis: np.ndarray, angle: float) -> np.ndarray:
    """The quaternion of a turn by ``angle`` [rad] about the unit ``axis``."""
    return np.concatenate([[math.cos(0.5 * angle)], math.sin(0.5 * angle) * axis])


def cayley_quaternion(a: np.ndarray) -> np.ndarray:
    """The quaternion of the Cayley rotation cay(a) (module docstring): a turn by
    2 atan(|a| / 2) about a."""
    q = np.concatenate([[1.0], 0.5 * a])
    return q / math.sqrt(1.0 + 0.25 * float(a @ a))


def roll_pitch_yaw(q: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) [rad] of R(q) = Rz(yaw) Ry(pitch) Rx(roll), the convention of
    a mesh's ``rotate`` and of motion tables."""
    r = quaternion_matrix(q)
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    return np.array([math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])])


def free_flight(q, momentum, inertia_inv, dt, tol=1e-15, iterations=60):
    """The torque-free rotation of the module docstring over ``dt``: the new unit
    quaternion; the world angular momentum is unchanged. Raises ``RuntimeError`` if
    the midpoint iteration does not converge (|w| dt far above 1)."""
    rot = quaternion_matrix(q)
    lb = rot.T @ momentum
    scale = math.sqrt(float(lb @ lb))
    if scale == 0.0:
        return q
    mid = lb.copy()
    for _ in range(iterations):
        new = lb + 0.5 * dt * np.cross(mid, inertia_inv @ mid)
        change = float(np.max(np.abs(new - mid)))
        mid = new
        if change <= tol * scale:
            break
    else:
        raise RuntimeError("rigid-body rotation: the midpoint iteration did not converge")
    out = quaternion_product(q, cayley_quaternion(dt * (inertia_inv @ mid)))
    return out / math.sqrt(float(out @ out))


# ---------------------------------------------------------------------------- bodies


@dataclass
class RigidBody:
    """One free rigid body: its wall-body index, mass M [kg] (2D: kg per metre),
    centre of mass at t = 0 [m] (3 components), inertia tensor about it at t = 0
    [kg m^2] (3x3; 2D: only I_zz counts), the world axes of translation held fixed, the
    rotation (``free``: all axes; ``axis``: only about ``axis``; ``fixed``) and the
    Coulomb friction of its contacts."""

    body: int
    name: str
    mass: float
    center: np.ndarray
    inertia: np.ndarray
    fixed: np.ndarray = field(default_factory=lambda: np.zeros(3, dtype=bool))
    rotation: str = "free"
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    friction: float = 0.0
    #: the velocity of the centre at t = 0 [m/s] (3 components)
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        #: I0^-1 of a freely turning body (a body turning about one axis needs only the
        #: moment about it, and a flat 2D shape's full tensor may be singular), and the
        #: smallest moment it turns with (for the step limit)
        self.inertia_inv = None
        if self.rotation == "free":
            self.inertia_inv = np.linalg.inv(self.inertia)
            self.smallest_moment = float(np.min(np.linalg.eigvalsh(self.inertia)))
        else:
            self.smallest_moment = float(self.axis @ self.inertia @ self.axis)

    def initial_row(self) -> np.ndarray:
        row = np.zeros(ROW)
        row[POSITION] = self.center
        row[QUATERNION] = (1.0, 0.0, 0.0, 0.0)
        row[VELOCITY] = np.where(self.fixed, 0.0, self.velocity)
        return row

    def angular_velocity(self, row: np.ndarray) -> np.ndarray:
        """w [rad/s] in world axes from the row's q and L."""
        momentum = row[MOMENTUM]
        if self.rotation == "fixed":
            return np.zeros(3)
        if self.rotation == "axis":
            e = self.axis
            return float(momentum @ e) / float(e @ self.inertia @ e) * e
        rot = quaternion_matrix(row[QUATERNION])
        return rot @ (self.inertia_inv @ (rot.T @ momentum))

    def turn(self, row: np.ndarray, dt: float) -> None:
        """The torque-free rotation of the row's q over ``dt`` (module docstring)."""
        if self.rotation == "fixed":
            return
        if self.rotation == "axis":
            w = self.angular_velocity(row)
            q = quaternion_product(
                axis_quaternion(self.axis, float(w @ self.axis) * dt), row[QUATERNION]
            )
        else:
            q = free_flight(row[QUATERNION], row[MOMENTUM], self.inertia_inv, dt)
        row[QUATERNION] = q / math.sqrt(float(q @ q))

    def kick(self, row: np.ndarray, force: np.ndarray, torque: np.ndarray, dt: float) -> None:
        """u += F dt / M and L += T dt, less the held degrees of freedom."""
        row[VELOCITY] += np.where(self.fixed, 0.0, force * dt / self.mass)
        if self.rotation == "fixed":
            return
        if self.rotation == "axis":
            row[MOMENTUM] += self.axis * float(torque @ self.axis) * dt
        else:
            row[MOMENTUM] += torque * dt

    def kinetic_energy(self, row: np.ndarray) -> float:
        """M |u|^2 / 2 + L . w / 2 [J]."""
        u = row[VELOCITY]
        return 0.5 * self.mass * float(u @ u) + 0.5 * float(
            row[MOMENTUM] @ self.angular_velocity(row)
        )


def mass_properties(shape, dim: int, spacing: float, density: float, max_points: int = 2_000_000):
    """(M, centre (3,), inertia about it (3, 3)) of ``shape`` filled with ``density``:
    the midpoints of a grid over the shape's bounding box with cells about ``spacing``
    / ``refine`` on a side (the finest that keeps under ``max_points``; the cells fit
    the box exactly, so a box's centre is exact and its moments are within (cell /
    side)^2 / 12), those inside the shape, scaled to the shape's exact volume where it
    has one."""
    lo, hi = (np.asarray(b, dtype=float) for b in shape.bounds())
    extent = hi - lo
    cells = float(np.prod(extent / spacing))
    refine = max(1.0, (max_points / max(cells, 1.0)) ** (1.0 / dim))
    counts = np.maximum(1, np.ceil(extent / spacing * refine)).astype(int)
    step = extent / counts
    axes = [lo[d] + (np.arange(counts[d]) + 0.5) * step[d] for d in range(dim)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, dim)
    pts = grid[shape.contains(grid)]
    if not len(pts):
        raise ValueError(f"the shape holds no point of a grid of cells {step.min():g} m wide")
    volume = shape.volume()
    volume = float(volume) if volume else len(pts) * float(np.prod(step))
    mass = density * volume
    p3 = np.zeros((len(pts), 3))
    p3[:, :dim] = pts
    center = p3.mean(axis=0)
    r = p3 - center
    per_point = mass / len(pts)
    inertia = per_point * (np.einsum("ij,ij->", r, r) * np.eye(3) - r.T @ r)
    return mass, center, inertia


# ---------------------------------------------------------------------------- contact


@njit(cache=True)
def rigid_contacts(axes, rigid, wall, cells, grid, kern, consts, bodies, out):
    """Contact of the rigid bodies' particles with the particles of every other wall
    body (module docstring); adds into each body's force and torque [N, N m].

    Serial (the reaction on a rigid partner is a scatter), deterministic. Tuples:
    ``rigid`` = (wall indices of the rigid particles, their arm x_a - c (n, 3));
    ``wall`` = (x, v, normal, depth, back, body, arm (x - c of rigid particles, else
    0)); ``cells`` = (cell_of, cell_start, cell_order) of the walls; ``consts`` =
    (r0, D, dt); ``bodies`` = (row of each wall body, -1 if not rigid; M / N per row;
    friction per row); ``out`` = (force, torque) per row."""
    index, rigid_arm = rigid
    x, v, normal, depth, back, body, arm = wall
    cell_of, cell_start, cell_order = cells
    ncell, period, offsets = grid
    kernel, h, norm, support = kern
    r0, force_d, dt = consts
    row_of, share, friction = bodies
    force, torque = out
    three = len(axes) == 3
    support2 = support * support
    inv_h = 1.0 / h
    for slot_a in range(index.shape[0]):
        a = index[slot_a]
        ra = row_of[body[a]]
        cx, cy, cz = cell_coords(cell_of[a], ncell)
        xa0 = x[a, 0]
        xa1 = x[a, 1]
        xa2 = x[a, 2] if three else 0.0
        # first sweep: the faces' weights, mean velocity and normal force
        wsum = 0.0
        wvx = 0.0
        wvy = 0.0
        wvz = 0.0
        fx = 0.0
        fy = 0.0
        fz = 0.0
        fabs = 0.0
        for sweep in range(2):
            if sweep == 1:
                if wsum <= 0.0 or fabs <= 0.0:
                    break
                an = math.sqrt(fx * fx + fy * fy + fz * fz) / wsum
                tx, ty, tz = 0.0, 0.0, 0.0
                if an > 0.0:
                    tx, ty, tz = coulomb_friction(
                        v[a, 0] - wvx / wsum,
                        v[a, 1] - wvy / wsum,
                        (v[a, 2] - wvz / wsum) if three else 0.0,
                        fx / (an * wsum),
                        fy / (an * wsum),
                        fz / (an * wsum),
                        an,
                        friction[ra],
                        dt,
                    )
                # the particle's force and torque
                m = share[ra]
                gx = m * (fx / wsum + tx)
                gy = m * (fy / wsum + ty)
                gz = m * (fz / wsum + tz)
                force[ra, 0] += gx
                force[ra, 1] += gy
                force[ra, 2] += gz
                px = rigid_arm[slot_a, 0]
                py = rigid_arm[slot_a, 1]
                pz = rigid_arm[slot_a, 2]
                torque[ra, 0] += py * gz - pz * gy
                torque[ra, 1] += pz * gx - px * gz
                torque[ra, 2] += px * gy - py * gx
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
                        if body[k] == body[a]:
                            continue
                        rx = xa0 - x[k, 0] + sx
                        ry = xa1 - x[k, 1] + sy
                        rz = (xa2 - x[k, 2] + sz) if three else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        if r2 >= support2:
                            continue
                        w, _ = kernel_wf(kernel, math.sqrt(r2) * inv_h, norm, h)
                        nkz = normal[k, 2] if three else 0.0
                        proj = rx * normal[k, 0] + ry * normal[k, 1] + rz * nkz
                        side, depth_k = wall_side(proj, depth[k], back[k])
                        dist = side * proj - depth_k
                        if dist < -r0:
                            # behind this face: the particle faces another face
                            continue
                        wpsi = weighted_wall_force(w, dist, r0, force_d) if dist < r0 else 0.0
                        if sweep == 0:
                            wsum += w
                            wvx += w * v[k, 0]
                            wvy += w * v[k, 1]
                            wvz += w * v[k, 2] if three else 0.0
                            fx += side * wpsi * normal[k, 0]
                            fy += side * wpsi * normal[k, 1]
                            fz += side * wpsi * nkz
                            fabs += wpsi
                            continue
                        rb = row_of[body[k]]
                        if rb < 0 or wpsi == 0.0:
                            continue
                        # the partner's share of the reaction, at the contact point x_a
                        part_k = wpsi / fabs
                        hx = -gx * part_k
                        hy = -gy * part_k
                        hz = -gz * part_k
                        force[rb, 0] += hx
                        force[rb, 1] += hy
                        force[rb, 2] += hz
                        # x_a - c_b = r_ak + (x_k - c_b)
                        qx = rx + arm[k, 0]
                        qy = ry + arm[k, 1]
                        qz = rz + arm[k, 2]
                        torque[rb, 0] += qy * hz - qz * hy
                        torque[rb, 1] += qz * hx - qx * hz
                        torque[rb, 2] += qx * hy - qy * hx


# ---------------------------------------------------------------------------- module


class RigidModule(PhysicsModule):
    """Free rigid bodies on the seam (physics/module.py): places their wall particles,
    gathers their forces at every rate evaluation and advances them with the
    integrator (``predict`` / ``correct``)."""

    name = "rigid"
    moves_walls = True

    def __init__(self, config, state, bodies: list[RigidBody], moorings=None):
        self.bodies = bodies
        self.dim = config.dim
        wall = state.wall
        nbody = len(config.body_names)
        #: the row of each wall body in the rigid state, -1 for a body that is not rigid
        self.row_of = np.full(nbody, -1, dtype=np.int64)
        for r, b in enumerate(bodies):
            self.row_of[b.body] = r
        #: wall indices of each body's particles, and their offsets r_k at t = 0 (3D)
        self.members = [np.flatnonzero(wall["body"] == b.body) for b in bodies]
        self.index = np.concatenate(self.members) if bodies else np.zeros(0, dtype=np.int64)
        ends = np.cumsum([len(m) for m in self.members])
        #: each body's slice of ``index`` (and of the arrays aligned with it)
        self.slices = [slice(e - len(m), e) for e, m in zip(ends, self.members, strict=True)]
        #: the wall columns of the rigid particles that never change (the wall set is
        #: neither reordered nor resized): mass, slip, method, depth, back
        self._fixed_columns = tuple(
            np.ascontiguousarray(wall[key][self.index])
            for key in ("mass", "slip", "method", "depth", "back")
        )
        #: x - c of every wall particle (0 off the rigid bodies), for the contact pass
        self._arm_all = np.zeros((len(wall), 3))
        x0 = np.zeros((len(wall), 3))
        x0[:, : self.dim] = wall["x0"]
        self.offsets = [x0[m] - b.center for m, b in zip(self.members, bodies, strict=True)]
        self.share = np.array([b.mass / len(m) for b, m in zip(bodies, self.members, strict=True)])
        self.friction = np.array([b.friction for b in bodies])
        if "rigid" not in state.extra:
            state.extra["rigid"] = np.array([b.initial_row() for b in bodies])
            self.place(state)
        #: the state rows at the start of a predictor-corrector step
        self._start: np.ndarray | None = None
        #: the mooring lines (MooredBodies), restored from the state on a restart
        self.moorings = moorings
        if moorings is not None:
            moorings.restore(state)

    def table(self, state) -> np.ndarray:
        return state.extra["rigid"]

    # --- placement ------------------------------------------------------------
    def place(self, state) -> None:
        """Every body's particles at its pose: x = c + R r, v = u + w x (R r), and their
        normals turned by R."""
        wall = state.wall
        dim = self.dim
        rows = self.table(state)
        for b, members, offsets, row in zip(
            self.bodies, self.members, self.offsets, rows, strict=True
        ):
            rot = quaternion_matrix(row[QUATERNION])
            arm = offsets @ rot.T
            w = b.angular_velocity(row)
            row[OMEGA] = w
            wall["x"][members] = (row[POSITION] + arm)[:, :dim]
            wall["v"][members] = (row[VELOCITY] + np.cross(w, arm))[:, :dim]
            normal = wall["normal0"][members] @ rot[:dim, :dim].T
            wall["normal"][members] = normal
            wall["dv_dn"][members] = spin(w, normal, dim)

    def arms(self, state) -> list[np.ndarray]:
        """x_k - c of every body's particles (3 components)."""
        rows = self.table(state)
        return [
            off @ quaternion_matrix(row[QUATERNION]).T
            for off, row in zip(self.offsets, rows, strict=True)
        ]

    # --- forces ---------------------------------------------------------------
    def rates(self, sim, time):
        st = sim.state
        rows = self.table(st)
        force = np.zeros((len(self.bodies), 3))
        torque = np.zeros((len(self.bodies), 3))
        arms = self.arms(st)
        wall = st.wall
        dim = self.dim
        if len(st.fluid) and sim.wall_module is not None:
            fluid_force = np.zeros((len(self.index), 3))
            fluid_force[:, :dim] = self.fluid_forces(sim)
            for r, (part, arm) in enumerate(zip(self.slices, arms, strict=True)):
                f = fluid_force[part]
                force[r] += f.sum(axis=0)
                torque[r] += np.cross(arm, f).sum(axis=0)
        arm_all = self._arm_all
        for members, arm in zip(self.members, arms, strict=True):
            arm_all[members] = arm
        cfg = sim.config
        rigid_contacts(
            sim.axes,
            (self.index, arm_all[self.index]),
            (
                wall["x"],
                wall["v"],
                wall["normal"],
                wall["depth"],
                wall["back"],
                wall["body"],
                arm_all,
            ),
            (sim.wall_cells.cell_of, sim.wall_cells.cell_start, sim.wall_cells.cell_order),
            sim.grid_tuple,
            cfg.kern,
            (0.5 * cfg.spacing, cfg.wall_force_d, max(st.dt, 1e-300)),
            (self.row_of, self.share, self.friction),
            (force, torque),
        )
        g = cfg.gravity_at(time)
        for r, b in enumerate(self.bodies):
            force[r] += b.mass * g
        if self.moorings is not None:
            mf, mt = self.moorings.loads(st, rows, time)
            force += mf
            torque += mt
        if dim == 2:
            force[:, 2] = 0.0
            torque[:, :2] = 0.0
        rows[:, FORCE] = force
        rows[:, TORQUE] = torque

    def fluid_forces(self, sim) -> np.ndarray:
        """The fluid's force [N] on the rigid bodies' wall particles, in the order of
        ``index``, from the pressures and wall weights of this rate evaluation."""
        cfg = sim.config
        fluid = sim.state.fluid
        wall = sim.state.wall
        idx = self.index
        mass, slip, method, depth, back = self._fixed_columns
        out = np.zeros((len(idx), cfg.dim))
        wall_consts, mats = sim.wall_module._consts(sim)
        wall_reaction(
            sim.axes,
            (
                wall["x"][idx],
                wall["v"][idx],
                wall["rho"][idx],
                wall["p_over_rho2"][idx],
                mass,
                slip,
                method,
                wall["normal"][idx],
                depth,
                back,
                wall["dv_dn"][idx],
            ),
            (
                fluid["x"],
                fluid["v"],
                fluid["rho"],
                fluid["p_over_rho2"],
                fluid["mass"],
                fluid["material"],
                fluid["wall_weight"],
            ),
            (sim.wall_cells.cell_of[idx], sim.fluid_cells.cell_start, sim.fluid_cells.cell_order),
            sim.grid_tuple,
            cfg.kern,
            wall_consts,
            mats,
            cfg.scheme,
            sim.fluid_module.particle_viscosity(fluid),
            out,
        )
        return out

    # --- integration ----------------------------------------------------------
    def predict(self, sim, dt):
        rows = self.table(sim.state)
        if sim.config.integrator == "symplectic":
            for b, row in zip(self.bodies, rows, strict=True):
                b.kick(row, row[FORCE], row[TORQUE], 0.5 * dt)
                row[POSITION] += dt * np.where(b.fixed, 0.0, row[VELOCITY])
                b.turn(row, dt)
        else:
            self._start = rows.copy()
            for b, row in zip(self.bodies, rows, strict=True):
                u0 = row[VELOCITY].copy()
                b.turn(row, 0.5 * dt)
                b.kick(row, row[FORCE], row[TORQUE], 0.5 * dt)
                row[POSITION] += 0.5 * dt * np.where(b.fixed, 0.0, u0)
        self.place(sim.state)

    def correct(self, sim, dt):
        rows = self.table(sim.state)
        if sim.config.integrator == "symplectic":
            for b, row in zip(self.bodies, rows, strict=True):
                b.kick(row, row[FORCE], row[TORQUE], 0.5 * dt)
        else:
            # back to the start, then the midpoint force and torque over the whole step
            for b, row, row0 in zip(self.bodies, rows, self._start, strict=True):
                force, torque = row[FORCE].copy(), row[TORQUE].copy()
                row[: FORCE.start] = row0[: FORCE.start]
                b.kick(row, force, torque, 0.5 * dt)
                row[POSITION] += dt * np.where(b.fixed, 0.0, row[VELOCITY])
                b.turn(row, dt)
                b.kick(row, force, torque, 0.5 * dt)
        self.place(sim.state)

    def take_loads(self, state, force: np.ndarray, torque: np.ndarray, dt: float) -> None:
        """A kick u += F dt / M, L += T dt of each body by a force and torque about c
        (rows, 3) [N, N m] held over the step ``dt`` just taken (the grains' mean
        reaction over their sub-steps, physics/grains.py), then its particles placed."""
        if self.dim == 2:
            force[:, 2] = 0.0
            torque[:, :2] = 0.0
        for b, row, f, t in zip(self.bodies, self.table(state), force, torque, strict=True):
            b.kick(row, f, t, dt)
        self.place(state)

    def store(self, sim):
        if self.moorings is not None:
            self.moorings.store(sim.state)

    def dt_limit(self, sim):
        """sqrt(h / |a|) of the fastest-accelerating body particle and h / |v| of the
        fastest-moving one (the CFL factor is the loop's)."""
        h = sim.config.h
        limit = math.inf
        rows = self.table(sim.state)
        for b, off, row in zip(self.bodies, self.offsets, rows, strict=True):
            reach = float(np.sqrt((off * off).sum(axis=1).max())) if len(off) else 0.0
            w = b.angular_velocity(row)
            speed = float(np.linalg.norm(row[VELOCITY])) + float(np.linalg.norm(w)) * reach
            acc = float(np.linalg.norm(row[FORCE])) / b.mass
            if b.rotation != "fixed":
                acc += float(np.linalg.norm(row[TORQUE])) * reach / b.smallest_moment
            if speed > 0.0:
                limit = min(limit, h / speed)
            if acc > 0.0:
                limit = min(limit, math.sqrt(h / acc))
        if self.moorings is not None:
            limit = min(limit, self.moorings.dt_limit(self.bodies))
        return limit


class MooredBodies:
    """The mooring lines of the free rigid bodies (physics/mooring.Moorings, MoorDyn)
    and their fairleads, fixed to the bodies: the fairlead of line j sits at
    c + R r_j, r_j = x_f(0) - c(0), and moves with u + w x (R r_j).

    ``loads`` advances the lines from the time of their last advance to the rate
    evaluation's time, their fairleads arriving where the bodies put them then (MoorDyn
    moves a fairlead at constant velocity over a step: it starts from x_f - v_f dt),
    and returns each body's force and torque about c [N, N m]; in 2D a line's force is
    that of one cable, spread over ``width`` metres of the body's depth. The lines'
    MoorDyn state, their time and tensions go to ``state.extra`` (``store``) for
    checkpoints and probes."""

    def __init__(self, moorings, rows: np.ndarray, fairleads: np.ndarray, widths: np.ndarray):
        #: physics/mooring.Moorings
        self.lines = moorings
        #: the rigid-state row of each line's body
        self.rows = rows
        #: fairlead offsets r_j at t = 0 (3 components)
        self.fairleads = fairleads
        self.widths = widths
        self.time = 0.0

    def restore(self, state) -> None:
        if "mooring_time" in state.extra:
            self.lines.load(state.extra)
            self.time = float(state.extra["mooring_time"][0])
        state.extra[MOORING_TENSIONS] = self.lines.tensions()

    def store(self, state) -> None:
        state.extra.update(self.lines.save())
        state.extra["mooring_time"] = np.array([self.time])

    def loads(self, state, rows: np.ndarray, time: float):
        dim = state.dim
        nlines = len(self.rows)
        arm = np.zeros((nlines, 3))
        x = np.zeros((nlines, dim))
        v = np.zeros((nlines, dim))
        for j, r in enumerate(self.rows):
            row = rows[r]
            arm[j] = quaternion_matrix(row[QUATERNION]) @ self.fairleads[j]
            w = row[OMEGA]
            x[j] = (row[POSITION] + arm[j])[:dim]
            v[j] = (row[VELOCITY] + np.cross(w, arm[j]))[:dim]
        dt = time - self.time
        f = np.zeros((nlines, 3))
        f[:, :dim] = self.lines.forces(self.time, dt, x - v * dt, v)
        self.time = time
        state.extra[MOORING_TENSIONS] = self.lines.tensions()
        if dim == 2:
            f /= self.widths[:, None]
        force = np.zeros((len(rows), 3))
        torque = np.zeros((len(rows), 3))
        np.add.at(force, self.rows, f)
        np.add.at(torque, self.rows, np.cross(arm, f))
        return force, torque

    def dt_limit(self, bodies) -> float:
        """2 sqrt(M / sum EA / L) of each moored body over pi (the period of its
        stiffest bounce on its lines over 2 pi, so that the step resolves it)."""
        stiffness = np.zeros(len(bodies))
        k = self.lines.spring_constants() / (self.widths if self.lines.dim == 2 else 1.0)
        np.add.at(stiffness, self.rows, k)
        limits = [math.sqrt(b.mass / s) for b, s in zip(bodies, stiffness, strict=True) if s > 0.0]
        return min(limits, default=math.inf)
