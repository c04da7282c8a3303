"""No leak (issue 4, validation 1, first half): water thrown at 5 m/s inside a closed
STL container stays inside it. The container is a 0.2 m cube written as a binary STL
(12 triangles, outward normals); the wall particles come from the mesh's signed
distance (generalised winding number), three layers behind the surface. A 0.08 m cube
of water is thrown diagonally at a corner at 5 m/s (no gravity) and slams into three
walls and the corner; every fluid particle must stay inside the mesh surface for the
whole run, on dynamic-particle walls and on mDBC walls (whose particles keep their
integrated density where their ghost nodes have no fluid: the splash at the corner;
physics/boundary.py ``mdbc_wall_density``). The second half, a 30 m/s jet against a
one-spacing-thick wall, is test_thin_wall_jet.py."""

import meshio
import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.geometry.shapes import build_shape
from sphcli.setup import build_simulation

SIDE = 0.2


def write_cube_stl(path):
    pts = np.array([[x, y, z] for x in (0, SIDE) for y in (0, SIDE) for z in (0, SIDE)])
    # vertex index = 4 x + 2 y + z (x, y, z in {0, 1}); two triangles per face, outward
    faces = [
        [0, 1, 3],
        [0, 3, 2],  # x = 0
        [4, 6, 7],
        [4, 7, 5],  # x = 1
        [0, 4, 5],
        [0, 5, 1],  # y = 0
        [2, 3, 7],
        [2, 7, 6],  # y = 1
        [0, 2, 6],
        [0, 6, 4],  # z = 0
        [1, 5, 7],
        [1, 7, 3],  # z = 1
    ]
    meshio.write_points_cells(
        str(path), pts.astype(float), [("triangle", np.array(faces))], binary=True
    )
    return path


@pytest.mark.parametrize("method", ["dynamic_particles", "mdbc"])
def test_water_thrown_in_a_closed_stl_container_stays_inside(tmp_path, method):
    stl = write_cube_stl(tmp_path / "container.stl")
    speed = 5.0 / np.sqrt(3.0)
    data = {
        "name": "no_leak",
        "dimensions": 3,
        "domain": {"min": [-0.05] * 3, "max": [SIDE + 0.05] * 3},
        "particles": {"spacing": 0.01},
        "materials": {
            "water": {"type": "fluid", "density": 1000.0, "viscosity": 1.0e-3, "sound_speed": 50.0}
        },
        "bodies": [
            {
                "name": "water",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": [0.06] * 3, "max": [0.14] * 3},
                "initial": {"velocity": [speed, speed, speed]},
            },
            {"name": "container", "role": "wall", "shape": {"type": "mesh", "file": str(stl)}},
        ],
        "time": {"end": 0.08},
        "output": {"interval": 0.01},
        "numerics": {"artificial_viscosity": 0.1, "boundary": method},
    }
    case = case_from_dict(data, base_dir=tmp_path)
    sim = build_simulation(case)
    surface = build_shape(case.bodies[1].shape, 3, tmp_path)
    n0 = len(sim.state.fluid)
    worst = -np.inf
    for t in np.arange(0.005, case.time.end + 1e-9, 0.005):
        sim.run(float(t))
        worst = max(worst, float(surface.signed_distance(sim.state.fluid["x"]).max()))
    print(f"{n0} fluid, {len(sim.state.wall)} wall particles; closest approach {-worst:.4f} m")
    assert len(sim.state.fluid) == n0 and sim.state.counters["left_domain"] == 0
    # every particle strictly inside the container surface at every sample time
    assert worst < 0.0, f"a fluid particle reached {worst:.4f} m outside the container"
    # the throw reached the corner: the water came within the wall particles' reach
    # (one kernel support; dynamic particles hold it 2.3 dx off at h = 1.5 dx)
    assert sim.state.fluid["x"].max() > SIDE - case.particles.support_radius
