"""Prescribed wall motion: expressions in t, table motion, start/stop, table errors."""

import math

import numpy as np
import pytest

from sphcli.case import CaseError, case_from_dict
from sphcli.geometry.mesh import rotation_matrix
from sphcli.setup import build_config
from sphcli.solver.config import WallMotion
from sphcli.solver.motion import TimeSignal, apply_wall_motion, parse_motion_table
from sphcli.solver.simulation import WALL_FIELDS
from sphcli.solver.state import ParticleSet


def wall_set(points, body=0) -> ParticleSet:
    """A wall set of body ``body`` at ``points``, normals along +x."""
    pts = np.asarray(points, dtype=float)
    ps = ParticleSet.empty("wall", pts.shape[1], len(pts))
    for spec in WALL_FIELDS:
        ps.add_field(spec)
    ps["x0"][:] = pts
    ps["x"][:] = pts
    ps["normal0"][:, 0] = 1.0
    ps["normal"][:] = ps["normal0"]
    ps["body"][:] = body
    return ps


def state_at(wall, motion, t):
    apply_wall_motion(wall, [motion], t, wall.dim)
    return wall["x"].copy(), wall["v"].copy(), wall["normal"].copy()


def finite_difference(wall, motion, t, dt=1e-6):
    xp, _, _ = state_at(wall, motion, t + dt)
    xm, _, _ = state_at(wall, motion, t - dt)
    return (xp - xm) / (2 * dt)


# ---------------------------------------------------------------------------- signals


def test_time_signal_constant_is_exact():
    s = TimeSignal(2.5, start=0.1, panel=1e-3)
    assert s.integral(0.05) == 0.0
    assert s.integral(0.5) == 2.5 * (0.5 - 0.1)
    assert s(0.3) == 2.5 and s.derivative(0.3) == 0.0


def test_time_signal_expression_integral_and_derivative():
    s = TimeSignal("cos(10*t)", start=0.2, panel=1e-3)
    t = 1.2345
    assert s.integral(t) == pytest.approx((math.sin(10 * t) - math.sin(2.0)) / 10, abs=1e-13)
    assert s.derivative(t) == pytest.approx(-10 * math.sin(10 * t), rel=1e-6)
    # a ramp with a kink at 0.1 s, and a scale (rpm -> rad/s)
    ramp = TimeSignal("60*min(t/0.1, 1)", start=0.0, panel=1e-4, scale=2 * math.pi / 60)
    assert ramp.integral(0.3) == pytest.approx(2 * math.pi * (0.05 + 0.2), rel=1e-9)
    # the running sums do not depend on the order in which times are asked for
    fresh = TimeSignal("cos(10*t)", start=0.2, panel=1e-3)
    assert fresh.integral(0.7) == s.integral(0.7)


# ---------------------------------------------------------------------------- tables


def test_table_2d_position_velocity_and_rotation():
    # reference point from (0.5, 0.5) to (0.6, 0.5) in 1 s, turning 90 degrees in the next
    times = np.array([0.0, 1.0, 2.0])
    pos = np.array([[0.5, 0.5], [0.6, 0.5], [0.6, 0.5]])
    angles = np.array([[0, 0, 0], [0, 0, 0], [0, 0, 90.0]])
    motion = WallMotion(0, "table", times=times, positions=pos, angles=angles, start=0.5)
    wall = wall_set([[0.5, 0.5], [0.7, 0.5], [0.5, 0.8]])
    x, v, _ = state_at(wall, motion, 0.3)  # before start: at rest where built
    np.testing.assert_array_equal(x, wall["x0"])
    assert not v.any()
    x, v, _ = state_at(wall, motion, 1.0)  # tau = 0.5: half-way, translating
    np.testing.assert_allclose(x, wall["x0"] + [0.05, 0.0], atol=1e-15)
    np.testing.assert_allclose(v, np.tile([0.1, 0.0], (3, 1)), atol=1e-15)
    x, v, n = state_at(wall, motion, 2.0)  # tau = 1.5: 45 degrees about (0.6, 0.5)
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    rel = wall["x0"] - [0.5, 0.5]
    expected = [0.6, 0.5] + rel @ np.array([[c, -s], [s, c]]).T
    np.testing.assert_allclose(x, expected, atol=1e-14)
    np.testing.assert_allclose(n, np.tile([c, s], (3, 1)), atol=1e-14)
    omega = math.radians(90.0)  # rad/s
    np.testing.assert_allclose(v[:, 0], -omega * (x[:, 1] - 0.5), atol=1e-13)
    np.testing.assert_allclose(v[:, 1], omega * (x[:, 0] - 0.6), atol=1e-13)
    np.testing.assert_allclose(v, finite_difference(wall, motion, 2.0), atol=1e-8)
    x, v, _ = state_at(wall, motion, 5.0)  # after the table's end: held, at rest
    np.testing.assert_allclose(x[0], [0.6, 0.5], atol=1e-14)
    np.testing.assert_allclose(x[1], [0.6, 0.7], atol=1e-14)
    assert not v.any()


@pytest.mark.parametrize("dim", [2, 3])
def test_turning_wall_carries_its_surface_velocity(dim):
    """dv_dn = Omega x n: v + d dv_dn is the rigid velocity at x + d n, the wall's
    velocity at the surface a depth d in front of the particle (physics/boundary.py)."""
    centre = [0.1, -0.2, 0.0][:dim]
    motion = WallMotion(0, "rotation", signals=[TimeSignal(3.0, start=0.0, panel=1e-3)])
    motion.center = np.array([0.1, -0.2, 0.0])
    motion.axis = np.array([0.0, 0.0, 2.0])  # not unit: the rate is about its direction
    wall = wall_set([[0.5, 0.5, 0.1][:dim], [0.3, 0.9, -0.2][:dim]])
    x, v, n = state_at(wall, motion, 0.4)
    depth = 0.01
    surface = x + depth * n
    rel = surface - centre
    rigid = 3.0 * np.stack([-rel[:, 1], rel[:, 0]] + ([np.zeros(2)] if dim == 3 else []), 1)
    np.testing.assert_allclose(v + depth * wall["dv_dn"], rigid, atol=1e-14)
    # |Omega x n| = 3 1/s (n is normal to the axis)
    np.testing.assert_allclose(np.linalg.norm(wall["dv_dn"], axis=1), 3.0, rtol=1e-12)
    motion.stop = 0.5  # held from then on: no longer turning
    state_at(wall, motion, 0.6)
    assert not wall["dv_dn"].any()


def test_table_3d_velocity_is_the_derivative_of_the_position():
    times = np.array([0.0, 0.4, 1.0])
    pos = np.array([[0.0, 0.0, 0.0], [0.1, -0.2, 0.05], [0.3, 0.0, 0.1]])
    angles = np.array([[0.0, 0.0, 0.0], [20.0, -35.0, 50.0], [60.0, 10.0, -30.0]])
    motion = WallMotion(0, "table", times=times, positions=pos, angles=angles, stop=0.8)
    rng = np.random.default_rng(3)
    wall = wall_set(rng.uniform(-0.5, 0.5, (20, 3)))
    for t in (0.1, 0.3, 0.55, 0.75):
        x, v, n = state_at(wall, motion, t)
        i = 0 if t < 0.4 else 1
        f = (t - times[i]) / (times[i + 1] - times[i])
        p = (1 - f) * pos[i] + f * pos[i + 1]
        rot = rotation_matrix((1 - f) * angles[i] + f * angles[i + 1])
        np.testing.assert_allclose(x, p + wall["x0"] @ rot.T, atol=1e-14)
        np.testing.assert_allclose(n, wall["normal0"] @ rot.T, atol=1e-14)
        np.testing.assert_allclose(v, finite_difference(wall, motion, t), atol=1e-7)
    x_stop, _, _ = state_at(wall, motion, 0.8)
    x, v, _ = state_at(wall, motion, 0.9)  # after stop: held where it was at stop
    np.testing.assert_array_equal(x, x_stop)
    assert not v.any()


def test_parse_motion_table_columns():
    times, pos, angles = parse_motion_table("# piston\nt,x,y\n0,0,0\n0.5,0.1,0\n", 2)
    assert times.tolist() == [0.0, 0.5] and pos.shape == (2, 2) and angles is None
    _, _, angles = parse_motion_table("0 0 0 0 1 2 3\n1 1 1 1 4 5 6\n", 3)
    assert angles.tolist() == [[1, 2, 3], [4, 5, 6]]


# ---------------------------------------------------------------------------- cases


def moving_case(motion, tmp_path, dim=2):
    lo, hi = [0.0] * dim, [1.0] * dim
    data = {
        "name": "moving",
        "dimensions": dim,
        "domain": {"min": lo, "max": hi},
        "particles": {"spacing": 0.05},
        "materials": {
            "w": {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 10.0}
        },
        "bodies": [
            {"name": "water", "role": "fluid", "material": "w", "shape": box(0.1, 0.3, dim)},
            {
                "name": "paddle",
                "role": "wall",
                "fluid_side": "outside",
                "shape": box(0.5, 0.7, dim),
                "motion": motion,
            },
        ],
        "time": {"end": 0.1},
        "output": {"interval": 0.1},
    }
    return case_from_dict(data, source=tmp_path / "case.yaml", base_dir=tmp_path)


def box(a, b, dim):
    return {"type": "box", "min": [a] * dim, "max": [b] * dim}


def test_expressions_in_linear_rotation_and_oscillation(tmp_path):
    wall = wall_set([[0.5, 0.5], [0.7, 0.6]], body=1)
    lin = build_config(
        moving_case(
            {"type": "linear", "velocity": ["2*t", 0.0], "start": 0.1, "stop": 0.3}, tmp_path
        )
    ).motions[0]
    for t, disp, speed in ((0.05, 0.0, 0.0), (0.2, 0.04 - 0.01, 0.4), (0.5, 0.09 - 0.01, 0.0)):
        x, v, _ = state_at(wall, lin, t)
        np.testing.assert_allclose(x[:, 0] - wall["x0"][:, 0], disp, atol=1e-12)
        np.testing.assert_allclose(v[:, 0], speed, atol=1e-12)
    rot = build_config(
        moving_case({"type": "rotation", "center": [0.5, 0.5], "rpm": "60*min(t/0.2, 1)"}, tmp_path)
    ).motions[0]
    x, v, _ = state_at(wall, rot, 0.5)
    angle = 2 * math.pi * (0.1 + 0.3)  # turns: ramp over 0.2 s, then 1 rev/s
    r = wall["x0"][1] - [0.5, 0.5]
    c, s = math.cos(angle), math.sin(angle)
    # the kink of the ramp inside a quadrature panel costs a little accuracy
    np.testing.assert_allclose(
        x[1], [0.5 + c * r[0] - s * r[1], 0.5 + s * r[0] + c * r[1]], atol=1e-7
    )
    np.testing.assert_allclose(v, finite_difference(wall, rot, 0.5), atol=1e-7)
    osc = build_config(
        moving_case(
            {"type": "oscillation", "direction": [0, 1], "amplitude": "0.01*t", "frequency": 2},
            tmp_path,
        )
    ).motions[0]
    x, v, _ = state_at(wall, osc, 0.3)
    np.testing.assert_allclose(x[:, 1] - wall["x0"][:, 1], 0.003 * math.sin(4 * math.pi * 0.3))
    np.testing.assert_allclose(v, finite_difference(wall, osc, 0.3), atol=1e-8)


def test_table_case_start_and_stop(tmp_path):
    (tmp_path / "path.csv").write_text("t, x, y\n0, 0.6, 0.6\n1, 0.7, 0.6\n")
    motion = {"type": "table", "file": "path.csv", "start": 0.2, "stop": 0.7}
    cfg = build_config(moving_case(motion, tmp_path))
    wall = wall_set([[0.55, 0.55]], body=1)
    for t, shift, speed in ((0.1, 0.0, 0.0), (0.45, 0.025, 0.1), (0.9, 0.05, 0.0)):
        x, v, _ = state_at(wall, cfg.motions[0], t)
        assert x[0, 0] - 0.55 == pytest.approx(shift, abs=1e-14)
        assert v[0, 0] == pytest.approx(speed, abs=1e-14)


@pytest.mark.parametrize(
    ("text", "dim", "fragment"),
    [
        ("t,x\n0,0\n1,1\n", 2, "line 2 has 2 columns; expected 3 columns (t, x, y) or 4 columns"),
        ("0,0,0\n", 2, "has 1 rows of numbers; expected at least 2 rows"),
        ("0,0,0\n0.5,1,1\n0.5,2,2\n", 2, "times must increase strictly; line 3 has t = 0.5"),
        ("0,0,0\n0.5,1,abc\n", 2, "line 2 is not a row of numbers: '0.5,1,abc'"),
        ("0,0,0\n1,1,1,5\n", 2, "line 2 has 4 columns, the first row 3"),
        ("0,0,0,0,0\n1,1,1,1,1\n", 3, "expected 4 columns (t, x, y, z) or 7 columns"),
        ("-1,0,0\n1,1,1\n", 2, "times are counted from the motion's start"),
        ("0,0,nan\n1,1,1\n", 2, "line 1 holds a value that is not finite"),
    ],
)
def test_malformed_tables_are_case_errors(tmp_path, text, dim, fragment):
    (tmp_path / "bad.csv").write_text(text)
    case = moving_case({"type": "table", "file": "bad.csv"}, tmp_path, dim)
    with pytest.raises(CaseError) as info:
        build_config(case)
    err = info.value
    assert err.path == "bodies[1].motion.file"
    assert "motion table bad.csv: " in str(err) and fragment in str(err)
    assert "case.yaml" in str(err)


def test_missing_table_is_a_case_error(tmp_path):
    with pytest.raises(CaseError, match=r"bodies\[1\]\.motion\.file: file not found"):
        moving_case({"type": "table", "file": "nowhere.csv"}, tmp_path)
