"""Frames: VTU content, the pvd series, and resuming after a restart."""

import numpy as np
import pytest

from sphcli.io.frames import FrameWriter, list_frames, read_frame
from sphcli.solver.state import FieldSpec, ParticleSet, SimulationState

FIELDS = ["velocity", "pressure", "density", "material", "mass", "body"]


def make_state(dim: int, time: float, seed: int = 0) -> SimulationState:
    rng = np.random.default_rng(seed)
    sets = {}
    for name, n in (("fluid", 30), ("wall", 12), ("solid", 5)):
        ps = ParticleSet.empty(name, dim, n)
        for key, arr in ps.arrays.items():
            if np.issubdtype(arr.dtype, np.integer):
                ps.arrays[key] = rng.integers(0, 1000, size=arr.shape)
            else:
                ps.arrays[key] = rng.standard_normal(arr.shape)
        sets[name] = ps
    sets["fluid"].add_field(FieldSpec("temperature"))
    sets["fluid"]["temperature"][:] = rng.random(30)
    return SimulationState(dim=dim, sets=sets, time=time)


def concat(state, key):
    return np.concatenate([s.arrays[key] for s in state.sets.values()])


@pytest.mark.parametrize("dim", [2, 3])
def test_frames_round_trip(tmp_path, dim):
    writer = FrameWriter(tmp_path, "case", FIELDS + ["temperature"])
    times = [0.0, 0.1 + 0.2, 0.5]
    states = [make_state(dim, t, seed=i) for i, t in enumerate(times)]
    paths = [writer.write(s) for s in states]
    assert [p.name for p in paths] == [f"case_{i:06d}.vtu" for i in range(3)]
    assert not list((tmp_path / "frames").glob("*.tmp"))
    listed = list_frames(tmp_path)
    assert [t for t, _ in listed] == times
    assert [p for _, p in listed] == paths
    for (t, path), state in zip(listed, states, strict=True):
        time, arrays = read_frame(path)
        assert time == t
        n = state.particle_count()
        assert arrays["x"].shape == (n, 3)
        assert np.array_equal(arrays["x"][:, :dim], concat(state, "x"))
        if dim == 2:
            assert not arrays["x"][:, 2].any()
            assert not arrays["velocity"][:, 2].any()
        assert np.array_equal(arrays["velocity"][:, :dim], concat(state, "v"))
        assert np.array_equal(arrays["pressure"], concat(state, "p"))
        assert np.array_equal(arrays["density"], concat(state, "rho"))
        for key in ("material", "mass", "body", "id"):
            assert np.array_equal(arrays[key], concat(state, key)), key
        assert arrays["material"].dtype == np.int64
        kinds = np.repeat([0, 1, 2], [30, 12, 5])
        assert np.array_equal(arrays["kind"], kinds)
        # a field only the fluid set has is NaN on the other sets
        assert np.array_equal(arrays["temperature"][:30], state.fluid["temperature"])
        assert np.isnan(arrays["temperature"][30:]).all()


def test_unknown_field_is_an_error(tmp_path):
    with pytest.raises(KeyError, match="vorticity"):
        FrameWriter(tmp_path, "case", ["vorticity"]).write(make_state(2, 0.0))


def test_resume_drops_later_frames_and_continues_numbering(tmp_path):
    writer = FrameWriter(tmp_path, "case", ["pressure"])
    for t in (0.0, 0.02, 0.04):
        writer.write(make_state(2, t))
    # an unlisted frame of a crash (file renamed, pvd not yet rewritten) and a tmp
    (tmp_path / "frames" / "case_000003.vtu").write_text("partial")
    (tmp_path / "frames" / "case_000004.vtu.tmp").write_text("partial")

    resumed = FrameWriter.resume(tmp_path, "case", ["pressure"], time=0.02)
    assert [t for t, _ in list_frames(tmp_path)] == [0.0, 0.02]
    names = sorted(p.name for p in (tmp_path / "frames").iterdir())
    assert names == ["case_000000.vtu", "case_000001.vtu"]
    path = resumed.write(make_state(2, 0.03))
    assert path.name == "case_000002.vtu"
    listed = list_frames(tmp_path)
    assert [t for t, _ in listed] == [0.0, 0.02, 0.03]
    assert read_frame(listed[-1][1])[0] == 0.03


def test_resume_within_round_off_keeps_the_frame(tmp_path):
    writer = FrameWriter(tmp_path, "case", [])
    for t in (0.0, 0.1 + 0.2):
        writer.write(make_state(2, t))
    resumed = FrameWriter.resume(tmp_path, "case", [], time=0.3)
    assert len(list_frames(tmp_path)) == 2 and resumed.index == 2


def test_resume_without_frames_starts_at_zero(tmp_path):
    resumed = FrameWriter.resume(tmp_path, "case", ["pressure"], time=1.0)
    assert resumed.write(make_state(3, 1.5)).name == "case_000000.vtu"


def test_an_empty_point_set_reads_back_with_its_field_data(tmp_path):
    """A point set with no points at a frame time (no bubbles born yet) reads back as
    empty arrays with its time and counters (meshio alone cannot read such a piece)."""
    from sphcli.io.frames import write_vtu

    path = tmp_path / "empty.vtu"
    fields = {"diameter": np.zeros(0), "velocity": np.zeros((0, 3)), "id": np.zeros(0, np.int64)}
    write_vtu(path, np.zeros((0, 3)), fields, 0.25, counters={"bubbles": 0.0, "escaped": 3.0})
    t, arrays = read_frame(path)
    assert t == 0.25
    assert arrays["x"].shape == (0, 3)
    assert arrays["velocity"].shape == (0, 3)
    assert arrays["id"].dtype == np.int64 and len(arrays["diameter"]) == 0
    assert arrays["_counters"] == {"bubbles": 0.0, "escaped": 3.0}


def test_arrays_longer_than_one_encoding_chunk_read_back_exactly(tmp_path):
    """Fields and points of several encoding chunks (``ENCODE_CHUNK`` bytes each, and
    a last partial one) read back bit for bit, the points given as a function."""
    from sphcli.io.frames import ENCODE_CHUNK, write_vtu

    rng = np.random.default_rng(4)
    n = 3 * ENCODE_CHUNK // 24 + 7  # (n, 3) float64: three chunks and a part
    points = rng.standard_normal((n, 3))
    fields = {"velocity": rng.standard_normal((n, 3)), "id": np.arange(n, dtype=np.int64)}
    path = tmp_path / "big.vtu"
    write_vtu(path, lambda: points.copy(), fields, 1.5)
    t, arrays = read_frame(path)
    assert t == 1.5
    np.testing.assert_array_equal(arrays["x"], points)
    np.testing.assert_array_equal(arrays["velocity"], fields["velocity"])
    np.testing.assert_array_equal(arrays["id"], fields["id"])
