"""Wave-maker and damping-zone validation runners (issue 15, validations 1 and 2;
VALIDATION.md section 9), shared by tests/validation/waves and ``scripts/validate.py``;
the ``Check``/``Result`` shapes are those of validation_bench.

A flume case (``waves/<name>.yaml``) holds a paddle (``wave_paddle`` motion), a damping
zone at the far end and three gauges g0, g1, g2 at 2, 2.25 and 2.5 wavelengths of linear
theory from the paddle. The run is sampled (``SAMPLES_PER_PERIOD`` per period) over its
last ``WINDOW_PERIODS`` periods, which the case places after the reflection from its end
wall has come back to the gauges, and each gauge's elevation is fitted by least squares
with

    eta(t) = m + Re[C e^(-i omega t)] + Re[C2 e^(-2 i omega t)],

so that C = A + i B is the complex amplitude of the first harmonic (the mean set-down and
the second harmonic, bound and free, do not leak into it). With a wave
eta = Re[(I e^(ikx) + R e^(-ikx)) e^(-i omega t)], two gauges Delta apart (Goda &
Suzuki, "Estimation of incident and reflected waves in random wave experiments", Proc.
15th Coastal Eng. Conf. (1976) 828) give

    I = (C2 - C1 e^(-ik Delta)) / (2i sin k Delta),  R = (C1 e^(ik Delta) - C2) / (2i sin k Delta)

with k of linear theory; Delta = L / 4 makes sin k Delta = 1. The incident height is
H_I = 2 |I| and the reflection coefficient K_r = |R| / |I|, each the mean of the pairs
g0-g1 and g1-g2. The wavelength is 2 pi Delta / (phase of C at g2 - phase at g0), the
gauges Delta = L / 2 apart: there the reflected wave's term e^(-2ikx) is the same at
both gauges, so a partial standing wave shifts both phases alike and leaves the
difference. Tolerances are the issue's; they are never tuned to the results.
"""

from __future__ import annotations

import math
import time

import numpy as np
from validation_bench import Check, Result, Runner, load

from sphcli.solver.motion import SolitaryPaddle, biesel_ratio, wave_number

HEIGHT_TOL = 0.10  # |H_I - H| / H, 2 to 3 wavelengths from the paddle
WAVELENGTH_TOL = 0.03  # |L - L_linear| / L_linear
REFLECTION_TOL = 0.10  # K_r = a_R / a_I
WINDOW_PERIODS = 3
SAMPLES_PER_PERIOD = 24
GAUGES = ("g0", "g1", "g2")


def harmonic_fit(t: np.ndarray, eta: np.ndarray, omega: float) -> tuple[complex, float]:
    """(C, m): the complex first-harmonic amplitude C = A + i B of
    eta = m + A cos(omega t) + B sin(omega t) + (second harmonic), least squares."""
    w = omega * t
    basis = np.stack([np.ones_like(t), np.cos(w), np.sin(w), np.cos(2 * w), np.sin(2 * w)], axis=1)
    coef, *_ = np.linalg.lstsq(basis, eta, rcond=None)
    return complex(coef[1], coef[2]), float(coef[0])


def goda_suzuki(c1: complex, c2: complex, k: float, delta: float) -> tuple[float, float]:
    """(a_I, a_R): incident and reflected amplitudes [m] from the first-harmonic
    amplitudes ``c1``, ``c2`` of two gauges ``delta`` [m] apart (module docstring)."""
    e = np.exp(1j * k * delta)
    den = 2j * math.sin(k * delta)
    return float(abs((c2 - c1 / e) / den)), float(abs((c1 * e - c2) / den))


def _source(case):
    """(the wave maker's keys: height, period, depth; its kind): the case's wave paddle,
    or else its first wave forcing zone (kind ``forcing``)."""
    paddle = next(
        (b.motion for b in case.bodies if getattr(b.motion, "type", "") == "wave_paddle"), None
    )
    if paddle is not None:
        return paddle, paddle.kind
    return case.wave_zones[0], "forcing"


def run_flume(name: str, spacing: float | None = None, reflection: bool = False) -> Result:
    """The flume ``waves/<name>.yaml`` at ``spacing`` (the case's when None): incident
    height and wavelength against linear theory, and with ``reflection`` the reflection
    coefficient of its damping zone."""
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("waves", name, overrides)
    paddle, kind = _source(case)
    g = float(np.linalg.norm(case.gravity))
    omega = 2.0 * math.pi / paddle.period
    k = wave_number(omega, paddle.depth, g)
    wavelength = 2.0 * math.pi / k
    end = case.time.end
    t0 = end - WINDOW_PERIODS * paddle.period
    times = t0 + paddle.period / SAMPLES_PER_PERIOD * np.arange(WINDOW_PERIODS * SAMPLES_PER_PERIOD)
    clock = time.perf_counter()
    run = Runner(case)
    eta = {name: [] for name in GAUGES}
    for t in times:
        run.run_to(float(t))
        for gauge in GAUGES:
            eta[gauge].append(run.probe(gauge)[0])
    runtime = time.perf_counter() - clock
    x = {gauge: run.probes[gauge].position[0] for gauge in GAUGES}
    fits = {gauge: harmonic_fit(times, np.array(eta[gauge]), omega) for gauge in GAUGES}
    amp = {gauge: fits[gauge][0] for gauge in GAUGES}
    pairs = [("g0", "g1"), ("g1", "g2")]
    split = [goda_suzuki(amp[a], amp[b], k, x[b] - x[a]) for a, b in pairs]
    heights = [2.0 * a_i for a_i, _ in split]
    coefficients = [a_r / a_i for a_i, a_r in split]
    dphase = np.angle(amp["g2"]) - np.angle(amp["g0"])
    span = x["g2"] - x["g0"]
    dphase += 2.0 * math.pi * round((k * span - dphase) / (2.0 * math.pi))
    measured_l = 2.0 * math.pi * span / dphase
    target = paddle.height
    kh = k * paddle.depth
    res = Result(
        f"wave_flume_{kind}",
        f"dx = {case.particles.spacing:g} m ({paddle.depth / case.particles.spacing:.3g} in"
        f" the depth, H = {target / case.particles.spacing:.3g} dx)",
        runtime=runtime,
    )
    height = float(np.mean(heights))
    maker = "a forcing zone"
    if kind != "forcing":
        ratio = biesel_ratio(kind, kh)
        maker = f"stroke {target / ratio:.4g} m, H/S = {ratio:.5g}"
    res.checks.append(
        Check(
            f"incident wave height at {x['g0'] / wavelength:.3g}-{x['g2'] / wavelength:.3g} L",
            abs(height - target) / target,
            HEIGHT_TOL,
            detail=f"H_I = {height:.4g} m (pairs: {', '.join(f'{h:.4g}' for h in heights)}),"
            f" target {target:g} m ({maker})",
        )
    )
    res.checks.append(
        Check(
            "wavelength (phase of g0 and g2, L/2 apart)",
            abs(measured_l - wavelength) / wavelength,
            WAVELENGTH_TOL,
            detail=f"L = {measured_l:.4g} m, linear dispersion {wavelength:.5g} m",
        )
    )
    kr = float(np.mean(coefficients))
    if reflection:
        res.checks.append(
            Check(
                "reflection coefficient (Goda & Suzuki)",
                kr,
                REFLECTION_TOL,
                detail=f"K_r of the pairs: {', '.join(f'{c:.3g}' for c in coefficients)}",
            )
        )
    else:
        res.info["reflection coefficient (Goda & Suzuki)"] = f"{kr:.3g}"
    res.info["window"] = f"t in [{t0:g}, {end:g}] s, {len(times)} samples"
    res.info["mean level at the gauges [m]"] = ", ".join(
        f"{fits[gauge][1] - paddle.depth:+.2e}" for gauge in GAUGES
    )
    res.info["steps"] = run.state.step
    res.info["fluid particles"] = len(run.state.fluid)
    res.series = {"t": times, **{gauge: np.array(eta[gauge]) for gauge in GAUGES}}
    res.series["depth"] = paddle.depth
    res.series["height"] = target
    return res


def run_piston(spacing: float | None = None) -> Result:
    """Piston paddle, h = 0.5 m, T = 1.5 s, H = 0.1 m, with the reflection coefficient."""
    return run_flume("piston_flume", spacing, reflection=True)


def run_forcing(spacing: float | None = None) -> Result:
    """Forcing zone in a periodic flume, the piston's target wave, with the reflection
    coefficient."""
    return run_flume("forcing_flume", spacing, reflection=True)


def run_flap(spacing: float | None = None) -> Result:
    """Flap paddle, h = 0.4 m, T = 1.0 s, H = 0.05 m."""
    return run_flume("flap_flume", spacing)


# ------------------------------------------------------------------ standing wave
#
# A linear standing wave in a periodic tank one wavelength long (waves/standing_tank.yaml
# has the set-up): its period against linear dispersion, and the decay rate of its
# amplitude, which is the scheme's own dissipation of a gravity wave.

STANDING_AMPLITUDE = 0.05  # A [m]
STANDING_WAVENUMBER = 2.22298  # k [1/m]: one wavelength in the tank
STANDING_DEPTH = 0.5  # h [m]
STANDING_SETTLE = 5.0  # [s] at rest before the wave's velocity is imposed
STANDING_PERIODS = 10
STANDING_SAMPLES = 40  # kinetic-energy samples per period
PERIOD_TOL = 0.03  # |T - T_linear| / T_linear, the wavelength's tolerance


def run_standing(spacing: float | None = None) -> Result:
    """The standing wave of waves/standing_tank.yaml at ``spacing``: settled at rest,
    given the linear wave's velocity, then sampled; the period within 3 % of linear
    dispersion, and the amplitude's decay rate reported."""
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("waves", "standing_tank", overrides)
    start = time.perf_counter()
    run = Runner(case)
    k, depth, amp = STANDING_WAVENUMBER, STANDING_DEPTH, STANDING_AMPLITUDE
    omega = math.sqrt(9.81 * k * math.tanh(k * depth))
    period = 2.0 * math.pi / omega
    run.run_to(STANDING_SETTLE)
    fluid = run.state.fluid
    x = fluid["x"]
    # heights above the bed, the settled surface (its top particles' centres dx / 2
    # below it) taken as z = h
    z = np.clip(x[:, 1] - (x[:, 1].max() + 0.5 * case.particles.spacing - depth), 0.0, None)
    speed = amp * omega / math.sinh(k * depth)
    fluid["v"][:, 0] = -speed * np.cosh(k * z) * np.sin(k * x[:, 0])
    fluid["v"][:, 1] = speed * np.sinh(k * z) * np.cos(k * x[:, 0])
    kinetic0 = 0.5 * float((fluid["mass"] * (fluid["v"] ** 2).sum(axis=1)).sum())
    energy = 0.25 * case.materials["water"].density * 9.81 * amp**2 * (2.0 * math.pi / k)
    t0 = run.state.time
    times = t0 + period / STANDING_SAMPLES * np.arange(1, STANDING_PERIODS * STANDING_SAMPLES + 1)
    kinetic = []
    for t in times:
        run.run_to(float(t))
        v = run.state.fluid["v"]
        kinetic.append(0.5 * float((run.state.fluid["mass"] * (v * v).sum(axis=1)).sum()))
    kinetic = np.array(kinetic)
    # the kinetic energy peaks twice a period (where the surface is flat, at t = j T / 2):
    # its largest sample within a quarter period of each, refined by a parabola
    half = STANDING_SAMPLES // 2
    elapsed = times - t0
    vertices = []
    for j in range(1, STANDING_PERIODS * 2):
        window = slice(j * half - half // 2 - 1, j * half + half // 2 - 1)
        vertices.append(_vertex(elapsed, kinetic, window.start + int(np.argmax(kinetic[window]))))
    peak_t, peak_e = (np.array(v) for v in zip(*vertices, strict=True))
    measured = 2.0 * (peak_t[-1] - peak_t[0]) / (len(peak_t) - 1)
    gamma = -0.5 * float(np.polyfit(peak_t, np.log(peak_e), 1)[0])
    res = Result(
        "standing_wave", f"dx={case.particles.spacing:g}", runtime=time.perf_counter() - start
    )
    res.checks.append(
        Check(
            "period (kinetic-energy peaks)",
            abs(measured / period - 1.0),
            PERIOD_TOL,
            detail=f"T = {measured:.4f} s, linear dispersion {period:.4f} s",
        )
    )
    res.series = {"t": elapsed, "kinetic": kinetic, "peaks": (peak_t, peak_e)}
    res.info = {
        "amplitude decay rate gamma [1/s]": f"{gamma:.4f} (the height falls by"
        f" {100 * (1 - math.exp(-gamma * period)):.1f} % a period)",
        "kinetic energy imposed / linear theory's wave energy": f"{kinetic0 / energy:.3f}",
    }
    return res


# ------------------------------------------------------- solitary wave, focused group
#
# One solitary wave (Goring's piston; Goring, "Tsunamis: the propagation of long waves
# onto a shelf", Report KH-R-38, Caltech (1978)) of height H in depth h travels at
# c = sqrt(g (h + H)) with eta = H sech^2(k (x - c t)), k = sqrt(3 H / (4 h^3)); a focused
# group (Baldock, Swan & Taylor, Phil. Trans. R. Soc. Lond. A 354 (1996) 649) has its
# largest linear crest A at x_f at t_f. Both are sampled every SAMPLE_STEP seconds at
# their gauges (every probe of the case, in its order) from the run's start.

SAMPLE_STEP = 0.02  # [s]
CELERITY_TOL = 0.03  # |c - sqrt(g (h + H))| / sqrt(g (h + H))
SOLITARY_HEIGHT_TOL = 0.10  # |crest - H| / H at the first gauge
FOCUS_TIME_TOL = 0.10  # |t_crest - t_f|, in peak periods
FOCUS_CREST_TOL = 0.15  # |crest - A| / A at x_f


def _sample_gauges(case) -> tuple[Runner, np.ndarray, dict[str, np.ndarray], float]:
    """(the runner, the times, each gauge's elevation above the still water [m] at them,
    the wall time [s]): the case run from 0 to its end, sampled every SAMPLE_STEP."""
    paddle = next(b.motion for b in case.bodies if getattr(b.motion, "type", "") == "wave_paddle")
    times = SAMPLE_STEP * np.arange(1, int(round(case.time.end / SAMPLE_STEP)) + 1)
    names = [p.name for p in case.probes]
    clock = time.perf_counter()
    run = Runner(case)
    eta = {name: [] for name in names}
    for t in times:
        run.run_to(float(t))
        for name in names:
            eta[name].append(run.probe(name)[0] - paddle.depth)
    runtime = time.perf_counter() - clock
    return run, times, {name: np.array(v) for name, v in eta.items()}, runtime


def _vertex(t: np.ndarray, eta: np.ndarray, i: int) -> tuple[float, float]:
    """(t, eta) at the vertex of the parabola through samples i - 1, i, i + 1 (the
    extreme at sample i, spaced evenly)."""
    i = min(max(i, 1), len(t) - 2)
    a, b, c = eta[i - 1], eta[i], eta[i + 1]
    den = a - 2.0 * b + c
    s = 0.5 * (a - c) / den if den != 0.0 else 0.0
    return float(t[i] + s * (t[1] - t[0])), float(b - 0.25 * (a - c) * s)


def _solitary_crest(t: np.ndarray, eta: np.ndarray) -> tuple[float, float]:
    """(arrival time [s], crest height [m]): the vertex of the least-squares parabola
    through the samples of the highest crest's hump above 90 % of its peak sample."""
    i = int(np.argmax(eta))
    top = 0.9 * eta[i]
    lo, hi = i, i
    while lo > 0 and eta[lo - 1] > top:
        lo -= 1
    while hi < len(eta) - 1 and eta[hi + 1] > top:
        hi += 1
    if hi - lo < 2:
        return _vertex(t, eta, i)
    tt = t[lo : hi + 1] - t[i]
    c2, c1, c0 = np.polyfit(tt, eta[lo : hi + 1], 2)
    if c2 >= 0.0:
        return float(t[i]), float(eta[i])
    s = -c1 / (2.0 * c2)
    return float(t[i] + s), float(c0 - c1 * c1 / (4.0 * c2))


def run_solitary(spacing: float | None = None) -> Result:
    """Goring's solitary wave, h = 0.5 m, H = 0.1 m (``waves/solitary_flume.yaml``): the
    celerity from the crest's arrival times at the gauges against sqrt(g (h + H)), and
    the crest height at the first gauge against H."""
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("waves", "solitary_flume", overrides)
    paddle = next(b.motion for b in case.bodies if getattr(b.motion, "type", "") == "wave_paddle")
    g = float(np.linalg.norm(case.gravity))
    h, height = paddle.depth, paddle.height
    theory = SolitaryPaddle(height, h, g)
    c = theory.celerity
    run, times, eta, runtime = _sample_gauges(case)
    names = list(eta)
    x = np.array([run.probes[name].position[0] for name in names])
    crests = [_solitary_crest(times, eta[name]) for name in names]
    arrival = np.array([a for a, _ in crests])
    crest = np.array([b for _, b in crests])
    slope, _ = np.polyfit(x, arrival, 1)
    measured_c = 1.0 / slope
    # the crest passes the paddle's mid-stroke, S / 2 from its rest position, at T_0
    predicted = theory.delay + (x - 0.5 * theory.stroke) / c
    dx = case.particles.spacing
    res = Result(
        "wave_flume_solitary",
        f"dx = {dx:g} m ({h / dx:.3g} in the depth, H = {height / dx:.3g} dx)",
        runtime=runtime,
    )
    res.checks.append(
        Check(
            f"celerity (crest arrival at x = {', '.join(f'{v:g}' for v in x)} m)",
            abs(measured_c - c) / c,
            CELERITY_TOL,
            detail=f"c = {measured_c:.4g} m/s, sqrt(g (h + H)) = {c:.5g} m/s",
        )
    )
    res.checks.append(
        Check(
            f"crest height at {x[0] / h:.3g} depths from the paddle",
            abs(crest[0] - height) / height,
            SOLITARY_HEIGHT_TOL,
            detail=f"crest {crest[0]:.4g} m, H = {height:g} m",
        )
    )
    res.info["crest heights at the gauges [m]"] = ", ".join(f"{v:.4g}" for v in crest)
    res.info["arrival times, SPH - first-order theory [s]"] = ", ".join(
        f"{a:.3f} - {p:.3f}" for a, p in zip(arrival, predicted, strict=True)
    )
    res.info["steps"] = run.state.step
    res.info["fluid particles"] = len(run.state.fluid)
    res.series = {"t": times, "gauges": names, **eta, "depth": 0.0}
    res.series["levels"] = ([height], f"H = {height:g} m")
    return res


def run_focused(spacing: float | None = None) -> Result:
    """A focused JONSWAP group from a piston, h = 0.5 m, T_p = 1.3 s, A = 0.05 m at
    x_f = 5 m, t_f = 10 s (``waves/focused_flume.yaml``): the time of the largest crest
    at x_f against t_f, the gauge of the largest crest against x_f's, and the crest
    height at x_f against A; crests and troughs against linear theory."""
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("waves", "focused_flume", overrides)
    motion = next(b.motion for b in case.bodies if getattr(b.motion, "type", "") == "wave_paddle")
    focus = motion.focus
    tp = motion.peak_period
    run, times, eta, runtime = _sample_gauges(case)
    theory = next(m.signals[0] for m in run.sim.config.motions if m.kind == "wave_paddle")
    start = motion.start or 0.0
    names = list(eta)
    x = np.array([run.probes[name].position[0] for name in names])
    crests = [_vertex(times, eta[name], int(np.argmax(eta[name]))) for name in names]
    linear = {
        name: np.array([theory.elevation(xi, t - start) for t in times])
        for name, xi in zip(names, x, strict=True)
    }
    at = int(np.argmin(abs(x - focus.position)))
    gauge = names[at]
    t_crest, crest = crests[at]
    window = abs(times - t_crest) <= tp
    trough = _vertex(
        times, eta[gauge], int(np.flatnonzero(window)[0] + eta[gauge][window].argmin())
    )
    lin_window = abs(times - focus.time) <= tp
    lin_trough = float(linear[gauge][lin_window].min())
    largest = int(np.argmax([b for _, b in crests]))
    dx = case.particles.spacing
    res = Result(
        "wave_flume_focused",
        f"dx = {dx:g} m ({motion.depth / dx:.3g} in the depth, A = {focus.crest / dx:.3g} dx)",
        runtime=runtime,
    )
    res.checks.append(
        Check(
            f"time of the largest crest at x_f = {x[at]:g} m",
            abs(t_crest - focus.time),
            FOCUS_TIME_TOL * tp,
            unit="s",
            detail=f"t = {t_crest:.3f} s, t_f = {focus.time:g} s (tolerance T_p / 10)",
        )
    )
    res.checks.append(
        Check(
            "place of the largest crest over the gauges",
            abs(x[largest] - x[at]),
            0.0,
            unit="m",
            detail=f"at {names[largest]}, x = {x[largest]:g} m; x_f = {x[at]:g} m",
        )
    )
    res.checks.append(
        Check(
            f"crest height at x_f = {x[at]:g} m",
            abs(crest - focus.crest) / focus.crest,
            FOCUS_CREST_TOL,
            detail=f"crest {crest:.4g} m, A = {focus.crest:g} m (linear); trough"
            f" {trough[1]:.4g} m at {trough[0]:.3f} s (linear {lin_trough:.4g} m)",
        )
    )
    res.info["largest crests at the gauges, SPH / linear [m]"] = ", ".join(
        f"{b:.4g} / {linear[name].max():.4g}" for (_, b), name in zip(crests, names, strict=True)
    )
    res.info["their times, SPH / linear [s]"] = ", ".join(
        f"{a:.3f} / {times[linear[name].argmax()]:.3f}"
        for (a, _), name in zip(crests, names, strict=True)
    )
    res.info["deepest troughs at the gauges, SPH / linear [m]"] = ", ".join(
        f"{eta[name].min():.4g} / {linear[name].min():.4g}" for name in names
    )
    res.info["steps"] = run.state.step
    res.info["fluid particles"] = len(run.state.fluid)
    res.series = {"t": times, "gauges": names, **eta, "depth": 0.0}
    res.series["levels"] = ([focus.crest], f"A = {focus.crest:g} m (linear)")
    return res
