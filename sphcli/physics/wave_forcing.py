"""Wave forcing zones: the seed's force attractor, which drives the water in a region
toward a target linear wave (the wave maker of a periodic domain, where no paddle can
stand).

After every step the velocity of each fluid particle inside a zone is relaxed toward
the velocity of the target wave at its position (a relaxation zone: Jacobsen, Fuhrman &
Fredsoe, "A wave generation toolbox for the open-source CFD library: OpenFoam",
Int. J. Numer. Meth. Fluids 70 (2012) 1073; the seed's "force attractor"):

    v <- v + f (u_w(x, t) - v),   f = clip(dt beta w(s), 0, 1),   w(s) = sin^2(pi s)

with s = clip((x . e - a) / L, 0, 1) across the zone's bounding box along the wave
direction e (a, a + L its near and far ends), so the forcing fades to nothing at both
ends of the zone and the generated wave leaves it without a jump, and beta [1/s] the
rate in the zone's middle (``strength``). Over many steps this is the force
dv/dt = beta w (u_w - v), which attracts the flow to the target; f <= 1 keeps it
unconditionally stable.

The target is the linear (Airy) progressive wave of height H and period T in water of
depth h (Dean & Dalrymple 1991, ch. 3), omega = 2 pi / T, k from the dispersion
relation omega^2 = g k tanh(kh) (solver/motion.wave_number), phase
theta = k (x . e - a) - omega t, elevation z = (x . up) - z_s above the still-water
level z_s:

    u_w = r(t) (H / 2) omega [cosh k(z + h) / sinh kh  cos theta  e
                              + sinh k(z + h) / sinh kh  sin theta  up]

with z capped at 0 above the still-water level (the velocity of the still-water level
carries up into the crests) and r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r the ramp
of the wave paddles (``ramp``, default two periods). z_s is the zone's ``surface``, or
the highest fluid particle in the zone at t = 0 plus half a spacing (kept in
``state.extra``, so a restart uses the same level).

Off (no ``wave_zones``) the module is not in the list and costs nothing.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from sphcli.physics.damping import zone_particles
from sphcli.physics.module import PhysicsModule


@njit(cache=True)
def force_toward_wave(x, v, index, wave, frame, dt_beta, ramp):
    """v_i <- v_i + f (u_w - v_i) for the particles ``index`` (module docstring).

    ``wave`` = (H / 2, omega, k, h, t); ``frame`` = (e, up (unit vectors of x's
    dimension), a, L, z_s)."""
    half_height, omega, k, depth, t = wave
    e, up, start, length, surface = frame
    dim = x.shape[1]
    sinh_kh = math.sinh(k * depth)
    amp = ramp * half_height * omega / sinh_kh
    for slot in range(index.shape[0]):
        i = index[slot]
        along = 0.0
        height = 0.0
        for d in range(dim):
            along += x[i, d] * e[d]
            height += x[i, d] * up[d]
        s = min(max((along - start) / length, 0.0), 1.0)
        weight = math.sin(math.pi * s) ** 2
        f = min(max(dt_beta * weight, 0.0), 1.0)
        if f == 0.0:
            continue
        z = min(height - surface, 0.0)
        theta = k * (along - start) - omega * t
        horizontal = amp * math.cosh(k * (z + depth)) * math.cos(theta)
        vertical = amp * math.sinh(k * (z + depth)) * math.sin(theta)
        for d in range(dim):
            target = horizontal * e[d] + vertical * up[d]
            v[i, d] += f * (target - v[i, d])


@dataclass
class ForcingZone:
    """One resolved forcing zone: its ``shape``, bounding box ``lo``/``hi`` [m], unit wave
    ``direction`` e and ``up``, ``start`` a and ``length`` L [m] along e, the target
    wave (``height`` H [m], ``omega`` [rad/s], ``k`` [1/m], ``depth`` h [m]), its
    ``ramp`` [s], ``strength`` beta [1/s] and the still-water level ``surface`` [m]
    (None: from the fluid at t = 0)."""

    name: str
    shape: object
    lo: np.ndarray
    hi: np.ndarray
    direction: np.ndarray
    up: np.ndarray
    start: float
    length: float
    height: float
    omega: float
    k: float
    depth: float
    ramp: float
    strength: float
    surface: float | None = None

    def ramp_factor(self, t: float) -> float:
        if t >= self.ramp:
            return 1.0
        return 0.5 * (1.0 - math.cos(math.pi * t / self.ramp))


class WaveForcingModule(PhysicsModule):
    """Wave forcing zones on the seam (physics/module.py): after each step, the fluid in
    every zone relaxed toward its target wave (module docstring)."""

    name = "wave_forcing"

    def __init__(self, zones: list[ForcingZone], spacing: float, config, state):
        self.zones = zones
        levels = state.extra.get("wave_zone_surfaces")
        if levels is None:
            fluid = state.fluid
            levels = np.zeros(len(zones))
            for j, zone in enumerate(zones):
                if zone.surface is not None:
                    levels[j] = zone.surface
                    continue
                index = zone_particles(zone, fluid["x"])
                heights = fluid["x"][index] @ zone.up
                levels[j] = float(heights.max()) + 0.5 * spacing if len(index) else 0.0
            state.extra["wave_zone_surfaces"] = levels
        #: the still-water level of each zone [m]
        self.surfaces = np.asarray(levels, dtype=float)

    def finish(self, sim):
        fluid = sim.state.fluid
        if not len(fluid):
            return
        x, v = fluid["x"], fluid["v"]
        st = sim.state
        for zone, surface in zip(self.zones, self.surfaces, strict=True):
            index = zone_particles(zone, x)
            if not len(index):
                continue
            force_toward_wave(
                x,
                v,
                index,
                (0.5 * zone.height, zone.omega, zone.k, zone.depth, st.time),
                (zone.direction, zone.up, zone.start, zone.length, float(surface)),
                st.dt * zone.strength,
                zone.ramp_factor(st.time),
            )
