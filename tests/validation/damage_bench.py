"""Brittle-damage validation runners (issue 14, VALIDATION.md section 8), shared by
tests/validation/damage and ``scripts/validate.py``; the ``Check``/``Result`` shapes are
those of validation_bench. The checks are the issue's; none is tuned to the results."""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from validation_bench import Check, Result, load

from sphcli.setup import build_simulation

ROD_LENGTH = 0.1  # [m], tests/validation/damage/rod.yaml
ROD_RATES = (1.0e2, 1.0e3, 1.0e4)  # tensile strain rates [1/s] (issue 14)
ROD_THICKNESS = 5  # particles across the rod (issue 14: 4-6)
ROD_STRAIN = 0.03  # total strain at which the fragments are counted [-]
BROKEN = 1.0 - 1e-9  # D at or above this is fully damaged: it links nothing


def fragments(x: np.ndarray, damage: np.ndarray, support: float) -> tuple[int, np.ndarray]:
    """(count, sizes) of the fragments: connected sets of the particles with D < 1,
    two of them connected when closer than the kernel support (issue 14)."""
    whole = damage < BROKEN
    pts = x[whole]
    if not len(pts):
        return 0, np.zeros(0, dtype=np.int64)
    pairs = cKDTree(pts).query_pairs(support, output_type="ndarray")
    n = len(pts)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    count, labels = connected_components(graph, directed=False)
    return int(count), np.bincount(labels)


def _rod_case(rate: float, spacing: float):
    speed = 0.5 * ROD_LENGTH * rate  # of either held end
    return load(
        "damage",
        "rod",
        [
            f"particles.spacing={spacing}",
            f"bodies[0].shape.max=[{ROD_LENGTH!r}, {ROD_THICKNESS * spacing!r}]",
            f'bodies[0].initial.velocity=["{rate!r}*(x - 0.05)", 0.0]',
            f"bodies[0].held[0].motion.velocity=[{-speed!r}, 0.0]",
            f"bodies[0].held[1].motion.velocity=[{speed!r}, 0.0]",
            f"time.end={ROD_STRAIN / abs(rate)!r}",
        ],
    )


def rod_run(rate: float, spacing: float = 0.00025) -> dict:
    """One rod pulled (``rate`` > 0) or pushed (< 0) at a constant strain rate to the
    total strain ``ROD_STRAIN``: the fragments at the end, the largest damage, and the
    fully damaged fraction of the free (not held) particles."""
    case = _rod_case(rate, spacing)
    sim = build_simulation(case)
    sim.run(case.time.end)
    solid = sim.state.sets["solid"]
    damage = solid["damage"]
    free = solid["held"] == 0
    count, sizes = fragments(solid["x"], damage, sim.config.support)
    return {
        "rate": rate,
        "fragments": count,
        "largest": int(sizes.max()) if len(sizes) else 0,
        "max_damage": float(damage.max()),
        "broken_fraction": float(np.mean(damage[free] >= BROKEN)),
        "particles": len(damage),
        "steps": sim.state.step,
    }


def run_rod(spacing: float = 0.00025) -> Result:
    """Validation 3 of issue 14: the rod at the three tensile rates and once in
    compression. Checks: (a) the fragment count rises strictly with the strain rate;
    (b) damage localises at the lowest rate: the rod is broken (at least 2 fragments)
    by fully damaged bands that take less than half of its free particles; (c) no
    damage at all under compression at the middle rate."""
    start = time.perf_counter()
    runs = [rod_run(rate, spacing) for rate in ROD_RATES]
    pushed = rod_run(-ROD_RATES[1], spacing)
    result = Result("rod fragmentation", f"dx={spacing:g}", runtime=time.perf_counter() - start)
    counts = [run["fragments"] for run in runs]
    rises = sum(1 for a, b in zip(counts, counts[1:], strict=False) if b <= a)
    result.checks.append(
        Check(
            "rates without more fragments",
            rises,
            0,
            "",
            "fragments at rates "
            + ", ".join(f"{r['rate']:.0e}/s: {r['fragments']}" for r in runs)
            + f" (total strain {ROD_STRAIN:g})",
        )
    )
    low = runs[0]
    result.checks.append(
        Check(
            "broken fraction at the lowest rate",
            low["broken_fraction"] if low["fragments"] >= 2 else 1.0,
            0.5,
            "",
            f"{low['fragments']} fragments, {100 * low['broken_fraction']:.1f} % of the free"
            f" particles fully damaged (largest fragment {low['largest']} of"
            f" {low['particles']})",
        )
    )
    result.checks.append(
        Check(
            "damage under compression",
            pushed["max_damage"],
            0.0,
            "",
            f"max D = {pushed['max_damage']:.3g} at -{ROD_RATES[1]:.0e}/s to strain {ROD_STRAIN:g}",
        )
    )
    result.info = {"runs": runs, "compression": pushed}
    return result


COMPRESSION_SAMPLE = 2.5e-6  # [s] between samples of the compression run
COMPRESSION_SEEDS = (1, 2, 3, 4, 5)  # flaw draws: the symmetry is judged over them
END_ZONE = 0.15  # the platen zones: within this fraction of the height of either end
EDGE_ZONE = 0.1  # the free-edge bands: within this fraction of the width of either side


def compression_run(spacing: float, seed: int) -> dict:
    """One compression run (tests/validation/damage/compression.yaml) with flaw seed
    ``seed``, sampled every ``COMPRESSION_SAMPLE`` on the current positions:
    ``first``: when a particle first has D > 0.5, and the fraction of such particles
    outside the platen zones (``END_ZONE`` of the height at either end);
    ``spread``: when a tenth of the specimen has D > 0.5, the signed asymmetry
    (n_top - n_bottom) / (n_top + n_bottom) of those particles about the mid-plane, and,
    between the platen zones (where the vertical faults run; the platen corners, which
    the friction loads, start the damage), the mean D of the free-edge bands
    (``EDGE_ZONE`` of the width at either side) and of the interior."""
    case = load(
        "damage",
        "compression",
        [f"particles.spacing={spacing}", f"materials.basalt.damage.seed={seed}"],
    )
    sim = build_simulation(case)
    out = {"seed": seed, "first": None, "spread": None}
    while sim.state.time < case.time.end - 1e-15 and out["spread"] is None:
        sim.run(min(sim.state.time + COMPRESSION_SAMPLE, case.time.end))
        solid = sim.state.sets["solid"]
        x, y, damage = solid["x"][:, 0], solid["x"][:, 1], solid["damage"]
        bottom, top = y.min(), y.max()
        cracked = damage > 0.5
        if out["first"] is None and cracked.any():
            zone = END_ZONE * (top - bottom)
            near = (y[cracked] < bottom + zone) | (y[cracked] > top - zone)
            out["first"] = (sim.state.time, float(np.mean(~near)), int(cracked.sum()))
        if cracked.mean() >= 0.1:
            mid = 0.5 * (bottom + top)
            n_top = int(np.sum(cracked & (y > mid)))
            n_bottom = int(cracked.sum()) - n_top
            left, right = x.min(), x.max()
            band = EDGE_ZONE * (right - left)
            zone = END_ZONE * (top - bottom)
            body = (y > bottom + zone) & (y < top - zone)
            edge = (x < left + band) | (x > right - band)
            out["spread"] = (
                sim.state.time,
                (n_top - n_bottom) / (n_top + n_bottom),
                float(damage[edge & body].mean()),
                float(damage[~edge & body].mean()),
            )
    return out


def run_compression(spacing: float = 0.002) -> Result:
    """Validation 4 of issue 14: uniaxial compression between closing platens, one run
    per flaw seed of ``COMPRESSION_SEEDS`` (``compression_run``). Checks:
    (a) damage starts at the platens: over the seeds, the largest fraction of the first
        particles at D > 0.5 that lie outside the platen zones (0);
    (b) the pattern is symmetric about the mid-plane within the flaw noise: the mean
        over the seeds of the signed top-bottom asymmetry is within three of its
        standard errors of zero (each seed's flaws make its own asymmetry; a bias of
        the scheme toward one platen would shift the mean);
    (c) the free edges stay less damaged than the interior (the seed: "fracture
        parallel to but inside the edges"): over the seeds, the largest ratio of the
        edge bands' mean D to the interior's between the platen zones, below 1."""
    start = time.perf_counter()
    runs = [compression_run(spacing, seed) for seed in COMPRESSION_SEEDS]
    result = Result("uniaxial compression", f"dx={spacing:g}", runtime=time.perf_counter() - start)
    missing = [run["seed"] for run in runs if run["spread"] is None]
    if missing:
        result.checks.append(
            Check("seeds without a tenth at D > 0.5", len(missing), 0, "", f"seeds {missing}")
        )
        return result
    outside = max(run["first"][1] for run in runs)
    result.checks.append(
        Check(
            "first damage outside the platen zones",
            outside,
            0.0,
            "",
            "first D > 0.5 at t = "
            + ", ".join(f"{run['first'][0] * 1e6:.1f}" for run in runs)
            + " us",
        )
    )
    asym = np.array([run["spread"][1] for run in runs])
    error = asym.std(ddof=1) / math.sqrt(len(asym))
    result.checks.append(
        Check(
            "mean top-bottom asymmetry / 3 standard errors",
            abs(asym.mean()) / (3.0 * error),
            1.0,
            "",
            "asymmetries " + ", ".join(f"{a:+.2f}" for a in asym) + f" (mean {asym.mean():+.3f},"
            f" standard error {error:.3f})",
        )
    )
    ratios = [run["spread"][2] / run["spread"][3] for run in runs]
    result.checks.append(
        Check(
            "edge damage / interior damage",
            max(ratios),
            1.0,
            "",
            "mean D at the edges over the interior's: " + ", ".join(f"{r:.3f}" for r in ratios),
        )
    )
    result.info = {"runs": runs}
    return result
