"""Heat validation runners (VALIDATION.md section 6), shared by tests/validation/heat and
``scripts/validate.py``; the ``Check``/``Result`` shapes are those of validation_bench.

The bodies are at rest (no gravity), so every particle keeps its lattice position and
the runners compare each particle's temperature (or each column's mean solid fraction)
with the analytic solution at its position. Errors are percentages of the initial
temperature jump. Tolerances are the issue's; they are never tuned to the results.
"""

from __future__ import annotations

import time

import numpy as np
from analytic import (
    convective_wall_temperature,
    held_wall_temperature,
    neumann_lambda,
    slabs_contact_temperature,
    stefan_lambda,
)
from validation_bench import Check, Result, Runner, load

from sphcli.physics.thermal import CONDUCTING

SLAB_INTERFACE_TOL = 0.01  # |T_i - T_i exact| / |T2 - T1|
SLAB_PROFILE_TOL = 0.02  # max |T - T exact| / |T2 - T1|
HELD_PROFILE_TOL = 0.02
STEFAN_FRONT_TOL = 0.05  # |s - 2 lambda sqrt(alpha t)| / (2 lambda sqrt(alpha t))
ENERGY_TOL = 1e-12  # |sum m H - sum m H(0)| / sum m H(0)


def _thermal(case, name: str) -> tuple[float, float]:
    """(k, rho c) of material ``name`` (constant specific heat)."""
    mat = case.materials[name]
    return mat.thermal.conductivity, mat.density * float(mat.thermal.specific_heat)


def _columns(x: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lattice columns along x and the mean of ``values`` in each."""
    keys = np.round(x, 9)
    xs, inverse = np.unique(keys, return_inverse=True)
    return xs, np.bincount(inverse, weights=values) / np.bincount(inverse)


def _extrapolate_to(x0: float, xs: np.ndarray, col: np.ndarray, side: int) -> float:
    """The column profile on one side of x0 (side -1 left, +1 right) continued linearly
    from its two columns nearest x0."""
    sel = np.flatnonzero((xs - x0) * side > 0)
    near = sel[np.argsort(np.abs(xs[sel] - x0))[:2]]
    (xa, xb), (ta, tb) = xs[near], col[near]
    return float(ta + (x0 - xa) * (tb - ta) / (xb - xa))


def run_slabs(spacing: float = 0.01) -> Result:
    """Two slabs in contact, k2 / k1 = 10, equal rho c (VALIDATION.md 6a)."""
    case = load("heat", "slabs", [f"particles.spacing={spacing}"])
    (k1, rc1), (k2, rc2) = _thermal(case, "poor"), _thermal(case, "good")
    t1 = float(case.bodies[0].initial.temperature)
    t2 = float(case.bodies[1].initial.temperature)
    end = case.time.end
    clock = time.perf_counter()
    run = Runner(case)
    run.run_to(end)
    runtime = time.perf_counter() - clock
    f = run.state.fluid
    x = f["x"][:, 0]
    exact = slabs_contact_temperature(x, end, t1, t2, k1, k2, rc1, rc2)
    jump = abs(t2 - t1)
    ti = slabs_contact_temperature(np.array([0.0]), end, t1, t2, k1, k2, rc1, rc2)[0]
    xs, col = _columns(x, f["temperature"])
    res = Result("slabs", f"dx = {spacing:g}, t = {end:g} s", runtime=runtime)
    for side, label in ((-1, "left"), (1, "right")):
        ti_sph = _extrapolate_to(0.0, xs, col, side)
        res.checks.append(
            Check(
                f"interface temperature from the {label}",
                abs(ti_sph - ti) / jump,
                SLAB_INTERFACE_TOL,
                detail=f"T_i {ti_sph:.3f} K, exact {ti:.3f} K",
            )
        )
    err = np.abs(f["temperature"] - exact) / jump
    worst = int(np.argmax(err))
    res.checks.append(
        Check(
            "temperature profile (every particle)",
            float(err[worst]),
            SLAB_PROFILE_TOL,
            detail=f"worst at x = {x[worst]:.4f} m",
        )
    )
    res.series = {
        "x": xs,
        "T": col,
        "exact": slabs_contact_temperature(xs, end, t1, t2, k1, k2, rc1, rc2),
    }
    res.info["2 sqrt(alpha_1 t) / dx"] = f"{2 * np.sqrt(k1 / rc1 * end) / spacing:.1f}"
    return res


def run_held_wall(spacing: float = 0.01, name: str = "held_wall") -> Result:
    """A wall held at T_w against a semi-infinite body at T0 (erfc profile), or
    (``name="htc_wall"``) exchanging heat with T_w through a coefficient."""
    case = load("heat", name, [f"particles.spacing={spacing}"])
    k, rc = _thermal(case, "body")
    t0 = float(case.bodies[0].initial.temperature)
    wall = case.bodies[1].thermal
    tw = float(wall.temperature)
    end = case.time.end
    if wall.kind == "heat_transfer":
        hc = wall.heat_transfer_coefficient

        def profile(x):
            return convective_wall_temperature(x, end, tw, t0, k / rc, hc, k)
    else:

        def profile(x):
            return held_wall_temperature(x, end, tw, t0, k / rc)

    clock = time.perf_counter()
    run = Runner(case)
    h0 = float(np.dot(run.state.fluid["mass"], run.state.fluid["enthalpy"]))
    run.run_to(end)
    runtime = time.perf_counter() - clock
    f = run.state.fluid
    x = f["x"][:, 0]
    exact = profile(x)
    err = np.abs(f["temperature"] - exact) / abs(tw - t0)
    worst = int(np.argmax(err))
    gained = float(np.dot(f["mass"], f["enthalpy"])) - h0
    given = -run.state.counters["heat_into_walls"]
    res = Result(name, f"dx = {spacing:g}, t = {end:g} s", runtime=runtime)
    res.checks.append(
        Check(
            "temperature profile (every particle)",
            float(err[worst]),
            HELD_PROFILE_TOL,
            detail=f"worst at x = {x[worst]:.4f} m",
        )
    )
    res.checks.append(
        Check(
            "heat balance: body's gain against heat_into_walls",
            abs(gained - given) / abs(gained),
            ENERGY_TOL,
            detail=f"gain {gained:.6g} J, from the wall {given:.6g} J",
        )
    )
    xs, col = _columns(x, f["temperature"])
    res.series = {"x": xs, "T": col, "exact": profile(xs)}
    return res


def _front(x: np.ndarray, fs: np.ndarray) -> float:
    """Where the column mean of the solid fraction first crosses 0.5 along x (from
    either side: melting from the wall or freezing on it)."""
    xs, col = _columns(x, fs)
    side = np.sign(col - 0.5)
    k = int(np.argmax(side != side[0]))
    return float(xs[k - 1] + (0.5 - col[k - 1]) / (col[k] - col[k - 1]) * (xs[k] - xs[k - 1]))


def _front_series(case) -> tuple[np.ndarray, np.ndarray, float]:
    """(times, fronts [m], wall seconds): the run sampled at a quarter, half,
    three-quarters and all of its end time."""
    times = case.time.end * np.array([0.25, 0.5, 0.75, 1.0])
    clock = time.perf_counter()
    run = Runner(case)
    fronts = []
    for t in times:
        run.run_to(float(t))
        f = run.state.fluid
        fronts.append(_front(f["x"][:, 0], f["solid_fraction"]))
    return times, np.array(fronts), time.perf_counter() - clock


def _lambda_fit(times: np.ndarray, fronts: np.ndarray, alpha: float) -> float:
    """lambda of s = 2 lambda sqrt(alpha t), least squares (s proportional to sqrt(t))."""
    root = np.sqrt(alpha * times)
    return float(np.dot(root, fronts) / np.dot(root, root)) / 2.0


def run_stefan(spacing: float = 0.01) -> Result:
    """One-phase Stefan problem, St = 0.1 (VALIDATION.md 6b): the melting front."""
    case = load("heat", "stefan", [f"particles.spacing={spacing}"])
    mat = case.materials["pcm"]
    k, rc = _thermal(case, "pcm")
    alpha = k / rc
    tw = float(case.bodies[1].thermal.temperature)
    tm = mat.phase_change.solidus
    st = float(mat.thermal.specific_heat) * (tw - tm) / mat.phase_change.latent_heat
    lam = stefan_lambda(st)
    times, fronts, runtime = _front_series(case)
    exact = 2.0 * lam * np.sqrt(alpha * times)
    res = Result("stefan", f"dx = {spacing:g}, St = {st:g}", runtime=runtime)
    for t, s, e in zip(times, fronts, exact, strict=True):
        if e < 5.0 * spacing:
            continue  # the staircase of the first spacings (VALIDATION.md 6c)
        res.checks.append(
            Check(
                f"front at t = {t:.3g} s",
                abs(s - e) / e,
                STEFAN_FRONT_TOL,
                detail=f"s = {s:.5f} m, 2 lambda sqrt(alpha t) = {e:.5f} m ({e / spacing:.1f} dx)",
            )
        )
    lam_fit = _lambda_fit(times, fronts, alpha)
    res.checks.append(
        Check(
            "lambda from s ~ sqrt(t)",
            abs(lam_fit - lam) / lam,
            STEFAN_FRONT_TOL,
            detail=f"fit {lam_fit:.5f}, exact {lam:.6f}",
        )
    )
    res.series = {"t": times, "front": fronts, "exact": exact}
    return res


def run_neumann(spacing: float = 0.01) -> Result:
    """Two-phase Neumann problem, ice/water (VALIDATION.md 6c): the freezing front."""
    case = load("heat", "neumann", [f"particles.spacing={spacing}"])
    mat = case.materials["water"]
    scale = 1.0e4  # the case's conductivities are the example's times this (its header)
    k_s, k_l, c_s, c_l = 2.22 * scale, 0.56 * scale, 2050.0, 4217.0
    pc = mat.phase_change
    t_m = pc.liquidus
    t_w = float(case.bodies[1].thermal.temperature)
    t_i = float(case.bodies[0].initial.temperature)
    lam = neumann_lambda(k_s, k_l, c_s, c_l, mat.density, pc.latent_heat, t_w, t_m, t_i)
    alpha_s = k_s / (mat.density * c_s)
    end = case.time.end
    times, fronts, runtime = _front_series(case)
    lam_fit = _lambda_fit(times, fronts, alpha_s)
    exact = 2.0 * lam * np.sqrt(alpha_s * times)
    res = Result("neumann", f"dx = {spacing:g}, ice/water", runtime=runtime)
    res.checks.append(
        Check(
            "lambda from s ~ sqrt(t)",
            abs(lam_fit - lam) / lam,
            STEFAN_FRONT_TOL,
            detail=f"fit {lam_fit:.5f}, exact {lam:.6f}; fronts "
            + ", ".join(f"{s / spacing:.1f}" for s in fronts)
            + " dx",
        )
    )
    res.checks.append(
        Check(
            f"front at t = {end:g} s",
            abs(fronts[-1] - exact[-1]) / exact[-1],
            STEFAN_FRONT_TOL,
            detail=f"s = {fronts[-1]:.5f} m, 2 lambda sqrt(alpha_s t) = {exact[-1]:.5f} m",
        )
    )
    res.series = {"t": times, "front": fronts, "exact": exact}
    return res


def _die_energy(wall) -> float:
    """sum rho_die V c T of the conducting wall particles [J] (V = mass / rho)."""
    die = wall["thermal_kind"] == CONDUCTING
    volume = wall["mass"][die] / wall["rho"][die]
    return float(np.dot(wall["thermal_density"][die] * volume, wall["enthalpy"][die]))


def run_energy_box(name: str = "energy_box") -> Result:
    """A closed box with hot and cold halves: sum m H of the fluid (plus the die's
    energy when the walls conduct, energy_box_die.yaml) constant."""
    case = load("heat", name)
    clock = time.perf_counter()
    run = Runner(case)
    f, w = run.state.fluid, run.state.wall
    die0 = _die_energy(w)
    h0 = float(np.dot(f["mass"], f["enthalpy"])) + die0
    spread0 = float(np.ptp(f["temperature"]))
    drift = []
    for t in np.linspace(0.0, case.time.end, 5)[1:]:
        run.run_to(float(t))
        f, w = run.state.fluid, run.state.wall
        total = float(np.dot(f["mass"], f["enthalpy"])) + _die_energy(w)
        drift.append(abs(total - h0) / h0)
    runtime = time.perf_counter() - clock
    spread = float(np.ptp(f["temperature"]))
    into_walls = run.state.counters["heat_into_walls"]
    res = Result(name, f"{len(f)} particles, t = {case.time.end:g} s", runtime=runtime)
    res.checks.append(
        Check(
            "energy drift (fluid + die)",
            max(drift),
            ENERGY_TOL,
            detail=f"temperature spread {spread0:.1f} K -> {spread:.1f} K;"
            f" heat_into_walls {into_walls:.6g} J",
        )
    )
    # the halves must actually exchange heat, else the check above says nothing
    res.checks.append(Check("heat flowed (spread left / initial)", spread / spread0, 0.9))
    gain = _die_energy(w) - die0
    if die0 > 0.0:
        res.checks.append(
            Check(
                "heat_into_walls against the die's gain",
                abs(into_walls - gain) / abs(gain),
                1e-9,
                detail=f"die gained {gain:.6g} J",
            )
        )
    return res
