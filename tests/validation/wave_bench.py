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

from sphcli.solver.motion import biesel_ratio, wave_number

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


def _paddle(case):
    return next(b.motion for b in case.bodies if getattr(b.motion, "type", "") == "wave_paddle")


def run_flume(name: str, spacing: float | None = None, reflection: bool = False) -> Result:
    """The flume ``waves/<name>.yaml`` at ``spacing`` (the case's when None): incident
    height and wavelength against linear theory, and with ``reflection`` the reflection
    coefficient of its damping zone."""
    overrides = [] if spacing is None else [f"particles.spacing={spacing}"]
    case = load("waves", name, overrides)
    paddle = _paddle(case)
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
        f"wave_flume_{paddle.kind}",
        f"dx = {case.particles.spacing:g} m ({paddle.depth / case.particles.spacing:.3g} in"
        f" the depth, H = {target / case.particles.spacing:.3g} dx)",
        runtime=runtime,
    )
    height = float(np.mean(heights))
    res.checks.append(
        Check(
            f"incident wave height at {x['g0'] / wavelength:.3g}-{x['g2'] / wavelength:.3g} L",
            abs(height - target) / target,
            HEIGHT_TOL,
            detail=f"H_I = {height:.4g} m (pairs: {', '.join(f'{h:.4g}' for h in heights)}),"
            f" target {target:g} m (stroke {target / biesel_ratio(paddle.kind, kh):.4g} m,"
            f" H/S = {biesel_ratio(paddle.kind, kh):.5g})",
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


def run_flap(spacing: float | None = None) -> Result:
    """Flap paddle, h = 0.4 m, T = 1.0 s, H = 0.05 m."""
    return run_flume("flap_flume", spacing)
