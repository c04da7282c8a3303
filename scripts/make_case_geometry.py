#!/usr/bin/env python
"""Write the generated geometry files of the example cases into ``cases/geometry/``.

usage: python scripts/make_case_geometry.py [--out DIR]

Files (all deterministic; rerun after changing a dimension below and commit the result;
``--thickness 0.005`` writes the die cavity with 5 mm sections and ``--coaster-thickness
0.005`` the coaster 5 mm thick, for runs at 1 mm spacing):

  hpdc_cavity.stl       binary STL, the closed surface of a thin-walled die cavity for
                        cases/hpdc_jet_3d.yaml (the volume the metal fills, fluid inside)
  valley_terrain.csv    heightmap grid for cases/dam_break_terrain_3d.yaml
  hpdc_coaster.stl      binary STL, the closed surface of the coaster cavity (a disc with
                        a gate and a chamber below it) for cases/hpdc_coaster_*_3d.yaml
  lava_slope.csv        heightmap grid for cases/lava_runout_3d.yaml
  koyna_ground_motion.csv  synthetic ground acceleration (t, ax, ay) for
                        cases/koyna_dam_2d.yaml
  tsunami_coast.csv     heightmap grid of a sloping coast with a bay for
                        cases/tsunami_coast_3d.yaml

The cavity is a union of axis-aligned boxes. Its surface is made exactly and with few
triangles: the box faces' coordinates cut space into a rectilinear grid of cells, a cell
is filled when its centre lies in a box, and every face between a filled and an empty
cell becomes two triangles with the outward normal. The surface is closed and
edge-manifold as long as no two filled cells touch along an edge only (true here).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent

# --- the die cavity of cases/hpdc_jet_3d.yaml ------------------------------------------
#: section (casting wall) thickness [m]: 5 spacings at the case's default 2 mm. Thinner
#: sections choke the jet at that spacing: the fluid keeps about a spacing off dynamic
#: walls, so a 3-spacing slot passes one or two rows and the gate floods back.
T = 0.010
#: depth of the rim in y, from the plate's back face [m]
D = 0.024


def cavity_boxes(t: float = T) -> list[tuple[tuple[float, ...], tuple[float, ...]]]:
    """(min, max) corners [m] of the cavity's boxes for section thickness ``t``.

    x runs along the plate, y through its thickness, z up; the gate comes from below.
    """
    return [
        ((0.000, 0.000, 0.000), (0.100, t, 0.060)),  # plate 100 x 60 mm, t thick
        ((0.000, 0.000, 0.000), (0.100, D, t)),  # bottom rim
        ((0.000, 0.000, 0.060 - t), (0.100, D, 0.060)),  # top rim
        ((0.000, 0.000, 0.000), (t, D, 0.060)),  # left rim
        ((0.100 - t, 0.000, 0.000), (0.100, D, 0.060)),  # right rim
        ((0.050 - t / 2, 0.000, 0.020), (0.050 + t / 2, D, 0.040)),  # a rib on the plate
        # gate from below, 24 mm x (t + 4 mm): a spacing wider on every side than the jet
        ((0.038, -0.002, -0.025), (0.062, t + 0.002, 0.000)),
        # chamber round the inlet (a shot sleeve's end): the case's 20 mm x t inlet patch
        # sits 7 mm above its floor and 8-10 mm from its sides, more than a kernel support
        # from every wall (wall particles that near an inlet lose density and suck fluid in)
        ((0.030, -0.008, -0.045), (0.070, t + 0.008, -0.025)),
    ]


# --- the terrain of cases/dam_break_terrain_3d.yaml -------------------------------------
#: grid: x from 0 to 3.2 m, y from -0.8 to 0.8 m, node spacing 0.04 m (81 x 41 nodes)
TERRAIN_X = np.linspace(0.0, 3.2, 81)
TERRAIN_Y = np.linspace(-0.8, 0.8, 41)


def terrain_height(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Valley terrain z(x, y) [m]: a 0.12 slope down the valley (+x), a parabolic cross
    section rising 0.3 m to the sides, a steep back wall at x = 0 holding the lake, and
    two Gaussian hills in the flood path."""
    z = 0.45 - 0.12 * x + 0.3 * (y / 0.8) ** 2 + 0.5 * np.exp(-x / 0.12)
    z += 0.18 * np.exp(-((x - 1.6) ** 2 + (y - 0.25) ** 2) / (2 * 0.15**2))
    z += 0.12 * np.exp(-((x - 2.4) ** 2 + (y + 0.3) ** 2) / (2 * 0.12**2))
    return z


# --- the coaster die of cases/hpdc_coaster_thermal_3d.yaml and its isothermal twin ----
#: coaster radius and thickness [m]: a 60 mm disc, 10 mm thick (5 spacings at the
#: cases' 2 mm; thinner sections choke, see T above)
COASTER_R = 0.030
COASTER_T = 0.010
#: gate: 12 mm wide (x) through the coaster's thickness, from the disc's rim down to
#: z = COASTER_GATE_Z, where it opens into the chamber's top
COASTER_GATE_W = 0.012
COASTER_GATE_Z = -0.050
#: chamber round the inlet, below the gate: x and z ranges [m], and its overhang in y
#: beyond the coaster's faces; the cases' 16 mm x 10 mm inlet patch sits 6 mm above its
#: floor, 8 mm from its x sides and 7 mm from its y sides, more than a kernel support
#: (5.2 mm at 2 mm spacing) from every wall
COASTER_CHAMBER_X = (-0.016, 0.016)
COASTER_CHAMBER_Z = (-0.070, COASTER_GATE_Z)
COASTER_CHAMBER_DY = 0.007
#: edges of the polygon standing for the disc's circle (all round)
COASTER_SEGMENTS = 96


def coaster_outline(
    r: float = COASTER_R, w: float = COASTER_GATE_W, zg: float = COASTER_GATE_Z
) -> np.ndarray:
    """The x-z outline (n, 2) of disc and gate: from the gate's bottom right corner up
    its side, round the circle, down its left side; the last edge is the gate's bottom."""
    half = w / 2
    a0 = -np.pi / 2 + np.arcsin(half / r)  # where the gate's right side meets the circle
    a1 = 3 * np.pi / 2 - np.arcsin(half / r)  # ... its left side
    n = max(2, int(np.ceil((a1 - a0) / (2 * np.pi) * COASTER_SEGMENTS)))
    a = np.linspace(a0, a1, n + 1)
    arc = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
    return np.vstack([[[half, zg]], arc, [[-half, zg]]])


def coaster_surface(t: float = COASTER_T) -> np.ndarray:
    """Triangles (T, 3, 3) of the closed coaster cavity surface, normals outward."""
    outline = coaster_outline()
    half = COASTER_GATE_W / 2
    zg = COASTER_GATE_Z
    (cx0, cx1), cz0 = COASTER_CHAMBER_X, COASTER_CHAMBER_Z[0]
    cy0, cy1 = -COASTER_CHAMBER_DY, t + COASTER_CHAMBER_DY

    def xz(p, y):  # (x, z) -> (x, y, z)
        return np.array([p[0], y, p[1]])

    tris = []
    n = len(outline)
    for i in range(n):
        p, q = outline[i], outline[(i + 1) % n]
        if i < n - 1:  # side wall of the prism (the gate's bottom is open to the chamber)
            tris += [
                [xz(p, 0.0), xz(q, 0.0), xz(q, t)],
                [xz(p, 0.0), xz(q, t), xz(p, t)],
            ]
        # the two faces: fans from the disc's centre (the outline is star-shaped about it)
        c = np.zeros(2)
        tris += [[xz(c, 0.0), xz(p, 0.0), xz(q, 0.0)], [xz(c, t), xz(p, t), xz(q, t)]]

    def quad(a, b, c, d):
        return [[a, b, c], [a, c, d]]

    def box_face(axis, value, lo, hi):  # an axis-aligned rectangle, corners in order
        u, v = [k for k in range(3) if k != axis]
        corners = []
        for cu, cv in ((lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])):
            pt = np.zeros(3)
            pt[axis], pt[u], pt[v] = value, cu, cv
            corners.append(pt)
        return quad(*corners)

    # chamber: its faces cut at the gate opening's x and y, so that every edge is shared
    # by exactly two triangles (no T-junctions); the top's middle rectangle is the opening
    xs, ys = (cx0, -half, half, cx1), (cy0, 0.0, t, cy1)
    for i in range(3):
        for j in range(3):
            tris += box_face(2, cz0, (xs[i], ys[j]), (xs[i + 1], ys[j + 1]))
            if (i, j) != (1, 1):
                tris += box_face(2, zg, (xs[i], ys[j]), (xs[i + 1], ys[j + 1]))
        tris += box_face(0, cx0, (ys[i], cz0), (ys[i + 1], zg))
        tris += box_face(0, cx1, (ys[i], cz0), (ys[i + 1], zg))
        tris += box_face(1, cy0, (xs[i], cz0), (xs[i + 1], zg))
        tris += box_face(1, cy1, (xs[i], cz0), (xs[i + 1], zg))
    tris = np.array(tris, dtype=float)
    return _orient_outward(tris, lambda p: _in_coaster(p, outline, t))


def _in_coaster(p: np.ndarray, outline: np.ndarray, t: float) -> np.ndarray:
    """Whether points p (n, 3) lie inside the coaster cavity (prism or chamber)."""
    (cx0, cx1), (cz0, cz1) = COASTER_CHAMBER_X, COASTER_CHAMBER_Z
    cy0, cy1 = -COASTER_CHAMBER_DY, t + COASTER_CHAMBER_DY
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    box = (x > cx0) & (x < cx1) & (y > cy0) & (y < cy1) & (z > cz0) & (z < cz1)
    # point in the outline polygon by crossings
    inside = np.zeros(len(p), dtype=bool)
    q = np.roll(outline, -1, axis=0)
    for (ax, az), (bx, bz) in zip(outline, q, strict=True):
        crosses = (az > z) != (bz > z)
        xc = ax + (z - az) * (bx - ax) / np.where(bz != az, bz - az, 1.0)
        inside ^= crosses & (x < xc)
    return box | (inside & (y > 0.0) & (y < t))


def _orient_outward(tris: np.ndarray, inside) -> np.ndarray:
    """Flip the triangles whose normal points into the solid (``inside`` of a point just
    off the triangle's centroid along its normal)."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    probe = tris.mean(axis=1) + 1e-6 * n
    flip = inside(probe)
    tris[flip] = tris[flip][:, ::-1]
    return tris


# --- the slope of cases/lava_runout_3d.yaml ----------------------------------------------
#: grid: x from 0 to 64 m, y from -8 to 8 m, node spacing 0.5 m (129 x 33 nodes)
LAVA_X = np.linspace(0.0, 64.0, 129)
LAVA_Y = np.linspace(-8.0, 8.0, 33)


def lava_slope_height(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Slope z(x, y) [m]: a 10 degree slope down +x that rounds off (over about 4 m)
    into a plain at x = 32 m, with a shallow valley across it (2 m higher at y = +-8 m)
    that keeps the flow off the sides (the heightmap has no side walls: lava reaching
    its edges falls off and creeps under it). The plain stands 2 m above z = 0, the heightmap's
    bottom: its wall band (3 layers at 0.5 m) stops there, so a plain at z = 0 would
    have no wall particles at all."""
    s, x0, w = np.tan(np.radians(10.0)), 32.0, 2.0
    return 2.0 + s * w * np.logaddexp(0.0, (x0 - x) / w) + 2.0 * (y / 8.0) ** 2


def write_lava_slope(path: Path) -> None:
    """CSV grid of slope heights, rows of constant y (row 0 at y = -8 m)."""
    xx, yy = np.meshgrid(LAVA_X, LAVA_Y)
    z = lava_slope_height(xx, yy)
    header = (
        "# slope heights [m] for cases/lava_runout_3d.yaml, written by\n"
        "# scripts/make_case_geometry.py: 33 rows (y = -8 ... 8 m) x 129 columns\n"
        "# (x = 0 ... 64 m), node spacing 0.5 m;\n"
        "# z = 2 + tan(10 deg) 2 ln(1 + exp((32 - x) / 2)) + 2 (y/8)^2\n"
    )
    _write_grid(path, header, z)


# --- the coast of cases/tsunami_coast_3d.yaml ------------------------------------------
#: grid: x from -0.4 to 6.4 m, y from 0 to 1.0 m, node spacing 0.05 m (137 x 21 nodes)
COAST_X = np.linspace(-0.4, 6.4, 137)
COAST_Y = np.linspace(0.0, 1.0, 21)


def coast_height(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Coast z(x, y) [m]: a flat sea bed at 0.2 m (the heightmap's wall band, 3 layers
    at 0.05 m, needs it above z = 0) that rises at 1:5 from x = 3 m, through the still
    water level 0.7 m at x = 5.5 m, onto land; a bay 0.1 m deep, centred at y = 0.5 m
    and 0.25 m wide, cuts the slope and the land."""
    rise = 0.2 * 0.2 * np.logaddexp(0.0, (x - 3.0) / 0.2)  # slope 0.2, rounded over 0.2 m
    bay = 0.1 * np.exp(-(((y - 0.5) / 0.25) ** 2)) * np.clip((x - 3.0) / 2.5, 0.0, 1.0)
    return 0.2 + rise - bay


def write_coast(path: Path) -> None:
    """CSV grid of coast heights, rows of constant y (row 0 at y = 0)."""
    xx, yy = np.meshgrid(COAST_X, COAST_Y)
    z = coast_height(xx, yy)
    header = (
        "# coast heights [m] for cases/tsunami_coast_3d.yaml, written by\n"
        "# scripts/make_case_geometry.py: 21 rows (y = 0 ... 1 m) x 137 columns\n"
        "# (x = -0.4 ... 6.4 m), node spacing 0.05 m;\n"
        "# z = 0.2 + 0.04 ln(1 + exp((x - 3) / 0.2))\n"
        "#     - 0.1 exp(-((y - 0.5) / 0.25)^2) clip((x - 3) / 2.5, 0, 1)\n"
    )
    _write_grid(path, header, z)


# --- the ground motion of cases/koyna_dam_2d.yaml --------------------------------------
#: peak ground accelerations [g]: horizontal (across the dam) and vertical, the peaks
#: usually quoted for the transverse and vertical components of the 1967 Koyna record
KOYNA_PGA = (0.49, 0.34)
#: the record's sampling [s], its end [s], and the strong motion: rise from QUAKE[0]
#: over QUAKE[1], hold to QUAKE[2], decay with time constant QUAKE[3] [s]
KOYNA_DT, KOYNA_END = 0.005, 6.0
QUAKE = (1.5, 0.5, 3.0, 0.8)


def koyna_ground_motion() -> tuple[np.ndarray, np.ndarray]:
    """(t, a) of a synthetic ground acceleration, a (n, 2) [m/s^2]: per component, 40
    sinusoids of 1-10 Hz with phases from a fixed seed, under a rise-hold-decay
    envelope that is zero before QUAKE[0] (the dam settles under its weight first), each
    scaled to its peak of KOYNA_PGA and corrected by a multiple of the envelope so that
    the ground ends at rest (zero velocity at the last row). Not the 1967 record: its
    peaks and band only."""
    t = np.arange(0.0, KOYNA_END + 0.5 * KOYNA_DT, KOYNA_DT)
    start, rise, hold, decay = QUAKE
    env = np.clip((t - start) / rise, 0.0, 1.0)
    env = np.where(t > hold, np.exp(-(t - hold) / decay), env)
    rng = np.random.default_rng(1967)
    out = np.empty((len(t), 2))
    for c, pga in enumerate(KOYNA_PGA):
        freq = rng.uniform(1.0, 10.0, 40)
        phase = rng.uniform(0.0, 2.0 * np.pi, 40)
        a = env * np.sin(2.0 * np.pi * freq[:, None] * t[None, :] + phase[:, None]).sum(axis=0)
        a -= env * np.trapezoid(a, t) / np.trapezoid(env, t)
        out[:, c] = a * pga * 9.81 / np.abs(a).max()
    return t, out


def write_ground_motion(path: Path) -> None:
    """CSV of t, ax, ay (a ``kind: acceleration`` motion table)."""
    t, a = koyna_ground_motion()
    header = (
        "# synthetic ground acceleration for cases/koyna_dam_2d.yaml, written by\n"
        "# scripts/make_case_geometry.py (koyna_ground_motion): peaks 0.49 g horizontal,\n"
        "# 0.34 g vertical, 1-10 Hz, strong motion from 1.5 s; ends at rest\n"
        "t,ax,ay\n"
    )
    rows = "\n".join(f"{ti:.3f},{ax:.6f},{ay:.6f}" for ti, (ax, ay) in zip(t, a, strict=True))
    path.write_text(header + rows + "\n")


# --- writers ---------------------------------------------------------------------------


def box_union_surface(boxes) -> np.ndarray:
    """Triangles (T, 3, 3) of the closed surface of a union of boxes, normals outward."""
    lo = np.array([b[0] for b in boxes], dtype=float)
    hi = np.array([b[1] for b in boxes], dtype=float)
    edges = [np.unique(np.concatenate([lo[:, d], hi[:, d]])) for d in range(3)]
    centres = [0.5 * (e[1:] + e[:-1]) for e in edges]
    cx, cy, cz = np.meshgrid(*centres, indexing="ij")
    c = np.stack([cx, cy, cz], axis=-1)
    filled = np.zeros(cx.shape, dtype=bool)
    for a, b in zip(lo, hi, strict=True):
        filled |= np.all((c > a) & (c < b), axis=-1)
    pad = np.pad(filled, 1)
    tris = []
    for d in range(3):
        u, v = [k for k in range(3) if k != d]
        for side in (-1, 1):
            # a face of cell i on side `side` of axis d is on the surface when the
            # neighbour across it is empty
            nbr = np.roll(pad, -side, axis=d)[1:-1, 1:-1, 1:-1]
            for idx in np.argwhere(filled & ~nbr):
                p = edges[d][idx[d] + (1 if side > 0 else 0)]
                u0, u1 = edges[u][idx[u]], edges[u][idx[u] + 1]
                v0, v1 = edges[v][idx[v]], edges[v][idx[v] + 1]
                quad = np.zeros((4, 3))
                quad[:, d] = p
                quad[:, u] = [u0, u1, u1, u0]
                quad[:, v] = [v0, v0, v1, v1]
                # the corners turn counter-clockwise about +d for d = 0, 2 (y x z = x,
                # x x y = z) and about -d for d = 1 (x x z = -y): flip to face outward
                ccw_about_plus = d != 1
                if ccw_about_plus != (side > 0):
                    quad = quad[::-1]
                tris.append(quad[[0, 1, 2]])
                tris.append(quad[[0, 2, 3]])
    return np.array(tris)


def write_binary_stl(path: Path, tris: np.ndarray, name: str) -> None:
    """Binary STL (80-byte header, count, then normal, 3 corners and a 0 per facet).

    Binary rather than ASCII: meshio's reader probes every STL as binary first and warns
    of an integer overflow on ASCII files, which would show in every run's output.
    """
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    facet = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    data = np.zeros(len(tris), dtype=facet)
    data["normal"] = n
    data["corners"] = tris
    header = f"{name}: written by scripts/make_case_geometry.py".encode()[:80].ljust(80)
    with path.open("wb") as f:
        f.write(header)
        f.write(np.uint32(len(tris)).tobytes())
        f.write(data.tobytes())


def _write_grid(path: Path, header: str, heights: np.ndarray) -> None:
    """A heightmap CSV: the ``#`` comment ``header``, then one row of heights [m] per y."""
    rows = "\n".join(",".join(f"{v:.5f}" for v in row) for row in heights)
    path.write_text(header + rows + "\n")


def write_terrain(path: Path) -> None:
    """CSV grid of terrain heights, rows of constant y (row 0 at y = -0.8 m)."""
    xx, yy = np.meshgrid(TERRAIN_X, TERRAIN_Y)
    z = terrain_height(xx, yy)
    header = (
        "# terrain heights [m] for cases/dam_break_terrain_3d.yaml, written by\n"
        "# scripts/make_case_geometry.py: 41 rows (y = -0.8 ... 0.8 m) x 81 columns\n"
        "# (x = 0 ... 3.2 m), node spacing 0.04 m;\n"
        "# z = 0.45 - 0.12 x + 0.3 (y/0.8)^2 + 0.5 exp(-x/0.12)\n"
        "#     + 0.18 exp(-((x-1.6)^2 + (y-0.25)^2) / (2 0.15^2))\n"
        "#     + 0.12 exp(-((x-2.4)^2 + (y+0.3)^2) / (2 0.12^2))\n"
    )
    _write_grid(path, header, z)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "cases" / "geometry")
    parser.add_argument(
        "--thickness",
        type=float,
        default=T,
        help=f"section thickness of the die cavity [m] (default {T}); give the case's"
        " inlet patch the same y extent",
    )
    parser.add_argument(
        "--coaster-thickness",
        type=float,
        default=COASTER_T,
        help=f"thickness of the coaster [m] (default {COASTER_T}); give the cases' inlet"
        " patch the same y extent",
    )
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    stl = args.out / "hpdc_cavity.stl"
    tris = box_union_surface(cavity_boxes(args.thickness))
    write_binary_stl(stl, tris, "hpdc_cavity")
    print(f"{stl}: {len(tris)} triangles")
    csv = args.out / "valley_terrain.csv"
    write_terrain(csv)
    print(f"{csv}: {len(TERRAIN_Y)} x {len(TERRAIN_X)} heights")
    stl = args.out / "hpdc_coaster.stl"
    tris = coaster_surface(args.coaster_thickness)
    write_binary_stl(stl, tris, "hpdc_coaster")
    print(f"{stl}: {len(tris)} triangles")
    csv = args.out / "lava_slope.csv"
    write_lava_slope(csv)
    print(f"{csv}: {len(LAVA_Y)} x {len(LAVA_X)} heights")
    csv = args.out / "koyna_ground_motion.csv"
    write_ground_motion(csv)
    print(f"{csv}: {int(round(KOYNA_END / KOYNA_DT)) + 1} rows")
    csv = args.out / "tsunami_coast.csv"
    write_coast(csv)
    print(f"{csv}: {len(COAST_Y)} x {len(COAST_X)} heights")


if __name__ == "__main__":
    main()
