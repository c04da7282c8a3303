"""Case -> free rigid bodies: mass properties, constraints and the rigid module.

A ``rigid`` body is built as a wall body (its wall particles are a band inside its
shape, the fluid outside by default; setup.build_walls). With a ``motion`` it is a
moving wall and nothing more. Without one it is free (physics/rigid.py): its mass from
``density`` times the shape's volume, or ``mass``, with the centre of mass and inertia
from the shape (``mass_properties``) unless given; its ``constraints`` hold degrees of
freedom (2D: x, y, rotation; 3D: x, y, z and rotation, or rotation_x, rotation_y,
rotation_z, two of which held leave the body turning about the third); its
``initial.velocity`` (numbers) is that of its centre.
"""

from __future__ import annotations

import logging

import numpy as np

from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.case.moorings import mooring_line
from sphcli.geometry.shapes import GeometryError, build_shape
from sphcli.physics.mooring import Moorings, fairlead_warning
from sphcli.physics.rigid import (
    ROTATIONS,
    TRANSLATIONS,
    MooredBodies,
    RigidBody,
    RigidModule,
    mass_properties,
)
from sphcli.solver.config import SolverConfig

log = logging.getLogger("sphcli")


def free_rigid_bodies(case: Case) -> list[int]:
    """Indices of the rigid bodies without a prescribed motion."""
    return [i for i, b in enumerate(case.bodies) if b.role == "rigid" and b.motion is None]


def _rotation(case: Case, index: int, fixed: list[str]) -> tuple[str, np.ndarray]:
    """(``free`` | ``axis`` | ``fixed``, axis) of a body's rotation constraints."""
    path = f"bodies[{index}].constraints.fixed"
    if "rotation" in fixed:
        return "fixed", np.zeros(3)
    held = [ROTATIONS[k] for k in fixed if k in ROTATIONS]
    if case.dimensions == 2:
        if held:
            raise case_error(
                case, path, f"a 2D body turns about z only: hold 'rotation', not {fixed}"
            )
        return "axis", np.array([0.0, 0.0, 1.0])
    if not held:
        return "free", np.zeros(3)
    if len(held) == 1:
        raise case_error(
            case,
            path,
            f"holding one rotation axis ({fixed}) leaves two free, which is not supported:"
            " hold two of rotation_x, rotation_y, rotation_z (the body turns about the"
            " third), or 'rotation'",
        )
    if len(held) == 3:
        return "fixed", np.zeros(3)
    axis = np.zeros(3)
    axis[({0, 1, 2} - set(held)).pop()] = 1.0
    return "axis", axis


def rigid_body(case: Case, index: int) -> RigidBody:
    """The ``RigidBody`` of free rigid body ``index`` (module docstring)."""
    body = case.bodies[index]
    dim = case.dimensions
    path = f"bodies[{index}]"
    try:
        shape = build_shape(body.shape, dim, case.base_dir)
    except GeometryError as exc:
        raise case_error(case, f"{path}.shape", str(exc)) from exc
    fixed = body.constraints.fixed if body.constraints is not None else []
    for key in fixed:
        if key in TRANSLATIONS and TRANSLATIONS[key] >= dim:
            raise case_error(case, f"{path}.constraints.fixed", f"{key!r} is not an axis in 2D")
    density = body.density if body.density is not None else 1.0
    mass, center, inertia = mass_properties(shape, dim, case.particles.spacing, density)
    if body.mass is not None:
        inertia *= body.mass / mass
        mass = body.mass
        if body.center_of_mass is not None:
            if len(body.center_of_mass) != dim:
                raise case_error(
                    case,
                    f"{path}.center_of_mass",
                    f"needs {dim} components (given {len(body.center_of_mass)})",
                )
            center = np.zeros(3)
            center[:dim] = body.center_of_mass
        if body.inertia is not None:
            inertia = _given_inertia(case, path, body.inertia, inertia)
    rotation, axis = _rotation(case, index, fixed)
    velocity = np.zeros(3)
    if body.initial.velocity is not None:
        given = body.initial.velocity
        if not all(isinstance(v, float) for v in given) or len(given) != dim:
            raise case_error(
                case,
                f"{path}.initial.velocity",
                f"a rigid body starts with one velocity, that of its centre: {dim} numbers"
                f" [m/s] (given {given})",
            )
        velocity[:dim] = given
    translation = np.array([k in fixed for k in "xyz"])
    if dim == 2:
        translation[2] = True
    return RigidBody(
        body=index,
        name=body.name,
        mass=float(mass),
        center=center,
        inertia=inertia,
        fixed=translation,
        rotation=rotation,
        axis=axis,
        friction=body.friction or 0.0,
        velocity=velocity,
    )


def _given_inertia(case: Case, path: str, given, shape_inertia: np.ndarray) -> np.ndarray:
    """A given inertia: I_zz in 2D (the in-plane moments keep the shape's), a symmetric
    positive-definite 3x3 tensor in 3D."""
    loc = f"{path}.inertia"
    if case.dimensions == 2:
        if not isinstance(given, float) or not given > 0.0:
            raise case_error(case, loc, f"in 2D the inertia is I_zz > 0 [kg m^2/m] (given {given})")
        out = shape_inertia.copy()
        out[2, 2] = given
        return out
    tensor = np.asarray(given, dtype=float)
    if tensor.shape != (3, 3):
        raise case_error(case, loc, f"in 3D the inertia is a 3x3 tensor (given {given})")
    if not np.allclose(tensor, tensor.T) or np.min(np.linalg.eigvalsh(tensor)) <= 0.0:
        raise case_error(
            case, loc, f"the inertia must be symmetric positive definite (given {given})"
        )
    return tensor


def add_rigid_module(case: Case, config: SolverConfig) -> None:
    """The rigid module after the others when the case has free rigid bodies."""
    free = free_rigid_bodies(case)
    if not free:
        return
    bodies = [rigid_body(case, i) for i in free]

    def make(cfg, state):
        return RigidModule(cfg, state, bodies, moored_bodies(case, bodies, state))

    config.extra_modules.append(make)


def moored_bodies(case: Case, bodies: list[RigidBody], state) -> MooredBodies | None:
    """The case's mooring lines on its free rigid bodies (physics/rigid.MooredBodies):
    in the water of the first fluid material, up to the highest fluid particle at t = 0
    plus half a spacing (the still-water level, kept in ``state.extra``); in air
    without fluid. Warns of a
    fairlead more than two spacings from its body's particles."""
    if not case.moorings:
        return None
    dim = case.dimensions
    rows = {b.name: r for r, b in enumerate(bodies)}
    lines = [mooring_line(m) for m in case.moorings]
    fluid = state.fluid
    level = None
    density = 0.0
    if len(fluid):
        # the level at t = 0, kept in the state: a restart must not take it anew from
        # water that has moved (MoorDyn's coordinates are relative to it)
        if "mooring_water_level" not in state.extra:
            up = -np.asarray(case.gravity, dtype=float)
            up /= np.linalg.norm(up)
            top = float((fluid["x"] @ up).max()) + 0.5 * case.particles.spacing
            state.extra["mooring_water_level"] = np.array([top])
        level = float(state.extra["mooring_water_level"][0])
        first = next(m for m in case.materials.values() if m.type == "fluid")
        density = first.density
    wall = state.wall
    for line in lines:
        body = bodies[rows[line.body]]
        warning = fairlead_warning(
            line, wall["x0"][wall["body"] == body.body], 2.0 * case.particles.spacing
        )
        if warning:
            log.warning(warning)
    offsets = np.zeros((len(lines), 3))
    for j, line in enumerate(lines):
        offsets[j, :dim] = line.fairlead
        offsets[j] -= bodies[rows[line.body]].center
    moorings = Moorings(
        lines,
        dim,
        float(np.linalg.norm(case.gravity)),
        water_density=density,
        water_level=level,
    )
    return MooredBodies(
        moorings,
        np.array([rows[line.body] for line in lines]),
        offsets,
        np.array([1.0 if m.width is None else m.width for m in case.moorings]),
    )
