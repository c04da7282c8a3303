"""Grains (issue 16, validations 1, 3, 4 and 6; VALIDATION.md section 11): runners shared
by tests/validation/grains and ``scripts/validate.py``, with the ``Check``/``Result``
shapes of validation_bench.

- ``run_settling`` (grains/settling.yaml): a 1 mm glass sphere released in water at
  rest; its mean settling speed over t in [``SETTLE_FROM``, end] within 5 % of the
  Schiller-Naumann terminal velocity, solved here from the force balance.
"""

from __future__ import annotations

import math
import time

import numpy as np
from validation_bench import Check, Result, Runner, load

SETTLE_TOL = 0.05
SETTLE_FROM = 0.15  # [s] the grain's relaxation time is about 0.025 s
SAMPLE = 0.005  # [s]


def schiller_naumann_terminal(d, rho_p, rho_f, mu, g=9.81) -> float:
    """U of (rho_p - rho_f) g pi d^3 / 6 = C_d(Re) rho_f U^2 pi d^2 / 8 (VALIDATION.md
    section 11), by bisection."""
    lo, hi = 0.0, 10.0
    for _ in range(200):
        u = 0.5 * (lo + hi)
        re = rho_f * u * d / mu
        cd = 24.0 / re * (1.0 + 0.15 * re**0.687) if re < 1000.0 else 0.44
        if cd * rho_f * u * u * math.pi * d * d / 8.0 > (rho_p - rho_f) * g * math.pi * d**3 / 6:
            hi = u
        else:
            lo = u
    return 0.5 * (lo + hi)


def run_settling(spacing: float | None = None) -> Result:
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("grains", "settling", overrides)
    clock = time.perf_counter()
    run = Runner(case)
    water = case.materials["water"]
    glass = case.materials["glass"]
    d = next(b for b in case.bodies if b.role == "grains").diameter
    ref = schiller_naumann_terminal(d, glass.density, water.density, water.viscosity)
    times = np.arange(1, round(case.time.end / SAMPLE) + 1) * SAMPLE
    speed = []
    for t in times:
        run.run_to(float(t))
        speed.append(-float(run.state.extra["grain_v"][0, 2]))
    speed = np.array(speed)
    window = times >= SETTLE_FROM - 1e-9
    mean = float(speed[window].mean())
    res = Result(
        "grain_settling",
        f"dx = {case.particles.spacing:g} (d / dx = {d / case.particles.spacing:.3g})",
        runtime=time.perf_counter() - clock,
    )
    res.checks.append(
        Check(
            "settling speed against Schiller-Naumann",
            abs(mean - ref) / ref,
            SETTLE_TOL,
            detail=f"U = {mean:.5g} m/s (t >= {SETTLE_FROM:g} s, spread"
            f" {np.ptp(speed[window]):.2g} m/s), Schiller-Naumann {ref:.5g} m/s",
        )
    )
    res.series["speed"] = (times, speed, ref)
    return res


# ---------------------------------------------------------------------------- contacts

REBOUND_TOL = 0.02  # |ratio - e| / e
#: round-off of a momentum sum: a few ulps of the largest grain momentum
ROUND_OFF = 1e-14


def run_impact(restitution: float = 0.5, contact: str = "hertz_mindlin") -> Result:
    """grains/impact.yaml: the faller's rebound ratio -v_after / v_before within 2 % of
    e; the head-on pair's momentum exact and their relative speed e times what it was."""
    overrides = [f"materials.glass.restitution={restitution}", f"materials.glass.contact={contact}"]
    case = load("grains", "impact", overrides)
    clock = time.perf_counter()
    run = Runner(case)
    ex = run.state.extra
    v0 = ex["grain_v"].copy()
    m = ex["grain_mass"]
    body = ex["grain_body"]
    names = {b.name: i for i, b in enumerate(case.bodies)}
    faller = int(np.flatnonzero(body == names["faller"])[0])
    pair = [int(np.flatnonzero(body == names[n])[0]) for n in ("left", "right")]
    p0 = (m[pair, None] * v0[pair]).sum(axis=0)
    run.run_to(case.time.end)
    v = run.state.extra["grain_v"]
    res = Result(
        "grain_impact",
        f"{contact}, e = {restitution:g}",
        runtime=time.perf_counter() - clock,
    )
    ratio = -v[faller, 2] / v0[faller, 2]
    res.checks.append(
        Check(
            "grain-wall rebound ratio against e",
            abs(ratio - restitution) / restitution,
            REBOUND_TOL,
            detail=f"rebound ratio {ratio:.5f}, e = {restitution:g}",
        )
    )
    p1 = (m[pair, None] * v[pair]).sum(axis=0)
    scale = float(np.abs(m[pair, None] * v0[pair]).max())
    res.checks.append(
        Check(
            "grain-grain head-on: momentum change / |m v|",
            float(np.abs(p1 - p0).max()) / scale,
            ROUND_OFF,
            detail=f"p before {p0.tolist()}, after {p1.tolist()} kg m/s",
        )
    )
    rel = (v[pair[1], 0] - v[pair[0], 0]) / (v0[pair[0], 0] - v0[pair[1], 0])
    res.checks.append(
        Check(
            "grain-grain head-on: rebound ratio against e",
            abs(rel - restitution) / restitution,
            REBOUND_TOL,
            detail=f"relative speed ratio {rel:.5f}",
        )
    )
    return res


# ---------------------------------------------------------------------------- coupling

GRAIN_GRAVITY = np.array([0.0, 0.0, -9.81])


def run_periodic_momentum(integrator: str = "predictor_corrector") -> Result:
    """grains/periodic.yaml with gravity on the grains only: |P(t) - t W| over the
    run, relative to t W (W the grains' weight), to round-off."""
    case = load("grains", "periodic", [f"numerics.integrator={integrator}"])
    clock = time.perf_counter()
    run = Runner(case)
    run.sim.module("grains").gravity = GRAIN_GRAVITY
    ex = run.state.extra
    weight = float(ex["grain_mass"].sum()) * GRAIN_GRAVITY
    worst = 0.0
    times = np.linspace(0.0, case.time.end, 11)[1:]
    slip = []
    for t in times:
        run.run_to(float(t))
        fluid = run.state.fluid
        ex = run.state.extra
        total = (fluid["mass"][:, None] * fluid["v"]).sum(axis=0)
        total = total + (ex["grain_mass"][:, None] * ex["grain_v"]).sum(axis=0)
        expected = run.state.time * weight
        worst = max(worst, float(np.abs(total - expected).max()) / float(np.abs(expected).max()))
        slip.append(float(-ex["grain_v"][:, 2].mean()))
    res = Result("grain_periodic_momentum", integrator, runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "|P - t W| / |t W|, worst over the run",
            worst,
            ROUND_OFF,
            detail=f"grains' mean settling speed at the end {slip[-1]:.4g} m/s",
        )
    )
    res.series["slip"] = (times, np.array(slip))
    return res


# ---------------------------------------------------------------------------- packed bed

CREEP_TOL = 1e-3  # [diameters per second]
BED_REST = 0.6  # [s] the bed is at rest from here on (from 0.35 s: fastest grain 4.5e-7 m/s)


def run_packed_bed() -> Result:
    """grains/bed.yaml: the fastest creep of a grain between t = ``BED_REST`` and the
    end, |x(end) - x(BED_REST)| / (end - BED_REST), in diameters per second."""
    case = load("grains", "bed")
    clock = time.perf_counter()
    run = Runner(case)
    d = next(b for b in case.bodies if b.role == "grains").diameter
    run.run_to(BED_REST)
    x0 = run.state.extra["grain_x"].copy()
    end = case.time.end
    run.run_to(end)
    ex = run.state.extra
    creep = np.linalg.norm(ex["grain_x"] - x0, axis=1).max() / (end - BED_REST) / d
    top = float(ex["grain_x"][:, 2].max())
    res = Result("grain_packed_bed", f"{len(x0)} grains", runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "fastest creep after settling [d/s]",
            float(creep),
            CREEP_TOL,
            detail=f"max speed at the end {np.linalg.norm(ex['grain_v'], axis=1).max():.3g}"
            f" m/s, bed top {top:.4g} m",
        )
    )
    return res
