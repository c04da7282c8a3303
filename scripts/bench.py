#!/usr/bin/env python
"""Benchmarks of the sphcli solver (issue 5), against the yardstick of the same run.

usage: python scripts/bench.py [--quick] [--threads 1,2] [--cases a,n,k,j,m,h,r,b,c,g,p,s,e,d,f]
                               [--json FILE] [--stability] [--no-startup] [--no-tts]
                               [--loop-seconds S]

Cases
  a  2D dam break (PySPH geometry): a 1 m x 2 m water column in a 4 m x 4 m tank open
     at the top, dx = 0.01 (23,618 particles: 20,000 fluid, 3,618 wall in 3 layers),
     Wendland C2, h = 1.3 dx, c_s = 10 sqrt(2 g H) = 62.64 m/s, artificial viscosity
     0.1, no physical viscosity, symplectic integrator (one force evaluation per step),
     no particle shifting
  n  case a as a user writes it: the spacing and water (mu = 1e-3 Pa s) only, so the
     default scheme (h = 1.5 dx, Morris' viscous term, artificial viscosity 0.01,
     particle shifting A = 6, predictor-corrector); its time to t = 0.1 s against case
     a's is the cost of the defaults (target: at most 1.5)
  k  case n without particle shifting (``numerics.shifting: 0``): case n's step cost
     against it is the cost of shifting
  j  case n with delta-SPH's renormalised pressure gradient
     (``numerics.density_diffusion_correction: renormalised``): its step cost against
     case n's is the cost of the gradient's pass (physics/fluid.py)
  m  case a on mDBC walls (physics/boundary.py ``mdbc``): its step cost against case
     a's is the cost of the ghost-node density
  h  case a with heat on: the column at 350 K, the tank's walls held at 300 K; its
     step cost against case a's is the cost of the heat module (target: at most 1.3)
  b  3D SPHERIC benchmark 2 (Kleefsman et al. 2005): tank 3.22 x 1.0 x 1.0 m (open top),
     water column 1.228 x 1.0 x 0.55 m at x in [1.992, 3.22], box obstacle
     0.161 x 0.403 x 0.161 m at x in [0.6635, 0.8245], centred in y; dx = 0.016:
     309,595 particles (162,316 fluid, 147,279 wall)
  c  3D tank for scaling: a 1 x 1 x 1 m tank (open top) holding a 0.6 x 1 x 0.8 m water
     block against the -x wall, at about 30k, 300k and 1M particles (dx = 0.032,
     0.013, 0.0085: 31,480, 314,191, 1,004,996); bytes per particle from the peak-RSS
     difference of the two largest sizes. Cases b and c keep case a's numerics (no
     shifting), so their figures compare with earlier runs
  g  case c with 10^4 glass grains of 5 mm in the upper half of the water block
     (physics/grains.py), dx = 0.0169 (about 10^5 fluid particles): the grain coupling
     phase (sampling the fluid at the grains, drag and buoyancy, the reaction on the
     fluid) against the rest of the step (target: at most 0.30)
  p  case c with 10^4 air bubbles of 2 mm (physics/bubbles.py) born at rest in the
     first step in the water block's lower part, dx = 0.0169 (about 10^5 fluid
     particles), coalescence on: the bubble share, the ``bubbles`` phase (sampling
     the fluid at the bubbles, the drag-implicit update, the reaction on the fluid)
     plus the module's ``correct`` (collisions, coalescence, walls; timed apart, it
     runs inside ``integrate``), against the rest of the step, the fluid step
     (target: at most 0.30)
  s  3D elastoplastic solid: a 0.12 m steel cube (E = 200 GPa, nu = 0.3, yield 250 MPa,
     H = 1 GPa) spinning, shearing and compressing (v = (50 y', -50 x' + 20 z', -100 z')
     about its centre, 1/s), no walls, no gravity; dx = 0.004 (27,000 particles). Its
     solid pass per particle against case f's fluid pass is the issue's cost bar (<= 2)
  e  case s with its internal energy read (a ``totals`` probe): the solid pass then
     sums the pairs' work (physics/solid.py "Internal energy"); its solid pass per
     particle against case s's is the cost of the energy equation
  r  case a with a floating body: a 0.4 m x 0.4 m box of density 500 (a rigid body,
     physics/rigid.py) resting on the floor at x = 2.5 m, which the surge carries off;
     its step cost against case a's is the cost of the rigid module (its forces,
     contact and placement)
  d  case s as a brittle solid: the same cube and motion with Grady-Kipp damage on the
     steel (Weibull k = 1e30 m^-3, m = 6: the weakest flaw opens at a strain of 2.7e-5,
     so flaws activate and damage grows in the timed steps); its damage pass per
     particle against case s's solid pass is the cost of damage
  f  case s as water (c_s = 20 m/s, mu = 1e-3, v = (y', -x', 0)): the fluid pass of the
     same 3D lattice, without particle shifting (a solid has none)
  quick sizes: a at dx = 0.02 (6,818), b at dx = 0.038 (39,200), c at 30k and 100k,
     g and p at 30k (with 10^4 grains, bubbles), r at dx = 0.02 (7,022), s, e, d and f at dx = 0.006
     (8,000)

Every measurement runs in a fresh subprocess (this script with ``--child``): the case
is built, a few warm-up steps compile (or load from the numba cache) the kernels, then
``Simulation.step()`` is timed for N steps. Particle-steps count every particle, walls
included, times steps; the loop runs for --loop-seconds (8 s full, 1.5 s quick, at
least 5 steps). Peak RSS is the child's ``ru_maxrss``. Right before and right after
each measurement the yardstick (/work/shared/tools/yardstick.py) runs at a matching
size (side**dim particles) and the same thread count in its own subprocess;
efficiency = ours / the mean of the two yardstick throughputs. Each measurement then
also alternates single steps of an in-process copy of the yardstick's step and ours
for half the loop time ("eff il"): both see the same load moment by moment, so this
ratio holds on a busy machine where a burst of load between the before and after
runs skews the first.

Also measured (once per invocation):
  start-up  cases/dam_break_2d.yaml: process start to the end of the first step, with
            NUMBA_CACHE_DIR an empty folder (cold), then again with that cache (warm)
  case a    time to solution: a run from t = 0 to t = 0.1 s with frames written at the
            dam-break default interval (0.02 s): wall seconds, and the frame-writing
            share of that run, measured (frame seconds / run seconds)
  frames    every measurement also times FrameWriter.write on its state and estimates
            the share at the default interval: write_s / 0.02 s per simulated second
            against loop seconds per simulated second (marked "est")
  --stability  case a to t = 2 s: finite or not, and the surge-front position

Machine load (other processes) changes throughput; the yardstick is measured next to
each measurement so the efficiency ratio holds, and the load average is reported.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
YARDSTICK = Path("/work/shared/tools/yardstick.py")
DEFAULT_CASE = ROOT / "cases" / "dam_break_2d.yaml"
RESULT_TAG = "BENCH_RESULT "
YS_KEY = "particle_steps_per_s"  # the yardstick's throughput field
FRAME_INTERVAL = 0.02  # dam-break default output interval [simulated s]
FRAME_FIELDS = ["velocity", "pressure", "density", "material"]
G = 9.81
PHASES = (
    "neighbours",
    "fluid",
    "walls",
    "heat",
    "rheology",
    "solid",
    "damage",
    "rigid",
    "grains",
    "bubbles",
    "integrate",
    "reorder",
)
PHASE_LABELS = {
    "neighbours": "neighbour search",
    "fluid": "rates (fluid)",
    "walls": "boundaries (walls)",
    "heat": "heat (conduction)",
    "rheology": "viscosity laws",
    "solid": "solids (stress, contact)",
    "damage": "damage (flaws, growth)",
    "rigid": "rigid bodies (forces, contact)",
    "grains": "grain coupling (sample, drag, reaction)",
    "bubbles": "bubble coupling (sample, drag, reaction)",
    "integrate": "integration (with the grains' sub-steps)",
    "reorder": "reorder",
    "other": "other (dt, exits, python)",
}

# ---------------------------------------------------------------------------- cases


def _water(sound_speed: float, viscosity: float) -> dict:
    return {
        "type": "fluid",
        "density": 1000.0,
        "viscosity": viscosity,
        "sound_speed": sound_speed,
        "eos": {"gamma": 7.0},
    }


def case_a(dx: float, end: float = 2.0) -> dict:
    """2D dam break, PySPH geometry: 1 x 2 m column in a 4 x 4 m tank."""
    height = 2.0
    c = 10.0 * math.sqrt(2.0 * G * height)
    return {
        "name": "bench_dam_break_2d",
        "description": "benchmark case a: 2D dam break (PySPH geometry)",
        "dimensions": 2,
        "domain": {"min": [-0.1, -0.1], "max": [4.1, 4.5]},
        "particles": {"spacing": dx, "smoothing_ratio": 1.3, "kernel": "wendland_c2"},
        "gravity": [0.0, -G],
        "materials": {"water": _water(c, 0.0)},
        "bodies": [
            {
                "name": "column",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": [0.0, 0.0], "max": [1.0, height]},
                "initial": {"hydrostatic": True},
            },
            {
                "name": "tank",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0], "max": [4.0, 4.0]},
                "open_faces": ["+y"],
                "boundary": {"method": "dynamic_particles"},
            },
        ],
        "time": {"end": end, "cfl": 0.25},
        "output": {"interval": FRAME_INTERVAL, "fields": FRAME_FIELDS},
        "numerics": {"artificial_viscosity": 0.1, "integrator": "symplectic", "shifting": 0.0},
    }


def case_n(dx: float, end: float = 2.0) -> dict:
    """Case a as a user writes it: the default scheme (module docstring)."""
    data = case_a(dx, end)
    data["name"] = "bench_dam_break_2d_defaults"
    data["description"] = "benchmark case n: case a at the default scheme"
    data["particles"] = {"spacing": dx}
    data["materials"]["water"]["viscosity"] = 1.0e-3
    del data["bodies"][1]["boundary"]
    del data["numerics"]
    return data


def case_k(dx: float, end: float = 2.0) -> dict:
    """Case n without particle shifting; case n against it gives the cost of shifting
    (physics/shifting.py)."""
    data = case_n(dx, end)
    data["name"] = "bench_dam_break_2d_no_shifting"
    data["description"] = "benchmark case k: case n without particle shifting"
    data["numerics"] = {"shifting": 0.0}
    return data


def case_j(dx: float, end: float = 2.0) -> dict:
    """Case n with delta-SPH's renormalised pressure gradient; against case n, the cost
    of its pass (physics/fluid.py)."""
    data = case_n(dx, end)
    data["name"] = "bench_dam_break_2d_renormalised_diffusion"
    data["description"] = "benchmark case j: case n with renormalised delta-SPH"
    data["numerics"] = {"density_diffusion_correction": "renormalised"}
    return data


def case_h(dx: float, end: float = 2.0) -> dict:
    """Case a with heat on: the water carries heat (k = 0.6 W/m/K, c = 4180 J/kg/K), the
    column starts at 350 K and the tank's walls are held at 300 K, so conduction runs in
    the fluid and through the walls (physics/thermal.py). Against case a it gives the
    cost of the heat module."""
    data = case_a(dx, end)
    data["name"] = "bench_dam_break_2d_heat"
    data["description"] = "benchmark case h: case a with heat (held walls)"
    data["materials"]["water"]["thermal"] = {"conductivity": 0.6, "specific_heat": 4180.0}
    data["bodies"][0]["initial"]["temperature"] = 350.0
    data["bodies"][1]["thermal"] = {"temperature": 300.0}
    return data


def case_m(dx: float, end: float = 2.0) -> dict:
    """Case a on mDBC walls; against case a it gives the cost of mDBC."""
    data = case_a(dx, end)
    data["name"] = "bench_dam_break_2d_mdbc"
    data["description"] = "benchmark case m: case a on mDBC walls"
    data["bodies"][1]["boundary"]["method"] = "mdbc"
    return data


def case_r(dx: float, end: float = 2.0) -> dict:
    """Case a with a floating box resting on the floor in the surge's path (module
    docstring); against case a it gives the cost of the rigid module."""
    data = case_a(dx, end)
    data["name"] = "bench_dam_break_2d_rigid"
    data["description"] = "benchmark case r: case a with a floating box"
    data["bodies"].append(
        {
            "name": "box",
            "role": "rigid",
            "shape": {"type": "box", "min": [2.5, 0.0], "max": [2.9, 0.4]},
            "density": 500.0,
        }
    )
    return data


def case_b(dx: float, end: float = 1.0) -> dict:
    """3D SPHERIC benchmark 2: dam break on a box obstacle."""
    height = 0.55
    c = 10.0 * math.sqrt(2.0 * G * height)
    oy = 0.5 * (1.0 - 0.403)
    return {
        "name": "bench_spheric2_3d",
        "description": "benchmark case b: SPHERIC benchmark 2 (3D dam break on an obstacle)",
        "dimensions": 3,
        "domain": {"min": [-0.1, -0.1, -0.1], "max": [3.32, 1.1, 1.3]},
        "particles": {"spacing": dx, "smoothing_ratio": 1.3, "kernel": "wendland_c2"},
        "gravity": [0.0, 0.0, -G],
        "materials": {"water": _water(c, 1.0e-3)},
        "bodies": [
            {
                "name": "column",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": [1.992, 0.0, 0.0], "max": [3.22, 1.0, height]},
                "initial": {"hydrostatic": True},
            },
            {
                "name": "tank",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0, 0.0], "max": [3.22, 1.0, 1.0]},
                "open_faces": ["+z"],
            },
            {
                "name": "obstacle",
                "role": "wall",
                "fluid_side": "outside",
                "shape": {
                    "type": "box",
                    "min": [0.6635, oy, 0.0],
                    "max": [0.8245, oy + 0.403, 0.161],
                },
            },
        ],
        "time": {"end": end, "cfl": 0.25},
        "output": {"interval": FRAME_INTERVAL, "fields": FRAME_FIELDS},
        "numerics": {"artificial_viscosity": 0.1, "integrator": "symplectic", "shifting": 0.0},
    }


def case_c(dx: float, end: float = 1.0) -> dict:
    """3D tank for scaling: a 0.6 x 1 x 0.8 m water block in a 1 m cube tank."""
    height = 0.8
    c = 10.0 * math.sqrt(2.0 * G * height)
    return {
        "name": "bench_tank_3d",
        "description": "benchmark case c: 3D tank (scaling)",
        "dimensions": 3,
        "domain": {"min": [-0.1, -0.1, -0.1], "max": [1.1, 1.1, 1.3]},
        "particles": {"spacing": dx, "smoothing_ratio": 1.3, "kernel": "wendland_c2"},
        "gravity": [0.0, 0.0, -G],
        "materials": {"water": _water(c, 1.0e-3)},
        "bodies": [
            {
                "name": "block",
                "role": "fluid",
                "material": "water",
                "shape": {"type": "box", "min": [0.0, 0.0, 0.0], "max": [0.6, 1.0, height]},
                "initial": {"hydrostatic": True},
            },
            {
                "name": "tank",
                "role": "wall",
                "shape": {"type": "box", "min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 1.0]},
                "open_faces": ["+z"],
            },
        ],
        "time": {"end": end, "cfl": 0.25},
        "output": {"interval": FRAME_INTERVAL, "fields": FRAME_FIELDS},
        "numerics": {"artificial_viscosity": 0.1, "integrator": "symplectic", "shifting": 0.0},
    }


def case_g(dx: float, end: float = 1.0, grains: int = 10_000) -> dict:
    """Case c with ``grains`` glass grains of 5 mm (E = 1e7 Pa) at random in the water
    block's upper half: the coupled step (physics/dispersed.py, the ``grains`` phase:
    sampling, drag and reaction) against the rest of the step (the fluid's, and the
    grains' own sub-steps, which run in ``integrate``)."""
    data = case_c(dx, end)
    data["name"] = "bench_tank_3d_grains"
    data["description"] = "benchmark case g: case c with grains"
    data["materials"]["glass"] = {
        "type": "grain",
        "density": 2500.0,
        "youngs_modulus": 1.0e7,
        "poisson_ratio": 0.3,
        "restitution": 0.5,
        "friction": 0.3,
    }
    data["bodies"].append(
        {
            "name": "grains",
            "role": "grains",
            "material": "glass",
            "shape": {"type": "box", "min": [0.0, 0.0, 0.4], "max": [0.6, 1.0, 0.8]},
            "count": grains,
            "diameter": 0.005,
            "seed": 1,
        }
    )
    return data


def case_p(dx: float, end: float = 1.0, bubbles: int = 10_000) -> dict:
    """Case c with ``bubbles`` air bubbles of 2 mm, all born at rest in the first step
    (an emitter of ``bubbles`` / 1 ns for 1 ns) in the water block's lower part: the
    coupled step and the bubbles' share of it (the ``bubbles`` phase and the module's
    ``correct``, which ``measure`` times apart)."""
    data = case_c(dx, end)
    data["name"] = "bench_tank_3d_bubbles"
    data["description"] = "benchmark case p: case c with bubbles"
    data["bubbles"] = {
        "gas": {"density": 1.2, "surface_tension": 0.0728},
        "drag": "tomiyama_pure",
        "emitters": [
            {
                "name": "burst",
                "region": {"type": "box", "min": [0.05, 0.05, 0.05], "max": [0.55, 0.95, 0.35]},
                "rate": bubbles / 1.0e-9,
                "diameter": 0.002,
                "stop": 1.0e-9,
            }
        ],
        "coalescence": True,
        "seed": 1,
    }
    return data


def _time_bubble_correct(sim) -> None:
    """Time the bubble module's ``correct`` (inside the loop's ``integrate`` phase) into
    ``sim.timers["bubbles_correct"]``, cleared with the loop's timers."""
    module = sim.module("bubbles")
    if module is None:
        return
    plain = module.correct

    def timed(s, dt):
        ts = time.perf_counter()
        plain(s, dt)
        s.timers["bubbles_correct"] += time.perf_counter() - ts

    module.correct = timed


def _cube(dx: float, end: float, material: dict, velocity: list[str]) -> dict:
    """A 0.12 m cube of ``material`` moving with ``velocity`` about its centre, alone."""
    return {
        "dimensions": 3,
        "domain": {"min": [-0.1, -0.1, -0.1], "max": [0.22, 0.22, 0.22]},
        "particles": {"spacing": dx, "smoothing_ratio": 1.3, "kernel": "wendland_c2"},
        "gravity": [0.0, 0.0, 0.0],
        "materials": {"block": material},
        "bodies": [
            {
                "name": "cube",
                "role": material["type"],
                "material": "block",
                "shape": {"type": "box", "min": [0.0, 0.0, 0.0], "max": [0.12, 0.12, 0.12]},
                "initial": {"velocity": velocity},
            }
        ],
        "time": {"end": end, "cfl": 0.25},
        "output": {"interval": end, "fields": FRAME_FIELDS},
    }


def case_s(dx: float, end: float = 1.0e-3) -> dict:
    """3D elastoplastic steel cube, spinning, shearing and compressing (docstring)."""
    steel = {
        "type": "solid",
        "density": 7850.0,
        "youngs_modulus": 2.0e11,
        "poisson_ratio": 0.3,
        "plasticity": {"yield_stress": 2.5e8, "hardening": 1.0e9},
    }
    data = _cube(dx, end, steel, ["50*(y-0.06)", "-50*(x-0.06) + 20*(z-0.06)", "-100*(z-0.06)"])
    data["name"] = "bench_solid_cube_3d"
    data["description"] = "benchmark case s: 3D elastoplastic cube"
    return data


def case_e(dx: float, end: float = 1.0e-3) -> dict:
    """Case s with a totals probe, so the solid pass integrates the internal energy."""
    data = case_s(dx, end)
    data["probes"] = [{"name": "energy", "type": "totals", "interval": end}]
    data["name"] = "bench_solid_cube_energy_3d"
    data["description"] = "benchmark case e: case s with its internal energy"
    return data


def case_d(dx: float, end: float = 1.0e-3) -> dict:
    """Case s with Grady-Kipp damage on the steel (docstring)."""
    data = case_s(dx, end)
    data["materials"]["block"]["damage"] = {"weibull_k": 1.0e30, "weibull_m": 6.0}
    data["name"] = "bench_damaged_cube_3d"
    data["description"] = "benchmark case d: case s with brittle damage"
    return data


def case_f(dx: float, end: float = 1.0) -> dict:
    """Case s as water: the fluid pass on the same lattice."""
    data = _cube(dx, end, _water(20.0, 1.0e-3), ["y-0.06", "-(x-0.06)", "0.0"])
    data["name"] = "bench_fluid_cube_3d"
    data["description"] = "benchmark case f: case s as water"
    data["numerics"] = {"shifting": 0.0}
    return data


CASE_BUILDERS = {
    "a": case_a,
    "n": case_n,
    "k": case_k,
    "j": case_j,
    "m": case_m,
    "h": case_h,
    "r": case_r,
    "b": case_b,
    "c": case_c,
    "g": case_g,
    "p": case_p,
    "s": case_s,
    "e": case_e,
    "d": case_d,
    "f": case_f,
}
#: the cases in two dimensions
TWO_D_CASES = ("a", "n", "k", "j", "m", "h", "r")
CASE_TITLES = {
    "a": "2D dam break (PySPH)",
    "n": "2D dam break, default scheme",
    "k": "2D dam break, default scheme without shifting",
    "j": "2D dam break, default scheme, renormalised delta-SPH",
    "m": "2D dam break on mDBC walls",
    "h": "2D dam break with heat",
    "r": "2D dam break with a floating box",
    "b": "3D SPHERIC bm 2",
    "c": "3D tank (scaling)",
    "g": "3D tank with 10^4 grains (coupling)",
    "p": "3D tank with 10^4 bubbles (coupling)",
    "s": "3D elastoplastic cube",
    "e": "3D elastoplastic cube with its internal energy",
    "d": "3D damaged cube (case s, brittle)",
    "f": "3D fluid cube (case s as water)",
}

#: (case, label, dx, particles when calibrated) per mode; the labels name the target
#: particle count; the counts size the yardstick run made before each measurement
SIZES = {
    "full": {
        "a": [("a", "dx=0.01", 0.01, 23_618)],
        "n": [("n", "dx=0.01", 0.01, 23_618)],
        "k": [("k", "dx=0.01", 0.01, 23_618)],
        "j": [("j", "dx=0.01", 0.01, 23_618)],
        "m": [("m", "dx=0.01", 0.01, 23_618)],
        "h": [("h", "dx=0.01", 0.01, 23_618)],
        "r": [("r", "dx=0.01", 0.01, 24_062)],
        "b": [("b", "~300k", 0.016, 309_595)],
        "c": [
            ("c", "~30k", 0.032, 31_480),
            ("c", "~300k", 0.013, 314_191),
            ("c", "~1M", 0.0085, 1_004_996),
        ],
        "g": [("g", "1e5 fluid, 1e4 grains", 0.0169, 130_000)],
        "p": [("p", "1e5 fluid, 1e4 bubbles", 0.0169, 130_000)],
        "s": [("s", "dx=0.004", 0.004, 27_000)],
        "e": [("e", "dx=0.004", 0.004, 27_000)],
        "d": [("d", "dx=0.004", 0.004, 27_000)],
        "f": [("f", "dx=0.004", 0.004, 27_000)],
    },
    "quick": {
        "a": [("a", "dx=0.02", 0.02, 6_818)],
        "n": [("n", "dx=0.02", 0.02, 6_818)],
        "k": [("k", "dx=0.02", 0.02, 6_818)],
        "j": [("j", "dx=0.02", 0.02, 6_818)],
        "m": [("m", "dx=0.02", 0.02, 6_818)],
        "h": [("h", "dx=0.02", 0.02, 6_818)],
        "r": [("r", "dx=0.02", 0.02, 7_022)],
        "b": [("b", "~40k", 0.038, 39_200)],
        "c": [("c", "~30k", 0.032, 31_480), ("c", "~100k", 0.02, 101_208)],
        "g": [("g", "~30k", 0.032, 31_480)],
        "p": [("p", "~30k", 0.032, 31_480)],
        "s": [("s", "dx=0.006", 0.006, 8_000)],
        "e": [("e", "dx=0.006", 0.006, 8_000)],
        "d": [("d", "dx=0.006", 0.006, 8_000)],
        "f": [("f", "dx=0.006", 0.006, 8_000)],
    },
}

# ---------------------------------------------------------------------------- helpers


def peak_rss_bytes() -> int:
    """Peak resident set size of this process [bytes] (ru_maxrss is KiB on Linux)."""
    import resource

    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(rss if sys.platform == "darwin" else rss * 1024)


def current_rss_bytes() -> int | None:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return None


def _set_threads(threads: int) -> int:
    import numba

    limit = numba.config.NUMBA_NUM_THREADS
    if threads > limit:
        raise ValueError(f"{threads} threads requested, numba allows at most {limit} here")
    numba.set_num_threads(threads)
    return numba.get_num_threads()


def _threading_layer() -> str | None:
    import numba

    try:
        return numba.threading_layer()
    except ValueError:  # no parallel region ran yet
        return None


def _front(state) -> float | None:
    x = state.fluid["x"]
    return float(x[:, 0].max()) if len(x) else None


def _finite(state) -> bool:
    import numpy as np

    fluid = state.fluid
    return bool(
        np.isfinite(fluid["x"]).all()
        and np.isfinite(fluid["v"]).all()
        and np.isfinite(fluid["rho"]).all()
    )


def _time_frame_write(sim, repeats: int = 2) -> float:
    """Mean seconds of one FrameWriter.write of the current state (to a temp folder)."""
    from sphcli.io.frames import FrameWriter

    with tempfile.TemporaryDirectory(prefix="sphbench_frames_") as tmp:
        writer = FrameWriter(tmp, "bench", FRAME_FIELDS)
        writer.frames_dir.mkdir(parents=True, exist_ok=True)
        t0 = time.perf_counter()
        for _ in range(repeats):
            writer.write(sim.state)
        return (time.perf_counter() - t0) / repeats


def build(spec: dict):
    """A Simulation for a case spec {"case": "a"|"b"|"c", "dx": float}."""
    from sphcli.case import case_from_dict
    from sphcli.setup import build_simulation

    data = CASE_BUILDERS[spec["case"]](float(spec["dx"]), **spec.get("case_args", {}))
    return build_simulation(case_from_dict(data, source=f"<bench case {spec['case']}>"))


# ---------------------------------------------------------------------------- measurement


def measure(
    spec: dict,
    threads: int = 1,
    steps: int | None = None,
    target_seconds: float = 8.0,
    warmup: int = 3,
    min_steps: int = 5,
    max_steps: int = 20000,
    frame_write: bool = True,
) -> dict:
    """One in-process measurement of ``sim.step()`` on a benchmark case.

    ``steps`` None: the loop runs until ``target_seconds`` have passed (at least
    ``min_steps``, at most ``max_steps``). Returns a JSON-able dict; a divergence is reported in
    ``error`` with the step where it happened, not raised.
    """
    from sphcli.solver.simulation import Diverged

    rss_start = peak_rss_bytes()
    threads_used = _set_threads(threads)
    rec: dict = {
        "case": spec["case"],
        "dx": spec["dx"],
        "threads": threads_used,
        "error": None,
    }
    t0 = time.perf_counter()
    sim = build(spec)
    _time_bubble_correct(sim)
    rec["build_seconds"] = time.perf_counter() - t0
    st = sim.state
    rec["dimensions"] = st.dim
    rec["fluid_particles"] = len(st.fluid)
    rec["wall_particles"] = len(st.wall)
    rec["particles"] = st.particle_count()
    rec["rss_after_build_bytes"] = current_rss_bytes()
    # warm-up: the first step compiles (or loads from the cache) what the build did not
    step_times = []
    try:
        for _ in range(max(1, warmup)):
            ts = time.perf_counter()
            sim.step()
            step_times.append(time.perf_counter() - ts)
    except Diverged as exc:
        rec["error"] = f"diverged in warm-up at step {st.step}: {exc}"
        return _finish(rec, sim, rss_start)
    except Exception as exc:  # noqa: BLE001 - reported, not hidden
        rec["error"] = f"{type(exc).__name__} in warm-up at step {st.step}: {exc}"
        return _finish(rec, sim, rss_start)
    rec["first_step_seconds"] = step_times[0]
    sim.timers.clear()
    time0, step0 = st.time, st.step
    psteps = 0
    # fixed ``steps``, or as many as fit in ``target_seconds`` (at least ``min_steps``)
    limit = steps if steps is not None else max_steps
    per_step: list[float] = []
    cpu0 = time.process_time()
    t0 = time.perf_counter()
    try:
        for k in range(limit):
            psteps += st.particle_count()
            ts = time.perf_counter()
            sim.step()
            per_step.append(time.perf_counter() - ts)
            if steps is None and k + 1 >= min_steps and time.perf_counter() - t0 >= target_seconds:
                break
    except Diverged as exc:
        rec["error"] = f"diverged at step {st.step} (t = {st.time:.6g} s): {exc}"
    except Exception as exc:  # noqa: BLE001
        rec["error"] = f"{type(exc).__name__} at step {st.step} (t = {st.time:.6g} s): {exc}"
    loop = time.perf_counter() - t0
    cpu = time.process_time() - cpu0
    done = st.step - step0
    rec["cpu_seconds"] = cpu
    # 1.0: every thread had a core for the whole loop; much less: the machine is busy
    rec["cpu_utilisation"] = cpu / (loop * threads_used) if loop > 0 else None
    rec["steps"] = done
    rec["loop_seconds"] = loop
    rec["particle_steps"] = psteps
    rec["simulated_seconds"] = st.time - time0
    rec["dt_last"] = st.dt
    rec["particle_steps_per_second"] = psteps / loop if loop > 0 and done else None
    rec["seconds_per_particle_step"] = loop / psteps if psteps and done else None
    if per_step:
        # the fastest tenth of the steps: what an undisturbed machine gives (diagnostic)
        fast = sorted(per_step)[: max(1, len(per_step) // 10)]
        rec["step_seconds_median"] = sorted(per_step)[len(per_step) // 2]
        rec["step_seconds_fastest_tenth"] = sum(fast) / len(fast)
        rec["particle_steps_per_second_fastest_tenth"] = (
            psteps / len(per_step) / rec["step_seconds_fastest_tenth"]
        )
    if "bubbles_x" in st.extra:
        rec["bubbles"] = len(st.extra["bubbles_x"])
        rec["bubble_correct_seconds"] = float(sim.timers.get("bubbles_correct", 0.0))
    timers = {k: float(sim.timers.get(k, 0.0)) for k in PHASES}
    timers["other"] = max(0.0, loop - sum(timers.values()))
    rec["breakdown"] = {
        k: {
            "seconds": s,
            "fraction": s / loop if loop > 0 else None,
            "us_per_particle_step": 1e6 * s / psteps if psteps else None,
        }
        for k, s in timers.items()
    }
    rec["finite"] = _finite(st)
    rec["threading_layer"] = _threading_layer()
    rec["left_domain"] = int(st.counters.get("left_domain", 0))
    if frame_write and rec["error"] is None and done:
        write_s = _time_frame_write(sim)
        rec["frame_write_seconds"] = write_s
        sim_s = rec["simulated_seconds"]
        if sim_s > 0:
            frames_cost = write_s / FRAME_INTERVAL  # frame seconds per simulated second
            loop_cost = loop / sim_s  # loop seconds per simulated second
            rec["frame_share"] = frames_cost / (frames_cost + loop_cost)
            rec["frame_share_method"] = (
                f"estimated: one FrameWriter.write x 1/{FRAME_INTERVAL} frames per simulated s"
                " against loop seconds per simulated s"
            )
    rec = _finish(rec, sim, rss_start)  # memory first: the yardstick below allocates too
    if rec["error"] is None and done:
        rec["interleaved"] = interleaved(sim, rec["particles"], 0.5 * target_seconds)
    return rec


class InProcessYardstick:
    """The yardstick's step (build_cells, eos, rates, update of /work/shared/tools/
    yardstick.py, as its ``main`` sets them up) on side**dim particles, in this process."""

    def __init__(self, dim: int, particles: int):
        import numpy as np

        # Registered in sys.modules before it runs: numba's on-disk cache (shared with
        # the subprocess runs, in /work/shared/tools/__pycache__) records the module of
        # each function, and one it cannot import again ("<dynamic>", for a module
        # missing from sys.modules) makes every later process fail to load the cache.
        ys = sys.modules.get("yardstick")
        if ys is None:
            spec = importlib.util.spec_from_file_location("yardstick", YARDSTICK)
            ys = importlib.util.module_from_spec(spec)
            sys.modules["yardstick"] = ys
            spec.loader.exec_module(ys)
        self.ys = ys
        side = max(4, round(particles ** (1.0 / dim)))
        dx = 1.0 / side
        self.h = 1.3 * dx
        g = np.linspace(0.5 * dx, 1.0 - 0.5 * dx, side)
        x = np.stack([a.ravel() for a in np.meshgrid(*([g] * dim), indexing="ij")], axis=1)
        x += np.random.default_rng(1).uniform(-0.05 * dx, 0.05 * dx, x.shape)
        self.n = n = x.shape[0]
        self.cell = 2.0 * self.h
        self.lo = x.min(axis=0) - 1e-9
        self.ncell = np.ceil((x.max(axis=0) - self.lo) / self.cell).astype(np.int64) + 1
        _, _, order = ys.build_cells(x, self.lo, 1.0 / self.cell, self.ncell)
        self.x = x[order].copy()
        self.v = np.zeros_like(x)
        self.rho = np.full(n, 1000.0)
        self.m = np.full(n, 1000.0 * dx**dim)
        self.drho = np.zeros(n)
        self.acc = np.zeros_like(x)
        self.nnb = np.zeros(n, np.int64)
        self.pr = np.zeros(n)
        self.rates = ys.rates2d if dim == 2 else ys.rates3d
        self.step()  # compile or load from the cache

    def step(self) -> None:
        ys = self.ys
        cid, start, order = ys.build_cells(self.x, self.lo, 1.0 / self.cell, self.ncell)
        ys.eos(self.rho, self.pr, 20.0, 1000.0, 7.0)
        self.rates(
            self.x, self.v, self.rho, self.pr, self.m, start, order, cid, self.ncell,
            self.h, 20.0, 1000.0, 7.0, 0.01, -9.81, self.drho, self.acc, self.nnb,
        )  # fmt: skip
        ys.update(self.x, self.v, self.rho, self.drho, self.acc, 1e-6)


def interleaved(sim, particles: int, target_seconds: float) -> dict:
    """Efficiency from alternating single steps: one of the yardstick's, one of ours,
    until ``target_seconds``. Both see the same machine load, moment by moment, so the
    ratio holds on a busy machine where a yardstick run before and after can miss a
    burst of load between them."""
    yard = InProcessYardstick(sim.state.dim, particles)
    ours_s = theirs_s = 0.0
    ours_ps = theirs_ps = 0
    steps = 0
    t0 = time.perf_counter()
    while steps < 5 or time.perf_counter() - t0 < target_seconds:
        ts = time.perf_counter()
        yard.step()
        tm = time.perf_counter()
        n = sim.state.particle_count()
        sim.step()
        te = time.perf_counter()
        theirs_s += tm - ts
        ours_s += te - tm
        theirs_ps += yard.n
        ours_ps += n
        steps += 1
    ours = ours_ps / ours_s
    theirs = theirs_ps / theirs_s
    return {
        "steps": steps,
        "yardstick_particles": yard.n,
        "particle_steps_per_second": ours,
        "yardstick_particle_steps_per_second": theirs,
        "efficiency": ours / theirs,
    }


def _finish(rec: dict, sim, rss_start: int) -> dict:
    rec["rss_start_bytes"] = rss_start
    rec["peak_rss_bytes"] = peak_rss_bytes()
    n = rec.get("particles") or 0
    rec["bytes_per_particle"] = rec["peak_rss_bytes"] / n if n else None
    rec["bytes_per_particle_above_start"] = (rec["peak_rss_bytes"] - rss_start) / n if n else None
    return rec


def time_to_solution(spec: dict, threads: int, end: float = 0.1) -> dict:
    """Run case ``spec`` from t = 0 to ``end`` with frames at FRAME_INTERVAL.

    The kernels are compiled first on a coarse copy of the case (same types), so the
    wall time is that of the run itself; frames are written when due as the runner
    does (t = 0, then every interval). Reports wall seconds and the measured
    frame-writing share.
    """
    from sphcli.io.frames import FrameWriter
    from sphcli.solver.simulation import Diverged

    _set_threads(threads)
    warm = build({"case": spec["case"], "dx": 0.1})  # coarse copy: compiles the same types
    for _ in range(2):
        warm.step()
    t0 = time.perf_counter()
    sim = build(spec)
    build_s = time.perf_counter() - t0
    st = sim.state
    rec = {
        "case": spec["case"],
        "dx": spec["dx"],
        "threads": threads,
        "particles": st.particle_count(),
        "end": end,
        "build_seconds": build_s,
        "error": None,
    }
    frame_s = 0.0
    frames = 0
    with tempfile.TemporaryDirectory(prefix="sphbench_tts_") as tmp:
        writer = FrameWriter(tmp, "bench", FRAME_FIELDS)
        next_frame = [0.0]

        def write_due(t: float) -> None:
            nonlocal frame_s, frames
            if t + 1e-9 * FRAME_INTERVAL >= next_frame[0]:
                f0 = time.perf_counter()
                writer.write(st)
                frame_s += time.perf_counter() - f0
                frames += 1
                next_frame[0] = (math.floor(t / FRAME_INTERVAL * (1 + 1e-12) + 1e-9) + 1) * (
                    FRAME_INTERVAL
                )

        t0 = time.perf_counter()
        try:
            write_due(st.time)
            sim.run(end, lambda info: write_due(info.time))
        except Diverged as exc:
            rec["error"] = f"diverged at step {st.step} (t = {st.time:.6g} s): {exc}"
        wall = time.perf_counter() - t0
    rec.update(
        wall_seconds=wall,
        frame_seconds=frame_s,
        frames=frames,
        frame_share=frame_s / wall if wall > 0 else None,
        frame_share_method=f"measured: {frames} frames at {FRAME_INTERVAL} s interval, "
        "frame seconds / run seconds",
        steps=st.step,
        time_reached=st.time,
        finite=_finite(st),
        front_x=_front(st),
        particle_steps_per_second=rec["particles"] * st.step / wall if wall > 0 else None,
    )
    return rec


def _outside_tank(state) -> int:
    """Fluid particles of case a outside the tank's interior [0, 4] x [0, 4+) (leaks)."""
    x = state.fluid["x"]
    return int(((x[:, 0] < 0.0) | (x[:, 0] > 4.0) | (x[:, 1] < 0.0)).sum())


def stability(spec: dict, threads: int, end: float = 2.0) -> dict:
    """Run case ``spec`` (a) to ``end``: finite or not, the surge front, leaks."""
    import numpy as np

    from sphcli.solver.simulation import Diverged

    _set_threads(threads)
    sim = build({**spec, "case_args": {"end": end}})
    st = sim.state
    rec = {"case": spec["case"], "dx": spec["dx"], "threads": threads, "end": end}
    rec["particles"] = st.particle_count()
    marks = []
    next_mark = [0.25]
    t0 = time.perf_counter()

    def observer(info) -> bool:
        if info.time >= next_mark[0] - 1e-12:
            next_mark[0] += 0.25
            marks.append(
                {
                    "t": info.time,
                    "step": info.step,
                    "front_x": _front(st),
                    "fluid_particles": len(st.fluid),
                    "left_domain": int(st.counters.get("left_domain", 0)),
                    "fluid_outside_tank": _outside_tank(st),
                }
            )
            print(
                f"  stability: t = {info.time:.3f} s, step {info.step}, front x = "
                f"{_front(st):.3f} m, {time.perf_counter() - t0:.0f} s wall",
                file=sys.stderr,
                flush=True,
            )
        return True

    error = None
    try:
        sim.run(end, observer)
    except Diverged as exc:
        error = str(exc)
    rec.update(
        wall_seconds=time.perf_counter() - t0,
        steps=st.step,
        time_reached=st.time,
        finite=error is None and _finite(st),
        error=error,
        front_x=_front(st),
        front_history=marks,
        left_domain=int(st.counters.get("left_domain", 0)),
        fluid_outside_tank=_outside_tank(st),
        max_speed=float(np.sqrt((st.fluid["v"] ** 2).sum(axis=1)).max()) if len(st.fluid) else None,
    )
    return rec


def prime(threads: int) -> dict:
    """Compile (or load) the 2D and 3D kernels on coarse cases, filling the numba cache,
    so that the measurements load them instead of compiling (compilation would also
    inflate their peak RSS)."""
    _set_threads(threads)
    out = {}
    for key, dx in (("a", 0.1), ("b", 0.1), ("s", 0.03)):
        t0 = time.perf_counter()
        sim = build({"case": key, "dx": dx})
        for _ in range(2):
            sim.step()
        out[key] = time.perf_counter() - t0
    return out


def startup_child(case_path: str, t_launch: float, threads: int) -> dict:
    """Load the default case, build it and do one step; times since ``t_launch``."""
    t_imp = time.time()
    _set_threads(threads)
    from sphcli.case import load_case
    from sphcli.setup import build_simulation

    t_loaded = time.time()
    case = load_case(case_path)
    t_case = time.time()
    sim = build_simulation(case)
    t_built = time.time()
    sim.step()
    t_step = time.time()
    return {
        "to_first_step_seconds": t_step - t_launch,
        "interpreter_seconds": t_imp - t_launch,
        "import_seconds": t_loaded - t_imp,
        "load_case_seconds": t_case - t_loaded,
        "build_seconds": t_built - t_case,
        "first_step_seconds": t_step - t_built,
        "particles": sim.state.particle_count(),
    }


# ---------------------------------------------------------------------------- subprocesses


def _run_child(args: list[str], env: dict | None = None, timeout: float = 3600.0) -> dict:
    cmd = [sys.executable, str(Path(__file__).resolve()), *args]
    try:
        proc = subprocess.run(
            cmd, capture_output=True, text=True, env=env, timeout=timeout, cwd=str(ROOT)
        )
    except subprocess.TimeoutExpired:
        return {"error": f"timed out after {timeout:.0f} s: {' '.join(args)}"}
    for line in reversed(proc.stdout.splitlines()):
        if line.startswith(RESULT_TAG):
            return json.loads(line[len(RESULT_TAG) :])
    tail = (proc.stderr or proc.stdout).strip().splitlines()[-15:]
    return {"error": f"child exited with status {proc.returncode}: " + "\n".join(tail)}


def run_measurement(spec: dict, threads: int, target_seconds: float, timeout: float) -> dict:
    payload = json.dumps({"spec": spec, "threads": threads, "target_seconds": target_seconds})
    return _run_child(["--child", "measure", payload], timeout=timeout)


def run_yardstick(
    dim: int, particles: int, threads: int, target_seconds: float, expected: float | None = None
) -> dict:
    """The yardstick at about ``particles`` (side**dim) on ``threads``, ~target_seconds.

    ``expected``: a throughput guess [particle-steps/s] for choosing its step count
    (ours, just measured); default a conservative figure for this kind of machine.
    """
    side = max(4, round(particles ** (1.0 / dim)))
    n = side**dim
    guess = expected or (2.0e6 if dim == 2 else 0.3e6) * threads
    steps = int(min(20000, max(3, round(target_seconds * guess / n))))
    cmd = [sys.executable, str(YARDSTICK), str(dim), str(side), str(steps), str(threads)]
    rec = {"dim": dim, "side": side, "particles": n, "steps": steps, "threads": threads}
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    except subprocess.TimeoutExpired:
        rec["error"] = "yardstick timed out"
        return rec
    line = next((ln for ln in proc.stdout.splitlines() if "particle_steps_per_s=" in ln), None)
    if proc.returncode != 0 or line is None:
        rec["error"] = f"yardstick failed ({proc.returncode}): {proc.stderr.strip()[-500:]}"
        return rec
    rec["line"] = line.strip()
    for key, value in re.findall(r"(\w+)=([^\s]+)", line):
        try:
            rec[key] = float(value) if "." in value or "e" in value else int(value)
        except ValueError:
            rec[key] = value
    return rec


def run_startup(threads: int) -> dict:
    """Cold (empty NUMBA_CACHE_DIR) and warm start of the default case."""
    out: dict = {"case": str(DEFAULT_CASE.relative_to(ROOT)), "threads": threads}
    with tempfile.TemporaryDirectory(prefix="sphbench_numba_cache_") as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for label in ("cold", "warm"):
            t_launch = time.time()
            p0 = time.perf_counter()
            res = _run_child(
                ["--child", "startup", json.dumps([str(DEFAULT_CASE), t_launch, threads])],
                env=env,
                timeout=900,
            )
            res["process_seconds"] = time.perf_counter() - p0
            out[label] = res
    return out


# ---------------------------------------------------------------------------- report


def _fmt(value, spec: str = ".3g", none: str = "-") -> str:
    if value is None:
        return none
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return format(value, spec)


def table(headers: list[str], rows: list[list[str]], indent: str = "  ") -> str:
    widths = [len(h) for h in headers]
    for row in rows:
        for i, cell in enumerate(row):
            widths[i] = max(widths[i], len(cell))

    def line(cells):
        return indent + "  ".join(
            c.ljust(w) if i == 0 else c.rjust(w)
            for i, (c, w) in enumerate(zip(cells, widths, strict=True))
        )

    out = [line(headers), indent + "  ".join("-" * w for w in widths)]
    out += [line(r) for r in rows]
    return "\n".join(out)


def _mps(x) -> str:
    return _fmt(None if x is None else x / 1e6, ".3f")


def report(result: dict) -> str:
    recs = result["records"]
    parts = []
    meta = result["meta"]
    parts.append(
        f"sphcli benchmark ({'quick' if meta['quick'] else 'full'} sizes), {meta['host']}, "
        f"{meta['cpus']} CPUs, numba {meta['numba']}, load average before "
        f"{meta['loadavg_before']}, after {meta.get('loadavg_after')}"
    )
    rows = []
    for r in recs:
        ys = r.get("yardstick") or {}
        rows.append(
            [
                f"{r['case']} {r.get('label', '')}",
                str(r.get("dimensions", "-")),
                _fmt(r.get("particles"), "d"),
                _fmt(r.get("wall_particles"), "d"),
                str(r.get("threads")),
                _fmt(r.get("steps"), "d"),
                _fmt(r.get("loop_seconds"), ".2f"),
                _mps(r.get("particle_steps_per_second")),
                _mps(r.get("particle_steps_per_second_fastest_tenth")),
                _fmt(
                    None
                    if r.get("seconds_per_particle_step") is None
                    else 1e6 * r["seconds_per_particle_step"],
                    ".4f",
                ),
                _mps(ys.get("particle_steps_per_s")),
                _fmt(r.get("efficiency"), ".2f"),
                _fmt((r.get("interleaved") or {}).get("efficiency"), ".2f"),
                _fmt(r.get("speedup"), ".2f"),
                _fmt(
                    None if r.get("peak_rss_bytes") is None else r["peak_rss_bytes"] / 2**20, ".0f"
                ),
                _fmt(r.get("bytes_per_particle"), ".0f"),
                _fmt(r.get("frame_share"), ".1%"),
                _fmt(r.get("cpu_utilisation"), ".0%"),
            ]
        )
    parts.append("\nThroughput (particle-steps count walls; eff = ours / yardstick, same threads)")
    parts.append(
        table(
            [
                "case",
                "dim",
                "particles",
                "walls",
                "thr",
                "steps",
                "loop s",
                "M p-st/s",
                "best 10%",
                "us/p-st",
                "yard M/s",
                "eff",
                "eff il",
                "speedup",
                "RSS MiB",
                "B/part",
                "frames est",
                "cpu",
            ],
            rows,
        )
    )
    parts.append(
        "  (best 10%: M p-steps/s of the fastest tenth of the steps, a diagnostic for a busy"
        " machine;\n   us/p-st: loop seconds per particle-step x 1e6; B/part: peak RSS / particles;"
        " frames est: estimated\n   frame-writing share at the 0.02 s interval; cpu: loop"
        " CPU seconds / (loop seconds x threads);\n   eff il: efficiency from alternating single"
        " steps of the yardstick and ours in one process, robust to bursts of load)"
    )
    busy = [r for r in recs if (r.get("cpu_utilisation") or 1.0) < 0.8]
    if busy or max(meta["loadavg_before"][0], (meta.get("loadavg_after") or [0])[0]) > meta["cpus"]:
        parts.append(
            f"  WARNING: the machine was busy (load average {meta['loadavg_before']} -> "
            f"{meta.get('loadavg_after')} on {meta['cpus']} CPUs; {len(busy)} measurement(s)"
            " got < 80% of their threads' CPU time): absolute throughputs and speed-ups are"
            " low; efficiencies are less affected only where the yardstick saw the same load"
        )
    errors = [r for r in recs if r.get("error")]
    for r in errors:
        parts.append(
            f"  ERROR case {r['case']} {r.get('label', '')} {r.get('threads')} thr: {r['error']}"
        )
    # breakdown
    keys = [*PHASES, "other"]
    rows = []
    for r in recs:
        b = r.get("breakdown")
        if not b:
            continue
        rows.append(
            [f"{r['case']} {r.get('label', '')}", str(r["threads"])]
            + [
                f"{_fmt(b[k]['fraction'], '5.1%')} {_fmt(b[k]['us_per_particle_step'], '.4f')}"
                for k in keys
            ]
        )
    parts.append(
        "\nStep breakdown: share of loop time and us per particle-step (output: see frame share)"
    )
    parts.append(table(["case", "thr", *[PHASE_LABELS[k] for k in keys]], rows))
    # yardstick lines
    parts.append(
        "\nYardstick lines (same invocation, run before and after each measurement;"
        " efficiency = ours / their mean)"
    )
    for r in recs:
        ys = r.get("yardstick") or {}
        parts.append(
            f"  {r['case']} {r.get('label', '')} {r['threads']} thr: efficiency "
            f"{_fmt(r.get('efficiency'), '.3f')}"
        )
        for when in ("before", "after"):
            y = ys.get(when) or {}
            parts.append(f"    {when:6s} {y.get('line') or y.get('error') or '-'}")
    # derived
    parts.append("\nDerived")
    for line in result.get("derived_lines", []):
        parts.append("  " + line)
    su = result.get("startup")
    if su:
        for label in ("cold", "warm"):
            s = su.get(label, {})
            if s.get("error"):
                parts.append(f"  start-up {label}: ERROR {s['error']}")
            else:
                parts.append(
                    f"  start-up {label} ({su['case']}, {su['threads']} thr): "
                    f"{_fmt(s.get('to_first_step_seconds'), '.2f')} s process start to first "
                    f"step (interpreter {_fmt(s.get('interpreter_seconds'), '.2f')}, imports "
                    f"{_fmt(s.get('import_seconds'), '.2f')}, case "
                    f"{_fmt(s.get('load_case_seconds'), '.2f')}, build+init "
                    f"{_fmt(s.get('build_seconds'), '.2f')}, first step "
                    f"{_fmt(s.get('first_step_seconds'), '.2f')})"
                )
    for key, tts in (
        ("a", result.get("time_to_solution")),
        ("n", result.get("time_to_solution_default")),
    ):
        if not tts:
            continue
        if tts.get("wall_seconds") is None:
            parts.append(f"  case {key} time to solution: ERROR {tts.get('error')}")
        else:
            parts.append(
                f"  case {key} dx={tts['dx']} to t = {tts['end']} s ({tts['threads']} thr): "
                f"{tts['wall_seconds']:.2f} s wall, {tts['steps']} steps, "
                f"{_mps(tts.get('particle_steps_per_second'))} M p-steps/s incl. frames, "
                f"finite: {tts['finite']}, front x = {_fmt(tts.get('front_x'), '.3f')} m"
                + (f", ERROR {tts['error']}" if tts.get("error") else "")
            )
            parts.append(
                f"  frame share (case {key}, measured): {tts['frame_share']:.1%} "
                f"({tts['frames']} frames, {tts['frame_seconds']:.3f} s of "
                f"{tts['wall_seconds']:.2f} s)"
            )
    stab = result.get("stability")
    if stab:
        parts.append(
            f"  stability case a dx={stab['dx']} to t = {stab['end']} s: finite: "
            f"{stab['finite']}, reached t = {stab['time_reached']:.4g} s in "
            f"{stab['steps']} steps ({stab['wall_seconds']:.0f} s wall), front x = "
            f"{_fmt(stab.get('front_x'), '.3f')} m, left domain {stab.get('left_domain')}, "
            f"fluid outside the tank walls {stab.get('fluid_outside_tank')}, max |v| "
            f"{_fmt(stab.get('max_speed'), '.2f')} m/s"
            + (f", ERROR {stab['error']}" if stab.get("error") else "")
        )
    # targets
    if result.get("targets"):
        note = " (quick sizes: indicative only)" if meta["quick"] else ""
        parts.append(f"\nTargets (issue 5){note}")
        rows = [
            [
                t["name"],
                t["target"],
                t["measured"],
                {True: "PASS", False: "FAIL"}.get(t["ok"], "n/a"),
            ]
            for t in result["targets"]
        ]
        parts.append(table(["target", "wanted", "measured", "result"], rows))
    return "\n".join(parts)


# ---------------------------------------------------------------------------- analysis


def _phase_ratio(num: dict | None, num_phase: str, den: dict | None, den_phase: str):
    """``num``'s cost of ``num_phase`` per particle-step over ``den``'s of ``den_phase``
    (from their breakdowns), or None where a record or a cost is missing."""
    if not (num and den and num.get("breakdown") and den.get("breakdown")):
        return None
    a = num["breakdown"][num_phase]["us_per_particle_step"]
    b = den["breakdown"][den_phase]["us_per_particle_step"]
    return a / b if a and b else None


def analyse(result: dict, max_threads: int) -> None:
    """Speed-ups, efficiency, scaling, memory, and the target checks."""
    recs = result["records"]
    by_key = {(r["case"], r.get("label"), r["threads"]): r for r in recs}
    for r in recs:
        one = by_key.get((r["case"], r.get("label"), 1))
        mine, base = (
            r.get("particle_steps_per_second"),
            (one or {}).get("particle_steps_per_second"),
        )
        r["speedup"] = mine / base if mine and base and r["threads"] != 1 else None
    lines = []
    targets = []

    def rec(case, threads, label=None):
        for r in recs:
            if (
                r["case"] == case
                and r["threads"] == threads
                and (label is None or r["label"] == label)
            ):
                return r
        return None

    def target(name, wanted, value, ok, fmt=".3g"):
        targets.append(
            {
                "name": name,
                "target": wanted,
                "measured": _fmt(value, fmt) if not isinstance(value, str) else value,
                "value": value if not isinstance(value, str) else None,
                "ok": ok,
            }
        )

    t = max_threads
    ra = rec("a", t)
    if ra:
        v = ra.get("particle_steps_per_second")
        target(f"a: M particle-steps/s ({t} thr)", ">= 5.0", v and v / 1e6, v and v >= 5.0e6)
        e = ra.get("efficiency")
        target(f"a: efficiency ({t} thr)", ">= 0.55", e, e and e >= 0.55, ".2f")
        e = (ra.get("interleaved") or {}).get("efficiency")
        target(f"a: efficiency, interleaved ({t} thr)", ">= 0.55", e, e and e >= 0.55, ".2f")
    rh = rec("h", t)
    if ra and rh and ra.get("particle_steps_per_second") and rh.get("particle_steps_per_second"):
        ratio = ra["particle_steps_per_second"] / rh["particle_steps_per_second"]
        target(f"h: step cost with heat / case a ({t} thr)", "<= 1.30", ratio, ratio <= 1.3, ".3f")
    rn, rk = rec("n", t), rec("k", t)
    if rn and rk and rn.get("particle_steps_per_second") and rk.get("particle_steps_per_second"):
        ratio = rk["particle_steps_per_second"] / rn["particle_steps_per_second"]
        target(f"n: step cost with shifting / case k ({t} thr)", "-", ratio, True, ".3f")
    rj = rec("j", t)
    if rn and rj and rn.get("particle_steps_per_second") and rj.get("particle_steps_per_second"):
        ratio = rn["particle_steps_per_second"] / rj["particle_steps_per_second"]
        target(
            f"j: step cost with renormalised delta-SPH / case n ({t} thr)", "-", ratio, True, ".3f"
        )
    rg = rec("g", t)
    if rg and rg.get("breakdown") and rg.get("loop_seconds"):
        coupling = rg["breakdown"]["grains"]["seconds"]
        share = coupling / max(rg["loop_seconds"] - coupling, 1e-300)
        target(f"g: grain coupling / rest of the step ({t} thr)", "<= 0.30", share, share <= 0.3)
    rp = rec("p", t)
    if rp and rp.get("breakdown") and rp.get("loop_seconds") and rp.get("steps"):
        bubbles = rp["breakdown"]["bubbles"]["seconds"] + rp["bubble_correct_seconds"]
        step = rp["loop_seconds"] / rp["steps"]
        target(f"p: coupled step, {rp['bubbles']} bubbles ({t} thr) [s]", "-", step, True)
        share = bubbles / max(rp["loop_seconds"] - bubbles, 1e-300)
        target(f"p: bubbles / rest of the step ({t} thr)", "<= 0.30", share, share <= 0.3)
    tts = result.get("time_to_solution")
    if tts and tts.get("wall_seconds") is not None:
        target(
            f"a: wall s to t = 0.1 s (dx={tts['dx']}, frames on)",
            "<= 8",
            tts["wall_seconds"],
            tts["wall_seconds"] <= 8.0 and not tts.get("error"),
            ".2f",
        )
        target(
            "frame-writing share (a, measured)",
            "<= 10%",
            f"{tts['frame_share']:.1%}",
            tts["frame_share"] <= 0.10,
        )
        ttn = result.get("time_to_solution_default")
        if ttn and ttn.get("wall_seconds") is not None:
            ratio = ttn["wall_seconds"] / tts["wall_seconds"]
            target("n: wall s to t = 0.1 s / case a's", "<= 1.5", ratio, ratio <= 1.5, ".2f")
    stab = result.get("stability")
    if stab:
        target("a: stable to t = 2 s", "finite", str(stab["finite"]), bool(stab["finite"]))
    rs = rec("s", t)
    ratio = _phase_ratio(rs, "solid", rec("f", t), "fluid")
    if ratio is not None:
        label = f"s: solid pass / fluid pass per particle ({t} thr)"
        target(label, "<= 2", ratio, ratio <= 2.0, ".2f")
        e = rs.get("efficiency")
        target(f"s: efficiency against the yardstick ({t} thr)", "report", e, True, ".2f")
    for case, phase, label in (
        ("e", "solid", "e: solid pass with the internal energy / case s's"),
        ("d", "damage", "d: damage pass / solid pass per particle"),
    ):
        ratio = _phase_ratio(rec(case, t), phase, rs, "solid")
        if ratio is not None:
            target(f"{label} ({t} thr)", "report", ratio, True, ".2f")
    rb = rec("b", t)
    if rb:
        v = rb.get("particle_steps_per_second")
        target(f"b: M particle-steps/s ({t} thr)", ">= 0.6", v and v / 1e6, v and v >= 0.6e6)
        e = rb.get("efficiency")
        target(f"b: efficiency ({t} thr)", ">= 0.45", e, e and e >= 0.45, ".2f")
        e = (rb.get("interleaved") or {}).get("efficiency")
        target(f"b: efficiency, interleaved ({t} thr)", ">= 0.45", e, e and e >= 0.45, ".2f")
    if t > 1:
        for r in recs:
            if r["threads"] == t and r.get("speedup"):
                target(
                    f"{r['case']} {r['label']}: speed-up {t} thr / 1 thr",
                    ">= 1.8",
                    r["speedup"],
                    r["speedup"] >= 1.8,
                    ".2f",
                )
    # case c: scaling and memory
    for threads in sorted({r["threads"] for r in recs if r["case"] == "c"}):
        cs = sorted(
            (
                r
                for r in recs
                if r["case"] == "c"
                and r["threads"] == threads
                and r.get("seconds_per_particle_step")
            ),
            key=lambda r: r["particles"],
        )
        if len(cs) >= 2:
            small, big = cs[0], cs[-1]
            ratio = big["seconds_per_particle_step"] / small["seconds_per_particle_step"]
            lines.append(
                f"scaling c ({threads} thr): s per particle-step at {big['particles']:,} / at "
                f"{small['particles']:,} = {ratio:.2f}"
            )
            lo, hi = cs[-2], cs[-1]
            dn = hi["particles"] - lo["particles"]
            bpp = (hi["peak_rss_bytes"] - lo["peak_rss_bytes"]) / dn if dn > 0 else None
            for r in cs:
                r["bytes_per_particle_marginal"] = bpp
            lines.append(
                f"memory c ({threads} thr): (RSS({hi['particles']:,}) - RSS({lo['particles']:,}))"
                f" / dN = {_fmt(bpp, '.0f')} bytes per particle"
            )
            if threads == t:
                target(
                    f"c: s/p-step {big['label']} / {small['label']} ({threads} thr)",
                    "<= 1.3",
                    ratio,
                    ratio <= 1.3,
                    ".2f",
                )
                target(
                    f"c: bytes per added particle ({hi['label']} vs {lo['label']})",
                    "<= 300",
                    bpp,
                    bpp is not None and bpp <= 300,
                    ".0f",
                )
    su = result.get("startup")
    if su:
        cold = su.get("cold", {}).get("to_first_step_seconds")
        warm = su.get("warm", {}).get("to_first_step_seconds")
        target(
            "cold start to first step (s)", "<= 30", cold, cold is not None and cold <= 30, ".1f"
        )
        target("warm start to first step (s)", "<= 3", warm, warm is not None and warm <= 3, ".2f")
    for r in recs:
        if r.get("frame_share") is not None and r["threads"] == t:
            lines.append(
                f"frame share est. {r['case']} {r['label']} ({t} thr): {r['frame_share']:.1%} "
                f"(one write {r['frame_write_seconds'] * 1e3:.0f} ms, every {FRAME_INTERVAL} s "
                f"simulated = every {FRAME_INTERVAL / (r['simulated_seconds'] / r['steps']):.0f}"
                " steps)"
            )
    result["derived_lines"] = lines
    result["targets"] = targets
    # per-record run-level values the issue lists in every record
    su = result.get("startup") or {}
    for r in recs:
        r["cold_start_seconds"] = su.get("cold", {}).get("to_first_step_seconds")
        r["warm_start_seconds"] = su.get("warm", {}).get("to_first_step_seconds")


def _git_rev() -> str | None:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT
        )
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "sphcli"], capture_output=True, text=True, cwd=ROOT
        )
        return out.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
    except OSError:
        return None


def parse_threads(text: str) -> list[int]:
    """Parse "1,2" as [1, 2]; a single N -> [1, N] (the speed-up needs the 1-thread run)."""
    values = [int(v) for v in text.split(",") if v.strip()]
    if not values or any(v < 1 for v in values):
        raise argparse.ArgumentTypeError(f"threads must be positive integers, given {text!r}")
    if len(values) == 1 and values[0] > 1:
        values = [1, values[0]]
    return sorted(set(values))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--quick",
        action="store_true",
        help="small sizes, short loops (~2-3 min on an idle 2-core machine)",
    )
    ap.add_argument(
        "--threads",
        type=parse_threads,
        default=[1, 2],
        help="thread counts, comma-separated (default 1,2); a single N means 1,N",
    )
    ap.add_argument(
        "--cases",
        default="a,n,k,m,h,r,b,c,g,p,s,e,d,f",
        help="cases to run, comma-separated (the module docstring describes each)",
    )
    ap.add_argument("--json", type=Path, help="write the records and derived numbers here")
    ap.add_argument("--stability", action="store_true", help="also run case a to t = 2 s")
    ap.add_argument("--no-startup", action="store_true", help="skip the cold/warm start runs")
    ap.add_argument("--no-tts", action="store_true", help="skip case a's run to t = 0.1 s")
    ap.add_argument("--loop-seconds", type=float, help="target seconds of each timed loop")
    ap.add_argument("--child", nargs=2, metavar=("KIND", "PAYLOAD"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)

    if args.child:
        return _child(*args.child)

    wall0 = time.perf_counter()
    mode = "quick" if args.quick else "full"
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    for c in cases:
        if c not in CASE_BUILDERS:
            ap.error(f"unknown case {c!r}; choose from a, h, b, c")
    import numba

    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    threads = args.threads
    too_many = [t for t in threads if t > numba.config.NUMBA_NUM_THREADS]
    if too_many:
        print(
            f"warning: numba allows {numba.config.NUMBA_NUM_THREADS} threads here; "
            f"{too_many} will fail",
            file=sys.stderr,
        )
    max_threads = max(threads)
    loop_s = args.loop_seconds or (1.5 if args.quick else 8.0)
    yard_s = 1.0 if args.quick else 4.0
    timeout = 600 if args.quick else 3600
    result: dict = {
        "meta": {
            "quick": args.quick,
            "host": platform.node(),
            "cpus": cpus,
            "numba": numba.__version__,
            "python": platform.python_version(),
            "git": _git_rev(),
            "threads": threads,
            "cases": cases,
            "loadavg_before": [round(x, 2) for x in os.getloadavg()],
            "loop_target_seconds": loop_s,
        },
        "records": [],
    }

    def log(msg: str) -> None:
        print(f"[{time.perf_counter() - wall0:6.1f} s] {msg}", file=sys.stderr, flush=True)

    log("priming the numba cache (coarse 2D and 3D cases) ...")
    result["prime"] = _run_child(
        ["--child", "prime", json.dumps({"threads": max_threads})], timeout=timeout
    )
    if result["prime"].get("error"):
        log(f"  ERROR: {result['prime']['error']}")
    for case in cases:
        for key, label, dx, n_est in SIZES[mode][case]:
            spec = {"case": key, "dx": dx}
            dim = 2 if key in TWO_D_CASES else 3
            for t in threads:
                log(f"case {key} {label} (dx={dx}), {t} thread(s) ...")
                # yardstick before and after (drift on a shared machine), ours between
                before = run_yardstick(dim, n_est, t, yard_s)
                r = run_measurement(spec, t, loop_s, timeout)
                r.setdefault("case", key)
                r.setdefault("threads", t)
                r.setdefault("dx", dx)
                r["label"] = label
                r["title"] = CASE_TITLES[key]
                r["loadavg"] = [round(x, 2) for x in os.getloadavg()]
                if r.get("error"):
                    log(f"  ERROR: {r['error']}")
                after = run_yardstick(
                    dim, r.get("particles") or n_est, t, yard_s, expected=before.get(YS_KEY)
                )
                runs = [y[YS_KEY] for y in (before, after) if y.get(YS_KEY)]
                theirs = sum(runs) / len(runs) if runs else None
                ours = r.get("particle_steps_per_second")
                r["yardstick"] = {"before": before, "after": after, YS_KEY: theirs}
                r["yardstick_particle_steps_per_second"] = theirs
                r["efficiency"] = ours / theirs if ours and theirs else None
                log(
                    f"  {r.get('particles')} particles: "
                    f"{_mps(ours)} M p-steps/s, yardstick {_mps(before.get(YS_KEY))} before, "
                    f"{_mps(after.get(YS_KEY))} after, eff {_fmt(r.get('efficiency'), '.2f')}; "
                    f"interleaved eff {_fmt((r.get('interleaved') or {}).get('efficiency'), '.2f')}"
                )
                result["records"].append(r)

    a_dx = SIZES[mode]["a"][0][2]
    if not args.no_tts and "a" in cases:
        log(f"case a to t = 0.1 s with frames (dx={a_dx}, {max_threads} thr) ...")
        payload = json.dumps({"spec": {"case": "a", "dx": a_dx}, "threads": max_threads})
        result["time_to_solution"] = _run_child(["--child", "tts", payload], timeout=timeout)
    if not args.no_tts and "n" in cases:
        log(f"case n to t = 0.1 s with frames (dx={a_dx}, {max_threads} thr) ...")
        payload = json.dumps({"spec": {"case": "n", "dx": a_dx}, "threads": max_threads})
        result["time_to_solution_default"] = _run_child(
            ["--child", "tts", payload], timeout=timeout
        )
    if not args.no_startup:
        log("start-up: cold (empty NUMBA_CACHE_DIR) and warm ...")
        result["startup"] = run_startup(max_threads)
    if args.stability:
        log(f"stability: case a to t = 2 s (dx={a_dx}, {max_threads} thr) ...")
        payload = json.dumps({"spec": {"case": "a", "dx": a_dx}, "threads": max_threads})
        result["stability"] = _run_child(["--child", "stability", payload], timeout=4 * 3600)

    result["meta"]["loadavg_after"] = [round(x, 2) for x in os.getloadavg()]
    analyse(result, max_threads)
    result["meta"]["wall_seconds"] = time.perf_counter() - wall0
    print(report(result))
    print(f"\nbench wall time: {result['meta']['wall_seconds']:.1f} s")
    if args.json:
        args.json.write_text(json.dumps(result, indent=2, default=str) + "\n")
        print(f"records written to {args.json}")
    return 0


def _child(kind: str, payload: str) -> int:
    data = json.loads(payload)
    if kind == "measure":
        out = measure(data["spec"], data["threads"], target_seconds=data["target_seconds"])
    elif kind == "tts":
        out = time_to_solution(data["spec"], data["threads"])
    elif kind == "stability":
        out = stability(data["spec"], data["threads"])
    elif kind == "prime":
        out = prime(data["threads"])
    elif kind == "startup":
        out = startup_child(*data)
    else:
        raise SystemExit(f"unknown child kind {kind!r}")
    print(RESULT_TAG + json.dumps(out, default=float), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
