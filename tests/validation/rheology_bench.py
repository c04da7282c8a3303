"""Rheology validation runners (issue 12, validations 6-8), shared by
tests/validation/rheology and ``scripts/validate.py``; the ``Check``/``Result`` shapes
are those of validation_bench.

The channels are periodic along x, so each lattice row (constant y) is one sample of
the profile: the runners average the particles' velocity (and shear rate) per row and
compare with the analytic profile at the row's height, once the flow is steady (the
last two samples agree to well within the tolerance: the detail line gives the change).
Tolerances are the issue's; they are never tuned to the results.
"""

from __future__ import annotations

import time

import numpy as np
from analytic import (
    arrhenius_couette_velocity,
    bingham_channel_velocity,
    power_law_channel_velocity,
)
from validation_bench import Check, Result, Runner, load

PROFILE_TOL = 0.03  # max |u - u exact| / u_max (power law, Arrhenius: / V)
PLUG_WIDTH_TOL = 0.05  # |y0 - tau_y / G| / (tau_y / G), or one spacing if larger
PLUG_SPEED_TOL = 0.03
PLUG_SHEAR = 0.01  # the plug: shear rate below 1 % of the wall's
GAP = 1.0e-3  # channel width 2H [m]

#: power-law cases: index n -> (consistency K [Pa s^n], g [m/s^2]); same wall viscosity
#: (1e-3 Pa s) and u_max (2.5e-5 m/s), see power_law_channel.yaml
POWER_LAW = {0.5: (3.9e-4, 3.0e-4), 1.5: (3.46e-3, 1.667e-4)}
CORE = 0.2  # |y - H| / H below which the n < 1 law is capped by `max`


def _rows(y: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    keys = np.round(y, 12)
    ys, inverse = np.unique(keys, return_inverse=True)
    return ys, np.bincount(inverse, weights=values) / np.bincount(inverse)


def _steady_profile(run: Runner, times) -> tuple[np.ndarray, np.ndarray, float]:
    """Row means of u at the last of ``times`` and their largest change since the one
    before (m/s)."""
    last = None
    change = np.inf
    for t in times:
        run.run_to(float(t))
        f = run.state.fluid
        ys, u = _rows(f["x"][:, 1], f["v"][:, 0])
        if last is not None:
            change = float(np.abs(u - last).max())
        last = u
    return ys, last, change


def run_power_law(index: float = 0.5, across: int = 20, end: float = 1.5) -> Result:
    """Power-law fluid (n = ``index``) in the body-force-driven channel."""
    consistency, g = POWER_LAW[index]
    spacing = GAP / across
    case = load(
        "rheology",
        "power_law_channel",
        [
            f"particles.spacing={spacing}",
            f"materials.paste.viscosity.index={index}",
            f"materials.paste.viscosity.consistency={consistency}",
            f"gravity=[{g}, 0.0]",
            f"time.end={end}",
        ],
    )
    # the case's max (5e-3 Pa s) binds only for n < 1; for n > 1 the viscosity is at most
    # the wall's, 1e-3 Pa s
    capped = index < 1.0
    H = 0.5 * GAP
    G = case.materials["paste"].density * g
    clock = time.perf_counter()
    run = Runner(case)
    ys, u, change = _steady_profile(run, (0.8 * end, end))
    runtime = time.perf_counter() - clock
    exact = power_law_channel_velocity(ys, H, G, consistency, index)
    umax = float(exact.max())
    where = np.abs(ys - H) > CORE * H if capped else np.ones_like(ys, dtype=bool)
    err = np.abs(u - exact)[where] / umax
    region = f"outside the capped core |y - H| < {CORE:g} H" if capped else "every row"
    res = Result("power_law", f"n = {index:g}, {across} across", runtime=runtime)
    res.checks.append(
        Check(
            f"steady u(y), {region}",
            float(err.max()),
            PROFILE_TOL,
            detail=f"u_max {u.max():.4e}, exact {umax:.4e} m/s; last change"
            f" {change / umax:.2%} of u_max",
        )
    )
    res.series = {"y": ys, "u": u, "exact": exact}
    return res


def run_bingham(across: int = 20, end: float = 0.6) -> Result:
    """Regularised Bingham fluid in the body-force-driven channel: plug and profile."""
    spacing = GAP / across
    case = load("rheology", "bingham_channel", [f"particles.spacing={spacing}", f"time.end={end}"])
    law = case.materials["slurry"].viscosity
    H = 0.5 * GAP
    G = case.materials["slurry"].density * case.gravity[0]
    y0 = law.yield_stress / G
    clock = time.perf_counter()
    run = Runner(case)
    ys, u, change = _steady_profile(run, (0.8 * end, end))
    runtime = time.perf_counter() - clock
    f = run.state.fluid
    _, gdot = _rows(f["x"][:, 1], f["shear_rate"])
    plug = ys[gdot < PLUG_SHEAR * gdot.max()]
    half = 0.5 * float(plug.max() - plug.min()) if len(plug) else 0.0
    exact = bingham_channel_velocity(ys, H, G, law.plastic_viscosity, law.yield_stress)
    plug_speed = G * (H - y0) ** 2 / (2.0 * law.plastic_viscosity)
    res = Result("bingham", f"{across} across, m = {law.regularisation:g} s", runtime=runtime)
    width_tol = max(PLUG_WIDTH_TOL, spacing / y0)
    res.checks.append(
        Check(
            "plug half-width (shear rate < 1 % of the wall's)",
            abs(half - y0) / y0,
            width_tol,
            detail=f"{half:.3e} m, tau_y / G = {y0:.3e} m (tolerance: 5 % or one spacing)",
        )
    )
    centre = float(u[np.argmin(np.abs(ys - H))])
    res.checks.append(
        Check(
            "plug velocity",
            abs(centre - plug_speed) / plug_speed,
            PLUG_SPEED_TOL,
            detail=f"{centre:.4e}, G (H - y0)^2 / (2 mu_p) = {plug_speed:.4e} m/s; last"
            f" change {change / plug_speed:.2%}",
        )
    )
    res.series = {"y": ys, "u": u, "exact": exact, "shear_rate": gdot}
    return res


def run_arrhenius_couette(across: int = 20, end: float = 1.0) -> Result:
    """Couette flow between plates at 300 K and 400 K with Arrhenius viscosity."""
    spacing = GAP / across
    case = load(
        "rheology", "arrhenius_couette", [f"particles.spacing={spacing}", f"time.end={end}"]
    )
    law = case.materials["oil"].viscosity
    t1 = case.bodies[1].thermal.temperature
    t2 = case.bodies[2].thermal.temperature
    speed = case.bodies[2].motion.velocity[0]
    clock = time.perf_counter()
    run = Runner(case)
    ys, u, change = _steady_profile(run, (0.8 * end, end))
    runtime = time.perf_counter() - clock
    exact = arrhenius_couette_velocity(
        ys,
        GAP,
        speed,
        t1,
        t2,
        law.reference,
        law.reference_temperature,
        law.activation_temperature,
    )
    _, temperature = _rows(run.state.fluid["x"][:, 1], run.state.fluid["temperature"])
    linear = t1 + (t2 - t1) * ys / GAP
    res = Result("arrhenius_couette", f"{across} across", runtime=runtime)
    res.checks.append(
        Check(
            "steady u(y) / V",
            float(np.abs(u - exact).max() / speed),
            PROFILE_TOL,
            detail=f"last change {change / speed:.2%} of V; temperature off the line by"
            f" {np.abs(temperature - linear).max():.2e} K at most",
        )
    )
    res.series = {"y": ys, "u": u, "exact": exact}
    return res
