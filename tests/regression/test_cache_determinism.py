"""A run does not depend on numba's kernel cache: the same cases stepped by a process
that compiles every kernel afresh (an empty ``NUMBA_CACHE_DIR``) and by one that loads
them from the cache it wrote end in the same state, bit for bit. With fastmath in the
wall kernels the two differed by an ulp within a step and a marginal run changed its
outcome (physics/boundary.py, module docstring). Slow: the first process compiles the
kernels of both cases, about two minutes on two cores."""

import os
import subprocess
import sys

import numpy as np
import pytest

#: a 2D tank on mDBC walls and a 3D one on dynamic particles, at the default scheme,
#: each with a water column off its wall so that the fluid moves
STEPPER = """
import sys
import numpy as np
from sphcli.case import case_from_dict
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

out = {}
for dim, boundary, spacing, steps in ((2, "mdbc", 0.01, 80), (3, "dynamic_particles", 0.02, 40)):
    sim = build_simulation(case_from_dict(tank(dim, boundary, spacing), source="<tank>"))
    for _ in range(steps):
        sim.step()
    for name, pset in sim.state.sets.items():
        for key, values in pset.arrays.items():
            out[f"{dim}d.{name}.{key}"] = np.array(values)
np.savez(sys.argv[1], **out)
"""


@pytest.mark.slow
def test_fresh_compile_and_cache_give_the_same_run(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba_cache"))
    states = []
    for run in ("fresh", "cached"):
        path = tmp_path / f"{run}.npz"
        subprocess.run([sys.executable, "-c", STEPPER, str(path)], env=env, check=True)
        states.append(np.load(path))
    fresh, cached = states
    assert sorted(fresh.files) == sorted(cached.files)
    differ = [key for key in fresh.files if not np.array_equal(fresh[key], cached[key])]
    assert not differ, f"fields that differ between a fresh compile and the cache: {differ}"
