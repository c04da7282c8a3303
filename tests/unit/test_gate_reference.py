"""The elastic gate's reference (tests/validation/solid_bench.py): the large-deflection
cantilever under the water's follower load reduces to the Euler-Bernoulli value for small
loads, at full and partial depth, and departs from it at the issue's nominal load."""

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "validation"))
from solid_bench import gate_deflection, gate_deflection_large  # noqa: E402

RUBBER = SimpleNamespace(youngs_modulus=1.0e7, poisson_ratio=0.3)


@pytest.mark.parametrize("depth", [0.1, 0.06])
def test_small_loads_give_the_linear_cantilever(depth):
    # a density 1e-3 of water's: the tip moves 1e-3 of the nominal, and the geometry's
    # terms, of the order of the deflection squared, fall below 1e-5 (measured 3e-7, and
    # 1.5e-6 at 0.06 m, where the waterline's 10 um ramp adds its part)
    rho = 1.0
    tip, height = gate_deflection_large(depth, 0.1, 0.005, RUBBER, rho)
    linear = gate_deflection(depth, 0.1, 0.005, RUBBER, rho)
    assert tip == pytest.approx(linear, rel=1e-5)
    assert height == pytest.approx(0.1, abs=1e-6)


def test_the_nominal_load_bends_the_plate_beyond_the_linear_value():
    # at a = L the bent plate reaches deeper water and the load turns with it: 31.6 mm
    # against the linear 28.6 mm, and the tip ends below the waterline (the water spills)
    tip, height = gate_deflection_large(0.1, 0.1, 0.005, RUBBER, 1000.0)
    linear = gate_deflection(0.1, 0.1, 0.005, RUBBER, 1000.0)
    assert 1.08 < tip / linear < 1.13
    assert height < 0.1 - 0.005
    # inextensible: the tip stays within the plate's length of the foot
    assert tip**2 + height**2 < 0.1**2
