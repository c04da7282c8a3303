"""Heat keys outside the materials: the thermal conditions of walls, and the checks
of heat that need the whole case.

Heat is on when a material has ``thermal`` (``materials.py``). Then a wall body may
carry ``thermal`` in one of four forms, told apart by their keys (the contract has no
``type`` key; ``kind`` names the form): held ``{temperature}``, adiabatic
``{adiabatic: true}`` (also a wall without the key: ``thermal`` stays None),
``{heat_transfer_coefficient, temperature}`` and a conducting die ``{conductivity,
specific_heat, density, initial_temperature, depth}``. ``heat_checks`` runs in
``Case``'s model validator: every body and inlet of a material with ``thermal`` has a
temperature, and heat keys (wall ``thermal``, temperature fields) need heat on.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Union

from pydantic import BaseModel, Discriminator, Field, Tag, field_validator

from sphcli.case.base import CaseModel, Loc, PositiveFloat

if TYPE_CHECKING:
    from sphcli.case.models import Case

#: frame and probe fields that exist only when heat is on
THERMAL_FIELDS = ("temperature", "enthalpy", "solid_fraction")

# ---------------------------------------------------------------------------- walls


class WallHeldTemperature(CaseModel):
    """A wall held at a temperature (Dirichlet): its particles keep T_wall."""

    kind: ClassVar[str] = "held"
    temperature: PositiveFloat = Field(description="wall temperature T_wall [K]")


class WallAdiabatic(CaseModel):
    """An insulated wall: no heat through it (also the default without ``thermal``)."""

    kind: ClassVar[str] = "adiabatic"
    adiabatic: bool = Field(
        default=True,
        description="true: no heat flux through the wall",
        json_schema_extra={"const": True},
    )

    @field_validator("adiabatic")
    @classmethod
    def _true(cls, value: bool) -> bool:
        if not value:
            raise ValueError(
                "must be true (a wall that is not adiabatic takes temperature (held),"
                " heat_transfer_coefficient and temperature, or a conducting die's keys)"
            )
        return value


class WallHeatTransfer(CaseModel):
    """Heat exchange with a wall at a fixed temperature: q = h (T - T_wall) [W/m^2],
    from the fluid into the wall."""

    kind: ClassVar[str] = "heat_transfer"
    heat_transfer_coefficient: PositiveFloat = Field(
        description="heat transfer coefficient h [W/m^2/K]"
    )
    temperature: PositiveFloat = Field(description="wall temperature T_wall [K]")


class WallConductingDie(CaseModel):
    """A conducting die: its wall particles carry a temperature that the heat from the
    fluid raises, conducting within the die (it heats up)."""

    kind: ClassVar[str] = "conducting"
    conductivity: PositiveFloat = Field(description="die thermal conductivity k [W/m/K]")
    specific_heat: PositiveFloat = Field(description="die specific heat capacity c [J/kg/K]")
    density: PositiveFloat = Field(description="die density [kg/m^3]")
    initial_temperature: PositiveFloat = Field(description="die temperature at t = 0 [K]")
    depth: PositiveFloat = Field(
        description="depth of die behind the surface that its wall particles stand for [m]"
    )


_WALL_THERMAL_FORMS = (
    ("adiabatic", ("adiabatic",)),
    ("heat_transfer", ("heat_transfer_coefficient",)),
    ("conducting", tuple(WallConductingDie.model_fields)),
    ("held", ("temperature",)),
)


def _wall_thermal_form(value: Any) -> str | None:
    """The form of a wall's ``thermal`` mapping, from the keys it has (no ``type`` key).

    The tags are ``form:<kind>``: a tag lands in pydantic's error locations, and one
    that is also a key (``adiabatic``) would be mistaken for it in the key path.
    """
    if isinstance(value, BaseModel):
        kind = getattr(value, "kind", None)
        return None if kind is None else f"form:{kind}"
    if isinstance(value, dict):
        if not value:
            return "form:adiabatic"  # {} is {adiabatic: true}, as the schema reads it
        for form, keys in _WALL_THERMAL_FORMS:
            if any(key in value for key in keys):
                return f"form:{form}"
    return None


WallThermal = Annotated[
    Union[  # noqa: UP007
        Annotated[WallHeldTemperature, Tag("form:held")],
        Annotated[WallAdiabatic, Tag("form:adiabatic")],
        Annotated[WallHeatTransfer, Tag("form:heat_transfer")],
        Annotated[WallConductingDie, Tag("form:conducting")],
    ],
    Discriminator(
        _wall_thermal_form,
        custom_error_type="wall_thermal_type",
        custom_error_message="expected one of {temperature: T} (held), {adiabatic: true},"
        " {heat_transfer_coefficient: h, temperature: T}, or a conducting die {conductivity,"
        " specific_heat, density, initial_temperature, depth}",
    ),
]


# ---------------------------------------------------------------------------- checks


def thermal_materials(case: Case) -> set[str]:
    """Names of the materials with ``thermal``: heat is on when there is one."""
    return {
        name for name, mat in case.materials.items() if getattr(mat, "thermal", None) is not None
    }


def _temperature_issue(case: Case, material: str, given: bool, what: str) -> str | None:
    """What is wrong with the temperature of a body or inlet of ``material``, if anything."""
    if material not in case.materials:
        return None  # reported as an unknown material
    if material in thermal_materials(case):
        return None if given else f"material {material!r} has thermal: give {what}"
    if given:
        return (
            f"material {material!r} has no thermal key: its temperature is not computed (add"
            " thermal to the material, or remove this key)"
        )
    return None


def _temperature_checks(case: Case) -> list[tuple[Loc, str]]:
    """Bodies and inlets of a material with ``thermal`` have a temperature; others none."""
    errors: list[tuple[Loc, str]] = []
    for i, body in enumerate(case.bodies):
        loc: Loc = ("bodies", i, "initial", "temperature")
        given = body.initial.temperature is not None
        if body.material is not None:
            what = "the initial temperature [K] (a number or an expression in x, y, z)"
            issue = _temperature_issue(case, body.material, given, what)
        elif given:
            issue = f"a {body.role} body has no material: a wall's thermal key sets its temperature"
        else:
            issue = None
        if issue:
            errors.append((loc, issue))
    for i, inlet in enumerate(case.inlets):
        what = "the temperature [K] of the entering fluid"
        issue = _temperature_issue(case, inlet.material, inlet.temperature is not None, what)
        if issue:
            errors.append((("inlets", i, "temperature"), issue))
    return errors


_HEAT_OFF = "heat is off: no material has a thermal key"


def _wall_thermal_checks(case: Case) -> list[tuple[Loc, str]]:
    """A wall's ``thermal`` needs heat on."""
    if thermal_materials(case):
        return []
    return [
        (("bodies", i, "thermal"), f"{_HEAT_OFF} (add thermal to a material, or remove this key)")
        for i, body in enumerate(case.bodies)
        if body.thermal is not None
    ]


def _requested_fields(case: Case) -> list[tuple[Loc, str]]:
    """(key path, field name) of every frame field and point-probe field asked for."""
    requests: list[tuple[Loc, list[str]]] = [(("output", "fields"), case.output.fields)]
    for i, probe in enumerate(case.probes):
        if probe.type == "point":
            requests.append((("probes", i, "fields"), probe.fields))
    return [(loc + (j,), name) for loc, names in requests for j, name in enumerate(names)]


def _thermal_field_checks(case: Case) -> list[tuple[Loc, str]]:
    """Frame and probe fields of heat (temperature, ...) need heat on."""
    if thermal_materials(case):
        return []
    return [
        (loc, f"field {name!r} needs heat, but {_HEAT_OFF}")
        for loc, name in _requested_fields(case)
        if name in THERMAL_FIELDS
    ]


#: frame and probe fields of the viscosity laws (physics/rheology.py)
RHEOLOGY_FIELDS = ("viscosity", "shear_rate")


def has_viscosity_law(case: Case) -> bool:
    """A fluid material with a viscosity law, or a mushy zone that raises viscosity:
    then particles carry their own viscosity and shear rate (rheology_setup.py)."""
    for mat in case.materials.values():
        if getattr(mat, "type", "fluid") != "fluid":
            continue
        if not isinstance(mat.viscosity, int | float):
            return True
        pc = getattr(mat, "phase_change", None)
        if pc is not None and pc.mushy_viscosity_factor != 1.0:
            return True
    return False


def _rheology_field_checks(case: Case) -> list[tuple[Loc, str]]:
    """The viscosity and shear_rate fields exist only with a viscosity law."""
    if has_viscosity_law(case):
        return []
    return [
        (
            loc,
            f"field {name!r} needs a viscosity law (every material's viscosity is a"
            " constant number, which the case file already states)",
        )
        for loc, name in _requested_fields(case)
        if name in RHEOLOGY_FIELDS
    ]


def heat_checks(case: Case) -> list[tuple[Loc, str]]:
    """Whole-case checks of heat and viscosity laws: temperatures where heat is on, no
    heat keys where off, physics fields only where their physics is on."""
    return (
        _temperature_checks(case)
        + _wall_thermal_checks(case)
        + _thermal_field_checks(case)
        + _rheology_field_checks(case)
    )
