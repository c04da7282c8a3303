"""Mooring keys (CASE_FORMAT.md "Waves, rigid bodies, moorings") and their checks that
need the whole case: each line holds a free rigid body (its fairlead fixed to it) to a
fixed anchor; physics/mooring.py solves it with MoorDyn.

``mooring_checks`` runs in ``Case``'s model validator: unique names, a free rigid body,
points of the case's dimension, and the line checks of physics/mooring.check_line (a
slack line with no seabed, points below the seabed, ...).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from pydantic import Field

from sphcli.case.base import CaseModel, Loc, Name, PositiveFloat, Vector

if TYPE_CHECKING:
    from sphcli.case.models import Case


class Mooring(CaseModel):
    """A lumped-mass elastic cable from a fixed anchor to a fairlead on a rigid body."""

    name: Name = Field(description="unique mooring name")
    body: Name = Field(description="the free rigid body the fairlead is fixed to")
    fairlead: Vector = Field(description="fairlead [m], world coordinates at t = 0")
    anchor: Vector = Field(description="anchor [m], fixed")
    length: PositiveFloat = Field(description="unstretched length [m]")
    youngs_modulus: PositiveFloat = Field(description="Young's modulus E of the cable [Pa]")
    diameter: PositiveFloat = Field(
        description="diameter d [m]: EA = E pi d^2 / 4, and the buoyancy and drag"
    )
    mass_per_length: PositiveFloat = Field(
        description="dry mass per length [kg/m]; the submerged weight follows with d"
    )
    segments: int = Field(default=20, ge=1, description="lumped-mass segments; default 20")
    seabed: float | None = Field(
        default=None,
        description="seabed height [m] under the line, for catenaries resting on it;"
        " default none (the line must not be longer than the anchor-fairlead distance)",
    )
    width: PositiveFloat | None = Field(
        default=None,
        description="2D only: the spacing [m] of the real cables this line stands for"
        " along the third axis; the body, per metre of depth, takes the line's force"
        " divided by it; default 1 m",
    )


def mooring_checks(case: Case) -> list[tuple[Loc, str]]:
    """Whole-case checks of the moorings (module docstring)."""
    from sphcli.physics.mooring import check_line

    errors: list[tuple[Loc, str]] = []
    dim = case.dimensions
    free = {b.name for b in case.bodies if b.role == "rigid" and b.motion is None}
    seen: set[str] = set()
    for i, mooring in enumerate(case.moorings):
        loc: Loc = ("moorings", i)
        if mooring.name in seen:
            errors.append((loc + ("name",), f"duplicate mooring name {mooring.name!r}"))
        seen.add(mooring.name)
        if mooring.body not in free:
            errors.append(
                (
                    loc + ("body",),
                    f"{mooring.body!r} is not a free rigid body (a rigid body without a"
                    f" motion); free rigid bodies: {', '.join(sorted(free)) or 'none'}",
                )
            )
        bad_points = False
        for key in ("fairlead", "anchor"):
            point = getattr(mooring, key)
            if len(point) != dim:
                errors.append(
                    (loc + (key,), f"needs {dim} components in {dim}D (given {len(point)})")
                )
                bad_points = True
        if dim == 3 and mooring.width is not None:
            errors.append((loc + ("width",), "width is for 2D cases only"))
        if not bad_points:
            errors += [(loc, message) for message in check_line(mooring_line(mooring), dim)]
    return errors


def mooring_line(mooring: Mooring):
    """The physics/mooring.MooringLine of a case's mooring."""
    from sphcli.physics.mooring import MooringLine

    return MooringLine(
        name=mooring.name,
        body=mooring.body,
        fairlead=tuple(mooring.fairlead),
        anchor=tuple(mooring.anchor),
        length=mooring.length,
        youngs_modulus=mooring.youngs_modulus,
        diameter=mooring.diameter,
        mass_per_length=mooring.mass_per_length,
        segments=mooring.segments,
        seabed=mooring.seabed,
    )
