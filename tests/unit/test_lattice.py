"""Lattice: exact point positions, fills, wall bands with normals, removal near walls."""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from sphcli.geometry.lattice import fill_points, lattice_points, remove_close, wall_band
from sphcli.geometry.mesh import TriangleMesh
from sphcli.geometry.shapes import Box, Difference, GeometryError, Sphere, Union, build_shape


def as_set(points, spacing, origin):
    """Lattice points -> set of integer index tuples k (points = origin + (k + 1/2) s)."""
    k = (np.asarray(points) - np.asarray(origin)) / spacing - 0.5
    assert np.allclose(k, np.round(k), atol=1e-9)
    return {tuple(r) for r in np.round(k).astype(int).tolist()}


def test_lattice_points_exact_positions():
    p = lattice_points([0.0, 0.0], [0.3, 0.2], 0.1, origin=[0.0, 0.0])
    assert p.shape == (6, 2)
    np.testing.assert_allclose(np.unique(p[:, 0]), [0.05, 0.15, 0.25])
    np.testing.assert_allclose(np.unique(p[:, 1]), [0.05, 0.15])
    # points on the bounds are included; a domain origin shifts nothing for aligned boxes
    q = lattice_points([0.05, 0.05], [0.25, 0.05], 0.1, origin=[0.0, 0.0])
    assert q.shape == (3, 2)
    assert lattice_points([0.0], [0.01], 0.1, origin=[0.0]).shape == (0, 1)


def test_box_fill_count_and_positions():
    dx = 0.01
    origin = np.array([-0.05, -0.05, -0.05])
    f = fill_points(Box([0.0, 0.0, 0.0], [0.1, 0.2, 0.05]), dx, origin)
    assert f.shape == (10 * 20 * 5, 3)
    np.testing.assert_allclose(f.min(axis=0), [0.005, 0.005, 0.005], atol=1e-12)
    np.testing.assert_allclose(f.max(axis=0), [0.095, 0.195, 0.045], atol=1e-12)
    assert len(as_set(f, dx, origin)) == f.shape[0]


def test_fill_of_many_slabs_is_the_whole_lattice_filtered_in_order():
    # 400 x 400 lattice points in the disc's bounding box, processed in several slabs:
    # the same points, bit for bit and in the same order, as the whole lattice filtered
    dx = 0.001
    disc = Sphere([0.25, 0.25], 0.2)
    k = np.stack(np.meshgrid(np.arange(50, 450), np.arange(50, 450), indexing="ij"), axis=-1)
    lattice = (k.reshape(-1, 2) + 0.5) * dx
    np.testing.assert_array_equal(
        fill_points(disc, dx, [0.0, 0.0]), lattice[disc.contains(lattice)]
    )


def test_tank_band_open_top():
    dx, layers = 0.01, 3
    origin = [-0.05, -0.05]
    tank = build_shape(NS(type="box", min=[0.0, 0.0], max=[0.6, 0.35]), 2, ".")
    p, n = wall_band(tank, dx, origin, layers, open_faces=["+y"])
    # bottom: 3 rows, x from -0.025 to 0.625 (66 points); sides: 3 columns, y up to 0.345
    bottom = 3 * 66
    sides = 2 * 3 * 35
    assert p.shape == (bottom + sides, 2)
    assert n.shape == p.shape
    assert p[:, 1].max() < 0.35
    assert len(as_set(p, dx, origin)) == p.shape[0]
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0)
    below = (p[:, 1] < 0) & (p[:, 0] > 0) & (p[:, 0] < 0.6)
    left = (p[:, 0] < 0) & (p[:, 1] > 0)
    right = (p[:, 0] > 0.6) & (p[:, 1] > 0)
    np.testing.assert_allclose(n[below], np.tile([0.0, 1.0], (below.sum(), 1)), atol=1e-9)
    np.testing.assert_allclose(n[left], np.tile([1.0, 0.0], (left.sum(), 1)), atol=1e-9)
    np.testing.assert_allclose(n[right], np.tile([-1.0, 0.0], (right.sum(), 1)), atol=1e-9)
    corner = (p[:, 0] < 0) & (p[:, 1] < 0)
    assert corner.sum() == 9
    # behind a corner the normal points at the corner of the tank
    to_corner = -p[corner] / np.linalg.norm(p[corner], axis=1)[:, None]
    np.testing.assert_allclose(n[corner], to_corner, atol=1e-6)
    # the nearest fluid particles sit exactly one spacing from the wall layer
    fluid = fill_points(tank, dx, origin)
    assert remove_close(fluid, p, 0.5 * dx).all()
    assert not remove_close(fluid, p, dx * (1 + 1e-9)).all()


def test_closed_box_band_3d_count():
    dx = 0.1
    b = Box([0, 0, 0], [1, 1, 1])
    p, _ = wall_band(b, dx, [0, 0, 0], layers=2)
    assert p.shape[0] == 14**3 - 10**3


def test_open_faces_errors():
    with pytest.raises(GeometryError, match="box only"):
        wall_band(Sphere([0, 0], 1.0), 0.1, [0, 0], 2, open_faces=["+y"])
    with pytest.raises(GeometryError, match="unknown face"):
        wall_band(Box([0, 0], [1, 1]), 0.1, [0, 0], 2, open_faces=["+z"])


def test_circle_fill_area():
    r, dx = 1.0, 0.05  # r / dx = 20
    f = fill_points(Sphere([0.3, -0.2], r), dx, origin=[-2.0, -2.0])
    assert f.shape[0] * dx**2 == pytest.approx(np.pi * r**2, rel=0.01)


def test_sphere_obstacle_shell():
    r, dx, layers = 0.5, 0.05, 2
    s = Sphere([0.0, 0.0, 0.0], r)
    p, n = wall_band(s, dx, [-1.0, -1.0, -1.0], layers, fluid_side="outside")
    rad = np.linalg.norm(p, axis=1)
    assert p.shape[0] > 0
    assert np.all(rad < r) and np.all(rad >= r - layers * dx - 1e-9)
    np.testing.assert_allclose(n, p / rad[:, None], atol=1e-6)  # outward, into the fluid


def test_union_and_difference_of_boxes():
    dx, origin = 0.1, [0.0, 0.0]
    u = Union([Box([0, 0], [1, 0.5]), Box([0, 0], [0.5, 1])])  # an L
    assert fill_points(u, dx, origin).shape[0] == 50 + 25
    d = Difference([Box([0, 0], [1, 1]), Box([0.5, 0.5], [1, 1])])  # the same L
    assert as_set(fill_points(d, dx, origin), dx, origin) == as_set(
        fill_points(u, dx, origin), dx, origin
    )
    p, n = wall_band(d, dx, origin, layers=1)
    # the re-entrant corner region: band points inside the removed square
    notch = (p[:, 0] > 0.5) & (p[:, 1] > 0.5)
    assert notch.sum() > 0
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0)


def test_mesh_band_and_fill_match_box():
    # a cube as 12 triangles; the fill and the band must match the analytic box
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    tris = np.array([t for a, b, c, d in quads for t in ([a, b, c], [a, c, d])])
    m = TriangleMesh(v, tris)
    box = Box([0, 0, 0], [1, 1, 1])
    dx, origin = 0.125, [-0.5, -0.5, -0.5]
    assert as_set(fill_points(m, dx, origin), dx, origin) == as_set(
        fill_points(box, dx, origin), dx, origin
    )
    pm, nm = wall_band(m, dx, origin, layers=2)
    # Euclidean band of the mesh vs the box's Euclidean signed distance
    sd = box.signed_distance(pm)
    assert np.all((sd > 0) & (sd <= 2 * dx + 1e-6 * dx))
    faces = (np.sum((pm < 0) | (pm > 1), axis=1) == 1) & (np.abs(sd - 0.0625) < 1e-12)
    assert faces.sum() == 6 * 64
    # normals on face points are the inward axis directions
    assert np.allclose(np.abs(nm[faces]).max(axis=1), 1.0)


def test_remove_close():
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    others = np.array([[0.0, 0.4], [2.0, 0.6]])
    assert remove_close(pts, others, 0.5).tolist() == [False, True, True]
    assert remove_close(pts, np.empty((0, 2)), 0.5).all()


def test_heightmap_terrain_band(tmp_path):
    # sloping terrain y = 0.1 + 0.2 x on [0, 1], fluid above it
    x = np.linspace(0.0, 1.0, 11)
    np.savetxt(tmp_path / "terrain.csv", np.column_stack([x, 0.1 + 0.2 * x]), delimiter=",")
    hm = build_shape(NS(type="heightmap", file="terrain.csv", origin=[0.0, 0.0]), 2, tmp_path)
    dx, origin, layers = 0.02, [-0.2, -0.2], 2
    p, n = wall_band(hm, dx, origin, layers, fluid_side="outside")
    grid = lattice_points([0.0, -0.2], [1.0, 0.5], dx, origin)
    depth = (0.1 + 0.2 * grid[:, 0]) - grid[:, 1]
    expected = grid[(depth > 0) & (depth <= layers * dx + 1e-9)]
    assert as_set(p, dx, origin) == as_set(expected, dx, origin)
    np.testing.assert_allclose(n, np.tile([-0.2, 1.0] / np.hypot(0.2, 1.0), (len(n), 1)), atol=1e-6)
