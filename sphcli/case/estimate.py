"""Particle-count and memory estimates of a case, before anything is allocated.

Fluid, solid and rigid bodies fill their shape on a lattice of ``spacing``:
``N ~ V / dx^d``. Walls carry particles on their surface in as many layers as the
kernel support needs: ``N ~ A / dx^(d-1) * ceil(support / dx)`` with support ``2h``
(``3h`` for the quintic spline). Volumes and areas are exact for boxes, spheres,
cylinders and polygons; shapes read from files (meshes, heightmaps) count as the whole
domain (an upper bound: nothing is read here). Inlets add the particles they bring in
over their active time, for constant inflow velocities.

The solver's neighbour grid covers the whole domain, whatever it holds: cells of edge
support / K (K = ``SOLVER_REACH``, solver/neighbours.py), padded by one support on
open axes, each holding the int64 cell start of the fluid's and the walls' cell lists
and a one-byte mark. A domain far larger than its particles needs more memory for its
grid than for them (``grid_cells``).
"""

from __future__ import annotations

import math
import os
from typing import Any

from sphcli.case.models import (
    BoxShape,
    Case,
    CylinderShape,
    DifferenceShape,
    PolygonShape,
    SphereShape,
    UnionShape,
)
from sphcli.solver.neighbours import SOLVER_REACH, CellGrid

DEFAULT_BYTES_PER_PARTICLE = 600
#: the fluid's and the walls' cell starts (int64) and the walls' mark (uint8) per cell
GRID_BYTES_PER_CELL = 17


def _box_measures(lo: list[float], hi: list[float], open_faces: list[str] = ()) -> tuple:
    sides = [b - a for a, b in zip(lo, hi, strict=True)]
    volume = math.prod(sides)
    area = 0.0
    for axis in range(len(sides)):
        face = math.prod(s for k, s in enumerate(sides) if k != axis)
        for sign in "-+":
            if f"{sign}{'xyz'[axis]}" not in open_faces:
                area += face
    return volume, area


def shape_measures(shape: Any, dim: int, domain: tuple[list, list], open_faces=()) -> tuple:
    """(volume, surface) of a shape [m^d, m^(d-1)]; file shapes count as the domain."""
    if isinstance(shape, BoxShape):
        return _box_measures(shape.min, shape.max, open_faces)
    if isinstance(shape, SphereShape):
        r = shape.radius
        return (
            (math.pi * r * r, 2 * math.pi * r)
            if dim == 2
            else (4 / 3 * math.pi * r**3, 4 * math.pi * r * r)
        )
    if isinstance(shape, CylinderShape):
        r, length = shape.radius, shape.length
        return math.pi * r * r * length, 2 * math.pi * r * (length + r)
    if isinstance(shape, PolygonShape):
        pts = shape.points
        area = 0.5 * abs(
            sum(pts[i][0] * pts[i - 1][1] - pts[i - 1][0] * pts[i][1] for i in range(len(pts)))
        )
        perimeter = sum(math.dist(pts[i], pts[i - 1]) for i in range(len(pts)))
        return area, perimeter
    if isinstance(shape, UnionShape):
        parts = [shape_measures(s, dim, domain) for s in shape.shapes]
        return sum(p[0] for p in parts), sum(p[1] for p in parts)
    if isinstance(shape, DifferenceShape):
        parts = [shape_measures(s, dim, domain) for s in shape.shapes]
        return parts[0][0], sum(p[1] for p in parts)
    return _box_measures(*domain)


def wall_layers(case: Case) -> int:
    """Layers of wall particles: ceil(kernel support / spacing)."""
    return max(1, math.ceil(case.particles.support_radius / case.particles.spacing - 1e-9))


def estimate_particles(case: Case) -> dict[str, int]:
    """Estimated particle count per body (and ``inlet:<name>`` per inlet)."""
    dim = case.dimensions
    dx = case.particles.spacing
    domain = (case.domain.min, case.domain.max)
    counts: dict[str, int] = {}
    for body in case.bodies:
        volume, area = shape_measures(body.shape, dim, domain, body.open_faces)
        if body.role in ("wall", "rigid"):
            n = area / dx ** (dim - 1) * wall_layers(case)
        else:
            n = volume / dx**dim
        counts[body.name] = round(min(n, 1e30))
    for inlet in case.inlets:
        if not all(isinstance(v, float) for v in inlet.velocity):
            continue
        speed = math.sqrt(sum(v * v for v in inlet.velocity))
        lo, hi = inlet.shape.min, inlet.shape.max
        area = math.prod(b - a for a, b in zip(lo, hi, strict=True) if b > a)
        stop = inlet.stop if inlet.stop is not None else case.time.end
        duration = max(0.0, min(stop, case.time.end) - inlet.start)
        counts[f"inlet:{inlet.name}"] = round(min(speed * duration * area / dx**dim, 1e30))
    return counts


def grid_cells(case: Case) -> int:
    """Cells of the solver's neighbour grid over the case's domain (module docstring)."""
    domain = case.domain
    support = case.particles.support_radius
    return CellGrid.build(domain.min, domain.max, support, domain.periodic, SOLVER_REACH).total


def available_memory() -> int | None:
    """Bytes of memory available now (MemAvailable), or None when unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def check_memory(case: Case, bytes_per_particle: int = DEFAULT_BYTES_PER_PARTICLE) -> dict:
    """Refuse a case whose particles would not fit in memory.

    Returns ``{"particles", "cells", "bytes", "available"}``; raises ``CaseError`` at
    ``particles.spacing`` when the estimate exceeds the available memory.
    """
    from sphcli.case.loader import CaseError, line_for

    total = sum(estimate_particles(case).values())
    cells = grid_cells(case)
    need = total * bytes_per_particle + cells * GRID_BYTES_PER_CELL
    available = available_memory()
    if available is not None and need > available:
        source = case.source_path
        raise CaseError(
            f"about {total:.3g} particles ({bytes_per_particle} bytes each) and a neighbour"
            f" grid of {cells:.3g} cells ({GRID_BYTES_PER_CELL} bytes each) need about"
            f" {_human(need)} of memory, but only {_human(available)} is available: use a"
            " larger spacing, or a domain closer to the bodies",
            file=source if source is not None else "<case>",
            path="particles.spacing",
            line=line_for(("particles", "spacing"), case._lines),
        )
    return {"particles": total, "cells": cells, "bytes": need, "available": available}


def _human(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if n < 1024:
            return f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} PiB"
