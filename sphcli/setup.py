"""Case -> solver configuration, initial particle state and probe context.

Lattice: every body is filled on the global lattice x = (k + 1/2) dx (origin at 0), so
the faces of boxes placed on multiples of dx fall half-way between particles, wall
layers sit at -dx/2, -3dx/2, ... behind a surface and the first fluid row at +dx/2.

Hydrostatic start (``initial.hydrostatic``): P = rho0 |g| (z_top - z) with z_top half
a spacing above the body's highest particle, and rho from the Tait equation,
rho = rho0 (1 + P / P0)^(1/gamma). Dynamic wall particles below such a column get the
pressure extrapolated hydrostatically from their nearest fluid particle, so the column
does not first sink into a wall at zero pressure.

Prescribed pressure (``initial.pressure``, an expression in x, y, z): rho from the
inverse Tait equation, rho = rho0 [1 + (P - P_b) / P0]^(1/gamma), so that the equation
of state returns P at t = 0 (for example the exact pressure of the Taylor-Green vortex,
which a start at P = P_b would have to build acoustically).
"""

import math

import numpy as np
from scipy.spatial import cKDTree

from sphcli.bubble_setup import add_bubble_module, check_bubbles
from sphcli.case.expressions import evaluate_value
from sphcli.case.loader import case_error
from sphcli.case.models import Case, VelocityTable
from sphcli.case.solids import FILLED_ROLES, has_colour, has_solids
from sphcli.geometry.lattice import (
    behind_walls,
    fill_points,
    remove_close,
    wall_back_depth,
    wall_band,
)
from sphcli.geometry.shapes import GeometryError, build_shape
from sphcli.grain_setup import add_grain_module, grain_bodies, place_grains
from sphcli.heat_setup import (
    add_heat_module,
    initial_fluid_heat,
    initial_wall_heat,
    wall_band_layers,
)
from sphcli.io.probes import ProbeContext
from sphcli.io.tables import interpolate_rows, parse_time_table
from sphcli.physics import kernels
from sphcli.physics.boundary import BOUNDARY_METHODS
from sphcli.physics.fluid import viscous_xi
from sphcli.physics.module import FieldSpec
from sphcli.rheology_setup import add_rheology_module, newtonian_viscosity
from sphcli.rigid_setup import add_rigid_module, free_rigid_bodies
from sphcli.solid_setup import add_solid_fields, add_solid_module, held_groups
from sphcli.solver.config import MaterialTable, SolverConfig, WallMotion
from sphcli.solver.inlets import InletSource
from sphcli.solver.motion import (
    GroundMotion,
    IrregularPaddle,
    SolitaryPaddle,
    TimeSignal,
    WavePaddle,
    parse_ground_motion,
    parse_motion_table,
)
from sphcli.solver.neighbours import outside_box
from sphcli.solver.outlets import OutletSink
from sphcli.solver.simulation import WALL_FIELDS, Simulation, StepBelowMinimum
from sphcli.solver.state import ParticleSet, SimulationState
from sphcli.wave_setup import add_damping_module, add_wave_forcing_module, check_zones

#: roles built as wall particles (a rigid body is a wall band that moves as one body)
WALL_ROLES = ("wall", "rigid")


def _pad3(vector) -> np.ndarray:
    out = np.zeros(3)
    out[: len(vector)] = vector
    return out


def material_table(case: Case) -> MaterialTable:
    """The fluid tables of every material of the case, indexed by material id.

    A solid material (its constants are in solid_setup.solid_materials) or a grain
    material (physics/grains.py) keeps its row with rho0 = its density and harmless
    fluid values: c_s = 0, gamma = 1, mu = 0, P_b = 0 (so its Tait P0 is 0).
    """
    names, rho0, c, gamma, mu, pb = [], [], [], [], [], []
    for name, mat in case.materials.items():
        names.append(name)
        rho0.append(mat.density)
        if mat.type != "fluid":
            c.append(0.0)
            gamma.append(1.0)
            mu.append(0.0)
            pb.append(0.0)
            continue
        c.append(mat.resolved_sound_speed())
        gamma.append(mat.eos.gamma)
        mu.append(newtonian_viscosity(mat))
        pb.append(mat.eos.background_pressure)
    return MaterialTable(
        names, np.array(rho0), np.array(c), np.array(gamma), np.array(mu), np.array(pb)
    )


def wall_layers(case: Case) -> int:
    """Layers of wall particles: enough to fill the kernel support behind a wall."""
    support = kernels.support_radius(kernels.kernel_id(case.particles.kernel), case.particles.h)
    return int(math.ceil(support / case.particles.spacing - 1e-9))


def wave_speeds(case: Case) -> tuple[float, float]:
    """(largest fluid c_s, largest solid c_l) [m/s] of the case's materials; 0 where it
    has none of that kind."""
    fluid = [m.resolved_sound_speed() for m in case.materials.values() if m.type == "fluid"]
    solid = [m.longitudinal_speed() for m in case.materials.values() if m.type == "solid"]
    return max(fluid, default=0.0), max(solid, default=0.0)


def _motion(case: Case, index: int, m, panel: float, path: str) -> WallMotion:
    """The resolved motion ``m`` (a case motion at key path ``path``) of body ``index``
    (solver/motion.py).

    Numbers and expressions in t become `TimeSignal`s; an expression's integral (a
    position from a velocity, an angle from an angular velocity) is summed on panels of
    ``panel`` seconds. A table is read and checked here, so a bad one is a case error.
    """
    start = m.start or 0.0
    stop = m.stop if m.stop is not None else float("inf")

    def signal(value, scale=1.0):
        return TimeSignal(value, start, panel, scale)

    if m.type == "linear":
        signals = [signal(u) for u in m.velocity]
        return WallMotion(index, "linear", signals=signals, start=start, stop=stop)
    if m.type == "oscillation":
        e = np.asarray(m.direction, dtype=float)
        e = _pad3(e / np.linalg.norm(e))
        return WallMotion(
            index,
            "oscillation",
            signals=[signal(m.amplitude)],
            vector=e,
            frequency=m.frequency,
            start=start,
            stop=stop,
        )
    if m.type == "rotation":
        omega = (
            signal(m.angular_velocity)
            if m.angular_velocity is not None
            else signal(m.rpm, 2.0 * math.pi / 60.0)
        )
        axis = _pad3(m.axis) if m.axis is not None else np.array([0.0, 0.0, 1.0])
        return WallMotion(
            index,
            "rotation",
            signals=[omega],
            center=_pad3(m.center),
            axis=axis,
            start=start,
            stop=stop,
        )
    if m.type == "table" and m.kind == "acceleration":
        text = _read_table_text(case, f"{path}.file", m.file, "ground-motion table")
        try:
            times, acc = parse_ground_motion(text, case.dimensions)
        except ValueError as exc:
            raise case_error(case, f"{path}.file", f"ground-motion table {m.file}: {exc}") from None
        return WallMotion(
            index, "ground", signals=[GroundMotion(times, acc)], start=start, stop=stop
        )
    if m.type == "table":
        text = _read_table_text(case, f"{path}.file", m.file, "motion table")
        try:
            times, positions, angles = parse_motion_table(text, case.dimensions)
        except ValueError as exc:
            raise case_error(case, f"{path}.file", f"motion table {m.file}: {exc}") from None
        return WallMotion(
            index,
            "table",
            times=times,
            positions=positions,
            angles=angles,
            start=start,
            stop=stop,
        )
    if m.type == "wave_paddle":
        return _wave_paddle(case, index, m, path, start, stop)
    raise case_error(case, f"{path}.type", f"motion type {m.type!r} is not implemented yet")


def _wave_paddle(case: Case, index: int, m, path: str, start: float, stop: float) -> WallMotion:
    """The resolved wave paddle ``m`` of body ``index`` (solver/motion.py): a regular,
    irregular (JONSWAP, random or focused; the focus time counted from the motion's
    start) or solitary paddle, its wave numbers and strokes from the case's |g|, the
    unit wave direction (horizontal) and, for a flap, the unit hinge axis a with
    a x up = e (a positive angle moves the top along the wave direction)."""
    g = _pad3(case.gravity)
    g_abs = float(np.linalg.norm(g))
    if g_abs == 0.0:
        raise case_error(
            case, f"{path}.type", "a wave_paddle needs gravity (the case's gravity is zero)"
        )
    up = -g / g_abs
    e = _pad3(m.direction)
    e /= np.linalg.norm(e)
    if abs(float(e @ up)) > 1e-9:
        raise case_error(
            case,
            f"{path}.direction",
            "the wave direction must be horizontal (normal to gravity); it is"
            f" {math.degrees(math.asin(min(1.0, abs(float(e @ up))))):.3g} degrees off it",
        )
    if m.kind == "irregular":
        focus = None
        if m.focus is not None:
            focus = (m.focus.time - start, m.focus.position, m.focus.crest)
        paddle = IrregularPaddle(
            m.paddle,
            m.peak_period,
            m.depth,
            m.ramp,
            g_abs,
            significant_height=m.significant_height,
            gamma=m.gamma,
            components=m.components,
            band=tuple(m.band),
            seed=m.seed,
            focus=focus,
        )
    elif m.kind == "solitary":
        paddle = SolitaryPaddle(m.height, m.depth, g_abs)
    else:
        paddle = WavePaddle(m.kind, m.height, m.period, m.depth, m.ramp, g_abs)
    if paddle.kind == "piston":
        return WallMotion(index, "wave_paddle", signals=[paddle], vector=e, start=start, stop=stop)
    axis = np.cross(up, e)
    if m.axis is not None:
        given = _pad3(m.axis) / np.linalg.norm(m.axis)
        if abs(float(given @ axis)) < 1.0 - 1e-9:
            raise case_error(
                case,
                f"{path}.axis",
                "the hinge axis of a flap must be horizontal and normal to the wave"
                f" direction, i.e. along +-{np.round(axis, 6).tolist()}",
            )
    return WallMotion(
        index,
        "wave_paddle",
        signals=[paddle],
        vector=e,
        center=_pad3(m.hinge),
        axis=axis,
        start=start,
        stop=stop,
    )


def _check_periodic(case: Case, support: float) -> None:
    """A periodic axis must hold three kernel supports (cell list of 3 cells or more)."""
    for d, periodic in enumerate(case.domain.periodic):
        length = case.domain.max[d] - case.domain.min[d]
        if periodic and length < 3.0 * support:
            raise case_error(
                case,
                "domain.periodic",
                f"periodic axis {'xyz'[d]} is {length:g} m long, shorter than three kernel "
                f"supports ({3.0 * support:g} m at h = {case.particles.h:g} m); enlarge the "
                "domain or refine the spacing",
            )


def _read_table_text(case: Case, path: str, name: str, what: str) -> str:
    file = case.resolve_path(name)
    try:
        return file.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise case_error(case, path, f"file not found: {file}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise case_error(case, path, f"cannot read the {what} {name}: {exc}") from None


def _velocity_table(case: Case, index: int, name: str):
    """t -> inlet velocity interpolated from the table ``name`` (models.VelocityTable)."""
    path = f"inlets[{index}].velocity.file"
    text = _read_table_text(case, path, name, "velocity table")
    dim = case.dimensions
    columns = {1 + dim: "t, u, v" + (", w" if dim == 3 else "")}
    try:
        data = parse_time_table(text, columns, origin="the start of the run")
    except ValueError as exc:
        raise case_error(case, path, f"velocity table {name}: {exc}") from None
    times, values = data[:, 0], np.ascontiguousarray(data[:, 1:])

    def velocity(t):
        return interpolate_rows(times, values, t)

    return velocity


def _inlet_sources(case: Case, mats: MaterialTable, support: float) -> list[InletSource]:
    """The inlets of the case on the lattice of their patches (solver/inlets.py).

    Velocity entries may be expressions; they are evaluated at the patch centre, so an
    inlet's velocity varies in time but is uniform over its patch.
    """
    dim = case.dimensions
    dx = case.particles.spacing
    sources = []
    for i, inlet in enumerate(case.inlets):
        lo = np.asarray(inlet.shape.min, dtype=float)
        hi = np.asarray(inlet.shape.max, dtype=float)
        axis = int(np.nonzero(lo == hi)[0][0])
        ranges = []
        for d in range(dim):
            if d == axis:
                ranges.append(np.array([lo[d]]))
            else:
                k0 = int(np.ceil(lo[d] / dx - 0.5 - 1e-9))
                k1 = int(np.floor(hi[d] / dx - 0.5 + 1e-9))
                ranges.append((np.arange(k0, k1 + 1) + 0.5) * dx)
        grid = np.meshgrid(*ranges, indexing="ij")
        points = np.stack([g.ravel() for g in grid], axis=1)
        if not len(points):
            raise case_error(
                case,
                f"inlets[{i}].shape",
                f"inlet {inlet.name!r} holds no lattice point at spacing {dx:g} m",
            )
        if isinstance(inlet.velocity, VelocityTable):
            velocity = _velocity_table(case, i, inlet.velocity.file)
        else:
            centre = {n: np.array([0.5 * (lo[d] + hi[d])]) for d, n in enumerate("xyz"[:dim])}

            def velocity(t, values=tuple(inlet.velocity), centre=centre):
                return np.array(
                    [
                        float(evaluate_value(v, t=np.array([t]), **centre)[0])
                        if isinstance(v, str)
                        else float(v)
                        for v in values
                    ]
                )

        mat = mats.index(inlet.material)
        sources.append(
            InletSource(
                index=i,
                body=len(case.bodies) + i,
                material=mat,
                rho0=float(mats.rho0[mat]),
                axis=axis,
                points=points,
                velocity=velocity,
                start=inlet.start,
                stop=inlet.stop if inlet.stop is not None else float("inf"),
                buffer=support,
                material_name=inlet.material,
            )
        )
    return sources


def _outlet_sinks(case: Case, mats: MaterialTable) -> list[OutletSink]:
    """The outlets of the case (solver/outlets.py)."""
    sinks = []
    for i, outlet in enumerate(case.outlets):
        lo = np.asarray(outlet.shape.min, dtype=float)
        hi = np.asarray(outlet.shape.max, dtype=float)
        flat = np.flatnonzero(lo == hi)
        sinks.append(
            OutletSink(
                index=i,
                name=outlet.name,
                lo=lo,
                hi=hi,
                axis=int(flat[0]) if len(flat) else -1,
                material=mats.index(outlet.material) if outlet.material is not None else -1,
            )
        )
    return sinks


def build_config(case: Case) -> SolverConfig:
    """The solver's numbers and tables for ``case``."""
    dim = case.dimensions
    kind = kernels.kernel_id(case.particles.kernel)
    h = case.particles.h
    _check_periodic(case, kernels.support_radius(kind, h))
    mats = material_table(case)
    num = case.numerics
    c_fluid, c_solid = wave_speeds(case)
    # panels of an expression's running integral: about one time step, h / (4 c), c the
    # fastest wave (the fluids' c_s, the solids' c_l)
    panel = 0.25 * h / max(c_fluid, c_solid)
    motions = [
        _motion(case, i, body.motion, panel, f"bodies[{i}].motion")
        for i, body in enumerate(case.bodies)
        if body.motion is not None and body.role in WALL_ROLES
    ]
    config = SolverConfig(
        dim=dim,
        spacing=case.particles.spacing,
        h=h,
        kernel=kind,
        support=kernels.support_radius(kind, h),
        norm=kernels.normalisation(kind, dim, h),
        gravity=_pad3(case.gravity),
        domain_lo=np.asarray(case.domain.min, dtype=float),
        domain_hi=np.asarray(case.domain.max, dtype=float),
        periodic=np.asarray(case.domain.periodic, dtype=bool),
        materials=mats,
        alpha=num.artificial_viscosity,
        delta=num.density_diffusion,
        eta2=num.viscosity_eta * h * h,
        xi=viscous_xi(dim),
        integrator=num.integrator,
        reorder_interval=num.reorder_interval,
        # the wall force acts on fluid particles: scaled by the fluids' c_s (a case
        # without fluid has no use for it, but gets a finite number)
        wall_force_d=num.wall_force_strength * (c_fluid or c_solid) ** 2,
        cfl=case.time.cfl,
        dt_max=case.time.dt_max,
        dt_min=case.time.dt_min,
        end=case.time.end,
        gravity_ramp=num.gravity_ramp,
        shifting=num.shifting,
        morris_viscosity=num.viscous_term == "morris",
        renormalised_diffusion=num.density_diffusion_correction == "renormalised",
        motions=motions,
        inlets=_inlet_sources(case, mats, kernels.support_radius(kind, h)),
        outlets=_outlet_sinks(case, mats),
        body_names=[b.name for b in case.bodies],
    )
    add_heat_module(case, config)
    add_rheology_module(case, config)
    held = [
        None if g.motion is None else _motion(case, g.body, g.motion, panel, f"{g.path}.motion")
        for g in held_groups(case)
    ]
    add_solid_module(case, config, held)
    add_damping_module(case, config)
    add_wave_forcing_module(case, config)
    add_rigid_module(case, config)
    add_grain_module(case, config)
    add_bubble_module(case, config)
    return config


def _shape(case: Case, index: int, body):
    try:
        return build_shape(body.shape, case.dimensions, case.base_dir)
    except GeometryError as exc:
        raise case_error(case, f"bodies[{index}].shape", str(exc)) from exc


def _unsupported(case: Case) -> None:
    free = free_rigid_bodies(case)
    solids = [i for i, b in enumerate(case.bodies) if b.role == "solid"]
    if free and solids:
        raise case_error(
            case,
            f"bodies[{free[0]}].role",
            "free rigid bodies and solid bodies in one case are not supported yet (a solid"
            " would not push back on the rigid body); give the rigid body a motion, or"
            " make it a solid",
        )


def _wall_shapes(case: Case) -> dict:
    """The shapes of the wall bodies by body index (built once: a mesh may be costly)."""
    return {i: _shape(case, i, b) for i, b in enumerate(case.bodies) if b.role in WALL_ROLES}


def _wall_material(case: Case, body) -> str:
    """The material row of a wall body's particles: its own, else the first fluid
    material (a solid's fluid row has P0 = 0, which would leave dynamic walls without
    pressure), else the first material."""
    if body.material in case.materials:
        return body.material
    fluids = [name for name, mat in case.materials.items() if mat.type == "fluid"]
    return fluids[0] if fluids else next(iter(case.materials))


def build_walls(case: Case, config: SolverConfig, shapes: dict | None = None) -> ParticleSet:
    """Wall particles of every wall body, with normals, depths, slip and method.

    Particles of a thin wall (fluid behind them within the band of ``wall_layers``
    spacings) also get ``back``, their depth behind the far surface, and act on fluid
    on either side (physics/boundary.py). ``shapes``: the wall shapes by body index,
    built here if not given.
    """
    shapes = _wall_shapes(case) if shapes is None else shapes
    dim = case.dimensions
    dx = case.particles.spacing
    origin = np.zeros(dim)
    layers = wall_layers(case)
    chunks = []
    for i, body in enumerate(case.bodies):
        if body.role not in WALL_ROLES:
            continue
        shape = shapes[i]
        try:
            pts, normals = wall_band(
                shape,
                dx,
                origin,
                wall_band_layers(case, body, layers),
                body.fluid_side,
                body.open_faces,
            )
        except GeometryError as exc:
            raise case_error(case, f"bodies[{i}]", str(exc)) from exc
        if not len(pts):
            raise case_error(
                case,
                f"bodies[{i}].shape",
                f"wall body {body.name!r} holds no particle at spacing {dx:g} m",
            )
        sd = shape.signed_distance(pts) if len(pts) else np.zeros(0)
        depth = sd if body.fluid_side == "inside" else -sd
        # thin walls: particles with fluid behind them within the band are two-sided
        back = wall_back_depth(shape, pts, normals, body.fluid_side, layers * dx)
        mat = config.materials.index(_wall_material(case, body))
        method = np.full(len(pts), BOUNDARY_METHODS[case.boundary_method(body)])
        # an mDBC particle has one ghost node, on one side: a thin wall's two-sided
        # particles stay dynamic (physics/boundary.py)
        method[(method == BOUNDARY_METHODS["mdbc"]) & (back > 0.0)] = BOUNDARY_METHODS[
            "dynamic_particles"
        ]
        chunks.append(
            {
                "x": pts,
                "normal": normals,
                "depth": depth,
                "back": back,
                "body": np.full(len(pts), i),
                "material": np.full(len(pts), mat),
                "slip": np.full(len(pts), 1 if body.slip == "free_slip" else 0),
                "method": method,
            }
        )
    n = sum(len(c["x"]) for c in chunks)
    wall = ParticleSet.empty("wall", dim, n)
    for spec in WALL_FIELDS:
        wall.add_field(spec)
    offset = 0
    for c in chunks:
        sl = slice(offset, offset + len(c["x"]))
        for key, values in c.items():
            wall[key][sl] = values
        offset += len(c["x"])
    rho0 = config.materials.rho0[wall["material"]]
    wall["rho"][:] = rho0
    wall["mass"][:] = rho0 * dx**dim
    wall["x0"][:] = wall["x"]
    wall["normal0"][:] = wall["normal"]
    return wall


def fill_bodies(
    case: Case, wall: ParticleSet, shapes: dict | None = None
) -> list[tuple[int, np.ndarray]]:
    """(body index, lattice points) of every fluid and solid body, later bodies winning
    overlaps (a fluid body after a solid one takes the overlap, and the other way round).

    A fill leaves out lattice points behind a wall's surface (`behind_walls`: inside an
    obstacle, or outside every container and not beyond an open face) and points nearer
    than half a spacing to a wall particle. ``shapes``: the wall shapes by body index,
    built here if not given.
    """
    dim = case.dimensions
    dx = case.particles.spacing
    origin = np.zeros(dim)
    shapes = _wall_shapes(case) if shapes is None else shapes
    walls = [(shapes[i], case.bodies[i].fluid_side, case.bodies[i].open_faces) for i in shapes]
    bodies: list[tuple[int, np.ndarray]] = []
    for i, body in enumerate(case.bodies):
        if body.role not in FILLED_ROLES:
            continue
        shape = _shape(case, i, body)
        pts = fill_points(shape, dx, origin)
        if walls:
            pts = pts[~behind_walls(walls, pts)]
        if len(wall):
            pts = pts[remove_close(pts, wall["x"], 0.5 * dx)]
        bodies = [(j, p[~shape.contains(p)]) for j, p in bodies]
        if not len(pts):
            raise case_error(
                case,
                f"bodies[{i}].shape",
                f"{body.role} body {body.name!r} holds no particle at spacing {dx:g} m (the"
                " shape is smaller than a spacing, or lies behind a wall)",
            )
        bodies.append((i, pts))
    return bodies


def _body_blocks(
    case: Case, fills: list[tuple[int, np.ndarray]], role: str
) -> list[tuple[int, slice, np.ndarray]]:
    """(body index, slice, lattice points) of each body of ``role`` in ``fills``: the
    particles of a body are one block of its set, in the order of ``fills``, so a set-up
    step on one body works on the slice and the fill, without gathering a copy."""
    blocks = []
    offset = 0
    for i, pts in fills:
        if case.bodies[i].role == role:
            blocks.append((i, slice(offset, offset + len(pts)), pts))
            offset += len(pts)
    return blocks


def _filled_set(
    case: Case, config: SolverConfig, fills: list[tuple[int, np.ndarray]], role: str
) -> ParticleSet:
    """The particle set (named ``role``) of the bodies of ``role`` in ``fills``: position,
    body, material, mass rho0 dx^d, density rho0 and the initial velocity."""
    dim = case.dimensions
    dx = case.particles.spacing
    blocks = _body_blocks(case, fills, role)
    ps = ParticleSet.empty(role, dim, sum(len(p) for _, _, p in blocks))
    mats = config.materials
    for i, sl, pts in blocks:
        body = case.bodies[i]
        mat = mats.index(body.material)
        ps["x"][sl] = pts
        ps["body"][sl] = i
        ps["material"][sl] = mat
        ps["mass"][sl] = mats.rho0[mat] * dx**dim
        ps["rho"][sl] = mats.rho0[mat]
        _initial_velocity(case, i, body, ps["v"][sl], pts)
    return ps


def build_fluid(
    case: Case, config: SolverConfig, fills: list[tuple[int, np.ndarray]]
) -> ParticleSet:
    """Fluid particles of the fluid bodies' ``fills`` (``fill_bodies``), with the
    density of a hydrostatic or prescribed initial pressure."""
    fluid = _filled_set(case, config, fills, "fluid")
    dx = case.particles.spacing
    for i, sl, pts in _body_blocks(case, fills, "fluid"):
        body = case.bodies[i]
        mat = config.materials.index(body.material)
        if body.initial.hydrostatic:
            fluid["rho"][sl] = _hydrostatic_density(config, mat, pts, dx)
        elif body.initial.pressure is not None:
            fluid["rho"][sl] = _pressure_density(case, config, i, mat, pts)
    return fluid


def build_solid(
    case: Case, config: SolverConfig, fills: list[tuple[int, np.ndarray]]
) -> ParticleSet:
    """Solid particles of the solid bodies' ``fills`` (``fill_bodies``), unstressed at
    rest density, with their held groups (solid_setup.py)."""
    solid = _filled_set(case, config, fills, "solid")
    add_solid_fields(case, solid)
    return solid


def _initial_colour(case: Case, sets: list[ParticleSet]) -> None:
    """The passive marker ``colour`` of every fluid and solid particle: its body's
    ``initial.colour`` (a number or an expression in x, y, z), 0 where not given."""
    for ps in sets:
        ps.add_field(FieldSpec("colour"))
        for i, body in enumerate(case.bodies):
            if body.initial.colour is None:
                continue
            sel = np.flatnonzero(ps["body"] == i)
            pts = ps["x"][sel]
            coords = {name: pts[:, d] for d, name in enumerate("xyz"[: case.dimensions])}
            colour = evaluate_value(body.initial.colour, t=0.0, **coords) * np.ones(len(sel))
            if not np.all(np.isfinite(colour)):
                raise case_error(
                    case,
                    f"bodies[{i}].initial.colour",
                    "initial colour is not finite at some particle (check the expression)",
                )
            ps["colour"][sel] = colour


def _initial_velocity(case: Case, index: int, body, out: np.ndarray, pts: np.ndarray) -> None:
    if body.initial.velocity is None or len(pts) == 0:
        return
    coords = {name: pts[:, d] for d, name in enumerate("xyz"[: case.dimensions])}
    for d, value in enumerate(body.initial.velocity):
        out[:, d] = evaluate_value(value, t=0.0, **coords) * np.ones(len(pts))


def _up(config: SolverConfig) -> tuple[int, float]:
    """Axis along -gravity and |g|."""
    g = config.gravity[: config.dim]
    axis = int(np.argmax(np.abs(g)))
    return axis, float(abs(g[axis]))


def _tait_density(config: SolverConfig, mat: int, pressure: np.ndarray) -> np.ndarray:
    m = config.materials
    return m.rho0[mat] * (1.0 + pressure / m.b_coef[mat]) ** (1.0 / m.gamma[mat])


def _pressure_density(
    case: Case, config: SolverConfig, index: int, mat: int, pts: np.ndarray
) -> np.ndarray:
    """rho from ``initial.pressure`` through the inverse Tait equation,
    rho = rho0 [1 + (P - P_b) / P0]^(1/gamma), so that the equation of state gives P back."""
    coords = {name: pts[:, d] for d, name in enumerate("xyz"[: case.dimensions])}
    pressure = evaluate_value(case.bodies[index].initial.pressure, t=0.0, **coords) * np.ones(
        len(pts)
    )
    m = config.materials
    base = 1.0 + (pressure - m.p_background[mat]) / m.b_coef[mat]
    if len(pts) and not np.all(np.isfinite(base) & (base > 0.0)):
        lowest = float(np.nanmin(pressure)) if np.any(np.isfinite(pressure)) else float("nan")
        raise case_error(
            case,
            f"bodies[{index}].initial.pressure",
            f"initial pressure {lowest:g} Pa is not finite or lies below the equation of "
            f"state's floor P_b - rho0 c_s^2 / gamma = {m.p_background[mat] - m.b_coef[mat]:g} Pa",
        )
    return m.rho0[mat] * base ** (1.0 / m.gamma[mat])


def _hydrostatic_density(config: SolverConfig, mat: int, pts: np.ndarray, dx: float) -> np.ndarray:
    axis, g = _up(config)
    if g == 0.0 or len(pts) == 0:
        return np.full(len(pts), config.materials.rho0[mat])
    z_top = pts[:, axis].max() + 0.5 * dx
    pressure = config.materials.rho0[mat] * g * (z_top - pts[:, axis])
    return _tait_density(config, mat, pressure)


def _hydrostatic_walls(config: SolverConfig, fluid: ParticleSet, wall: ParticleSet) -> None:
    """Dynamic wall particles take the hydrostatic pressure of the fluid next to them."""
    axis, g = _up(config)
    if g == 0.0 or not len(fluid) or not len(wall):
        return
    tree = cKDTree(fluid["x"], copy_data=False)  # not changed while the tree lives
    dist, nearest = tree.query(wall["x"], distance_upper_bound=config.support)
    near = np.isfinite(dist)
    if not near.any():
        return
    j = nearest[near]
    mats = config.materials
    mat_f = fluid["material"][j]
    p_f = mats.b_coef[mat_f] * ((fluid["rho"][j] / mats.rho0[mat_f]) ** mats.gamma[mat_f] - 1.0)
    p_w = p_f + mats.rho0[mat_f] * g * (fluid["x"][j, axis] - wall["x"][near, axis])
    mat_w = wall["material"][near]
    wall["rho"][near] = mats.rho0[mat_w] * np.maximum(1.0 + p_w / mats.b_coef[mat_w], 1e-6) ** (
        1.0 / mats.gamma[mat_w]
    )


def build_state(case: Case, config: SolverConfig) -> SimulationState:
    """The initial state: fluid and wall particle sets at t = 0, and the solid set when
    the case has solid bodies. Ids: fluid, then walls, then solids."""
    _unsupported(case)
    shapes = _wall_shapes(case)
    wall = build_walls(case, config, shapes)
    fills = fill_bodies(case, wall, shapes)
    fluid = build_fluid(case, config, fills)
    check_zones(case, fluid)
    sets = {"fluid": fluid, "wall": wall}
    if has_solids(case):
        sets["solid"] = build_solid(case, config, fills)
    del fills  # the sets hold copies: freed before the walls' search tree below
    if has_colour(case):
        _initial_colour(case, [ps for name, ps in sets.items() if name != "wall"])
    if any(b.initial.hydrostatic for b in case.bodies if b.role == "fluid"):
        _hydrostatic_walls(config, fluid, wall)
    # the density the wall particles' continuity integrates starts at their density
    wall["rho_continuity"][:] = wall["rho"]
    if config.heat is not None:
        initial_wall_heat(case, config, wall)
        initial_fluid_heat(case, config, fluid)
    offset = 0
    for ps in sets.values():
        ps["id"][:] = offset + np.arange(len(ps))
        offset += len(ps)
    state = SimulationState(case.dimensions, sets, counters={"next_id": offset})
    place_grains(case, state)
    check_bubbles(case, state)
    return state


def probe_context(case: Case, config: SolverConfig) -> ProbeContext:
    """What probes need to know of the case."""
    return ProbeContext(
        dim=case.dimensions,
        h=config.h,
        kernel=config.kernel,
        spacing=config.spacing,
        gravity=config.gravity[: case.dimensions].copy(),
        material_ids={name: i for i, name in enumerate(config.materials.names)},
        body_ids={b.name: i for i, b in enumerate(case.bodies)},
        rigid_rows={body: row for row, body in enumerate(free_rigid_bodies(case))},
        mooring_rows={m.name: row for row, m in enumerate(case.moorings)},
        heat=config.heat is not None,
        grains=bool(grain_bodies(case)),
        bubbles=case.bubbles is not None,
        solid=config.solid.materials if config.solid is not None else None,
        solid_material_ids=frozenset(
            i
            for i, name in enumerate(config.materials.names)
            if case.materials[name].type == "solid"
        ),
        damaged_material_ids=frozenset(
            i
            for i, name in enumerate(config.materials.names)
            if getattr(case.materials[name], "damage", None) is not None
        ),
    )


def outside_domain_warnings(case: Case, sim: Simulation) -> list[str]:
    """A line per body filled partly outside the domain (on an axis that is not
    periodic): how many of its particles lie there; the first step removes them and
    counts them in ``left_domain``."""
    cfg = sim.config
    lo = np.asarray(cfg.domain_lo, dtype=float)
    hi = np.asarray(cfg.domain_hi, dtype=float)
    found = []
    for name in sim.moving:
        pset = sim.state.sets[name]
        out = outside_box(pset["x"], lo, hi, sim.grid.period)
        if not out.any():
            continue
        lost = np.bincount(pset["body"][out], minlength=len(case.bodies))
        filled = np.bincount(pset["body"], minlength=len(case.bodies))
        for i in np.flatnonzero(lost):
            found.append(
                f"bodies[{i}] ({case.bodies[i].name}): {lost[i]} of its {filled[i]} particles"
                " lie outside the domain; the first step removes them (counted in left_domain)"
            )
    return found


def simulation_of(case: Case, config: SolverConfig, state: SimulationState) -> Simulation:
    """The ``Simulation`` of a case's set-up (or restarted) state. A first stable step
    already below ``time.dt_min`` is the case's fault: a ``CaseError`` (exit status 2)
    at that key, not a divergence."""
    try:
        return Simulation(config, state)
    except StepBelowMinimum as exc:
        raise case_error(
            case,
            "time.dt_min",
            f"{config.dt_min:g} s is above the stable time step of the initial state,"
            f" {exc.dt:.3g} s at t = {state.time:g} s (the limit of {exc.limit}): lower"
            " dt_min below it or leave it out",
        ) from None


def build_simulation(case: Case) -> Simulation:
    """A ready-to-run ``Simulation`` for a validated case."""
    config = build_config(case)
    return simulation_of(case, config, build_state(case, config))
