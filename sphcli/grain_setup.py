"""Case -> grains: their contact tables, their random placement and the grain module.

A ``grains`` body (CASE_FORMAT.md "Particulates and bubbles") is ``count`` grains, or
as many as make ``total_mass`` (the nearest whole number, at least one), of
``diameter`` and the body's ``grain`` material: spheres, or with a ``length`` rods of
spheres standing for cylinders of that diameter and length (physics/grains.py). They
are placed at random in the body's ``shape`` (``place_grains``): candidate centres
drawn uniformly in the shape's bounding box less R, and for rods orientations
uniformly at random, from the body's ``seed`` (numpy's PCG64); a candidate is kept
where each of its spheres is inside the shape (its centre and the 2 d points at +-R
along the axes), at least R + dx / 2 from every wall particle (the first wall layer
lies dx / 2 behind the wall surface, so a grain clears the surface) and clear of every
sphere placed before (of this body or an earlier one): random sequential addition,
which jams near a packing fraction of 38 % for spheres in 3D (55 % of a plane in 2D).
When 50 000 candidates in a row are refused, the case error says how many fitted. The
grains start with the body's ``initial.velocity`` (numbers), or at rest.

In 2D a grain moves in the plane and turns about z (its mass that of the sphere or
cylinder, not per metre of depth).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.geometry.shapes import GeometryError, build_shape
from sphcli.physics.dispersed import DI_FELICE
from sphcli.physics.grains import (
    CONTACT_LAWS,
    GrainModule,
    grain_mass_properties,
    grain_tables,
    initial_grains,
    rod_offsets,
)
from sphcli.physics.rigid import quaternion_matrix

#: the grain step as a fraction of the Rayleigh time (Hertz; half the 20 % EDEM advises,
#: the damping being first order in the step: two grains meeting at 0.5 m/s rebound 2 %
#: below e = 0.5 at 20 %, 0.2 % at 10 %) and of the contact time (linear, whose damping
#: loses 1 % of e = 0.5 at this fraction); tests/validation/grains, tests/unit/test_grains.py
STEP_FRACTION = {"hertz_mindlin": 0.1, "linear": 0.01}
#: candidates rejected in a row before the placement gives up
STALL = 50_000


def grain_bodies(case: Case) -> list[int]:
    """Indices of the case's grains bodies."""
    return [i for i, b in enumerate(case.bodies) if b.role == "grains"]


def grain_materials(case: Case) -> list[str]:
    """Names of the case's grain materials, in the order of the grain tables."""
    return [name for name, mat in case.materials.items() if mat.type == "grain"]


def add_grain_module(case: Case, config) -> None:
    """The grain module after the others when the case has grains bodies: the contact
    tables of its grain materials, and a factory that takes the grains placed by
    ``place_grains`` from the state."""
    bodies = grain_bodies(case)
    if not bodies:
        return
    names = grain_materials(case)
    mats = [case.materials[n] for n in names]
    laws = {m.contact for m in mats}
    if len(laws) > 1:
        raise case_error(
            case,
            f"materials.{names[0]}.contact",
            f"all grain materials need one contact law (given: {', '.join(sorted(laws))})",
        )
    law = laws.pop()
    diameters = [case.bodies[i].diameter for i in bodies]
    tables = grain_tables(
        CONTACT_LAWS[law],
        [m.density for m in mats],
        [m.youngs_modulus for m in mats],
        [m.poisson_ratio for m in mats],
        [m.restitution for m in mats],
        [m.friction for m in mats],
        diameters,
        2.0 * case.particles.spacing,
        DI_FELICE,
        STEP_FRACTION[law],
        [m.rolling_friction for m in mats],
    )

    def make(cfg, state):
        return GrainModule(cfg, state, tables)

    config.extra_modules.append(make)


def _grain_count(case: Case, index: int, mass: float) -> int:
    """``count``, or the nearest whole number of grains of ``mass`` in ``total_mass``."""
    body = case.bodies[index]
    if body.count is not None:
        return body.count
    return max(1, round(body.total_mass / mass))


def place_grains(case: Case, state) -> None:
    """Every grains body's grains at random in its shape (module docstring), into
    ``state.extra`` (physics/grains.GRAIN_KEYS); raises a case error naming how many
    fit when a body's grains do not."""
    bodies = grain_bodies(case)
    if not bodies:
        return
    dim = case.dimensions
    names = grain_materials(case)
    wall_x = state.wall["x"]
    walls = cKDTree(wall_x) if len(wall_x) else None
    clearance = 0.5 * case.particles.spacing
    #: the spheres placed so far (all bodies): centres and radii
    placed: list[np.ndarray] = []
    placed_r: list[float] = []
    columns = {k: [] for k in ("x", "q", "v", "d", "length", "material", "body")}
    for i in bodies:
        body = case.bodies[i]
        path = f"bodies[{i}]"
        try:
            shape = build_shape(body.shape, dim, case.base_dir)
        except GeometryError as exc:
            raise case_error(case, f"{path}.shape", str(exc)) from exc
        mat = case.materials[body.material]
        mass, _, _ = grain_mass_properties(mat.density, body.diameter, body.length)
        want = _grain_count(case, i, mass)
        offsets = rod_offsets(body.diameter, body.length)
        rng = np.random.default_rng(body.seed or 0)
        centres, turns = _random_addition(
            shape, offsets, 0.5 * body.diameter, want, rng, walls, clearance, placed, placed_r, dim
        )
        got = len(centres)
        if got < want:
            what = "grains" if body.length is None else "rods"
            raise case_error(
                case,
                f"{path}.{'count' if body.count is not None else 'total_mass'}",
                f"only {got} of the {want} {what} of diameter {body.diameter:g} m fit in the"
                f" shape of body {body.name!r} at random without overlapping (walls and"
                " earlier grains included): give fewer or smaller grains, or a larger shape",
            )
        columns["x"].append(np.array(centres).reshape(got, dim))
        columns["q"].append(np.array(turns).reshape(got, 4))
        columns["v"].append(np.tile(_initial_velocity(case, i), (got, 1)))
        columns["d"].append(np.full(got, body.diameter))
        columns["length"].append(np.full(got, body.length or 0.0))
        columns["material"].append(np.full(got, names.index(body.material), dtype=np.int64))
        columns["body"].append(np.full(got, i, dtype=np.int64))
    c = {k: np.concatenate(v) for k, v in columns.items()}
    density = np.array([case.materials[n].density for n in names])
    state.extra.update(
        initial_grains(
            c["x"], c["q"], c["v"], c["d"], c["length"], c["material"], density, c["body"]
        )
    )


def _random_turns(rng, count: int, dim: int) -> np.ndarray:
    """``count`` uniformly random orientations (n, 4): about z in 2D, in 3D the
    quaternions of Shoemake (Graphics Gems III, 1992)."""
    if dim == 2:
        half = rng.uniform(0.0, math.pi, count)
        return np.stack([np.cos(half), 0 * half, 0 * half, np.sin(half)], axis=1)
    u1, u2, u3 = rng.uniform(0.0, 1.0, (3, count))
    a, b = np.sqrt(1.0 - u1), np.sqrt(u1)
    return np.stack(
        [
            a * np.sin(2 * math.pi * u2),
            a * np.cos(2 * math.pi * u2),
            b * np.sin(2 * math.pi * u3),
            b * np.cos(2 * math.pi * u3),
        ],
        axis=1,
    )


def _initial_velocity(case: Case, index: int) -> np.ndarray:
    """The grains' common velocity at t = 0 (``initial.velocity``: numbers) [m/s]."""
    given = case.bodies[index].initial.velocity
    dim = case.dimensions
    if given is None:
        return np.zeros(dim)
    if not all(isinstance(v, float) for v in given) or len(given) != dim:
        raise case_error(
            case,
            f"bodies[{index}].initial.velocity",
            f"grains start with one velocity: {dim} numbers [m/s] (given {given})",
        )
    return np.array(given, dtype=float)


def _random_addition(
    shape, offsets, radius, want, rng, walls, clearance, placed, placed_r, dim
) -> tuple[list, list]:
    """Up to ``want`` grains of spheres of ``radius`` at ``offsets`` (k, 3; body frame)
    added at random to the spheres ``placed`` (random sequential addition, module
    docstring): their (centres, orientations)."""
    cell = 2.0 * max([radius, *placed_r])
    grid: dict[tuple, list[int]] = {}
    for k, p in enumerate(placed):
        grid.setdefault(tuple((p // cell).astype(int)), []).append(k)
    near = np.array(np.meshgrid(*[(-1, 0, 1)] * dim, indexing="ij")).reshape(dim, -1).T
    probes = np.concatenate([np.eye(dim), -np.eye(dim)]) * radius
    lo, hi = (np.asarray(b, dtype=float) for b in shape.bounds())
    # a centre within R of the shape's bounding box leaves a sphere outside it
    lo, hi = lo + radius, hi - radius
    centres, turns = [], []
    if np.any(hi < lo):
        return centres, turns
    rod = len(offsets) > 1
    stall = 0
    while len(centres) < want and stall < STALL:
        batch = 4096
        cand = rng.uniform(lo, hi, size=(batch, dim))
        quat = _random_turns(rng, batch, dim) if rod else np.tile([1.0, 0, 0, 0], (batch, 1))
        arms = np.einsum("bij,kj->bki", np.array([quaternion_matrix(q) for q in quat]), offsets)
        spheres = cand[:, None, :] + arms[:, :, :dim]  # (batch, k, dim)
        flat = spheres.reshape(-1, dim)
        inside = shape.contains(flat)
        for p in probes:
            inside &= shape.contains(flat + p)
        if walls is not None:
            inside &= walls.query(flat, k=1)[0] >= radius + clearance
        ok = inside.reshape(batch, -1).all(axis=1)
        stall += batch
        for b in np.flatnonzero(ok):
            these = spheres[b]
            keys = [(p // cell).astype(int) for p in these]
            if any(
                float(((placed[j] - p) ** 2).sum()) < (radius + placed_r[j]) ** 2
                for p, key in zip(these, keys, strict=True)
                for off in near
                for j in grid.get(tuple(key + off), ())
            ):
                continue
            stall = 0
            for p, key in zip(these, keys, strict=True):
                grid.setdefault(tuple(key), []).append(len(placed))
                placed.append(p)
                placed_r.append(radius)
            centres.append(cand[b])
            turns.append(quat[b])
            if len(centres) == want:
                break
    return centres, turns
