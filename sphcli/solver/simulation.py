"""The time loop: one ``Simulation`` owns a state, a configuration and the cell lists.

One step (DESIGN.md); the physics are modules on the seam of physics/module.py
(fluid, walls, then ``config.extra_modules`` such as heat):

    integrator first half (kick, drift)      see integrator.py
    domain exits removed and counted
    walls to their prescribed positions      motion.py
    neighbours: cell lists of fluid and walls
    prepare stage of every module            EOS, temperature from enthalpy, ...
    rates stage of every module              fluid-fluid, fluid-wall, conduction, ...
    integrator second half (kick); every declared (field, rate) pair advanced
    finish stage of every module             wall density floor, particle shifting, ...
    outlets remove the particles in their regions or crossing their patches
    inlets emit new layers; inlet buffers take the inlet velocity
    dt = cfl * the smallest step limit of the modules, capped by dt_max

The loop knows nothing of output: ``run`` calls an observer after every step, and the
runner (runner.py) writes frames, probes and checkpoints from there.
"""

import math
import time as _time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sphcli.physics.boundary import WALL_FIELDS, WallModule
from sphcli.physics.fluid import FluidModule
from sphcli.physics.module import PhysicsModule
from sphcli.physics.pairs import pair_axes
from sphcli.physics.timestep import max_norms
from sphcli.solver import integrator as integ
from sphcli.solver import outlets
from sphcli.solver.config import SolverConfig
from sphcli.solver.inlets import emit, impose_buffer_velocity
from sphcli.solver.motion import apply_wall_motion
from sphcli.solver.neighbours import CellGrid, CellList, outside_box, wrap_periodic
from sphcli.solver.state import SimulationState

__all__ = ["WALL_FIELDS", "Diverged", "Simulation", "StepInfo"]


class Diverged(RuntimeError):
    """The run met a non-finite value or a time step below ``dt_min``."""


@dataclass
class StepInfo:
    """What the observer sees after each step."""

    time: float
    step: int
    dt: float
    particles: int


class Simulation:
    """A weakly compressible SPH run on a ``SolverConfig`` and a ``SimulationState``.

    Build one from a case with ``sphcli.setup.build_simulation``; call ``run(end)`` or
    ``step()``. The physics are the modules of ``physics_modules(config, state)``
    (physics/module.py): the loop allocates their fields, orders their stages,
    integrates their declared fields and takes the smallest of their step limits.
    """

    def __init__(self, config: SolverConfig, state: SimulationState):
        self.config = config
        self.state = state
        self.fluid_module = FluidModule(config)
        self.modules: list[PhysicsModule] = [self.fluid_module]
        self.wall_module = WallModule(config, state.wall) if len(state.wall) else None
        if self.wall_module is not None:
            self.modules.append(self.wall_module)
        self.modules += [make(config, state) for make in config.extra_modules]
        for module in self.modules:
            for set_name, specs in module.fields().items():
                for spec in specs:
                    state.sets[set_name].add_field(spec)
        #: (set, field, rate) the integrator advances besides positions and velocities
        self.integrated = [t for m in self.modules for t in m.integrated()]
        state.counters.setdefault("left_domain", 0)
        if config.outlets:
            outlets.prepare(state, config.outlets)
        self._build_grid()
        #: wall seconds spent per phase of the step (neighbours, each module, integrate)
        self.timers: dict[str, float] = defaultdict(float)
        self._walls_moving = bool(config.motions)
        #: first argument of every pair kernel (physics/pairs.py)
        self.axes = pair_axes(config.dim)
        #: integrator work arrays by name (see _scratch)
        self._scratch_arrays: dict[str, np.ndarray] = {}
        if state.step == 0 and state.dt == 0.0:
            self.evaluate_rates(state.time)
            state.dt = self._next_dt()

    def module(self, name: str) -> PhysicsModule | None:
        """The module called ``name``, or None when it is off."""
        return next((m for m in self.modules if m.name == name), None)

    # --- neighbours -----------------------------------------------------------
    def _build_grid(self) -> None:
        cfg = self.config
        lo = np.array(cfg.domain_lo, dtype=float)
        hi = np.array(cfg.domain_hi, dtype=float)
        wall_x = self.state.wall["x"]
        if len(wall_x):
            for d in range(cfg.dim):
                if not cfg.periodic[d]:
                    lo[d] = min(lo[d], wall_x[:, d].min())
                    hi[d] = max(hi[d], wall_x[:, d].max())
        self.grid = CellGrid.build(lo, hi, cfg.support, cfg.periodic)
        for d in range(cfg.dim):
            if cfg.periodic[d] and self.grid.ncell[d] < 3:
                raise ValueError(
                    f"periodic axis {d} holds fewer than 3 kernel supports; enlarge the domain"
                )
        #: ``grid`` argument of the pair kernels (physics/pairs.py)
        self.grid_tuple = self.grid.kernel_tuple
        self.fluid_cells = CellList(self.grid)
        self.wall_cells = CellList(self.grid)
        self._walls_binned = False

    def _bin(self, time: float, walls_always: bool = False) -> None:
        """Walls to their prescribed positions at ``time``, then the cell lists of the
        fluid and (when they moved, or ``walls_always``) of the walls."""
        cfg = self.config
        wall = self.state.wall
        if self._walls_moving and len(wall):
            apply_wall_motion(wall, cfg.motions, time, cfg.dim)
            wrap_periodic(wall["x"], self.grid.lo, self.grid.period)
        self.fluid_cells.update(self.state.fluid["x"])
        if len(wall) and (walls_always or self._walls_moving or not self._walls_binned):
            self.wall_cells.update(wall["x"])
            #: per cell, 1 where a wall particle is within one cell
            self.wall_near = self.wall_cells.neighbourhood_occupied()
            self._walls_binned = True
        if len(wall):
            #: the fluid particles in cells with a wall particle near: the only ones
            #: the fluid-wall passes visit (physics/boundary.py, physics/thermal.py)
            self.fluid_near_walls = np.flatnonzero(self.wall_near[self.fluid_cells.cell_of])

    # --- rates ----------------------------------------------------------------
    def evaluate_rates(self, time: float) -> None:
        """All rates at ``time`` from the current positions, velocities, densities and
        every module's fields: the prepare stage of every module, then its pair passes."""
        clock = _time.perf_counter()
        self._bin(time)
        clock = self._lap("neighbours", clock)
        for module in self.modules:
            module.prepare(self, time)
            clock = self._lap(module.name, clock)
        for module in self.modules:
            module.rates(self, time)
            clock = self._lap(module.name, clock)

    def update_wall_forces(self) -> None:
        """The fluid's force on every wall particle, ``wall["force"]`` [N], at the
        current positions and velocities (for body probes; physics/boundary.py)."""
        if self.wall_module is None or not len(self.state.fluid):
            return
        self._bin(self.state.time, walls_always=True)
        self.wall_module.wall_forces(self)

    def _lap(self, phase: str, since: float) -> float:
        now = _time.perf_counter()
        self.timers[phase] += now - since
        return now

    def _next_dt(self) -> float:
        cfg = self.config
        fluid = self.state.fluid
        #: (max |v|, max |a|) of the fluid now, for the modules' step limits
        self.fluid_norms = (0.0, 0.0)
        if len(fluid):
            vmax, amax, finite = max_norms(fluid["v"], fluid["acc"])
            self.fluid_norms = (vmax, amax)
            if not finite or not np.all(np.isfinite(fluid["rho"])):
                bad = int(
                    np.argmax(~np.isfinite(fluid["acc"]).all(axis=1) | ~np.isfinite(fluid["rho"]))
                )
                where = fluid["x"][bad].tolist()
                raise Diverged(
                    f"non-finite value at t = {self.state.time:.6g} s, step {self.state.step}, "
                    f"near particle id {int(fluid['id'][bad])} at {where}"
                )
        limits = {m.name: m.dt_limit(self) for m in self.modules}
        limit = min(limits.values())
        if not math.isfinite(limit):
            limit = cfg.h / cfg.c_max
        dt = cfg.cfl * limit
        if cfg.dt_max is not None:
            dt = min(dt, cfg.dt_max)
        if cfg.dt_min is not None and dt < cfg.dt_min:
            vmax, amax = self.fluid_norms
            which = min(limits, key=limits.get)
            raise Diverged(
                f"time step {dt:.3e} s fell below dt_min = {cfg.dt_min:.3e} s at "
                f"t = {self.state.time:.6g} s, step {self.state.step} "
                f"(limit of {which}; max |v| = {vmax:.3g} m/s, max |a| = {amax:.3g} m/s^2)"
            )
        return dt

    # --- stepping -------------------------------------------------------------
    def remove_exits(self) -> None:
        """Fluid particles wrapped on periodic axes; those outside the domain removed
        and counted (``left_domain``)."""
        cfg = self.config
        fluid = self.state.fluid
        lo = np.asarray(cfg.domain_lo, dtype=float)
        hi = np.asarray(cfg.domain_hi, dtype=float)
        wrap_periodic(fluid["x"], self.grid.lo, self.grid.period)
        gone = outside_box(fluid["x"], lo, hi, self.grid.period)
        count = int(gone.sum())
        if count:
            fluid.take(~gone)
            self.state.counters["left_domain"] += count

    def _reorder(self) -> None:
        fluid = self.state.fluid
        self.fluid_cells.update(fluid["x"])
        fluid.take(self.fluid_cells.sort_permutation())

    def step(self) -> None:
        """Advance one time step of the configured integrator."""
        st = self.state
        cfg = self.config
        clock = _time.perf_counter()
        if cfg.reorder_interval and st.step % cfg.reorder_interval == 0:
            self._reorder()
        clock = self._lap("reorder", clock)
        rate_phases = ("neighbours", *(m.name for m in self.modules))
        rates_before = sum(self.timers[k] for k in rate_phases)
        if cfg.integrator == "predictor_corrector":
            self._step_predictor_corrector()
        else:
            self._step_symplectic()
        for module in self.modules:
            module.finish(self)
        if cfg.outlets:
            outlets.absorb(st, cfg.outlets, cfg.materials.names, cfg.domain_hi - cfg.domain_lo)
        if cfg.inlets:
            emit(st, cfg.inlets, st.time, st.dt, cfg.spacing)
            impose_buffer_velocity(st, cfg.inlets, st.time)
        if cfg.outlets:
            outlets.remember(st)
        st.step += 1
        st.dt = self._next_dt()
        rates = sum(self.timers[k] for k in rate_phases) - rates_before
        self.timers["integrate"] += _time.perf_counter() - clock - rates

    def _scratch(self, key: str, like: np.ndarray, copy: bool = True) -> np.ndarray:
        """An array shaped like ``like`` (a copy of it when ``copy``) kept between steps,
        so the integrators allocate nothing while the particle count stays put."""
        buf = self._scratch_arrays.get(key)
        if buf is None or buf.shape != like.shape:
            buf = np.empty_like(like)
            self._scratch_arrays[key] = buf
        if copy:
            buf[...] = like
        return buf

    def _integrated_arrays(self):
        """(key, field array, rate array) of every declared integrated field, now."""
        sets = self.state.sets
        return [(f"{s}.{f}", sets[s][f], sets[s][r]) for s, f, r in self.integrated]

    def _step_symplectic(self) -> None:
        st = self.state
        dt = st.dt
        fluid = st.fluid
        integ.kick_velocity(fluid["v"], fluid["acc"], 0.5 * dt)
        integ.drift(fluid["x"], fluid["v"], dt)
        self.remove_exits()
        halves = []
        for key, y, rate in self._integrated_arrays():
            half = self._scratch(f"{key}.half", y, copy=False)
            integ.half_and_predict(y, rate, dt, half)
            halves.append((y, half))
        st.time += dt
        self.evaluate_rates(st.time)
        # the rate arrays may be new objects if the pass reallocated; read them again
        for (y, half), (_, _, rate) in zip(halves, self._integrated_arrays(), strict=True):
            y[:] = half
            integ.kick_density(y, rate, 0.5 * dt)
        integ.kick_velocity(fluid["v"], fluid["acc"], 0.5 * dt)

    def _step_predictor_corrector(self) -> None:
        st = self.state
        dt = st.dt
        fluid = st.fluid
        x0 = self._scratch("fluid.x0", fluid["x"])
        v0 = self._scratch("fluid.v0", fluid["v"])
        starts = [self._scratch(f"{key}.start", y) for key, y, _ in self._integrated_arrays()]
        integ.kick_velocity(fluid["v"], fluid["acc"], 0.5 * dt)
        integ.drift(fluid["x"], v0, 0.5 * dt)
        for _, y, rate in self._integrated_arrays():
            integ.kick_density(y, rate, 0.5 * dt)
        self.evaluate_rates(st.time + 0.5 * dt)
        fluid["v"][:] = v0
        integ.kick_velocity(fluid["v"], fluid["acc"], 0.5 * dt)
        fluid["x"][:] = x0
        integ.drift(fluid["x"], fluid["v"], 0.5 * dt)
        integ.extrapolate(fluid["x"], x0)
        integ.extrapolate(fluid["v"], v0)
        for (_, y, rate), y0 in zip(self._integrated_arrays(), starts, strict=True):
            y[:] = y0
            integ.kick_density(y, rate, 0.5 * dt)
            integ.extrapolate(y, y0)
        self.remove_exits()
        st.time += dt

    def run(self, end: float, observer: Callable[[StepInfo], bool] | None = None) -> None:
        """Step until ``end`` (the last step is shortened to land on it).

        ``observer`` is called after every step; returning False stops the run.
        """
        st = self.state
        eps = 1e-12 * max(1.0, abs(end))
        while st.time < end - eps:
            if st.time + st.dt > end:
                st.dt = end - st.time
            self.step()
            if observer is not None:
                info = StepInfo(st.time, st.step, st.dt, st.particle_count())
                if observer(info) is False:
                    break
