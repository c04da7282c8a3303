"""Checkpoint round trip and the manager's naming, pruning and crash leftovers."""

import numpy as np
import pytest

from sphcli.io.checkpoints import CheckpointManager, read_checkpoint, write_checkpoint
from sphcli.solver.state import FieldSpec, ParticleSet, SimulationState


def fill_random(ps: ParticleSet, rng: np.random.Generator) -> None:
    """Every array of ``ps`` filled with random values over the whole exponent range
    (integers over +-2^62), so a round trip that loses a bit shows."""
    for key, arr in ps.arrays.items():
        if np.issubdtype(arr.dtype, np.integer):
            ps.arrays[key] = rng.integers(-(2**62), 2**62, size=arr.shape, dtype=np.int64)
        else:
            ps.arrays[key] = rng.standard_normal(arr.shape) * 10.0 ** rng.integers(-300, 300)


def random_state(dim: int, step: int = 7, seed: int = 0) -> SimulationState:
    rng = np.random.default_rng(seed)
    sets = {}
    for name, n in (("fluid", 50), ("wall", 20), ("solid", 0)):
        ps = ParticleSet.empty(name, dim, n)
        ps.add_field(FieldSpec("stress", vector=True))
        ps.add_field(FieldSpec("phase", dtype=np.int64))
        fill_random(ps, rng)
        sets[name] = ps
    return SimulationState(
        dim=dim,
        sets=sets,
        time=0.1 + 0.2,  # not representable exactly: a float round trip must keep every bit
        step=step,
        dt=1.0 / 3.0 * 1e-4,
        counters={"removed": 3, "inlet_added": 12},
        extra={
            "motion_phase": rng.standard_normal((3, dim)),
            "rng_state": np.arange(5, dtype=np.uint32),
            "next_frame": 0.02 * 3,
            "emitted": 42,
            "scheme": "symplectic",
            "flag": True,
            "np_scalar": np.float64(1.0) / 7.0,
        },
    )


def assert_states_equal(a: SimulationState, b: SimulationState) -> None:
    assert a.dim == b.dim
    assert list(a.sets) == list(b.sets)
    for name in a.sets:
        assert list(a.sets[name].arrays) == list(b.sets[name].arrays)
        for key, arr in a.sets[name].arrays.items():
            other = b.sets[name].arrays[key]
            assert other.dtype == arr.dtype and other.shape == arr.shape, (name, key)
            assert arr.tobytes() == other.tobytes(), (name, key)
    assert a.time == b.time and type(b.time) is float
    assert a.dt == b.dt and a.step == b.step
    assert a.counters == b.counters
    assert a.extra.keys() == b.extra.keys()
    for key, value in a.extra.items():
        other = b.extra[key]
        if isinstance(value, np.ndarray):
            assert other.dtype == value.dtype and other.tobytes() == value.tobytes()
        else:
            assert other == value and type(other) is type(value), key


@pytest.mark.parametrize("dim", [2, 3])
def test_round_trip_is_exact(tmp_path, dim):
    state = random_state(dim)
    meta = {"case_hash": "abc123", "version": "0.1.0", "rng": [1, 2, 3], "nested": {"a": 1.5}}
    path = write_checkpoint(tmp_path / "c.h5", state, meta)
    assert path.is_file() and not (tmp_path / "c.h5.tmp").exists()
    back, meta_back = read_checkpoint(path)
    assert meta_back == meta
    assert_states_equal(state, back)


def test_unserialisable_meta_writes_nothing(tmp_path):
    with pytest.raises(TypeError):
        write_checkpoint(tmp_path / "c.h5", random_state(2), {"bad": object()})
    assert list(tmp_path.iterdir()) == []


def test_manager_names_and_prunes(tmp_path):
    mgr = CheckpointManager(tmp_path / "checkpoints", "dam", keep=2)
    assert mgr.latest() is None and mgr.list() == []
    paths = [mgr.write(random_state(2, step=s), {"i": s}) for s in (0, 10, 200, 1234567)]
    assert [p.name for p in paths] == [
        "dam_000000.h5",
        "dam_000010.h5",
        "dam_000200.h5",
        "dam_1234567.h5",
    ]
    assert mgr.list() == paths[2:]
    assert mgr.latest() == paths[3]
    state, meta = read_checkpoint(mgr.latest())
    assert state.step == 1234567 and meta == {"i": 1234567}


def test_manager_never_deletes_what_it_just_wrote(tmp_path):
    mgr = CheckpointManager(tmp_path, "run", keep=1)
    mgr.write(random_state(2, step=50), {})
    # a restart from an older checkpoint writes a lower step: it must survive pruning
    p = mgr.write(random_state(2, step=20), {})
    assert p.is_file()


def test_stray_tmp_and_damaged_newest_are_ignored(tmp_path):
    mgr = CheckpointManager(tmp_path, "run", keep=3)
    good = mgr.write(random_state(3, step=5), {})
    stray = tmp_path / "run_000009.h5.tmp"
    stray.write_bytes(b"half written")
    assert mgr.list() == [good] and mgr.latest() == good
    assert not stray.exists()
    (tmp_path / "run_000010.h5").write_bytes(b"\x89HDF\r\n\x1a\n truncated")
    assert mgr.latest() == good
