"""Loading case files: YAML, lines in messages, overrides, dump round trip."""

import shutil
from pathlib import Path

import pytest
import yaml

from sphcli.case import (
    CaseError,
    apply_overrides,
    case_data,
    case_from_dict,
    case_hash,
    dump_case,
    load_case,
)

ROOT = Path(__file__).resolve().parents[2]
GOOD = ROOT / "tests" / "data" / "good_case.yaml"
DAM_BREAK = ROOT / "cases" / "dam_break_2d.yaml"
THERMAL = ROOT / "tests" / "data" / "good_thermal_case.yaml"


def test_dam_break_loads_as_documented():
    case = load_case(DAM_BREAK)
    assert case.name == "dam_break_2d"
    assert case.dimensions == 2
    assert case.particles.spacing == 0.004
    assert case.h == pytest.approx(0.006)
    assert case.materials["water"].resolved_sound_speed() == 25.0
    assert [b.name for b in case.bodies] == ["column", "tank"]
    assert case.bodies[1].open_faces == ["+y"]
    assert case.time.end == 0.6 and case.time.dt_max == 1e-3
    assert case.output.directory == "runs/dam_break_2d"
    assert [p.name for p in case.probes] == ["front", "p_wall", "h_mid"]
    assert case.source_path == DAM_BREAK
    assert case.base_dir == DAM_BREAK.parent.resolve()


def test_dam_break_opens_with_schema_comment():
    first = DAM_BREAK.read_text().splitlines()[0]
    assert first == "# yaml-language-server: $schema=../schemas/case.schema.json"


@pytest.mark.parametrize("path", [DAM_BREAK, GOOD])
def test_dump_round_trip(path, tmp_path):
    case = load_case(path)
    text = dump_case(case)
    again_path = tmp_path / "case.yaml"
    again_path.write_text(text)
    again = load_case(again_path)
    assert again.model_dump() == case.model_dump()
    assert case_hash(again) == case_hash(case)
    assert dump_case(again) == text


def test_dump_resolves_files(tmp_path):
    shutil.copy(GOOD, tmp_path / "case.yaml")
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "drum.stl").write_text("solid x\nendsolid x\n")
    case = load_case(
        tmp_path / "case.yaml",
        ["bodies[1].shape={type: mesh, file: meshes/drum.stl}", "bodies[1].open_faces=[]"],
    )
    assert case.bodies[1].shape.file == "meshes/drum.stl"
    data = yaml.safe_load(dump_case(case))
    assert data["bodies"][1]["shape"]["file"] == str(tmp_path.resolve() / "meshes" / "drum.stl")
    assert case_data(case)["bodies"][1]["shape"]["file"] == "meshes/drum.stl"
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "case.yaml").write_text(dump_case(case))
    load_case(run_dir / "case.yaml")  # the mesh is found from elsewhere


def test_thermal_dump_round_trip(tmp_path):
    shutil.copytree(THERMAL.parent / "property_tables", tmp_path / "property_tables")
    case = load_case(THERMAL)
    text = dump_case(case, resolve_files=False)
    (tmp_path / "case.yaml").write_text(text)
    again = load_case(tmp_path / "case.yaml")
    assert again.model_dump() == case.model_dump()
    assert case_hash(again) == case_hash(case)
    assert dump_case(again, resolve_files=False) == text
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "case.yaml").write_text(dump_case(case))
    from_run = load_case(run_dir / "case.yaml")  # the tables are found from elsewhere
    assert from_run.materials["alloy"].viscosity.file == str(
        THERMAL.parent.resolve() / "property_tables" / "mu_of_T.csv"
    )


def test_dump_resolves_table_files():
    case = load_case(THERMAL)
    data = yaml.safe_load(dump_case(case))
    alloy = data["materials"]["alloy"]
    tables = THERMAL.parent.resolve() / "property_tables"
    assert alloy["viscosity"]["file"] == str(tables / "mu_of_T.csv")
    assert alloy["thermal"]["specific_heat"]["file"] == str(tables / "c_of_T.csv")
    assert alloy["phase_change"]["solid_fraction"]["file"] == str(tables / "fs_of_T.csv")
    assert case_data(case)["materials"]["alloy"]["viscosity"]["file"] == (
        "property_tables/mu_of_T.csv"
    )


def test_overrides_reach_into_viscosity_laws():
    case = load_case(THERMAL, ["materials.paste.viscosity.consistency=0.7"])
    assert case.materials["paste"].viscosity.consistency == 0.7
    case = load_case(
        THERMAL, ["materials.paste.viscosity={law: power_law, consistency: 2, index: 1}"]
    )
    assert case.materials["paste"].viscosity_law == "power_law"
    with pytest.raises(CaseError, match="unknown key 'consistncy' in materials.paste.viscosity"):
        load_case(THERMAL, ["materials.paste.viscosity.consistncy=0.7"])


def test_hash_changes_with_content():
    a = load_case(GOOD)
    b = load_case(GOOD, ["time.end=0.2"])
    assert case_hash(a) != case_hash(b)
    assert len(case_hash(a)) == 64


@pytest.mark.parametrize(
    ("override", "check"),
    [
        ("materials.water.viscosity=1e-2", lambda c: c.materials["water"].viscosity == 0.01),
        ("bodies[3].shape.radius=0.1", lambda c: c.bodies[3].shape.radius == 0.1),
        ("bodies.3.shape.radius=0.1", lambda c: c.bodies[3].shape.radius == 0.1),
        ("time.end=0.2", lambda c: c.time.end == 0.2),
        ("time.end=1", lambda c: c.time.end == 1.0 and isinstance(c.time.end, float)),
        ("gravity=[0, -1]", lambda c: c.gravity == [0.0, -1.0]),
        (
            "numerics.integrator=predictor_corrector",
            lambda c: c.numerics.integrator == "predictor_corrector",
        ),
        ("time.dt_min=1e-9", lambda c: c.time.dt_min == 1e-9),
        ("checkpoint.keep=5", lambda c: c.checkpoint.keep == 5),
        (
            "bodies[0].initial.velocity=['x*y', 0]",
            lambda c: c.bodies[0].initial.velocity == ["x*y", 0.0],
        ),
        ("name=renamed", lambda c: c.name == "renamed" and c.output.directory == "runs/renamed"),
        ("bodies[-1].name=last", lambda c: c.bodies[3].name == "last"),
        ("output.directory=runs/x", lambda c: c.output.directory == "runs/x"),
    ],
)
def test_overrides_are_typed(override, check):
    assert check(load_case(GOOD, [override]))


def test_override_into_absent_section():
    data = yaml.safe_load(GOOD.read_text())
    assert "numerics" not in data
    out = apply_overrides(data, ["numerics.artificial_viscosity=0.05"])
    assert out["numerics"] == {"artificial_viscosity": 0.05}
    assert "numerics" not in data  # the input is not changed


def test_override_errors_name_the_override():
    with pytest.raises(CaseError) as info:
        load_case(GOOD, ["particles.spacing=-3"])
    assert info.value.path == "particles.spacing"
    assert "(from --set particles.spacing=-3)" in str(info.value)


def test_override_unknown_path_suggests():
    with pytest.raises(CaseError, match="did you mean 'spacing'"):
        apply_overrides(yaml.safe_load(GOOD.read_text()), ["particles.spacng=0.1"])


def test_unknown_key_lists_allowed_when_nothing_is_close(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("cfl: 0.25", "zzzz: 0.25"))
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert "time.zzzz: unknown key 'zzzz' (allowed: end, cfl, dt_max, dt_min)" in str(info.value)
    assert info.value.line == 33


def test_case_from_dict_refuses_non_mappings():
    for data in (None, [], "x", 3):
        with pytest.raises(CaseError, match="a case is a mapping"):
            case_from_dict(data)


def test_yaml_floats_without_dot(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("dt_max: 1.0e-3", "dt_max: 1e-3"))
    assert load_case(path).time.dt_max == 1e-3


def test_recursive_alias_is_an_error(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("gravity: [0.0, -9.81]", "gravity: &g [0.0, *g]"))
    with pytest.raises(CaseError):
        load_case(path)


def test_error_str_is_one_line_per_problem(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("radius: 0.05", "radius: -0.1"))
    with pytest.raises(CaseError) as info:
        load_case(path)
    err = info.value
    assert str(err) == f"{path}:30: bodies[3].shape.radius: must be greater than 0 (given: -0.1)"
    assert (err.file, err.line, err.path) == (str(path), 30, "bodies[3].shape.radius")


def test_memory_check_counts_the_neighbour_grid(tmp_path):
    """A domain far larger than its bodies is refused for its grid's memory, and the
    estimate's cell count is the solver's (``estimate.grid_cells``)."""
    from sphcli.case.estimate import grid_cells
    from sphcli.setup import build_simulation

    case = load_case(GOOD)
    assert grid_cells(case) == build_simulation(case).grid.total
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("max: [1.1, 1.1]}", "max: [1.0e4, 1.0e4]}"))
    with pytest.raises(CaseError, match="neighbour grid of .* cells") as info:
        load_case(path)
    assert info.value.path == "particles.spacing"
    assert "a domain closer to the bodies" in str(info.value)


def test_memory_check_can_be_skipped(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(GOOD.read_text().replace("spacing: 0.02", "spacing: 1.0e-7"))
    with pytest.raises(CaseError, match="particles.spacing: about"):
        load_case(path)
    assert load_case(path, check_resources=False).particles.spacing == 1e-7
