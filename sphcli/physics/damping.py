"""Damping zones: numerical beaches that absorb the waves reaching the end of a flume.

After every step the velocity of each fluid particle inside a zone is relaxed toward
zero, more strongly the deeper it is in the zone (the damping zone of DualSPHysics:
Altomare, Dominguez, Crespo, Gonzalez-Cao, Suzuki, Gomez-Gesteira & Troch, "Long-crested
wave generation and absorption for SPH-based DualSPHysics model", Coastal Engineering
127 (2017) 37):

    v <- v f,   f = clip(1 - dt beta s^2, 0, 1),   s = clip((x . e - a) / L, 0, 1)

with e the unit direction into the zone (the waves travel along it), a and a + L the
near and far ends of the zone's bounding box along e, beta [1/s] the relaxation rate at
the far end (``strength``, default 10 1/s: DualSPHysics' ``redumax``) and dt the step
just taken. Over many steps this is dv/dt = -beta s^2 v, a friction that rises
quadratically from nothing at the zone's entry, so an incoming wave sees no abrupt
change to reflect from. The factor f is clipped to [0, 1]: the update never reverses or
amplifies a velocity, whatever dt beta, so it is unconditionally stable and sets no time
step limit. All velocity components are damped; positions, densities and pressures are
left to the flow. Off (no ``damping_zones``) the module is not in the list and costs
nothing.

Cost per step: a bounding-box test of every fluid particle, the region's ``contains``
on those inside the box, and the update of those inside the region; measured 0.23 ms
of a 7.9 ms step (3 %) in cases/wave_flume_2d.yaml (8,720 fluid particles, a box zone
over a third of the flume, one thread).
"""

from dataclasses import dataclass

import numpy as np
from numba import njit

from sphcli.physics.module import PhysicsModule


@njit(cache=True)
def damping_factor(s, dt_beta):
    """f = clip(1 - dt beta s^2, 0, 1) at relative depth ``s`` in [0, 1] into the zone
    for ``dt_beta`` = dt beta [-]."""
    f = 1.0 - dt_beta * s * s
    if f < 0.0:
        return 0.0
    if f > 1.0:
        return 1.0
    return f


@njit(cache=True)
def in_bounds(x, lo, hi):
    """Mask of the points of ``x`` (n, dim) inside the box [lo, hi] (boundary included)."""
    n, dim = x.shape
    out = np.ones(n, dtype=np.bool_)
    for i in range(n):
        for d in range(dim):
            if x[i, d] < lo[d] or x[i, d] > hi[d]:
                out[i] = False
                break
    return out


@njit(cache=True)
def damp_velocities(x, v, index, direction, start, length, dt_beta):
    """v_i <- v_i f(s_i) for the particles ``index`` (module docstring), with
    s = clip((x . e - start) / length, 0, 1), e = ``direction`` (unit)."""
    dim = x.shape[1]
    for k in range(index.shape[0]):
        i = index[k]
        along = 0.0
        for d in range(dim):
            along += x[i, d] * direction[d]
        s = min(max((along - start) / length, 0.0), 1.0)
        f = damping_factor(s, dt_beta)
        for d in range(dim):
            v[i, d] *= f


@dataclass
class Zone:
    """One resolved damping zone: its ``shape`` (geometry.shapes), bounding box
    ``lo``/``hi`` [m], unit ``direction``, ``start`` a and ``length`` L [m] along it, and
    ``strength`` beta [1/s]."""

    name: str
    shape: object
    lo: np.ndarray
    hi: np.ndarray
    direction: np.ndarray
    start: float
    length: float
    strength: float


def zone_extent(lo: np.ndarray, hi: np.ndarray, direction: np.ndarray) -> tuple[float, float]:
    """(a, L): the near end and the length along unit ``direction`` of the box [lo, hi]
    (the extremes of its corners' projections)."""
    dim = len(lo)
    corners = np.array(
        [[hi[d] if (c >> d) & 1 else lo[d] for d in range(dim)] for c in range(2**dim)]
    )
    proj = corners @ direction
    return float(proj.min()), float(proj.max() - proj.min())


def zone_particles(zone: Zone, x: np.ndarray) -> np.ndarray:
    """Indices of the points of ``x`` inside the zone's region."""
    candidates = np.flatnonzero(in_bounds(x, zone.lo, zone.hi))
    if not len(candidates):
        return candidates
    return candidates[zone.shape.contains(x[candidates])]


class DampingModule(PhysicsModule):
    """Damping zones on the seam (physics/module.py): after each step, the velocities of
    the fluid particles in every zone relaxed toward zero (module docstring)."""

    name = "damping"

    def __init__(self, zones: list[Zone], config, state):
        self.zones = zones

    def finish(self, sim):
        fluid = sim.state.fluid
        if not len(fluid):
            return
        x, v = fluid["x"], fluid["v"]
        dt = sim.state.dt
        for zone in self.zones:
            index = zone_particles(zone, x)
            if len(index):
                damp_velocities(
                    x, v, index, zone.direction, zone.start, zone.length, dt * zone.strength
                )
