"""Every case in ``cases/`` validates and runs a few steps at a coarse override."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from sphcli.case import case_from_dict, load_case
from sphcli.case.loader import case_data
from sphcli.setup import build_simulation


def _is_sweep(path: Path) -> bool:
    """A sweep file (top-level ``base:``), checked in tests/unit/test_sweep.py."""
    data = yaml.safe_load(path.read_text())
    return isinstance(data, dict) and "base" in data


CASES = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "cases").glob("*.yaml"))
    if not _is_sweep(p)
]
#: coarser than any example case: a few hundred particles, compiled kernels reused
COARSEN = 2.5


def _coarsening(case) -> float:
    """``COARSEN``, or less where a periodic axis would then hold fewer than the three
    kernel supports a periodic cell list needs (a row of platforms 60 m apart)."""
    factor = COARSEN
    support = case.particles.support_radius
    for d, periodic in enumerate(case.domain.periodic):
        if periodic:
            length = case.domain.max[d] - case.domain.min[d]
            factor = min(factor, 0.99 * length / (3.0 * support))
    return factor


STEPS = 20
#: steps a case fed only by inlets may take before its first layer is in
FIRST_LAYER_STEPS = 500


def _filled(state) -> int:
    """Particles of the sets that fill bodies: fluid and, with solids, solid."""
    return sum(len(state.sets[name]) for name in ("fluid", "solid") if name in state.sets)


def test_there_are_cases():
    assert CASES


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_case_runs_a_few_steps(path):
    case = load_case(path)
    assert case.name and case.bodies
    spacing = case.particles.spacing * _coarsening(case)
    coarse = load_case(path, [f"particles.spacing={spacing!r}"])
    sim = build_simulation(coarse)
    state = sim.state
    n0 = state.particle_count()
    # a case fed only by inlets starts without fluid (or solid): step until its first
    # layer is in (a case that caps its step by time.dt_max may take tens of steps for that)
    if not _filled(state):
        assert coarse.inlets, f"{path.name}: no fluid and no inlet"
        sim.run(
            coarse.time.end,
            observer=lambda info: not _filled(state) and info.step < FIRST_LAYER_STEPS,
        )
    assert _filled(state) > 0, f"{path.name}: no fluid or solid after {state.step} steps"
    step0 = state.step
    end = state.time + STEPS * state.dt
    sim.run(end)
    assert state.time == pytest.approx(end)
    assert state.step - step0 >= STEPS // 2
    assert _filled(state) > 0
    # particles are conserved: those there at the start, plus inflow, less exits
    c = state.counters
    gone = c.get("left_domain", 0) + c.get("outflow", 0)
    assert state.particle_count() + gone == n0 + c.get("inflow", 0)
    for name, pset in state.sets.items():
        for key, arr in pset.arrays.items():
            if np.issubdtype(arr.dtype, np.floating):
                assert np.all(np.isfinite(arr)), f"{path.name}: {name}.{key} is not finite"
    assert state.dt > 0.0


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_resolved_case_loads_again(path):
    """The run directory's case.yaml (the case with every default filled in) is a
    valid case that resolves to the same thing."""
    case = load_case(path)
    again = case_from_dict(case_data(case), source=path, base_dir=path.parent)
    assert case_data(again) == case_data(case)
