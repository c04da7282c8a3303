"""Case -> wave zones and damping zones: the resolved zones of physics/damping.py
(numerical beaches) and physics/wave_forcing.py (force attractors) and their modules.

A zone's extent along its direction is that of its region's bounding box; a wave
zone's direction is horizontal and its wave number follows from the case's |g|. Each
zone must hold fluid at t = 0 (``check_zones``), unless inlets may bring it later.
"""

import math
from functools import partial

import numpy as np

from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.geometry.shapes import GeometryError, build_shape
from sphcli.physics.damping import DampingModule, Zone, zone_extent, zone_particles
from sphcli.physics.wave_forcing import ForcingZone, WaveForcingModule
from sphcli.solver.config import SolverConfig
from sphcli.solver.motion import wave_number
from sphcli.solver.state import ParticleSet


def _zone_frame(case: Case, path: str, zone, kind: str):
    """(shape, lo, hi, e, a, L) of a damping or wave zone: its region's shape and
    bounding box, the unit direction e and the box's near end a and length L along it
    (physics/damping.zone_extent); a case error where the region is bad or has no
    finite extent along e."""
    try:
        shape = build_shape(zone.region, case.dimensions, case.base_dir)
    except GeometryError as exc:
        raise case_error(case, f"{path}.region", str(exc)) from exc
    lo, hi = (np.asarray(b, dtype=float) for b in shape.bounds())
    e = np.asarray(zone.direction, dtype=float)
    e /= np.linalg.norm(e)
    start, length = zone_extent(lo, hi, e)
    if not (math.isfinite(length) and length > 0.0):
        raise case_error(
            case,
            f"{path}.region",
            f"{kind} zone {zone.name!r} has no finite extent along its direction",
        )
    return shape, lo, hi, e, start, length


def damping_zones(case: Case) -> list[Zone]:
    """The resolved damping zones of the case (physics/damping.py): each zone's extent
    along its direction is that of its region's bounding box."""
    zones = []
    for i, z in enumerate(case.damping_zones):
        shape, lo, hi, e, start, length = _zone_frame(case, f"damping_zones[{i}]", z, "damping")
        zones.append(Zone(z.name, shape, lo, hi, e, start, length, z.strength))
    return zones


def add_damping_module(case: Case, config: SolverConfig) -> None:
    """Damping zones on: their module in ``config`` (no-op without zones)."""
    if case.damping_zones:
        config.extra_modules.append(partial(DampingModule, damping_zones(case)))


def wave_zones(case: Case) -> list[ForcingZone]:
    """The resolved wave forcing zones of the case (physics/wave_forcing.py): the extent
    of each along its (horizontal) direction is that of its region's bounding box; the
    wave number from the case's |g|."""
    zones = []
    g = np.asarray(case.gravity, dtype=float)
    g_abs = float(np.linalg.norm(g))
    for i, z in enumerate(case.wave_zones):
        path = f"wave_zones[{i}]"
        if g_abs == 0.0:
            raise case_error(case, path, "a wave zone needs gravity (the case's is zero)")
        shape, lo, hi, e, start, length = _zone_frame(case, path, z, "wave")
        up = -g / g_abs
        if abs(float(e @ up)) > 1e-9:
            raise case_error(
                case,
                f"{path}.direction",
                "the wave direction must be horizontal (normal to gravity)",
            )
        omega = 2.0 * math.pi / z.period
        ramp = 2.0 * z.period if z.ramp is None else z.ramp
        zones.append(
            ForcingZone(
                z.name,
                shape,
                lo,
                hi,
                e,
                up,
                start,
                length,
                z.height,
                omega,
                wave_number(omega, z.depth, g_abs),
                z.depth,
                ramp,
                z.strength,
                z.surface,
            )
        )
    return zones


def add_wave_forcing_module(case: Case, config: SolverConfig) -> None:
    """Wave forcing zones on: their module in ``config`` (no-op without zones)."""
    if case.wave_zones:
        zones = wave_zones(case)
        config.extra_modules.append(
            lambda cfg, state: WaveForcingModule(zones, case.particles.spacing, cfg, state)
        )


def check_zones(case: Case, fluid: ParticleSet) -> None:
    """Every damping and wave zone holds fluid at t = 0 (a zone outside the water, or
    outside the domain, would do nothing), unless inlets may bring fluid later."""
    if case.inlets:
        return
    for key, what, zones in (
        ("damping_zones", "damping zone", damping_zones(case)),
        ("wave_zones", "wave zone", wave_zones(case)),
    ):
        for i, zone in enumerate(zones):
            if not len(zone_particles(zone, fluid["x"])):
                raise case_error(
                    case,
                    f"{key}[{i}].region",
                    f"{what} {zone.name!r} holds no fluid particle at t = 0 (it lies"
                    " outside the water or the domain)",
                )
