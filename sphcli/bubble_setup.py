"""Case -> bubbles: the bubble system of ``bubbles:`` and the bubble module.

The keys (CASE_FORMAT.md "Particulates and bubbles") are checked in the case model
(case/bubbles.py: a liquid, unique emitter names, boxes inside the domain, nucleation on
wall bodies); what needs the particles is checked here, at set-up:

- an emitter whose box holds no fluid particle at t = 0 (a sparger above the water, in
  a wall) is refused unless the case has inlets (which may fill it later);
- nucleation sites are the outer layer of a wall body's particles, moved onto its
  surface (physics/bubbles.wall_sites), from their rest positions (``x0``,
  ``normal0``), so a restart finds the same sites; a body that moves (with a motion, or
  a rigid body) is refused, its sites would stay behind.

The module comes after every other (``config.extra_modules``): it adds the bubbles'
reaction to the fluid's accelerations, which the fluid module overwrites.
"""

from __future__ import annotations

import numpy as np

from sphcli.case.bubbles import bubble_parameters, row_spacing
from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.physics.bubbles import BubbleModule, BubbleSystem, wall_sites
from sphcli.solver.config import SolverConfig


def _nucleation_bodies(case: Case) -> list[int]:
    """The body index of every ``nucleation`` entry, in its order; refuses moving ones."""
    names = {b.name: i for i, b in enumerate(case.bodies)}
    out = []
    for k, site in enumerate(case.bubbles.nucleation):
        index = names[site.body]
        body = case.bodies[index]
        if body.motion is not None or body.role == "rigid":
            raise case_error(
                case,
                f"bubbles.nucleation[{k}].body",
                f"nucleation on a moving body ({site.body!r}) is not supported yet: the"
                " sites are fixed where its particles start; use a fixed wall body",
            )
        out.append(index)
    return out


def nucleation_sites(case: Case, wall) -> tuple:
    """The physics/bubbles.NucleationSites of every ``nucleation`` entry, from the wall
    particles' rest positions and normals (module docstring)."""
    dx = case.particles.spacing
    rows = row_spacing(case)
    sites = []
    for k, index in enumerate(_nucleation_bodies(case)):
        site = case.bubbles.nucleation[k]
        mine = wall["body"] == index
        particles = (wall["x0"][mine], wall["normal0"][mine], wall["depth"][mine])
        made = wall_sites(site.body, particles, dx, rows, site.rate_per_area, site.diameter)
        if not len(made.areas):
            raise case_error(
                case,
                f"bubbles.nucleation[{k}].body",
                f"wall body {site.body!r} has no particle within one spacing of its surface"
                " to nucleate on",
            )
        sites.append(made)
    return tuple(sites)


def add_bubble_module(case: Case, config: SolverConfig) -> None:
    """The bubble module after the others when the case has ``bubbles``; its nucleation
    sites are made from the state's wall particles when the module is."""
    if case.bubbles is None:
        return
    _nucleation_bodies(case)
    seed = case.bubbles.seed

    def make(cfg, state):
        sites = nucleation_sites(case, state.wall) if case.bubbles.nucleation else ()
        system = BubbleSystem(bubble_parameters(case, sites))
        return BubbleModule(cfg, state, system, seed)

    config.extra_modules.append(make)


def check_bubbles(case: Case, state) -> None:
    """Set-up checks that need the particles (module docstring): every emitter's box
    holds fluid at t = 0, every nucleation body has sites."""
    if case.bubbles is None:
        return
    dim = case.dimensions
    x = state.fluid["x"]
    half = 0.5 * case.particles.spacing
    if not case.inlets:
        for k, emitter in enumerate(case.bubbles.emitters):
            lo = np.asarray(emitter.region.min, dtype=float) - half
            hi = np.asarray(emitter.region.max, dtype=float) + half
            inside = np.all((x[:, :dim] >= lo) & (x[:, :dim] <= hi), axis=1)
            if not inside.any():
                raise case_error(
                    case,
                    f"bubbles.emitters[{k}].region",
                    f"emitter {emitter.name!r} holds no fluid at t = 0 (its box"
                    f" {list(emitter.region.min)} to {list(emitter.region.max)}): its"
                    " bubbles would leave at once; put it under the liquid",
                )
    if case.bubbles.nucleation:
        nucleation_sites(case, state.wall)
