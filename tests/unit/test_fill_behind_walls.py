"""Fills leave out lattice points behind a wall's surface, not only the wall band."""

import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.case.loader import CaseError
from sphcli.geometry.lattice import behind_wall, behind_walls, fill_points
from sphcli.geometry.shapes import Box, GeometryError, Sphere
from sphcli.setup import build_config, build_state

DX = 0.01  # kernel support 2 h = 2.6 DX: 3 wall layers


def box(lo, hi):
    return {"type": "box", "min": list(lo), "max": list(hi)}


def fluid(shape, name="water"):
    return {"name": name, "role": "fluid", "material": "w", "shape": shape}


def wall(shape, name="tank", **extra):
    return {"name": name, "role": "wall", "shape": shape, **extra}


def state(bodies, tmp_path=None, dim=2):
    data = {
        "name": "fill",
        "dimensions": dim,
        "domain": {"min": [-0.2] * dim, "max": [0.6] * dim},
        "particles": {"spacing": DX},
        "materials": {"w": {"type": "fluid", "density": 1e3, "viscosity": 0.0, "sound_speed": 20}},
        "bodies": bodies,
        "gravity": [0.0] * dim,
        "time": {"end": 0.01},
        "output": {"interval": 0.01},
    }
    case = case_from_dict(data, base_dir=tmp_path)
    return build_state(case, build_config(case))


def n_lattice(lo, hi):
    """Lattice points (k + 1/2) DX in the box [lo, hi] (faces on multiples of DX)."""
    return int(np.prod(np.round((np.asarray(hi) - np.asarray(lo)) / DX)))


def test_fluid_through_the_side_of_a_closed_tank_loses_the_outside_points():
    # the fluid reaches 0.2 m beyond the tank's +x side, well past its 3 wall layers
    s = state([fluid(box([0.0, 0.0], [0.5, 0.2])), wall(box([0.0, 0.0], [0.3, 0.4]))])
    x = s.fluid["x"]
    assert len(x) == n_lattice([0.0, 0.0], [0.3, 0.2])
    assert x[:, 0].max() < 0.3


def test_fluid_above_an_open_top_tank_is_kept():
    # a column above an open-top tank, also reaching out diagonally over its +x side
    tank = wall(box([0.0, 0.0], [0.3, 0.2]), open_faces=["+y"])
    s = state(
        [fluid(box([0.0, 0.0], [0.3, 0.1])), fluid(box([0.1, 0.3], [0.5, 0.4]), "drop"), tank]
    )
    x, body = s.fluid["x"], s.fluid["body"]
    assert (body == 0).sum() == n_lattice([0.0, 0.0], [0.3, 0.1])
    assert (body == 1).sum() == n_lattice([0.1, 0.3], [0.5, 0.4])
    assert x[body == 1, 0].max() > 0.45


def test_fluid_beside_a_closed_side_below_an_open_top_is_behind():
    # beyond the closed +x side only (below the open top's plane): behind the wall
    tank = wall(box([0.0, 0.0], [0.3, 0.3]), open_faces=["+y"])
    s = state([fluid(box([0.0, 0.0], [0.5, 0.2])), tank])
    assert len(s.fluid) == n_lattice([0.0, 0.0], [0.3, 0.2])


def test_fluid_under_a_heightmap_terrain_is_left_out(tmp_path):
    # a lake box reaching 0.2 m under flat ground at y = 0.1 (the solid from y = -0.2)
    np.savetxt(tmp_path / "ground.csv", np.full((1, 5), 0.3), delimiter=",")
    terrain = {"type": "heightmap", "file": "ground.csv", "origin": [0.0, -0.2], "cell": 0.1}
    s = state(
        [fluid(box([0.0, -0.1], [0.4, 0.2])), wall(terrain, "ground", fluid_side="outside")],
        tmp_path,
    )
    x = s.fluid["x"]
    assert len(x) == n_lattice([0.0, -0.1], [0.4, 0.2]) - n_lattice([0.0, -0.1], [0.4, -0.1 + 0.2])
    assert x[:, 1].min() > -0.1 + 0.2


def test_fluid_around_a_sphere_obstacle_loses_the_points_inside():
    # radius 0.1 m: deeper inside than the 3 wall layers
    ball = {"type": "sphere", "center": [0.2, 0.2], "radius": 0.1}
    s = state([fluid(box([0.0, 0.0], [0.4, 0.4])), wall(ball, "ball", fluid_side="outside")])
    x = s.fluid["x"]
    assert len(x) == n_lattice([0.0, 0.0], [0.4, 0.4]) - len(
        fill_points(Sphere([0.2, 0.2], 0.1), DX, [0.0, 0.0])
    )
    assert np.hypot(x[:, 0] - 0.2, x[:, 1] - 0.2).min() > 0.1


def test_fluid_body_fully_behind_a_wall_is_a_case_error():
    tank = wall(box([0.0, 0.0], [0.2, 0.2]))
    with pytest.raises(CaseError, match="lies behind a wall"):
        state([fluid(box([0.0, 0.0], [0.1, 0.1])), fluid(box([0.3, 0.0], [0.5, 0.1]), "out"), tank])


def test_fluid_in_a_second_tank_is_not_behind_the_first():
    # two closed tanks side by side: each holds its own fluid
    left, right = (
        wall(box([0.0, 0.0], [0.2, 0.2]), "left"),
        wall(box([0.3, 0.0], [0.5, 0.2]), "right"),
    )
    s = state([fluid(box([0.0, 0.0], [0.5, 0.1])), left, right])
    assert len(s.fluid) == 2 * n_lattice([0.0, 0.0], [0.2, 0.1])


def test_behind_wall_rules():
    tank = Box([0.0, 0.0], [1.0, 1.0])
    p = np.array([[0.5, 0.5], [1.5, 0.5], [0.5, 1.5], [1.5, 1.5], [-0.5, 0.5]])
    assert behind_wall(tank, p, "inside").tolist() == [False, True, True, True, True]
    # open top: above it is free, also diagonally beyond a closed side
    assert behind_wall(tank, p, "inside", ["+y"]).tolist() == [False, True, False, False, True]
    assert behind_wall(tank, p, "outside").tolist() == [True, False, False, False, False]
    # an obstacle in a tank: inside the obstacle or outside the tank
    walls = [(tank, "inside", []), (Box([0.4, 0.4], [0.6, 0.6]), "outside", [])]
    assert behind_walls(walls, p).tolist() == [True, True, True, True, True]
    assert not behind_walls([], p).any()
    with pytest.raises(GeometryError, match="box only"):
        behind_wall(Sphere([0.0, 0.0], 1.0), p, "inside", ["+y"])


def test_behind_walls_of_many_points_is_the_rule_point_by_point():
    # a fill of a few hundred thousand points is tested in blocks: no block seam shows
    rng = np.random.default_rng(3)
    p = rng.uniform(-0.5, 1.5, size=(300_000, 2))
    walls = [
        (Box([0.0, 0.0], [1.0, 1.0]), "inside", ["+y"]),
        (Sphere([0.5, 0.3], 0.2), "outside", []),
    ]
    pieces = np.concatenate([behind_walls(walls, q) for q in np.array_split(p, 1000)])
    np.testing.assert_array_equal(behind_walls(walls, p), pieces)
