"""The time loop: one ``Simulation`` owns a state, a configuration and the cell lists.

One step (DESIGN.md); the physics are modules on the seam of physics/module.py
(fluid, walls, then ``config.extra_modules`` such as heat and solids). The integrator
moves the particles of every set a module names in ``moves`` (the fluid, the solids):

    integrator first half (kick, drift)      see integrator.py
    domain exits removed and counted
    walls to their prescribed positions      motion.py
    neighbours: cell lists of the moving sets (fluid, solids) and walls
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
from sphcli.physics.module import PhysicsError, PhysicsModule
from sphcli.physics.pairs import pair_axes
from sphcli.physics.timestep import max_norms
from sphcli.solver import integrator as integ
from sphcli.solver import outlets
from sphcli.solver.config import SolverConfig
from sphcli.solver.inlets import emit, impose_buffer_velocity
from sphcli.solver.motion import apply_wall_motion
from sphcli.solver.neighbours import (
    SOLVER_REACH,
    CellGrid,
    CellList,
    count_outside_box,
    outside_box,
    particles_in_marked_cells,
    wrap_periodic,
)
from sphcli.solver.state import SimulationState

__all__ = ["WALL_FIELDS", "Diverged", "Simulation", "StepInfo"]


class Diverged(RuntimeError):
    """The run met a non-finite value or a time step below ``dt_min``."""


class StepBelowMinimum(Diverged):
    """The stable step ``dt`` [s], limited by the module ``limit``, fell below
    ``time.dt_min`` [s]: on the initial state a fault of the case, not a divergence."""

    def __init__(self, message: str, dt: float, limit: str):
        super().__init__(message)
        self.dt = dt
        self.limit = limit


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
        #: the sets whose particles move with their ``acc`` (fluid first)
        self.moving = [name for m in self.modules for name in m.moves()]
        state.counters.setdefault("left_domain", 0)
        if config.outlets:
            outlets.prepare(state, config.outlets)
        self._build_grid()
        #: wall seconds spent per phase of the step (neighbours, each module, integrate)
        self.timers: dict[str, float] = defaultdict(float)
        #: whether any wall particle moves (prescribed motions, rigid bodies)
        self.walls_moving = bool(config.motions) or any(m.moves_walls for m in self.modules)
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
        self.grid = CellGrid.build(lo, hi, cfg.support, cfg.periodic, SOLVER_REACH)
        reach = self.grid.reach
        cells = 2 * reach + 1  # a periodic row visits no cell twice
        for d in range(cfg.dim):
            if cfg.periodic[d] and self.grid.ncell[d] < cells:
                raise ValueError(
                    f"periodic axis {d} holds fewer than {cells / reach:g} kernel"
                    " supports; enlarge the domain"
                )
        #: ``grid`` argument of the pair kernels (physics/pairs.py)
        self.grid_tuple = self.grid.kernel_tuple
        #: the cell list of every moving set (``moving``)
        self.cells = {name: CellList(self.grid) for name in self.moving}
        self.fluid_cells = self.cells["fluid"]
        self.wall_cells = CellList(self.grid)
        self._walls_binned = False
        #: per moving set, its particles in cells with a wall particle in their stencil
        #: (set in ``_bin``): the only ones the set-wall passes visit
        self.near_walls: dict[str, np.ndarray] = {}

    def _bin(self, time: float, walls_always: bool = False) -> None:
        """Walls to their prescribed positions at ``time``, then the cell lists of the
        moving sets and (when they moved, or ``walls_always``) of the walls."""
        cfg = self.config
        wall = self.state.wall
        if self.walls_moving and len(wall):
            apply_wall_motion(wall, cfg.motions, time, cfg.dim)
            wrap_periodic(wall["x"], self.grid.lo, self.grid.period)
        for name, cells in self.cells.items():
            cells.update(self.state.sets[name]["x"])
        if len(wall) and (walls_always or self.walls_moving or not self._walls_binned):
            self.wall_cells.update(wall["x"])
            #: per cell, 1 where a wall particle is in its stencil
            self.wall_near = self.wall_cells.neighbourhood_occupied()
            self._walls_binned = True
        if len(wall):
            for name, cells in self.cells.items():
                self.near_walls[name] = particles_in_marked_cells(cells.cell_of, self.wall_near)
            #: the fluid's ``near_walls`` (physics/boundary.py, physics/thermal.py)
            self.fluid_near_walls = self.near_walls["fluid"]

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

    def store_state(self) -> None:
        """Every module's state held outside the state's arrays into ``state.extra``
        (physics/module.py ``store``): call it before writing or copying the state."""
        for module in self.modules:
            module.store(self)

    def _lap(self, phase: str, since: float) -> float:
        now = _time.perf_counter()
        self.timers[phase] += now - since
        return now

    def _next_dt(self) -> float:
        cfg = self.config
        #: (max |v|, max |a|) of every moving set now, for the modules' step limits
        self.norms = {}
        for name in self.moving:
            pset = self.state.sets[name]
            self.norms[name] = (0.0, 0.0)
            if not len(pset):
                continue
            vmax, amax, finite = max_norms(pset["v"], pset["acc"])
            self.norms[name] = (vmax, amax)
            if not finite or not np.all(np.isfinite(pset["rho"])):
                bad = int(
                    np.argmax(~np.isfinite(pset["acc"]).all(axis=1) | ~np.isfinite(pset["rho"]))
                )
                where = pset["x"][bad].tolist()
                raise Diverged(
                    f"non-finite value at t = {self.state.time:.6g} s, step {self.state.step}, "
                    f"near {name} particle id {int(pset['id'][bad])} at {where}"
                )
        #: (max |v|, max |a|) of the fluid
        self.fluid_norms = self.norms["fluid"]
        limits = {m.name: m.dt_limit(self) for m in self.modules}
        limit = min(limits.values())
        if not math.isfinite(limit):
            # nothing moves that limits the step: one acoustic crossing of h
            limit = cfg.h / cfg.c_max if cfg.c_max > 0.0 else cfg.end
        dt = cfg.cfl * limit
        if cfg.dt_max is not None:
            dt = min(dt, cfg.dt_max)
        if cfg.dt_min is not None and dt < cfg.dt_min:
            vmax, amax = self.fluid_norms
            which = min(limits, key=limits.get)
            raise StepBelowMinimum(
                f"time step {dt:.3e} s fell below dt_min = {cfg.dt_min:.3e} s at "
                f"t = {self.state.time:.6g} s, step {self.state.step} "
                f"(limit of {which}; max |v| = {vmax:.3g} m/s, max |a| = {amax:.3g} m/s^2)",
                dt,
                which,
            )
        return dt

    # --- stepping -------------------------------------------------------------
    def remove_exits(self) -> None:
        """Particles of the moving sets wrapped on periodic axes; those outside the
        domain removed and counted (``left_domain``)."""
        cfg = self.config
        lo = np.asarray(cfg.domain_lo, dtype=float)
        hi = np.asarray(cfg.domain_hi, dtype=float)
        periodic = bool(np.any(cfg.periodic))
        for name in self.moving:
            pset = self.state.sets[name]
            if not len(pset):
                continue
            if periodic:
                wrap_periodic(pset["x"], self.grid.lo, self.grid.period)
            count = count_outside_box(pset["x"], lo, hi, self.grid.period)
            if count:
                pset.take(~outside_box(pset["x"], lo, hi, self.grid.period))
                self.state.counters["left_domain"] += count

    def _reorder(self) -> None:
        for name, cells in self.cells.items():
            pset = self.state.sets[name]
            cells.update(pset["x"])
            pset.take(cells.sort_permutation())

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
        """(key, field array, rate array) of every declared integrated field, now, as
        flat views (a tensor field is advanced component by component)."""
        sets = self.state.sets
        return [
            (f"{s}.{f}", sets[s][f].reshape(-1), sets[s][r].reshape(-1))
            for s, f, r in self.integrated
            if len(sets[s])
        ]

    def _moving_sets(self):
        """The moving sets that hold particles (a parallel kernel on an empty set costs
        its launch, about 0.1 ms on 2 threads)."""
        return [self.state.sets[n] for n in self.moving if len(self.state.sets[n])]

    def _step_symplectic(self) -> None:
        st = self.state
        dt = st.dt
        for pset in self._moving_sets():
            integ.kick_drift(pset["x"], pset["v"], pset["acc"], 0.5 * dt, dt)
        for module in self.modules:
            module.predict(self, dt)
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
            integ.kick_from(y, half, rate, 0.5 * dt)
        for pset in self._moving_sets():
            integ.kick_velocity(pset["v"], pset["acc"], 0.5 * dt)
        for module in self.modules:
            module.correct(self, dt)

    def _step_predictor_corrector(self) -> None:
        st = self.state
        dt = st.dt
        moving = self._moving_sets()
        starts_xv = [
            (self._scratch(f"{p.name}.x0", p["x"]), self._scratch(f"{p.name}.v0", p["v"]))
            for p in moving
        ]
        starts = [self._scratch(f"{key}.start", y) for key, y, _ in self._integrated_arrays()]
        for pset, (_, v0) in zip(moving, starts_xv, strict=True):
            integ.predict_midpoint(pset["x"], pset["v"], pset["acc"], v0, 0.5 * dt)
        for _, y, rate in self._integrated_arrays():
            integ.kick_density(y, rate, 0.5 * dt)
        for module in self.modules:
            module.predict(self, dt)
        self.evaluate_rates(st.time + 0.5 * dt)
        for pset, (x0, v0) in zip(moving, starts_xv, strict=True):
            integ.correct_midpoint(pset["x"], pset["v"], pset["acc"], x0, v0, 0.5 * dt)
        for (_, y, rate), y0 in zip(self._integrated_arrays(), starts, strict=True):
            integ.correct_midpoint_field(y, y0, rate, 0.5 * dt)
        for module in self.modules:
            module.correct(self, dt)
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
            try:
                self.step()
            except PhysicsError as exc:
                raise Diverged(f"{exc} (t = {st.time:.6g} s, step {st.step})") from None
            if observer is not None:
                info = StepInfo(st.time, st.step, st.dt, st.particle_count())
                if observer(info) is False:
                    break
