"""Ground motion (issue 14): a held region's ``motion: {type: table, kind:
acceleration}`` moves by the exact double integral of its piecewise-linear acceleration
from rest at t = 0 (solver/motion.GroundMotion); a table that does not start at t = 0
is a case error."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from sphcli.case import load_case
from sphcli.cli import main
from sphcli.setup import build_config
from sphcli.solver.motion import GroundMotion, move_particles, parse_ground_motion

CASE = Path(__file__).resolve().parents[1] / "data" / "damage_restart_2d.yaml"


def test_a_ramp_integrates_to_a_cubic():
    # a = A t: u = A t^3 / 6, u' = A t^2 / 2, whatever the rows between
    times = np.array([0.0, 0.3, 1.0, 2.5])
    ground = GroundMotion(times, np.stack([2.0 * times, -times], axis=1))
    for t in (0.1, 0.3, 0.77, 1.0, 2.4):
        u, v = ground(t)
        assert np.allclose(u, [2.0 * t**3 / 6.0, -(t**3) / 6.0], rtol=1e-13)
        assert np.allclose(v, [2.0 * t**2 / 2.0, -(t**2) / 2.0], rtol=1e-13)


def test_piecewise_linear_acceleration_against_the_analytic_integral():
    # rows (0, 0), (1, 2), (3, -1): on [0, 1] a = 2 t, on [1, 3] a = 2 - 1.5 (t - 1)
    ground = GroundMotion(np.array([0.0, 1.0, 3.0]), np.array([[0.0], [2.0], [-1.0]]))

    def exact(t):
        if t <= 1.0:
            return t**3 / 3.0, t**2
        s = t - 1.0
        v = 1.0 + 2.0 * s - 0.75 * s * s
        return 1.0 / 3.0 + s + s * s - 0.25 * s**3, v

    for t in (0.5, 1.0, 1.7, 3.0):
        u, v = ground(t)
        ue, ve = exact(t)
        assert u[0] == pytest.approx(ue, rel=1e-14) and v[0] == pytest.approx(ve, rel=1e-14)
    # after the last row the acceleration is 0: on at the last velocity
    u3, v3 = exact(3.0)
    u, v = ground(4.0)
    assert u[0] == pytest.approx(u3 + v3, rel=1e-14) and v[0] == pytest.approx(v3, rel=1e-14)
    assert np.array_equal(ground(0.0)[0], [0.0]) and np.array_equal(ground(-1.0)[1], [0.0])


def test_table_must_start_at_zero_and_have_its_columns():
    times, acc = parse_ground_motion("t, ax, ay\n0, 0, 0\n0.1, 1, 2\n", 2)
    assert times.tolist() == [0.0, 0.1] and acc.tolist() == [[0.0, 0.0], [1.0, 2.0]]
    with pytest.raises(
        ValueError,
        match="starts at t = 0, where the body is at rest; its first row is at t = 0.1 s",
    ):
        parse_ground_motion("0.1, 0, 0\n0.2, 1, 2\n", 2)
    with pytest.raises(ValueError, match="t, ax, ay, az"):
        parse_ground_motion("0, 0, 0\n0.2, 1, 2\n", 3)


def _case_with_table(tmp_path, text, motion=""):
    (tmp_path / "quake.csv").write_text(text)
    case = CASE.read_text().replace(
        "motion: {type: linear, velocity: [-0.5, 0.0]}",
        "motion: {type: table, file: quake.csv, kind: acceleration" + motion + "}",
        1,
    )
    path = tmp_path / "quake.yaml"
    path.write_text(case)
    return path


def test_a_held_region_follows_its_ground_motion(tmp_path):
    path = _case_with_table(tmp_path, "t, ax, ay\n0, 0, 0\n0.01, 3, -1\n", ", start: 0.002")
    config = build_config(load_case(path))
    motion = config.solid.held[0]
    assert motion.motion.kind == "ground"
    x0 = np.array([[0.0, 0.15], [0.02, 0.12]])
    x, v = motion(x0, 0.002 + 0.006)
    tau = 0.006  # a = (300, -100) tau: u = a' tau^3 / 6
    assert np.allclose(x - x0, [[300 * tau**3 / 6, -100 * tau**3 / 6]] * 2, rtol=1e-12)
    assert np.allclose(v, [[300 * tau**2 / 2, -100 * tau**2 / 2]] * 2, rtol=1e-12)
    x, v = motion(x0, 0.001)  # before its start: at rest where it was built
    assert np.array_equal(x, x0) and not v.any()
    x, v, rot, spin_rate = move_particles(x0, motion.motion, 0.05, 2)
    assert rot is None and spin_rate is None and v.shape == x0.shape


def test_a_ground_motion_not_from_zero_exits_2(tmp_path):
    path = _case_with_table(tmp_path, "t, ax, ay\n0.5, 0, 0\n1.0, 3, -1\n")
    result = CliRunner().invoke(main, ["validate", str(path)], prog_name="sphcli")
    assert result.exit_code == 2, result.output
    assert "bodies[0].held[0].motion.file: ground-motion table quake.csv: a ground-motion" in (
        result.output
    )
    assert "its first row is at t = 0.5 s" in result.output
