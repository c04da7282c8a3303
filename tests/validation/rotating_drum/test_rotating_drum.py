"""Rotating drum (issue 4, validation 4): a fully filled 2D drum with a no-slip wall
spun at omega from rest turns as a solid body after spin-up; the fluid's angular
velocity L / I within 3 % of omega. Also: no fluid particle leaves the drum.

Both viscous terms: Morris' (the default) +0.14 %, Cleary's +0.07 % (h = 1.5 dx, shifting
on; +0.32 % and +0.19 % before shifting was the default). With Morris' term against the
wall particle's own velocity, a point behind the surface of the turning wall, the fluid
turned 3.54 % faster than the drum (physics/boundary.py).

On mDBC walls, which the fluid touches, delta-SPH's hydrostatic correction diffuses the
curvature of the liquid's pressure rho omega^2 r^2 / 2 and the outer ring creeps behind
the drum's surface (0.11 dx in 1 s with Morris' term); with the renormalised correction
it stays 0.035 dx inside, and the liquid turns 0.07 % slow (physics/fluid.py). At
R / dx = 40 (measured, not tested) a particle gets 0.03 dx behind the surface with the
renormalised correction, 0.12 dx with the hydrostatic one."""

import math
from pathlib import Path

import numpy as np
import pytest

from sphcli.case import load_case
from sphcli.setup import build_simulation

CASE = Path(__file__).with_name("rotating_drum.yaml")
TOLERANCE = 0.03


def fluid_angular_velocity(fluid) -> float:
    x = fluid["x"]
    v = fluid["v"]
    m = fluid["mass"]
    moment = np.sum(m * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]))
    inertia = np.sum(m * (x[:, 0] ** 2 + x[:, 1] ** 2))
    return float(moment / inertia)


@pytest.mark.parametrize(
    "overrides",
    [
        ["numerics.viscous_term=morris"],
        ["numerics.viscous_term=cleary"],
        ["numerics.boundary=mdbc", "numerics.density_diffusion_correction=renormalised"],
    ],
    ids=["morris", "cleary", "mdbc-renormalised"],
)
def test_drum_spins_the_fluid_up_to_solid_body_rotation(overrides):
    case = load_case(CASE, overrides=overrides)
    omega = case.bodies[1].motion.angular_velocity
    radius = case.bodies[0].shape.radius
    sim = build_simulation(case)
    history = []
    for t in np.arange(0.1, case.time.end + 1e-9, 0.1):
        sim.run(float(t))
        history.append((float(t), fluid_angular_velocity(sim.state.fluid)))
    final = history[-1][1]
    error = abs(final - omega) / omega
    r = np.linalg.norm(sim.state.fluid["x"], axis=1)
    print("omega_fluid(t):", [(t, round(w, 4)) for t, w in history])
    print(f"final {final:.4f} rad/s against {omega:.4f}: error {error:.2%}")
    assert error <= TOLERANCE, f"fluid turns at {final:.4f} rad/s, drum at {omega:.4f}"
    assert sim.state.counters["left_domain"] == 0
    assert r.max() < radius, f"a fluid particle is behind the drum wall (r = {r.max():.4f})"
    assert math.isfinite(final)
