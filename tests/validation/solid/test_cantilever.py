"""Validation 1 of the solids issue (VALIDATION.md 7a): the oscillating cantilever
plate of Gray et al. (2001) at V_f = 0.01 against the thin-plate period 0.25406 s,
tolerance 5 % (issue 13), with the default scheme (h = 1.3 dx, the default of a case
with solid bodies; Wendland C2, artificial stress epsilon = 0.3, n = 4, less its
lattice mean; solid artificial viscosity 1). At h = 1.5 dx, the default without
solids, the period reads +6.0 % at 10 across (+24.6 % at 5).

Measured (dynamic runs, solid_bench.run_cantilever): +4.5 % at 10 particles across
the plate (dx = 2 mm), +1.4 % at 20 (1 mm; scripts/validate.py), +18.0 % at 5 (4 mm;
too coarse to test). With Monaghan's
artificial stress as published (no lattice mean removed) it was +8.1 % at 10 across
and +5.0 % at 20. The elastic operator alone converges at second order: the Rayleigh
quotient of the first mode (solid_bench.run_cantilever_operator, no artificial
stress) gives +12.8 %, +3.6 % and +0.25 % at 5, 10 and 20 across."""

from solid_bench import run_cantilever, run_cantilever_operator


def test_elastic_operator_converges_to_the_thin_plate_period():
    coarse = run_cantilever_operator(0.004, ["numerics.artificial_stress=0"])
    fine = run_cantilever_operator(0.002, ["numerics.artificial_stress=0"])
    assert fine.checks[0].passed, fine.checks[0].message
    # second order: 12.8 % -> 3.6 % measured
    assert fine.checks[0].measured < 0.5 * coarse.checks[0].measured, (
        coarse.checks[0].message + " / " + fine.checks[0].message
    )


def test_cantilever_period_default_scheme():
    result = run_cantilever(0.002)
    assert result.checks[0].passed, result.checks[0].message
