"""Mesh shapes: closed triangle surfaces in 3D, closed polylines in 2D.

Files are read with meshio (STL, OBJ, .msh, VTK, ... anything it reads); a gmsh ``.geo``
is meshed by the gmsh Python API (surfaces in 3D, curves in 2D). Then ``scale``,
``rotate`` (degrees about x, then y, then z; in 2D only the angle about z is used) and
``translate`` are applied, in that order.

Inside test: the generalised winding number (Jacobson et al. 2013),
``w(p) = 1/(4 pi) sum_t Omega_t(p)`` with the solid angle of triangle t seen from p by
Van Oosterom & Strackee (1983),
``tan(Omega/2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)``,
``a, b, c`` the vertices relative to p; inside where ``|w| > 0.5``.
Distance: the exact point-triangle distance (Ericson 2005, 5.1.5) to the nearest
triangle, brute force over triangles with a bounding-sphere cut-off.
"""

from __future__ import annotations

import math
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np
from numba import njit, prange
from scipy.spatial import cKDTree

from sphcli.geometry.shapes import (
    GeometryError,
    Polygon,
    Shape,
    as_points,
    model_value,
    resolve_path,
)

__all__ = [
    "TriangleMesh",
    "load_mesh_shape",
    "read_surface",
    "rotation_matrix",
    "transform_points",
]


# --- kernels ---------------------------------------------------------------------------


@njit(cache=True)
def _point_triangle_dist2(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection,
    5.1.5: closest point by Voronoi regions of the vertices, edges and face)."""
    abx = bx - ax
    aby = by - ay
    abz = bz - az
    acx = cx - ax
    acy = cy - ay
    acz = cz - az
    apx = px - ax
    apy = py - ay
    apz = pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return apx * apx + apy * apy + apz * apz
    bpx = px - bx
    bpy = py - by
    bpz = pz - bz
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return bpx * bpx + bpy * bpy + bpz * bpz
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        v = d1 / (d1 - d3)
        qx = ax + v * abx - px
        qy = ay + v * aby - py
        qz = az + v * abz - pz
        return qx * qx + qy * qy + qz * qz
    cpx = px - cx
    cpy = py - cy
    cpz = pz - cz
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        return cpx * cpx + cpy * cpy + cpz * cpz
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        w = d2 / (d2 - d6)
        qx = ax + w * acx - px
        qy = ay + w * acy - py
        qz = az + w * acz - pz
        return qx * qx + qy * qy + qz * qz
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        qx = bx + w * (cx - bx) - px
        qy = by + w * (cy - by) - py
        qz = bz + w * (cz - bz) - pz
        return qx * qx + qy * qy + qz * qz
    denom = 1.0 / (va + vb + vc)
    v = vb * denom
    w = vc * denom
    qx = ax + abx * v + acx * w - px
    qy = ay + aby * v + acy * w - py
    qz = az + abz * v + acz * w - pz
    return qx * qx + qy * qy + qz * qz


@njit(parallel=True, cache=True)
def _mesh_distance(points, tri, centroid, radius, first):
    """Unsigned distance [m] from each point to the triangles ``tri`` (T, 3, 3).

    ``first[i]`` is a triangle to start from (the one with the nearest centroid); a
    triangle is skipped when its bounding sphere (``centroid``, ``radius``) is farther
    than the best distance so far.
    """
    n = points.shape[0]
    m = tri.shape[0]
    out = np.empty(n)
    for i in prange(n):
        px = points[i, 0]
        py = points[i, 1]
        pz = points[i, 2]
        t0 = first[i]
        best = _point_triangle_dist2(
            px, py, pz,
            tri[t0, 0, 0], tri[t0, 0, 1], tri[t0, 0, 2],
            tri[t0, 1, 0], tri[t0, 1, 1], tri[t0, 1, 2],
            tri[t0, 2, 0], tri[t0, 2, 1], tri[t0, 2, 2],
        )  # fmt: skip
        for t in range(m):
            dx = px - centroid[t, 0]
            dy = py - centroid[t, 1]
            dz = pz - centroid[t, 2]
            lb = math.sqrt(dx * dx + dy * dy + dz * dz) - radius[t]
            if lb > 0.0 and lb * lb >= best:
                continue
            d2 = _point_triangle_dist2(
                px, py, pz,
                tri[t, 0, 0], tri[t, 0, 1], tri[t, 0, 2],
                tri[t, 1, 0], tri[t, 1, 1], tri[t, 1, 2],
                tri[t, 2, 0], tri[t, 2, 1], tri[t, 2, 2],
            )  # fmt: skip
            if d2 < best:
                best = d2
        out[i] = math.sqrt(best)
    return out


@njit(parallel=True, cache=True)
def _winding_number(points, tri):
    """Generalised winding number of each point w.r.t. the triangles (T, 3, 3):
    ``w = sum_t Omega_t / (4 pi)`` with Van Oosterom & Strackee's solid angle."""
    n = points.shape[0]
    m = tri.shape[0]
    out = np.empty(n)
    for i in prange(n):
        px = points[i, 0]
        py = points[i, 1]
        pz = points[i, 2]
        total = 0.0
        for t in range(m):
            ax = tri[t, 0, 0] - px
            ay = tri[t, 0, 1] - py
            az = tri[t, 0, 2] - pz
            bx = tri[t, 1, 0] - px
            by = tri[t, 1, 1] - py
            bz = tri[t, 1, 2] - pz
            cx = tri[t, 2, 0] - px
            cy = tri[t, 2, 1] - py
            cz = tri[t, 2, 2] - pz
            la = math.sqrt(ax * ax + ay * ay + az * az)
            lb = math.sqrt(bx * bx + by * by + bz * bz)
            lc = math.sqrt(cx * cx + cy * cy + cz * cz)
            det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
            ab = ax * bx + ay * by + az * bz
            ac = ax * cx + ay * cy + az * cz
            bc = bx * cx + by * cy + bz * cz
            denom = la * lb * lc + ab * lc + ac * lb + bc * la
            total += 2.0 * math.atan2(det, denom)
        out[i] = total / (4.0 * math.pi)
    return out


# --- the 3D shape ----------------------------------------------------------------------


def _merge_vertices(points: np.ndarray, cells: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge coincident vertices (STL stores each triangle's corners separately)."""
    size = float(np.max(np.ptp(points, axis=0))) if len(points) else 1.0
    tol = 1e-10 * max(size, 1e-300)
    keys = np.round(points / tol).astype(np.int64)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    return points[first], inverse.reshape(-1)[cells]


def _orient(tris: np.ndarray, name: str) -> np.ndarray:
    """Flip triangles so neighbours traverse each shared edge in opposite directions.

    Assumes a closed two-manifold (every edge in exactly two triangles).
    """
    t = tris.shape[0]
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])  # (3T, 2)
    owner = np.tile(np.arange(t), 3)
    key = np.sort(e, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    a = order[0::2]
    b = order[1::2]
    same = e[a, 0] == e[b, 0]  # both traverse the edge the same way
    ta = owner[a]
    tb = owner[b]
    nbr = [[] for _ in range(t)]
    for x, y, s in zip(ta.tolist(), tb.tolist(), same.tolist(), strict=True):
        nbr[x].append((y, s))
        nbr[y].append((x, s))
    flip = np.zeros(t, dtype=bool)
    seen = np.zeros(t, dtype=bool)
    for start in range(t):
        if seen[start]:
            continue
        seen[start] = True
        queue = deque([start])
        while queue:
            x = queue.popleft()
            for y, s in nbr[x]:
                want = flip[x] ^ s
                if not seen[y]:
                    seen[y] = True
                    flip[y] = want
                    queue.append(y)
                elif flip[y] != want:
                    raise GeometryError(f"{name}: mesh is not orientable")
    out = tris.copy()
    out[flip] = out[flip][:, [0, 2, 1]]
    return out


class TriangleMesh(Shape):
    """A closed triangle surface in 3D.

    ``vertices`` (V, 3) [m], ``triangles`` (T, 3) vertex indices. Coincident vertices are
    merged and degenerate triangles dropped; the surface must be closed (every edge in
    exactly two triangles), else `GeometryError`. Triangles are oriented consistently,
    outward (so the enclosed volume is positive).
    """

    def __init__(self, vertices, triangles, name: str = "mesh"):
        v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        if v.ndim != 2 or v.shape[1] != 3:
            raise GeometryError(f"{name}: vertices must be (n, 3)")
        if f.shape[0] == 0:
            raise GeometryError(f"{name}: mesh has no triangles")
        v, f = _merge_vertices(v, f)
        ok = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
        f = f[ok]
        edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        _, counts = np.unique(edges, axis=0, return_counts=True)
        k = int(np.sum(counts != 2))
        if k:
            raise GeometryError(f"{name}: mesh is not closed: {k} open edges")
        f = _orient(f, name)
        tri = v[f]
        vol = float(np.sum(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])))) / 6
        if vol < 0.0:
            f = f[:, [0, 2, 1]]
            tri = v[f]
            vol = -vol
        self.dim = 3
        self.name = name
        self.vertices = v
        self.triangles = f
        self._tri = np.ascontiguousarray(tri)
        self._volume = vol
        self._centroid = np.ascontiguousarray(tri.mean(axis=1))
        self._radius = np.sqrt(np.max(np.sum((tri - self._centroid[:, None]) ** 2, axis=2), 1))
        self._tree = cKDTree(self._centroid)

    def winding_number(self, points) -> np.ndarray:
        """Generalised winding number (1 inside, 0 outside for a closed surface)."""
        p = np.ascontiguousarray(as_points(points, 3))
        return _winding_number(p, self._tri)

    def unsigned_distance(self, points):
        p = np.ascontiguousarray(as_points(points, 3))
        if p.shape[0] == 0:
            return np.empty(0)
        _, first = self._tree.query(p, k=1)
        return _mesh_distance(p, self._tri, self._centroid, self._radius, first.astype(np.int64))

    def contains(self, points):
        return np.abs(self.winding_number(points)) > 0.5

    def signed_distance(self, points):
        d = self.unsigned_distance(points)
        return np.where(self.contains(points), -d, d)

    def bounds(self):
        return self.vertices.min(axis=0), self.vertices.max(axis=0)

    def volume(self):
        return self._volume


# --- 2D: closed polylines --------------------------------------------------------------


def polygon_from_segments(points: np.ndarray, segments: np.ndarray, name: str) -> Polygon:
    """Chain segments (S, 2) over ``points`` (V, 2) into closed loops -> `Polygon`."""
    pts, seg = _merge_vertices(np.asarray(points, dtype=np.float64), np.asarray(segments))
    seg = seg[seg[:, 0] != seg[:, 1]]
    if seg.shape[0] == 0:
        raise GeometryError(f"{name}: mesh has no line segments")
    degree = np.bincount(seg.reshape(-1), minlength=len(pts))
    used = degree > 0
    k = int(np.sum(degree[used] != 2))
    if k:
        raise GeometryError(f"{name}: mesh is not closed: {k} open ends")
    nbr = [[] for _ in range(len(pts))]
    for a, b in seg.tolist():
        nbr[a].append(b)
        nbr[b].append(a)
    seen = np.zeros(len(pts), dtype=bool)
    loops = []
    for start in np.flatnonzero(used).tolist():
        if seen[start]:
            continue
        loop = [start]
        seen[start] = True
        prev, cur = start, nbr[start][0]
        while cur != start:
            loop.append(cur)
            seen[cur] = True
            a, b = nbr[cur]
            prev, cur = cur, (b if a == prev else a)
        loops.append(pts[loop])
    return Polygon(loops=loops)


# --- reading and transforming ----------------------------------------------------------


def rotation_matrix(angles_deg) -> np.ndarray:
    """R = Rz @ Ry @ Rx for angles (degrees) about x, then y, then z (fixed axes)."""
    ax, ay, az = np.radians(np.asarray(angles_deg, dtype=np.float64).reshape(3))
    cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def transform_points(points, scale=None, rotate=None, translate=None) -> np.ndarray:
    """``R (scale * p) + translate`` for points (n, 3); scale is a float or a 3-vector."""
    p = np.asarray(points, dtype=np.float64)
    if scale is not None:
        p = p * np.asarray(scale, dtype=np.float64)
    if rotate is not None:
        p = p @ rotation_matrix(rotate).T
    if translate is not None:
        p = p + np.asarray(translate, dtype=np.float64)
    return p


def _gmsh_mesh(path: Path, dim: int) -> tuple[np.ndarray, str, np.ndarray]:
    """Mesh a .geo with gmsh: surfaces (triangles) in 3D, curves (lines) in 2D."""
    import gmsh

    own = not gmsh.isInitialized()
    if own:
        gmsh.initialize(argv=[], readConfigFiles=False, interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(path))
        gmsh.model.mesh.generate(dim - 1)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        index = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(tags.size)
        pts = np.asarray(coords, dtype=np.float64).reshape(-1, 3)
        # element types: 1 line, 8 line3, 2 triangle, 9 triangle6, 3 quad, 10 quad9
        wanted = {1: 2, 8: 3} if dim == 2 else {2: 3, 9: 6, 3: 4, 10: 9}
        cells = []
        for etype, nn in wanted.items():
            _, nodes = gmsh.model.mesh.getElementsByType(etype)
            if len(nodes):
                conn = index[np.asarray(nodes, dtype=np.int64)].reshape(-1, nn)
                if dim == 2:
                    cells.append(conn[:, :2])
                elif etype in (3, 10):
                    cells.append(conn[:, [0, 1, 2]])
                    cells.append(conn[:, [0, 2, 3]])
                else:
                    cells.append(conn[:, :3])
    except Exception as exc:  # gmsh raises plain Exception with its own message
        raise GeometryError(f"{path.name}: gmsh failed: {exc}") from None
    finally:
        if own:
            gmsh.finalize()
        else:
            gmsh.model.remove()
    kind = "line" if dim == 2 else "triangle"
    conn = np.concatenate(cells) if cells else np.empty((0, 2 if dim == 2 else 3), np.int64)
    return pts, kind, conn


def _boundary_facets(cells: np.ndarray, faces: list[list[int]]) -> np.ndarray:
    """Facets (of the local index lists ``faces``) that belong to exactly one cell."""
    f = np.concatenate([cells[:, idx] for idx in faces])
    key = np.sort(f, axis=1)
    _, inv, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    return f[counts[inv.reshape(-1)] == 1]


def read_surface(path: Path, dim: int) -> tuple[np.ndarray, str, np.ndarray]:
    """Read a file into ``(points (V, 3), kind, connectivity)``.

    kind is "triangle" in 3D (triangles, quads split in two, or the boundary of tetra
    or hexahedra) and "line" in 2D (line cells, or the boundary edges of triangles and
    quads).
    """
    if path.suffix.lower() == ".geo":
        return _gmsh_mesh(path, dim)
    import meshio

    try:
        m = meshio.read(str(path))
    except Exception as exc:  # meshio raises many kinds (ReadError, ValueError, KeyError)
        raise GeometryError(f"{path.name}: cannot read mesh: {exc}") from None
    pts = np.asarray(m.points, dtype=np.float64)
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    blocks: dict[str, list[np.ndarray]] = {}
    for block in m.cells:
        blocks.setdefault(block.type, []).append(np.asarray(block.data, dtype=np.int64))
    cat = {k: np.concatenate(v) for k, v in blocks.items()}
    if dim == 2:
        if "line" in cat:
            return pts, "line", cat["line"]
        edges = []
        if "triangle" in cat:
            edges.append(_boundary_facets(cat["triangle"], [[0, 1], [1, 2], [2, 0]]))
        if "quad" in cat:
            edges.append(_boundary_facets(cat["quad"], [[0, 1], [1, 2], [2, 3], [3, 0]]))
        if not edges:
            raise GeometryError(f"{path.name}: no line, triangle or quad cells for a 2D shape")
        return pts, "line", np.concatenate(edges)
    tris = []
    if "triangle" in cat:
        tris.append(cat["triangle"])
    if "quad" in cat:
        q = cat["quad"]
        tris += [q[:, [0, 1, 2]], q[:, [0, 2, 3]]]
    if not tris and "tetra" in cat:
        tris.append(_boundary_facets(cat["tetra"], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))
    if not tris and "hexahedron" in cat:
        quads = _boundary_facets(
            cat["hexahedron"],
            [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]],
        )
        tris += [quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]
    if not tris:
        raise GeometryError(f"{path.name}: no triangle, quad, tetra or hexahedron cells")
    return pts, "triangle", np.concatenate(tris)


def _transform_args(model: Any, dim: int):
    scale = model_value(model, "scale")
    rotate = model_value(model, "rotate")
    translate = model_value(model, "translate")
    if scale is not None:
        s = np.asarray(scale, dtype=np.float64).reshape(-1)
        if s.size not in (1, dim):
            raise GeometryError(f"mesh: scale has {s.size} components, expected 1 or {dim}")
        scale = float(s[0]) if s.size == 1 else np.append(s, 1.0)[:3]
    if rotate is not None:
        r = np.asarray(rotate, dtype=np.float64).reshape(-1)
        if dim == 2 and r.size == 1:
            r = np.array([0.0, 0.0, r[0]])
        if r.size != 3:
            raise GeometryError(f"mesh: rotate has {r.size} angles, expected 3")
        if dim == 2:
            r = np.array([0.0, 0.0, r[2]])  # in 2D only the rotation about z is used
        rotate = r
    if translate is not None:
        t = np.asarray(translate, dtype=np.float64).reshape(-1)
        if t.size != dim:
            raise GeometryError(f"mesh: translate has {t.size} components, expected {dim}")
        translate = np.append(t, 0.0)[:3]
    return scale, rotate, translate


def load_mesh_shape(model: Any, dim: int, base_dir: Path | str = ".") -> Shape:
    """Build the shape of a ``mesh`` model: `TriangleMesh` in 3D, `Polygon` in 2D."""
    file = model_value(model, "file")
    if file is None:
        raise GeometryError("mesh: missing 'file'")
    path = resolve_path(Path(base_dir), file)
    if not path.is_file():
        raise GeometryError(f"{file}: file not found (looked in {path.parent})")
    scale, rotate, translate = _transform_args(model, dim)
    try:
        pts, _, conn = read_surface(path, dim)
    except GeometryError as exc:
        raise GeometryError(str(exc).replace(path.name, str(file), 1)) from None
    pts = transform_points(pts, scale, rotate, translate)
    if dim == 2:
        if len(pts) and np.ptp(pts[:, 2]) > 1e-9 * max(float(np.ptp(pts[:, :2])), 1e-300):
            raise GeometryError(f"{file}: a 2D mesh must lie in the z = const plane")
        return polygon_from_segments(pts[:, :2], conn, str(file))
    return TriangleMesh(pts, conn, name=str(file))
