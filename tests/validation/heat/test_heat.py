"""Heat conduction and solidification (VALIDATION.md section 6;
tests/validation/heat_bench.py): two slabs in contact (erf), a held wall (erfc),
one-phase Stefan, two-phase Neumann (ice/water), energy in a closed box (adiabatic
walls; a conducting die). Coarse here; the finer resolution in the slow tests and
validate.py."""

import pytest
from heat_bench import run_energy_box, run_held_wall, run_neumann, run_slabs, run_stefan


def _assert(result):
    print(result.summary())
    for check in result.checks:
        assert check.passed, check.message


def test_slabs_in_contact():
    _assert(run_slabs(0.01))


def test_held_wall():
    _assert(run_held_wall(0.01))


def test_heat_transfer_wall():
    # at dx = 0.01 the profile is 2.7 % off next to the wall (the flux takes the
    # temperature of the particles within h of the face, not of the face itself; first
    # order in dx): 1.3 % at 0.005, which runs in about a second
    _assert(run_held_wall(0.005, "htc_wall"))


def test_stefan_front():
    _assert(run_stefan(0.01))


@pytest.mark.xfail(
    strict=True,
    reason="measured: lambda 0.148 against 0.164165 (-9.7 %) at dx = 0.01, the front 4.9 % "
    "short at dx = 0.005 (t = 7.86 s): the conductivity of a particle in the mushy zone "
    "lies between ice's and water's, and the kernel smears the interface over h; with one "
    "conductivity and one specific heat for both phases the same case is within 1.9 %, "
    "and with the tables but T_i = T_m (one-phase limit) 3 % short at constant k, 8 % with "
    "k(T). The error halves from dx = 0.01 to 0.005; see the issue 12 note",
)
def test_neumann_two_phase():
    _assert(run_neumann(0.01))


@pytest.mark.parametrize("name", ["energy_box", "energy_box_die"])
def test_energy_in_a_closed_box(name):
    _assert(run_energy_box(name))


@pytest.mark.slow
@pytest.mark.parametrize("runner", [run_slabs, run_held_wall, run_stefan])
def test_heat_fine(runner):
    _assert(runner(0.005))


@pytest.mark.slow
def test_heat_transfer_wall_fine():
    _assert(run_held_wall(0.0025, "htc_wall"))
