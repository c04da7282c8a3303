"""Mooring lines (sphcli/physics/mooring.py, MoorDyn v2): a run restarted from a
checkpoint gives the forces of the straight run to the last bit (2-D and 3-D, seabed
contact included); a checkpoint of a different line is refused; 2-D lines are 3-D lines
in the vertical plane; a line above the water moves as one in air; a zero step reads
the forces without advancing; the input checks name the line and the key."""

import math

import numpy as np
import pytest

from sphcli.io.checkpoints import read_checkpoint, write_checkpoint
from sphcli.physics.mooring import MooringLine, Moorings, check_line, fairlead_warning
from sphcli.solver.state import SimulationState


def catenaries(dim: int) -> list[MooringLine]:
    """Two chain catenaries, partly on the seabed at -50 m, and a taut tendon."""
    if dim == 3:
        f1, a1 = (5.0, 0.0, -5.0), (150.0, 0.0, -50.0)
        f2, a2 = (-5.0, 0.0, -5.0), (-120.0, 60.0, -50.0)
        f3, a3 = (0.0, 0.0, -8.0), (0.0, 0.0, -50.0)
    else:
        f1, a1 = (5.0, -5.0), (150.0, -50.0)
        f2, a2 = (-5.0, -5.0), (-130.0, -50.0)
        f3, a3 = (0.0, -8.0), (0.0, -50.0)
    chain = {"youngs_modulus": 2.0e10, "diameter": 0.1, "mass_per_length": 60.0}
    return [
        MooringLine("east", "buoy", f1, a1, 170.0, segments=12, seabed=-50.0, **chain),
        MooringLine("west", "buoy", f2, a2, 160.0, segments=12, seabed=-50.0, **chain),
        MooringLine("tendon", "buoy", f3, a3, 41.9, segments=6, **chain),
    ]


def fairlead_motion(lines, dim, t):
    """Fairleads surging and heaving together (a moving body), world coordinates."""
    w = 2.0 * math.pi / 3.0
    x = np.array([ln.fairlead for ln in lines], dtype=np.float64)
    v = np.zeros_like(x)
    x[:, 0] += 2.0 * math.sin(w * t)
    v[:, 0] = 2.0 * w * math.cos(w * t)
    x[:, dim - 1] += 0.3 * math.sin(2.0 * w * t)
    v[:, dim - 1] = 0.6 * w * math.cos(2.0 * w * t)
    return x, v


def run(moor, lines, dim, steps, dt):
    out = []
    for i in range(*steps):
        x, v = fairlead_motion(lines, dim, i * dt)
        out.append(np.concatenate([moor.forces(i * dt, dt, x, v).ravel(), moor.tensions().ravel()]))
    return np.array(out)


@pytest.mark.parametrize("dim", [2, 3])
def test_restart_is_bit_exact(dim, tmp_path):
    """Straight 400 steps against 200 steps, a checkpoint through HDF5, a fresh
    ``Moorings`` loading it, and 200 more: every force and tension equal (0 ulp)."""
    lines = catenaries(dim)
    dt, n, k = 2.0e-3, 400, 200
    args = {"dim": dim, "gravity": 9.81, "water_density": 1025.0, "water_level": 0.0}
    straight = Moorings(lines, **args)
    ref = run(straight, lines, dim, (0, n), dt)

    first = Moorings(lines, **args)
    run(first, lines, dim, (0, k), dt)
    state = SimulationState(dim=dim, sets={}, time=k * dt, extra=first.save())
    path = write_checkpoint(tmp_path / "c.h5", state, meta={})
    first.close()
    restored, _ = read_checkpoint(path)
    second = Moorings(lines, **args)
    second.load(restored.extra)
    np.testing.assert_array_equal(second.tensions().ravel(), ref[k - 1, len(lines) * dim :])
    again = run(second, lines, dim, (k, n), dt)
    assert np.array_equal(again, ref[k:])
    assert np.abs(ref).max() > 1e4  # the lines did pull


def test_two_d_line_is_the_three_d_line_in_its_plane():
    """A 2-D line (x, y) gives the forces of the 3-D line (x, 0, y), its z component
    as the 2-D y component."""
    l3, l2 = catenaries(3)[0], catenaries(2)[0]
    args = {"gravity": 9.81, "water_density": 1025.0, "water_level": 0.0}
    m3 = Moorings([l3], dim=3, **args)
    m2 = Moorings([l2], dim=2, **args)
    for i in range(50):
        x3, v3 = fairlead_motion([l3], 3, i * 1e-3)
        x2, v2 = fairlead_motion([l2], 2, i * 1e-3)
        f3 = m3.forces(i * 1e-3, 1e-3, x3, v3)
        f2 = m2.forces(i * 1e-3, 1e-3, x2, v2)
    np.testing.assert_array_equal(f2[0], f3[0, [0, 2]])
    assert abs(f3[0, 1]) < 1e-9 * abs(f3[0, 0])
    np.testing.assert_array_equal(m2.tensions(), m3.tensions())


def test_catenary_rests_on_the_seabed_and_pulls_outward():
    """The slack east line lies partly on the seabed: its fairlead force points at the
    anchor side and down, and the anchor tension (only the horizontal pull is left
    at a grounded anchor) is below the fairlead's."""
    line = catenaries(3)[0]
    moor = Moorings([line], dim=3, gravity=9.81, water_density=1025.0, water_level=0.0)
    x = np.array([line.fairlead])
    for i in range(200):
        f = moor.forces(i * 1e-3, 1e-3, x, np.zeros_like(x))
    fair, anchor = moor.tensions()[0]
    assert f[0, 0] > 0.0 and f[0, 2] < 0.0
    assert anchor < fair
    # vertical pull at the fairlead: the submerged weight of the hanging part only
    wet = (line.mass_per_length - 1025.0 * line.area) * 9.81
    assert -f[0, 2] < 0.8 * wet * line.length


def test_check_line_names_line_and_key():
    good = catenaries(3)[0]
    assert check_line(good, 3) == []
    slack = MooringLine("loose", "buoy", (0.0, 0.0, -5.0), (0.0, 0.0, -50.0), 60.0, 2e10, 0.1, 60.0)
    (msg,) = check_line(slack, 3)
    assert "'loose'" in msg and "`length`" in msg and "`seabed`" in msg
    assert check_line(MooringLine(**{**slack.__dict__, "seabed": -50.0}), 3) == []
    buried = MooringLine(**{**good.__dict__, "seabed": -40.0})
    assert any("`anchor`" in m and "below the `seabed`" in m for m in check_line(buried, 3))
    assert any("`fairlead` needs 3" in m for m in check_line(catenaries(2)[0], 3))
    bad = MooringLine(**{**good.__dict__, "diameter": -1.0, "segments": 0})
    msgs = check_line(bad, 3)
    assert any("`diameter`" in m for m in msgs) and any("`segments`" in m for m in msgs)
    with pytest.raises(ValueError, match="'loose'"):
        Moorings([slack], dim=3, gravity=9.81)


def test_fairlead_warning():
    line = catenaries(3)[0]
    near = np.array([[5.0, 0.0, -5.02], [0.0, 0.0, 0.0]])
    assert fairlead_warning(line, near, tolerance=0.05) is None
    far = near + [0.0, 0.0, 1.0]
    msg = fairlead_warning(line, far, tolerance=0.05)
    assert "'east'" in msg and "'buoy'" in msg and "`fairlead`" in msg


def test_line_above_the_water_is_a_line_in_air():
    """MoorDyn gives nodes above the still-water level their dry weight and no drag or
    added mass: a line wholly above it moves as with no water at all (to the rounding
    of the shifted vertical coordinate)."""
    line = MooringLine("t", "b", (0.0, 0.0, -10.3), (0.0, 0.0, 0.0), 10.0, 5.0e9, 0.01, 0.5, 10)
    out = []
    for rho, level in ((0.0, None), (1025.0, -100.0), (1025.0, 100.0)):
        moor = Moorings([line], dim=3, gravity=9.81, water_density=rho, water_level=level)
        v = np.array([[0.3, 0.0, 0.5]])
        for i in range(300):
            f = moor.forces(i * 1e-3, 1e-3, np.array([line.fairlead]) + v * i * 1e-3, v)
        out.append(f)
    np.testing.assert_allclose(out[1], out[0], rtol=1e-10)
    assert abs(out[2][0, 0] - out[0][0, 0]) > 1e-3 * abs(out[0][0, 0])  # under water: drag


def test_load_refuses_a_changed_line():
    line = catenaries(3)[0]
    args = {"dim": 3, "gravity": 9.81}
    saved = Moorings([line], **args).save()
    finer = Moorings([MooringLine(**{**line.__dict__, "segments": 20})], **args)
    with pytest.raises(ValueError, match="'east'"):
        finer.load(saved)


def test_zero_step_reads_the_forces_without_advancing():
    lines = catenaries(3)
    moor = Moorings(lines, dim=3, gravity=9.81, water_density=1025.0, water_level=0.0)
    x = np.array([ln.fairlead for ln in lines])
    before = moor.save()
    f = moor.forces(0.0, 0.0, x, np.zeros_like(x))
    after = moor.save()
    assert all(np.array_equal(before[k], after[k]) for k in before if "_state_" in k)
    assert f[0, 0] > 0.0 and f[2, 2] < 0.0  # the east line pulls east, the tendon down
