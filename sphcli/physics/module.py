"""The physics-module seam: what a physics declares, and how the time loop calls it.

A physics module (fluid, walls, heat, later solids, damage, rigid bodies, ...) is an
object the time loop (solver/simulation.py) holds in a list. The loop knows physics
only through this interface; it orders the stages, and nothing else:

    prepare(sim, t)        per-particle updates before the pair passes: equation of
                           state, temperature from enthalpy, viscosity laws
    rates(sim, t)          pair passes per relation (fluid-fluid, fluid-wall, ...):
                           each adds into its declared rate arrays (gather only);
                           the module listed first overwrites the shared rates
    predict(sim, dt)       bodies with their own state (rigid bodies): advance it to
                           where the integrator evaluates the rates, and place their
                           particles there (before the rate evaluation of a step)
    correct(sim, dt)       ... and complete the step with the rates evaluated there
    finish(sim)            after the integrator: floors, shifting, frozen particles
    store(sim)             state kept outside the state's arrays (a coupled solver's)
                           into ``state.extra``, before a checkpoint or a copy of it
    dt_limit(sim)          the largest stable step of this physics without the CFL
                           factor [s] (inf when it sets none); the loop takes
                           dt = cfl * min over modules, capped by time.dt_max

Each module declares its fields per particle set (``fields``: name, components, unit,
saved in frames / checkpoints, and for an integrated field the name of its rate) and
the (set, field, rate) triples the integrator advances (``integrated``) and the sets
whose particles move with their accelerations (``moves``): the
integrator advances every declared pair, so a new physics needs no edit there, nor in
io/, which writes what the state holds. A module that is off is not in the list and
costs nothing.

Kernels stay plain numba functions of arrays, scalars and tuples (STYLE.md); a module
only gathers their arguments from the state and calls them.
"""

import math
from dataclasses import dataclass

import numpy as np


class PhysicsError(RuntimeError):
    """A physics module cannot go on with the run (a grain touching more neighbours than
    it keeps, a contact it cannot share): the simulation stops as diverged (exit 3)
    with this message, at the time and step it names."""


@dataclass(frozen=True)
class FieldSpec:
    """A per-particle array a module needs: a scalar, a ``vector`` (dim components) or a
    ``tensor`` (dim x dim components), with its ``unit``. ``rate`` names the field that
    holds its time derivative when the integrator advances it."""

    name: str
    vector: bool = False
    dtype: type = np.float64
    tensor: bool = False
    unit: str = ""
    rate: str | None = None


class PhysicsModule:
    """Base of every physics module: every stage does nothing unless overridden."""

    #: the name of the module; also its timer in ``Simulation.timers``
    name = "module"
    #: True for a module that moves wall particles (the loop then re-bins the walls
    #: every step)
    moves_walls = False

    def fields(self) -> dict[str, tuple[FieldSpec, ...]]:
        """Fields this module needs, by particle-set name (allocated by the loop)."""
        return {}

    def integrated(self) -> tuple[tuple[str, str, str], ...]:
        """(set, field, rate) triples the integrator advances like the density."""
        return ()

    def moves(self) -> tuple[str, ...]:
        """Particle sets whose positions and velocities the integrator advances with
        their ``acc`` field (the fluid; the solids), each binned in its own cell list."""
        return ()

    def prepare(self, sim, time: float) -> None:
        """Per-particle updates before the pair passes at ``time``."""

    def rates(self, sim, time: float) -> None:
        """Pair passes at ``time``: add into this module's rate arrays."""

    def predict(self, sim, dt: float) -> None:
        """Advance this module's own state to where the step's rates are evaluated."""

    def correct(self, sim, dt: float) -> None:
        """Complete the step of this module's own state with the rates just evaluated."""

    def store(self, sim) -> None:
        """Put state this module keeps elsewhere into ``sim.state.extra``."""

    def finish(self, sim) -> None:
        """Per-particle updates after the integrator has advanced a step."""

    def dt_limit(self, sim) -> float:
        """Largest stable step of this physics before the CFL factor [s]."""
        return math.inf
