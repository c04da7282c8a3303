"""A run does not depend on numba's kernel cache: the same cases stepped by a process
that compiles every kernel afresh (an empty ``NUMBA_CACHE_DIR``) and by one that loads
them from the cache it wrote end in the same state, bit for bit. With fastmath in the
wall kernels the two differed by an ulp within a step and a marginal run changed its
outcome (physics/boundary.py, module docstring); with it in ``fluid_gathers_solid``
(physics/solid.py) the elastic gate's fluid differed within 40 steps. Slow: the first
process compiles the kernels of the three cases, about 90 s on two cores."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

#: a 2D tank on mDBC walls and a 3D one on dynamic particles, at the default scheme,
#: each with a water column off its wall so that the fluid moves, and the elastic gate
#: (fluid on a solid) at 1.5 times its spacing
STEPPER = """
import sys
import numpy as np
from sphcli.case import case_from_dict, load_case
from sphcli.setup import build_simulation

def tank(dim, boundary, spacing):
    side = [0.4] * dim
    column = [0.15] * dim
    column[dim - 1] = 0.25
    return {
        "name": f"tank{dim}d", "dimensions": dim,
        "domain": {"min": [-0.1] * dim, "max": [0.5] * dim},
        "particles": {"spacing": spacing},
        "materials": {"water": {"type": "fluid", "density": 1000.0, "viscosity": 1.0e-3,
                                "sound_speed": 20.0}},
        "bodies": [
            {"name": "water", "role": "fluid", "material": "water",
             "shape": {"type": "box", "min": [0.0] * dim, "max": column}},
            {"name": "tank", "role": "wall", "shape": {"type": "box", "min": [0.0] * dim,
             "max": side}, "open_faces": ["+y" if dim == 2 else "+z"]},
        ],
        "time": {"end": 1.0}, "output": {"interval": 1.0},
        "numerics": {"boundary": boundary},
    }

def gate():
    return load_case(sys.argv[2], ["particles.spacing=0.001875"], check_resources=False)

out = {}
runs = (
    ("tank2d", lambda: case_from_dict(tank(2, "mdbc", 0.01), source="<tank>"), 80),
    ("tank3d", lambda: case_from_dict(tank(3, "dynamic_particles", 0.02), source="<tank>"), 40),
    ("gate", gate, 40),
)
for label, case, steps in runs:
    sim = build_simulation(case())
    for _ in range(steps):
        sim.step()
    for name, pset in sim.state.sets.items():
        for key, values in pset.arrays.items():
            out[f"{label}.{name}.{key}"] = np.array(values)
np.savez(sys.argv[1], **out)
"""

GATE_CASE = Path(__file__).resolve().parents[2] / "cases" / "elastic_gate_2d.yaml"


@pytest.mark.slow
def test_fresh_compile_and_cache_give_the_same_run(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba_cache"))
    states = []
    for run in ("fresh", "cached"):
        path = tmp_path / f"{run}.npz"
        subprocess.run(
            [sys.executable, "-c", STEPPER, str(path), str(GATE_CASE)], env=env, check=True
        )
        states.append(np.load(path))
    fresh, cached = states
    assert sorted(fresh.files) == sorted(cached.files)
    differ = [key for key in fresh.files if not np.array_equal(fresh[key], cached[key])]
    assert not differ, f"fields that differ between a fresh compile and the cache: {differ}"
