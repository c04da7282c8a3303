"""Inlet mass flux (issue 4, validation 2): a 2D inlet segment of length L = 0.1 m emits
water at u = 2 m/s into an open, gravity-free domain between t = 0 and 0.3 s. The mass
that entered must be within 2 % of rho u L T over the inflow period (per unit depth),
and so must the mass flux through a plane 0.2 m downstream while the jet passes it
steadily (0.15 <= t <= 0.3 s), which checks that the emitted layers leave the inlet at
the prescribed speed and spacing."""

import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.setup import build_simulation

RHO, U, L, T = 1000.0, 2.0, 0.1, 0.3


def test_inlet_mass_flux():
    data = {
        "name": "inlet_flux",
        "dimensions": 2,
        "domain": {"min": [0.0, -0.2], "max": [1.0, 0.3]},
        "particles": {"spacing": 0.005},
        "materials": {
            "water": {"type": "fluid", "density": RHO, "viscosity": 1.0e-3, "sound_speed": 20.0}
        },
        "bodies": [],
        "inlets": [
            {
                "name": "gate",
                "material": "water",
                "shape": {"type": "box", "min": [0.05, 0.0], "max": [0.05, L]},
                "velocity": [U, 0.0],
                "start": 0.0,
                "stop": T,
            }
        ],
        "time": {"end": T},
        "output": {"interval": 0.05},
    }
    case = case_from_dict(data)
    sim = build_simulation(case)
    fluid = sim.state.fluid
    plane = 0.25
    times, passed = [], []
    while sim.state.time < T - 1e-12:
        sim.run(min(T, sim.state.time + 0.005))
        times.append(sim.state.time)
        passed.append(float(fluid["mass"][fluid["x"][:, 0] > plane].sum()))
    entered = float(fluid["mass"].sum()) + 0.0  # nothing has left the domain yet
    assert sim.state.counters["left_domain"] == 0
    expected = RHO * U * L * T
    print(f"entered {entered:.3f} kg/m vs rho u L T = {expected:.3f}")
    assert entered == pytest.approx(expected, rel=0.02)
    times, passed = np.array(times), np.array(passed)
    window = (times >= 0.15) & (times <= T)
    flux = np.polyfit(times[window], passed[window], 1)[0]
    print(f"flux through x = {plane}: {flux:.2f} kg/s/m vs rho u L = {RHO * U * L:.2f}")
    assert flux == pytest.approx(RHO * U * L, rel=0.02)
