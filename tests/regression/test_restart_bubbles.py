"""Bubbles restart bit for bit (issue 16): bubbles born at a sparger, a shallow emitter
and the nucleation sites of a heater, merging, bouncing, splitting and leaving at the
surface (tests/data/bubbles_restart_2d.yaml), run straight and run to half then
restarted with ``sphcli run`` and ``sphcli restart``, with both integrators, end in the
same state (the bubbles, the emitters' phases and generator words, the counters) and the
same probe rows. Their frames (their own point set, part 2 of the pvd) and the totals
probe's bubble columns."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from test_restart import newest_checkpoint, straight_and_split

from sphcli.io.checkpoints import read_checkpoint
from sphcli.io.frames import read_frame
from sphcli.physics.bubbles import BOUNCED, EMITTED, ESCAPED, MERGED, SPLIT, sphere_diameter
from sphcli.plots import _draw_point_sets, plt

DATA = Path(__file__).resolve().parents[1] / "data"
CASE = DATA / "bubbles_restart_2d.yaml"
NAME = "bubbles_restart"


def pvd_parts(run_dir: Path) -> dict[str, list[tuple[str, str]]]:
    """(timestep, file) of each part of the run's pvd."""
    out: dict[str, list[tuple[str, str]]] = {}
    for ds in ET.parse(run_dir / f"{NAME}.pvd").getroot().iter("DataSet"):
        out.setdefault(ds.attrib["part"], []).append((ds.attrib["timestep"], ds.attrib["file"]))
    return out


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_bubbles_restart_bit_for_bit(tmp_path, integrator):
    straight, split, half = straight_and_split(
        CASE, NAME, 0.1, tmp_path, "--set", f"numerics.integrator={integrator}"
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, NAME))
    counts = half.extra["bubbles_counts"]
    # every source bore, and the bubbles met each other and the surface before the restart
    assert counts[EMITTED] > 100 and counts[MERGED] > 0 and counts[BOUNCED] >= 0
    assert counts[ESCAPED] > 0 and counts[SPLIT] >= 0
    assert len(half.extra["bubbles_x"]) > 0
    assert final.extra["bubbles_counts"][EMITTED] > counts[EMITTED]
    # the emitters' phases and words moved on after the restart
    assert not np.array_equal(final.extra["bubbles_rng"], half.extra["bubbles_rng"])
    # the frames of the restarted run are those of the straight run, bubbles included
    assert pvd_parts(split) == pvd_parts(straight)


@pytest.mark.parametrize(
    "integrator", [pytest.param("predictor_corrector", marks=pytest.mark.slow), "symplectic"]
)
def test_bubbles_meeting_walls_and_grains_restart_bit_for_bit(tmp_path, integrator):
    """Bubbles bouncing off and resting under a wall block and bouncing off grains,
    which take the impulses (tests/data/bubbles_grains_restart_2d.yaml), restart bit
    for bit: the bubbles and the grains (their velocities, angular momenta and spheres),
    as ``straight_and_split`` compares every array of the state. The predictor-corrector
    run (62 s, the default suite's longest test) is a slow test; the default suite keeps
    the symplectic one here and both integrators in ``test_bubbles_restart_bit_for_bit``."""
    straight, _, half = straight_and_split(
        DATA / "bubbles_grains_restart_2d.yaml",
        "bubbles_grains_restart",
        0.2,
        tmp_path,
        "--set",
        f"numerics.integrator={integrator}",
    )
    final, _ = read_checkpoint(newest_checkpoint(straight, "bubbles_grains_restart"))
    ex = final.extra
    assert half.extra["bubbles_counts"][BOUNCED] > 0
    x, radius = ex["bubbles_x"], 0.5 * sphere_diameter(ex["bubbles_volume"])
    # some rest under the lid (its underside y = 0.05 over 0.06 < x < 0.09), none in it
    # up to its edges, where the underside's last particles carry the side's normal
    # (physics/grains.py "Walls"; measured 4e-15 of the radius)
    under = (x[:, 0] > 0.06) & (x[:, 0] < 0.09) & (x[:, 1] < 0.05)
    top = x[under, 1] + radius[under]
    assert (top - 0.05 <= 1e-12 * radius[under]).all()
    assert np.isclose(top, 0.05, rtol=0, atol=1e-9).any()
    # and none is inside a grain (the grains move in their own sub-steps before)
    gap = np.linalg.norm(x[:, None, :2] - ex["sphere_x"][None], axis=2)
    gap -= radius[:, None] + 0.5 * ex["sphere_diameter"][None]
    assert gap.min() >= -1e-12


def test_bubble_frames_and_totals(tmp_path):
    """Each frame has the bubbles as their own point set (``<name>_bubbles_NNNNNN.vtu``,
    part 2 of the pvd) with diameter, velocity and id; the totals probe gives their
    count, gas volume and how many escaped, as the state holds them."""
    # to 0.06 s: the shallow emitter's first bubbles (born from 0.01 s) have left by then
    straight, _, _ = straight_and_split(CASE, NAME, 0.06, tmp_path)
    parts = pvd_parts(straight)
    assert set(parts) == {"0", "2"}
    assert [t for t, _ in parts["2"]] == [t for t, _ in parts["0"]]
    assert all(f.startswith(f"frames/{NAME}_bubbles_") for _, f in parts["2"])
    final, _ = read_checkpoint(newest_checkpoint(straight, NAME))
    ex = final.extra
    time, arrays = read_frame(straight / parts["2"][-1][1])
    assert time == pytest.approx(0.06)
    n = len(ex["bubbles_volume"])
    assert n > 0 and arrays["x"].shape == (n, 3)
    np.testing.assert_array_equal(arrays["x"], ex["bubbles_x"])
    np.testing.assert_array_equal(arrays["id"], ex["bubbles_id"])
    np.testing.assert_array_equal(arrays["velocity"], ex["bubbles_v"])
    np.testing.assert_array_equal(arrays["diameter"], sphere_diameter(ex["bubbles_volume"]))
    header, *rows = (straight / "probes" / "totals.csv").read_text().splitlines()
    columns = header.split(",")
    last = dict(zip(columns, map(float, rows[-1].split(",")), strict=True))
    assert last["time"] == pytest.approx(0.06)
    assert last["bubbles"] == n
    # 2D: per metre of depth, rows of spheres a particle spacing (5 mm) apart along z
    assert last["gas_volume"] == 1.0 / 0.005 * ex["bubbles_volume"].sum()
    assert last["escaped_bubbles"] == ex["bubbles_counts"][ESCAPED] > 0
    # ``sphcli postprocess render`` draws them over the particles, one circle each
    fig, ax = plt.subplots()
    _draw_point_sets(ax, straight / parts["0"][-1][1], (0, 1), None)
    (circles,) = ax.collections
    np.testing.assert_array_equal(circles.get_offsets(), ex["bubbles_x"][:, :2])
    plt.close(fig)
