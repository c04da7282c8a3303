"""Case models: defaults, derived values, cross-field checks and the JSON schema."""

import json
from pathlib import Path

import pytest
import yaml

from sphcli.case import CaseError, case_from_dict, case_json_schema, estimate_particles
from sphcli.case.models import SCHEMA_PATH, Case, FluidMaterial, Particles, case_json_schema_text

ROOT = Path(__file__).resolve().parents[2]
GOOD = yaml.safe_load((ROOT / "tests" / "data" / "good_case.yaml").read_text())


def minimal(dim=2, **changes):
    """The smallest valid case of the given dimension."""
    zero = [0.0] * dim
    one = [1.0] * dim
    data = {
        "name": "mini",
        "dimensions": dim,
        "domain": {"min": [-0.5] * dim, "max": [1.5] * dim},
        "particles": {"spacing": 0.1},
        "materials": {
            "water": {
                "type": "fluid",
                "density": 1000.0,
                "viscosity": 1e-3,
                "reference_velocity": 2.0,
            }
        },
        "bodies": [
            {
                "name": "blob",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": zero, "max": one},
            }
        ],
        "time": {"end": 0.1},
        "output": {"interval": 0.01},
    }
    data.update(changes)
    return data


def test_defaults_are_filled():
    case = case_from_dict(minimal(3))
    assert case.gravity == [0.0, 0.0, 0.0]
    assert case.domain.periodic == [False, False, False]
    assert case.output.directory == "runs/mini"
    assert case.output.fields == ["velocity", "pressure", "density", "material"]
    assert case.output.format == "vtu"
    assert case.particles.kernel == "wendland_c2"
    assert case.particles.smoothing_ratio == 1.5
    assert case.time.cfl == 0.25
    assert case.checkpoint.keep == 2 and case.checkpoint.interval is None
    n = case.numerics
    assert (n.artificial_viscosity, n.density_diffusion, n.integrator, n.boundary) == (
        0.01,
        0.1,
        "predictor_corrector",
        "dynamic_particles",
    )
    assert (n.reorder_interval, n.wall_force_strength, n.viscosity_eta) == (50, 0.05, 0.01)
    assert n.gravity_ramp == 0.0
    assert case.inlets == [] and case.probes == []
    body = case.bodies[0]
    assert body.fluid_side == "inside" and body.slip == "no_slip" and body.open_faces == []
    assert body.initial.velocity is None and body.initial.hydrostatic is False
    assert case.boundary_method(body) == "dynamic_particles"


def test_smoothing_length():
    p = Particles(spacing=0.01)
    assert p.h == pytest.approx(0.015)
    assert p.support_radius == pytest.approx(0.03)
    assert Particles(spacing=0.01, smoothing_length=0.02).h == 0.02
    assert Particles(spacing=0.01, kernel="quintic_spline").support_radius == pytest.approx(0.045)


@pytest.mark.parametrize(
    ("solid", "given", "expected"), [(False, None, 1.5), (True, None, 1.3), (True, 1.5, 1.5)]
)
def test_default_smoothing_ratio_follows_the_bodies(solid, given, expected):
    """h = 1.5 dx by default, 1.3 dx in a case with solid bodies (the measured optimum of
    each operator; models.Particles), a given ratio either way."""
    box = {"type": "box", "min": [0.0, 0.0], "max": [0.5, 0.5]}
    water = {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 20.0}
    materials = {"water": water}
    bodies = [{"name": "w", "role": "fluid", "material": "water", "shape": box}]
    if solid:
        materials["steel"] = {
            "type": "solid",
            "density": 7850.0,
            "youngs_modulus": 2e11,
            "poisson_ratio": 0.3,
        }
        solid_box = {"type": "box", "min": [0.6, 0.0], "max": [1.0, 0.5]}
        bodies.append({"name": "s", "role": "solid", "material": "steel", "shape": solid_box})
    particles = {"spacing": 0.1} if given is None else {"spacing": 0.1, "smoothing_ratio": given}
    case = case_from_dict(
        {
            "name": "ratio",
            "dimensions": 2,
            "domain": {"min": [-1.0, -1.0], "max": [2.0, 2.0]},
            "particles": particles,
            "materials": materials,
            "bodies": bodies,
            "time": {"end": 1.0},
            "output": {"interval": 0.1},
        }
    )
    assert case.particles.smoothing_ratio == expected
    assert case.particles.h == pytest.approx(expected * 0.1)


def test_sound_speed():
    water = FluidMaterial(density=1000, viscosity=1e-3, reference_velocity=3.0)
    assert water.resolved_sound_speed() == 30.0
    assert FluidMaterial(density=1, viscosity=0, sound_speed=12.0).resolved_sound_speed() == 12.0
    assert water.eos.gamma == 7.0 and water.eos.background_pressure == 0.0


def test_good_case_fields():
    case = case_from_dict(GOOD, base_dir=ROOT / "tests" / "data")
    assert case.bodies[0].initial.velocity == ["sin(2*pi*x)*cos(2*pi*y)", 0.0]
    assert case.bodies[2].motion.type == "oscillation"
    assert case.bodies[2].motion.amplitude == "0.01*min(t/0.1, 1)"
    assert case.materials["oil"].viscosity == pytest.approx(0.1)  # 1e-1 is a float
    assert case.materials["oil"].resolved_sound_speed() == 20.0
    assert [p.type for p in case.probes] == ["extent", "point", "gauge", "body", "totals"]
    assert case.probes[2].interval == 0.002 and case.probes[1].interval is None
    assert case.body("tank").open_faces == ["+y"]


def test_numeric_strings_become_floats():
    data = minimal()
    data["bodies"][0]["initial"] = {"velocity": ["1.5", "2*x"]}
    case = case_from_dict(data)
    assert case.bodies[0].initial.velocity == [1.5, "2*x"]


def test_3d_shapes_and_motion():
    data = minimal(3)
    data["bodies"].append(
        {
            "name": "drum",
            "role": "wall",
            "shape": {
                "type": "cylinder",
                "center": [0.5, 0.5, 0.0],
                "axis": [0, 0, 1],
                "radius": 0.4,
                "length": 1.0,
            },
            "motion": {"type": "rotation", "center": [0.5, 0.5, 0.0], "rpm": 30},
        }
    )
    case = case_from_dict(data)
    assert case.bodies[1].motion.axis == [0.0, 0.0, 1.0]
    assert case.bodies[1].motion.rpm == 30.0


def test_rotation_needs_one_rate():
    data = minimal()
    data["bodies"].append(
        {
            "name": "wheel",
            "role": "wall",
            "shape": {"type": "sphere", "center": [0.5, 0.5], "radius": 0.2},
            "motion": {"type": "rotation", "center": [0.5, 0.5], "rpm": 30, "angular_velocity": 3},
        }
    )
    with pytest.raises(CaseError, match="exactly one of angular_velocity and rpm"):
        case_from_dict(data)


def test_rotation_axis_refused_in_2d():
    data = minimal()
    data["bodies"].append(
        {
            "name": "wheel",
            "role": "wall",
            "shape": {"type": "sphere", "center": [0.5, 0.5], "radius": 0.2},
            "motion": {"type": "rotation", "center": [0.5, 0.5], "axis": [0, 0, 1], "rpm": 3},
        }
    )
    with pytest.raises(CaseError, match=r"bodies\[1\].motion.axis: axis is for 3D only"):
        case_from_dict(data)


def test_csg_shapes_are_checked_recursively():
    data = minimal()
    data["bodies"][0]["shape"] = {
        "type": "difference",
        "shapes": [
            {"type": "box", "min": [0, 0], "max": [1, 1]},
            {
                "type": "union",
                "shapes": [{"type": "sphere", "center": [0.5, 0.5, 0], "radius": 0.1}],
            },
        ],
    }
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == "bodies[0].shape.shapes[1].shapes[0].center"
    assert "expected 2 numbers (dimensions: 2), got 3" in str(info.value)


def test_difference_needs_two_shapes():
    data = minimal()
    data["bodies"][0]["shape"] = {
        "type": "difference",
        "shapes": [{"type": "box", "min": [0, 0], "max": [1, 1]}],
    }
    with pytest.raises(CaseError, match="at least 2 entries"):
        case_from_dict(data)


def test_mesh_defaults(tmp_path):
    (tmp_path / "part.stl").write_text("solid x\nendsolid x\n")
    data = minimal(3)
    data["bodies"].append(
        {
            "name": "part",
            "role": "wall",
            "shape": {"type": "mesh", "file": "part.stl", "scale": 0.001},
        }
    )
    case = case_from_dict(data, base_dir=tmp_path)
    shape = case.bodies[1].shape
    assert shape.translate == [0.0, 0.0, 0.0] and shape.rotate == [0.0, 0.0, 0.0]
    assert case.resolve_path(shape.file) == tmp_path.resolve() / "part.stl"


def test_polygon_refused_in_3d():
    data = minimal(3)
    data["bodies"][0]["shape"] = {"type": "polygon", "points": [[0, 0], [1, 0], [0, 1]]}
    with pytest.raises(CaseError, match="polygon is 2D only"):
        case_from_dict(data)


def test_inlet_must_use_fluid_material_and_be_flat():
    data = minimal(
        inlets=[
            {
                "name": "gate",
                "material": "water",
                "shape": {"type": "box", "min": [0, 0.1], "max": [0, 0.2]},
                "velocity": [3.0, "0.1*sin(t)"],
                "stop": 0.5,
            }
        ]
    )
    case = case_from_dict(data)
    assert case.inlets[0].start == 0.0
    data["inlets"][0]["shape"]["max"] = [0.1, 0.2]
    with pytest.raises(CaseError, match="equal on exactly one axis"):
        case_from_dict(data)


def test_estimate_particles():
    case = case_from_dict(minimal())
    assert estimate_particles(case) == {"blob": 100}
    data = minimal()
    data["bodies"].append(
        {
            "name": "tank",
            "role": "wall",
            "open_faces": ["+y"],
            "shape": {"type": "box", "min": [0, 0], "max": [1, 1]},
        }
    )
    counts = estimate_particles(case_from_dict(data))
    # 3 faces of length 1 m at 0.1 m spacing, ceil(2 * 1.3) = 3 layers
    assert counts["tank"] == 90


def test_every_field_has_a_description():
    def models(cls, seen):
        if cls in seen:
            return
        seen.add(cls)
        for name, field in cls.model_fields.items():
            assert field.description, f"{cls.__name__}.{name} has no description"
        for sub in cls.__subclasses__():
            models(sub, seen)

    from sphcli.case.models import CaseModel

    seen: set = set()
    models(CaseModel, seen)
    assert Case in seen and len(seen) > 20


def test_every_model_forbids_extra_keys():
    from sphcli.case.models import CaseModel

    for cls in CaseModel.__subclasses__():
        assert cls.model_config.get("extra") == "forbid"


def test_schema_file_is_current():
    assert SCHEMA_PATH == ROOT / "schemas" / "case.schema.json"
    assert SCHEMA_PATH.read_text(encoding="utf-8") == case_json_schema_text(), (
        "schemas/case.schema.json is stale: run"
        " `python -c 'from sphcli.case import write_schema; write_schema()'`"
    )
    assert json.loads(SCHEMA_PATH.read_text()) == case_json_schema()


def test_schema_describes_keys():
    schema = case_json_schema()
    assert schema["$schema"].startswith("https://json-schema.org/")
    assert schema["title"] == "sphcli case"
    assert schema["additionalProperties"] is False
    props = schema["properties"]
    for key in (
        "name",
        "dimensions",
        "domain",
        "particles",
        "gravity",
        "materials",
        "bodies",
        "inlets",
        "time",
        "output",
        "probes",
        "checkpoint",
        "numerics",
    ):
        assert key in props and props[key].get("description"), key
    assert "[kg/m^3]" in schema["$defs"]["FluidMaterial"]["properties"]["density"]["description"]


# ---------------------------------------------------------------------------- heat, rheology

THERMAL_CASE = ROOT / "tests" / "data" / "good_thermal_case.yaml"


def test_thermal_case_validates():
    from sphcli.case import load_case
    from sphcli.case.heat import (
        WallAdiabatic,
        WallConductingDie,
        WallHeatTransfer,
        WallHeldTemperature,
    )
    from sphcli.case.materials import (
        ArrheniusViscosity,
        HerschelBulkleyViscosity,
        TableViscosity,
        TemperatureTable,
    )

    case = load_case(THERMAL_CASE)
    al, alloy, paste = (case.materials[n] for n in ("aluminium", "alloy", "paste"))
    assert isinstance(al.viscosity, ArrheniusViscosity)
    assert al.viscosity.activation_temperature == 2000.0 and al.viscosity.max == 1.0
    assert al.thermal.conductivity == 90.0 and al.thermal.specific_heat == 1180.0
    pc = al.phase_change
    assert (pc.latent_heat, pc.solidus, pc.liquidus) == (3.97e5, 913.0, 933.0)
    assert pc.solid_fraction == "linear"
    assert pc.mushy_viscosity_factor == 1e3 and pc.rigid_above == 0.99
    assert isinstance(alloy.viscosity, TableViscosity) and alloy.viscosity.of == "temperature"
    assert isinstance(alloy.thermal.specific_heat, TemperatureTable)
    assert isinstance(alloy.phase_change.solid_fraction, TemperatureTable)
    assert alloy.phase_change.mushy_viscosity_factor == 1.0
    assert alloy.phase_change.rigid_above is None
    assert isinstance(paste.viscosity, HerschelBulkleyViscosity)
    assert paste.viscosity.regularisation == 1000.0
    assert paste.thermal is None and paste.phase_change is None
    assert [m.viscosity_law for m in (al, alloy, paste)] == [
        "arrhenius",
        "table",
        "herschel_bulkley",
    ]
    bodies = {b.name: b for b in case.bodies}
    assert bodies["melt"].initial.temperature == 943.0
    assert bodies["blob"].initial.temperature == "930 + 10*y"
    assert bodies["dollop"].initial.temperature is None
    forms = {name: bodies[name].thermal for name in ("die", "chill", "lid", "pin")}
    assert isinstance(forms["die"], WallConductingDie) and forms["die"].depth == 0.02
    assert isinstance(forms["chill"], WallHeldTemperature) and forms["chill"].temperature == 473
    assert isinstance(forms["lid"], WallHeatTransfer)
    assert forms["lid"].heat_transfer_coefficient == 2e3
    assert isinstance(forms["pin"], WallAdiabatic)
    assert [f.kind for f in forms.values()] == ["conducting", "held", "heat_transfer", "adiabatic"]
    assert bodies["melt"].thermal is None
    assert case.inlets[0].temperature == 943.0
    assert "solid_fraction" in case.output.fields and "shear_rate" in case.output.fields
    assert case.probes[0].fields == ["temperature", "solid_fraction", "viscosity", "shear_rate"]


def test_reference_viscosity_of_each_law():
    def fluid(viscosity):
        return FluidMaterial(density=1000.0, viscosity=viscosity, sound_speed=10.0)

    assert fluid(2e-3).reference_viscosity() == 2e-3
    assert fluid(2e-3).viscosity_law == "newtonian"
    arrhenius = {"reference_temperature": 900.0, "activation_temperature": 10.0}
    cross = {"time_constant": 0.1, "index": 0.8}
    laws = [
        ({"law": "arrhenius", "reference": 1e-3, **arrhenius}, 1e-3),
        ({"law": "power_law", "consistency": 0.5, "index": 0.6}, 0.5),
        ({"law": "bingham", "plastic_viscosity": 0.1, "yield_stress": 5.0}, 0.1),
        ({"law": "herschel_bulkley", "consistency": 0.3, "index": 1.4, "yield_stress": 0.0}, 0.3),
        ({"law": "cross", "zero_shear": 1.0, "infinite_shear": 1e-3, **cross}, 1.0),
        ({"law": "cross", "zero_shear": 1e-3, "infinite_shear": 2.0, **cross}, 2.0),
    ]
    for law, expected in laws:
        mat = fluid(law)
        assert mat.viscosity_law == law["law"]
        assert mat.reference_viscosity() == expected, law
        assert fluid({**law, "max": 7.0}).reference_viscosity() == 7.0  # max wins
    table = {"law": "table", "of": "temperature", "file": "mu.csv"}
    with pytest.raises(ValueError, match="table_values"):
        fluid(table).reference_viscosity()
    assert fluid(table).reference_viscosity([1e-3, 0.5, 2e-2]) == 0.5
    assert fluid({**table, "max": 3.0}).reference_viscosity() == 3.0


def test_a_law_built_in_code():
    from sphcli.case.materials import BinghamViscosity, PowerLawViscosity

    mat = FluidMaterial(
        density=1000.0,
        viscosity=PowerLawViscosity(consistency=0.5, index=0.6, max=10.0),
        sound_speed=10.0,
    )
    assert mat.viscosity_law == "power_law" and mat.reference_viscosity() == 10.0
    assert BinghamViscosity(plastic_viscosity=0.1, yield_stress=1.0).regularisation == 1000.0


def test_phase_change_needs_thermal_in_code():
    from pydantic import ValidationError

    with pytest.raises(ValidationError, match="phase_change needs a thermal key"):
        FluidMaterial(
            density=1000.0,
            viscosity=1e-3,
            sound_speed=10.0,
            phase_change={"latent_heat": 1.0, "solidus": 900.0, "liquidus": 910.0},
        )


@pytest.mark.parametrize(
    ("thermal", "kind"),
    [
        ({"temperature": 400.0}, "held"),
        ({"adiabatic": True}, "adiabatic"),
        ({}, "adiabatic"),
        ({"heat_transfer_coefficient": 10.0, "temperature": 400.0}, "heat_transfer"),
        (
            {
                "conductivity": 30.0,
                "specific_heat": 500.0,
                "density": 7800.0,
                "initial_temperature": 400.0,
                "depth": 0.01,
            },
            "conducting",
        ),
    ],
)
def test_wall_thermal_form_is_told_by_its_keys(thermal, kind):
    data = minimal()
    data["materials"]["water"]["thermal"] = {"conductivity": 0.6, "specific_heat": 4180.0}
    data["bodies"][0]["initial"] = {"temperature": 300.0}
    data["bodies"].append(
        {
            "name": "tank",
            "role": "wall",
            "shape": {"type": "box", "min": [0, 0], "max": [1, 1]},
            "thermal": thermal,
        }
    )
    case = case_from_dict(data)
    assert case.bodies[1].thermal.kind == kind
    # the dumped case loads again as the same form
    again = case_from_dict(case.model_dump(mode="json", exclude_none=True))
    assert again.bodies[1].thermal == case.bodies[1].thermal


def test_heat_off_allows_viscosity_fields_of_a_law_and_no_wall_thermal():
    data = minimal(
        output={"interval": 0.01, "fields": ["velocity", "viscosity", "shear_rate"]},
        probes=[{"name": "p", "type": "point", "position": [0.5, 0.5], "fields": ["viscosity"]}],
    )
    # viscosity fields need a viscosity law (a Newtonian case is refused: bad_cases)
    data["materials"]["water"]["viscosity"] = {
        "law": "power_law",
        "consistency": 1e-3,
        "index": 0.8,
    }
    data["bodies"].append(
        {"name": "tank", "role": "wall", "shape": {"type": "box", "min": [0, 0], "max": [1, 1]}}
    )
    case = case_from_dict(data)
    assert case.bodies[1].thermal is None  # adiabatic; None keeps old dumps unchanged
    assert case.output.fields == ["velocity", "viscosity", "shear_rate"]


def test_heat_errors_name_the_key():
    data = minimal()
    data["materials"]["water"]["thermal"] = {"conductivity": 0.6, "specific_heat": 4180.0}
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == "bodies[0].initial.temperature"
    assert "material 'water' has thermal: give the initial temperature [K]" in info.value.message
    data["bodies"][0]["initial"] = {"temperature": 0.0}
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == "bodies[0].initial.temperature"
    assert info.value.message == "must be greater than 0 K (given: 0)"
    data["bodies"][0]["initial"] = {"temperature": 300.0}
    data["bodies"][0]["thermal"] = {"temperature": 300.0}
    with pytest.raises(CaseError) as info:
        case_from_dict(data)
    assert info.value.path == "bodies[0].thermal"
    assert "only allowed on wall bodies" in info.value.message


def test_field_names_live_in_one_place():
    from sphcli.case import heat, models

    assert models.THERMAL_FIELDS is heat.THERMAL_FIELDS
    assert set(models.THERMAL_FIELDS) <= set(models.PHYSICS_FIELDS)
    for names in (models.FIELDS, models.PROBE_FIELDS):
        assert set(models.PHYSICS_FIELDS) <= set(names)
    assert models.FIELDS[:7] == (
        "velocity",
        "pressure",
        "density",
        "material",
        "mass",
        "body",
        "id",
    )
    schema = case_json_schema()["$defs"]
    assert schema["Output"]["properties"]["fields"]["items"]["enum"] == list(models.FIELDS)
    assert schema["PointProbe"]["properties"]["fields"]["items"]["enum"] == list(
        models.PROBE_FIELDS
    )


def test_materials_are_importable_from_models():
    from sphcli.case import materials, models

    assert models.FluidMaterial is materials.FluidMaterial
    assert models.TaitEOS is materials.TaitEOS


def test_schema_describes_heat_keys():
    defs = case_json_schema()["$defs"]
    assert "[W/m/K]" in defs["ThermalProperties"]["properties"]["conductivity"]["description"]
    assert "[J/kg]" in defs["PhaseChange"]["properties"]["latent_heat"]["description"]
    assert "[Pa s]" in defs["FluidMaterial"]["properties"]["viscosity"]["description"]
    assert defs["PowerLawViscosity"]["properties"]["index"]["maximum"] == 2
    assert defs["WallAdiabatic"]["properties"]["adiabatic"]["const"] is True
    assert "[K]" in defs["Initial"]["properties"]["temperature"]["description"]
    assert "[K]" in defs["Inlet"]["properties"]["temperature"]["description"]
