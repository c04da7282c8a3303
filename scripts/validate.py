#!/usr/bin/env python
"""Run the sphcli validation benchmarks at full resolution; write a report and plots.

    python scripts/validate.py [--quick] [--only NAME[,NAME...]] [--out DIR]

Benchmarks (tests/validation/<folder>, runners in tests/validation/validation_bench.py):
hydrostatic_2d, hydrostatic_3d (dynamic-particle walls), hydrostatic_2d_mdbc,
hydrostatic_3d_mdbc, inlet_channel (mDBC walls), poiseuille, couette, taylor_green, dam_break,
dam_break_fine, spheric2, conservation, rotating_drum; heat and rheology (heat_bench.py,
rheology_bench.py); solids (solid_bench.py): cantilever, cantilever_operator, rings,
taylor_bar, elastic_gate; brittle damage (damage_bench.py): rod_fragments, compression;
floating bodies and moorings (floating_bench.py): floating_draft, floating_heave,
rise_and_sink, rigid_collision, tendon_in_air, tendon_in_water;
grains (grains_bench.py): grain_settling, grain_impact, grain_periodic_momentum,
grain_packed_bed;
wave makers and damping zones (wave_bench.py): wave_piston, wave_flap, wave_forcing,
wave_standing, wave_solitary, wave_focused.
``--quick`` runs the coarse resolutions of the default test suite (and SPHERIC 2 at
0.05 m to t = 1.5 s). Writes DIR/report.md (one row per check: benchmark, resolution,
measured error, tolerance, pass/fail) and one PNG per benchmark (simulation against
the reference). Exit status 0 when every check passed,
1 otherwise.
"""

from __future__ import annotations

import argparse
import sys
import time
import traceback
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "validation"))

import analytic  # noqa: E402
import damage_bench as damage  # noqa: E402
import floating_bench as floating  # noqa: E402
import grains_bench as grains  # noqa: E402
import heat_bench as heat  # noqa: E402
import rheology_bench as rheo  # noqa: E402
import solid_bench as solid  # noqa: E402
import validation_bench as bench  # noqa: E402
import wave_bench as waves  # noqa: E402

#: the override of the drum's second series (physics/fluid.py)
RENORMALISED = "numerics.density_diffusion_correction=renormalised"

# name: (full-resolution call, quick call)
BENCHMARKS = {
    "hydrostatic_2d": (
        lambda: bench.run_hydrostatic(2, spacing=0.02),
        lambda: bench.run_hydrostatic(2),
    ),
    "hydrostatic_3d": (
        lambda: bench.run_hydrostatic(3, spacing=0.025),
        lambda: bench.run_hydrostatic(3),
    ),
    "hydrostatic_2d_mdbc": (
        lambda: bench.run_hydrostatic(2, spacing=0.02, boundary="mdbc"),
        lambda: bench.run_hydrostatic(2, boundary="mdbc"),
    ),
    "hydrostatic_3d_mdbc": (
        lambda: bench.run_hydrostatic(3, spacing=0.025, boundary="mdbc"),
        lambda: bench.run_hydrostatic(3, boundary="mdbc"),
    ),
    "inlet_channel": (
        lambda: [bench.run_inlet_channel(0.01), bench.run_inlet_channel(0.005)],
        lambda: bench.run_inlet_channel(0.01),
    ),
    "poiseuille": (lambda: bench.run_poiseuille(40), lambda: bench.run_poiseuille(20)),
    "couette": (lambda: bench.run_couette(40), lambda: bench.run_couette(20)),
    "taylor_green": (
        lambda: bench.run_taylor_green(100, end=2.0),
        lambda: bench.run_taylor_green(50, end=1.0),
    ),
    "dam_break": (lambda: bench.run_dam_break(25), lambda: bench.run_dam_break(25)),
    "dam_break_fine": (lambda: bench.run_dam_break(50), None),
    "spheric2": (
        # 0.03 m: the finest that runs in 30 minutes here (24 min at one thread, 2026-12-25)
        lambda: bench.run_spheric2(0.03),
        lambda: bench.run_spheric2(0.04),
    ),
    "conservation": (
        lambda: [
            bench.run_conservation("symplectic"),
            bench.run_conservation("predictor_corrector"),
        ],
        lambda: [
            bench.run_conservation("symplectic"),
            bench.run_conservation("predictor_corrector"),
        ],
    ),
    # heat and rheology (issue 12): the full run checks both resolutions
    "slabs": (lambda: [heat.run_slabs(0.01), heat.run_slabs(0.005)], lambda: heat.run_slabs(0.01)),
    "held_wall": (
        lambda: [heat.run_held_wall(0.01), heat.run_held_wall(0.005)],
        lambda: heat.run_held_wall(0.01),
    ),
    "htc_wall": (
        lambda: [heat.run_held_wall(0.005, "htc_wall"), heat.run_held_wall(0.0025, "htc_wall")],
        lambda: heat.run_held_wall(0.005, "htc_wall"),
    ),
    "neumann": (
        lambda: [heat.run_neumann(0.01), heat.run_neumann(0.005)],
        lambda: heat.run_neumann(0.01),
    ),
    "stefan": (
        lambda: [heat.run_stefan(0.01), heat.run_stefan(0.005)],
        lambda: heat.run_stefan(0.01),
    ),
    "energy": (
        lambda: [heat.run_energy_box("energy_box"), heat.run_energy_box("energy_box_die")],
        lambda: [heat.run_energy_box("energy_box"), heat.run_energy_box("energy_box_die")],
    ),
    "power_law": (
        lambda: [
            rheo.run_power_law(0.5, 20),
            rheo.run_power_law(0.5, 40),
            rheo.run_power_law(1.5, 20),
            rheo.run_power_law(1.5, 40),
        ],
        lambda: [rheo.run_power_law(0.5, 20), rheo.run_power_law(1.5, 20)],
    ),
    "bingham": (lambda: [rheo.run_bingham(20), rheo.run_bingham(40)], lambda: rheo.run_bingham(20)),
    "arrhenius_couette": (
        lambda: [rheo.run_arrhenius_couette(20), rheo.run_arrhenius_couette(40)],
        lambda: rheo.run_arrhenius_couette(20),
    ),
    # R / dx = 20 and 40: the defaults, and mDBC walls with the renormalised delta-SPH
    "rotating_drum": (
        lambda: [
            bench.run_drum(dx, over)
            for over in ([], ["numerics.boundary=mdbc", RENORMALISED])
            for dx in (0.005, 0.0025)
        ],
        lambda: bench.run_drum(0.005),
    ),
    # elastoplastic solids (issue 13): 10 and 20 particles across the plate
    "cantilever": (
        lambda: [solid.run_cantilever(0.002), solid.run_cantilever(0.001)],
        lambda: solid.run_cantilever(0.002),
    ),
    "cantilever_operator": (
        lambda: [
            solid.run_cantilever_operator(dx, over)
            for dx in (0.004, 0.002, 0.001)
            for over in ([], ["numerics.artificial_stress=0"])
        ],
        lambda: solid.run_cantilever_operator(0.002),
    ),
    # 10 and 20 particles across a ring (0.0005 is PySPH's spacing)
    "rings": (
        lambda: [solid.run_rings(0.001), solid.run_rings(0.0005)],
        lambda: solid.run_rings(0.001),
    ),
    # 4 and 8 particles across the bar's radius
    "taylor_bar": (
        lambda: [solid.run_taylor_bar(0.0008), solid.run_taylor_bar(0.0004)],
        lambda: solid.run_taylor_bar(0.0008),
    ),
    # 4 and 8 particles across the plate (the fine run takes hours on 2 cores)
    "elastic_gate": (
        lambda: [solid.run_gate(0.00125), solid.run_gate(0.000625)],
        lambda: solid.run_gate(0.00125),
    ),
    # brittle damage (issue 14): the rod 5 particles thick, the compression block
    "rod_fragments": (
        lambda: [damage.run_rod(0.00025), damage.run_rod(0.000125)],
        lambda: damage.run_rod(0.00025),
    ),
    "compression": (
        lambda: [damage.run_compression(0.002), damage.run_compression(0.001)],
        lambda: damage.run_compression(0.002),
    ),
    # wave makers and damping zones (issue 15): 10 and 20 particles in the depth
    "wave_piston": (
        lambda: [waves.run_piston(0.05), waves.run_piston(0.025)],
        lambda: waves.run_piston(0.05),
    ),
    "wave_flap": (
        lambda: [waves.run_flap(0.04), waves.run_flap(0.02)],
        lambda: waves.run_flap(0.04),
    ),
    "wave_forcing": (
        lambda: [waves.run_forcing(0.05), waves.run_forcing(0.025)],
        lambda: waves.run_forcing(0.05),
    ),
    "wave_standing": (
        lambda: [waves.run_standing(0.05), waves.run_standing(0.025)],
        lambda: waves.run_standing(0.05),
    ),
    "wave_solitary": (
        lambda: [waves.run_solitary(0.05), waves.run_solitary(0.025)],
        lambda: waves.run_solitary(0.05),
    ),
    "wave_focused": (
        lambda: [waves.run_focused(0.05), waves.run_focused(0.025)],
        lambda: waves.run_focused(0.05),
    ),
    # floating rigid bodies (issue 15): 10 and 20 particles in the box's height (the
    # draft: 20 and 40), 20 and 40 across the heaving box
    "floating_draft": (
        lambda: [floating.run_draft(0.01), floating.run_draft(0.005)],
        lambda: floating.run_draft(0.02),
    ),
    "floating_heave": (
        lambda: [floating.run_heave(0.025), floating.run_heave(0.0125)],
        lambda: floating.run_heave(0.025),
    ),
    "rise_and_sink": (
        lambda: [floating.run_rise_sink(0.02), floating.run_rise_sink(0.01)],
        lambda: floating.run_rise_sink(0.02),
    ),
    "rigid_collision": (
        lambda: [floating.run_collision(0.02), floating.run_collision(0.01)],
        lambda: floating.run_collision(0.02),
    ),
    # moorings (issue 15): the box 10 and 20 particles across
    "tendon_in_air": (
        lambda: [floating.run_hanging(0.02), floating.run_hanging(0.01)],
        lambda: floating.run_hanging(0.02),
    ),
    "tendon_in_water": (
        lambda: [floating.run_tethered(0.02), floating.run_tethered(0.01)],
        lambda: floating.run_tethered(0.02),
    ),
    # grains (issue 16): the settling sphere 1/4 and 1/3 of a spacing across
    "grain_settling": (
        lambda: [grains.run_settling(0.004), grains.run_settling(0.003)],
        lambda: grains.run_settling(0.004),
    ),
    "grain_impact": (
        lambda: [
            grains.run_impact(e, law) for law in ("hertz_mindlin", "linear") for e in (0.5, 0.9)
        ],
        lambda: grains.run_impact(0.5),
    ),
    "grain_periodic_momentum": (
        lambda: [
            grains.run_periodic_momentum("predictor_corrector"),
            grains.run_periodic_momentum("symplectic"),
        ],
        lambda: grains.run_periodic_momentum(),
    ),
    "grain_packed_bed": (lambda: grains.run_packed_bed(), lambda: grains.run_packed_bed()),
}


# ---------------------------------------------------------------------------- plots


def _plot_profile(res, ax):
    """A profile against its analytic curve: temperature along x, or u against y."""
    s = res.series
    if "T" in s:
        ax.plot(s["x"], s["T"], ".", ms=3, label="SPH (column means)")
        ax.plot(s["x"], s["exact"], lw=1, label="analytic")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("T [K]")
    elif "front" in s:
        ax.plot(np.sqrt(s["t"]), s["front"], "o", label="SPH front (f_s = 0.5)")
        ax.plot(np.sqrt(s["t"]), s["exact"], lw=1, label="2 lambda sqrt(alpha t)")
        ax.set_xlabel("sqrt(t) [s^0.5]")
        ax.set_ylabel("front [m]")
    else:
        ax.plot(s["u"], s["y"], ".", ms=3, label="SPH (row means)")
        ax.plot(s["exact"], s["y"], lw=1, label="analytic")
        ax.set_xlabel("u [m/s]")
        ax.set_ylabel("y [m]")
    ax.legend(fontsize=7)


def _plot_hydrostatic(res, ax):
    for label, (t, p, ref) in ((k, v) for k, v in res.series.items() if k.startswith("p_")):
        (line,) = ax.plot(t, p, label=f"{label} (SPH)")
        ax.axhline(ref, color=line.get_color(), ls="--", label=f"{label}: rho0 g d")
        ax.axhspan(ref * 0.98, ref * 1.02, color=line.get_color(), alpha=0.15)
    ax.axvspan(*res.series["window"], color="0.5", alpha=0.15, label="settled window (mean)")
    ax.legend(fontsize=7)
    ax.set_xlabel("t")
    ax.set_ylabel("pressure [Pa]")


def _plot_channel(res, axes):
    exact = analytic.poiseuille if res.benchmark == "poiseuille" else analytic.couette
    L = 1.0e-3
    t = res.series["t"]
    tt = np.linspace(0.0, t.max(), 300)
    ax = axes[0]
    for key, y, lab in (("centre", L / 2, "L/2"), ("quarter", L / 4, "L/4")):
        (line,) = ax.plot(t, res.series[key], "o", ms=3, label=f"SPH u({lab})")
        ue = np.array([exact(y, s) for s in tt])
        ax.plot(tt, ue, color=line.get_color(), label=f"series u({lab})")
        ax.fill_between(
            tt, ue - 0.02 * 2.5e-5, ue + 0.02 * 2.5e-5, color=line.get_color(), alpha=0.15
        )
    ax.set_xlabel("t [s]")
    ax.set_ylabel("u [m/s]")
    ax.legend(fontsize=7)
    ax = axes[1]
    y, u, tend = res.series["profile"]
    ax.plot(u, y, ".", ms=2, label=f"SPH particles, t = {tend:g} s")
    yy = np.linspace(0.0, L, 200)
    for s in bench.MORRIS_TIMES:
        ax.plot(exact(yy, s), yy, lw=1, label=f"series t = {s:g}")
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7)


def _plot_taylor_green(res, axes):
    s = res.series
    tt = np.linspace(0.0, s["t"].max(), 200)
    ax = axes[0]
    ax.semilogy(s["t"], s["ek"], "o", ms=3, label="SPH E_k / E_k0")
    ax.semilogy(tt, np.exp(-analytic.taylor_green_rate(s["nu"]) * tt), label="exact")
    ax.semilogy(tt, np.exp(-s["rate"] * tt), "--", label=f"fit, rate {s['rate']:.3f}")
    ax.set_xlabel("t")
    ax.legend(fontsize=7)
    ax = axes[1]
    ax.plot(s["t"], s["umax"], "o", ms=3, label="SPH |u|_max / U")
    ax.plot(tt, analytic.taylor_green_umax(tt, nu=s["nu"]), label="exact")
    ax.set_xlabel("t")
    ax.legend(fontsize=7)


def _plot_dam_break(res, ax):
    s = res.series
    ax.plot(s["T"], s["Z"], label="SPH, front = max x + dx/2")
    ax.plot(s["T"] + s["shift"], s["Z"], "--", label=f"SPH shifted by {s['shift']:.3f}")
    ax.plot(
        analytic.MARTIN_MOYCE_1125[:, 0],
        analytic.MARTIN_MOYCE_1125[:, 1],
        "ks",
        ms=4,
        label="Martin & Moyce a = 1.125 in",
    )
    ax.plot(
        analytic.MARTIN_MOYCE_225[:, 0],
        analytic.MARTIN_MOYCE_225[:, 1],
        "k^",
        ms=4,
        label="Martin & Moyce a = 2.25 in",
    )
    ax.axvspan(*bench.DAM_WINDOW, color="0.9")
    ax.set_xlim(0, max(4.0, s["T"].max()))
    ax.set_ylim(0, 6)
    ax.set_xlabel("T = t sqrt(2 g / a)")
    ax.set_ylabel("Z = z / a")
    ax.legend(fontsize=7)


def _plot_spheric2(res, axes):
    s = res.series
    t = s["t"]
    ax = axes[0]
    for name in ("H1", "H2", "H3", "H4"):
        (line,) = ax.plot(t, s[name], label=f"{name} SPH")
        if name in analytic.SPHERIC2_SUMMARY:
            t0, hmax, tmax = analytic.SPHERIC2_SUMMARY[name]
            ax.plot([t0], [0.01], "|", ms=12, color=line.get_color())
            ax.plot([tmax], [hmax], "*", ms=10, color=line.get_color(), label=f"{name} exp. max")
    for name, marker in (("H2", "s"), ("H4", "o")):
        heights = analytic.SPHERIC2_HEIGHTS[name]
        ax.plot(list(heights), list(heights.values()), marker, color="k", label=f"{name} exp.")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("height [m]")
    ax.legend(fontsize=6)
    ax = axes[1]
    for name in ("P1", "P3"):
        (line,) = ax.plot(t, s[name], label=f"{name} SPH")
        t0, pmax, tmax = analytic.SPHERIC2_SUMMARY[name]
        ax.plot([tmax], [pmax], "*", ms=10, color=line.get_color(), label=f"{name} exp. max")
        ax.axvline(t0, color=line.get_color(), ls=":", lw=1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("pressure [Pa]")
    ax.legend(fontsize=6)


def _plot_cantilever(res, ax):
    s = res.series
    t = s["t"]
    ax.plot(t, s["tip_deflection"], label="SPH tip deflection")
    amp = np.max(np.abs(s["tip_deflection"]))
    omega = 2.0 * np.pi / solid.CANTILEVER_PERIOD
    ax.plot(t, amp * np.sin(omega * t), "--", label="thin plate, T = 0.25406 s (same amplitude)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip deflection [m]")
    ax.legend(fontsize=7)


def _plot_rings(res, axes):
    s = res.series
    t = s["t"]
    ax = axes[0]
    ax.plot(t, s["kinetic"], label="kinetic")
    ax.plot(t, s["elastic"], label="elastic")
    ax.plot(t, s["internal"] - s["elastic"], label="heat (internal - elastic)")
    ax.plot(t, s["kinetic"] + s["elastic"], "k--", label="kinetic + elastic")
    total = s["kinetic"] + s["internal"]
    ax.plot(t, total, "k", label="total: kinetic + internal")
    ax.axhspan(0.98 * total[0], 1.02 * total[0], color="0.5", alpha=0.2, label="E(0) +- 2 %")
    ax.set_xlabel("t")
    ax.set_ylabel("energy (per unit depth)")
    ax.legend(fontsize=7)
    ax = axes[1]
    ax.plot(t, s["v_left"], label="left ring, centre-of-mass v_x")
    ax.plot(t, s["v_right"], label="right ring, centre-of-mass v_x")
    ax.set_xlabel("t")
    ax.set_ylabel("v_x")
    twin = ax.twinx()
    twin.plot(t, s["gap"], "k:", label="gap (closest particles)")
    twin.axhline(s["support"], color="k", lw=0.5, label="kernel support 2h")
    twin.set_ylabel("gap")
    ax.legend(fontsize=7, loc="upper right")
    twin.legend(fontsize=7, loc="lower right")


def _plot_taylor_bar(res, axes):
    s = res.series
    t = 1e6 * s["t"]
    ax = axes[0]
    ax.plot(t, s["momentum"] - s["p0"], label="P(t) - P(0) of the bar")
    ax.plot(t, s["impulse"], "--", label="impulse of the floor")
    ax.set_xlabel("t [us]")
    ax.set_ylabel("[N s]")
    twin = ax.twinx()
    twin.plot(t, s["kinetic"] / s["kinetic"][0], "k:", label="E_k / E_k(0)")
    twin.set_ylabel("E_k / E_k(0)")
    ax.legend(fontsize=7, loc="center right")
    twin.legend(fontsize=7, loc="lower right")
    ax = axes[1]
    ax.plot(t, 1e3 * s["length"], label="length (extent + dx)")
    ax.plot(t, 1e3 * s["footprint"], label="footprint radius (lowest layer + dx/2)")
    ax.set_xlabel("t [us]")
    ax.set_ylabel("[mm]")
    ax.legend(fontsize=7)


def _plot_gate(res, ax):
    s = res.series
    t = s["time [s]"]
    ax.plot(t, 1e3 * s["tip deflection [m]"], label="SPH tip deflection")
    ax.axhline(
        1e3 * res.info["large-deflection reference at the mean level [m]"],
        color="k",
        ls="--",
        label="large-deflection cantilever (mean level)",
    )
    ax.axhline(
        1e3 * res.info["linear reference at 0.1 m [m]"],
        color="k",
        ls=":",
        label="linear cantilever, triangular load (0.1 m)",
    )
    ax.axvline(solid.GATE_WINDOW, color="0.5", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip deflection [mm]")
    twin = ax.twinx()
    twin.plot(t, s["water level [m]"], "k:", label="water level")
    twin.set_ylabel("water level [m]")
    ax.legend(fontsize=7, loc="lower right")
    twin.legend(fontsize=7, loc="upper right")


def _plot_waves(res, ax):
    s = res.series
    t = s["t"]
    for name in s.get("gauges", waves.GAUGES):
        ax.plot(t, s[name] - s["depth"], label=f"{name} (SPH)")
    if "levels" in s:  # the solitary wave's H, the focused group's A
        levels, label = s["levels"]
    else:
        levels, label = (0.5 * s["height"], -0.5 * s["height"]), "target +- H/2 (linear theory)"
    for level in levels:
        ax.axhline(level, color="k", ls="--", lw=0.8)
    ax.plot([], [], "k--", lw=0.8, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("surface elevation [m]")
    ax.legend(fontsize=7)


def _plot_floating(res, ax):
    """Draft, heave, the rising and sinking boxes, the tendons: the measured series
    against their references."""
    s = res.series
    if "draft" in s:
        t, draft, ref = s["draft"]
        ax.plot(t, draft, label="draft (SPH)")
        ax.axhline(ref, color="k", ls="--", lw=0.8, label="(rho_b / rho_w) D")
        ax.set_ylabel("draft [m]")
    elif "heave" in s or "bounce" in s:
        t, y, extrema, period = s.get("heave", s.get("bounce"))
        ax.plot(t, y, label="centre of mass (SPH)")
        for e in extrema:
            ax.axvline(e, color="0.6", lw=0.5)
        ax.plot([], [], color="0.6", lw=0.5, label=f"extrema (reference period {period:.4g} s)")
        ax.set_ylabel("height [m]")
    elif "boxes" in s:
        t, light, dense, level = s["boxes"]
        ax.plot(t, light, label="light box (rho 500)")
        ax.plot(t, dense, label="dense box (rho 2000)")
        ax.plot(t, level, "k--", lw=0.8, label="still-water level")
        ax.set_ylabel("centre height [m]")
    elif "tension" in s:
        t, tension, ref = s["tension"]
        ax.plot(t, tension, label="fairlead tension (MoorDyn)")
        ax.axhline(ref, color="k", ls="--", lw=0.8, label="buoyancy - weight")
        ax.set_ylabel("tension [N]")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=7)


def plot(res, path: Path) -> bool:
    b = res.benchmark
    if b == "rotating_drum":
        fig, ax = plt.subplots(figsize=(6, 4))
        s = res.series
        ax.plot(s["t"], s["omega"], "o-", ms=3, label="fluid L / I (SPH)")
        ax.axhline(s["drum"], color="k", ls="--", lw=0.8, label="drum")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("angular velocity [rad/s]")
        ax.legend(fontsize=7)
    elif b.startswith("hydrostatic"):
        fig, ax = plt.subplots(figsize=(6, 4))
        _plot_hydrostatic(res, ax)
        ax.legend(fontsize=7)
    elif b in ("poiseuille", "couette"):
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        _plot_channel(res, axes)
    elif b == "taylor_green":
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        _plot_taylor_green(res, axes)
    elif b == "dam_break":
        fig, ax = plt.subplots(figsize=(6, 4.5))
        _plot_dam_break(res, ax)
    elif b == "spheric2":
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        _plot_spheric2(res, axes)
    elif b == "cantilever plate":
        fig, ax = plt.subplots(figsize=(6, 4))
        _plot_cantilever(res, ax)
    elif b == "rings":
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        _plot_rings(res, axes)
    elif b == "taylor_bar":
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        _plot_taylor_bar(res, axes)
    elif b == "elastic gate":
        fig, ax = plt.subplots(figsize=(6, 4))
        _plot_gate(res, ax)
    elif b.startswith("wave_flume"):
        fig, ax = plt.subplots(figsize=(7, 4))
        _plot_waves(res, ax)
    elif b == "standing_wave":
        fig, ax = plt.subplots(figsize=(7, 4))
        s = res.series
        ax.plot(s["t"], s["kinetic"], lw=0.8, label="kinetic energy (SPH)")
        ax.plot(*s["peaks"], "k.", label="its peaks (decay rate fitted to them)")
        ax.set_xlabel("t after the wave is imposed [s]")
        ax.set_ylabel("kinetic energy [J/m]")
        ax.legend(fontsize=7)
    elif b.startswith(("floating", "rising", "hanging", "tethered")):  # collision: no plot
        fig, ax = plt.subplots(figsize=(7, 4))
        _plot_floating(res, ax)
    elif b == "grain_settling":
        fig, ax = plt.subplots(figsize=(6, 4))
        t, speed, ref = res.series["speed"]
        ax.plot(t, speed, label="grain (SPH-DEM)")
        ax.axhline(ref, color="k", ls="--", lw=0.8, label="Schiller-Naumann")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("settling speed [m/s]")
        ax.legend(fontsize=7)
    elif res.series and any(k in res.series for k in ("T", "front", "u")):
        fig, ax = plt.subplots(figsize=(6, 4))
        _plot_profile(res, ax)
    else:
        return False
    fig.suptitle(f"{b} [{res.resolution}]", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


# ---------------------------------------------------------------------------- report


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def write_report(out: Path, rows: list, errors: dict, quick: bool) -> Path:
    lines = [
        "# sphcli validation report",
        "",
        f"Mode: {'quick (coarse)' if quick else 'full resolution'}; "
        f"generated {time.strftime('%Y-%m-%d %H:%M:%S')}.",
        "",
        "| benchmark | resolution | check | measured error | tolerance | result | detail |",
        "|---|---|---|---|---|---|---|",
    ]
    for res in rows:
        for c in res.checks:
            verdict = "pass" if c.passed else "**FAIL**"
            lines.append(
                f"| {res.benchmark} | {_cell(res.resolution)} | {_cell(c.name)} | "
                f"{c.measured:.4g}{c.unit} | {c.tolerance:.4g}{c.unit} | {verdict} | "
                f"{_cell(c.detail)} |"
            )
    for name, err in errors.items():
        lines.append(f"| {name} | | did not complete | | | **ERROR** | {_cell(err)} |")
    lines += ["", "## Runs", ""]
    for res in rows:
        lines.append(f"### {res.benchmark} [{res.resolution}]")
        lines.append("")
        lines.append(f"- runtime: {res.runtime:.1f} s")
        for k, v in res.info.items():
            lines.append(f"- {k}: {v}")
        png = f"{res.benchmark}.png"
        if (out / png).exists():
            lines.append(f"- plot: ![{res.benchmark}]({png})")
        lines.append("")
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--quick", action="store_true", help="coarse resolutions (the default suite)")
    ap.add_argument(
        "--only", default="", help="comma-separated benchmark names: " + ", ".join(BENCHMARKS)
    )
    ap.add_argument("--out", default="validation_report", help="output folder")
    args = ap.parse_args(argv)
    names = [n for n in args.only.split(",") if n] or list(BENCHMARKS)
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        ap.error(f"unknown benchmark(s) {unknown}; choose from {list(BENCHMARKS)}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows, errors = [], {}
    for name in names:
        full, quick = BENCHMARKS[name]
        fn = quick if args.quick else full
        if fn is None:
            print(f"[skip] {name} (full resolution only)", flush=True)
            continue
        print(f"[run ] {name} ...", flush=True)
        clock = time.perf_counter()
        try:
            results = fn()
        except Exception as exc:  # a benchmark that crashes is reported, the rest go on
            errors[name] = f"{type(exc).__name__}: {exc}".replace("\n", " ")
            traceback.print_exc()
            continue
        results = results if isinstance(results, list) else [results]
        for k, res in enumerate(results):
            suffix = "_fine" if name.endswith("_fine") else ""
            # several results of one benchmark (resolutions, variants) get one plot each
            suffix += f"_{k}" if len(results) > 1 and name not in ("conservation",) else ""
            if plot(res, out / f"{res.benchmark}{suffix}.png") and suffix:
                res.benchmark += suffix
            rows.append(res)
            print(res.summary(), flush=True)
        print(f"[done] {name} in {time.perf_counter() - clock:.1f} s", flush=True)
    path = write_report(out, rows, errors, args.quick)
    ok = not errors and all(r.passed for r in rows)
    print(f"report: {path} ({'all passed' if ok else 'FAILURES'})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
