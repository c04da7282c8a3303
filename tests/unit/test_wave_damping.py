"""Damping zones (physics/damping.py): the factor's bounds, the update inside a zone,
the module on a case, and bad wave-maker and damping-zone input refused by the CLI with
the key path (exit 2, no traceback)."""

import math

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from sphcli.case import case_from_dict
from sphcli.cli import main
from sphcli.physics.damping import damp_velocities, damping_factor, zone_extent
from sphcli.setup import build_simulation


def test_damping_factor_bounds():
    for dt_beta in (0.0, 1e-4, 0.5, 1.0, 3.0, 1e6):
        for s in np.linspace(0.0, 1.0, 11):
            f = damping_factor(s, dt_beta)
            assert 0.0 <= f <= 1.0
            assert f == pytest.approx(max(0.0, 1.0 - dt_beta * s * s), abs=1e-15)
    assert damping_factor(0.0, 1e6) == 1.0  # nothing at the entry, however strong
    assert damping_factor(1.0, 1e6) == 0.0  # clipped, never reversed


def test_damp_velocities_ramp_and_clip():
    x = np.array([[-1.0, 0.2], [0.0, 0.2], [1.0, 0.3], [2.0, 0.1], [3.0, 0.0], [9.0, 0.0]])
    v = np.ones_like(x) * [2.0, -1.0]
    e = np.array([1.0, 0.0])
    index = np.arange(len(x))
    damp_velocities(x, v, index, e, 0.0, 2.0, 0.1)
    s = np.clip(x[:, 0] / 2.0, 0.0, 1.0)
    np.testing.assert_allclose(v, np.outer(1.0 - 0.1 * s * s, [2.0, -1.0]), atol=1e-15)
    v[:] = 1.0
    damp_velocities(x, v, index[2:4], e, 0.0, 2.0, 50.0)  # only those listed
    np.testing.assert_array_equal(v[[0, 1, 4, 5]], 1.0)
    np.testing.assert_array_equal(v[3], 0.0)
    assert v[2, 0] == pytest.approx(0.0)  # 1 - 50/4 < 0: clipped to zero


def test_zone_extent_along_a_diagonal():
    a, length = zone_extent(np.array([1.0, 0.0]), np.array([2.0, 1.0]), np.array([1.0, 0.0]))
    assert (a, length) == (1.0, 1.0)
    e = np.array([1.0, 1.0]) / math.sqrt(2.0)
    a, length = zone_extent(np.array([1.0, 0.0]), np.array([2.0, 1.0]), e)
    assert a == pytest.approx(1.0 / math.sqrt(2.0)) and length == pytest.approx(math.sqrt(2.0))


def _case(**extra) -> dict:
    data = {
        "name": "beach",
        "dimensions": 2,
        "domain": {"min": [-0.5, -0.5], "max": [2.5, 1.5]},
        "particles": {"spacing": 0.1},
        "gravity": [0.0, -9.81],
        "materials": {
            "water": {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 10.0}
        },
        "bodies": [
            {"name": "water", "role": "fluid", "material": "water",
             "shape": {"type": "box", "min": [0.0, 0.0], "max": [2.0, 0.5]}},
            {"name": "tank", "role": "wall",
             "shape": {"type": "box", "min": [-0.3, 0.0], "max": [2.0, 1.0]}},
            {"name": "paddle", "role": "wall", "fluid_side": "outside",
             "shape": {"type": "box", "min": [-0.3, 0.0], "max": [0.0, 1.0]},
             "motion": {"type": "wave_paddle", "kind": "piston", "height": 0.05,
                        "period": 1.0, "depth": 0.5}},
        ],
        "damping_zones": [
            {"name": "beach", "region": {"type": "box", "min": [1.0, -0.1], "max": [2.0, 1.0]},
             "direction": [1.0, 0.0]},
        ],
        "time": {"end": 1.0},
        "output": {"interval": 1.0},
    }  # fmt: skip
    data.update(extra)
    return data


def test_module_damps_only_inside_the_zone():
    sim = build_simulation(case_from_dict(_case()))
    assert sim.module("damping") is not None
    fluid = sim.state.fluid
    fluid["v"][:] = [1.0, 0.5]
    sim.state.dt = 0.01
    sim.module("damping").finish(sim)
    x = fluid["x"][:, 0]
    s = np.clip(x - 1.0, 0.0, 1.0)
    expected = 1.0 - 0.01 * 10.0 * s * s
    np.testing.assert_allclose(fluid["v"][:, 0], expected, atol=1e-15)
    np.testing.assert_allclose(fluid["v"][:, 1], 0.5 * expected, atol=1e-15)
    assert (fluid["v"][x < 1.0] == [1.0, 0.5]).all()


def test_no_zone_no_module():
    sim = build_simulation(case_from_dict(_case(damping_zones=[])))
    assert sim.module("damping") is None


def _paddle(**keys) -> dict:
    motion = {"type": "wave_paddle", "kind": "piston", "height": 0.05, "period": 1.0}
    motion.update({"depth": 0.5, **keys})
    return motion


def _with_paddle(motion: dict, body: int = 2) -> dict:
    data = _case()
    data["bodies"][body]["motion"] = motion
    return data


def _with_zone(**keys) -> dict:
    data = _case()
    data["damping_zones"][0].update(keys)
    return data


def _no_gravity() -> dict:
    data = _case()
    data["gravity"] = [0.0, 0.0]
    return data


def _paddle_on_fluid() -> dict:
    data = _case()
    data["bodies"][0]["motion"] = _paddle()
    return data


def _duplicate_zone() -> dict:
    data = _case()
    data["damping_zones"].append(dict(data["damping_zones"][0]))
    return data


BAD = [
    ("zone_without_fluid",
     _with_zone(region={"type": "box", "min": [1.0, 0.7], "max": [2.0, 1.0]}),
     ["damping_zones[0].region", "holds no fluid particle"]),
    ("zone_outside_domain",
     _with_zone(region={"type": "box", "min": [5.0, 0.0], "max": [6.0, 1.0]}),
     ["damping_zones[0].region", "holds no fluid particle"]),
    ("zone_zero_direction", _with_zone(direction=[0.0, 0.0]),
     ["damping_zones[0].direction", "zero vector"]),
    ("zone_direction_3_in_2d", _with_zone(direction=[1.0, 0.0, 0.0]),
     ["damping_zones[0].direction", "expected 2 numbers"]),
    ("zone_negative_strength", _with_zone(strength=-1.0),
     ["damping_zones[0].strength", "greater than 0"]),
    ("zone_duplicate_name", _duplicate_zone(),
     ["damping_zones[1].name", "duplicate damping-zone name"]),
    ("paddle_on_fluid_body", _paddle_on_fluid(),
     ["bodies[0]", "motion is only allowed on wall"]),
    ("paddle_jonswap", _with_paddle(_paddle(kind="jonswap")),
     ["bodies[2].motion", "piston", "flap"]),
    ("paddle_negative_period", _with_paddle(_paddle(period=-1.0)),
     ["bodies[2].motion", "period", "greater than 0"]),
    ("paddle_zero_depth", _with_paddle(_paddle(depth=0.0)),
     ["bodies[2].motion", "depth", "greater than 0"]),
    ("flap_without_hinge", _with_paddle(_paddle(kind="flap")), ["a flap needs hinge"]),
    ("piston_with_hinge", _with_paddle(_paddle(hinge=[0.0, 0.0])), ["for a flap only"]),
    ("paddle_zero_direction", _with_paddle(_paddle(direction=[0.0, 0.0])),
     ["bodies[2].motion.direction", "zero vector"]),
    ("paddle_vertical_direction", _with_paddle(_paddle(direction=[1.0, 1.0])),
     ["bodies[2].motion.direction", "horizontal"]),
    ("paddle_without_gravity", _no_gravity(), ["bodies[2].motion.type", "needs gravity"]),
    ("flap_axis_in_2d", _with_paddle(_paddle(kind="flap", hinge=[0.0, 0.0], axis=[0, 0, 1])),
     ["bodies[2].motion.axis", "3D only"]),
]  # fmt: skip


@pytest.mark.parametrize(("data", "fragments"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_wave_input_exits_2(tmp_path, data, fragments):
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    result = CliRunner().invoke(main, ["validate", str(path)], prog_name="sphcli")
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"uncaught {result.exception!r}\n{result.output}")
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    assert result.output.startswith("error: ")
    assert str(path) in result.output
    for fragment in fragments:
        assert fragment in result.output, result.output
