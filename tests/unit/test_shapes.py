"""Shapes: analytic signed distances, polygons, heightmaps, CSG, and mesh shapes."""

from pathlib import Path
from types import SimpleNamespace as NS

import meshio
import numpy as np
import pytest
from matplotlib.path import Path as MplPath

from sphcli.geometry.mesh import TriangleMesh, rotation_matrix
from sphcli.geometry.shapes import (
    Box,
    Cylinder,
    Difference,
    GeometryError,
    HeightMap,
    Polygon,
    Sphere,
    Union,
    build_shape,
)

DATA = Path(__file__).resolve().parents[1] / "data" / "geometry"
RNG = np.random.default_rng(12345)


# --- analytic shapes -------------------------------------------------------------------


def test_box_signed_distance_exact():
    b = Box([0.0, 0.0, 0.0], [1.0, 2.0, 3.0])
    p = np.array([[0.5, 1.0, 1.5], [0.1, 1.0, 1.5], [2.0, 1.0, 1.5], [2.0, 3.0, 1.5]])
    np.testing.assert_allclose(b.signed_distance(p), [-0.5, -0.1, 1.0, np.sqrt(2.0)])
    assert b.volume() == pytest.approx(6.0)
    assert b.contains(p).tolist() == [True, True, False, False]
    assert b.face_names() == ["-x", "+x", "-y", "+y", "-z", "+z"]


def test_sphere_and_circle():
    s = Sphere([1.0, 2.0], 0.5)
    np.testing.assert_allclose(s.signed_distance([[1.0, 2.0], [2.0, 2.0]]), [-0.5, 0.5])
    assert s.volume() == pytest.approx(np.pi * 0.25)
    assert Sphere([0, 0, 0], 2.0).volume() == pytest.approx(4 / 3 * np.pi * 8)
    lo, hi = s.bounds()
    np.testing.assert_allclose(lo, [0.5, 1.5])
    np.testing.assert_allclose(hi, [1.5, 2.5])


def test_cylinder_distance_and_bounds():
    c = Cylinder([0.0, 0.0, 0.0], [0.0, 0.0, 2.0], radius=1.0, length=2.0)
    p = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.9], [3.0, 0.0, 0.0], [0, 0, 3.0], [4.0, 0, 5.0]])
    np.testing.assert_allclose(c.signed_distance(p), [-1.0, -0.1, 2.0, 2.0, 5.0])
    assert c.volume() == pytest.approx(2 * np.pi)
    # a tilted cylinder: the bounding box encloses random inside points tightly
    t = Cylinder([1.0, 2.0, 3.0], [1.0, 1.0, 0.5], radius=0.3, length=2.0)
    lo, hi = t.bounds()
    pts = lo + RNG.random((200_000, 3)) * (hi - lo)
    inside = pts[t.contains(pts)]
    assert inside.shape[0] > 0
    np.testing.assert_allclose(inside.min(axis=0), lo, atol=0.03)
    np.testing.assert_allclose(inside.max(axis=0), hi, atol=0.03)
    # rotating the problem: distance to the axis segment is rotation-invariant
    vol = np.prod(hi - lo) * inside.shape[0] / pts.shape[0]
    assert vol == pytest.approx(t.volume(), rel=0.02)


def test_polygon_nonconvex_against_matplotlib():
    pts = np.array([[0, 0], [4, 0], [4, 3], [2, 1], [1, 3], [0, 3], [0.5, 1.5]], dtype=float)
    poly = Polygon(pts)
    q = RNG.uniform(-0.5, 4.5, size=(5000, 2))
    ref = MplPath(pts).contains_points(q)
    assert np.array_equal(poly.contains(q), ref)
    x, y = pts[:, 0], pts[:, 1]
    area = 0.5 * abs(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    assert poly.volume() == pytest.approx(area)


def test_polygon_distance_exact_for_square():
    sq = Polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
    q = RNG.uniform(-1.0, 2.0, size=(3000, 2))
    np.testing.assert_allclose(sq.signed_distance(q), Box([0, 0], [1, 1]).signed_distance(q))


def test_polygon_with_hole():
    outer = [[0, 0], [3, 0], [3, 3], [0, 3]]
    inner = [[1, 1], [2, 1], [2, 2], [1, 2]]
    p = Polygon(loops=[outer, inner])
    assert p.contains([[0.5, 0.5], [1.5, 1.5]]).tolist() == [True, False]
    assert p.volume() == pytest.approx(8.0)


def test_union_and_difference():
    a = Box([0, 0], [2, 1])
    b = Box([1, 0], [2, 3])
    u = Union([a, b])
    d = Difference([a, b])
    q = np.array([[0.5, 0.5], [1.5, 2.0], [1.5, 0.5], [3.0, 3.0]])
    assert u.contains(q).tolist() == [True, True, True, False]
    assert d.contains(q).tolist() == [True, False, False, False]
    np.testing.assert_allclose(u.bounds()[1], [2, 3])
    np.testing.assert_allclose(d.signed_distance([[0.5, 0.5]]), [-0.5])


def test_build_shape_dispatch_and_errors(tmp_path):
    union = NS(
        type="union",
        shapes=[NS(type="box", min=[0, 0], max=[1, 1]), NS(type="sphere", center=[2, 0], radius=1)],
    )
    s = build_shape(union, 2, tmp_path)
    assert isinstance(s, Union) and s.dim == 2
    assert isinstance(build_shape({"type": "box", "min": [0, 0], "max": [1, 1]}, 2, "."), Box)
    with pytest.raises(GeometryError, match="3 components, expected 2"):
        build_shape(NS(type="box", min=[0, 0, 0], max=[1, 1, 1]), 2, tmp_path)
    with pytest.raises(GeometryError, match="only in 3D"):
        build_shape(NS(type="cylinder", center=[0, 0], axis=[1, 0], radius=1, length=1), 2, ".")
    with pytest.raises(GeometryError, match="nothere.stl: file not found"):
        build_shape(NS(type="mesh", file="nothere.stl"), 3, tmp_path)
    with pytest.raises(GeometryError, match="unknown shape type"):
        build_shape(NS(type="blob"), 2, tmp_path)


def test_analytic_shapes_vectorised_on_many_points():
    pts = RNG.random((1_000_000, 3))
    for s in (
        Box([0.2] * 3, [0.8] * 3),
        Sphere([0.5] * 3, 0.4),
        Cylinder([0.5] * 3, [0, 0, 1], 0.3, 0.6),
    ):
        sd = s.signed_distance(pts)
        assert sd.shape == (1_000_000,)
        assert np.all(np.isfinite(sd))


# --- heightmaps ------------------------------------------------------------------------


def test_heightmap_2d_profile_csv(tmp_path):
    (tmp_path / "profile.csv").write_text("x,height\n0,0.1\n1,0.3\n2,0.3\n")
    hm = build_shape(
        NS(type="heightmap", file="profile.csv", origin=[0.0, 0.0], cell=None), 2, tmp_path
    )
    assert isinstance(hm, HeightMap)
    q = np.array([[0.5, 0.19], [0.5, 0.21], [1.5, 0.05], [1.5, 0.35], [2.5, 0.1]])
    assert hm.contains(q).tolist() == [True, False, True, False, False]
    np.testing.assert_allclose(hm.signed_distance([[0.5, 0.1], [1.5, 0.4]]), [-0.1, 0.1])
    lo, hi = hm.bounds()
    np.testing.assert_allclose(lo, [0.0, 0.0])
    np.testing.assert_allclose(hi, [2.0, 0.3])


def test_heightmap_3d_grid_bilinear_npy(tmp_path):
    # a plane z = 0.1 x + 0.2 y + 1 is reproduced exactly by bilinear interpolation
    cell = 0.5
    xs = np.arange(5) * cell
    ys = np.arange(4) * cell
    grid = 0.1 * xs[None, :] + 0.2 * ys[:, None] + 1.0  # rows are lines of constant y
    np.save(tmp_path / "terrain.npy", grid)
    hm = build_shape(
        NS(type="heightmap", file="terrain.npy", origin=[10.0, 20.0, -1.0], cell=cell), 3, tmp_path
    )
    h = RNG.uniform([10.0, 20.0], [12.0, 21.5], size=(500, 2))
    z_surface = 0.1 * (h[:, 0] - 10) + 0.2 * (h[:, 1] - 20) + 1.0 - 1.0
    np.testing.assert_allclose(hm.surface(h), z_surface, atol=1e-12)
    dz = RNG.uniform(-0.5, 0.5, size=500)
    p = np.column_stack([h, z_surface + dz])
    sd = hm.signed_distance(p)
    np.testing.assert_allclose(sd[dz > 0], dz[dz > 0], atol=1e-12)  # vertical distance
    assert np.all(sd >= dz - 1e-12)
    assert np.array_equal(hm.contains(p), dz < 0)
    np.testing.assert_allclose(hm.normal_distance(p), dz, atol=1e-12)
    assert not hm.contains([[9.0, 20.5, -0.5]])[0]  # outside the grid's horizontal extent


def test_heightmap_csv_grid_3d(tmp_path):
    (tmp_path / "g.csv").write_text("1,1,1\n2,2,2\n")
    hm = build_shape(
        NS(type="heightmap", file="g.csv", origin=[0.0, 0.0], cell=[1.0, 2.0]), 3, tmp_path
    )
    np.testing.assert_allclose(hm.surface([[0.5, 1.0], [2.0, 2.0]]), [1.5, 2.0])


# --- meshes ----------------------------------------------------------------------------


def voxel_surface(cells):
    """Closed triangle surface of a union of unit cubes (face-connected, no edge-only
    contacts): every cube face not shared with another cube, as two triangles."""
    cells = {tuple(c) for c in cells}
    verts: dict[tuple, int] = {}
    tris = []

    def vid(p):
        return verts.setdefault(tuple(p), len(verts))

    for c in cells:
        for axis in range(3):
            for side in (0, 1):
                n = list(c)
                n[axis] += 1 if side else -1
                if tuple(n) in cells:
                    continue
                b, d = (axis + 1) % 3, (axis + 2) % 3
                corners = []
                for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    p = list(c)
                    p[axis] += side
                    p[b] += u
                    p[d] += v
                    corners.append(vid(p))
                if not side:
                    corners = corners[::-1]
                tris += [[corners[0], corners[1], corners[2]], [corners[0], corners[2], corners[3]]]
    pts = np.array(sorted(verts, key=verts.get), dtype=float)
    return pts, np.array(tris)


def ray_inside(points, tri, directions):
    """Independent inside test: Moller-Trumbore ray casting, majority over directions."""
    votes = np.zeros(len(points), dtype=int)
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    e1, e2 = b - a, c - a
    for d in directions:
        h = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, h)
        ok = np.abs(det) > 1e-14
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = points[:, None, :] - a[None]
        u = np.einsum("ntj,tj->nt", s, h) * inv
        q = np.cross(s, e1[None])
        v = np.einsum("j,ntj->nt", d, q) * inv
        t = np.einsum("tj,ntj->nt", e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        votes += hit.sum(axis=1) % 2
    return votes * 2 > len(directions)


def write_mesh(path, pts, tris):
    binary = {"binary": True} if str(path).endswith(".stl") else {}
    meshio.write_points_cells(str(path), pts, [("triangle", tris)], **binary)
    return path


def random_directions(k):
    d = RNG.normal(size=(k, 3))
    return d / np.linalg.norm(d, axis=1)[:, None]


def test_cube_stl_distance_matches_box(tmp_path):
    pts, tris = voxel_surface([(0, 0, 0)])
    write_mesh(tmp_path / "cube.stl", pts * 2.0, tris)
    m = build_shape(NS(type="mesh", file="cube.stl"), 3, tmp_path)
    assert isinstance(m, TriangleMesh)
    assert m.volume() == pytest.approx(8.0)
    q = RNG.uniform(-1.0, 3.0, size=(3000, 3))
    ref = Box([0, 0, 0], [2, 2, 2]).signed_distance(q)
    np.testing.assert_allclose(m.signed_distance(q), ref, atol=1e-12)


@pytest.mark.parametrize(
    "cells",
    [
        [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (0, 2, 0)],  # L-shaped prism
        [(i, j, 0) for i in range(3) for j in range(3) if (i, j) != (1, 1)],  # square ring
    ],
    ids=["L-prism", "ring"],
)
def test_nonconvex_mesh_contains_vs_ray_casting(tmp_path, cells):
    pts, tris = voxel_surface(cells)
    flip = RNG.random(len(tris)) < 0.3  # inconsistent orientation must be repaired
    tris[flip] = tris[flip][:, ::-1]
    write_mesh(tmp_path / "shape.obj", pts, tris)
    m = build_shape(NS(type="mesh", file="shape.obj"), 3, tmp_path)
    assert m.volume() == pytest.approx(len(cells))
    q = RNG.uniform(-0.5, 3.5, size=(2500, 3))
    q[:, 2] = RNG.uniform(-0.5, 1.5, size=2500)
    ref = ray_inside(q, pts[tris], random_directions(5))
    assert np.array_equal(m.contains(q), ref)
    # distance: compare with the union of the unit-cube boxes (exact outside)
    sd_union = Union([Box(c, np.add(c, 1.0)) for c in cells]).signed_distance(q)
    out = ~ref
    np.testing.assert_allclose(m.signed_distance(q)[out], sd_union[out], atol=1e-12)


def test_open_mesh_is_an_error(tmp_path):
    pts, tris = voxel_surface([(0, 0, 0)])
    write_mesh(tmp_path / "open.stl", pts, tris[:-2])
    with pytest.raises(GeometryError, match=r"open.stl: mesh is not closed: 4 open edges"):
        build_shape(NS(type="mesh", file="open.stl"), 3, tmp_path)


def test_msh_and_transform(tmp_path):
    pts, tris = voxel_surface([(0, 0, 0)])
    meshio.write_points_cells(
        str(tmp_path / "c.msh"), pts, [("triangle", tris)], file_format="gmsh22"
    )
    model = NS(
        type="mesh",
        file="c.msh",
        scale=[1.0, 2.0, 3.0],
        rotate=[90.0, 0.0, 0.0],
        translate=[1, 1, 1],
    )
    m = build_shape(model, 3, tmp_path)
    lo, hi = m.bounds()
    # scale -> [0,1]x[0,2]x[0,3]; 90 deg about x: (y, z) -> (-z, y); then translate
    np.testing.assert_allclose(lo, [1.0, -2.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(hi, [2.0, 1.0, 3.0], atol=1e-12)
    assert m.volume() == pytest.approx(6.0)


def test_rotation_order_x_then_y_then_z():
    r = rotation_matrix([90.0, 90.0, 0.0])
    # x-rotation first takes +y to +z; the y-rotation then takes +z to +x
    np.testing.assert_allclose(r @ [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], atol=1e-12)


def test_geo_via_gmsh_cube():
    m = build_shape(NS(type="mesh", file="cube.geo"), 3, DATA)
    assert m.volume() == pytest.approx(1.0)
    q = RNG.uniform(-0.5, 1.5, size=(1000, 3))
    np.testing.assert_allclose(
        m.signed_distance(q), Box([0] * 3, [1] * 3).signed_distance(q), atol=1e-9
    )


def test_geo_via_gmsh_disc_2d():
    d = build_shape(NS(type="mesh", file="disc.geo", translate=[1.0, 0.0]), 2, DATA)
    assert isinstance(d, Polygon)
    assert d.volume() == pytest.approx(np.pi, rel=2e-3)
    assert d.contains([[1.0, 0.0], [2.5, 0.0]]).tolist() == [True, False]


def test_2d_mesh_from_line_cells(tmp_path):
    sq = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    lines = np.array([[0, 1], [2, 1], [2, 3], [3, 0]])  # one segment reversed
    meshio.write_points_cells(str(tmp_path / "sq.vtk"), sq, [("line", lines)])
    p = build_shape(NS(type="mesh", file="sq.vtk", scale=2.0), 2, tmp_path)
    assert p.volume() == pytest.approx(4.0)
    r = build_shape(NS(type="mesh", file="sq.vtk", scale=2.0, rotate=[0, 0, 90]), 2, tmp_path)
    np.testing.assert_allclose(r.bounds()[0], [-2.0, 0.0], atol=1e-12)
    with pytest.raises(GeometryError, match="not closed: 2 open ends"):
        meshio.write_points_cells(str(tmp_path / "open.vtk"), sq, [("line", lines[:3])])
        build_shape(NS(type="mesh", file="open.vtk"), 2, tmp_path)
