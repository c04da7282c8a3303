"""The corpus of broken cases: every one must be refused with a clear ``CaseError``.

Each ``*.yaml`` file here opens with ``# expect: <fragment>``: the fragment that the
error message must contain (usually the key path and the gist of the message). Files
without such a line (binary data) are listed in ``EXTRA``. ``BAD_OVERRIDES`` are
``--set`` overrides that break the good case ``tests/data/good_case.yaml`` (no heat),
``BAD_THERMAL_OVERRIDES`` those that break ``tests/data/good_thermal_case.yaml`` (heat,
phase change and viscosity laws).

``BAD_CASES`` is a list of ``pytest.param(path, overrides, fragment, id=name)``; the
CLI tests can reuse it (``sphcli validate PATH --set ...`` must exit 2 and print the
fragment). Load it by path::

    spec = importlib.util.spec_from_file_location("bad_cases", DIR / "__init__.py")
"""

from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
GOOD_CASE = HERE.parent / "good_case.yaml"
THERMAL_CASE = HERE.parent / "good_thermal_case.yaml"

EXTRA = {
    "binary_garbage.bin": "not a text (UTF-8) file",
}

BAD_OVERRIDES = [
    ("override_unknown_key", ["time.endd=1"], "unknown key 'endd' in time (did you mean 'end'?)"),
    ("override_unknown_entry", ["materials.watr.density=1"], "no entry 'watr' in materials"),
    ("override_bad_value", ["particles.spacing=abc"], "particles.spacing: expected a number"),
    ("override_negative", ["time.end=-1"], "(from --set time.end=-1)"),
    ("override_no_equals", ["time.end"], "is not of the form key.path=value"),
    ("override_index_range", ["bodies[9].name=x"], "index 9 out of range"),
    ("override_into_scalar", ["time.end.x=1"], "time.end is a value, not a mapping"),
    ("override_bad_yaml", ["gravity=[0, -9.81"], "is not valid YAML"),
    (
        "override_wrong_shape_key",
        ["bodies.3.shape.min=[0, 0]"],
        "unknown key 'min' in bodies[3].shape (allowed: type, center, radius)",
    ),
    # heat keys where heat is off (no material of good_case.yaml has thermal)
    (
        "heat_off_output_field",
        ["output.fields=[velocity, temperature]"],
        "output.fields[1]: field 'temperature' needs heat, but heat is off: no material has a"
        " thermal key",
    ),
    (
        "heat_off_probe_field",
        ["probes[1].fields=[pressure, enthalpy]"],
        "probes[1].fields[1]: field 'enthalpy' needs heat, but heat is off",
    ),
    (
        "heat_off_solid_fraction_field",
        ["output.fields=[solid_fraction]"],
        "output.fields[0]: field 'solid_fraction' needs heat",
    ),
    (
        "newtonian_viscosity_field",
        ["output.fields=[velocity, viscosity]"],
        "output.fields[1]: field 'viscosity' needs a viscosity law",
    ),
    (
        "heat_off_initial_temperature",
        ["bodies[0].initial.temperature=300"],
        "bodies[0].initial.temperature: material 'water' has no thermal key: its temperature"
        " is not computed",
    ),
    (
        "heat_off_inlet_temperature",
        ["inlets[0].temperature=300"],
        "inlets[0].temperature: material 'water' has no thermal key",
    ),
]

BAD_THERMAL_OVERRIDES = [
    # viscosity laws (materials: aluminium arrhenius, alloy table, paste herschel_bulkley)
    (
        "viscosity_not_a_number",
        ["materials.paste.viscosity=thick"],
        "materials.paste.viscosity: expected a number (given: 'thick')",
    ),
    (
        "herschel_bulkley_negative_yield_stress",
        ["materials.paste.viscosity.yield_stress=-5"],
        "materials.paste.viscosity.yield_stress: must be greater than or equal to 0 (given: -5)",
    ),
    (
        "bingham_negative_yield_stress",
        ["materials.paste.viscosity={law: bingham, plastic_viscosity: 0.1, yield_stress: -1.0}"],
        "materials.paste.viscosity.yield_stress: must be greater than or equal to 0",
    ),
    (
        "power_law_index_above_2",
        ["materials.paste.viscosity={law: power_law, consistency: 0.5, index: 2.5}"],
        "materials.paste.viscosity.index: must be less than or equal to 2 (given: 2.5)",
    ),
    (
        "herschel_bulkley_index_zero",
        ["materials.paste.viscosity.index=0"],
        "materials.paste.viscosity.index: must be greater than 0 (given: 0)",
    ),
    (
        "bingham_regularisation_zero",
        [
            "materials.paste.viscosity={law: bingham, plastic_viscosity: 0.1, yield_stress: 5.0,"
            " regularisation: 0}"
        ],
        "materials.paste.viscosity.regularisation: must be greater than 0",
    ),
    (
        "cross_negative_infinite_shear",
        [
            "materials.paste.viscosity={law: cross, zero_shear: 1.0, infinite_shear: -1.0,"
            " time_constant: 0.1, index: 0.8}"
        ],
        "materials.paste.viscosity.infinite_shear: must be greater than or equal to 0",
    ),
    (
        "arrhenius_zero_reference_temperature",
        ["materials.aluminium.viscosity.reference_temperature=0"],
        "materials.aluminium.viscosity.reference_temperature: must be greater than 0",
    ),
    (
        "viscosity_min_above_max",
        ["materials.paste.viscosity.min=20"],
        "materials.paste.viscosity: min (20) must not exceed max (10)",
    ),
    (
        "viscosity_max_zero",
        ["materials.paste.viscosity.max=0"],
        "materials.paste.viscosity.max: must be greater than 0",
    ),
    (
        "viscosity_unknown_law",
        ["materials.paste.viscosity.law=bingam"],
        "materials.paste.viscosity: unknown law 'bingam'; expected one of arrhenius, power_law,"
        " bingham, herschel_bulkley, cross, table; did you mean 'bingham'?",
    ),
    (
        "viscosity_law_missing",
        ["materials.paste.viscosity={consistency: 0.5, index: 0.6}"],
        "materials.paste.viscosity: missing key 'law' (it selects the kind)",
    ),
    (
        "viscosity_law_unknown_key",
        ["materials.paste.viscosity={law: power_law, consistncy: 0.5, index: 0.6}"],
        "materials.paste.viscosity.consistncy: unknown key 'consistncy' (did you mean"
        " 'consistency'?)",
    ),
    (
        "viscosity_table_of_shear_rate",
        ["materials.alloy.viscosity.of=shear_rate"],
        "materials.alloy.viscosity.of: must be one of temperature (given: 'shear_rate')",
    ),
    (
        "viscosity_table_missing_file",
        ["materials.alloy.viscosity.file=property_tables/no_such.csv"],
        "materials.alloy.viscosity.file: file not found",
    ),
    # thermal
    (
        "thermal_zero_conductivity",
        ["materials.aluminium.thermal.conductivity=0"],
        "materials.aluminium.thermal.conductivity: must be greater than 0 (given: 0)",
    ),
    (
        "thermal_negative_specific_heat",
        ["materials.aluminium.thermal.specific_heat=-1"],
        "materials.aluminium.thermal.specific_heat: must be greater than 0 (given: -1)",
    ),
    (
        "thermal_specific_heat_not_a_number",
        ["materials.aluminium.thermal.specific_heat=much"],
        "materials.aluminium.thermal.specific_heat: expected a number (given: 'much')",
    ),
    (
        "thermal_specific_heat_table_missing",
        ["materials.alloy.thermal.specific_heat.file=property_tables/no_such.csv"],
        "materials.alloy.thermal.specific_heat.file: file not found",
    ),
    (
        "thermal_missing_conductivity",
        ["materials.aluminium.thermal={specific_heat: 1180.0}"],
        "materials.aluminium.thermal.conductivity: required key is missing",
    ),
    # phase change
    (
        "phase_change_solidus_above_liquidus",
        ["materials.aluminium.phase_change.solidus=940"],
        "materials.aluminium.phase_change: solidus (940 K) must be below liquidus (933 K)",
    ),
    (
        "phase_change_solidus_equals_liquidus",
        ["materials.aluminium.phase_change.solidus=933"],
        "materials.aluminium.phase_change: solidus (933 K) must be below liquidus (933 K)",
    ),
    (
        "phase_change_without_thermal",
        ["materials.aluminium.thermal="],
        "materials.aluminium: phase_change needs a thermal key (conductivity, specific_heat) on"
        " the same material",
    ),
    (
        "phase_change_negative_latent_heat",
        ["materials.aluminium.phase_change.latent_heat=-1"],
        "materials.aluminium.phase_change.latent_heat: must be greater than or equal to 0",
    ),
    (
        "phase_change_solid_fraction_typo",
        ["materials.aluminium.phase_change.solid_fraction=lineer"],
        "materials.aluminium.phase_change.solid_fraction: must be one of linear (given:"
        " 'lineer'); did you mean 'linear'?",
    ),
    (
        "phase_change_solid_fraction_table_missing",
        ["materials.alloy.phase_change.solid_fraction.file=no_such.csv"],
        "materials.alloy.phase_change.solid_fraction.file: file not found",
    ),
    (
        "phase_change_mushy_factor_below_1",
        ["materials.aluminium.phase_change.mushy_viscosity_factor=0.5"],
        "materials.aluminium.phase_change.mushy_viscosity_factor: must be greater than or equal"
        " to 1",
    ),
    (
        "phase_change_rigid_above_1",
        ["materials.aluminium.phase_change.rigid_above=1.5"],
        "materials.aluminium.phase_change.rigid_above: must be less than or equal to 1",
    ),
    (
        "phase_change_rigid_above_0",
        ["materials.aluminium.phase_change.rigid_above=0"],
        "materials.aluminium.phase_change.rigid_above: must be greater than 0",
    ),
    # temperatures of bodies and inlets
    (
        "initial_temperature_missing",
        ["bodies[0].initial={}"],
        "bodies[0].initial.temperature: material 'aluminium' has thermal: give the initial"
        " temperature [K]",
    ),
    (
        "initial_temperature_negative",
        ["bodies[0].initial.temperature=-3"],
        "bodies[0].initial.temperature: must be greater than 0 K (given: -3)",
    ),
    (
        "initial_temperature_bad_expression",
        ["bodies[1].initial.temperature=930 + q"],
        "bodies[1].initial.temperature: unknown name 'q' in expression '930 + q'",
    ),
    (
        "initial_temperature_on_wall",
        ["bodies[4].initial={temperature: 300}"],
        "bodies[4].initial.temperature: a wall body has no material: a wall's thermal key sets"
        " its temperature",
    ),
    (
        "inlet_temperature_missing",
        ["inlets[0].temperature="],
        "inlets[0].temperature: material 'aluminium' has thermal: give the temperature [K] of"
        " the entering fluid",
    ),
    (
        "inlet_temperature_zero",
        ["inlets[0].temperature=0"],
        "inlets[0].temperature: must be greater than 0 (given: 0)",
    ),
    # wall thermal conditions (bodies 3 die: conducting, 4 chill: held, 5 lid: heat
    # transfer, 6 pin: adiabatic)
    (
        "wall_thermal_on_fluid_body",
        ["bodies[0].thermal={temperature: 473.0}"],
        "bodies[0].thermal: thermal is only allowed on wall bodies (this one is a fluid body)",
    ),
    (
        "wall_thermal_unknown_form",
        ["bodies[4].thermal={temperatur: 473.0}"],
        "bodies[4].thermal: expected one of {temperature: T} (held), {adiabatic: true},"
        " {heat_transfer_coefficient: h, temperature: T}, or a conducting die",
    ),
    (
        "wall_thermal_a_number",
        ["bodies[4].thermal=473.0"],
        "bodies[4].thermal: expected one of {temperature: T} (held)",
    ),
    (
        "wall_thermal_held_negative",
        ["bodies[4].thermal.temperature=-473"],
        "bodies[4].thermal.temperature: must be greater than 0 (given: -473)",
    ),
    (
        "wall_thermal_heat_transfer_negative",
        ["bodies[5].thermal.heat_transfer_coefficient=-2"],
        "bodies[5].thermal.heat_transfer_coefficient: must be greater than 0 (given: -2)",
    ),
    (
        "wall_thermal_heat_transfer_without_temperature",
        ["bodies[5].thermal={heat_transfer_coefficient: 2.0e3}"],
        "bodies[5].thermal.temperature: required key is missing",
    ),
    (
        "wall_thermal_adiabatic_false",
        ["bodies[6].thermal.adiabatic=false"],
        "bodies[6].thermal.adiabatic: must be true",
    ),
    (
        "wall_thermal_mixed_forms",
        ["bodies[6].thermal={adiabatic: true, temperature: 473.0}"],
        "bodies[6].thermal.temperature: unknown key 'temperature' (allowed: adiabatic)",
    ),
    (
        "wall_thermal_die_without_depth",
        [
            "bodies[3].thermal={conductivity: 30.0, specific_heat: 500.0, density: 7800.0,"
            " initial_temperature: 473.0}"
        ],
        "bodies[3].thermal.depth: required key is missing",
    ),
    (
        "wall_thermal_die_typo",
        ["bodies[3].thermal.conductivty=30"],
        "bodies[3].thermal.conductivty: unknown key 'conductivty' (did you mean 'conductivity'?)",
    ),
    # fields
    (
        "probe_field_typo",
        ["probes[0].fields=[temprature]"],
        "probes[0].fields[0]: must be one of pressure, density, velocity, temperature",
    ),
]


def expected_fragment(path: Path) -> str:
    """The ``# expect:`` fragment of a corpus file."""
    if path.name in EXTRA:
        return EXTRA[path.name]
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    prefix = "# expect: "
    if not first.startswith(prefix):
        raise ValueError(f"{path} does not open with '{prefix}<fragment>'")
    return first[len(prefix) :].strip()


def _collect() -> list:
    params = []
    for path in sorted(HERE.iterdir()):
        if path.suffix == ".yaml" or path.name in EXTRA:
            params.append(pytest.param(path, [], expected_fragment(path), id=path.stem))
    for name, overrides, fragment in BAD_OVERRIDES:
        params.append(pytest.param(GOOD_CASE, overrides, fragment, id=name))
    for name, overrides, fragment in BAD_THERMAL_OVERRIDES:
        params.append(pytest.param(THERMAL_CASE, overrides, fragment, id=name))
    return params


BAD_CASES = _collect()
