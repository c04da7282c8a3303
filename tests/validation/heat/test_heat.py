"""Heat conduction and solidification (VALIDATION.md section 6; tests/validation/heat_bench.py):
two slabs in contact (erf), a held wall (erfc), one-phase Stefan, energy in a closed
adiabatic box. Coarse here; the finer resolution in the slow tests and validate.py."""

import pytest
from heat_bench import run_energy_box, run_held_wall, run_slabs, run_stefan


def _assert(result):
    print(result.summary())
    for check in result.checks:
        assert check.passed, check.message


def test_slabs_in_contact():
    _assert(run_slabs(0.01))


def test_held_wall():
    _assert(run_held_wall(0.01))


def test_stefan_front():
    _assert(run_stefan(0.01))


@pytest.mark.parametrize("name", ["energy_box", "energy_box_die"])
def test_energy_in_a_closed_box(name):
    _assert(run_energy_box(name))


@pytest.mark.slow
@pytest.mark.parametrize("runner", [run_slabs, run_held_wall, run_stefan])
def test_heat_fine(runner):
    _assert(runner(0.005))
