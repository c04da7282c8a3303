"""Benchmark runners shared by the validation tests and ``scripts/validate.py``.

Each ``run_*`` function loads the benchmark's case (``<folder>/<name>.yaml``) with
overrides for the resolution, runs it in-process (no run directory is written), samples
the case's probes at the times it needs with ``sphcli.io.probes.evaluate_probe``, and
returns a ``Result``: one ``Check`` per asserted quantity (measured error, tolerance,
pass/fail, a message with the numbers), the series for plots, and the runtime.
The tests assert ``check.passed`` with ``check.message``; the script tabulates and plots.
Tolerances are those of the validation issue; they are never tuned to the results.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from analytic import (
    SPHERIC2_HEIGHTS,
    SPHERIC2_P1_MAX_10MS,
    SPHERIC2_SUMMARY,
    SPHERIC2_WINDOW,
    couette,
    martin_moyce,
    poiseuille,
    taylor_green_rate,
    taylor_green_umax,
)
from scipy.spatial import cKDTree

from sphcli.case import case_from_dict, load_case
from sphcli.io.probes import evaluate_probe, snapshot_from_state
from sphcli.physics.timestep import max_norms
from sphcli.setup import build_config, build_simulation, probe_context

HERE = Path(__file__).resolve().parent


@dataclass
class Check:
    """One asserted quantity: ``measured`` error against ``tolerance`` (both >= 0)."""

    name: str
    measured: float
    tolerance: float
    unit: str = ""
    detail: str = ""

    @property
    def passed(self) -> bool:
        return bool(np.isfinite(self.measured) and self.measured <= self.tolerance)

    @property
    def message(self) -> str:
        verdict = "ok" if self.passed else "FAIL"
        text = f"{self.name}: {self.measured:.4g}{self.unit} vs tolerance {self.tolerance:.4g}"
        text += f"{self.unit} [{verdict}]"
        return text + (f"; {self.detail}" if self.detail else "")


@dataclass
class Result:
    """What one benchmark run measured."""

    benchmark: str
    resolution: str
    checks: list[Check] = field(default_factory=list)
    series: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)
    runtime: float = 0.0

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    def summary(self) -> str:
        lines = [f"{self.benchmark} [{self.resolution}] ({self.runtime:.1f} s)"]
        lines += ["  " + c.message for c in self.checks]
        lines += [f"  {k} = {v}" for k, v in self.info.items()]
        return "\n".join(lines)


def case_path(folder: str, name: str) -> Path:
    return HERE / folder / f"{name}.yaml"


def load(folder: str, name: str, overrides=()):
    return load_case(case_path(folder, name), overrides=list(overrides))


class Runner:
    """A simulation of a case plus its probe context; samples probes on the live state."""

    def __init__(self, case):
        self.case = case
        self.sim = build_simulation(case)
        self.ctx = probe_context(case, build_config(case))
        self.probes = {p.name: p for p in case.probes}
        self.mass0 = float(self.sim.state.fluid["mass"].sum())
        self.count0 = len(self.sim.state.fluid["mass"])

    @property
    def state(self):
        return self.sim.state

    def run_to(self, t: float) -> None:
        self.sim.run(t)

    def probe(self, name: str) -> list[float]:
        snap = snapshot_from_state(self.sim.state)
        return evaluate_probe(self.probes[name], snap, self.ctx, {})

    def probe_mean(self, prefix: str, column: int = 0) -> float:
        """Mean of one column over every probe whose name starts with ``prefix``."""
        snap = snapshot_from_state(self.sim.state)
        cache: dict = {}
        vals = [
            evaluate_probe(p, snap, self.ctx, cache)[column]
            for name, p in self.probes.items()
            if name.startswith(prefix)
        ]
        return float(np.mean(vals))


# ---------------------------------------------------------------------------- walls

WALL_GAP_TOL = 0.6  # [dx] the wall gap of issue 11 (validations 6 and 7)


def wall_gap(x: np.ndarray, dx: float, along: int, span, normal: int, surface: float, sign: float):
    """The wall gap in spacings: along a wall whose surface is ``normal`` coordinate =
    ``surface`` (the fluid on the ``sign`` side), the mean over columns dx wide of
    ``along`` in ``span`` of the distance from the surface to the nearest fluid
    particle's centre, minus dx / 2 (zero for a lattice that touches the wall)."""
    near = []
    for lo in np.arange(span[0], span[1] - 0.5 * dx, dx):
        col = (x[:, along] >= lo) & (x[:, along] < lo + dx)
        if col.any():
            near.append(np.min(sign * (x[col, normal] - surface)))
    return (float(np.mean(near)) - 0.5 * dx) / dx


CHANNEL_H, CHANNEL_U = 0.1, 1.0  # [m], [m/s]
CHANNEL_IN, CHANNEL_OUT = 0.05, 0.5  # inlet and outlet x [m]
CHANNEL_STEADY = (0.8, 1.2)  # [s] the window of the steady checks
#: samples over the steady window: every 0.0125 s, 1.25 layer periods (dx / u) at dx 0.01
#: and 2.5 at 0.005, so that the samples see the inlet's layers at four phases. Every
#: 0.05 s (5 periods) each sample saw the same phase, and whether a layer sat just
#: inside or just outside x = CHANNEL_IN decided the count: 452 or 459 of 450 for two
#: forms of the viscous term whose flows differ by nothing else
CHANNEL_SAMPLES = 33
CHANNEL_COUNT_TOL = 0.02
CHANNEL_SPEED_TOL = 0.03


def run_inlet_channel(spacing: float = 0.01, boundary: str = "mdbc") -> Result:
    """Issue 11, validation 6: a 2D channel 0.1 m high (no-slip walls of ``boundary``)
    fed over its height by an inlet at 1 m/s and drained by an outlet 0.45 m
    downstream. Over the steady window the particle count between inlet and outlet is
    within 2 % of the filled channel (0.45 x 0.1 / dx^2), the mean speed there within
    3 % of the inlet's, and the wall gap (``wall_gap``, both walls) at most 0.6 dx."""
    h, u = CHANNEL_H, CHANNEL_U
    data = {
        "name": "inlet_channel",
        "dimensions": 2,
        "domain": {"min": [0.0, -0.05], "max": [1.0, h + 0.05]},
        "particles": {"spacing": spacing},
        "materials": {
            "water": {"type": "fluid", "density": 1000.0, "viscosity": 1e-3, "sound_speed": 10 * u}
        },
        "bodies": [
            {
                "name": "channel",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0], "max": [1.0, h]},
                "open_faces": ["-x", "+x"],
                "boundary": {"method": boundary},
            }
        ],
        "inlets": [
            {
                "name": "feed",
                "material": "water",
                "shape": {"type": "box", "min": [CHANNEL_IN, 0.0], "max": [CHANNEL_IN, h]},
                "velocity": [u, 0.0],
            }
        ],
        "outlets": [
            {
                "name": "drain",
                "shape": {"type": "box", "min": [CHANNEL_OUT, 0.0], "max": [CHANNEL_OUT, h]},
            }
        ],
        "time": {"end": CHANNEL_STEADY[1]},
        "output": {"interval": 0.1},
    }
    clock = time.perf_counter()
    run = Runner(case_from_dict(data))
    full = (CHANNEL_OUT - CHANNEL_IN) * h / spacing**2
    inner = (CHANNEL_IN + 0.05, CHANNEL_OUT - 0.05)  # clear of the inlet and outlet
    counts, speeds, gaps = [], [], []
    for t in np.linspace(*CHANNEL_STEADY, CHANNEL_SAMPLES):
        run.run_to(float(t))
        x, v = run.state.fluid["x"], run.state.fluid["v"]
        counts.append(np.count_nonzero((x[:, 0] > CHANNEL_IN) & (x[:, 0] < CHANNEL_OUT)))
        between = (x[:, 0] > inner[0]) & (x[:, 0] < inner[1])
        mid = x[between]
        speeds.append(v[between, 0].mean())
        gaps.append(
            0.5
            * (
                wall_gap(mid, spacing, 0, inner, 1, 0.0, 1.0)
                + wall_gap(mid, spacing, 0, inner, 1, h, -1.0)
            )
        )
    res = Result(
        "inlet_channel", f"dx = {spacing:g}, {boundary} walls", runtime=time.perf_counter() - clock
    )
    count, speed, gap = float(np.mean(counts)), float(np.mean(speeds)), float(np.mean(gaps))
    window = f"mean over t in [{CHANNEL_STEADY[0]:g}, {CHANNEL_STEADY[1]:g}]"
    res.checks += [
        Check(
            "particle count between inlet and outlet",
            abs(count / full - 1.0),
            CHANNEL_COUNT_TOL,
            detail=f"{count:.1f} against the filled channel's {full:.0f} ({window})",
        ),
        Check(
            "mean speed between inlet and outlet",
            abs(speed / u - 1.0),
            CHANNEL_SPEED_TOL,
            detail=f"{speed:.4f} m/s against the inlet's {u:g} m/s ({window})",
        ),
        Check("wall gap", abs(gap), WALL_GAP_TOL, unit=" dx", detail=f"{gap:+.3f} dx ({window})"),
    ]
    return res


# ---------------------------------------------------------------------------- rotating drum
DRUM_OMEGA_TOL = 0.03  # the fluid's L / I against omega (issue 4, validation 4)


def run_drum(spacing: float = 0.005, overrides=()) -> Result:
    """The rotating drum (rotating_drum/rotating_drum.yaml) spun up from rest: the
    fluid's angular velocity L / I = sum m (r x v) / sum m r^2 at the end within 3 % of
    the drum's, and no fluid particle's centre behind the drum's wall surface (r < R)
    at any 0.1 s sample; ``overrides`` as in ``load``."""
    case = load("rotating_drum", "rotating_drum", [f"particles.spacing={spacing}", *overrides])
    omega = case.bodies[1].motion.angular_velocity
    radius = case.bodies[0].shape.radius
    start = time.perf_counter()
    run = Runner(case)
    times = np.arange(0.1, case.time.end + 1e-9, 0.1)
    spin, reach, approach = [], [], []
    for t in times:
        run.run_to(float(t))
        fluid = run.state.fluid
        x, v, m = fluid["x"], fluid["v"], fluid["mass"]
        moment = np.sum(m * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]))
        spin.append(float(moment / np.sum(m * (x[:, 0] ** 2 + x[:, 1] ** 2))))
        reach.append(float(np.linalg.norm(x, axis=1).max()))
        approach.append(float(cKDTree(run.state.wall["x"]).query(x)[0].min()))
    label = ", ".join(overrides) or "the defaults"
    res = Result(
        "rotating_drum",
        f"R/dx={radius / spacing:g}, {label}",
        runtime=time.perf_counter() - start,
    )
    res.checks.append(
        Check(
            "angular velocity L / I at the end",
            abs(spin[-1] - omega) / omega,
            DRUM_OMEGA_TOL,
            detail=f"{spin[-1]:.4f} rad/s against {omega:.4f}",
        )
    )
    worst = max(reach)
    res.checks.append(
        Check(
            "fluid behind the wall surface (max r - R)",
            max(worst - radius, 0.0) / spacing,
            0.0,
            unit=" dx",
            detail=f"the outermost centre {(radius - worst) / spacing:+.3f} dx inside the"
            f" surface (- behind it), at t = {times[int(np.argmax(reach))]:.1f} s",
        )
    )
    res.series = {"t": times, "omega": np.array(spin), "drum": omega}
    res.info = {
        "particles that left the domain": run.state.counters["left_domain"],
        "closest approach of a fluid centre to a wall particle [dx]": (
            f"{min(approach) / spacing:.3f}"
        ),
    }
    return res


# ---------------------------------------------------------------------------- hydrostatic

HYDRO_TOL = 0.02  # |p - rho g d| / (rho g d) at each depth
HYDRO_SAMPLE = 0.02  # probe sampling interval [time units]
HYDRO_WINDOW = 1.0  # the settled window at the end of the run, over which p is averaged


def run_hydrostatic(
    dim: int = 2, spacing: float | None = None, boundary: str | None = None
) -> Result:
    """Hydrostatic tank: p at two depths within 2 % of rho0 g d after settling; mass
    conserved; no particle outside the tank; the wall gap at the floor (``wall_gap``)
    at most WALL_GAP_TOL. ``boundary``: the wall method, else the case's.

    "After settling" is the last ``HYDRO_WINDOW`` of the run (the case's ``time.end``),
    after the gravity ramp: the column still rings acoustically (period about
    4 H / c0 = 0.38), so the measured pressure is the mean of the probe over that window,
    sampled every ``HYDRO_SAMPLE``; the detail gives the scatter and the last sample.
    """
    name = f"hydrostatic_{dim}d"
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    if boundary is not None:
        overrides.append(f"numerics.boundary={boundary}")
    case = load("hydrostatic", name, overrides)
    end = case.time.end
    clock = time.perf_counter()
    run = Runner(case)
    fluid_box = next(b for b in case.bodies if b.role == "fluid").shape
    tank_body = next(b for b in case.bodies if b.role == "wall")
    tank = tank_body.shape
    H = fluid_box.max[-1]
    g = abs(case.gravity[-1])
    rho0 = case.materials["water"].density
    c0 = case.materials["water"].resolved_sound_speed()
    times = np.arange(1, round(end / HYDRO_SAMPLE) + 1) * HYDRO_SAMPLE
    p_mid, p_low, vmax = [], [], []
    for t in times:
        run.run_to(float(t))
        p_mid.append(run.probe("p_mid")[0])
        p_low.append(run.probe("p_low")[0])
        vmax.append(float(np.linalg.norm(run.state.fluid["v"], axis=1).max()))
    runtime = time.perf_counter() - clock
    settled = times > end - HYDRO_WINDOW + 1e-9
    res = Result(
        name,
        f"dx = {case.particles.spacing:g}, h = {case.particles.h / case.particles.spacing:g} dx,"
        f" {case.boundary_method(tank_body)} walls",
        runtime=runtime,
    )
    res.info["settled window"] = f"t in ({end - HYDRO_WINDOW:g}, {end:g}], {settled.sum()} samples"
    for label, series in (("p_mid", np.array(p_mid)), ("p_low", np.array(p_low))):
        z = run.probes[label].position[-1]
        ref = rho0 * g * (H - z)
        mean = float(series[settled].mean())
        res.checks.append(
            Check(
                f"{label} (depth {H - z:.3g}), mean over the settled window",
                abs(mean - ref) / ref,
                HYDRO_TOL,
                detail=f"p = {mean:.5g} Pa (scatter {series[settled].std():.3g} Pa, "
                f"last {series[-1]:.5g} Pa), rho0 g d = {ref:.5g} Pa",
            )
        )
        res.series[label] = (times, series, ref)
    res.series["window"] = (end - HYDRO_WINDOW, end)
    fluid = run.state.fluid
    mass = float(fluid["mass"].sum())
    res.checks.append(
        Check(
            "mass change",
            abs(mass - run.mass0) / run.mass0,
            1e-12,
            detail=f"{run.count0} -> {len(fluid['mass'])} particles, "
            f"left domain {run.state.counters.get('left_domain', 0)}",
        )
    )
    x = fluid["x"]
    lo, hi = np.asarray(tank.min), np.asarray(tank.max)
    outside = int(np.count_nonzero(np.any((x < lo) | (x > hi), axis=1)))
    res.checks.append(Check("particles outside the tank", float(outside), 0.0))
    dx = case.particles.spacing
    inner = np.all((x[:, :-1] > lo[:-1] + 0.1) & (x[:, :-1] < hi[:-1] - 0.1), axis=1)
    gap = wall_gap(x[inner], dx, 0, (lo[0] + 0.1, hi[0] - 0.1), dim - 1, lo[-1], 1.0)
    res.checks.append(
        Check(
            "wall gap at the floor",
            abs(gap),
            WALL_GAP_TOL,
            unit=" dx",
            detail=f"{gap:+.3f} dx (signed: negative is nearer than dx / 2)",
        )
    )
    res.info["max |v| / sqrt(g H) at end"] = f"{vmax[-1] / math.sqrt(g * H):.3g}"
    res.info["rho range at end"] = f"{fluid['rho'].min():.2f} .. {fluid['rho'].max():.2f}"
    res.info["c0"] = c0
    res.series["vmax"] = (times, np.array(vmax))
    return res


# ---------------------------------------------------------------------------- Morris flows

MORRIS_TIMES = (0.0225, 0.045, 0.1125, 0.5)
MORRIS_VMAX = 2.5e-5
MORRIS_TOL = 0.02  # |u_sim - u_exact| / v_max


def _run_channel(kind: str, n: int, times=MORRIS_TIMES) -> Result:
    L = 1.0e-3
    spacing = L / n
    case = load(kind, kind, [f"particles.spacing={spacing}", f"time.end={max(times)}"])
    exact = poiseuille if kind == "poiseuille" else couette
    clock = time.perf_counter()
    run = Runner(case)
    sample_t = sorted(set(np.linspace(0.0, max(times), 41)[1:]) | set(times))
    rows = []
    for t in sample_t:
        run.run_to(t)
        rows.append((t, run.probe_mean("centre_"), run.probe_mean("quarter_")))
    runtime = time.perf_counter() - clock
    res = Result(kind, f"{n} particles across the gap", runtime=runtime)
    data = np.array(rows)
    for t in times:
        row = data[np.argmin(np.abs(data[:, 0] - t))]
        for col, y, label in ((1, L / 2, "L/2"), (2, L / 4, "L/4")):
            ref = float(exact(y, t))
            err = abs(row[col] - ref) / MORRIS_VMAX
            res.checks.append(
                Check(
                    f"u({label}) at t = {t:g}",
                    err,
                    MORRIS_TOL,
                    unit="",
                    detail=f"u = {row[col]:.4e}, exact {ref:.4e} m/s (error / v_max)",
                )
            )
    res.series["t"] = data[:, 0]
    res.series["centre"] = data[:, 1]
    res.series["quarter"] = data[:, 2]
    fluid = run.state.fluid
    y = fluid["x"][:, 1]
    u = fluid["v"][:, 0]
    res.series["profile"] = (y, u, max(times))
    res.info["rho range at end"] = f"{fluid['rho'].min():.2f} .. {fluid['rho'].max():.2f}"
    res.info["max |v_y| / v_max"] = f"{np.abs(fluid['v'][:, 1]).max() / MORRIS_VMAX:.3g}"
    res.info["steps"] = run.state.step
    return res


def run_poiseuille(n: int = 20, times=MORRIS_TIMES) -> Result:
    """Start-up Poiseuille flow (Morris et al. 1997) at ``n`` particles across the gap."""
    return _run_channel("poiseuille", n, times)


def run_couette(n: int = 20, times=MORRIS_TIMES) -> Result:
    """Start-up Couette flow (Morris et al. 1997) at ``n`` particles across the gap."""
    return _run_channel("couette", n, times)


# ---------------------------------------------------------------------------- Taylor-Green

TG_RATE_TOL = 0.05


def run_taylor_green(nx: int = 50, end: float = 1.0, overrides=()) -> Result:
    """Taylor-Green vortex, Re = 100: E_k decay rate from a log-linear fit over (0, end];
    ``overrides`` (``key.path=value``) are for studies, the tests use the case as it is."""
    case = load(
        "taylor_green",
        "taylor_green",
        [f"particles.spacing={1.0 / nx}", f"time.end={end}", *overrides],
    )
    nu = case.materials["fluid"].viscosity / case.materials["fluid"].density
    clock = time.perf_counter()
    run = Runner(case)
    ts, ek, umax = [], [], []

    def sample():
        f = run.state.fluid
        v2 = np.einsum("ij,ij->i", f["v"], f["v"])
        ts.append(run.state.time)
        ek.append(0.5 * float(np.dot(f["mass"], v2)))
        umax.append(float(np.sqrt(v2.max())))

    sample()
    for t in np.linspace(0.0, end, int(round(end / 0.02)) + 1)[1:]:
        run.run_to(float(t))
        sample()
    runtime = time.perf_counter() - clock
    ts, ek, umax = np.array(ts), np.array(ek), np.array(umax)
    fit = ts > 0.0
    slope, _ = np.polyfit(ts[fit], np.log(ek[fit] / ek[0]), 1)
    rate = -slope
    exact = taylor_green_rate(nu)
    res = Result("taylor_green", f"nx = {nx}, t <= {end:g}", runtime=runtime)
    res.checks.append(
        Check(
            f"E_k decay rate (fit over 0 < t <= {end:g})",
            abs(rate - exact) / exact,
            TG_RATE_TOL,
            detail=f"rate {rate:.4f} 1/s, exact 16 pi^2 nu = {exact:.4f} 1/s",
        )
    )
    amp_err = np.abs(umax / umax[0] - taylor_green_umax(ts, nu=nu))[1:] / taylor_green_umax(
        ts[1:], nu=nu
    )
    res.info["u_max amplitude error at t_end"] = f"{amp_err[-1]:.3%}"
    res.info["u_max amplitude error, max over t"] = f"{amp_err.max():.3%}"
    res.info["E_k/E_k0 at t_end"] = f"{ek[-1] / ek[0]:.4f} (exact {math.exp(-exact * end):.4f})"
    res.series = {"t": ts, "ek": ek / ek[0], "umax": umax / umax[0], "rate": rate, "nu": nu}
    return res


# ---------------------------------------------------------------------------- dam break

DAM_TOL = 0.05
DAM_MAX_SHIFT = 0.25
DAM_WINDOW = (0.8, 3.0)


def run_dam_break(a_over_dx: int = 25) -> Result:
    """Martin & Moyce surge front; front = max x of the fluid + dx/2 (the outer edge of the
    front particle's volume); one time-origin shift s in [0, 0.25] of T allowed,
    comparing Z_sim(T - s) with Z_exp(T)."""
    case0 = load("dam_break", "dam_break_2d")
    a = next(b for b in case0.bodies if b.role == "fluid").shape.max[0]
    dx = a / a_over_dx
    case = load("dam_break", "dam_break_2d", [f"particles.spacing={dx}"])
    g = abs(case.gravity[1])
    tscale = math.sqrt(2.0 * g / a)
    clock = time.perf_counter()
    run = Runner(case)
    ts, front = [0.0], [run.probe("front")[1] + 0.5 * dx]
    tank = next(b for b in case.bodies if b.role == "wall").shape
    crossed = 0  # fluid particles found behind the tank's floor or side walls
    end = case.time.end
    for t in np.arange(0.002, end + 1e-9, 0.002):
        run.run_to(float(t))
        ts.append(float(t))
        front.append(run.probe("front")[1] + 0.5 * dx)
        x = run.state.fluid["x"]
        behind = (x[:, 0] < tank.min[0]) | (x[:, 0] > tank.max[0]) | (x[:, 1] < tank.min[1])
        crossed = max(crossed, int(behind.sum()))
    runtime = time.perf_counter() - clock
    T = np.array(ts) * tscale
    Z = np.array(front) / a
    exp = martin_moyce(*DAM_WINDOW)
    shifts = np.linspace(0.0, DAM_MAX_SHIFT, 251)
    errs = [np.max(np.abs(np.interp(exp[:, 0] - s, T, Z) - exp[:, 1]) / exp[:, 1]) for s in shifts]
    best = int(np.argmin(errs))
    err0 = errs[0]
    res = Result("dam_break", f"a/dx = {a_over_dx} (a = {a:g} m)", runtime=runtime)
    zs = np.interp(exp[:, 0] - shifts[best], T, Z)
    worst = int(np.argmax(np.abs(zs - exp[:, 1]) / exp[:, 1]))
    res.checks.append(
        Check(
            f"front Z, max rel. error over {DAM_WINDOW[0]} <= T <= {DAM_WINDOW[1]}",
            errs[best],
            DAM_TOL,
            detail=f"best shift s = {shifts[best]:.3f} (Z_sim(T - s)); without shift "
            f"{err0:.3%}; worst at T = {exp[worst, 0]}: Z_sim {zs[worst]:.3f} vs "
            f"{exp[worst, 1]:.3f}",
        )
    )
    lost = run.state.counters.get("left_domain", 0)
    res.checks.append(
        Check(
            "fluid particles behind a wall or out of the domain",
            float(crossed + lost),
            0.0,
            detail=f"max {crossed} behind the tank walls at a sample time, {lost} left",
        )
    )
    res.info["best shift"] = f"{shifts[best]:.3f}"
    res.info["error without shift"] = f"{err0:.3%}"
    res.info["left domain"] = run.state.counters.get("left_domain", 0)
    res.series = {"T": T, "Z": Z, "shift": shifts[best], "exp": martin_moyce()}
    return res


# ---------------------------------------------------------------------------- SPHERIC 2


def run_spheric2(spacing: float = 0.04, end: float = 2.1) -> Result:
    """SPHERIC test 2 against the MARIN experiment (VALIDATION.md section 2), at the
    default scheme.

    Issue 11's validation 5: H2 and H4 at t = 0.5, 1 and 2 s within 15 % (means over
    +-``SPHERIC2_WINDOW``, as the experiment's ``SPHERIC2_HEIGHTS``), and the rise of P1
    (first P > 500 Pa) within 0.03 s of 0.393 s. Also compared, with the [JUDG]
    tolerances of VALIDATION.md: the arrival times of H1-H3 (first H > 1 cm, 0.05 s) and
    of P3 (0.05 s), the maxima of H1-H3 within the run (15 %) and the P1 maximum of a
    10 ms moving average (30 %); and that no fluid leaves the tank (the domain reaches
    0.3 m above its rim). ``info`` gives the largest fluid speed of the 5 ms samples: the
    flow's own is about 5 m/s, a blow-up shows as tens of m/s.
    """
    case = load("spheric2", "spheric2", [f"particles.spacing={spacing}", f"time.end={end}"])
    clock = time.perf_counter()
    run = Runner(case)
    names = ["H1", "H2", "H3", "H4", "P1", "P3"]
    rows = []
    t = 0.0
    dt_s = 0.005
    fastest = (0.0, 0.0)  # the largest fluid speed [m/s] and when
    while t < end - 1e-12:
        t = min(t + dt_s, end)
        run.run_to(t)
        snap = snapshot_from_state(run.state)
        cache: dict = {}
        rows.append([t] + [evaluate_probe(run.probes[n], snap, run.ctx, cache)[0] for n in names])
        speed, _, _ = max_norms(run.state.fluid["v"], run.state.fluid["acc"])
        fastest = max(fastest, (float(speed), t))
    runtime = time.perf_counter() - clock
    data = np.array(rows)
    ts = data[:, 0]
    sig = {n: np.nan_to_num(data[:, i + 1], nan=0.0) for i, n in enumerate(names)}
    res = Result("spheric2", f"dx = {spacing:g}, t <= {end:g}", runtime=runtime)

    def arrival(values, threshold):
        above = np.flatnonzero(values > threshold)
        return float(ts[above[0]]) if above.size else math.inf

    for n in ("H3", "H2", "H1"):
        t_ref, h_ref, t_max = SPHERIC2_SUMMARY[n]
        t_sim = arrival(sig[n], 0.01)
        res.checks.append(
            Check(f"{n} arrival", abs(t_sim - t_ref), 0.05, " s", f"{t_sim:.3f} vs {t_ref} s")
        )
        if t_max <= end:
            h_sim = float(sig[n].max())
            res.checks.append(
                Check(
                    f"{n} maximum",
                    abs(h_sim - h_ref) / h_ref,
                    0.15,
                    detail=f"{h_sim:.3f} m at {ts[np.argmax(sig[n])]:.2f} s vs {h_ref} m "
                    f"at {t_max} s",
                )
            )
    for n, tol in (("P1", 0.03), ("P3", 0.05)):
        t_ref = SPHERIC2_SUMMARY[n][0]
        t_sim = arrival(sig[n], 500.0)
        res.checks.append(
            Check(f"{n} arrival", abs(t_sim - t_ref), tol, " s", f"{t_sim:.3f} vs {t_ref} s")
        )
    k = max(1, int(round(0.01 / dt_s)))
    p1_avg = np.convolve(sig["P1"], np.ones(k) / k, mode="same")
    res.checks.append(
        Check(
            "P1 maximum (10 ms average)",
            abs(p1_avg.max() - SPHERIC2_P1_MAX_10MS) / SPHERIC2_P1_MAX_10MS,
            0.30,
            detail=f"{p1_avg.max():.0f} Pa at {ts[np.argmax(p1_avg)]:.3f} s vs "
            f"{SPHERIC2_P1_MAX_10MS:.0f} Pa",
        )
    )
    for n, heights in SPHERIC2_HEIGHTS.items():
        for t_ref, h_ref in heights.items():
            if t_ref + SPHERIC2_WINDOW <= end:
                near = np.abs(ts - t_ref) <= SPHERIC2_WINDOW + 1e-9
                h_sim = float(sig[n][near].mean())
                res.checks.append(
                    Check(
                        f"{n} at t = {t_ref:g} s",
                        abs(h_sim - h_ref) / h_ref,
                        0.15,
                        detail=f"{h_sim:.3f} vs {h_ref} m",
                    )
                )
    lost = run.state.counters["left_domain"]
    res.checks.append(
        Check("fluid particles that left the tank", lost, 0, detail=f"{lost} of {run.count0}")
    )
    res.series = {"t": ts, **sig}
    res.info["particles"] = f"{run.count0} fluid, {len(run.state.wall['x'])} wall"
    res.info["largest fluid speed"] = f"{fastest[0]:.2f} m/s at {fastest[1]:.3f} s"
    return res


# ---------------------------------------------------------------------------- conservation

MOMENTUM_TOL = 1e-12


def run_conservation(integrator: str = "symplectic", steps: int = 100, seed: int = 1) -> Result:
    """Periodic box, random velocities (0.1 c_s), no walls: total momentum change after
    ``steps`` steps relative to sum |m v|, and the exact total mass."""
    case = load("conservation", "periodic_box", [f"numerics.integrator={integrator}"])
    run = Runner(case)
    sim = run.sim
    f = sim.state.fluid
    rng = np.random.default_rng(seed)
    c = case.materials["fluid"].resolved_sound_speed()
    f["v"][:] = 0.1 * c * rng.standard_normal(f["v"].shape)
    # the start state had v = 0: recompute the rates, and a dt safe for the new speeds
    sim.evaluate_rates(sim.state.time)
    vmax = float(np.linalg.norm(f["v"], axis=1).max())
    sim.state.dt = case.time.cfl * case.particles.h / (c + vmax)
    m = f["mass"]
    p0 = m @ f["v"]
    scale = float(np.sum(m * np.linalg.norm(f["v"], axis=1)))
    mass0 = float(m.sum())
    clock = time.perf_counter()
    for _ in range(steps):
        sim.step()
    runtime = time.perf_counter() - clock
    f = sim.state.fluid
    p1 = f["mass"] @ f["v"]
    drift = float(np.linalg.norm(p1 - p0)) / scale
    res = Result("conservation", f"{integrator}, {steps} steps", runtime=runtime)
    res.checks.append(
        Check(
            "|P(t) - P(0)| / sum |m v|",
            drift,
            MOMENTUM_TOL,
            detail=f"P(0) = {p0}, P(end) = {p1}",
        )
    )
    res.checks.append(
        Check(
            "total mass change",
            abs(float(f["mass"].sum()) - mass0),
            0.0,
            " kg",
            detail=f"{len(f['mass'])} particles (started {run.count0})",
        )
    )
    res.info["density range"] = f"{f['rho'].min():.4f} .. {f['rho'].max():.4f}"
    return res


def assert_checks(result: Result, startswith: str = "", contains: str = "") -> None:
    """Assert every check of ``result`` whose name starts with ``startswith`` and contains
    ``contains``; the message lists all of the benchmark's numbers, so one failure shows
    the whole picture."""
    chosen = [c for c in result.checks if c.name.startswith(startswith) and contains in c.name]
    assert chosen, f"no check {startswith!r}*{contains!r}* in {result.benchmark}"
    failed = [c for c in chosen if not c.passed]
    assert not failed, f"{len(failed)} of {len(chosen)} checks failed\n" + result.summary()
