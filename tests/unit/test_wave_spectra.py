"""Irregular (JONSWAP), focused and solitary wave paddles (solver/motion.py): the
spectrum's normalisation and peak, the discretised sea's H_m0, each component's stroke
from Biesel's ratio, the seed, the focused crest, Goring's solitary piston against an
independent integration of its ODE, the case keys and their errors, and a few steps of
a tiny flume with each new kind."""

import math

import numpy as np
import pytest
from test_motion import wall_set
from test_wave_paddle import _motion, _paddle_case

from sphcli.case import case_from_dict
from sphcli.case.loader import CaseError, case_data
from sphcli.setup import build_simulation
from sphcli.solver.motion import (
    IrregularPaddle,
    SolitaryPaddle,
    WavePaddle,
    apply_wall_motion,
    biesel_ratio,
    jonswap,
    jonswap_norm,
    wave_number,
)

G = 9.81
HS, TP, DEPTH = 0.1, 1.5, 0.5


def _sea(kind: str = "piston", **keys) -> IrregularPaddle:
    keys.setdefault("significant_height", None if "focus" in keys else HS)
    return IrregularPaddle(kind, TP, DEPTH, 3.0, G, **keys)


def test_jonswap_normalisation():
    assert jonswap_norm(1.0) == pytest.approx(1.0, abs=1e-12)  # Pierson-Moskowitz
    for gamma in (1.0, 2.0, 3.3, 7.0):
        # independent quadrature in f on a geometric grid: m0 = H_s^2 / 16
        f = np.geomspace(0.05, 100.0, 400001) / TP
        m0 = np.trapezoid(jonswap(f, HS, TP, gamma), f)
        assert 4.0 * math.sqrt(m0) == pytest.approx(HS, rel=1e-6)
        # DNV-RP-C205's fit of C(gamma) holds to ~2 % for 1 <= gamma <= 7
        assert jonswap_norm(gamma) == pytest.approx(1.0 - 0.287 * math.log(gamma), rel=0.02)
    with pytest.raises(ValueError, match="gamma must be >= 1"):
        jonswap_norm(0.5)


@pytest.mark.parametrize("gamma", [1.0, 3.3, 7.0])
def test_discretised_sea_has_the_significant_height_and_its_peak(gamma):
    sea = _sea(gamma=gamma)
    assert len(sea.frequency) == 100
    assert sea.df == pytest.approx(2.5 / TP / 100, rel=1e-14)
    assert sea.frequency[0] - sea.df / 2 == pytest.approx(0.5 / TP, rel=1e-14)
    assert sea.frequency[-1] + sea.df / 2 == pytest.approx(3.0 / TP, rel=1e-14)
    # H_m0 = 4 sqrt(m0), m0 = sum a_i^2 / 2, within 1 % (the cut above 3 f_p)
    assert sea.hm0 == pytest.approx(HS, rel=0.01)
    assert sea.hm0 < HS
    # the spectrum peaks at f_p, the largest component is the nearest to it
    f = np.linspace(0.5, 2.0, 150001) / TP
    assert f[np.argmax(jonswap(f, HS, TP, gamma))] == pytest.approx(1.0 / TP, abs=2e-5)
    assert abs(sea.frequency[np.argmax(sea.amplitude)] - 1.0 / TP) <= sea.df / 2 + 1e-12


@pytest.mark.parametrize("kind", ["piston", "flap"])
def test_each_component_stroke_is_its_amplitude_over_biesel(kind):
    sea = _sea(kind, components=40)
    for i in (0, 13, 39):
        k = wave_number(sea.omega[i], DEPTH, G)
        assert sea.k[i] == k
        assert sea.paddle_amplitude[i] == pytest.approx(
            sea.amplitude[i] / biesel_ratio(kind, k * DEPTH), rel=1e-14
        )
    # with zero phases the paddle is the sum of regular paddles of height 2 a_i
    zero = _sea(kind, components=40, focus=(0.0, 0.0, 0.05))
    assert not zero.phase.any()
    pairs = zip(zero.amplitude, zero.frequency, strict=True)
    regular = [WavePaddle(kind, 2 * a, 1 / f, DEPTH, 3.0, G) for a, f in pairs]
    for tau in (0.4, 2.9, 7.3):
        x, v = zero.surface(tau)
        assert x == pytest.approx(sum(p.surface(tau)[0] for p in regular), rel=1e-12, abs=1e-15)
        assert v == pytest.approx(sum(p.surface(tau)[1] for p in regular), rel=1e-12, abs=1e-15)


def test_seed_repeats_and_changes_the_sea():
    times = np.linspace(0.0, 20.0, 51)
    one = [_sea(seed=1).surface(t) for t in times]
    again = [_sea(seed=1).surface(t) for t in times]
    other = [_sea(seed=2).surface(t) for t in times]
    assert one == again  # bit for bit: a pure function of t and the seed
    assert np.abs(np.array(one) - np.array(other))[:, 0].max() > 1e-3
    # X' is the derivative of X, across the ramp (3 s) and after it
    sea = _sea(seed=7)
    assert sea.surface(0.0) == (0.0, 0.0)
    d = 1e-6
    for t in np.linspace(0.05, 6.0, 23):
        slope = (sea.surface(t + d)[0] - sea.surface(t - d)[0]) / (2 * d)
        assert sea.surface(t)[1] == pytest.approx(slope, abs=1e-8)


def test_focused_group_crests_at_the_focus():
    tf, xf, crest = 20.0, 6.0, 0.05
    sea = _sea(focus=(tf, xf, crest))
    assert sea.amplitude.sum() == pytest.approx(crest, rel=1e-14)
    assert sea.elevation(xf, tf) == pytest.approx(crest, rel=1e-12)
    # every component is at its crest: k x_f - omega t_f + phi = 0
    np.testing.assert_allclose(sea.k * xf - sea.omega * tf + sea.phase, 0.0, atol=1e-12)
    # the focus is the highest elevation around it, in time and along the flume
    times = tf + np.linspace(-5.0, 5.0, 1001)
    assert max(sea.elevation(xf, t) for t in times) == pytest.approx(crest, rel=1e-12)
    assert max(sea.elevation(x, tf) for x in np.linspace(2.0, 10.0, 801)) <= crest + 1e-15
    # amplitudes follow the spectrum's shape, and the crest does not depend on N
    shape = jonswap(sea.frequency, 1.0, TP, 3.3)
    np.testing.assert_allclose(sea.amplitude, crest * shape / shape.sum(), rtol=1e-13)
    fine = _sea(focus=(tf, xf, crest), components=250)
    assert fine.elevation(xf, tf) == pytest.approx(crest, rel=1e-12)


def _goring_rk4(p: SolitaryPaddle, end: float, n: int) -> np.ndarray:
    """X(t) by RK4 on dX/dt = c eta / (h + eta), eta = H sech^2(kappa (c (t - T0) - x'))
    with x' the paddle's position from its mid-stroke, started from X(0) = 0."""
    mid = p.surface(p.delay)[0]  # the crest passes the mid-stroke at T0

    def rate(t, x):
        eta = p.height / math.cosh(p.kappa * (p.celerity * (t - p.delay) - (x - mid))) ** 2
        return p.celerity * eta / (p.depth + eta)

    dt, x, out = end / n, 0.0, [0.0]
    for i in range(n):
        t = i * dt
        k1 = rate(t, x)
        k2 = rate(t + dt / 2, x + dt * k1 / 2)
        k3 = rate(t + dt / 2, x + dt * k2 / 2)
        k4 = rate(t + dt, x + dt * k3)
        x += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        out.append(x)
    return np.array(out)


@pytest.mark.parametrize(("height", "depth"), [(0.1, 0.5), (0.3, 0.5), (0.02, 0.4)])
def test_solitary_piston_goring(height, depth):
    p = SolitaryPaddle(height, depth, G)
    stroke = math.sqrt(16.0 * height * depth / 3.0)
    assert p.stroke == pytest.approx(stroke, rel=1e-14)
    end = 2.0 * p.delay
    times = np.linspace(0.0, end, 2001)
    xv = np.array([p.surface(t) for t in times])
    assert xv[0, 0] == 0.0
    assert np.all(np.diff(xv[:, 0]) > 0.0)  # monotone
    assert xv[-1, 0] == pytest.approx(stroke, rel=0.01)
    assert xv[-1, 0] < stroke
    # the speed peaks at c H / (h + H) as the crest passes, at tau = T0
    peak = p.celerity * height / (depth + height)
    assert p.celerity == pytest.approx(math.sqrt(G * (depth + height)), rel=1e-14)
    assert p.surface(p.delay)[1] == pytest.approx(peak, rel=1e-12)
    assert xv[:, 1].max() == pytest.approx(peak, rel=1e-4)
    assert p.surface(p.delay)[0] == pytest.approx(stroke / 2, rel=1e-3)
    # starts nearly at rest: the wave's elevation there is 1e-3 H
    assert xv[0, 1] == pytest.approx(p.celerity * 1e-3 * height / depth, rel=0.01)
    # the implicit solution is the ODE's: an independent RK4 integration
    np.testing.assert_allclose(_goring_rk4(p, end, 2000), xv[:, 0], atol=1e-9 * stroke)
    # X' is the derivative of X
    d = 1e-6
    for t in np.linspace(0.1, end, 17):
        slope = (p.surface(t + d)[0] - p.surface(t - d)[0]) / (2 * d)
        assert p.surface(t)[1] == pytest.approx(slope, abs=1e-7)


# ------------------------------------------------------------------ case keys, set-up

IRREGULAR = {"type": "wave_paddle", "kind": "irregular", "depth": DEPTH, "peak_period": TP}


def test_irregular_case_defaults_and_setup():
    motion = _motion({**IRREGULAR, "significant_height": HS})
    sea = motion.signals[0]
    assert isinstance(sea, IrregularPaddle) and sea.kind == "piston"
    assert sea.ramp == 2 * TP and len(sea.omega) == 100
    np.testing.assert_allclose(motion.vector, [1.0, 0.0, 0.0])
    same = IrregularPaddle("piston", TP, DEPTH, 2 * TP, G, significant_height=HS, seed=1)
    assert [sea.surface(t) for t in (1.0, 4.0)] == [same.surface(t) for t in (1.0, 4.0)]
    case = case_from_dict(_paddle_case({**IRREGULAR, "significant_height": HS}))
    m = case.bodies[1].motion
    assert (m.spectrum, m.gamma, m.seed, m.components, m.band, m.paddle, m.ramp) == (
        "jonswap", 3.3, 1, 100, [0.5, 3.0], "piston", 3.0
    )  # fmt: skip


def test_irregular_flap_and_focus_from_a_later_start():
    motion = _motion(
        {**IRREGULAR, "paddle": "flap", "hinge": [0.0, 0.0], "start": 1.0,
         "focus": {"time": 5.0, "position": 1.5, "crest": 0.04}, "components": 30}
    )  # fmt: skip
    sea = motion.signals[0]
    assert sea.kind == "flap" and len(sea.omega) == 30
    np.testing.assert_allclose(motion.axis, [0.0, 0.0, -1.0], atol=1e-15)
    # focus.time is simulation time: 4 s after the start
    assert sea.elevation(1.5, 4.0) == pytest.approx(0.04, rel=1e-12)
    wall = wall_set([[0.0, DEPTH]], motion.body)
    apply_wall_motion(wall, [motion], 3.2, 2)
    theta, _ = sea.angle(2.2)
    assert wall["x"][0, 0] == pytest.approx(DEPTH * math.sin(theta), rel=1e-12)


def test_solitary_moves_the_wall_as_a_piston():
    motion = _motion({"type": "wave_paddle", "kind": "solitary", "height": 0.1, "depth": DEPTH})
    p = motion.signals[0]
    assert isinstance(p, SolitaryPaddle) and p.kind == "piston"
    wall = wall_set([[0.0, 0.2], [-0.1, 0.7]], motion.body)
    apply_wall_motion(wall, [motion], p.delay, 2)
    x, v = p.surface(p.delay)
    np.testing.assert_allclose(wall["x"], wall["x0"] + [x, 0.0], atol=1e-15)
    np.testing.assert_allclose(wall["v"], [[v, 0.0]] * 2, atol=1e-15)


SOLITARY = {"type": "wave_paddle", "kind": "solitary", "height": 0.1, "depth": DEPTH}


@pytest.mark.parametrize(
    "motion",
    [
        {**IRREGULAR, "significant_height": HS},
        {**IRREGULAR, "focus": {"time": 8.0, "position": 2.0, "crest": 0.05}},
        SOLITARY,
    ],
    ids=["random", "focused", "solitary"],
)
def test_resolved_case_validates_again(motion):
    # the run directory's case.yaml holds the defaults filled in: it must load again
    case = case_from_dict(_paddle_case(motion))
    again = case_from_dict(case_data(case))
    assert again.bodies[1].motion == case.bodies[1].motion


FOCUS = {"time": 8.0, "position": 2.0, "crest": 0.05}
BAD = [
    ("irregular_without_spectrum", {**IRREGULAR}, ["significant_height", "focus"]),
    ("irregular_without_peak_period", {**IRREGULAR, "peak_period": None, "significant_height": HS},
     ["needs peak_period"]),
    ("irregular_with_height", {**IRREGULAR, "significant_height": HS, "height": 0.1},
     ["height is not for kind: irregular"]),
    ("irregular_with_period", {**IRREGULAR, "significant_height": HS, "period": 1.0},
     ["period is not for kind: irregular"]),
    ("focus_with_significant_height", {**IRREGULAR, "significant_height": HS, "focus": FOCUS},
     ["significant_height", "not for a focused group", "focus.crest"]),
    ("focus_with_seed", {**IRREGULAR, "seed": 3, "focus": FOCUS}, ["seed: not for a focused"]),
    ("focus_without_crest", {**IRREGULAR, "focus": {"time": 8.0, "position": 2.0}},
     ["focus.crest", "missing"]),
    ("focus_before_start", {**IRREGULAR, "start": 9.0, "focus": FOCUS},
     ["focus.time (8 s) must be after the motion's start (9 s)"]),
    ("irregular_flap_without_hinge", {**IRREGULAR, "significant_height": HS, "paddle": "flap"},
     ["a flap needs hinge"]),
    ("irregular_piston_with_hinge", {**IRREGULAR, "significant_height": HS, "hinge": [0, 0]},
     ["for a flap only"]),
    ("gamma_below_one", {**IRREGULAR, "significant_height": HS, "gamma": 0.8},
     ["gamma", "greater than or equal to 1"]),
    ("band_reversed", {**IRREGULAR, "significant_height": HS, "band": [3.0, 0.5]},
     ["band: two numbers"]),
    ("one_component", {**IRREGULAR, "significant_height": HS, "components": 1},
     ["components", "greater than or equal to 2"]),
    ("spectrum_unknown", {**IRREGULAR, "significant_height": HS, "spectrum": "bretschneider"},
     ["spectrum", "jonswap"]),
    ("solitary_with_hinge", {**SOLITARY, "hinge": [0.0, 0.0]},
     ["hinge is not for kind: solitary", "its keys: depth, direction, start, stop, height"]),
    ("solitary_with_period_and_ramp", {**SOLITARY, "period": 1.0, "ramp": 1.0},
     ["period, ramp are not for kind: solitary"]),
    ("solitary_without_height", {**SOLITARY, "height": None}, ["kind: solitary needs height"]),
    ("solitary_breaking", {**SOLITARY, "height": 0.4}, ["breaks", "0.78 depth"]),
    ("piston_with_spectrum_keys", {"type": "wave_paddle", "kind": "piston", "height": 0.1,
     "period": 1.0, "depth": DEPTH, "significant_height": HS, "seed": 2},
     ["significant_height, seed are not for kind: piston"]),
    ("piston_without_period", {"type": "wave_paddle", "kind": "piston", "height": 0.1,
     "depth": DEPTH}, ["kind: piston needs period"]),
]  # fmt: skip


@pytest.mark.parametrize(("motion", "fragments"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_paddle_keys_name_the_key(motion, fragments):
    motion = {k: v for k, v in motion.items() if v is not None}
    with pytest.raises(CaseError) as err:
        case_from_dict(_paddle_case(motion))
    message = str(err.value)
    assert "bodies[1].motion" in message
    for fragment in fragments:
        assert fragment in message, message


@pytest.mark.parametrize(
    "motion",
    [
        {**IRREGULAR, "significant_height": 0.05, "components": 20},
        {**IRREGULAR, "paddle": "flap", "hinge": [0.0, 0.0], "ramp": 0.5,
         "focus": {"time": 1.0, "position": 1.0, "crest": 0.03}},
        {"type": "wave_paddle", "kind": "solitary", "height": 0.05, "depth": DEPTH},
    ],
    ids=["irregular_piston", "focused_flap", "solitary"],
)  # fmt: skip
def test_tiny_flume_runs_50_steps(motion):
    sim = build_simulation(case_from_dict(_paddle_case(motion)))
    for _ in range(50):
        sim.step()
    st = sim.state
    assert st.step == 50 and st.time > 0.0
    assert np.isfinite(st.fluid["x"]).all() and np.isfinite(st.fluid["v"]).all()
    wall_motion = sim.config.motions[0]
    paddle = wall_motion.signals[0]
    sel = st.wall["body"] == wall_motion.body
    moved = st.wall["x"][sel] - st.wall["x0"][sel]
    assert np.abs(moved).max() > 0.0
    if paddle.kind == "piston":  # a rigid translation along +x (set at a stage's time)
        np.testing.assert_allclose(moved[:, 1], 0.0, atol=1e-15)
        np.testing.assert_allclose(moved[:, 0], moved[0, 0], atol=1e-15)
        assert moved[0, 0] == pytest.approx(paddle.surface(st.time)[0], rel=0.05)
