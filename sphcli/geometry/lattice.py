"""The particle lattice, fills of shapes and wall-particle bands.

Lattice convention: points at ``origin + (k + 1/2) * spacing`` for integer k in every
axis, with ``origin`` the domain's min corner. A box ``[0, a]`` filled at spacing dx gets
points at dx/2, 3dx/2, ...; the wall layers behind its faces sit at -dx/2, -3dx/2, ...,
exactly one spacing from the nearest fluid particles.

Large regions are processed in slabs of at most ``_BLOCK`` lattice points, and large
point sets tested ``_BLOCK`` points at a time, so memory stays bounded by the output.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np
from scipy.spatial import cKDTree

from sphcli.geometry.shapes import Box, GeometryError, Shape

__all__ = [
    "lattice_points",
    "fill_points",
    "wall_band",
    "wall_back_depth",
    "remove_close",
    "behind_wall",
    "behind_walls",
]

# a slab's indices, positions and distance temporaries are several (n, dim) arrays: at
# 2^16 points a few MB, against the fill's own output (a million points: 24 MB)
_BLOCK = 1 << 16
_EPS = 1e-9  # relative tolerance (in spacings) for points exactly on a box bound


def _index_range(lo, hi, spacing, origin) -> tuple[np.ndarray, np.ndarray]:
    """Integer k ranges [kmin, kmax] per axis with origin + (k + 1/2) s in [lo, hi]."""
    kmin = np.ceil((lo - origin) / spacing - 0.5 - _EPS).astype(np.int64)
    kmax = np.floor((hi - origin) / spacing - 0.5 + _EPS).astype(np.int64)
    return kmin, kmax


def _slabs(lo, hi, spacing, origin) -> Iterator[np.ndarray]:
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    origin = np.broadcast_to(np.asarray(origin, dtype=np.float64), lo.shape)
    s = np.broadcast_to(np.asarray(spacing, dtype=np.float64), lo.shape)
    if np.any(s <= 0.0):
        raise ValueError(f"spacing must be positive, got {spacing}")
    kmin, kmax = _index_range(lo, hi, s, origin)
    counts = kmax - kmin + 1
    if np.any(counts <= 0):
        return
    per_slab = int(np.prod(counts[1:]))
    step = max(1, _BLOCK // max(per_slab, 1))
    rest = [np.arange(kmin[d], kmax[d] + 1) for d in range(1, lo.size)]
    for k0 in range(int(kmin[0]), int(kmax[0]) + 1, step):
        first = np.arange(k0, min(k0 + step, int(kmax[0]) + 1))
        grids = np.meshgrid(first, *rest, indexing="ij")
        k = np.stack([g.reshape(-1) for g in grids], axis=1)
        yield origin + (k + 0.5) * s


def lattice_points(lo, hi, spacing, origin) -> np.ndarray:
    """All lattice points ``origin + (k + 1/2) * spacing`` in the closed box [lo, hi].

    Built from integer index ranges (no accumulated floating drift); points on the box
    bounds (to 1e-9 spacing) are included. ``spacing`` is a float or one per axis.
    """
    lo = np.asarray(lo, dtype=np.float64)
    blocks = list(_slabs(lo, hi, spacing, origin))
    return np.concatenate(blocks) if blocks else np.empty((0, lo.size))


def fill_points(shape: Shape, spacing: float, origin) -> np.ndarray:
    """Lattice points strictly inside ``shape`` (``contains``, i.e. ``sd < 0``)."""
    lo, hi = shape.bounds()
    out = [p[shape.contains(p)] for p in _slabs(lo, hi, spacing, origin)]
    return np.concatenate(out) if out else np.empty((0, shape.dim))


def _gradient(f, points: np.ndarray, step: float) -> np.ndarray:
    g = np.empty_like(points)
    for d in range(points.shape[1]):
        e = np.zeros(points.shape[1])
        e[d] = step
        g[:, d] = (f(points + e) - f(points - e)) / (2.0 * step)
    return g


def wall_band(
    shape: Shape,
    spacing: float,
    origin,
    layers: int,
    fluid_side: str = "inside",
    open_faces: Sequence[str] = (),
) -> tuple[np.ndarray, np.ndarray]:
    """Wall (boundary) particles: lattice points behind the surface, and their normals.

    The band is the lattice points on the non-fluid side within ``layers * spacing`` of
    the surface, measured by ``shape.band_distance`` (the signed distance; per axis for
    a box, so corners are complete): ``0 < d <= L`` for ``fluid_side="inside"`` (a
    container) and ``-L <= d < 0`` for ``"outside"`` (an obstacle), ``L = layers *
    spacing`` plus 1e-6 spacing so a point at exactly L is kept.

    Normals are unit vectors from the wall into the fluid: ``-grad(sd)`` for inside,
    ``+grad(sd)`` for outside, by central differences of ``shape.normal_distance``
    with step ``1e-3 * spacing`` (zero where the gradient vanishes). On a medial
    surface (the middle of a thin plate, the diagonal of a corner) the distance has a
    ridge and the central difference cancels; there the normal is the one of the
    nearest face, see `_medial_gradients`.

    ``open_faces`` (box only, fluid inside; "+x", "-x", "+y", "-y", "+z", "-z"): band
    points beyond the plane of an open face are left out, so for "+y" the side walls
    stop at the top of the box.

    Returns ``(points (n, dim), normals (n, dim))``.
    """
    open_faces = _check_open_faces(shape, fluid_side, open_faces)
    layers = int(layers)
    if layers < 1:
        raise GeometryError(f"layers must be at least 1, got {layers}")
    spacing = float(spacing)
    tol = 1e-6 * spacing
    band = layers * spacing + tol
    lo, hi = shape.bounds()
    if fluid_side == "inside":
        lo = lo - band
        hi = hi + band
    # shapes with their own (cheaper) unsigned distance, e.g. meshes, pre-select by it
    prefilter = type(shape).unsigned_distance is not Shape.unsigned_distance
    prefilter = prefilter and type(shape).band_distance is Shape.band_distance
    pts = []
    for p in _slabs(lo, hi, spacing, origin):
        if prefilter:
            p = p[shape.unsigned_distance(p) <= band]
        d = shape.band_distance(p)
        keep = (d > 0.0) & (d <= band) if fluid_side == "inside" else (d < 0.0) & (d >= -band)
        p = p[keep]
        for face in open_faces:
            p = p[~shape.beyond_face(p, face, tol)]
        pts.append(p)
    points = np.concatenate(pts) if pts else np.empty((0, shape.dim))
    if points.shape[0] == 0:
        return points, np.empty((0, shape.dim))
    field = shape.normal_distance
    if prefilter and type(shape).normal_distance is Shape.normal_distance:
        # the side of every band point is known: differentiate the cheaper |sd| instead
        sign = 1.0 if fluid_side == "inside" else -1.0

        def field(q):
            return sign * shape.unsigned_distance(q)

    g = _gradient(field, points, 1e-3 * spacing)
    g = _medial_gradients(field, points, g, spacing)
    if fluid_side == "inside":
        g = -g
    norm = np.linalg.norm(g, axis=1)
    normals = np.zeros_like(g)
    ok = norm > 1e-12
    normals[ok] = g[ok] / norm[ok, None]
    return points, normals


def _medial_gradients(field, points: np.ndarray, g: np.ndarray, spacing: float) -> np.ndarray:
    """Gradients of a distance field at points on its ridges (medial surfaces).

    A distance has |grad| = 1 wherever it is smooth. A point half-way between two
    faces (the middle of a plate one spacing thick: every lattice point of it) sits on
    a ridge where the central difference of the two sides cancels, |g| < 1, and the
    normal would be noise. There the point is nudged by ``0.05 * spacing`` along the
    axis direction (+-e_i) that brings it nearest to the surface, and the gradient is
    taken at the nudged point, off the ridge: the normal of the nearest face, with a
    side chosen. Which side does not matter for a thin wall, whose particles are
    two-sided (`wall_back_depth`).
    """
    norm = np.linalg.norm(g, axis=1)
    ridge = norm < 0.99
    if not ridge.any():
        return g
    q = points[ridge]
    dim = points.shape[1]
    nudge = 0.05 * spacing
    best = np.full(len(q), np.inf)
    shift = np.zeros_like(q)
    for d in range(dim):
        for sign in (1.0, -1.0):
            e = np.zeros(dim)
            e[d] = sign * nudge
            a = np.abs(field(q + e))
            better = a < best
            best[better] = a[better]
            shift[better] = e
    out = g.copy()
    out[ridge] = _gradient(field, q + shift, 1e-3 * spacing)
    return out


def wall_back_depth(
    shape: Shape, points: np.ndarray, normals: np.ndarray, fluid_side: str, reach: float
) -> np.ndarray:
    """Depth behind each wall particle to fluid on the far side of a thin wall [m].

    A wall particle k at depth d_k behind the surface (along its normal n_k, into the
    fluid) belongs to a *thin* wall when, walking from it along -n_k, the fluid side
    is reached again within ``reach`` (a kernel support): a plate, a baffle, a shell
    whose material is thinner than the layers the boundary needs. Such a particle is
    two-sided: fluid on the far side sees it at depth b_k (the returned value) behind
    the far surface, with normal -n_k (physics/boundary.py). Returns b_k > 0 for
    two-sided particles, 0 for one-sided ones.

    The walk is sphere tracing (Hart, The Visual Computer 12 (1996) 527) on the
    unsigned distance d(x): from u = 0, u += d(x_k - u n_k) never steps across a
    surface and closes in on the first surface the ray meets. Once d < reach / 64 and
    falling (or u > reach, or after 64 steps) the walk stops; a stop near a surface counts as
    a hit at b_k = u + d when the point a little beyond it is on the fluid side (by
    the signed distance), so a ray grazing along the wall's own surface is no hit.
    """
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    back = np.zeros(len(p))
    if not len(p):
        return back
    near = reach / 64.0
    u = np.zeros(len(p))
    dist = np.zeros(len(p))  # the last distance; 0 lets the first step go
    active = np.flatnonzero(np.linalg.norm(n, axis=1) > 0.5)
    for _ in range(64):
        if not len(active):
            break
        d = shape.unsigned_distance(p[active] - u[active, None] * n[active])
        # near a surface that comes closer: the far one; walking away from the
        # particle's own surface (in front of it) d grows, and the walk goes on
        go = (d >= near) | (d > dist[active])
        dist[active] = d
        idx = active[go]
        u[idx] += d[go]
        active = idx[u[idx] <= reach]
    cand = np.flatnonzero((dist < near) & (u + dist <= reach))
    if len(cand):
        b = u[cand] + dist[cand]
        beyond = p[cand] - (b + near)[:, None] * n[cand]
        sd = shape.signed_distance(beyond)
        fluid = sd < 0.0 if fluid_side == "inside" else sd > 0.0
        back[cand[fluid]] = b[fluid]
    return back


def remove_close(points: np.ndarray, others: np.ndarray, distance: float) -> np.ndarray:
    """Mask of ``points`` farther than ``distance`` from every point of ``others``.

    For "a fill leaves out lattice points nearer than half a spacing to a wall particle":
    ``fill = fill[remove_close(fill, walls, 0.5 * dx)]``.
    """
    p = np.asarray(points, dtype=np.float64)
    o = np.asarray(others, dtype=np.float64)
    if p.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    if o.shape[0] == 0:
        return np.ones(p.shape[0], dtype=bool)
    tree = cKDTree(o, copy_data=False)  # o is not changed while the tree lives
    d, _ = tree.query(p, k=1, distance_upper_bound=distance * (1.0 + 1e-12) + 1e-300)
    return d > distance


def _check_open_faces(shape: Shape, fluid_side: str, open_faces: Sequence[str]) -> list[str]:
    """``open_faces`` as a list, checked: box only, fluid inside, known face names."""
    if fluid_side not in ("inside", "outside"):
        raise GeometryError(f"fluid_side must be 'inside' or 'outside', got {fluid_side!r}")
    open_faces = list(open_faces or ())
    if open_faces:
        if not isinstance(shape, Box):
            raise GeometryError("open_faces apply to a box only")
        if fluid_side != "inside":
            raise GeometryError("open_faces apply to a box with the fluid inside")
        for face in open_faces:
            shape.beyond_face(np.zeros((0, shape.dim)), face)  # validates the name
    return open_faces


def behind_wall(
    shape: Shape, points: np.ndarray, fluid_side: str = "inside", open_faces: Sequence[str] = ()
) -> np.ndarray:
    """Mask of ``points`` behind the surface of one wall body (on its non-fluid side).

    - ``fluid_side="outside"`` (an obstacle, terrain, a die insert, solid glass walls):
      the points inside the shape (``contains``, ``sd < 0``).
    - ``fluid_side="inside"`` (a container): the points not inside the shape (``sd >=
      0``, where `fill_points` puts no fluid either), except beyond an open face. A
      point outside a box is behind only if every face it is beyond (``p[d] < min[d]``:
      "-d", ``p[d] > max[d]``: "+d") is closed; a point beyond an open face (above an
      open top, also diagonally beyond a closed side) is free space. Only boxes have
      open faces, so any other container is closed.
    """
    open_faces = _check_open_faces(shape, fluid_side, open_faces)
    p = np.asarray(points, dtype=np.float64).reshape(-1, shape.dim)
    out = np.zeros(len(p), dtype=bool) if fluid_side == "outside" else np.ones(len(p), bool)
    if not len(p):
        return out
    # only points within the bounding box need the (possibly costly) distance
    lo, hi = shape.bounds()
    near = np.flatnonzero(np.all((p >= lo) & (p <= hi), axis=1))
    inside = shape.contains(p[near])
    if fluid_side == "outside":
        out[near] = inside
        return out
    out[near] = ~inside
    for face in open_faces:
        out &= ~shape.beyond_face(p, face)
    return out


def behind_walls(walls: Sequence[tuple[Shape, str, Sequence[str]]], points) -> np.ndarray:
    """Mask of ``points`` behind the walls ``(shape, fluid_side, open_faces)`` of a case.

    A point is behind the walls when it is behind an obstacle (``fluid_side="outside"``),
    or behind every container (``"inside"``, see `behind_wall`) when there are any. The
    containers hold fluid together: a point in one tank is not behind a second tank
    beside it (nor behind a glass modelled as a container standing in it). With a
    single container this is `behind_wall` of that container.

    The points are tested ``_BLOCK`` at a time: the tests' copies, masks and distances
    of a whole fill would be several times the fill.
    """
    p = np.asarray(points, dtype=np.float64)
    out = np.empty(len(p), dtype=bool)
    for start in range(0, len(p), _BLOCK):
        out[start : start + _BLOCK] = _behind_walls_block(walls, p[start : start + _BLOCK])
    return out


def _behind_walls_block(walls: Sequence[tuple[Shape, str, Sequence[str]]], p) -> np.ndarray:
    """`behind_walls` of one block of points ``p`` (n, dim)."""
    containers = [w for w in walls if w[1] == "inside"]
    out = np.ones(len(p), dtype=bool) if containers else np.zeros(len(p), dtype=bool)
    for shape, side, faces in containers:
        idx = np.flatnonzero(out)
        out[idx] = behind_wall(shape, p[idx], side, faces)
    for shape, side, faces in walls:
        if side == "outside":
            idx = np.flatnonzero(~out)
            out[idx] = behind_wall(shape, p[idx], side, faces)
    return out
