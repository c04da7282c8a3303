"""Bubble keys (CASE_FORMAT.md "Particulates and bubbles") and their checks that need
the whole case; physics/bubbles.py holds the physics (drag closures, added mass,
collisions, coalescence, breakup, emitters).

``bubble_checks`` runs in ``Case``'s model validator: a liquid (a fluid material with a
constant viscosity), emitter names unique, boxes of the case's dimension inside the
domain, stop after start, nucleation on wall bodies, ``row_spacing`` only in 2D.
``bubble_parameters`` turns the keys into physics/bubbles.BubbleParameters.

The emitter region is a box of its own model rather than models.BoxShape: models.py
imports this file, as it does case/moorings.py.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Literal

from pydantic import Field, model_validator

from sphcli.case.base import CaseModel, Loc, Name, NonNegativeFloat, PositiveFloat, Vector

if TYPE_CHECKING:
    from sphcli.case.models import Case
    from sphcli.physics.bubbles import BubbleParameters


class Gas(CaseModel):
    """The gas of the bubbles."""

    density: PositiveFloat = Field(description="gas density rho_g [kg/m^3] (air: 1.2)")
    surface_tension: PositiveFloat = Field(
        description="liquid-gas surface tension sigma [N/m] (air-water: 0.0728)"
    )


class EmitterBox(CaseModel):
    """An axis-aligned box where an emitter places its bubbles (uniformly)."""

    type: Literal["box"] = Field(default="box", description="region: box")
    min: Vector = Field(description="lower corner [m]")
    max: Vector = Field(description="upper corner [m]")


class BubbleEmitter(CaseModel):
    """A source of bubbles of one diameter, born at rest at a steady rate."""

    name: Name = Field(description="unique emitter name")
    region: EmitterBox = Field(description="where the bubbles are born (inside the domain)")
    rate: PositiveFloat = Field(
        description="bubbles per second [1/s] (2D: rows of spheres along z, bubbles.row_spacing)"
    )
    diameter: PositiveFloat = Field(description="bubble diameter at birth [m]")
    start: NonNegativeFloat = Field(default=0.0, description="first emission [s]; default 0")
    stop: PositiveFloat | None = Field(
        default=None, description="end of the emission [s]; default the end of the run"
    )

    @model_validator(mode="after")
    def _stop_after_start(self) -> BubbleEmitter:
        if self.stop is not None and not self.stop > self.start:
            raise ValueError(f"stop ({self.stop}) must be after start ({self.start})")
        return self


class Nucleation(CaseModel):
    """Nucleation sites on the surface of a wall body (a heater)."""

    body: Name = Field(description="the wall body whose surface nucleates bubbles")
    rate_per_area: PositiveFloat = Field(
        description="bubbles per second per unit area [1/(s m^2)] (2D: spheres per metre"
        " of wall and metre of depth, born as rows of bubbles.row_spacing)"
    )
    diameter: PositiveFloat = Field(description="bubble diameter at departure [m]")


class Bubbles(CaseModel):
    """Discrete gas bubbles (physics/bubbles.py): drag, buoyancy from the liquid's
    pressure gradient, added mass (C_am), collisions, coalescence and breakup; bubbles
    out of the liquid leave and are counted."""

    gas: Gas = Field(description="gas density and surface tension")
    drag: Literal["schiller_naumann", "tomiyama_pure", "tomiyama_contaminated"] = Field(
        default="tomiyama_pure",
        description="drag closure: schiller_naumann (rigid sphere), tomiyama_pure (clean"
        " water), tomiyama_contaminated (Tomiyama et al. 1998); default tomiyama_pure",
    )
    liquid: Name | None = Field(
        default=None,
        description="the fluid material the bubbles rise in (its density and constant"
        " viscosity); default the case's only fluid material",
    )
    emitters: list[BubbleEmitter] = Field(default_factory=list, description="bubble sources")
    nucleation: list[Nucleation] = Field(
        default_factory=list, description="nucleation sites on wall bodies"
    )
    coalescence: bool = Field(
        default=True, description="do touching, approaching bubbles merge? default true"
    )
    coalescence_velocity: PositiveFloat | None = Field(
        default=None,
        description="critical approach velocity [m/s]: only pairs approaching slower merge,"
        " faster ones bounce; default none (every touching pair merges)",
    )
    restitution: float = Field(
        default=0.5,
        gt=0.0,
        le=1.0,
        description="restitution of the bounces off other bubbles, walls and grains, in"
        " (0, 1] [-]; default 0.5",
    )
    breakup_weber: PositiveFloat | None = Field(
        default=None,
        description="critical Weber number rho_l |v - u|^2 d / sigma [-] above which a"
        " bubble splits in two; default none (no breakup)",
    )
    added_mass: NonNegativeFloat = Field(
        default=0.5, description="added-mass coefficient C_am [-]; default 0.5 (a sphere)"
    )
    seed: int = Field(
        default=0, ge=0, description="seed of the emitters' placement generator; default 0"
    )
    row_spacing: PositiveFloat | None = Field(
        default=None,
        description="2D only: each bubble stands for a row of spheres this far apart along"
        " z [m], so its drag on the liquid and its gas per metre of depth are those of"
        " 1 / row_spacing spheres (an emitter's rate is rows per second); default the"
        " particle spacing",
    )


def liquid_material(case: Case) -> tuple[str | None, str | None]:
    """(name of the bubbles' liquid, None) or (None, the reason there is none)."""
    bubbles = case.bubbles
    fluids = [name for name, m in case.materials.items() if m.type == "fluid"]
    if bubbles.liquid is not None:
        if bubbles.liquid not in fluids:
            return None, (
                f"{bubbles.liquid!r} is not a fluid material; fluid materials:"
                f" {', '.join(fluids) or 'none'}"
            )
        name = bubbles.liquid
    elif len(fluids) == 1:
        name = fluids[0]
    else:
        return None, (
            "bubbles need one fluid material to rise in: give liquid (fluid materials:"
            f" {', '.join(fluids) or 'none'})"
        )
    if not isinstance(case.materials[name].viscosity, int | float):
        return None, f"the liquid {name!r} needs a constant viscosity (a number) for the drag"
    return name, None


def bubble_checks(case: Case) -> list[tuple[Loc, str]]:
    """Whole-case checks of the bubbles (module docstring)."""
    bubbles = case.bubbles
    if bubbles is None:
        return []
    errors: list[tuple[Loc, str]] = []
    dim = case.dimensions
    if dim == 3 and bubbles.row_spacing is not None:
        errors.append(
            (
                ("bubbles", "row_spacing"),
                "row_spacing is for 2D cases only (there a bubble stands for a row of"
                " spheres along z); in 3D each bubble is one sphere: remove it",
            )
        )
    _, reason = liquid_material(case)
    if reason is not None:
        errors.append((("bubbles", "liquid"), reason))
    lo, hi = case.domain.min, case.domain.max
    seen: set[str] = set()
    for i, emitter in enumerate(bubbles.emitters):
        loc: Loc = ("bubbles", "emitters", i)
        if emitter.name in seen:
            errors.append((loc + ("name",), f"duplicate emitter name {emitter.name!r}"))
        seen.add(emitter.name)
        box = emitter.region
        sizes_ok = True
        for key in ("min", "max"):
            if len(getattr(box, key)) != dim:
                errors.append(
                    (
                        loc + ("region", key),
                        f"needs {dim} components in {dim}D (given {len(getattr(box, key))})",
                    )
                )
                sizes_ok = False
        if not sizes_ok or len(lo) != dim or len(hi) != dim:
            continue
        for k in range(dim):
            if not box.min[k] <= box.max[k]:
                errors.append((loc + ("region", "max"), "max must not be below min"))
                break
            if box.min[k] < lo[k] or box.max[k] > hi[k]:
                errors.append(
                    (
                        loc + ("region",),
                        f"emitter {emitter.name!r} lies outside the domain ({'xyz'[k]}:"
                        f" [{box.min[k]}, {box.max[k]}] not within [{lo[k]}, {hi[k]}])",
                    )
                )
                break
    walls = {b.name for b in case.bodies if b.role in ("wall", "rigid")}
    for i, site in enumerate(bubbles.nucleation):
        if site.body not in walls:
            errors.append(
                (
                    ("bubbles", "nucleation", i, "body"),
                    f"{site.body!r} is not a wall body; wall bodies:"
                    f" {', '.join(sorted(walls)) or 'none'}",
                )
            )
    return errors


def row_spacing(case: Case) -> float | None:
    """The spacing along z [m] of the row of spheres a 2D bubble stands for (``row_spacing``,
    default the particle spacing); None in 3D."""
    if case.dimensions == 3:
        return None
    spacing = case.bubbles.row_spacing
    return case.particles.spacing if spacing is None else spacing


def bubble_parameters(case: Case, sites: tuple = ()) -> BubbleParameters:
    """The physics/bubbles.BubbleParameters of a validated case with bubbles, the
    emitters' boxes padded to 3 components; ``sites`` are the NucleationSites of
    ``nucleation``, made at set-up from the wall particles (physics/bubbles.wall_sites),
    in its order."""
    from sphcli.physics.bubbles import BubbleParameters, Emitter

    b = case.bubbles
    dim = case.dimensions
    liquid = case.materials[liquid_material(case)[0]]
    gravity = list(case.gravity or [0.0] * dim) + [0.0] * (3 - dim)
    pad = [0.0] * (3 - dim)
    emitters = tuple(
        Emitter(
            name=e.name,
            lo=tuple(e.region.min + pad),
            hi=tuple(e.region.max + pad),
            rate=e.rate,
            diameter=e.diameter,
            start=e.start,
            stop=math.inf if e.stop is None else e.stop,
        )
        for e in b.emitters
    )
    return BubbleParameters(
        liquid_density=liquid.density,
        liquid_viscosity=float(liquid.viscosity),
        gas_density=b.gas.density,
        surface_tension=b.gas.surface_tension,
        gravity=tuple(gravity),
        closure=b.drag,
        dim=dim,
        added_mass=b.added_mass,
        coalescence=b.coalescence,
        coalescence_velocity=math.inf if b.coalescence_velocity is None else b.coalescence_velocity,
        restitution=b.restitution,
        breakup_weber=math.inf if b.breakup_weber is None else b.breakup_weber,
        row_spacing=row_spacing(case),
        emitters=emitters,
        sites=tuple(sites),
    )
