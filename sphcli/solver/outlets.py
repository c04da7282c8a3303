"""Outlets: sinks that remove fluid particles and count what they remove.

An outlet is a box. A full box is a sink region: every fluid particle inside it at
the end of a step (``min <= x <= max`` on every axis) is removed. A box flat on one
axis is a segment (2D) or patch (3D), as an inlet: a fluid particle whose straight
path over the last step, from x_prev to x, crosses its plane (in either direction)
at a point within the patch is removed; the crossing point is
x_prev + f (x - x_prev) with f = s_prev / (s_prev - s), s the signed distance from the
plane. The path start ``x_prev`` is a fluid field, kept at the end of every step
(so it is saved in checkpoints and a restart removes exactly the same particles).
An outlet with a ``material`` removes only that material.

Counters (``state.counters``, saved in checkpoints and run.json), for outlet ``NAME``
and material ``MAT``:

    outlet.NAME         particles removed by the outlet      outlet.NAME.mass     [kg]
    outflow             particles removed by all outlets     outflow_mass         [kg]
    outflow_mass.MAT    mass of MAT removed by all outlets [kg]

(inlets keep ``inflow``, ``inflow_mass`` and ``inflow_mass.MAT`` alike, solver/inlets.py).
The ``totals`` probe reports the cumulative inflow and outflow mass from them.
"""

from dataclasses import dataclass

import numpy as np

from sphcli.solver.state import FieldSpec, SimulationState

#: where each fluid particle was at the end of the last step (for crossing tests)
PREV_FIELD = FieldSpec("x_prev", vector=True)


@dataclass
class OutletSink:
    """One outlet, resolved: its box, the axis its patch is flat on (-1 for a region),
    the material id it removes (-1 for every material)."""

    index: int
    name: str
    lo: np.ndarray
    hi: np.ndarray
    axis: int
    material: int

    @property
    def key(self) -> str:
        return f"outlet.{self.name}"


def prepare(state: SimulationState, sinks: list[OutletSink]) -> None:
    """Allocate ``x_prev`` (set to ``x`` unless restored) and zero the counters."""
    fluid = state.fluid
    if any(s.axis >= 0 for s in sinks) and PREV_FIELD.name not in fluid:
        fluid.add_field(PREV_FIELD)
        fluid[PREV_FIELD.name][:] = fluid["x"]
    counters = state.counters
    for sink in sinks:
        counters.setdefault(sink.key, 0)
        counters.setdefault(sink.key + ".mass", 0.0)
    counters.setdefault("outflow", 0)
    counters.setdefault("outflow_mass", 0.0)


def _crossed(sink: OutletSink, x: np.ndarray, x_prev: np.ndarray, span: np.ndarray) -> np.ndarray:
    a = sink.axis
    plane = sink.lo[a]
    s0 = x_prev[:, a] - plane
    s1 = x[:, a] - plane
    # a jump across a periodic axis is no crossing
    cross = ((s0 < 0.0) != (s1 < 0.0)) & (np.abs(s1 - s0) < 0.5 * span[a])
    idx = np.flatnonzero(cross)
    f = s0[idx] / (s0[idx] - s1[idx])
    point = x_prev[idx] + f[:, None] * (x[idx] - x_prev[idx])
    others = [d for d in range(x.shape[1]) if d != a]
    within = np.all(
        (point[:, others] >= sink.lo[others]) & (point[:, others] <= sink.hi[others]), axis=1
    )
    out = np.zeros(len(x), dtype=bool)
    out[idx[within]] = True
    return out


def absorb(
    state: SimulationState,
    sinks: list[OutletSink],
    material_names: list[str],
    span: np.ndarray,
) -> int:
    """Remove the fluid particles the outlets take at the end of a step; returns how
    many. ``span``: the domain's extent per axis [m]."""
    fluid = state.fluid
    if not len(fluid):
        return 0
    x = fluid["x"]
    mass = fluid["mass"]
    material = fluid["material"]
    counters = state.counters
    gone = np.zeros(len(fluid), dtype=bool)
    for sink in sinks:
        if sink.axis < 0:
            hit = np.all((x >= sink.lo) & (x <= sink.hi), axis=1)
        else:
            hit = _crossed(sink, x, fluid[PREV_FIELD.name], span)
        hit &= ~gone
        if sink.material >= 0:
            hit &= material == sink.material
        if not hit.any():
            continue
        gone |= hit
        # one summation for every counter, so that with one material they agree exactly
        per = np.bincount(material[hit], weights=mass[hit], minlength=len(material_names))
        m = float(per.sum())
        counters[sink.key] += int(hit.sum())
        counters[sink.key + ".mass"] += m
        counters["outflow"] += int(hit.sum())
        counters["outflow_mass"] += m
        for mat, value in enumerate(per):
            if value > 0.0:
                key = f"outflow_mass.{material_names[mat]}"
                counters[key] = counters.get(key, 0.0) + float(value)
    count = int(gone.sum())
    if count:
        fluid.take(~gone)
    return count


def remember(state: SimulationState) -> None:
    """Keep the positions at the end of the step as the next step's path starts."""
    fluid = state.fluid
    if PREV_FIELD.name in fluid:
        fluid[PREV_FIELD.name][:] = fluid["x"]
