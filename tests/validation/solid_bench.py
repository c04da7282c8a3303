"""Solid validation runners (VALIDATION.md section 7), shared by tests/validation/solid
and ``scripts/validate.py``; the ``Check``/``Result`` shapes are those of
validation_bench. Tolerances are the issue's; they are never tuned to the results."""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.integrate import solve_bvp
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from validation_bench import HERE, Check, Result, Runner, load

from sphcli.case import load_case
from sphcli.physics.solid import elastic_energy
from sphcli.setup import build_simulation

CANTILEVER_PERIOD = 0.25406  # thin-plate period [s] (VALIDATION.md 7a)
CANTILEVER_TOL = 0.05  # |T - T_thin| / T_thin


def _first_mode(x: np.ndarray, y: np.ndarray, nu: float, length: float) -> np.ndarray:
    """The first cantilever mode of a plate clamped at x = 0 as a plane-strain
    displacement field (per unit tip amplitude): u_y = w(x) + nu / (1 - nu) w''(x) y^2 / 2,
    u_x = -y w'(x), with w the Euler-Bernoulli mode (kL = 1.875) and y from the
    mid-plane; the y^2 term is the Poisson contraction that keeps sigma_yy = 0."""
    k = 1.875 / length
    kl = 1.875
    m = math.sin(kl) + math.sinh(kl)
    n = math.cos(kl) + math.cosh(kl)
    xp = np.maximum(x, 0.0)
    w = m * (np.cos(k * xp) - np.cosh(k * xp)) - n * (np.sin(k * xp) - np.sinh(k * xp))
    w1 = k * (m * (-np.sin(k * xp) - np.sinh(k * xp)) - n * (np.cos(k * xp) - np.cosh(k * xp)))
    w2 = k * k * (m * (-np.cos(k * xp) - np.cosh(k * xp)) + n * (np.sin(k * xp) + np.sinh(k * xp)))
    u = np.stack([-y * w1, w + nu / (1.0 - nu) * w2 * y * y / 2.0], axis=1)
    u[x < 0.0] = 0.0
    return u


def _impose_strain(sim, case, u: np.ndarray, material: str, pressure: str) -> None:
    """Put the solid set at rest in the elastic state of the small displacement ``u``:
    the strain from the solid pass's gradient of u (u passed as the velocity),
    S = 2 G dev(eps), and the density whose pressure is -K tr(eps) (``pressure`` =
    "trace": tr of the pass's gradient) or the one continuity integrates (``pressure`` =
    "continuity": rho0 + the pass's d rho / dt for v = u, what a time-stepped run sees)."""
    solid = sim.state.sets["solid"]
    mat = case.materials[material]
    _, shear = mat.moduli()
    dim = u.shape[1]
    solid["v"][:] = u
    solid["deviatoric_stress"][:] = 0.0
    solid["rho"][:] = mat.density
    sim.evaluate_rates(0.0)
    grad = solid["grad_v"].copy()
    eps = 0.5 * (grad + np.transpose(grad, (0, 2, 1)))
    trace = np.trace(eps, axis1=1, axis2=2)
    solid["deviatoric_stress"][:] = 2.0 * shear * (eps - trace[:, None, None] / 3.0 * np.eye(dim))
    if pressure == "trace":
        solid["rho"][:] = mat.density * (1.0 - trace)
    else:
        solid["rho"][:] = mat.density + solid["drho"]
    solid["v"][:] = 0.0


def run_cantilever_operator(spacing: float = 0.002, overrides=()) -> Result:
    """The period of the first mode of the SPH elastic operator of the cantilever case,
    by its Rayleigh quotient, without time stepping: impose the mode's displacement u
    (small), take the strain from the solid pass's corrected gradient of u, the
    elastic stress S = 2 G dev(eps), P = -K tr(eps), and the accelerations a the pass
    gives for it; omega^2 = -sum m a . u / sum m u . u over the free particles. This is
    the stiffness the dynamic run sees, free of the integrator and of the mode's
    nonlinearity; the quotient bounds the discrete first eigenvalue from above."""
    case = load("solid", "cantilever", [f"particles.spacing={spacing}", *overrides])
    start = time.perf_counter()
    sim = build_simulation(case)
    solid = sim.state.sets["solid"]
    mat = case.materials["plate"]
    x0 = solid["x0"]
    mid = 0.5 * (x0[:, 1].min() + x0[:, 1].max())
    u = 1e-6 * _first_mode(x0[:, 0], x0[:, 1] - mid, mat.poisson_ratio, 0.2)
    _impose_strain(sim, case, u, "plate", "trace")
    sim.evaluate_rates(0.0)
    free = solid["held"] == 0
    mass = solid["mass"][free, None]
    omega2 = -np.sum(mass * solid["acc"][free] * u[free]) / np.sum(mass * u[free] ** 2)
    period = 2.0 * math.pi / math.sqrt(omega2) if omega2 > 0.0 else math.nan
    result = Result("cantilever operator", f"dx={spacing:g}", runtime=time.perf_counter() - start)
    result.checks.append(
        Check(
            "period error",
            100 * abs(period / CANTILEVER_PERIOD - 1.0),
            100 * CANTILEVER_TOL,
            "%",
            f"Rayleigh T = {period:.5f} s against the thin-plate {CANTILEVER_PERIOD} s",
        )
    )
    result.info = {"particles": len(solid["x"]), "overrides": list(overrides)}
    return result


PLATE_LOAD = 5.0 * 9.81  # body force across the dry plate [m/s^2]: 5 times its weight
PLATE_LENGTH = 0.1  # free length of the plate of plate.yaml [m]
PLATE_THICKNESS = 0.005  # [m]
PLATE_TOL = 0.05  # the elastic gate's tolerance (issue 13), which the plate's stiffness bounds


def plate_stiffness(sim, case, pressure: str = "continuity"):
    """The SPH elastic operator of the solid set as a sparse matrix A over the free
    particles' displacements, acc = A u (row and column 2 i + k: particle i, axis k):
    columns by groups of particles 11 lattice spacings apart, whose responses cannot
    overlap (a displacement reaches 2 kernel supports, 5.2 dx at h = 1.3 dx)."""
    from scipy.sparse import csr_matrix

    solid = sim.state.sets["solid"]
    x0 = solid["x0"].copy()
    dx = sim.config.spacing
    free = np.flatnonzero(solid["held"] == 0)
    slot = -np.ones(len(x0), dtype=np.int64)
    slot[free] = np.arange(len(free))
    lattice = np.rint((x0 - x0.min(axis=0)) / dx).astype(np.int64)
    stride = 11
    colour = (lattice[:, 0] % stride) + stride * (lattice[:, 1] % stride)
    reach = 2.0 * sim.config.support * 1.01
    amp = 1.0e-9
    rows, cols, vals = [], [], []
    material = next(iter(case.materials))
    for c in np.unique(colour[free]):
        group = free[colour[free] == c]
        tree = cKDTree(x0[group])
        dist, near = tree.query(x0[free], distance_upper_bound=reach)
        seen = np.isfinite(dist)
        for k in range(2):
            u = np.zeros_like(x0)
            u[group, k] = amp
            _impose_strain(sim, case, u, material, pressure)
            sim.evaluate_rates(0.0)
            acc = solid["acc"][free[seen]] / amp
            col = 2 * slot[group[near[seen]]] + k
            for q in range(2):
                rows.append(2 * np.flatnonzero(seen) + q)
                cols.append(col)
                vals.append(acc[:, q])
    n = 2 * len(free)
    matrix = csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
    )
    return matrix, free


def run_plate_static(across: int = 4, pressure: str = "continuity", overrides=()) -> Result:
    """The static deflection of the dry plate of plate.yaml (the plate of the elastic
    gate) under a uniform body force ``PLATE_LOAD`` across it, from the SPH operator's
    linear equilibrium A u = -g (``plate_stiffness``; no time stepping, so neither the
    integrator nor damping enters), against the Euler-Bernoulli cantilever under a
    uniform load: the top row's mean displacement against w(y) at its height,
    w(s) = q s^2 (6 L^2 - 4 L s + s^2) / (24 E' I), q = rho g t, E' = E / (1 - nu^2)."""
    from scipy.sparse.linalg import spsolve

    spacing = PLATE_THICKNESS / across
    case = load("solid", "plate", [f"particles.spacing={spacing}", *overrides])
    start = time.perf_counter()
    sim = build_simulation(case)
    solid = sim.state.sets["solid"]
    matrix, free = plate_stiffness(sim, case, pressure)
    load_vec = np.zeros(2 * len(free))
    load_vec[0::2] = PLATE_LOAD
    u = spsolve(matrix.tocsc(), -load_vec).reshape(-1, 2)
    x0 = solid["x0"][free]
    top = x0[:, 1] > x0[:, 1].max() - 0.5 * spacing
    s = float(x0[top, 1].mean())
    mat = case.materials["rubber"]
    e_plane = mat.youngs_modulus / (1.0 - mat.poisson_ratio**2)
    inertia = PLATE_THICKNESS**3 / 12.0
    q = mat.density * PLATE_LOAD * PLATE_THICKNESS
    span = PLATE_LENGTH
    reference = q * s * s * (6 * span * span - 4 * span * s + s * s) / (24.0 * e_plane * inertia)
    tip = float(u[top, 0].mean())
    result = Result("plate static", f"{across} across", runtime=time.perf_counter() - start)
    result.checks.append(
        Check(
            "tip deflection error",
            100 * abs(tip / reference - 1.0),
            100 * PLATE_TOL,
            "%",
            f"tip {1e3 * tip:.3f} mm against the Euler-Bernoulli {1e3 * reference:.3f} mm"
            f" at y = {s:.5f} m ({tip / reference - 1.0:+.1%})",
        )
    )
    result.info = {"particles": len(solid["x"]), "pressure": pressure, "ratio": tip / reference}
    return result


def _crossings(times: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Times where ``values`` changes sign, linearly interpolated."""
    s = np.sign(values)
    idx = np.flatnonzero(s[:-1] * s[1:] < 0)
    t0, t1 = times[idx], times[idx + 1]
    v0, v1 = values[idx], values[idx + 1]
    return t0 - v0 * (t1 - t0) / (v1 - v0)


def run_cantilever(spacing: float = 0.004, periods: float = 1.25) -> Result:
    """The oscillating plate of Gray et al. (2001) at V_f = 0.01: the period of the tip's
    vertical velocity (its sign changes every half period) against the thin-plate
    value. The tip is the particle on the free end nearest the mid-plane."""
    case = load("solid", "cantilever", [f"particles.spacing={spacing}"])
    start = time.perf_counter()
    sim = build_simulation(case)
    solid = sim.state.sets["solid"]
    x = solid["x"]
    tip_end = x[:, 0] == x[:, 0].max()
    mid = 0.5 * (x[:, 1].min() + x[:, 1].max())
    tip = int(np.flatnonzero(tip_end)[np.argmin(np.abs(x[tip_end, 1] - mid))])
    tip_id = int(solid["id"][tip])
    times, speeds, heights = [0.0], [float(solid["v"][tip, 1])], [float(x[tip, 1])]

    def observe(info) -> None:
        s = sim.state.sets["solid"]
        j = int(np.flatnonzero(s["id"] == tip_id)[0])
        times.append(info.time)
        speeds.append(float(s["v"][j, 1]))
        heights.append(float(s["x"][j, 1]))

    sim.run(periods * CANTILEVER_PERIOD * 1.15, observe)
    runtime = time.perf_counter() - start
    t = np.array(times)
    zeros = _crossings(t, np.array(speeds))
    period = float(2.0 * np.mean(np.diff(zeros))) if len(zeros) >= 2 else math.nan
    error = abs(period / CANTILEVER_PERIOD - 1.0)
    result = Result("cantilever plate", f"dx={spacing:g}", runtime=runtime)
    result.checks.append(
        Check(
            "period error",
            100 * error,
            100 * CANTILEVER_TOL,
            "%",
            f"T = {period:.5f} s against the thin-plate {CANTILEVER_PERIOD} s",
        )
    )
    heights = np.array(heights) - heights[0]
    result.series = {"t": t, "tip_speed": np.array(speeds), "tip_deflection": heights}
    result.info = {
        "particles": len(solid["x"]),
        "steps": sim.state.step,
        "tip amplitude [m]": float(np.max(np.abs(heights))),
        "elastic energy at end [J/m]": elastic_energy(
            sim.state.sets["solid"], sim.config.solid.materials, 2
        ),
    }
    return result


# ---------------------------------------------------------------------------- rings

RINGS_MOMENTUM_TOL = 1e-12  # |P(t) - P(0)| / |P of one ring at t = 0|: round-off
RINGS_ENERGY_TOL = 0.02  # max |E(t) - E(0)| / E(0), of the total and of the mechanical energy
RINGS_LINK = 1.5  # same-ring particles closer than 1.5 dx are linked (fragment test)
RINGS_MIN_LINKS = 2  # fewer links: a particle hanging by one link, or detached
RINGS_SAMPLE = 2.0e-6  # sampling interval [time units]
RINGS_AFTER = 2.0e-5  # run on after the separation, so the gap is seen to grow
RINGS_MAX_END = 6.0e-4  # the longest run: rings not apart by then fail the rebound checks
RINGS_PYSPH_END = 5.0e-5  # tf of PySPH solid_mech/rings.py


def _ring_links(x: np.ndarray, link: float) -> tuple[int, int, int]:
    """(pieces, particles with fewer than ``RINGS_MIN_LINKS`` links, fewest links) of
    one ring: the connected components of the graph that links particles closer than
    ``link``."""
    pairs = cKDTree(x).query_pairs(link, output_type="ndarray")
    n = len(x)
    links = np.bincount(pairs.ravel(), minlength=n)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    pieces = connected_components(graph, directed=False)[0]
    return pieces, int(np.count_nonzero(links < RINGS_MIN_LINKS)), int(links.min())


def run_rings(spacing: float = 0.001) -> Result:
    """Colliding rubber rings (Gray et al. 2001; VALIDATION.md 7b): two bodies of one
    material, the default scheme (artificial stress 0.3, solid artificial viscosity 1),
    sampled every ``RINGS_SAMPLE`` until the rings are apart (after contact, their
    centres of mass recede and no pair of particles of the two rings is within the
    kernel support; during the contact the gap opens and closes again while they still
    approach) and ``RINGS_AFTER`` more, or until ``RINGS_MAX_END``.

    Checks: (a) total momentum to round-off, max |P(t) - P(0)| / |P_left(0)| <= 1e-12
    (every pair term is antisymmetric and nothing outside acts); (b) the rebound: the
    closing speed v_left - v_right of the centres of mass at the end, over its initial
    value, is not positive (minus it is the coefficient of restitution), and no pair of
    the two rings is within the kernel support at the end; (c) no fragments: at every
    sample each ring is one piece of the graph linking same-ring particles closer than
    1.5 dx, and every particle keeps at least 2 such links (on the lattice an interior
    particle has 8, the jagged edge of the annulus at least 4; an axis link breaks only
    at 50 % local stretch); (d) total energy, kinetic sum m v^2 / 2 plus internal
    sum m u (physics/solid.py "Internal energy": the stored elastic energy plus the heat
    of the artificial viscosity), drifts at most 2 % (issue 13; Gray et al. and PySPH's
    rings carry the same energy equation): max over the run of |E(t) - E(0)| / E(0);
    (e) the mechanical energy, kinetic plus physics/solid.elastic_energy, which the
    elastic rings would keep (nothing in the material dissipates), within the same 2 %.
    The drifts at PySPH's tf = 5e-5 are reported beside them."""
    case = load("solid", "rings", [f"particles.spacing={spacing}"])
    start = time.perf_counter()
    sim = build_simulation(case)
    materials = sim.config.solid.materials
    support = sim.config.support
    body = sim.state.sets["solid"]["body"]
    left_body, right_body = int(body.min()), int(body.max())
    rows = []
    worst = {"pieces": 0, "loose": 0, "fewest": math.inf, "first": None, "end": (0, 0)}
    apart = {"contact": None, "separated": None, "pairs": 0}

    def sample() -> None:
        s = sim.state.sets["solid"]
        m, v, x = s["mass"], s["v"], s["x"]
        left, right = s["body"] == left_body, s["body"] == right_body
        tree_left, tree_right = cKDTree(x[left]), cKDTree(x[right])
        gap = float(tree_left.query(x[right])[0].min())
        apart["pairs"] = int(tree_left.count_neighbors(tree_right, support))
        if apart["contact"] is None and gap < support:
            apart["contact"] = sim.state.time
        v_left = float(m[left] @ v[left, 0] / m[left].sum())
        v_right = float(m[right] @ v[right, 0] / m[right].sum())
        touched = apart["contact"] is not None
        if touched and apart["separated"] is None and gap >= support and v_left < v_right:
            apart["separated"] = sim.state.time
        links = [_ring_links(x[ring], RINGS_LINK * spacing) for ring in (left, right)]
        extra = max(pieces - 1 for pieces, _, _ in links)
        loose = max(n for _, n, _ in links)
        worst["pieces"] = max(worst["pieces"], extra)
        worst["loose"] = max(worst["loose"], loose)
        worst["fewest"] = min(worst["fewest"], *(fewest for _, _, fewest in links))
        if worst["first"] is None and (extra or loose):
            worst["first"] = sim.state.time
        worst["end"] = (extra, loose)
        rows.append(
            (
                sim.state.time,
                0.5 * float(np.sum(m * np.einsum("ij,ij->i", v, v))),
                elastic_energy(s, materials, 2),
                float(m @ s["internal_energy"]),
                *(m @ v),
                v_left,
                v_right,
                gap,
            )
        )

    solid = sim.state.sets["solid"]
    left0 = solid["body"] == left_body
    scale = float(np.linalg.norm(solid["mass"][left0] @ solid["v"][left0]))
    sample()
    end = RINGS_MAX_END
    while sim.state.time < end - 1e-12:
        sim.run(min(sim.state.time + RINGS_SAMPLE, end))
        sample()
        if apart["separated"] is not None:
            end = min(end, apart["separated"] + RINGS_AFTER)
    runtime = time.perf_counter() - start
    t, kinetic, elastic, internal, px, py, v_left, v_right, gap = np.array(rows).T
    energy = kinetic + internal
    drift = np.abs(energy - energy[0]) / energy[0]
    drift_pysph = float(np.interp(RINGS_PYSPH_END, t, drift))
    mechanical = kinetic + elastic
    loss = np.abs(mechanical - mechanical[0]) / mechanical[0]
    loss_pysph = float(np.interp(RINGS_PYSPH_END, t, loss))
    heat = (internal[-1] - elastic[-1]) / energy[0]
    closing = (v_left - v_right) / (v_left[0] - v_right[0])
    result = Result("rings", f"dx={spacing:g}", runtime=runtime)
    result.checks += [
        Check(
            "momentum change / |P_left(0)|",
            float(np.max(np.hypot(px - px[0], py - py[0])) / scale),
            RINGS_MOMENTUM_TOL,
            detail=f"|P_left(0)| = {scale:.5g}, P(end) = ({px[-1]:.3g}, {py[-1]:.3g})",
        ),
        Check(
            "closing speed at the end / initial (negative: rebound)",
            float(closing[-1]),
            0.0,
            detail=f"centre-of-mass v_x: left {v_left[0]:.4g} -> {v_left[-1]:.4g}, right"
            f" {v_right[0]:.4g} -> {v_right[-1]:.4g}; restitution {-closing[-1]:.3f}",
        ),
        Check(
            "pairs of the two rings within the kernel support at the end",
            float(apart["pairs"]),
            0.0,
            detail=f"gap {gap[0]:.4g} -> min {gap.min():.4g} -> {gap[-1]:.4g} (2h ="
            f" {support:.4g}); contact at t = {apart['contact']}, apart at t ="
            f" {apart['separated']}",
        ),
        Check(
            "extra pieces of a ring (max over samples)",
            float(worst["pieces"]),
            0.0,
            detail=f"links: same-ring particles closer than {RINGS_LINK:g} dx; first"
            f" broken at t = {worst['first']}; {worst['end'][0]} at the end",
        ),
        Check(
            f"particles of a ring with fewer than {RINGS_MIN_LINKS} links (max over samples)",
            float(worst["loose"]),
            0.0,
            detail=f"fewest links of any particle at any sample: {worst['fewest']};"
            f" {worst['end'][1]} at the end",
        ),
        Check(
            "total energy (kinetic + internal) drift, max |E(t) - E(0)| / E(0)",
            float(drift.max()),
            RINGS_ENERGY_TOL,
            detail=f"E(0) = {energy[0]:.5g}, E(end) = {energy[-1]:.5g} (kinetic"
            f" {kinetic[-1]:.4g}, internal {internal[-1]:.4g}); {drift_pysph:.2%} at"
            f" t = {RINGS_PYSPH_END:g} (PySPH tf)",
        ),
        Check(
            "mechanical energy (kinetic + elastic) change, max |E_m(t) - E(0)| / E(0)",
            float(loss.max()),
            RINGS_ENERGY_TOL,
            detail=f"kinetic {kinetic[-1]:.4g} + elastic {elastic[-1]:.4g} at the end;"
            f" {heat:.1%} of E(0) turned to heat (internal less elastic);"
            f" {loss_pysph:.2%} at t = {RINGS_PYSPH_END:g}",
        ),
    ]
    result.series = {
        "t": t,
        "kinetic": kinetic,
        "elastic": elastic,
        "internal": internal,
        "v_left": v_left,
        "v_right": v_right,
        "gap": gap,
        "support": support,
    }
    result.info = {
        "particles": len(sim.state.sets["solid"]["x"]),
        "steps": sim.state.step,
        "end time": f"{t[-1]:.4g}",
        f"energy drift at t = {RINGS_PYSPH_END:g}": f"{drift_pysph:.3%}",
        "restitution (centre-of-mass speeds)": f"{-closing[-1]:.3f}",
    }
    return result


# ---------------------------------------------------------------------------- Taylor bar

TAYLOR_IMPULSE_TOL = 1e-12  # |P(t) - P(0) - I(t)| / |P(0)|: round-off (see run_taylor_bar)
TAYLOR_REST_TOL = 0.01  # E_k(end) / E_k(0)
TAYLOR_SAMPLE = 1.0e-6  # sampling interval of the series [s]


def run_taylor_bar(spacing: float = 0.0008) -> Result:
    """Taylor bar (VALIDATION.md 7c; SPHinXsys copper): a cylinder at 227 m/s onto a
    rigid frictionless floor, gravity off, to the case's end (100 us), sampled every
    ``TAYLOR_SAMPLE``.

    Reported, not asserted (no measured geometry was found): the final length, the
    extent along the axis plus one spacing (each particle's volume), against the
    lattice's initial length, and the footprint, the largest distance from the axis in
    the lowest layer (particles within dx/2 of the lowest) plus dx/2; the internal
    energy at the end against the initial kinetic energy, and its stored elastic part.

    Checks: (a) mass exactly conserved, particle count and sum of mass; (b) the bar's
    momentum change along the axis equals the impulse of the floor, I = sum over steps
    of dt sum_a m_a contact_acc_a,z. The predictor-corrector loop evaluates the rates
    once per step, at its middle, and moves v by dt times that acceleration, so an
    observer after each step sees the contact_acc that acted over the whole step: this
    midpoint sum is the impulse of the scheme itself, and what it checks (the internal
    pair forces cancel, the floor is the only external force, contact_acc is its whole
    acceleration) holds to round-off: tolerance 1e-12 of |P(0)|, at every sample. A
    trapezoid over the same values is reported beside it as a measure of the time
    discretisation (what a rule not matched to the integrator would miss).
    (c) stable to rest: E_k(end) / E_k(0) <= 1 %, and no particle non-finite or out of
    the domain."""
    case = load("solid", "taylor_bar", [f"particles.spacing={spacing}"])
    start = time.perf_counter()
    sim = build_simulation(case)
    solid = sim.state.sets["solid"]
    count0, mass0 = len(solid["mass"]), float(solid["mass"].sum())
    p0 = float(solid["mass"] @ solid["v"][:, 2])
    kinetic0 = 0.5 * float(np.sum(solid["mass"] * np.einsum("ij,ij->i", solid["v"], solid["v"])))
    length0 = float(np.ptp(solid["x"][:, 2])) + spacing
    force0 = float(solid["mass"] @ solid["contact_acc"][:, 2])
    state = {"t": 0.0, "impulse": 0.0, "trapezoid": 0.0, "force": force0}

    def observe(info) -> None:
        s = sim.state.sets["solid"]
        force = float(s["mass"] @ s["contact_acc"][:, 2])
        dt = info.time - state["t"]
        state["impulse"] += dt * force
        state["trapezoid"] += 0.5 * dt * (state["force"] + force)
        state["t"], state["force"] = info.time, force

    def extent(x: np.ndarray) -> tuple[float, float]:
        lowest = x[:, 2] < x[:, 2].min() + 0.5 * spacing
        footprint = float(np.hypot(x[lowest, 0], x[lowest, 1]).max()) + 0.5 * spacing
        return float(np.ptp(x[:, 2])) + spacing, footprint

    rows = []

    def sample() -> None:
        s = sim.state.sets["solid"]
        m, v = s["mass"], s["v"]
        rows.append(
            (
                sim.state.time,
                float(m @ v[:, 2]),
                state["impulse"],
                0.5 * float(np.sum(m * np.einsum("ij,ij->i", v, v))),
                *extent(s["x"]),
            )
        )

    sample()
    t_end = case.time.end
    while sim.state.time < t_end - 1e-15:
        sim.run(min(sim.state.time + TAYLOR_SAMPLE, t_end), observe)
        sample()
    runtime = time.perf_counter() - start
    t, momentum, impulse, kinetic, length, footprint = np.array(rows).T
    solid = sim.state.sets["solid"]
    lost = sim.state.counters.get("left_domain", 0)
    bad = int(np.count_nonzero(~np.isfinite(np.hstack([solid["x"], solid["v"]])).any(axis=1)))
    trapezoid_error = abs(momentum[-1] - p0 - state["trapezoid"]) / abs(p0)
    internal = float(solid["mass"] @ solid["internal_energy"])
    elastic = elastic_energy(solid, sim.config.solid.materials, 3)
    impulse_error = np.abs(momentum - p0 - impulse) / abs(p0)
    result = Result("taylor_bar", f"dx={spacing:g}, t <= {t_end:g} s", runtime=runtime)
    result.checks += [
        Check(
            "particle count change",
            float(abs(len(solid["mass"]) - count0)),
            0.0,
            detail=f"{count0} -> {len(solid['mass'])}",
        ),
        Check(
            "total mass change",
            abs(float(solid["mass"].sum()) - mass0),
            0.0,
            " kg",
            detail=f"M = {mass0:.6g} kg",
        ),
        Check(
            "|P(t) - P(0) - impulse of the floor| / |P(0)|, max over samples",
            float(impulse_error.max()),
            TAYLOR_IMPULSE_TOL,
            detail=f"P(0) = {p0:.6g}, P(end) = {momentum[-1]:.6g} kg m/s, impulse"
            f" {impulse[-1]:.6g} N s (trapezoid {state['trapezoid']:.6g})",
        ),
        Check(
            "E_k(end) / E_k(0)",
            float(kinetic[-1] / kinetic0),
            TAYLOR_REST_TOL,
            detail=f"E_k(0) = {kinetic0:.5g} J, E_k(end) = {kinetic[-1]:.4g} J, rebound"
            f" {momentum[-1] / mass0:.3g} m/s",
        ),
        Check(
            "particles non-finite or out of the domain",
            float(bad + lost),
            0.0,
            detail=f"{bad} non-finite, {lost} left the domain",
        ),
    ]
    result.series = {
        "t": t,
        "momentum": momentum,
        "impulse": impulse,
        "p0": p0,
        "kinetic": kinetic,
        "length": length,
        "footprint": footprint,
    }
    result.info = {
        "particles": f"{count0} solid, {len(sim.state.wall['x'])} wall",
        "steps": sim.state.step,
        "final length [mm]": f"{1e3 * length[-1]:.3f} (L/L0 = {length[-1] / length0:.4f};"
        f" L0 = {1e3 * length0:.2f} on the lattice)",
        "footprint radius [mm]": f"{1e3 * footprint[-1]:.3f} (initial {1e3 * footprint[0]:.3f})",
        "max plastic strain": f"{float(solid['plastic_strain'].max()):.3f}",
        "trapezoid impulse error / |P(0)|": f"{trapezoid_error:.3g}",
        "internal energy at the end / E_k(0)": f"{internal / kinetic0:.4f} (stored elastic"
        f" {elastic / kinetic0:.4f}, the rest heat of plastic flow and the artificial"
        " viscosity)",
    }
    return result


GATE_CASE = HERE.parent.parent / "cases" / "elastic_gate_2d.yaml"
GATE_TOL = 0.05  # issue 13: tip deflection within 5 % of the cantilever under the water
GATE_WINDOW = 0.1  # [s]: the deflection and water level are averaged from here to the end
GATE_SAMPLE = 0.001  # [s] between samples


def gate_deflection(depth: float, length: float, thickness: float, mat, rho_w: float) -> float:
    """Tip deflection [m] of a cantilever of ``length`` clamped at its foot under still
    water ``depth`` deep on one side (depth <= length), Euler-Bernoulli in plane strain:
    the load q(y) = rho_w g (a - y) for y < a acts at the heights y, so
    w_tip = int_0^a q(y) y^2 (3 L - y) / (6 E' I) dy = rho_w g (L a^4 / 4 - a^5 / 20) / (6 E' I),
    E' = E / (1 - nu^2), I = t^3 / 12 per metre; a = L gives w0 L^4 / (30 E' I) with
    w0 = rho_w g L (issue 13)."""
    e_plane = mat.youngs_modulus / (1.0 - mat.poisson_ratio**2)
    inertia = thickness**3 / 12.0
    a, span = depth, length
    return rho_w * 9.81 * (span * a**4 / 4.0 - a**5 / 20.0) / (6.0 * e_plane * inertia)


def gate_deflection_large(
    depth: float, length: float, thickness: float, mat, rho_w: float
) -> tuple[float, float]:
    """(tip deflection [m], tip height [m]) of the same cantilever as ``gate_deflection``
    with its geometry nonlinear (the elastica, inextensible, plane strain): along the arc
    length s from the foot, with theta the plate's angle from the vertical (towards the
    dry side), r = (x, y), F the resultant of the load beyond s and M its moment about
    r(s),

        x' = sin theta,  y' = cos theta,  E' I theta' = -M,
        F' = -p(y) n,  M' = -(x' F_y - y' F_x),  n = (cos theta, -sin theta),

    with theta = 0 at the clamped foot and F = M = 0 at the tip. The water pushes on the
    bent plate normal to it (a follower load) with p(y) = rho_w g (a - y) at the height y
    the plate has now, a smooth ramp 10 um wide standing in for max(a - y, 0) at the
    waterline. Small loads give ``gate_deflection`` (tests/unit/test_gate_reference.py);
    at the issue's nominal a = L = 0.1 m the plate reaches 1.106 times the linear value
    and its tip drops 5.8 mm below the water."""
    e_plane = mat.youngs_modulus / (1.0 - mat.poisson_ratio**2)
    stiffness = e_plane * thickness**3 / 12.0

    def rates(s, y):
        _, height, theta, fx, fy, moment = y
        below = depth - height
        p = rho_w * 9.81 * 0.5 * (below + np.sqrt(below * below + 1e-10))
        sin, cos = np.sin(theta), np.cos(theta)
        return np.vstack([sin, cos, -moment / stiffness, -p * cos, p * sin, -(sin * fy - cos * fx)])

    def ends(foot, tip):
        return np.array([foot[0], foot[1], foot[2], tip[3], tip[4], tip[5]])

    s = np.linspace(0.0, length, 401)
    guess = np.zeros((6, s.size))
    guess[1] = s
    sol = solve_bvp(rates, ends, s, guess, tol=1e-8, max_nodes=1_000_000)
    if not sol.success:
        raise RuntimeError(f"the elastica did not converge: {sol.message}")
    tip = sol.sol(length)
    return float(tip[0]), float(tip[1])


def run_gate(spacing: float = 0.00125) -> Result:
    """Validation 5 of issue 13 (cases/elastic_gate_2d.yaml): an elastic plate clamped
    at its foot, 0.1 m tall and 5 mm thick (E 10 MPa, nu 0.3, rho 1100, plane strain),
    with water released at rest 0.1 m deep on one side. The tip deflection is the
    plate's largest x less its initial one, the water level the case's gauge far from
    the plate; both are averaged over ``GATE_WINDOW`` to the end (the plate swings about
    its loaded shape and water spills over its tip, so it does not settle). Check: the
    mean deflection against the large-deflection cantilever (``gate_deflection_large``)
    at the mean level, within 5 %. The plate deflects by a sixth to a third of its
    height, where the linear value (``gate_deflection``, the issue's w0 L^4 / (30 E' I)
    at 0.1 m) is 3 % low at the run's level and 10 % low at 0.1 m; both are reported
    beside it."""
    case = load_case(GATE_CASE, overrides=[f"particles.spacing={spacing}"])
    start = time.perf_counter()
    run = Runner(case)
    plate = run.state.sets["solid"]
    tip0 = float(plate["x"][:, 0].max())
    times, tips, levels = [], [], []
    while run.state.time < case.time.end - 1e-12:
        run.run_to(min(run.state.time + GATE_SAMPLE, case.time.end))
        times.append(run.state.time)
        tips.append(float(run.state.sets["solid"]["x"][:, 0].max()) - tip0)
        levels.append(run.probe("level")[0])
    times, tips, levels = np.array(times), np.array(tips), np.array(levels)
    window = times >= GATE_WINDOW
    mean_tip = float(tips[window].mean())
    mean_level = float(levels[window].mean())
    mat = case.materials["rubber"]
    rho_w = case.materials["water"].density
    reference, _ = gate_deflection_large(mean_level, 0.1, 0.005, mat, rho_w)
    linear = gate_deflection(mean_level, 0.1, 0.005, mat, rho_w)
    nominal = gate_deflection(0.1, 0.1, 0.005, mat, rho_w)
    result = Result("elastic gate", f"dx={spacing:g}", runtime=time.perf_counter() - start)
    result.checks.append(
        Check(
            "tip deflection error",
            100 * abs(mean_tip / reference - 1.0),
            100 * GATE_TOL,
            "%",
            f"mean tip deflection {1e3 * mean_tip:.2f} mm over t >= {GATE_WINDOW} s (range"
            f" {1e3 * tips[window].min():.1f} to {1e3 * tips[window].max():.1f} mm) against"
            f" {1e3 * reference:.2f} mm at the mean water level {mean_level:.4f} m (linear"
            f" {1e3 * linear:.2f} mm; {1e3 * nominal:.2f} mm at 0.1 m)",
        )
    )
    result.series = {"time [s]": times, "tip deflection [m]": tips, "water level [m]": levels}
    result.info = {
        "large-deflection reference at the mean level [m]": reference,
        "linear reference at the mean level [m]": linear,
        "linear reference at 0.1 m [m]": nominal,
        "particles lost (spilled past the domain)": int(run.count0 - len(run.state.fluid["mass"])),
    }
    return result
