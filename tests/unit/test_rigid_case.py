"""Bad input of rigid bodies and moorings is refused with one clear message naming the
key (issue 15); good input builds the bodies' mass properties from their shapes."""

import copy
import logging
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from sphcli.case import CaseError, case_from_dict
from sphcli.setup import build_simulation

TETHERED = Path(__file__).resolve().parents[1] / "validation" / "mooring" / "tethered.yaml"
BASE = yaml.safe_load(TETHERED.read_text())


def case_with(edit):
    data = copy.deepcopy(BASE)
    data["particles"]["spacing"] = 0.05
    edit(data)
    return case_from_dict(data, base_dir=TETHERED.parent)


def box(data):
    return data["bodies"][2]


def set_key(mapping, key, value):
    def edit(data):
        mapping(data)[key] = value

    return edit


def drop_key(mapping, key):
    def edit(data):
        mapping(data).pop(key)

    return edit


def line(data):
    return data["moorings"][0]


BAD = [
    ("no_mass", drop_key(box, "density"), "bodies[2]", "needs its density or its mass"),
    ("both_masses", set_key(box, "mass", 20.0), "bodies[2]", "one of them; given: both"),
    ("negative_density", set_key(box, "density", -1.0), "bodies[2].density", "greater than 0"),
    (
        "density_on_wall",
        set_key(lambda d: d["bodies"][1], "density", 500.0),
        "bodies[1].density",
        "only allowed on rigid bodies",
    ),
    (
        "inertia_with_density",
        set_key(box, "inertia", 1.0),
        "bodies[2]",
        "center_of_mass and inertia go with mass",
    ),
    (
        "motion_and_density",
        set_key(box, "motion", {"type": "linear", "velocity": [0.1, 0.0]}),
        "bodies[2]",
        "a rigid body with a motion follows it: density",
    ),
    (
        "rotation_x_in_2d",
        set_key(box, "constraints", {"fixed": ["rotation_x"]}),
        "bodies[2].constraints.fixed",
        "a 2D body turns about z only",
    ),
    (
        "z_in_2d",
        set_key(box, "constraints", {"fixed": ["z"]}),
        "bodies[2].constraints.fixed",
        "'z' is not an axis in 2D",
    ),
    (
        "constraint_twice",
        set_key(box, "constraints", {"fixed": ["x", "x"]}),
        "bodies[2].constraints.fixed",
        "lists a degree of freedom twice",
    ),
    (
        "initial_velocity_expression",
        set_key(lambda d: box(d).setdefault("initial", {}), "velocity", ["x", 0.0]),
        "bodies[2].initial.velocity",
        "a rigid body starts with one velocity, that of its centre: 2 numbers",
    ),
    (
        "mooring_on_wall",
        set_key(line, "body", "tank"),
        "moorings[0].body",
        "'tank' is not a free rigid body",
    ),
    (
        "slack_without_seabed",
        set_key(line, "length", 0.5),
        "moorings[0]",
        "longer than the 0.4 m from anchor to fairlead and no `seabed`",
    ),
    (
        "fairlead_3d_in_2d",
        set_key(line, "fairlead", [0.5, 0.4, 0.0]),
        "moorings[0].fairlead",
        "needs 2 components in 2D",
    ),
    ("zero_diameter", set_key(line, "diameter", 0.0), "moorings[0].diameter", "greater than 0"),
    (
        "anchor_below_seabed",
        set_key(line, "seabed", 0.1),
        "moorings[0]",
        "the `anchor` at height 0 m is below the `seabed`",
    ),
    (
        "unknown_mooring_probe",
        lambda d: d["probes"].append({"name": "t2", "type": "mooring", "mooring": "tendn"}),
        "probes[2].mooring",
        "no mooring named 'tendn'",
    ),
    (
        "paddle_on_rigid",
        lambda d: (
            box(d).pop("density"),
            box(d).pop("constraints"),
            box(d).update(
                motion={
                    "type": "wave_paddle",
                    "kind": "piston",
                    "height": 0.05,
                    "period": 1.0,
                    "depth": 1.0,
                }
            ),
            d.pop("moorings"),
            d["probes"].pop(),
        ),
        "bodies[2].motion.type",
        "a wave_paddle moves a wall body",
    ),
]


@pytest.mark.parametrize(
    ("edit", "path", "fragment"), [b[1:] for b in BAD], ids=[b[0] for b in BAD]
)
def test_bad_rigid_input_is_refused(edit, path, fragment):
    with pytest.raises(CaseError) as info:
        build_simulation(case_with(edit))
    message = str(info.value)
    assert path in message and fragment in message, message
    assert len(message.splitlines()) <= 6


def test_rigid_and_solid_bodies_together_are_refused():
    def edit(data):
        data["materials"]["steel"] = {
            "type": "solid",
            "density": 7800.0,
            "youngs_modulus": 2.0e11,
            "poisson_ratio": 0.3,
        }
        data["bodies"].append(
            {
                "name": "plate",
                "role": "solid",
                "material": "steel",
                "shape": {"type": "box", "min": [0.1, 0.1], "max": [0.2, 0.2]},
            }
        )

    with pytest.raises(CaseError, match="free rigid bodies and solid bodies in one case"):
        build_simulation(case_with(edit))


def test_far_fairlead_is_warned(caplog):
    with caplog.at_level(logging.WARNING, logger="sphcli"):
        build_simulation(case_with(set_key(line, "fairlead", [0.75, 0.4])))
    assert "m from the nearest surface particle of body 'box'" in caplog.text


def test_mass_properties_come_from_the_shape():
    sim = build_simulation(case_with(lambda d: None))
    body = sim.module("rigid").bodies[0]
    # 0.2 m x 0.2 m at 500 kg/m^3: 20 kg per metre, I_zz = m (a^2 + b^2) / 12
    assert body.mass == pytest.approx(20.0, rel=1e-12)
    np.testing.assert_allclose(body.center[:2], [0.5, 0.5], atol=1e-12)
    assert body.inertia[2, 2] == pytest.approx(20.0 * 0.08 / 12.0, rel=1e-4)
    assert body.rotation == "fixed"


def test_given_mass_centre_and_inertia_are_used():
    def edit(data):
        box(data).pop("density")
        box(data).update(mass=12.0, center_of_mass=[0.5, 0.45], inertia=0.2)
        box(data).pop("constraints")

    body = build_simulation(case_with(edit)).module("rigid").bodies[0]
    assert (body.mass, body.inertia[2, 2]) == (12.0, 0.2)
    np.testing.assert_allclose(body.center, [0.5, 0.45, 0.0])
    assert body.rotation == "axis" and math.isclose(body.smallest_moment, 0.2)


def test_rigid_pose_in_frames_gives_the_live_probe(tmp_path):
    """Frames carry the rigid bodies' state (field data), so a body probe post-processed
    on a frame reads what the live probe read at that time."""
    from click.testing import CliRunner

    from sphcli.cli import main
    from sphcli.io.frames import list_frames, read_frame
    from sphcli.io.probes import evaluate_probe, snapshot_from_frame
    from sphcli.setup import build_config, probe_context

    case_path = TETHERED.parent.parent / "floating" / "collision.yaml"
    out = tmp_path / "run"
    result = CliRunner().invoke(main, ["run", str(case_path), "--end", "0.2", "-q", "-o", str(out)])
    assert result.exit_code == 0, result.output
    time, path = list_frames(out)[-1]
    assert time == pytest.approx(0.2)
    _, arrays = read_frame(path)
    assert arrays["_rigid"]["state"].shape == (2, 22)
    case = case_from_dict(yaml.safe_load((out / "case.yaml").read_text()), base_dir=out)
    ctx = probe_context(case, build_config(case))
    probe = next(p for p in case.probes if p.name == "right")
    from_frame = evaluate_probe(probe, snapshot_from_frame(arrays, 2), ctx, {})
    live = np.genfromtxt(out / "probes" / "right.csv", delimiter=",", skip_header=1)[-1]
    assert live[0] == pytest.approx(0.2)
    # position, velocity, angular velocity and orientation as live (the frame's float64);
    # the force and torque need the frame's `body` and `force` fields, not written here
    pose = [0, 1, 2, 3, 7, 8, 9, 10, 11, 12]
    np.testing.assert_allclose(np.array(from_frame)[pose], live[1:][pose], rtol=1e-12, atol=1e-15)
    assert np.isnan(from_frame[4:7]).all()
