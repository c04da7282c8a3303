"""Inlets: particles enter through a segment (2D) or patch (3D) at a prescribed velocity.

An inlet's patch is flat along its inflow axis; its particles sit on the lattice of the
other axes at spacing dx. Between ``start`` and ``stop`` the inlet keeps a running
distance s: each step adds the normal speed u . n times dt, and whenever s reaches dx
a new layer of particles is placed at (s - dx) n downstream of the patch, so layers are
exactly dx apart and the mass flux is

    m_dot = rho0 |u . n| A      (A = patch points x dx^(d-1)),

to within one layer. Particles younger than the buffer (closer to the patch than one
kernel support) move at the inlet velocity, so the truncated kernel behind the newest
layers cannot pull them back (a velocity-imposed inflow zone, as DualSPHysics' inlet
buffers). New particles get the material's rest density and mass rho0 dx^d, and the
body index ``n_bodies + inlet index``. The running distances are part of the state
(``state.extra``), so a restart continues the emission exactly. Counters: ``inflow``
(particles), ``inflow_mass`` and ``inflow_mass.<material>`` [kg].
"""

from dataclasses import dataclass, field

import numpy as np

from sphcli.solver.state import SimulationState


@dataclass
class InletSource:
    """One inlet, resolved: lattice points of the patch and the inflow direction."""

    index: int
    body: int  # body index its particles carry
    material: int
    rho0: float
    axis: int  # inflow axis
    points: np.ndarray  # (m, dim) patch lattice points
    velocity: object  # callable t -> (dim,) inlet velocity [m/s]
    start: float
    stop: float
    buffer: float  # length of the velocity-imposed zone [m]
    material_name: str = ""
    #: values of module fields its particles start with (heat: enthalpy, temperature, ...)
    fields: dict = field(default_factory=dict)

    @property
    def key(self) -> str:
        return f"inlet_{self.index}_distance"

    def normal(self, u: np.ndarray) -> np.ndarray:
        """Unit vector along the inflow axis, in the direction the fluid enters."""
        n = np.zeros(len(u))
        n[self.axis] = 1.0 if u[self.axis] >= 0.0 else -1.0
        return n


def emit(
    state: SimulationState, sources: list[InletSource], t: float, dt: float, spacing: float
) -> int:
    """Advance every active inlet by one step ending at ``t``; returns particles added."""
    added = 0
    fluid = state.fluid
    dim = state.dim
    for src in sources:
        if not src.start <= t - dt < src.stop:
            continue
        u = np.asarray(src.velocity(t), dtype=float)
        n = src.normal(u)
        un = float(abs(u[src.axis]))
        s = float(state.extra.get(src.key, spacing)) + un * dt
        while s >= spacing:
            s -= spacing
            x = src.points + n * s
            m = len(x)
            first = state.counters.get("next_id", 0)
            fluid.append(
                {
                    "x": x,
                    "v": np.broadcast_to(u, (m, dim)),
                    "rho": np.full(m, src.rho0),
                    "mass": np.full(m, src.rho0 * spacing**dim),
                    "material": np.full(m, src.material),
                    "body": np.full(m, src.body),
                    "id": first + np.arange(m),
                    **{key: np.full(m, value) for key, value in src.fields.items()},
                }
            )
            state.counters["next_id"] = first + m
            counters = state.counters
            counters["inflow"] = counters.get("inflow", 0) + m
            layer = m * src.rho0 * spacing**dim
            counters["inflow_mass"] = counters.get("inflow_mass", 0.0) + layer
            key = f"inflow_mass.{src.material_name}"
            counters[key] = counters.get(key, 0.0) + layer
            added += m
        state.extra[src.key] = s
    return added


def _in_buffer(fluid, src: InletSource, u: np.ndarray) -> np.ndarray:
    """The fluid particles of ``src``'s body within its buffer, for inflow velocity u."""
    n = src.normal(u)
    plane = src.points[0, src.axis]
    ahead = (fluid["x"][:, src.axis] - plane) * n[src.axis]
    return (fluid["body"] == src.body) & (ahead < src.buffer)


def impose_buffer_velocity(state: SimulationState, sources: list[InletSource], t: float) -> None:
    """Particles of an active inlet within its buffer move at the inlet velocity."""
    fluid = state.fluid
    for src in sources:
        if not src.start <= t < src.stop:
            continue
        u = np.asarray(src.velocity(t), dtype=float)
        fluid["v"][_in_buffer(fluid, src, u)] = u


def in_buffers(state: SimulationState, sources: list[InletSource], t: float) -> np.ndarray:
    """Which fluid particles lie in the buffer of an inlet active at t (their velocity
    is imposed, so particle shifting leaves them where they are)."""
    fluid = state.fluid
    held = np.zeros(len(fluid), dtype=bool)
    for src in sources:
        if src.start <= t < src.stop:
            held |= _in_buffer(fluid, src, np.asarray(src.velocity(t), dtype=float))
    return held
