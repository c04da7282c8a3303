"""Material models of case files: the fluid, its equation of state, heat and rheology.

The keys are those of ``CASE_FORMAT.md`` ("Heat, solidification, rheology")::

    viscosity: 1.3e-3                     # a number [Pa s], or a law (``law`` selects it)
    viscosity: {law: power_law, consistency: 0.5, index: 0.6, min: 1.0e-4, max: 10.0}
    thermal: {conductivity: 90.0, specific_heat: 1180.0}   # or specific_heat: {file: c.csv}
    phase_change: {latent_heat: 3.97e5, solidus: 913.0, liquidus: 933.0}

Tables (``{file: ...}``) are only named here; set-up reads them with
``sphcli.io.tables.read_property_table`` and turns a bad one into a case error, so
validating a case never opens a file. Checks that need the rest of the case (every
body of a material with ``thermal`` has an initial temperature, ...) run in
``sphcli.case.models.Case``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Annotated, ClassVar, Literal, Union

from pydantic import Field, model_validator

from sphcli.case.base import (
    CaseModel,
    FiniteFloat,
    NonNegativeFloat,
    PositiveFloat,
    number_or,
)

# ---------------------------------------------------------------------------- tables


class TemperatureTable(CaseModel):
    """A property against temperature from a two-column CSV: temperature [K], strictly
    increasing, then the value, interpolated linearly and held beyond the first and last
    row. A header line and ``#`` comments are skipped."""

    file: str = Field(
        description="CSV of temperature [K] and the value, relative to the case folder"
    )


# ---------------------------------------------------------------------------- viscosity laws

REGULARISATION = 1000.0
_REGULARISATION_TEXT = (
    "Papanastasiou exponent m [s]: the yield term is tau_y (1 - exp(-m gamma_dot)) / gamma_dot,"
    " so the viscosity at rest is finite (mu_p + tau_y m for bingham); larger m is closer"
    f" to the ideal yield stress and stiffer; default {REGULARISATION:g} s"
)

ViscosityBound = Annotated[
    PositiveFloat | None,
    Field(default=None, description="lower bound of the viscosity [Pa s]; default none"),
]
ViscosityCap = Annotated[
    PositiveFloat | None,
    Field(
        default=None,
        description="upper bound of the viscosity [Pa s]; default none (it also bounds"
        " the viscous time step)",
    ),
]
PowerIndex = Annotated[
    float,
    Field(
        gt=0,
        le=2,
        allow_inf_nan=False,
        description="flow index n in (0, 2] [-]: below 1 shear thinning, 1 Newtonian, above 1"
        " shear thickening",
    ),
]


class _ViscosityLaw(CaseModel):
    """What every law shares: ``min`` and ``max`` clip the law's viscosity. Each law
    declares them last (a field declared here would come first in a dumped case)."""

    @model_validator(mode="after")
    def _bounds(self) -> _ViscosityLaw:
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"min ({self.min:g}) must not exceed max ({self.max:g})")
        return self

    def law_viscosity(self) -> float | None:
        """The law's representative viscosity [Pa s] (each law documents which)."""
        raise NotImplementedError

    def reference_viscosity(self) -> float | None:
        """``max`` when given, else the law's representative viscosity; None for a table
        without ``max`` (its largest value is known once set-up reads it)."""
        return self.max if self.max is not None else self.law_viscosity()


class ArrheniusViscosity(_ViscosityLaw):
    """Temperature-dependent viscosity (Arrhenius / Andrade): a melt thickening as it cools,

    mu(T) = reference exp(activation_temperature (1/T - 1/reference_temperature)) [Pa s],

    activation_temperature = E_a / R. It reads the temperature: meant for a material with
    ``thermal``. Representative viscosity: ``reference`` (at the reference temperature)."""

    law: Literal["arrhenius"] = Field(default="arrhenius", description="viscosity law: arrhenius")
    reference: PositiveFloat = Field(description="viscosity at reference_temperature [Pa s]")
    reference_temperature: PositiveFloat = Field(description="reference temperature T_ref [K]")
    activation_temperature: NonNegativeFloat = Field(
        description="activation energy over the gas constant, E_a / R [K]; 0 = constant"
    )
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> float:
        return self.reference


class PowerLawViscosity(_ViscosityLaw):
    """Power-law (Ostwald-de Waele) fluid: mu = consistency gamma_dot^(index - 1) [Pa s],
    gamma_dot the shear rate [1/s]. With index < 1 mu grows without bound as the shear
    rate vanishes: give ``max``. Representative viscosity: ``consistency`` (mu at
    gamma_dot = 1/s)."""

    law: Literal["power_law"] = Field(default="power_law", description="viscosity law: power_law")
    consistency: PositiveFloat = Field(description="consistency K [Pa s^n]")
    index: PowerIndex
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> float:
        return self.consistency


class BinghamViscosity(_ViscosityLaw):
    """Bingham plastic, regularised (Papanastasiou 1987):

    mu = plastic_viscosity + yield_stress (1 - exp(-regularisation gamma_dot)) / gamma_dot.

    At rest mu -> plastic_viscosity + yield_stress regularisation, which may make the
    viscous time step very small: ``max`` caps it. Representative viscosity:
    ``plastic_viscosity``."""

    law: Literal["bingham"] = Field(default="bingham", description="viscosity law: bingham")
    plastic_viscosity: PositiveFloat = Field(description="plastic viscosity mu_p [Pa s]")
    yield_stress: NonNegativeFloat = Field(description="yield stress tau_y [Pa]")
    regularisation: PositiveFloat = Field(default=REGULARISATION, description=_REGULARISATION_TEXT)
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> float:
        return self.plastic_viscosity


class HerschelBulkleyViscosity(_ViscosityLaw):
    """Herschel-Bulkley fluid, regularised as ``bingham``:

    mu = consistency gamma_dot^(index - 1)
         + yield_stress (1 - exp(-regularisation gamma_dot)) / gamma_dot.

    Representative viscosity: ``consistency``."""

    law: Literal["herschel_bulkley"] = Field(
        default="herschel_bulkley", description="viscosity law: herschel_bulkley"
    )
    consistency: PositiveFloat = Field(description="consistency K [Pa s^n]")
    index: PowerIndex
    yield_stress: NonNegativeFloat = Field(description="yield stress tau_y [Pa]")
    regularisation: PositiveFloat = Field(default=REGULARISATION, description=_REGULARISATION_TEXT)
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> float:
        return self.consistency


class CrossViscosity(_ViscosityLaw):
    """Cross (1965) fluid:

    mu = infinite_shear + (zero_shear - infinite_shear) / (1 + (time_constant gamma_dot)^index).

    Representative viscosity: the larger of ``zero_shear`` and ``infinite_shear``."""

    law: Literal["cross"] = Field(default="cross", description="viscosity law: cross")
    zero_shear: PositiveFloat = Field(description="viscosity at vanishing shear rate mu_0 [Pa s]")
    infinite_shear: NonNegativeFloat = Field(
        description="viscosity at infinite shear rate mu_inf [Pa s]"
    )
    time_constant: PositiveFloat = Field(description="time constant lambda [s]")
    index: PositiveFloat = Field(description="rate exponent n [-]")
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> float:
        return max(self.zero_shear, self.infinite_shear)


class TableViscosity(_ViscosityLaw):
    """Viscosity against temperature from a CSV table (temperature [K], viscosity [Pa s]),
    interpolated linearly. It reads the temperature: meant for a material with
    ``thermal``. Representative viscosity: ``max``, or the table's largest value (known
    once set-up reads it)."""

    law: Literal["table"] = Field(default="table", description="viscosity law: table")
    of: Literal["temperature"] = Field(description="what the table's first column is")
    file: str = Field(
        description="CSV of temperature [K] and viscosity [Pa s], relative to the case folder"
    )
    min: ViscosityBound
    max: ViscosityCap

    def law_viscosity(self) -> None:
        return None


ViscosityLaw = Annotated[
    Union[  # noqa: UP007
        ArrheniusViscosity,
        PowerLawViscosity,
        BinghamViscosity,
        HerschelBulkleyViscosity,
        CrossViscosity,
        TableViscosity,
    ],
    Field(discriminator="law"),
]
#: laws whose viscosity depends on the temperature
TEMPERATURE_LAWS = ("arrhenius", "table")

# ---------------------------------------------------------------------------- equation of state


class TaitEOS(CaseModel):
    """Tait equation of state P = rho0 c_s^2 / gamma ((rho/rho0)^gamma - 1) + P_b."""

    gamma: PositiveFloat = Field(default=7.0, description="Tait exponent gamma [-]")
    background_pressure: FiniteFloat = Field(
        default=0.0, description="background pressure P_b added to the Tait pressure [Pa]"
    )


# ---------------------------------------------------------------------------- heat


class ThermalProperties(CaseModel):
    """Heat conduction in a material (YAML key ``thermal``): the temperature T follows
    from the enthalpy H = int c dT (+ latent heat with ``phase_change``), and
    rho dH/dt = div(k grad T) (Cleary & Monaghan 1999). Giving it switches heat on: every
    body and inlet of the material then needs a temperature."""

    conductivity: number_or(PositiveFloat, TemperatureTable) = Field(
        description="thermal conductivity k [W/m/K]: a number, or {file: k_of_T.csv} with"
        " rows temperature [K], k [W/m/K] (e.g. a solid and a liquid phase)"
    )
    specific_heat: number_or(PositiveFloat, TemperatureTable) = Field(
        description="specific heat capacity c [J/kg/K]: a number, or {file: c_of_T.csv}"
        " with rows temperature [K], c [J/kg/K]"
    )


class PhaseChange(CaseModel):
    """Solidification and melting between solidus and liquidus (enthalpy method):

    H = int c dT + L (1 - f_s(T)),

    f_s the solid fraction, 1 below the solidus and 0 above the liquidus. Needs
    ``thermal`` on the same material. For a pure substance give a narrow interval."""

    latent_heat: NonNegativeFloat = Field(description="latent heat of fusion L [J/kg]")
    solidus: PositiveFloat = Field(description="solidus temperature: fully solid below [K]")
    liquidus: PositiveFloat = Field(
        description="liquidus temperature: fully liquid above; above solidus [K]"
    )
    solid_fraction: number_or(Literal["linear"], TemperatureTable) = Field(
        default="linear",
        description="f_s(T): linear (from 1 at the solidus to 0 at the liquidus), or"
        " {file: fs_of_T.csv} with rows temperature [K], f_s [-]",
    )
    mushy_viscosity_factor: float = Field(
        default=1.0,
        ge=1,
        allow_inf_nan=False,
        description="factor on the viscosity as f_s -> 1 (the mushy zone thickens) [-]; 1 = none",
    )
    rigid_above: float | None = Field(
        default=None,
        gt=0,
        le=1,
        allow_inf_nan=False,
        description="solid fraction in (0, 1] above which a particle moves no more (frozen)"
        " [-]; default never",
    )

    @model_validator(mode="after")
    def _interval(self) -> PhaseChange:
        if not self.solidus < self.liquidus:
            raise ValueError(
                f"solidus ({self.solidus:g} K) must be below liquidus ({self.liquidus:g} K)"
            )
        return self


# ---------------------------------------------------------------------------- fluid

_SOLID_KEY = "is a key of solid materials (type: solid), not of fluids"


class FluidMaterial(CaseModel):
    """A weakly compressible fluid: Newtonian or with a viscosity law, optionally with
    heat conduction (``thermal``) and solidification (``phase_change``)."""

    misplaced_keys: ClassVar[dict[str, str]] = {
        "plasticity": f"plasticity {_SOLID_KEY}; a fluid that yields takes a viscosity law:"
        " viscosity: {law: bingham, ...} or {law: herschel_bulkley, ...}",
        **{
            key: f"{key} {_SOLID_KEY}"
            for key in ("youngs_modulus", "poisson_ratio", "bulk_modulus", "shear_modulus")
        },
        "damage": f"damage (brittle fracture) {_SOLID_KEY}",
    }

    type: Literal["fluid"] = Field(default="fluid", description="material model: fluid")
    density: PositiveFloat = Field(description="rest density rho0 [kg/m^3]")
    viscosity: number_or(NonNegativeFloat, ViscosityLaw) = Field(
        description="dynamic viscosity mu [Pa s]: a number, or a law selected by `law`"
        " (arrhenius, power_law, bingham, herschel_bulkley, cross, table)"
    )
    sound_speed: PositiveFloat | None = Field(
        default=None,
        description="artificial speed of sound c_s [m/s]; give this or reference_velocity",
    )
    reference_velocity: PositiveFloat | None = Field(
        default=None,
        description="largest expected flow speed V [m/s]; c_s = 10 V (density variation"
        " about 1%); give this or sound_speed",
    )
    eos: TaitEOS = Field(default_factory=TaitEOS, description="equation of state")
    thermal: ThermalProperties | None = Field(
        default=None, description="heat conduction; default none (isothermal)"
    )
    phase_change: PhaseChange | None = Field(
        default=None, description="solidification between solidus and liquidus; needs thermal"
    )

    @model_validator(mode="after")
    def _one_speed(self) -> FluidMaterial:
        if (self.sound_speed is None) == (self.reference_velocity is None):
            raise ValueError("give exactly one of sound_speed and reference_velocity")
        return self

    @model_validator(mode="after")
    def _heat_needs_thermal(self) -> FluidMaterial:
        if self.thermal is not None:
            return self
        if self.phase_change is not None:
            raise ValueError(
                "phase_change needs a thermal key (conductivity, specific_heat) on the same"
                " material"
            )
        return self

    def resolved_sound_speed(self) -> float:
        """c_s [m/s]: ``sound_speed``, or 10 x ``reference_velocity``."""
        if self.sound_speed is not None:
            return self.sound_speed
        assert self.reference_velocity is not None
        return 10.0 * self.reference_velocity

    @property
    def viscosity_law(self) -> str:
        """``newtonian`` for a number, else the law's name (``power_law``, ...)."""
        return "newtonian" if isinstance(self.viscosity, float) else self.viscosity.law

    def reference_viscosity(self, table_values: Sequence[float] | None = None) -> float:
        """A representative, upper viscosity for estimates (the viscous time step) [Pa s].

        A number is itself; a law gives its ``max`` when set, else its own value
        (arrhenius: ``reference``; power_law, herschel_bulkley: ``consistency``; bingham:
        ``plastic_viscosity``; cross: the larger of ``zero_shear`` and
        ``infinite_shear``); a table without ``max`` gives the largest of
        ``table_values``, the viscosities set-up read from its file.
        """
        if isinstance(self.viscosity, float):
            return self.viscosity
        value = self.viscosity.reference_viscosity()
        if value is not None:
            return value
        if not table_values:
            raise ValueError(
                "a viscosity table's reference value is its largest entry: pass the table's"
                " viscosities (table_values) or give max"
            )
        return float(max(table_values))


# ---------------------------------------------------------------------------- grains


class GrainMaterial(CaseModel):
    """The material of discrete grains (``role: grains`` bodies; physics/grains.py):
    rigid spheres whose contacts follow a Hertz-Mindlin or a linear law."""

    type: Literal["grain"] = Field(description="material model: grain (discrete elements)")
    density: PositiveFloat = Field(description="grain density [kg/m^3]")
    youngs_modulus: PositiveFloat = Field(
        description="Young's modulus E [Pa] of the contact law (DEM practice often softens"
        " it: the grain step is 20 % of the Rayleigh time, which scales as 1 / sqrt(E))"
    )
    poisson_ratio: float = Field(
        ge=0.0, lt=0.5, allow_inf_nan=False, description="Poisson's ratio nu in [0, 0.5) [-]"
    )
    restitution: float = Field(
        gt=0.0,
        le=1.0,
        allow_inf_nan=False,
        description="coefficient of restitution e in (0, 1] [-] of a normal impact (the"
        " damping is solved for it: the rebound is e at every speed)",
    )
    friction: NonNegativeFloat = Field(
        default=0.0, description="Coulomb friction coefficient mu of contacts [-]; default 0"
    )
    rolling_friction: NonNegativeFloat = Field(
        default=0.0,
        description="rolling friction coefficient mu_r [-]: a torque mu_r R* F_n against"
        " the relative rotation of a contact (real grains are not ideal spheres:"
        " 0.01-0.1); default 0 (ideal spheres roll freely)",
    )
    contact: Literal["hertz_mindlin", "linear"] = Field(
        default="hertz_mindlin",
        description="contact law: hertz_mindlin (Hertz normal, Mindlin tangential spring"
        " with Coulomb cap) or linear (spring-dashpot, k = 2 E* R*)",
    )
