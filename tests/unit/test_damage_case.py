"""Damage in case files and outputs: bad input exits 2 naming the key, what was given
and what is expected; initial damage (a number or an expression) at t = 0; the frame
fields and the totals probe's damaged volume fraction."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from sphcli.case import load_case
from sphcli.cli import main
from sphcli.io.frames import FrameWriter
from sphcli.io.probes import evaluate_probe, probe_columns, snapshot_from_state
from sphcli.physics.damage import damage_exponent
from sphcli.setup import build_simulation, probe_context

CASE = Path(__file__).resolve().parents[1] / "data" / "damage_restart_2d.yaml"
WATER = "materials.water={type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 20.0"


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], prog_name="sphcli")


BAD = [
    (
        "weibull_m_zero",
        ["materials.rock.damage.weibull_m=0"],
        "materials.rock.damage.weibull_m: must be greater than 0 (given: 0)",
    ),
    (
        "weibull_m_negative",
        ["materials.glass.damage.weibull_m=-2"],
        "materials.glass.damage.weibull_m: must be greater than 0 (given: -2)",
    ),
    (
        "weibull_k_zero",
        ["materials.rock.damage.weibull_k=0"],
        "materials.rock.damage.weibull_k: must be greater than 0 (given: 0)",
    ),
    (
        "crack_speed_above_c_l",
        ["materials.rock.damage.crack_speed=1.5"],
        "materials.rock.damage.crack_speed: must be less than or equal to 1 (given: 1.5)",
    ),
    (
        "unknown_growth",
        ["materials.rock.damage.growth=melosh"],
        ("materials.rock.damage.growth", "grady_kipp", "benz_asphaug"),
    ),
    (
        "damage_on_fluid",
        [WATER + ", damage: {weibull_k: 1.0e20, weibull_m: 6.0}}"],
        "materials.water.damage: damage (brittle fracture) is a key of solid materials",
    ),
    (
        "initial_damage_above_one",
        ["bodies[0].initial.damage=1.5"],
        "bodies[0].initial.damage: must lie in [0, 1] (given: 1.5)",
    ),
    (
        "initial_damage_negative",
        ["bodies[1].initial.damage=-0.1"],
        "bodies[1].initial.damage: must lie in [0, 1] (given: -0.1)",
    ),
    (
        "initial_damage_expression",
        ["bodies[0].initial.damage=4 * x - 0.5"],
        "bodies[0].initial.damage: initial damage must lie in [0, 1] at every particle;"
        " '4 * x - 0.5' ranges from -0.48 to 1.08 on the particles of body 'upper'",
    ),
    (
        "initial_damage_without_damage",
        ["materials.rock.damage=null"],
        "bodies[0].initial.damage: initial damage needs a solid body whose material has"
        " damage; material 'rock' has none",
    ),
    (
        "damage_field_without_damage",
        [
            "materials.rock.damage=null",
            "materials.glass.damage=null",
            "bodies[0].initial.damage=null",
        ],
        "output.fields[3]: field 'damage' needs a solid body whose material has damage",
    ),
]


@pytest.mark.parametrize(("overrides", "fragment"), [pytest.param(o, f, id=i) for i, o, f in BAD])
def test_bad_damage_input_exits_2_naming_the_key(overrides, fragment):
    result = invoke("validate", CASE, *[a for o in overrides for a in ("--set", o)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    for part in [fragment] if isinstance(fragment, str) else fragment:
        assert part in result.output, result.output


@pytest.fixture(scope="module")
def sim():
    return build_simulation(load_case(CASE))


def test_initial_damage_from_an_expression_and_its_root(sim):
    solid = sim.state.sets["solid"]
    upper = solid["body"] == 0
    band = upper & (np.abs(solid["x"][:, 0] - 0.25) < 0.02)
    assert band.sum() == 6 * 4  # 4 columns of the 6-row bar
    assert np.all(solid["damage"][band] == 0.3)
    assert not solid["damage"][~band].any()
    # grady_kipp integrates D^(1/3), benz_asphaug D^(1/d)
    assert damage_exponent(1, 2) == 3 and damage_exponent(2, 2) == 2
    assert np.allclose(solid["damage_root"][band], 0.3 ** (1.0 / 3.0), rtol=1e-15)


def test_totals_gain_the_damaged_volume_fraction(sim):
    case = load_case(CASE)
    ctx = probe_context(case, sim.config)
    probe = next(p for p in case.probes if p.type == "totals")
    columns = probe_columns(probe, ctx)
    assert columns[-1] == "damaged_fraction"
    row = evaluate_probe(probe, snapshot_from_state(sim.state), ctx)
    # 24 of the 480 particles at D = 0.3, all of one volume
    assert row[-1] == pytest.approx(24 * 0.3 / 480, rel=1e-12)
    fluid_only = load_case(
        CASE,
        [
            "materials.rock.damage=null",
            "materials.glass.damage=null",
            "bodies[0].initial.damage=null",
            "output.fields=[velocity]",
            "probes=[{name: t, type: totals}]",
        ],
    )
    plain = build_simulation(fluid_only)
    assert "damaged_fraction" not in probe_columns(
        fluid_only.probes[0], probe_context(fluid_only, plain.config)
    )


def test_frames_carry_damage_and_active_flaws(sim, tmp_path):
    writer = FrameWriter(tmp_path, "d", ["damage", "active_flaws"])
    fields = dict(writer.frame_fields(sim.state))
    solid = sim.state.sets["solid"]
    assert np.array_equal(fields["damage"], solid["damage"])
    assert fields["active_flaws"].dtype == np.int64
    assert np.array_equal(fields["active_flaws"], solid["active_flaws"])
