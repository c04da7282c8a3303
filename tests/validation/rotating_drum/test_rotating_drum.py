"""Rotating drum (issue 4, validation 4): a fully filled 2D drum with a no-slip wall
spun at omega from rest turns as a solid body after spin-up; the fluid's angular
velocity L / I within 3 % of omega. Also: no fluid particle leaves the drum.

With the default viscous term (Morris') this is a strict xfail: the fluid turns 3.54 %
faster than the drum (2.98 % at h = 1.3 dx), against +0.19 % with Cleary's term (0.15 %
at 1.3 dx), which runs as its own case here. The no-slip wall term extrapolates
v_a - v_k = beta (v_a - v_w) (physics/boundary.py) with v_w the wall particle's own
velocity, which on a turning wall is the rigid velocity at the particle, a depth d_k
behind the surface, not at the surface: for a fluid turning with the drum the
relative velocity is then beta omega x r_ak where the rigid field's is omega x r_ak,
and Morris' term, along v_ab, drags the fluid forward by the excess. Cleary's term,
along r_ab, sees (omega x r_ak) . r_ak = 0. Taking beta out closes the drum (+0.36 %)
but costs the channels (Poiseuille 11 %); the fix is the wall's velocity at the surface
point, v_k + d_k (Omega x n_k), from each motion's angular velocity."""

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
    "viscous_term",
    [
        "cleary",
        pytest.param(
            "morris",
            marks=pytest.mark.xfail(
                strict=True,
                reason="Morris' wall term takes the wall particle's velocity, not the"
                " surface's: the fluid turns 3.54 % fast (module docstring)",
            ),
        ),
    ],
)
def test_drum_spins_the_fluid_up_to_solid_body_rotation(viscous_term):
    case = load_case(CASE, overrides=[f"numerics.viscous_term={viscous_term}"])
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
