"""Bubble rise and sphere settling at the drag closure's terminal velocity (issue 16
validation 2; VALIDATION.md section 11). A code-consistency check, not a physics
validation: a bubble released at rest in still water (u = 0, a_p = -grad p / rho_l = -g)
and stepped by physics/bubbles.BubbleSystem at a fluid-like step must rise at the U of
its own closure,

    (rho_l - rho_g) |g| d = (3 / 4) rho_l C_d(Re, Eo) U^2,   Re = rho_l U d / mu_l,

solved here independently with scipy's brentq from C_d written out in this file, within
1 % (measured: within 2e-11, the drag-implicit step's fixed point is the force balance
itself). The table values of VALIDATION.md (3 digits: Tomiyama pure 0.271 m/s at 1 mm,
0.252 m/s at 3 mm; Schiller-Naumann settling of glass and steel spheres, 0.14607,
0.26765 and 0.37711 m/s) are matched within 0.5 % and 0.1 %. The bubble then reaches
the surface, leaves and is counted. Water at 20 C (998.2 kg/m^3, 1.002e-3 Pa s), air
(1.2 kg/m^3, 0.0728 N/m). Runtime: about a second.

Case keys of such a column: bubble_column.yaml beside this file (checked to validate).
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from sphcli.case import load_case
from sphcli.physics.bubbles import (
    ESCAPED,
    BubbleParameters,
    BubbleState,
    BubbleSystem,
    Sample,
    sphere_volume,
)

RHO_L, MU_L, SIGMA, G = 998.2, 1.002e-3, 0.0728, 9.81
HERE = Path(__file__).resolve().parent


def drag_coefficient(closure: str, re: float, eo: float) -> float:
    viscous = 1.0 + 0.15 * re**0.687
    if closure == "schiller_naumann":
        return 24.0 / re * viscous if re < 1000.0 else 0.44
    shape = 8.0 / 3.0 * eo / (eo + 4.0)
    if closure == "tomiyama_pure":
        return max(min(16.0 / re * viscous, 48.0 / re), shape)
    return max(24.0 / re * viscous, shape)


def terminal_velocity(closure: str, d: float, rho_p: float) -> float:
    """|U| of the force balance (module docstring), by brentq."""
    eo = G * (RHO_L - rho_p) * d * d / SIGMA
    weight = abs(RHO_L - rho_p) * G * d

    def balance(u):
        return 0.75 * RHO_L * drag_coefficient(closure, RHO_L * u * d / MU_L, eo) * u * u - weight

    return brentq(balance, 1e-9, 10.0, xtol=1e-15, rtol=1e-15)


def rise(closure: str, d: float, rho_p: float, dt: float, depth=0.3, at=0.4, end=2.0):
    """Release at rest ``depth`` under the surface y = 0; returns the vertical velocity
    at time ``at``, and the state and time when the bubble has left (or at ``end``)."""
    # 2D: a row of bubbles 5 mm apart along z; the spacing enters only the liquid's share
    params = (RHO_L, MU_L, rho_p, SIGMA, (0.0, -G, 0.0))
    sysm = BubbleSystem(BubbleParameters(*params, closure=closure, dim=2, row_spacing=5e-3))
    st = BubbleState.empty(0)
    st.add(np.array([[0.0, -depth, 0.0]]), np.zeros((1, 3)), np.array([sphere_volume(d)]))
    still = Sample(np.zeros((1, 3)), np.array([[0.0, G, 0.0]]), np.zeros((1, 3)))
    time, speed = 0.0, None
    while len(st) and time < end:
        sysm.step(st, time, dt, lambda x: still, lambda x: x[:, 1] < 0.0)
        time += dt
        if speed is None and time >= at:
            speed = float(st.v[0, 1])
    return speed, st, time


CASES = [
    # closure, d [m], particle density, VALIDATION.md table value [m/s], its tolerance
    ("tomiyama_pure", 1e-3, 1.2, 0.271, 5e-3),
    ("tomiyama_pure", 3e-3, 1.2, 0.252, 5e-3),
    ("schiller_naumann", 1e-3, 1.2, None, None),
    ("schiller_naumann", 1e-3, 2500.0, -0.14607, 1e-3),
    ("schiller_naumann", 2e-3, 2500.0, -0.26765, 1e-3),
    ("schiller_naumann", 1e-3, 7800.0, -0.37711, 1e-3),
]


@pytest.mark.parametrize(("closure", "d", "rho_p", "table", "tol"), CASES)
@pytest.mark.parametrize("dt", [1e-4, 5e-3])
def test_terminal_velocity_of_the_closure(closure, d, rho_p, table, tol, dt):
    # a bubble has settled after 0.4 s; a sphere, slower to relax, after 3 s
    at = 0.4 if rho_p < RHO_L else 3.0
    speed, _, _ = rise(closure, d, rho_p, dt, at=at, end=at + 0.01)
    expected = np.sign(RHO_L - rho_p) * terminal_velocity(closure, d, rho_p)
    print(f"{closure} d={d} rho={rho_p} dt={dt}: {speed:.6f} m/s, brentq {expected:.6f}")
    assert speed == pytest.approx(expected, rel=1e-2)
    assert speed == pytest.approx(expected, rel=1e-9)  # what it measures
    if table is not None:
        assert speed == pytest.approx(table, rel=tol)


def test_bubble_leaves_at_the_surface_and_is_counted():
    d, depth, dt = 1e-3, 0.3, 1e-3
    speed, st, time = rise("tomiyama_pure", d, 1.2, dt, depth)
    assert len(st) == 0 and st.counts[ESCAPED] == 1
    assert st.escaped_volume[0] == sphere_volume(d)
    # out at depth / U plus the start (about 0.03 s at 1 mm), to the step
    assert depth / speed < time < depth / speed + 0.05


def test_bubble_column_case_validates():
    case = load_case(HERE / "bubble_column.yaml")
    assert case.bubbles.drag == "tomiyama_pure" and case.bubbles.emitters[0].rate == 200.0
