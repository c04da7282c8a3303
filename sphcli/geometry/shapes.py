"""Shapes as signed-distance functions.

Every shape has ``dim``, ``signed_distance(points)`` (negative inside, in [m]),
``contains(points)`` (``signed_distance < 0``), ``bounds()`` (the axis-aligned bounding
box ``(lo, hi)``) and ``volume()`` (area in 2D; ``None`` where it is not cheap to know).

Two hooks serve `sphcli.geometry.lattice.wall_band`:

- ``band_distance(points)`` picks the band of wall particles (default: the signed
  distance). A box measures it per axis (the Chebyshev distance outside), so the band
  behind a box has square corners with every corner particle present.
- ``normal_distance(points)`` is the field whose gradient gives the wall normals
  (default: the signed distance). A heightmap uses its top surface only.

`build_shape` turns a case shape model (``model.type`` in box, sphere, cylinder, polygon,
mesh, heightmap, union, difference) into a shape. Models are read by attribute (or by key
for plain dicts), so any object with the documented attribute names works.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from numba import njit, prange

__all__ = [
    "GeometryError",
    "Shape",
    "Box",
    "Sphere",
    "Cylinder",
    "Polygon",
    "HeightMap",
    "Union",
    "Difference",
    "build_shape",
    "BOX_FACES",
]

#: Box face names -> (axis, side); side is +1 for the max face, -1 for the min face.
BOX_FACES: dict[str, tuple[int, int]] = {
    "-x": (0, -1),
    "+x": (0, 1),
    "-y": (1, -1),
    "+y": (1, 1),
    "-z": (2, -1),
    "+z": (2, 1),
}


class GeometryError(Exception):
    """A shape cannot be built (bad file, open mesh, wrong dimension, ...).

    The case loader turns it into a case error naming the body and key.
    """


def as_points(points: np.ndarray, dim: int) -> np.ndarray:
    """``points`` as float64 rows of ``dim`` components (one point may be a vector)."""
    p = np.asarray(points, dtype=np.float64)
    if p.ndim == 1:
        p = p.reshape(1, -1)
    if p.shape[1] != dim:
        raise ValueError(f"points have {p.shape[1]} components, the shape has {dim}")
    return p


class Shape:
    """Base class: a region of space given by its signed distance [m]."""

    dim: int

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Boolean mask of the points strictly inside (``signed_distance < 0``)."""
        return self.signed_distance(points) < 0.0

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def volume(self) -> float | None:
        """Volume [m^3] in 3D or area [m^2] in 2D; None where it is not cheap."""
        return None

    def unsigned_distance(self, points: np.ndarray) -> np.ndarray:
        """Distance to the surface [m]; shapes with a cheaper one than |sd| override."""
        return np.abs(self.signed_distance(points))

    def band_distance(self, points: np.ndarray) -> np.ndarray:
        """Distance used to select wall-band particles (default: the signed distance)."""
        return self.signed_distance(points)

    def normal_distance(self, points: np.ndarray) -> np.ndarray:
        """Field whose gradient gives wall normals (default: the signed distance)."""
        return self.signed_distance(points)


def _box_sd(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Exact signed distance to the box [lo, hi]."""
    c = 0.5 * (lo + hi)
    half = 0.5 * (hi - lo)
    q = np.abs(p - c) - half
    outside = np.sqrt(np.sum(np.maximum(q, 0.0) ** 2, axis=1))
    inside = np.minimum(np.max(q, axis=1), 0.0)
    return outside + inside


class Box(Shape):
    """Axis-aligned box [min, max] (a rectangle in 2D).

    ``signed_distance`` is exact. ``band_distance`` is ``max_i(|p_i - c_i| - half_i)``:
    the Chebyshev distance outside (so wall bands have full square corners) and minus
    the distance to the nearest face inside (the same as the signed distance there).
    Faces are named "-x", "+x", "-y", "+y" (and "-z", "+z" in 3D), see `BOX_FACES`.
    """

    def __init__(self, lo, hi):
        self.lo = np.asarray(lo, dtype=np.float64).copy()
        self.hi = np.asarray(hi, dtype=np.float64).copy()
        if self.lo.shape != self.hi.shape or self.lo.ndim != 1:
            raise GeometryError("box: min and max must be vectors of the same length")
        if np.any(self.hi < self.lo):
            raise GeometryError(f"box: max {self.hi.tolist()} is below min {self.lo.tolist()}")
        self.dim = self.lo.size

    def signed_distance(self, points):
        return _box_sd(as_points(points, self.dim), self.lo, self.hi)

    def band_distance(self, points):
        p = as_points(points, self.dim)
        c = 0.5 * (self.lo + self.hi)
        half = 0.5 * (self.hi - self.lo)
        return np.max(np.abs(p - c) - half, axis=1)

    def bounds(self):
        return self.lo.copy(), self.hi.copy()

    def volume(self):
        return float(np.prod(self.hi - self.lo))

    def face_names(self) -> list[str]:
        """The names of this box's faces (4 in 2D, 6 in 3D)."""
        return [name for name, (axis, _) in BOX_FACES.items() if axis < self.dim]

    def beyond_face(self, points: np.ndarray, face: str, tol: float = 0.0) -> np.ndarray:
        """Mask of points beyond the plane of ``face`` (e.g. "+y": y > max_y + tol)."""
        if face not in BOX_FACES or BOX_FACES[face][0] >= self.dim:
            raise GeometryError(f"box: unknown face {face!r}; expected one of {self.face_names()}")
        axis, side = BOX_FACES[face]
        p = as_points(points, self.dim)
        if side > 0:
            return p[:, axis] > self.hi[axis] + tol
        return p[:, axis] < self.lo[axis] - tol


class Sphere(Shape):
    """Ball of ``radius`` [m] about ``center`` (a disc in 2D); exact distance."""

    def __init__(self, center, radius: float):
        self.center = np.asarray(center, dtype=np.float64).copy()
        self.radius = float(radius)
        if self.radius <= 0.0:
            raise GeometryError(f"sphere: radius must be positive, got {radius}")
        self.dim = self.center.size

    def signed_distance(self, points):
        p = as_points(points, self.dim)
        return np.sqrt(np.sum((p - self.center) ** 2, axis=1)) - self.radius

    def bounds(self):
        return self.center - self.radius, self.center + self.radius

    def volume(self):
        if self.dim == 2:
            return math.pi * self.radius**2
        return 4.0 / 3.0 * math.pi * self.radius**3


class Cylinder(Shape):
    """Solid capped cylinder (3D): ``center`` is the middle of its axis segment of
    ``length`` [m] along ``axis``; ``radius`` [m]. Exact signed distance."""

    def __init__(self, center, axis, radius: float, length: float):
        self.center = np.asarray(center, dtype=np.float64).copy()
        a = np.asarray(axis, dtype=np.float64)
        if self.center.size != 3 or a.size != 3:
            raise GeometryError("cylinder: center and axis must have 3 components (3D only)")
        n = np.linalg.norm(a)
        if n == 0.0:
            raise GeometryError("cylinder: axis must be a non-zero vector")
        self.axis = a / n
        self.radius = float(radius)
        self.length = float(length)
        if self.radius <= 0.0 or self.length <= 0.0:
            raise GeometryError("cylinder: radius and length must be positive")
        self.dim = 3

    def signed_distance(self, points):
        p = as_points(points, 3) - self.center
        t = p @ self.axis
        radial = np.sqrt(np.maximum(np.sum(p * p, axis=1) - t * t, 0.0))
        d0 = radial - self.radius
        d1 = np.abs(t) - 0.5 * self.length
        outside = np.hypot(np.maximum(d0, 0.0), np.maximum(d1, 0.0))
        return outside + np.minimum(np.maximum(d0, d1), 0.0)

    def bounds(self):
        a = self.axis
        ext = 0.5 * self.length * np.abs(a) + self.radius * np.sqrt(np.maximum(1.0 - a * a, 0.0))
        return self.center - ext, self.center + ext

    def volume(self):
        return math.pi * self.radius**2 * self.length


@njit(parallel=True, cache=True)
def _segments_sd(px, py, ax, ay, bx, by):
    """Signed distance of points to a set of closed 2D loops given as segments a->b.

    Distance: the minimum over segments of the point-segment distance. Sign: even-odd
    crossing count of a ray towards +x (half-open rule in y, so shared vertices count
    once); negative inside.
    """
    n = px.size
    m = ax.size
    out = np.empty(n)
    for i in prange(n):
        x = px[i]
        y = py[i]
        best = np.inf
        inside = False
        for j in range(m):
            x0 = ax[j]
            y0 = ay[j]
            x1 = bx[j]
            y1 = by[j]
            ex = x1 - x0
            ey = y1 - y0
            ll = ex * ex + ey * ey
            t = 0.0
            if ll > 0.0:
                t = ((x - x0) * ex + (y - y0) * ey) / ll
                if t < 0.0:
                    t = 0.0
                elif t > 1.0:
                    t = 1.0
            dx = x - (x0 + t * ex)
            dy = y - (y0 + t * ey)
            d2 = dx * dx + dy * dy
            if d2 < best:
                best = d2
            if (y0 > y) != (y1 > y):
                xc = x0 + (y - y0) * ex / ey
                if x < xc:
                    inside = not inside
        d = math.sqrt(best)
        out[i] = -d if inside else d
    return out


def _loop_area(loop: np.ndarray) -> float:
    x = loop[:, 0]
    y = loop[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


class Polygon(Shape):
    """2D region bounded by one or more closed loops (even-odd rule, so an inner loop
    is a hole); exact signed distance.

    ``Polygon(points)`` for one loop (the last point joins the first), or
    ``Polygon(loops=[pts0, pts1, ...])`` for several.
    """

    def __init__(self, points=None, loops=None):
        if loops is None:
            loops = [points]
        self.loops = [np.asarray(lp, dtype=np.float64).reshape(-1, 2) for lp in loops]
        for lp in self.loops:
            if lp.shape[0] < 3:
                raise GeometryError("polygon: needs at least 3 points per loop")
        self.dim = 2
        a = np.concatenate(self.loops)
        b = np.concatenate([np.roll(lp, -1, axis=0) for lp in self.loops])
        self._a = np.ascontiguousarray(a)
        self._b = np.ascontiguousarray(b)

    def signed_distance(self, points):
        p = as_points(points, 2)
        return _segments_sd(
            np.ascontiguousarray(p[:, 0]),
            np.ascontiguousarray(p[:, 1]),
            np.ascontiguousarray(self._a[:, 0]),
            np.ascontiguousarray(self._a[:, 1]),
            np.ascontiguousarray(self._b[:, 0]),
            np.ascontiguousarray(self._b[:, 1]),
        )

    def bounds(self):
        allp = np.concatenate(self.loops)
        return allp.min(axis=0), allp.max(axis=0)

    def volume(self):
        if len(self.loops) == 1:
            return abs(_loop_area(self.loops[0]))
        total = 0.0
        for i, lp in enumerate(self.loops):
            others = [q for j, q in enumerate(self.loops) if j != i]
            depth = sum(bool(Polygon(loops=[q]).contains(lp[:1])[0]) for q in others)
            total += (-1.0) ** depth * abs(_loop_area(lp))
        return total


class HeightMap(Shape):
    """Terrain: the region below a surface ``up = base + height(horizontal)``.

    The up axis is the last one (y in 2D, z in 3D). In 2D the heights are a profile,
    either at nodes ``x0 + i * cell`` or at explicit x (added to ``x0``); in 3D a grid
    ``heights[iy, ix]`` at nodes ``(x0 + ix * cell_x, y0 + iy * cell_y)``, interpolated
    bilinearly. Outside the grid's horizontal extent the region ends (vertical walls).
    The solid reaches down to ``base + min(0, min(height))``.

    ``signed_distance`` is a vertical-distance approximation,
    ``max(up - surface(h), bottom - up, horizontal box distance)``: exact for a flat
    surface, fine for gently sloping terrain, too large on steep slopes. The wall band
    (``band_distance``) and its normals use the top surface only, ``up - surface``,
    inside the horizontal extent.
    """

    def __init__(self, dim: int, heights, origin, cell=None, xs=None, base: float = 0.0):
        self.dim = int(dim)
        h = np.asarray(heights, dtype=np.float64)
        self.origin = np.asarray(origin, dtype=np.float64).reshape(-1)[: self.dim - 1]
        self.base = float(base)
        if self.dim == 2:
            h = h.reshape(-1)
            if xs is None:
                cell = float(np.asarray(cell, dtype=np.float64).reshape(-1)[0])
                xs = np.arange(h.size) * cell
            xs = np.asarray(xs, dtype=np.float64).reshape(-1) + self.origin[0]
            if xs.size != h.size or h.size < 2:
                raise GeometryError("heightmap: the profile needs at least 2 points")
            if np.any(np.diff(xs) <= 0.0):
                raise GeometryError("heightmap: profile x must increase strictly")
            self.xs = xs
            self.hlo = np.array([xs[0]])
            self.hhi = np.array([xs[-1]])
        else:
            if h.ndim != 2 or min(h.shape) < 2:
                raise GeometryError("heightmap: a 3D heightmap needs a 2D grid, at least 2x2")
            c = np.broadcast_to(np.asarray(cell, dtype=np.float64).reshape(-1), (2,)).copy()
            if np.any(c <= 0.0):
                raise GeometryError("heightmap: cell must be positive")
            self.cell = c
            self.hlo = self.origin.copy()
            self.hhi = self.origin + c * (np.array([h.shape[1], h.shape[0]]) - 1)
        if not np.all(np.isfinite(h)):
            raise GeometryError("heightmap: heights must be finite numbers")
        self.heights = h
        self.bottom = self.base + min(0.0, float(h.min()))

    def surface(self, horizontal: np.ndarray) -> np.ndarray:
        """Surface elevation [m] at horizontal positions (n, dim-1), clamped at the edges."""
        q = np.asarray(horizontal, dtype=np.float64).reshape(-1, self.dim - 1)
        if self.dim == 2:
            return self.base + np.interp(q[:, 0], self.xs, self.heights)
        h = self.heights
        ny, nx = h.shape
        u = np.clip((q[:, 0] - self.origin[0]) / self.cell[0], 0.0, nx - 1)
        v = np.clip((q[:, 1] - self.origin[1]) / self.cell[1], 0.0, ny - 1)
        i = np.minimum(np.floor(u).astype(np.int64), nx - 2)
        j = np.minimum(np.floor(v).astype(np.int64), ny - 2)
        fu = u - i
        fv = v - j
        z = (
            h[j, i] * (1 - fu) * (1 - fv)
            + h[j, i + 1] * fu * (1 - fv)
            + h[j + 1, i] * (1 - fu) * fv
            + h[j + 1, i + 1] * fu * fv
        )
        return self.base + z

    def _parts(self, points):
        p = as_points(points, self.dim)
        hor = p[:, :-1]
        vertical = p[:, -1] - self.surface(hor)
        hsd = _box_sd(hor, self.hlo, self.hhi)
        return p, vertical, hsd

    def signed_distance(self, points):
        p, vertical, hsd = self._parts(points)
        return np.maximum(np.maximum(vertical, self.bottom - p[:, -1]), hsd)

    def band_distance(self, points):
        _, vertical, hsd = self._parts(points)
        return np.where(hsd <= 0.0, vertical, np.inf)

    def normal_distance(self, points):
        _, vertical, _ = self._parts(points)
        return vertical

    def bounds(self):
        top = self.base + max(0.0, float(self.heights.max()))
        return np.append(self.hlo, self.bottom), np.append(self.hhi, top)


class Union(Shape):
    """All of ``shapes`` together: ``sd = min_i sd_i`` (exact outside, a bound inside)."""

    def __init__(self, shapes: list[Shape]):
        if not shapes:
            raise GeometryError("union: needs at least one shape")
        self.shapes = list(shapes)
        self.dim = self.shapes[0].dim
        if any(s.dim != self.dim for s in self.shapes):
            raise GeometryError("union: all shapes must have the same dimension")

    def signed_distance(self, points):
        return np.min([s.signed_distance(points) for s in self.shapes], axis=0)

    def band_distance(self, points):
        return np.min([s.band_distance(points) for s in self.shapes], axis=0)

    def normal_distance(self, points):
        return np.min([s.normal_distance(points) for s in self.shapes], axis=0)

    def bounds(self):
        b = [s.bounds() for s in self.shapes]
        return np.min([lo for lo, _ in b], axis=0), np.max([hi for _, hi in b], axis=0)


class Difference(Shape):
    """The first shape minus the rest: ``sd = max(sd_0, -sd_1, -sd_2, ...)``."""

    def __init__(self, shapes: list[Shape]):
        if not shapes:
            raise GeometryError("difference: needs at least one shape")
        self.shapes = list(shapes)
        self.dim = self.shapes[0].dim
        if any(s.dim != self.dim for s in self.shapes):
            raise GeometryError("difference: all shapes must have the same dimension")

    def _combine(self, values):
        out = values[0]
        for v in values[1:]:
            out = np.maximum(out, -v)
        return out

    def signed_distance(self, points):
        return self._combine([s.signed_distance(points) for s in self.shapes])

    def band_distance(self, points):
        return self._combine([s.band_distance(points) for s in self.shapes])

    def normal_distance(self, points):
        return self._combine([s.normal_distance(points) for s in self.shapes])

    def bounds(self):
        return self.shapes[0].bounds()


# --- building shapes from case models -------------------------------------------------


def model_value(model: Any, name: str, default: Any = None) -> Any:
    """The field ``name`` of a shape's case model or of a plain dict."""
    if isinstance(model, dict):
        return model.get(name, default)
    return getattr(model, name, default)


def _vector(model: Any, name: str, dim: int, kind: str) -> np.ndarray:
    value = model_value(model, name)
    if value is None:
        raise GeometryError(f"{kind}: missing {name!r}")
    v = np.asarray(value, dtype=np.float64).reshape(-1)
    if v.size != dim:
        raise GeometryError(f"{kind}: {name} has {v.size} components, expected {dim}")
    return v


def resolve_path(base_dir: Path, file: Any) -> Path:
    """A geometry file's path, relative ones taken from ``base_dir`` (the case's folder)."""
    p = Path(str(file))
    return p if p.is_absolute() else Path(base_dir) / p


def _read_table(path: Path) -> np.ndarray:
    """Numbers from a CSV (commas or whitespace; leading non-numeric lines skipped)."""
    rows = []
    for line in path.read_text().splitlines():
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = [f for f in text.replace(",", " ").replace(";", " ").split() if f]
        try:
            rows.append([float(f) for f in fields])
        except ValueError:
            if rows:
                raise GeometryError(f"{path}: not a number in line {line!r}") from None
            continue  # a header line
    if not rows:
        raise GeometryError(f"{path}: no numbers found")
    if len({len(r) for r in rows}) != 1:
        raise GeometryError(f"{path}: rows have different numbers of columns")
    return np.array(rows, dtype=np.float64)


def load_heightmap(model: Any, dim: int, base_dir: Path) -> HeightMap:
    """Build a `HeightMap` from a model with ``file``, ``origin`` and ``cell``.

    ``origin`` has ``dim - 1`` components (the grid's lower corner in the horizontal
    axes) or ``dim`` (the last is the base elevation added to the heights).
    A 2D CSV with two columns is a profile ``x, height`` (x relative to the origin);
    otherwise a single row or column of heights at nodes ``cell`` apart. In 3D the file
    is a grid whose rows are lines of constant y (row 0 at the origin's y).
    """
    file = model_value(model, "file")
    if file is None:
        raise GeometryError("heightmap: missing 'file'")
    path = resolve_path(base_dir, file)
    if not path.is_file():
        raise GeometryError(f"{file}: file not found (looked in {path.parent})")
    try:
        data = np.load(path) if path.suffix.lower() == ".npy" else _read_table(path)
    except (OSError, ValueError) as exc:
        raise GeometryError(f"{file}: cannot read heightmap: {exc}") from None
    origin = model_value(model, "origin")
    o = np.zeros(dim) if origin is None else np.asarray(origin, dtype=np.float64).reshape(-1)
    if o.size not in (dim - 1, dim):
        raise GeometryError(f"heightmap: origin has {o.size} components, expected {dim}")
    base = float(o[dim - 1]) if o.size == dim else 0.0
    cell = model_value(model, "cell")
    data = np.asarray(data, dtype=np.float64)
    try:
        if dim == 2 and data.ndim == 2 and data.shape[1] == 2 and path.suffix.lower() != ".npy":
            return HeightMap(2, data[:, 1], o[:1], xs=data[:, 0], base=base)
        if cell is None:
            raise GeometryError("heightmap: missing 'cell' (grid spacing)")
        if dim == 2:
            if data.ndim == 2 and min(data.shape) != 1:
                raise GeometryError(
                    f"{file}: a 2D heightmap is a profile (x, height) or one row of heights"
                )
            return HeightMap(2, data.reshape(-1), o[:1], cell=cell, base=base)
        return HeightMap(3, data, o[:2], cell=cell, base=base)
    except GeometryError as exc:
        msg = str(exc)
        raise GeometryError(msg if msg.startswith(str(file)) else f"{file}: {msg}") from None


def build_shape(model: Any, dim: int, base_dir: Path | str = ".") -> Shape:
    """Turn a case shape model into a `Shape`; files resolve against ``base_dir``.

    Raises `GeometryError` with a message naming the problem (and file, if any).
    """
    base_dir = Path(base_dir)
    kind = model_value(model, "type")
    if kind == "box":
        return Box(_vector(model, "min", dim, "box"), _vector(model, "max", dim, "box"))
    if kind == "sphere":
        return Sphere(_vector(model, "center", dim, "sphere"), float(model_value(model, "radius")))
    if kind == "cylinder":
        if dim != 3:
            raise GeometryError("cylinder: only in 3D (use a box in 2D)")
        return Cylinder(
            _vector(model, "center", 3, "cylinder"),
            _vector(model, "axis", 3, "cylinder"),
            float(model_value(model, "radius")),
            float(model_value(model, "length")),
        )
    if kind == "polygon":
        if dim != 2:
            raise GeometryError("polygon: only in 2D (use a mesh in 3D)")
        pts = np.asarray(model_value(model, "points"), dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2:
            raise GeometryError("polygon: points must be a list of [x, y] pairs")
        return Polygon(pts)
    if kind == "mesh":
        from sphcli.geometry.mesh import load_mesh_shape

        return load_mesh_shape(model, dim, base_dir)
    if kind == "heightmap":
        return load_heightmap(model, dim, base_dir)
    if kind in ("union", "difference"):
        children = model_value(model, "shapes") or []
        shapes = [build_shape(m, dim, base_dir) for m in children]
        return Union(shapes) if kind == "union" else Difference(shapes)
    raise GeometryError(f"unknown shape type {kind!r}")
