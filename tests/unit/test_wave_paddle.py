"""Wave paddles (solver/motion.py): the dispersion relation and Biesel's transfer
functions against the worked examples of VALIDATION.md section 9, and the paddle's
displacement, velocity, ramp and flap rotation."""

import math

import numpy as np
import pytest
from test_motion import wall_set

from sphcli.case import case_from_dict
from sphcli.setup import build_config
from sphcli.solver.config import WallMotion
from sphcli.solver.motion import WavePaddle, apply_wall_motion, biesel_ratio, wave_number

G = 9.81
#: VALIDATION.md section 9 [CALC]: T [s], h [m], k [1/m], L [m], H/S piston, H/S flap
TABLE = [
    (1.5, 0.5, 2.22298, 2.8265, 1.08205, 0.59061),
    (1.0, 0.4, 4.29257, 1.4637, 1.53467, 0.91304),
    (2.0, 0.6, 1.44044, 4.3620, 0.85502, 0.45227),
    (3.0, 0.4, 1.08986, 5.7651, 0.43561, 0.22119),
]


@pytest.mark.parametrize(("period", "depth", "k", "length", "piston", "flap"), TABLE)
def test_dispersion_and_biesel_against_the_table(period, depth, k, length, piston, flap):
    omega = 2.0 * math.pi / period
    kn = wave_number(omega, depth, G)
    assert kn == pytest.approx(k, abs=1e-5)
    assert 2.0 * math.pi / kn == pytest.approx(length, abs=1e-4)
    assert omega**2 == pytest.approx(G * kn * math.tanh(kn * depth), rel=1e-14)
    assert biesel_ratio("piston", kn * depth) == pytest.approx(piston, abs=1e-4)
    assert biesel_ratio("flap", kn * depth) == pytest.approx(flap, abs=1e-4)


def test_dispersion_limits_and_biesel_limits():
    # shallow water: omega = k sqrt(g h); deep water: omega^2 = g k
    h = 1e-3
    k = wave_number(2.0 * math.pi / 10.0, h, G)
    assert k == pytest.approx(2.0 * math.pi / 10.0 / math.sqrt(G * h), rel=1e-4)
    k = wave_number(2.0 * math.pi, 100.0, G)
    assert k == pytest.approx((2.0 * math.pi) ** 2 / G, rel=1e-12)
    assert biesel_ratio("piston", 1e-3) == pytest.approx(1e-3, rel=1e-3)
    assert biesel_ratio("flap", 1e-3) == pytest.approx(0.5e-3, rel=1e-3)
    assert biesel_ratio("piston", 20.0) == pytest.approx(2.0, rel=1e-6)
    assert biesel_ratio("flap", 20.0) == pytest.approx(2.0, rel=0.1)  # -> 2 as 1/kh
    with pytest.raises(ValueError, match="omega, depth and g"):
        wave_number(1.0, 0.0, G)


def test_stroke_of_the_issue_example():
    paddle = WavePaddle("piston", 0.1, 1.5, 0.5, 3.0, G)
    assert paddle.stroke == pytest.approx(0.0924, abs=1e-4)
    assert paddle.ratio == pytest.approx(1.08205, abs=1e-5)


def test_ramp_and_derivative():
    paddle = WavePaddle("piston", 0.1, 1.5, 0.5, 3.0, G)
    x, v = paddle.surface(0.0)
    assert x == 0.0 and v == 0.0  # starts at rest
    # after the ramp: the full stroke, S/2 sin(omega t)
    t = 3.0 + 0.3
    x, v = paddle.surface(t)
    assert x == pytest.approx(0.5 * paddle.stroke * math.sin(paddle.omega * t), rel=1e-14)
    # half-way up the ramp r = 1/2
    x, _ = paddle.surface(1.5)
    assert x == pytest.approx(0.25 * paddle.stroke * math.sin(paddle.omega * 1.5), rel=1e-14)
    # X' is the exact derivative of X, across the ramp and its end
    d = 1e-6
    for t in np.linspace(0.01, 4.5, 37):
        xp, _ = paddle.surface(t + d)
        xm, _ = paddle.surface(t - d)
        assert paddle.surface(t)[1] == pytest.approx((xp - xm) / (2 * d), abs=1e-8)
    # the stroke never exceeds S/2
    xs = [paddle.surface(t)[0] for t in np.linspace(0.0, 6.0, 600)]
    assert max(np.abs(xs)) <= 0.5 * paddle.stroke + 1e-15


def _paddle_case(motion: dict, dim: int = 2) -> dict:
    lo, hi = [0.0] * dim, [2.0] + [1.0] * (dim - 1)
    return {
        "name": "paddle",
        "dimensions": dim,
        "domain": {"min": [-0.5] * dim, "max": [2.5] + [1.5] * (dim - 1)},
        "particles": {"spacing": 0.1},
        "gravity": [0.0] * (dim - 1) + [-9.81],
        "materials": {
            "water": {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 10.0}
        },
        "bodies": [
            {"name": "water", "role": "fluid", "material": "water",
             "shape": {"type": "box", "min": lo, "max": [2.0] + [0.5] * (dim - 1)}},
            {"name": "paddle", "role": "wall", "fluid_side": "outside",
             "shape": {"type": "box", "min": [-0.3] + [0.0] * (dim - 1),
                       "max": [0.0] + [1.0] * (dim - 1)},
             "motion": motion},
            {"name": "tank", "role": "wall", "shape": {"type": "box", "min": lo, "max": hi}},
        ],
        "time": {"end": 1.0},
        "output": {"interval": 1.0},
    }  # fmt: skip


def _motion(motion: dict, dim: int = 2) -> WallMotion:
    return build_config(case_from_dict(_paddle_case(motion, dim))).motions[0]


def test_piston_moves_rigidly_along_its_direction():
    motion = _motion(
        {"type": "wave_paddle", "kind": "piston", "height": 0.05, "period": 1.0, "depth": 0.5}
    )
    assert motion.kind == "wave_paddle"
    paddle = motion.signals[0]
    assert paddle.ramp == 2.0  # default: two periods
    wall = wall_set([[0.0, 0.2], [-0.1, 0.7]], motion.body)
    for t in (0.37, 2.6):
        apply_wall_motion(wall, [motion], t, 2)
        x, v = paddle.surface(t)
        np.testing.assert_allclose(wall["x"], wall["x0"] + [x, 0.0], atol=1e-15)
        np.testing.assert_allclose(wall["v"], [[v, 0.0]] * 2, atol=1e-15)
        np.testing.assert_array_equal(wall["normal"], wall["normal0"])


def test_flap_turns_about_its_hinge_with_the_stroke_at_the_surface():
    depth = 0.5
    motion = _motion(
        {"type": "wave_paddle", "kind": "flap", "height": 0.05, "period": 1.0,
         "depth": depth, "hinge": [0.0, 0.0], "ramp": 1.0}
    )  # fmt: skip
    paddle = motion.signals[0]
    # the flap's face: points on x = 0 above the hinge
    wall = wall_set([[0.0, 0.1], [0.0, depth], [0.0, 0.9]], motion.body)
    t = 1.3
    apply_wall_motion(wall, [motion], t, 2)
    theta, rate = paddle.angle(t)
    stroke, _ = paddle.surface(t)
    x = wall["x"]
    # the face stays a line through the hinge; it crosses the still-water level at X
    slope = x[:, 0] / x[:, 1]
    np.testing.assert_allclose(slope, math.tan(theta), rtol=1e-12)
    assert depth * slope[0] == pytest.approx(stroke, rel=1e-12)
    assert stroke > 0.0 and theta > 0.0  # a positive stroke tilts the top along +x
    np.testing.assert_allclose(np.hypot(x[:, 0], x[:, 1]), [0.1, depth, 0.9], rtol=1e-14)
    # the normals turn with it; v = theta' e_z x r with theta' clockwise (axis -z)
    n = wall["normal"]
    np.testing.assert_allclose(n, [[math.cos(theta), -math.sin(theta)]] * 3, atol=1e-15)
    np.testing.assert_allclose(wall["v"], rate * np.stack([x[:, 1], -x[:, 0]], 1), atol=1e-15)
    # and v is the derivative of x
    d = 1e-6
    apply_wall_motion(wall, [motion], t + d, 2)
    xp = wall["x"].copy()
    apply_wall_motion(wall, [motion], t - d, 2)
    xm = wall["x"].copy()
    apply_wall_motion(wall, [motion], t, 2)
    np.testing.assert_allclose(wall["v"], (xp - xm) / (2 * d), atol=1e-8)


def test_flap_in_3d_and_outside_the_window():
    motion = _motion(
        {"type": "wave_paddle", "kind": "flap", "height": 0.05, "period": 1.0,
         "depth": 0.5, "hinge": [0.0, 0.0, 0.0], "axis": [0.0, -1.0, 0.0], "stop": 2.5},
        dim=3,
    )  # fmt: skip
    np.testing.assert_allclose(motion.axis, [0.0, 1.0, 0.0], atol=1e-15)  # up x e
    wall = wall_set([[0.0, 0.3, 0.5]], motion.body)
    apply_wall_motion(wall, [motion], 1.7, 3)
    theta, _ = motion.signals[0].angle(1.7)
    np.testing.assert_allclose(wall["x"][0], [0.5 * math.sin(theta), 0.3, 0.5 * math.cos(theta)])
    apply_wall_motion(wall, [motion], 3.0, 3)  # after stop: held where it stopped, at rest
    theta, _ = motion.signals[0].angle(2.5)
    np.testing.assert_allclose(wall["x"][0], [0.5 * math.sin(theta), 0.3, 0.5 * math.cos(theta)])
    assert not wall["v"].any()
