"""The case file as pydantic models (the contract of ``CASE_FORMAT.md``).

Attribute names are the YAML keys. Every model forbids unknown keys (with a "did you
mean" hint), every field says what it means and its unit, and discriminated unions on
``type`` select shapes, materials, motions and probes. Checks that need the whole case
(vector lengths against ``dimensions``, names that must exist or be unique) run in
``Case``'s model validator; their errors carry the key path of the offending entry.
The base model and field types are in ``base.py``, the material models (fluid,
equation of state, viscosity laws, thermal properties, phase change) in
``materials.py``, the solid material and the whole-case checks of solids in
``solids.py``, the walls' thermal conditions and the whole-case checks of heat in
``heat.py``.

After validation a few defaults that depend on ``dimensions`` or ``name`` are filled
in, so downstream code never sees ``None`` for them: ``gravity`` (zeros),
``domain.periodic`` (all false), ``output.directory`` (``runs/<name>``), mesh
``translate`` (zeros) and ``rotate`` (zeros), rotation ``axis`` in 3D (``[0, 0, 1]``).

``python -c "from sphcli.case import write_schema; write_schema()"`` rewrites
``schemas/case.schema.json``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import (
    Field,
    NonNegativeInt,
    PositiveInt,
    PrivateAttr,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from sphcli.case.base import (
    CaseModel,
    FiniteFloat,
    Loc,
    Name,
    NonNegativeFloat,
    PositiveFloat,
    SpaceTimeValue,
    TimeValue,
    Vector,
    did_you_mean,
)
from sphcli.case.bubbles import Bubbles, bubble_checks
from sphcli.case.heat import THERMAL_FIELDS, WallThermal, heat_checks

# the material models live in materials.py (re-exported here for existing imports)
from sphcli.case.materials import FluidMaterial, GrainMaterial
from sphcli.case.materials import TaitEOS as TaitEOS
from sphcli.case.moorings import Mooring, mooring_checks
from sphcli.case.solids import (
    FILLED_ROLES,
    MARKER_FIELDS,
    SOLID_FIELDS,
    SolidMaterial,
    solid_checks,
)

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "schemas" / "case.schema.json"

KERNELS = ("wendland_c2", "cubic_spline", "quintic_spline")
#: kernel support radius in units of h
KERNEL_SUPPORT = {"wendland_c2": 2.0, "cubic_spline": 2.0, "quintic_spline": 3.0}
AXES = ("x", "y", "z")


def _vector(errors: list, loc: Loc, value: list | None, n: int, dim: int | None = None) -> None:
    if value is not None and len(value) != n:
        what = f"dimensions: {n}" if dim is None or n == dim else f"dimensions - 1 = {n}"
        noun = "number" if n == 1 else "numbers"
        errors.append((loc, f"expected {n} {noun} ({what}), got {len(value)}"))


# ---------------------------------------------------------------------------- domain


class Domain(CaseModel):
    """The simulated region; particles leaving it are removed, counted and reported."""

    min: Vector = Field(description="lower corner of the domain [m]")
    max: Vector = Field(description="upper corner of the domain [m]")
    periodic: list[bool] | None = Field(
        default=None,
        description="per axis: is the axis periodic (no walls across it)? [-]; default all false",
    )


#: the default h / dx of a case without solid bodies, and of a case with them
#: (``Particles.smoothing_ratio``)
FLUID_SMOOTHING_RATIO = 1.5
SOLID_SMOOTHING_RATIO = 1.3


class Particles(CaseModel):
    """Particle lattice and smoothing kernel."""

    spacing: PositiveFloat = Field(description="initial particle spacing dx [m]")
    smoothing_ratio: PositiveFloat | None = Field(
        default=None,
        description="h / dx: smoothing length in units of the spacing [-]; default 1.5,"
        " or 1.3 in a case with solid bodies. With wendland_c2 at 1.5 the gradient of a"
        " linear field and the viscous term read a lattice within 0.3 % of their"
        " continuum values; at 1.3 ((1.3/1.5)^d of the neighbours) both read 2.6 % low"
        " (2.1 % in 3D), so water at rest carries that much extra pressure at depth and a"
        " channel flow runs that much fast. The solid operator is the other way round:"
        " the cantilever's period reads +4.5 % at 1.3 and +6.0 % at 1.5 (10 across)",
    )
    kernel: Literal["wendland_c2", "cubic_spline", "quintic_spline"] = Field(
        default="wendland_c2",
        description="smoothing kernel: wendland_c2 and cubic_spline have support 2h,"
        " quintic_spline 3h",
    )
    smoothing_length: PositiveFloat | None = Field(
        default=None,
        description="explicit smoothing length h [m]; overrides spacing * smoothing_ratio",
    )

    @property
    def h(self) -> float:
        """The smoothing length h [m]."""
        if self.smoothing_length is not None:
            return self.smoothing_length
        ratio = FLUID_SMOOTHING_RATIO if self.smoothing_ratio is None else self.smoothing_ratio
        return ratio * self.spacing

    @property
    def support_radius(self) -> float:
        """Kernel support radius (2h or 3h) [m]."""
        return KERNEL_SUPPORT[self.kernel] * self.h


# ---------------------------------------------------------------------------- materials

Material = Annotated[
    Union[FluidMaterial, SolidMaterial, GrainMaterial],  # noqa: UP007
    Field(discriminator="type"),
]

# ---------------------------------------------------------------------------- shapes


class BoxShape(CaseModel):
    """An axis-aligned box (a rectangle in 2D)."""

    type: Literal["box"] = Field(default="box", description="shape: box")
    min: Vector = Field(description="lower corner [m]")
    max: Vector = Field(description="upper corner [m]")

    @model_validator(mode="after")
    def _ordered(self) -> BoxShape:
        if len(self.min) == len(self.max):
            for i, (a, b) in enumerate(zip(self.min, self.max, strict=True)):
                if not a < b:
                    raise ValueError(f"min must be below max on every axis ({AXES[i]}: {a} >= {b})")
        return self


class SphereShape(CaseModel):
    """A sphere (a circle in 2D)."""

    type: Literal["sphere"] = Field(default="sphere", description="shape: sphere")
    center: Vector = Field(description="centre [m]")
    radius: PositiveFloat = Field(description="radius [m]")


class CylinderShape(CaseModel):
    """A solid circular cylinder (3D only)."""

    type: Literal["cylinder"] = Field(default="cylinder", description="shape: cylinder (3D)")
    center: Vector = Field(description="centre of the cylinder, the middle of its axis [m]")
    axis: Vector = Field(description="direction of the axis (normalised) [-]")
    radius: PositiveFloat = Field(description="radius [m]")
    length: PositiveFloat = Field(description="length along the axis [m]")

    @model_validator(mode="after")
    def _axis(self) -> CylinderShape:
        if not any(self.axis):
            raise ValueError("axis must not be the zero vector")
        return self


class PolygonShape(CaseModel):
    """A closed polygon (2D only); the last point joins the first."""

    type: Literal["polygon"] = Field(default="polygon", description="shape: polygon (2D)")
    points: list[Vector] = Field(min_length=3, description="vertices in order, [x, y] [m]")

    @model_validator(mode="after")
    def _points(self) -> PolygonShape:
        if all(len(p) == 2 for p in self.points):
            pts = self.points
            area = 0.5 * sum(
                pts[i][0] * pts[i - 1][1] - pts[i - 1][0] * pts[i][1] for i in range(len(pts))
            )
            if area == 0.0:
                raise ValueError("polygon has zero area")
        return self


class MeshShape(CaseModel):
    """A surface or volume mesh from a file (STL closed surface, gmsh .msh/.geo, meshio)."""

    type: Literal["mesh"] = Field(default="mesh", description="shape: mesh from a file")
    file: str = Field(description="mesh file, relative to the case file's folder")
    scale: FiniteFloat | Vector = Field(
        default=1.0, description="scale factor, or one per axis [-], applied first"
    )
    translate: Vector | None = Field(
        default=None, description="translation applied last [m]; default zeros"
    )
    rotate: Vector | None = Field(
        default=None,
        description="rotation angles about x, y, z [degrees], applied in that order after"
        " scaling; 3 entries also in 2D (only z is used); default zeros",
    )


class HeightmapShape(CaseModel):
    """Terrain: the region below a surface given on a regular grid."""

    type: Literal["heightmap"] = Field(default="heightmap", description="shape: heightmap")
    file: str = Field(
        description="grid of heights (CSV or NPY; 2D: a profile), relative to the case folder"
    )
    origin: Vector = Field(
        description="position of the first grid point [m]; its last entry is the base"
        " elevation added to the heights"
    )
    cell: PositiveFloat | list[PositiveFloat] = Field(
        description="grid spacing [m]: one number, or one per horizontal axis"
    )


class UnionShape(CaseModel):
    """All shapes together."""

    type: Literal["union"] = Field(default="union", description="shape: union")
    shapes: list[Shape] = Field(min_length=1, description="shapes to join")


class DifferenceShape(CaseModel):
    """The first shape minus all the others."""

    type: Literal["difference"] = Field(default="difference", description="shape: difference")
    shapes: list[Shape] = Field(min_length=2, description="the first shape, then those removed")


Shape = Annotated[
    Union[  # noqa: UP007
        BoxShape,
        SphereShape,
        CylinderShape,
        PolygonShape,
        MeshShape,
        HeightmapShape,
        UnionShape,
        DifferenceShape,
    ],
    Field(discriminator="type"),
]
UnionShape.model_rebuild()
DifferenceShape.model_rebuild()

# ---------------------------------------------------------------------------- motion


class _MotionBase(CaseModel):
    start: NonNegativeFloat | None = Field(
        default=None, description="time the motion starts [s]; default 0"
    )
    stop: NonNegativeFloat | None = Field(
        default=None, description="time the motion stops [s]; default never"
    )

    @model_validator(mode="after")
    def _window(self) -> _MotionBase:
        if self.start is not None and self.stop is not None and self.stop <= self.start:
            raise ValueError(f"stop ({self.stop}) must be after start ({self.start})")
        return self


class LinearMotion(_MotionBase):
    """Translation at a prescribed velocity."""

    type: Literal["linear"] = Field(default="linear", description="motion: linear")
    velocity: list[TimeValue] = Field(description="velocity [m/s]; entries may be expressions in t")


class RotationMotion(_MotionBase):
    """Rotation about a fixed centre (and axis in 3D)."""

    type: Literal["rotation"] = Field(default="rotation", description="motion: rotation")
    center: Vector = Field(description="centre of rotation [m]")
    axis: Vector | None = Field(
        default=None, description="rotation axis (3D only) [-]; default [0, 0, 1]"
    )
    angular_velocity: TimeValue | None = Field(
        default=None, description="angular velocity [rad/s], counter-clockwise; or give rpm"
    )
    rpm: TimeValue | None = Field(
        default=None, description="revolutions per minute [1/min]; or give angular_velocity"
    )

    @model_validator(mode="after")
    def _one_rate(self) -> RotationMotion:
        if (self.angular_velocity is None) == (self.rpm is None):
            raise ValueError("give exactly one of angular_velocity and rpm")
        return self


class OscillationMotion(_MotionBase):
    """Sinusoidal translation: displacement = amplitude sin(2 pi frequency t) direction."""

    type: Literal["oscillation"] = Field(default="oscillation", description="motion: oscillation")
    direction: Vector = Field(description="direction of the displacement (normalised) [-]")
    amplitude: TimeValue = Field(description="displacement amplitude [m]; may depend on t")
    frequency: PositiveFloat = Field(description="frequency [Hz]")

    @model_validator(mode="after")
    def _direction(self) -> OscillationMotion:
        if not any(self.direction):
            raise ValueError("direction must not be the zero vector")
        return self


class TableMotion(_MotionBase):
    """Position (and orientation) interpolated linearly from a CSV table, or a ground
    motion: an acceleration table integrated twice (``kind: acceleration``).

    Rows: 2D ``t, x, y`` or ``t, x, y, angle_z``; 3D ``t, x, y, z`` or
    ``t, x, y, z, angle_x, angle_y, angle_z``. Times count from ``start`` and increase
    strictly; positions are a reference point of the body, angles [degrees] rotations
    about the fixed axes x, then y, then z (as a mesh's ``rotate``). The body moves by
    the change of pose since the table's time 0; the velocity is the table's
    derivative. A header line and ``#`` comments are skipped.

    With ``kind: acceleration`` the rows are ``t, ax, ay`` (3D ``t, ax, ay, az``)
    [m/s^2], from t = 0: the acceleration is linear between rows and the body starts
    from rest, so its displacement is the exact double integral (an earthquake's
    ground motion); after the last row it moves on at its last velocity.
    """

    type: Literal["table"] = Field(default="table", description="motion: table")
    file: str = Field(
        description="CSV, relative to the case folder: time [s], position [m] and optionally"
        " orientation [degrees about x, y, z; in 2D about z only]; times from `start`;"
        " with kind: acceleration, time [s] and acceleration [m/s^2], from t = 0"
    )
    kind: Literal["position", "acceleration"] = Field(
        default="position",
        description="what the table gives: position (and orientation), or acceleration"
        " (a ground motion, integrated twice from rest)",
    )


class WaveFocus(CaseModel):
    """Where and when the crests of a focused wave group meet (linear theory;
    solver/motion.py: amplitudes of the spectrum's shape summing to ``crest``)."""

    time: NonNegativeFloat = Field(
        description="simulation time t_f at which the crests meet [s]; after the motion's start"
    )
    position: NonNegativeFloat = Field(
        description="distance x_f from the paddle's rest position, along `direction`,"
        " where they meet [m]; a few depths out (linear far-field theory)"
    )
    crest: PositiveFloat = Field(
        description="linear crest elevation at the focus, A = sum of the component amplitudes [m]"
    )


#: keys of each wave-paddle kind beyond depth, direction, start and stop
_PADDLE_KEYS = {
    "piston": ("height", "period", "ramp"),
    "flap": ("height", "period", "ramp", "hinge", "axis"),
    "irregular": (
        "spectrum",
        "significant_height",
        "peak_period",
        "gamma",
        "seed",
        "components",
        "band",
        "paddle",
        "focus",
        "ramp",
        "hinge",
        "axis",
    ),
    "solitary": ("height",),
}


class WavePaddleMotion(_MotionBase):
    """A wave maker (solver/motion.py), wall bodies only: a piston or a flap making a
    regular linear wave of a target height and period (the stroke from Biesel's transfer
    function, the wave number from the linear dispersion relation with the case's |g|, a
    smooth ramp); ``irregular``: a JONSWAP sea, random-phased (``significant_height``,
    ``seed``) or focused (``focus``: a rogue wave), each component's stroke from Biesel's
    function, from a piston or a flap (``paddle``); ``solitary``: Goring's piston motion
    for a solitary wave of ``height``."""

    type: Literal["wave_paddle"] = Field(default="wave_paddle", description="motion: wave_paddle")
    kind: Literal["piston", "flap", "irregular", "solitary"] = Field(
        description="piston (translates along `direction`) or flap (turns about its hinge"
        " at the bed): regular waves; irregular: a JONSWAP sea or a focused group;"
        " solitary: one solitary wave from a piston"
    )
    height: PositiveFloat | None = Field(
        default=None,
        description="piston, flap: target wave height H, crest to trough [m]; solitary:"
        " the crest's height above still water [m]",
    )
    period: PositiveFloat | None = Field(
        default=None, description="piston, flap: wave period T [s]"
    )
    depth: PositiveFloat = Field(description="still-water depth h at the paddle [m]")
    ramp: NonNegativeFloat | None = Field(
        default=None,
        description="time over which the stroke rises smoothly from 0, (1 - cos(pi t /"
        " ramp)) / 2 [s]; default two periods (irregular: two peak periods); not for"
        " solitary",
    )
    hinge: Vector | None = Field(
        default=None,
        description="flap only: a point on the hinge line, at the bed (the still-water"
        " surface is `depth` above it) [m]",
    )
    axis: Vector | None = Field(
        default=None,
        description="3D flap only: direction of the hinge line [-]; must be horizontal and"
        " normal to `direction`; default the horizontal normal to `direction`",
    )
    direction: Vector | None = Field(
        default=None,
        description="direction the waves travel, horizontal (normalised) [-]; default +x",
    )
    spectrum: Literal["jonswap"] | None = Field(
        default=None, description="irregular: the spectrum, jonswap (default)"
    )
    significant_height: PositiveFloat | None = Field(
        default=None,
        description="irregular, random sea: significant wave height H_s = 4 sqrt(m0) [m]",
    )
    peak_period: PositiveFloat | None = Field(
        default=None, description="irregular: peak period T_p = 1 / f_p [s]"
    )
    gamma: float | None = Field(
        default=None,
        ge=1.0,
        allow_inf_nan=False,
        description="irregular: JONSWAP peak enhancement [-] (1: Pierson-Moskowitz); default 3.3",
    )
    seed: int | None = Field(
        default=None,
        ge=0,
        description="irregular, random sea: seed of the random phases [-]; default 1",
    )
    components: int | None = Field(
        default=None,
        ge=2,
        description="irregular: number of frequency components [-], of equal width;"
        " default 100 (with the default band the sea repeats after 0.4 components peak"
        " periods)",
    )
    band: list[PositiveFloat] | None = Field(
        default=None,
        description="irregular: lowest and highest frequency of the components, in peak"
        " frequencies [-]; default [0.5, 3.0]",
    )
    paddle: Literal["piston", "flap"] | None = Field(
        default=None,
        description="irregular: the paddle, piston (default) or flap (give hinge)",
    )
    focus: WaveFocus | None = Field(
        default=None,
        description="irregular: a focused group whose crests meet at `position` at `time`"
        " with linear elevation `crest` (replaces significant_height and seed)",
    )

    @model_validator(mode="after")
    def _kind_keys(self) -> WavePaddleMotion:
        kind = self.kind
        # a piston's hinge or axis is refused below, with the flap's message
        allowed = _PADDLE_KEYS[kind] + (("hinge", "axis") if kind == "piston" else ())
        extra = [
            key
            for keys in _PADDLE_KEYS.values()
            for key in keys
            if key not in allowed and getattr(self, key) is not None
        ]
        if extra:
            names = list(dict.fromkeys(extra))
            raise ValueError(
                f"{', '.join(names)} {'is' if len(names) == 1 else 'are'} not for kind: {kind}"
                f" (its keys: depth, direction, start, stop, {', '.join(_PADDLE_KEYS[kind])})"
            )
        if kind in ("piston", "flap"):
            missing = [key for key in ("height", "period") if getattr(self, key) is None]
            if missing:
                raise ValueError(f"kind: {kind} needs {' and '.join(missing)}")
            mechanism = kind
        elif kind == "irregular":
            self._irregular_keys()
            mechanism = self.paddle
        else:
            if self.height is None:
                raise ValueError("kind: solitary needs height: the crest's height [m]")
            if self.height >= 0.78 * self.depth:
                raise ValueError(
                    f"a solitary wave of height {self.height:g} m in depth {self.depth:g} m"
                    " breaks: height must be below 0.78 depth (McCowan's limit)"
                )
            return self
        if mechanism == "flap" and self.hinge is None:
            raise ValueError("a flap needs hinge: a point on its hinge line at the bed")
        if mechanism == "piston" and (self.hinge is not None or self.axis is not None):
            raise ValueError("hinge and axis are for a flap only (kind: flap, or paddle: flap)")
        if self.ramp is None:
            self.ramp = 2.0 * (self.period if kind != "irregular" else self.peak_period)
        return self

    def _irregular_keys(self) -> None:
        """Check the keys of ``kind: irregular`` and fill in their defaults."""
        if self.peak_period is None:
            raise ValueError("kind: irregular needs peak_period [s]")
        if self.focus is None and self.significant_height is None:
            raise ValueError(
                "kind: irregular needs significant_height [m] (a random sea) or focus:"
                " {time, position, crest} (a focused group)"
            )
        if self.focus is not None:
            wrong = [k for k in ("significant_height", "seed") if getattr(self, k) is not None]
            if wrong:
                raise ValueError(
                    f"{' and '.join(wrong)}: not for a focused group, which has no random"
                    " phases and is scaled by focus.crest (the linear crest at the focus)"
                )
            if self.focus.time <= (self.start or 0.0):
                raise ValueError(
                    f"focus.time ({self.focus.time:g} s) must be after the motion's start"
                    f" ({self.start or 0.0:g} s)"
                )
        else:
            self.seed = 1 if self.seed is None else self.seed
        if self.band is not None and (len(self.band) != 2 or self.band[0] >= self.band[1]):
            raise ValueError(
                f"band: two numbers, lowest below highest, in peak frequencies (got {self.band})"
            )
        self.spectrum = self.spectrum or "jonswap"
        self.gamma = 3.3 if self.gamma is None else self.gamma
        self.components = self.components or 100
        self.band = self.band or [0.5, 3.0]
        self.paddle = self.paddle or "piston"


Motion = Annotated[
    Union[LinearMotion, RotationMotion, OscillationMotion, TableMotion, WavePaddleMotion],  # noqa: UP007
    Field(discriminator="type"),
]

# ---------------------------------------------------------------------------- bodies

MATERIAL_ROLES = {"fluid": "fluid", "solid": "solid", "grains": "grain"}


class Initial(CaseModel):
    """Initial conditions of a body's particles."""

    velocity: list[SpaceTimeValue] | None = Field(
        default=None,
        description="initial velocity [m/s]; entries may be expressions in x, y, z; default 0",
    )
    hydrostatic: bool = Field(
        default=False,
        description="set density and pressure from the hydrostatic column under gravity",
    )
    pressure: SpaceTimeValue | None = Field(
        default=None,
        description="initial pressure [Pa], a number or an expression in x, y, z; the density"
        " is set from the inverse equation of state so that P(rho) equals it; default: the"
        " background pressure (rho = rho0); not together with hydrostatic",
    )
    temperature: SpaceTimeValue | None = Field(
        default=None,
        description="initial temperature [K], a number or an expression in x, y, z;"
        " required (and only allowed) when the body's material has thermal",
    )
    colour: SpaceTimeValue | None = Field(
        default=None,
        description="a passive marker carried by each particle as the field `colour` [-],"
        " a number or an expression in x, y, z (bands of a billet); fluid and solid bodies;"
        " particles of bodies without it carry 0",
    )
    damage: SpaceTimeValue | None = Field(
        default=None,
        description="initial damage D in [0, 1] [-], a number or an expression in x, y, z"
        " (pre-damaged strata and joints); solid bodies whose material has damage; default 0",
    )

    @field_validator("damage")
    @classmethod
    def _damage_range(cls, value: float | str | None) -> float | str | None:
        if isinstance(value, float) and not 0.0 <= value <= 1.0:
            raise ValueError(f"must lie in [0, 1] (given: {value:g}): D = 1 is fully damaged")
        return value

    @field_validator("temperature")
    @classmethod
    def _positive_temperature(cls, value: float | str | None) -> float | str | None:
        if isinstance(value, float) and not value > 0.0:
            raise ValueError(f"must be greater than 0 K (given: {value:g})")
        return value

    @model_validator(mode="after")
    def _one_pressure(self) -> Initial:
        if self.hydrostatic and self.pressure is not None:
            raise ValueError(
                "give either pressure or hydrostatic: true, not both (both set the initial density)"
            )
        return self


class BoundarySpec(CaseModel):
    """Boundary treatment of a wall body."""

    method: Literal["wall_force", "dynamic_particles", "mdbc"] | None = Field(
        default=None,
        description="wall_force (repulsive wall forces), dynamic_particles or mdbc"
        " (modified dynamic boundary: density from a ghost node in the fluid); default:"
        " numerics.boundary",
    )


class HeldRegion(CaseModel):
    """A region of a solid body whose particles follow a motion (none: clamped) from
    their positions at t = 0, while the rest of the body deforms with them."""

    region: Shape = Field(description="the held particles of the body are those inside it")
    motion: Motion | None = Field(
        default=None, description="the motion they follow; default none (clamped in place)"
    )


RIGID_CONSTRAINTS = ("x", "y", "z", "rotation", "rotation_x", "rotation_y", "rotation_z")


class RigidConstraints(CaseModel):
    """Degrees of freedom of a rigid body held fixed (world axes)."""

    fixed: list[Literal["x", "y", "z", "rotation", "rotation_x", "rotation_y", "rotation_z"]] = (
        Field(
            default_factory=list,
            description="held degrees of freedom: translations x, y, z; rotation (all),"
            " or in 3D rotation_x, rotation_y, rotation_z (hold two of them, or all: the"
            " body then turns about the third axis only, or not at all)",
        )
    )

    @field_validator("fixed")
    @classmethod
    def _distinct(cls, value: list[str]) -> list[str]:
        if len(set(value)) != len(value):
            raise ValueError("fixed lists a degree of freedom twice")
        return value


class Body(CaseModel):
    """A body: fluid or solid particles filling a shape, or a wall on its surface."""

    name: Name = Field(description="unique body name")
    role: Literal["fluid", "solid", "wall", "rigid", "grains"] = Field(
        description="fluid or solid: particles fill the shape; wall: boundary particles on"
        " its surface; rigid: a rigid body (prescribed motion, or floating without one);"
        " grains: discrete spheres (not SPH particles) placed at random in the shape"
    )
    material: Name | None = Field(
        default=None, description="name of a material in `materials` (required for fluid, solid)"
    )
    shape: Shape = Field(description="the body's geometry")
    initial: Initial = Field(default_factory=Initial, description="initial conditions")
    open_faces: list[Literal["+x", "-x", "+y", "-y", "+z", "-z"]] = Field(
        default_factory=list, description="faces of a box wall left open, e.g. ['+y']"
    )
    boundary: BoundarySpec = Field(
        default_factory=BoundarySpec, description="boundary method of a wall"
    )
    fluid_side: Literal["inside", "outside"] = Field(
        default="inside",
        description="where the fluid is: inside (a tank) or outside (an obstacle) the shape",
    )
    slip: Literal["no_slip", "free_slip"] = Field(
        default="no_slip", description="wall condition for the tangential velocity"
    )
    motion: Motion | None = Field(
        default=None,
        description="prescribed motion (wall, rigid or solid bodies; a solid body with motion"
        " is a die or piston whose particles all follow it)",
    )
    held: list[HeldRegion] | None = Field(
        default=None,
        description="solid bodies: regions whose particles follow a motion or stay clamped"
        " (a clamped root, a driven base); a particle in several takes the last",
    )
    friction: NonNegativeFloat | None = Field(
        default=None,
        description="solid and rigid bodies: Coulomb friction coefficient of contact with"
        " walls and other bodies [-]; default 0 (free slip)",
    )
    bonded_to: Name | None = Field(
        default=None,
        description="solid bodies: another solid body this one is joined to (a dam on its"
        " foundation, a layered plate): the two are one piece, carrying tension and shear"
        " across the interface, each with its own material; default none (solid bodies"
        " touch and bounce without welding)",
    )
    density: PositiveFloat | None = Field(
        default=None,
        description="rigid bodies: density [kg/m^3]; the mass, centre of mass and inertia"
        " follow from the shape (2D: per metre of depth)",
    )
    mass: PositiveFloat | None = Field(
        default=None,
        description="rigid bodies: mass [kg] (2D: kg per metre of depth), instead of a"
        " density; centre of mass and inertia from the shape unless given",
    )
    center_of_mass: Vector | None = Field(
        default=None, description="rigid bodies with a mass: centre of mass [m] at t = 0"
    )
    inertia: list[Vector] | FiniteFloat | None = Field(
        default=None,
        description="rigid bodies with a mass: inertia about the centre of mass at t = 0"
        " [kg m^2]: a 3x3 tensor in 3D, I_zz in 2D (kg m^2 per metre)",
    )
    constraints: RigidConstraints | None = Field(
        default=None, description="rigid bodies: degrees of freedom held fixed"
    )
    count: PositiveInt | None = Field(
        default=None, description="grains: how many grains (or give total_mass)"
    )
    total_mass: PositiveFloat | None = Field(
        default=None,
        description="grains: their mass in all [kg] (also in 2D: a grain is a sphere or"
        " cylinder), instead of count; the count is the nearest whole number",
    )
    diameter: PositiveFloat | None = Field(default=None, description="grains: diameter [m]")
    length: PositiveFloat | None = Field(
        default=None,
        description="grains: the length [m] of a rod of spheres (a clump), not below the"
        " diameter; default none (spheres)",
    )
    seed: NonNegativeInt | None = Field(
        default=None, description="grains: seed of the random placement; default 0"
    )
    thermal: WallThermal | None = Field(
        default=None,
        description="thermal condition of a wall (heat on): held {temperature},"
        " {adiabatic: true} (the default), {heat_transfer_coefficient, temperature}, or a"
        " conducting die {conductivity, specific_heat, density, initial_temperature, depth}",
    )

    @field_validator("thermal")
    @classmethod
    def _wall_only(cls, value: Any, info: ValidationInfo) -> Any:
        role = info.data.get("role")
        if value is not None and role is not None and role != "wall":
            raise ValueError(f"thermal is only allowed on wall bodies (this one is a {role} body)")
        return value

    @field_validator("friction")
    @classmethod
    def _contact_only(cls, value: Any, info: ValidationInfo) -> Any:
        role = info.data.get("role")
        if value is not None and role is not None and role not in ("solid", "rigid"):
            raise ValueError(
                f"friction is only allowed on solid and rigid bodies (this one is a {role} body)"
            )
        return value

    @field_validator("held", "bonded_to")
    @classmethod
    def _solid_only(cls, value: Any, info: ValidationInfo) -> Any:
        role = info.data.get("role")
        if value is not None and role is not None and role != "solid":
            raise ValueError(
                f"{info.field_name} is only allowed on solid bodies (this one is a {role} body)"
            )
        return value

    @field_validator("density", "mass", "center_of_mass", "inertia", "constraints")
    @classmethod
    def _rigid_only(cls, value: Any, info: ValidationInfo) -> Any:
        role = info.data.get("role")
        if value is not None and role is not None and role != "rigid":
            raise ValueError(
                f"{info.field_name} is only allowed on rigid bodies (this one is a {role} body)"
            )
        return value

    @model_validator(mode="after")
    def _rigid_rules(self) -> Body:
        if self.role != "rigid":
            return self
        if "fluid_side" not in self.model_fields_set:
            # a rigid body floats in the fluid: the fluid is around it
            self.fluid_side = "outside"
        if self.motion is not None:
            given = [
                k
                for k in ("density", "mass", "center_of_mass", "inertia", "constraints")
                if getattr(self, k) is not None
            ]
            if given:
                raise ValueError(
                    f"a rigid body with a motion follows it: {', '.join(given)} would not be"
                    " used (leave the motion out for a free body)"
                )
            return self
        if (self.density is None) == (self.mass is None):
            raise ValueError(
                "a free rigid body needs its density or its mass (one of them; given:"
                f" {'both' if self.density is not None else 'neither'})"
            )
        if self.mass is None and (self.center_of_mass is not None or self.inertia is not None):
            raise ValueError(
                "center_of_mass and inertia go with mass; with a density they follow from the shape"
            )
        return self

    @model_validator(mode="after")
    def _grain_rules(self) -> Body:
        given = [
            k
            for k in ("count", "total_mass", "diameter", "length", "seed")
            if getattr(self, k) is not None
        ]
        if self.role != "grains":
            if given:
                raise ValueError(
                    f"{', '.join(given)}: only allowed on grains bodies (this one is a"
                    f" {self.role} body)"
                )
            return self
        if self.diameter is None:
            raise ValueError("a grains body needs its grains' diameter [m]")
        if (self.count is None) == (self.total_mass is None):
            raise ValueError(
                "a grains body needs count or total_mass (one of them; given:"
                f" {'both' if self.count is not None else 'neither'})"
            )
        if self.length is not None and self.length < self.diameter:
            raise ValueError(
                f"length {self.length:g} m is below the diameter {self.diameter:g} m (a rod"
                " of spheres is at least one sphere long)"
            )
        return self

    @model_validator(mode="after")
    def _role_rules(self) -> Body:
        if self.role in MATERIAL_ROLES and self.material is None:
            raise ValueError(f"a {self.role} body needs a material")
        if self.open_faces:
            if self.role != "wall" or not isinstance(self.shape, BoxShape):
                raise ValueError("open_faces is only allowed on wall bodies with a box shape")
            if len(set(self.open_faces)) != len(self.open_faces):
                raise ValueError("open_faces lists a face twice")
        if self.motion is not None and self.role not in ("wall", "rigid", "solid"):
            raise ValueError("motion is only allowed on wall, rigid and solid bodies")
        return self


# ---------------------------------------------------------------------------- inlets


class InletBox(CaseModel):
    """An inflow segment (2D) or patch (3D): a box flat along the inflow axis."""

    type: Literal["box"] = Field(default="box", description="inlet shape: box")
    min: Vector = Field(description="lower corner [m]")
    max: Vector = Field(description="upper corner [m]; equal to min on the inflow axis")

    @model_validator(mode="after")
    def _flat(self) -> InletBox:
        if len(self.min) == len(self.max):
            if any(a > b for a, b in zip(self.min, self.max, strict=True)):
                raise ValueError("min must not be above max on any axis")
            flat = sum(a == b for a, b in zip(self.min, self.max, strict=True))
            if flat != 1:
                raise ValueError(
                    "an inlet is a segment (2D) or a patch (3D): min and max must be equal on"
                    f" exactly one axis, the inflow axis (equal on {flat})"
                )
        return self


class VelocityTable(CaseModel):
    """An inlet velocity from a CSV table: rows ``t, u, v`` (2D) or ``t, u, v, w`` (3D),
    t [s] from the start of the run, strictly increasing; velocity [m/s] interpolated
    linearly and held beyond the first and last row. A header line and ``#`` comments
    are skipped."""

    file: str = Field(description="CSV of time [s] and velocity [m/s], relative to the case folder")


class Inlet(CaseModel):
    """An inflow surface: particles enter on the lattice at the given velocity."""

    name: Name = Field(description="unique inlet name")
    material: Name = Field(description="name of a fluid material in `materials`")
    shape: InletBox = Field(description="the inflow segment or patch")
    velocity: list[SpaceTimeValue] | VelocityTable = Field(
        description="inflow velocity [m/s]: a vector whose entries may be expressions in"
        " t (evaluated at the patch centre), or {file: table.csv} with rows t, u, v(, w)"
    )
    start: NonNegativeFloat = Field(default=0.0, description="time inflow starts [s]")
    stop: NonNegativeFloat | None = Field(
        default=None, description="time inflow stops [s]; default never"
    )
    temperature: PositiveFloat | None = Field(
        default=None,
        description="temperature of the entering fluid [K]; required (and only allowed) when"
        " the material has thermal",
    )

    @model_validator(mode="after")
    def _window(self) -> Inlet:
        if self.stop is not None and self.stop <= self.start:
            raise ValueError(f"stop ({self.stop}) must be after start ({self.start})")
        return self


# ---------------------------------------------------------------------------- outlets


class OutletBox(CaseModel):
    """An outlet's shape: a box region, or a segment (2D) / patch (3D) flat on one axis."""

    type: Literal["box"] = Field(default="box", description="outlet shape: box")
    min: Vector = Field(description="lower corner [m]")
    max: Vector = Field(
        description="upper corner [m]; equal to min on one axis for a segment or patch"
    )

    @model_validator(mode="after")
    def _flat(self) -> OutletBox:
        if len(self.min) == len(self.max):
            if any(a > b for a, b in zip(self.min, self.max, strict=True)):
                raise ValueError("min must not be above max on any axis")
            flat = sum(a == b for a, b in zip(self.min, self.max, strict=True))
            if flat > 1:
                raise ValueError(
                    "an outlet is a box region, or a segment (2D) / patch (3D) with min and"
                    f" max equal on exactly one axis (equal on {flat})"
                )
        return self


class Outlet(CaseModel):
    """A sink: fluid particles inside its box, or crossing its segment or patch (in
    either direction), are removed; their number and mass are counted per outlet."""

    name: Name = Field(description="unique outlet name")
    shape: OutletBox = Field(description="the sink region, or the segment or patch crossed")
    material: Name | None = Field(
        default=None, description="remove only this fluid material; default every material"
    )


# ---------------------------------------------------------------------------- control


class TimeControl(CaseModel):
    """Simulated time and time-step control (YAML key ``time``)."""

    end: PositiveFloat = Field(description="simulated end time [s]")
    cfl: float = Field(
        default=0.25,
        gt=0,
        le=1,
        description="factor on the CFL, viscous and force time-step limits, in (0, 1] [-]",
    )
    dt_max: PositiveFloat | None = Field(default=None, description="largest time step [s]")
    dt_min: PositiveFloat | None = Field(
        default=None, description="smallest time step [s]; below it the run stops as diverged"
    )

    @model_validator(mode="after")
    def _dt(self) -> TimeControl:
        if self.dt_min is not None and self.dt_max is not None and self.dt_min > self.dt_max:
            raise ValueError(f"dt_min ({self.dt_min}) must not exceed dt_max ({self.dt_max})")
        return self


#: per-particle fields of heat, rheology and solids: frame fields and point-probe fields
PHYSICS_FIELDS = (*THERMAL_FIELDS, "viscosity", "shear_rate", *SOLID_FIELDS, *MARKER_FIELDS)
#: frame fields (``output.fields``)
FIELDS = ("velocity", "pressure", "density", "material", "mass", "body", "id", *PHYSICS_FIELDS)
#: point-probe fields (SPH-interpolated)
PROBE_FIELDS = ("pressure", "density", "velocity", *PHYSICS_FIELDS)


class Output(CaseModel):
    """Frames written for ParaView."""

    directory: str | None = Field(
        default=None,
        description="run directory, relative to the working directory; default runs/<name>",
    )
    interval: PositiveFloat = Field(description="simulated time between frames [s]")
    fields: list[Literal[FIELDS]] = Field(
        default_factory=lambda: ["velocity", "pressure", "density", "material"],
        min_length=1,
        description="particle fields saved in each frame; temperature [K], enthalpy [J/kg]"
        " and solid_fraction [-] need heat (a material with thermal), viscosity [Pa s] and"
        " shear_rate [1/s] a viscosity law; stress [Pa] (the Cauchy stress tensor, 9"
        " components in VTU), von_mises [Pa], plastic_strain [-] and internal_energy"
        " [J/kg] need solid bodies,"
        " damage [-] and active_flaws a solid material with damage, colour an"
        " initial.colour",
    )
    format: Literal["vtu"] = Field(default="vtu", description="frame format (VTU + PVD)")


class Checkpoint(CaseModel):
    """Restart files; one is also written when a run ends or is interrupted."""

    interval: PositiveFloat | None = Field(
        default=None, description="simulated time between checkpoints [s]; default: only at end"
    )
    keep: int = Field(default=2, ge=1, description="number of newest checkpoints kept")


class Numerics(CaseModel):
    """Scheme settings."""

    artificial_viscosity: NonNegativeFloat = Field(
        default=0.01, description="Monaghan artificial viscosity alpha [-]"
    )
    density_diffusion: NonNegativeFloat = Field(
        default=0.1,
        description="delta-SPH density diffusion coefficient delta (Molteni & Colagrossi 2009) [-]",
    )
    density_diffusion_correction: Literal["hydrostatic", "renormalised"] = Field(
        default="hydrostatic",
        description="the linear part of the pressure field that delta-SPH leaves alone"
        " (sphcli/physics/fluid.py): hydrostatic, rho g (Fourtakas et al. 2019, as"
        " DualSPHysics), which diffuses the curvature of pressures that gravity does not"
        " make, such as a rotating liquid's; or renormalised, the renormalised pressure"
        " gradient (Antuono et al. 2010), so that no linear pressure field is diffused,"
        " at the cost of one more pass over the fluid pairs (a step 1.3-1.6 times as"
        " long)",
    )
    integrator: Literal["predictor_corrector", "symplectic"] = Field(
        default="predictor_corrector",
        description="time integrator, one rate evaluation per step (sphcli/solver/integrator.py)",
    )
    boundary: Literal["wall_force", "dynamic_particles", "mdbc"] = Field(
        default="dynamic_particles",
        description="default boundary method of wall bodies (see sphcli/physics/boundary.py)",
    )
    reorder_interval: int = Field(
        default=50, ge=1, description="steps between re-sorting particles by cell"
    )
    wall_force_strength: PositiveFloat = Field(
        default=0.05, description="repulsive wall-force coefficient K in units of c_s^2 [-]"
    )
    shifting: NonNegativeFloat = Field(
        default=6.0,
        description="particle shifting coefficient A of Lind et al. (2012), 0 = off: each"
        " step the fluid's particles move by -A h |v|_max dt grad C, along the surface at"
        " a free surface (delta+-SPH, Sun et al. 2017) and not beside walls"
        " (sphcli/physics/shifting.py) [-]",
    )
    gravity_ramp: NonNegativeFloat = Field(
        default=0.0,
        description="time over which gravity is ramped in smoothly from zero, for settling [s]",
    )
    viscous_term: Literal["cleary", "morris"] = Field(
        default="morris",
        description="form of the physical viscous term (sphcli/physics/fluid.py): morris,"
        " Morris et al. (1997) mu F_ab v_ab with F = W'(r) / r, which reads the lattice's"
        " second moment of grad W (0.974 of its continuum value for Wendland C2 at"
        " h = 1.3 dx, 0.997 at 1.5 dx) and conserves linear but not angular momentum; or"
        " cleary, the seed's central term xi mu (v_ab . r_ab) grad W / (r^2 + eta^2),"
        " which reads the fourth moment (0.81 of its value at 1.3 dx for a shear along a"
        " lattice axis) and conserves both",
    )
    viscosity_eta: PositiveFloat = Field(
        default=0.01,
        description="eta^2 = viscosity_eta h^2 in the denominators of Cleary's viscous term"
        " and the artificial viscosity [-]",
    )
    artificial_stress: NonNegativeFloat = Field(
        default=0.3,
        description="Monaghan (2000) artificial stress epsilon of solid pairs against the"
        " tensile instability: R_a = -epsilon sum_i max(sigma_i, 0) n_i n_i^T / rho_a^2 over"
        " the principal stresses sigma_i, weighted by f^n, f = W(r) / W(dx), n = 4 [-];"
        " 0 = off",
    )
    solid_artificial_viscosity: NonNegativeFloat = Field(
        default=1.0,
        description="alpha of the usual Monaghan artificial viscosity of solid-solid pairs,"
        " with the solids' sound speed [-]",
    )


# ---------------------------------------------------------------------------- probes


class _ProbeBase(CaseModel):
    name: Name = Field(description="unique probe name; output probes/<name>.csv")
    interval: PositiveFloat | None = Field(
        default=None, description="simulated time between samples [s]; default every step"
    )


class PointProbe(_ProbeBase):
    """SPH-interpolated fields at a point (Shepard-normalised) from the fluid particles,
    or from the particles of one material."""

    type: Literal["point"] = Field(default="point", description="probe: point")
    position: Vector = Field(description="sample point [m]")
    fields: list[Literal[PROBE_FIELDS]] = Field(
        default_factory=lambda: ["velocity", "pressure", "density"],
        min_length=1,
        description="fields sampled; temperature, enthalpy and solid_fraction need heat"
        " (a material with thermal); stress (columns stress_xx, stress_xy, ...), von_mises,"
        " plastic_strain and internal_energy a solid material, damage and active_flaws one"
        " with damage",
    )
    material: Name | None = Field(
        default=None,
        description="sample only the particles of this material (a solid material samples"
        " the solid particles); default every fluid",
    )


class GaugeProbe(_ProbeBase):
    """Free-surface elevation along -gravity."""

    type: Literal["gauge"] = Field(default="gauge", description="probe: gauge")
    position: Vector = Field(description="horizontal position: 2D [x], 3D [x, y] [m]")


class ExtentProbe(_ProbeBase):
    """Min and max of a material's particle coordinate along an axis."""

    type: Literal["extent"] = Field(default="extent", description="probe: extent")
    material: Name = Field(description="material whose particles are measured")
    axis: Literal["x", "y", "z"] = Field(description="coordinate axis")


class BodyProbe(_ProbeBase):
    """A wall's (moving or fixed) or rigid body's position and velocity (means over its
    particles), the fluid's force and torque on it (about that position), and its
    angular velocity (the best rigid fit to its particles' velocities)."""

    type: Literal["body"] = Field(default="body", description="probe: body")
    body: Name = Field(description="name of the body")


class MooringProbe(_ProbeBase):
    """The tension [N] of a mooring line at its fairlead and at its anchor."""

    type: Literal["mooring"] = Field(default="mooring", description="probe: mooring")
    mooring: Name = Field(description="name of the mooring line")


class TotalsProbe(_ProbeBase):
    """Mass, kinetic energy and particle count (of one material or all), and the mass
    that has entered through inlets and left through outlets so far (with damage also
    the damaged volume fraction, io/probes.py)."""

    type: Literal["totals"] = Field(default="totals", description="probe: totals")
    material: Name | None = Field(default=None, description="material; default all")


Probe = Annotated[
    Union[PointProbe, GaugeProbe, ExtentProbe, BodyProbe, MooringProbe, TotalsProbe],  # noqa: UP007
    Field(discriminator="type"),
]

# ---------------------------------------------------------------------------- waves


class WaveZone(CaseModel):
    """A wave forcing zone (the seed's force attractor): the fluid velocity inside
    ``region`` is relaxed toward that of a target linear wave after every step, most
    strongly in the zone's middle (physics/wave_forcing.py); the wave maker of a
    periodic domain."""

    name: Name = Field(description="unique wave-zone name")
    type: Literal["forcing"] = Field(
        default="forcing", description="forcing: relax toward a linear (Airy) wave"
    )
    region: Shape = Field(description="the zone: fluid particles inside it are forced")
    height: PositiveFloat = Field(description="target wave height H, crest to trough [m]")
    period: PositiveFloat = Field(description="wave period T [s]")
    depth: PositiveFloat = Field(description="still-water depth h [m]")
    direction: Vector = Field(description="direction the waves travel, horizontal [-]")
    ramp: NonNegativeFloat | None = Field(
        default=None,
        description="time over which the wave rises smoothly from 0, (1 - cos(pi t /"
        " ramp)) / 2 [s]; default two periods",
    )
    strength: PositiveFloat = Field(
        default=10.0,
        description="beta, the relaxation rate in the zone's middle [1/s]; it fades as"
        " sin^2 to 0 at the zone's two ends along the direction; default 10",
    )
    surface: FiniteFloat | None = Field(
        default=None,
        description="height of the still-water level [m]; default the fluid's surface in"
        " the zone at t = 0",
    )


class DampingZone(CaseModel):
    """A numerical beach: the fluid velocity inside ``region`` is relaxed toward zero
    after every step, v <- v max(0, 1 - dt beta s^2), s rising from 0 where the zone
    begins to 1 at its far end along ``direction`` (physics/damping.py)."""

    name: Name = Field(description="unique damping-zone name")
    region: Shape = Field(description="the zone: fluid particles inside it are damped")
    direction: Vector = Field(
        description="direction into the zone, along which the waves travel [-]; the"
        " damping rises from the region's near side to its far side along it"
    )
    strength: PositiveFloat = Field(
        default=10.0,
        description="beta, the relaxation rate at the zone's far end [1/s]; default 10"
        " (DualSPHysics' redumax)",
    )


# ---------------------------------------------------------------------------- case


def _shape_checks(shape: Any, loc: Loc, dim: int, errors: list) -> None:
    if isinstance(shape, BoxShape | InletBox | OutletBox):
        _vector(errors, loc + ("min",), shape.min, dim)
        _vector(errors, loc + ("max",), shape.max, dim)
    elif isinstance(shape, SphereShape):
        _vector(errors, loc + ("center",), shape.center, dim)
    elif isinstance(shape, CylinderShape):
        if dim != 3:
            errors.append((loc + ("type",), "a cylinder is 3D only (use a box in 2D)"))
        else:
            _vector(errors, loc + ("center",), shape.center, dim)
            _vector(errors, loc + ("axis",), shape.axis, dim)
    elif isinstance(shape, PolygonShape):
        if dim != 2:
            errors.append((loc + ("type",), "a polygon is 2D only (use a mesh in 3D)"))
        else:
            for i, point in enumerate(shape.points):
                _vector(errors, loc + ("points", i), point, dim)
    elif isinstance(shape, MeshShape):
        if isinstance(shape.scale, list):
            _vector(errors, loc + ("scale",), shape.scale, dim)
        _vector(errors, loc + ("translate",), shape.translate, dim)
        if shape.rotate is not None and len(shape.rotate) != 3:
            errors.append(
                (loc + ("rotate",), f"expected 3 angles (about x, y, z), got {len(shape.rotate)}")
            )
        if shape.translate is None:
            shape.translate = [0.0] * dim
        if shape.rotate is None:
            shape.rotate = [0.0, 0.0, 0.0]
    elif isinstance(shape, HeightmapShape):
        _vector(errors, loc + ("origin",), shape.origin, dim)
        if isinstance(shape.cell, list):
            _vector(errors, loc + ("cell",), shape.cell, dim - 1, dim)
    elif isinstance(shape, UnionShape | DifferenceShape):
        for i, part in enumerate(shape.shapes):
            _shape_checks(part, loc + ("shapes", i), dim, errors)


def _motion_checks(motion: Any, loc: Loc, dim: int, errors: list) -> None:
    if isinstance(motion, LinearMotion):
        _vector(errors, loc + ("velocity",), motion.velocity, dim)
    elif isinstance(motion, RotationMotion):
        _vector(errors, loc + ("center",), motion.center, dim)
        if dim == 2 and motion.axis is not None:
            errors.append((loc + ("axis",), "axis is for 3D only; a 2D rotation is about z"))
        elif dim == 3:
            if motion.axis is None:
                motion.axis = [0.0, 0.0, 1.0]
            elif len(motion.axis) != 3:
                _vector(errors, loc + ("axis",), motion.axis, dim)
            elif not any(motion.axis):
                errors.append((loc + ("axis",), "axis must not be the zero vector"))
    elif isinstance(motion, OscillationMotion):
        _vector(errors, loc + ("direction",), motion.direction, dim)
    elif isinstance(motion, WavePaddleMotion):
        if motion.direction is None:
            motion.direction = [1.0] + [0.0] * (dim - 1)
        _vector(errors, loc + ("direction",), motion.direction, dim)
        if not any(motion.direction):
            errors.append((loc + ("direction",), "direction must not be the zero vector"))
        _vector(errors, loc + ("hinge",), motion.hinge, dim)
        if motion.axis is not None:
            if dim == 2:
                errors.append((loc + ("axis",), "axis is for 3D only; a 2D flap turns about z"))
            else:
                _vector(errors, loc + ("axis",), motion.axis, dim)
                if not any(motion.axis):
                    errors.append((loc + ("axis",), "axis must not be the zero vector"))


class Case(CaseModel):
    """One simulation case: the root of the YAML file."""

    name: Name = Field(description="case name; also the default run-directory name")
    description: str = Field(default="", description="free text")
    dimensions: Literal[2, 3] = Field(description="2 or 3; every vector has this many entries")
    domain: Domain = Field(description="simulated region")
    particles: Particles = Field(description="particle spacing and kernel")
    gravity: Vector | None = Field(
        default=None, description="body acceleration [m/s^2]; default zeros"
    )
    materials: dict[Name, Material] = Field(
        min_length=1, description="material name -> material; `type` selects the model"
    )
    bodies: list[Body] = Field(
        default_factory=list, description="fluid, solid and wall bodies (may be empty with inlets)"
    )
    inlets: list[Inlet] = Field(default_factory=list, description="inflow surfaces")
    outlets: list[Outlet] = Field(
        default_factory=list, description="sinks: regions or surfaces that remove fluid"
    )
    time: TimeControl = Field(description="simulated time and time-step control")
    output: Output = Field(description="frames")
    probes: list[Probe] = Field(default_factory=list, description="time-series probes")
    checkpoint: Checkpoint = Field(default_factory=Checkpoint, description="restart files")
    numerics: Numerics = Field(default_factory=Numerics, description="scheme settings")
    damping_zones: list[DampingZone] = Field(
        default_factory=list,
        description="numerical beaches: regions where the fluid velocity is relaxed to zero",
    )
    wave_zones: list[WaveZone] = Field(
        default_factory=list,
        description="wave forcing zones (force attractors): regions where the fluid is"
        " driven toward a target linear wave",
    )
    moorings: list[Mooring] = Field(
        default_factory=list,
        description="mooring lines from fixed anchors to fairleads on free rigid bodies",
    )
    bubbles: Bubbles | None = Field(
        default=None, description="discrete gas bubbles in the liquid; default none"
    )

    _source: Path | None = PrivateAttr(default=None)
    _base_dir: Path = PrivateAttr(default_factory=Path.cwd)
    _lines: dict = PrivateAttr(default_factory=dict)

    @property
    def source_path(self) -> Path | None:
        """The case file this case was loaded from (None for one built in code)."""
        return self._source

    @property
    def base_dir(self) -> Path:
        """The folder that relative paths inside the case resolve against."""
        return self._base_dir

    def resolve_path(self, relative: str | Path) -> Path:
        """A path of the case (mesh, table, heightmap) resolved against ``base_dir``."""
        path = Path(relative).expanduser()
        return path if path.is_absolute() else self._base_dir / path

    @property
    def h(self) -> float:
        """Smoothing length [m]."""
        return self.particles.h

    def body(self, name: str) -> Body:
        """The body of that name."""
        for body in self.bodies:
            if body.name == name:
                return body
        raise KeyError(name)

    def boundary_method(self, body: Body) -> str:
        """The boundary method of a wall body (its own, or ``numerics.boundary``)."""
        return body.boundary.method or self.numerics.boundary

    @model_validator(mode="after")
    def _whole_case(self) -> Case:
        dim = self.dimensions
        errors: list[tuple[Loc, str]] = []

        # domain
        _vector(errors, ("domain", "min"), self.domain.min, dim)
        _vector(errors, ("domain", "max"), self.domain.max, dim)
        if len(self.domain.min) == len(self.domain.max) == dim:
            for i in range(dim):
                if not self.domain.min[i] < self.domain.max[i]:
                    errors.append(
                        (
                            ("domain", "max"),
                            f"max must be above min on every axis ({AXES[i]}:"
                            f" {self.domain.min[i]} >= {self.domain.max[i]})",
                        )
                    )
                    break
        if self.particles.smoothing_ratio is None:
            solid = any(body.role == "solid" for body in self.bodies)
            self.particles.smoothing_ratio = (
                SOLID_SMOOTHING_RATIO if solid else FLUID_SMOOTHING_RATIO
            )
        if self.domain.periodic is None:
            self.domain.periodic = [False] * dim
        elif len(self.domain.periodic) != dim:
            errors.append(
                (
                    ("domain", "periodic"),
                    f"expected {dim} true/false entries (dimensions: {dim}),"
                    f" got {len(self.domain.periodic)}",
                )
            )
        if self.gravity is None:
            self.gravity = [0.0] * dim
        _vector(errors, ("gravity",), self.gravity, dim)

        material_names = list(self.materials)

        def material_ref(loc: Loc, name: str | None, kind: str | None = None) -> None:
            if name is None:
                return
            if name not in self.materials:
                errors.append(
                    (
                        loc,
                        f"no material named {name!r} in materials"
                        f"{did_you_mean(name, material_names)}"
                        f" (defined: {', '.join(material_names)})",
                    )
                )
            elif kind is not None and self.materials[name].type != kind:
                errors.append(
                    (
                        loc,
                        f"material {name!r} is a {self.materials[name].type} material,"
                        f" a {kind} material is needed here",
                    )
                )

        # bodies
        body_names = [b.name for b in self.bodies]
        seen: set[str] = set()
        for i, body in enumerate(self.bodies):
            loc: Loc = ("bodies", i)
            if body.name in seen:
                errors.append((loc + ("name",), f"duplicate body name {body.name!r}"))
            seen.add(body.name)
            material_ref(loc + ("material",), body.material, MATERIAL_ROLES.get(body.role))
            _shape_checks(body.shape, loc + ("shape",), dim, errors)
            for j, face in enumerate(body.open_faces):
                if AXES.index(face[1]) >= dim:
                    errors.append(
                        (loc + ("open_faces", j), f"face {face!r} does not exist in {dim}D")
                    )
            _vector(errors, loc + ("initial", "velocity"), body.initial.velocity, dim)
            if body.motion is not None:
                _motion_checks(body.motion, loc + ("motion",), dim, errors)
                if isinstance(body.motion, WavePaddleMotion) and body.role != "wall":
                    errors.append(
                        (
                            loc + ("motion", "type"),
                            f"a wave_paddle moves a wall body; {body.name!r} is a {body.role} body",
                        )
                    )
            for j, held in enumerate(body.held or []):
                _shape_checks(held.region, loc + ("held", j, "region"), dim, errors)
                if held.motion is not None:
                    _motion_checks(held.motion, loc + ("held", j, "motion"), dim, errors)
                    if isinstance(held.motion, WavePaddleMotion):
                        errors.append(
                            (
                                loc + ("held", j, "motion", "type"),
                                "a wave_paddle moves a wall body, not held solid particles",
                            )
                        )

        # inlets and outlets: unique names, fluid materials, flat patches or boxes
        for kind, patches in (("inlet", self.inlets), ("outlet", self.outlets)):
            seen = set()
            for i, patch in enumerate(patches):
                loc = (kind + "s", i)
                if patch.name in seen:
                    errors.append((loc + ("name",), f"duplicate {kind} name {patch.name!r}"))
                seen.add(patch.name)
                material_ref(loc + ("material",), patch.material, "fluid")
                _shape_checks(patch.shape, loc + ("shape",), dim, errors)
                if kind == "inlet" and isinstance(patch.velocity, list):
                    _vector(errors, loc + ("velocity",), patch.velocity, dim)

        moving = any(b.role in (*FILLED_ROLES, "grains") for b in self.bodies) or any(
            b.role == "rigid" and b.motion is None for b in self.bodies
        )
        if not moving and not self.inlets:
            errors.append(
                (
                    ("bodies",),
                    "nothing moves: give a body with role fluid or solid, a free rigid body"
                    " or an inlet",
                )
            )

        # probes
        seen = set()
        for i, probe in enumerate(self.probes):
            loc = ("probes", i)
            if probe.name in seen:
                errors.append((loc + ("name",), f"duplicate probe name {probe.name!r}"))
            seen.add(probe.name)
            if isinstance(probe, PointProbe):
                _vector(errors, loc + ("position",), probe.position, dim)
                material_ref(loc + ("material",), probe.material)
            elif isinstance(probe, GaugeProbe):
                _vector(errors, loc + ("position",), probe.position, dim - 1, dim)
            elif isinstance(probe, ExtentProbe):
                material_ref(loc + ("material",), probe.material)
                if AXES.index(probe.axis) >= dim:
                    errors.append(
                        (loc + ("axis",), f"axis {probe.axis!r} does not exist in {dim}D")
                    )
            elif isinstance(probe, BodyProbe):
                if probe.body not in body_names:
                    errors.append(
                        (
                            loc + ("body",),
                            f"no body named {probe.body!r}{did_you_mean(probe.body, body_names)}"
                            f" (defined: {', '.join(body_names)})",
                        )
                    )
            elif isinstance(probe, MooringProbe):
                names = [m.name for m in self.moorings]
                if probe.mooring not in names:
                    errors.append(
                        (
                            loc + ("mooring",),
                            f"no mooring named {probe.mooring!r}"
                            f"{did_you_mean(probe.mooring, names)}"
                            f" (defined: {', '.join(names) or 'none'})",
                        )
                    )
            elif isinstance(probe, TotalsProbe):
                material_ref(loc + ("material",), probe.material)

        # damping zones: unique names, shapes of the case's dimension, a direction
        seen = set()
        for i, zone in enumerate(self.damping_zones):
            loc = ("damping_zones", i)
            if zone.name in seen:
                errors.append((loc + ("name",), f"duplicate damping-zone name {zone.name!r}"))
            seen.add(zone.name)
            _shape_checks(zone.region, loc + ("region",), dim, errors)
            _vector(errors, loc + ("direction",), zone.direction, dim)
            if not any(zone.direction):
                errors.append((loc + ("direction",), "direction must not be the zero vector"))

        # wave zones: unique names, shapes of the case's dimension, a direction
        seen = set()
        for i, zone in enumerate(self.wave_zones):
            loc = ("wave_zones", i)
            if zone.name in seen:
                errors.append((loc + ("name",), f"duplicate wave-zone name {zone.name!r}"))
            seen.add(zone.name)
            _shape_checks(zone.region, loc + ("region",), dim, errors)
            _vector(errors, loc + ("direction",), zone.direction, dim)
            if not any(zone.direction):
                errors.append((loc + ("direction",), "direction must not be the zero vector"))

        if self.output.directory is None:
            self.output.directory = f"runs/{self.name}"

        errors.extend(heat_checks(self))
        errors.extend(solid_checks(self))
        errors.extend(mooring_checks(self))
        errors.extend(bubble_checks(self))
        if errors:
            raise PydanticCustomError(
                "case_check", "{message}", {"message": errors[0][1], "errors": errors}
            )
        return self


# ---------------------------------------------------------------------------- schema


def case_json_schema() -> dict:
    """The JSON schema of a case file (for editors: yaml-language-server)."""
    schema = Case.model_json_schema()
    schema.pop("title", None)
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://sphcli.invalid/schemas/case.schema.json",
        "title": "sphcli case",
        **schema,
    }


def case_json_schema_text() -> str:
    """The schema as written to ``schemas/case.schema.json``."""
    return json.dumps(case_json_schema(), indent=2, sort_keys=False) + "\n"


def write_schema(path: Path = SCHEMA_PATH) -> Path:
    """Rewrite the schema file (run after changing a model)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(case_json_schema_text(), encoding="utf-8")
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write_schema())
