"""Outlets (issue 4): a channel fed by an inlet and drained by an outlet reaches a
steady particle count, and the counters balance the mass exactly.

A 2D channel 0.1 m high (free-slip wall-force walls top and bottom, open ends) is fed
over its whole height by an inlet at x = 0.05 m with u = 1 m/s. (Not dynamic wall
particles: before their density was floored at rho0 (physics/boundary.py) the wall
particles beside the inlet fell to a tenth of the rest density and the channel blew up
at t ~ 0.5 s; with the floor it runs, but holds 312 particles instead of 450, so the
water leaves the inlet faster than u: a known gap of inlets beside dynamic walls.)
The outlet is either a segment across the channel at x = 0.5 m (particles crossing
it are removed) or a box region [0.5, 0.6] x [0, 0.1] (particles entering it are
removed). Once the front has reached
the outlet (t ~ 0.45 s) the channel holds a fixed length of water: from t = 0.7 s on
the particle count averages within 2 % of (0.45 m x 0.1 m) / dx^2 = 450 and every
sample is within one layer (H / dx = 10 particles) of that, the outflow rate equals the
inflow rate rho u H = 100 kg/s/m within 2 %, and at every sample the mass in the domain
is the inflow minus the outflow to round-off (nothing else leaves). The count and the
outflow of a lattice moving between two planes step by whole layers as they enter and
leave, so the samples, every 0.0125 s (1.25 layer periods), see the layers at four
phases. Every 0.05 s (five periods) they saw one phase: with h = 1.5 dx 440 at two
samples (2 % is 9 particles, less than a layer) and an outflow rate 2.2 % high.
"""

import numpy as np
import pytest

from sphcli.case import case_from_dict
from sphcli.io.probes import evaluate_probe, snapshot_from_state
from sphcli.setup import build_config, build_simulation, probe_context

DX, U, H, RHO = 0.01, 1.0, 0.1, 1000.0
X_IN, X_OUT = 0.05, 0.5


@pytest.mark.parametrize("kind", ["segment", "region"])
def test_channel_with_inlet_and_outlet_reaches_a_steady_count(kind):
    out_max = [X_OUT, H] if kind == "segment" else [X_OUT + 0.1, H]
    data = {
        "name": "outlet_channel",
        "dimensions": 2,
        "domain": {"min": [0.0, -0.05], "max": [1.0, H + 0.05]},
        "particles": {"spacing": DX},
        "materials": {
            "water": {"type": "fluid", "density": RHO, "viscosity": 1e-3, "sound_speed": 10 * U}
        },
        "bodies": [
            {
                "name": "channel",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0], "max": [1.0, H]},
                "open_faces": ["-x", "+x"],
                "slip": "free_slip",
                "boundary": {"method": "wall_force"},
            }
        ],
        "inlets": [
            {
                "name": "feed",
                "material": "water",
                "shape": {"type": "box", "min": [X_IN, 0.0], "max": [X_IN, H]},
                "velocity": [U, 0.0],
            }
        ],
        "outlets": [
            {"name": "drain", "shape": {"type": "box", "min": [X_OUT, 0.0], "max": out_max}}
        ],
        "probes": [{"name": "all", "type": "totals"}],
        "time": {"end": 1.2},
        "output": {"interval": 0.1},
    }
    case = case_from_dict(data)
    sim = build_simulation(case)
    ctx = probe_context(case, build_config(case))
    st = sim.state
    rows = []
    for t in np.arange(0.0125, case.time.end + 1e-9, 0.0125):
        sim.run(float(t))
        mass, _, count, inflow, outflow = evaluate_probe(
            case.probes[0], snapshot_from_state(st), ctx
        )
        assert mass == pytest.approx(inflow - outflow, rel=1e-12, abs=1e-9)
        rows.append((st.time, count, outflow))
    rows = np.array(rows)
    c = st.counters
    assert c["left_domain"] == 0
    assert c["outlet.drain"] == c["outflow"] > 0
    assert c["outlet.drain.mass"] == c["outflow_mass"] == c["outflow_mass.water"]
    steady = rows[:, 0] >= 0.7
    expected = round((X_OUT - X_IN) * H / DX**2)  # 450 lattice points
    print(
        f"{kind}: particles {rows[steady, 1].min():.0f}..{rows[steady, 1].max():.0f} "
        f"(expected {expected:.0f}); removed {c['outflow']}"
    )
    assert abs(rows[steady, 1].mean() - expected) <= 0.02 * expected
    assert np.all(np.abs(rows[steady, 1] - expected) <= round(H / DX))  # one layer
    rate = np.polyfit(rows[steady, 0], rows[steady, 2], 1)[0]
    print(f"{kind}: outflow {rate:.2f} kg/s/m vs rho u H = {RHO * U * H:.2f}")
    assert rate == pytest.approx(RHO * U * H, rel=0.02)
