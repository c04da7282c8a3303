"""Floating rigid bodies and moorings (issue 15, validations 3 to 5; VALIDATION.md
section 10): runners shared by tests/validation/floating, tests/validation/mooring and
``scripts/validate.py``, with the ``Check``/``Result`` shapes of validation_bench.

- ``run_draft`` (floating/box.yaml): a box of density 500 placed at its equilibrium
  draft d = (rho_b / rho_w) D; the mean draft over t > ``DRAFT_SETTLE`` (the still-water
  level of a gauge away from the box, less the box's bottom) within 2 % of d.
- ``run_heave`` (floating/heave.yaml): a box released 20 % of d above equilibrium,
  heave only (x and rotation held); the period (twice the mean time between the
  first ``HEAVE_EXTREMA`` extrema of its height) at least T0 = 2 pi sqrt(d / g) and
  within 30 % of it (added mass makes it longer; no reference gives it).
- ``run_rise_sink`` (floating/sink.yaml): a light box released under water rises to
  the surface and floats there (its centre within D / 2 of the still-water level); a
  dense one sinks to the floor and stays: no particle of it below the floor's surface,
  and at rest over the last ``REST_WINDOW`` (its mean speed there below 0.01 m/s, its
  centre's height within ``REST_RANGE`` spacings).
- ``run_hanging`` (mooring/hanging.yaml): a box in air on a tendon bounces with the
  period 2 pi sqrt(m L / EA) within 2 %.
- ``run_tethered`` (mooring/tethered.yaml): a buoyant box held under water by a taut
  tendon: its fairlead tension at rest, the mean over t > ``TETHER_SETTLE``, within 2 %
  of buoyancy minus weight.

Tolerances are the issue's; they are never tuned to the results.
"""

from __future__ import annotations

import math
import time

import numpy as np
from validation_bench import Check, Result, Runner, load

DRAFT_TOL = 0.02
DRAFT_SETTLE = 0.5  # [s] the start of the window the draft is averaged over
HEAVE_MAX = 0.30  # |T - T0| / T0
HEAVE_EXTREMA = 3
PERIOD_TOL = 0.02
TENSION_TOL = 0.02
TETHER_SETTLE = 1.0  # [s]
SAMPLE = 0.005  # [s]
# the dense box at rest over the run's last REST_WINDOW [s]: its mean speed there below
# 0.01 m/s and its centre within REST_RANGE spacings of one height (the issue says only
# "stays"; both bounds are this check's)
REST_WINDOW = 0.5
REST_RANGE = 0.25


def _overrides(spacing: float | None) -> list[str]:
    return [] if spacing is None else [f"particles.spacing={spacing}"]


def _sample(run: Runner, end: float, probes: dict[str, int | tuple[int, ...]]):
    """Times and the probe columns named in ``probes`` (probe name -> column) every
    ``SAMPLE`` seconds to ``end``."""
    times = np.arange(1, round(end / SAMPLE) + 1) * SAMPLE
    series = {name: [] for name in probes}
    for t in times:
        run.run_to(float(t))
        for name, column in probes.items():
            series[name].append(run.probe(name.split(":")[0])[column])
    return times, {name: np.array(v) for name, v in series.items()}


def _box(case, name: str):
    return next(b for b in case.bodies if b.name == name)


def _column(run: Runner, probe: str, column: str) -> int:
    from sphcli.io.probes import probe_columns

    return probe_columns(run.probes[probe], run.ctx).index(column)


def _resolution(case) -> str:
    dx = case.particles.spacing
    return f"dx = {dx:g} m"


def run_draft(spacing: float | None = None) -> Result:
    """Validation 3, the draft (module docstring)."""
    case = load("floating", "box", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    box = _box(case, "box")
    height = box.shape.max[1] - box.shape.min[1]
    rho_w = case.materials["water"].density
    draft_ref = box.density / rho_w * height
    y = _column(run, "box", "position_y")
    angle = _column(run, "box", "angle")
    times, s = _sample(run, case.time.end, {"box": y, "box:angle": angle, "level": 0})
    settled = times > DRAFT_SETTLE
    draft = s["level"] - (s["box"] - 0.5 * height)
    mean = float(draft[settled].mean())
    res = Result("floating box draft", _resolution(case), runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "draft, mean over the settled window",
            abs(mean - draft_ref) / draft_ref,
            DRAFT_TOL,
            detail=f"d = {mean:.5g} m (scatter {draft[settled].std():.2g} m) against"
            f" (rho_b / rho_w) D = {draft_ref:.5g} m",
        )
    )
    res.info["largest tilt"] = f"{np.abs(s['box:angle']).max():.2g} rad"
    res.series["draft"] = (times, draft, draft_ref)
    return res


def _extrema(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times of the local extrema of ``y`` (parabola through each sample that is one and
    its neighbours)."""
    out = []
    for i in range(1, len(y) - 1):
        a, b, c = y[i - 1], y[i], y[i + 1]
        if (b - a) * (c - b) < 0.0:
            curv = a - 2.0 * b + c
            shift = 0.5 * (a - c) / curv if curv != 0.0 else 0.0
            out.append(t[i] + shift * (t[i + 1] - t[i]))
    return np.array(out)


def run_heave(spacing: float | None = None) -> Result:
    """Validation 3, the heave period (module docstring)."""
    case = load("floating", "heave", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    box = _box(case, "box")
    height = box.shape.max[1] - box.shape.min[1]
    g = abs(case.gravity[1])
    draft = box.density / case.materials["water"].density * height
    period0 = 2.0 * math.pi * math.sqrt(draft / g)
    times, s = _sample(run, case.time.end, {"box": _column(run, "box", "position_y")})
    extrema = _extrema(times, s["box"])[:HEAVE_EXTREMA]
    period = 2.0 * float(np.mean(np.diff(extrema))) if len(extrema) >= 2 else math.nan
    res = Result("floating box heave", _resolution(case), runtime=time.perf_counter() - clock)
    ratio = period / period0
    detail = f"T = {period:.4g} s, T0 = 2 pi sqrt(d / g) = {period0:.4g} s (T / T0 = {ratio:.3f})"
    res.checks.append(
        Check("heave period below T0", max(0.0, (period0 - period) / period0), 0.0, detail=detail)
    )
    res.checks.append(
        Check("heave period against T0", abs(period - period0) / period0, HEAVE_MAX, detail=detail)
    )
    res.info["extrema"] = ", ".join(f"{e:.3f}" for e in extrema)
    res.series["heave"] = (times, s["box"], extrema, period0)
    return res


def run_rise_sink(spacing: float | None = None) -> Result:
    """Validation 4 (module docstring)."""
    case = load("floating", "sink", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    light = _box(case, "light")
    size = light.shape.max[1] - light.shape.min[1]
    y = _column(run, "light", "position_y")
    times, s = _sample(
        run,
        case.time.end,
        {"light": y, "dense": y, "level": 0, "dense:speed": _column(run, "dense", "velocity_y")},
    )
    res = Result("rising and sinking boxes", _resolution(case), runtime=time.perf_counter() - clock)
    start = 0.5 * (light.shape.min[1] + light.shape.max[1])
    level = float(s["level"][-1])
    res.checks.append(
        Check(
            "light box floats at the surface",
            abs(float(s["light"][-1]) - level) / (0.5 * size),
            1.0,
            detail=f"centre {s['light'][-1]:.4g} m (from {start:.3g} m), still-water level"
            f" {level:.4g} m",
        )
    )
    wall = run.state.wall
    dense_id = run.ctx.body_ids["dense"]
    lowest = float(wall["x"][wall["body"] == dense_id][:, 1].min())
    res.checks.append(
        Check(
            "dense box through the floor",
            max(0.0, -lowest),
            0.0,
            "m",
            detail=f"its lowest particle at y = {lowest:.3g} m (the floor's surface at 0),"
            f" centre {s['dense'][-1]:.4g} m",
        )
    )
    # at rest: measured over a window, since a box resting on a floor of particles
    # jitters (up to 0.07 m/s, 0.7 mm at dx = 0.02), so one sample of its speed is noise
    window = times > times[-1] - REST_WINDOW
    centre = s["dense"][window]
    drift = abs(float(centre[-1] - centre[0])) / REST_WINDOW
    jitter = float(np.sqrt(np.mean(s["dense:speed"][window] ** 2)))
    res.checks.append(
        Check(
            f"dense box at rest on the floor: its mean speed over the last {REST_WINDOW:g} s",
            drift,
            0.01,
            "m/s",
            detail=f"rms vertical speed {jitter:.3g} m/s in the window",
        )
    )
    spread = float(centre.max() - centre.min())
    res.checks.append(
        Check(
            f"dense box stays: the range of its centre's height over the last {REST_WINDOW:g} s",
            spread / case.particles.spacing,
            REST_RANGE,
            "dx",
            detail=f"{spread:.3g} m",
        )
    )
    res.series["boxes"] = (times, s["light"], s["dense"], s["level"])
    return res


def run_hanging(spacing: float | None = None) -> Result:
    """Validation 5, the tendon in air (module docstring)."""
    case = load("mooring", "hanging", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    rig = run.sim.module("rigid")
    line = case.moorings[0]
    mass = rig.bodies[0].mass * (line.width or 1.0)
    stiffness = line.youngs_modulus * math.pi * line.diameter**2 / 4.0 / line.length
    period_ref = 2.0 * math.pi * math.sqrt(mass / stiffness)
    times, s = _sample(run, case.time.end, {"box": _column(run, "box", "position_y")})
    extrema = _extrema(times, s["box"])
    period = 2.0 * float(np.mean(np.diff(extrema))) if len(extrema) >= 2 else math.nan
    res = Result("hanging tendon", _resolution(case), runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "bounce period",
            abs(period - period_ref) / period_ref,
            PERIOD_TOL,
            detail=f"T = {period:.5g} s against 2 pi sqrt(m L / EA) = {period_ref:.5g} s",
        )
    )
    res.series["bounce"] = (times, s["box"], extrema, period_ref)
    return res


def run_tethered(spacing: float | None = None) -> Result:
    """Validation 5, the tendon under water (module docstring)."""
    case = load("mooring", "tethered", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    box = _box(case, "box")
    line = case.moorings[0]
    rho_w = case.materials["water"].density
    g = abs(case.gravity[1])
    size = np.subtract(box.shape.max, box.shape.min)
    expected = (rho_w - box.density) * g * float(np.prod(size)) * (line.width or 1.0)
    rope = (line.mass_per_length - rho_w * math.pi * line.diameter**2 / 4.0) * g * line.length
    times, s = _sample(run, case.time.end, {"tendon": 0})
    settled = times > TETHER_SETTLE
    tension = float(s["tendon"][settled].mean())
    res = Result("tethered box", _resolution(case), runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "fairlead tension at rest",
            abs(tension - expected) / expected,
            TENSION_TOL,
            detail=f"T = {tension:.5g} N (scatter {s['tendon'][settled].std():.2g} N) against"
            f" buoyancy - weight = {expected:.5g} N (the rope's own wet weight, {rope:.2g} N,"
            " is left in the tolerance)",
        )
    )
    res.series["tension"] = (times, s["tendon"], expected)
    return res


COLLISION_RESTITUTION_TOL = 0.02  # |e - 1|: the wall-force contact has no dashpot
COLLISION_MOMENTUM_TOL = 1e-12  # |sum m u| / (m |u0|)


def run_collision(spacing: float | None = None) -> Result:
    """Two boxes colliding head-on in empty space (floating/collision.yaml): the total
    momentum stays zero to round-off, the outer particle layers of the two (half a
    spacing under each surface) never come nearer than half a spacing (the surfaces
    overlap by less than half a spacing), and the boxes part with their speeds: the
    contact is a conservative repulsion, restitution 1 within 2 %."""
    from sphcli.physics.rigid import VELOCITY

    case = load("floating", "collision", _overrides(spacing))
    clock = time.perf_counter()
    run = Runner(case)
    sim = run.sim
    bodies = sim.module("rigid").bodies
    wall = sim.state.wall
    left, right = (wall["body"] == run.ctx.body_ids[name] for name in ("left", "right"))
    dx = case.particles.spacing
    speed0 = abs(case.bodies[0].initial.velocity[0])
    momentum0 = bodies[0].mass * speed0
    gaps, drift = [], 0.0
    while sim.state.time < case.time.end - 1e-12:
        sim.step()
        gaps.append(float(wall["x"][right][:, 0].min() - wall["x"][left][:, 0].max()))
        rows = sim.state.extra["rigid"]
        total = sum(b.mass * r[VELOCITY] for b, r in zip(bodies, rows, strict=True))
        drift = max(drift, float(np.linalg.norm(total)))
    rows = sim.state.extra["rigid"]
    speeds = [float(r[VELOCITY][0]) for r in rows]
    res = Result("colliding rigid boxes", _resolution(case), runtime=time.perf_counter() - clock)
    res.checks.append(
        Check(
            "total momentum (largest over the run)",
            drift / momentum0,
            COLLISION_MOMENTUM_TOL,
            detail=f"|sum m u| <= {drift:.3g} kg m/s against m |u0| = {momentum0:g}",
        )
    )
    closest = min(gaps)
    res.checks.append(
        Check(
            "surfaces overlap (in spacings)",
            max(0.0, (dx - closest) / dx),
            0.5,
            detail=f"the outer layers came within {closest:.4g} m ({closest / dx:.3f} dx);"
            " the surfaces touch at 1 dx",
        )
    )
    restitution = (speeds[1] - speeds[0]) / (2.0 * speed0)
    res.checks.append(
        Check(
            "restitution (parting speed over closing speed)",
            abs(restitution - 1.0),
            COLLISION_RESTITUTION_TOL,
            detail=f"e = {restitution:.4f}; final u = {speeds[0]:.4g}, {speeds[1]:.4g} m/s",
        )
    )
    return res
