"""Particle state: plain numpy arrays, one container per particle set.

A *particle set* holds the particles of one relation role: ``fluid`` (integrated,
gathers rates from fluid and wall neighbours) and ``wall`` (boundary particles,
moved only by prescribed motion). Later physics adds sets (``solid``, ...) without
touching the loop: kernels take the arrays of the sets they relate.

Every set stores at least

====== ============ =======================================================
name   shape        meaning
====== ============ =======================================================
x      (n, dim)     position [m]
v      (n, dim)     velocity [m/s]
rho    (n,)         density [kg/m^3]
p      (n,)         pressure [Pa]
mass   (n,)         mass [kg]
material (n,)       row of the material tables (int64)
body   (n,)         index of the case body the particle came from (int64)
id     (n,)         unique particle id, stable across reordering (int64)
====== ============ =======================================================

Physics modules declare further fields (``FieldSpec``, physics/module.py); the state
allocates the union, so checkpoints and frames need no per-physics code.
"""

from dataclasses import dataclass, field

import numpy as np

from sphcli.physics.module import FieldSpec

BASE_FIELDS = (
    FieldSpec("x", vector=True),
    FieldSpec("v", vector=True),
    FieldSpec("rho"),
    FieldSpec("p"),
    FieldSpec("mass"),
    FieldSpec("material", dtype=np.int64),
    FieldSpec("body", dtype=np.int64),
    FieldSpec("id", dtype=np.int64),
)


@dataclass
class ParticleSet:
    """The arrays of one set of particles; all arrays share their first dimension."""

    name: str
    dim: int
    arrays: dict[str, np.ndarray] = field(default_factory=dict)

    @classmethod
    def empty(cls, name: str, dim: int, n: int, specs=BASE_FIELDS) -> "ParticleSet":
        """A set of ``n`` zeroed particles with the given fields."""
        ps = cls(name, dim)
        for spec in specs:
            ps.add_field(spec, n)
        return ps

    def add_field(self, spec: FieldSpec, n: int | None = None) -> None:
        """Allocate ``spec`` (zeroed) unless the set already holds it."""
        if spec.name in self.arrays:
            return
        n = len(self) if n is None else n
        if spec.tensor:
            shape = (n, self.dim, self.dim)
        elif spec.vector:
            shape = (n, self.dim)
        else:
            shape = (n,)
        self.arrays[spec.name] = np.zeros(shape, dtype=spec.dtype)

    def __len__(self) -> int:
        if not self.arrays:
            return 0
        return next(iter(self.arrays.values())).shape[0]

    def __getitem__(self, key: str) -> np.ndarray:
        return self.arrays[key]

    def __setitem__(self, key: str, value: np.ndarray) -> None:
        self.arrays[key] = value

    def __contains__(self, key: str) -> bool:
        return key in self.arrays

    def get(self, key: str, default: np.ndarray | None = None) -> np.ndarray | None:
        """The array ``key``, or ``default`` when the set has no such field."""
        return self.arrays.get(key, default)

    def take(self, index: np.ndarray) -> None:
        """Keep (and order) the particles ``index`` selects: a permutation or a mask."""
        for key, arr in self.arrays.items():
            self.arrays[key] = np.ascontiguousarray(arr[index])

    def append(self, arrays: dict[str, np.ndarray]) -> None:
        """Add particles; fields not given are zero."""
        m = next(iter(arrays.values())).shape[0]
        for key, arr in self.arrays.items():
            extra = arrays.get(key)
            if extra is None:
                extra = np.zeros((m,) + arr.shape[1:], dtype=arr.dtype)
            self.arrays[key] = np.concatenate([arr, np.asarray(extra, dtype=arr.dtype)])


@dataclass
class SimulationState:
    """Everything that evolves: particle sets, time, step, dt and the loop's counters.

    A checkpoint writes this object whole; restoring it continues a run bit for bit.
    ``extra`` holds small state of other parts (inlet emission phase, motion state,
    next output times, random-generator state) as arrays or scalars.
    """

    dim: int
    sets: dict[str, ParticleSet]
    time: float = 0.0
    step: int = 0
    dt: float = 0.0
    counters: dict[str, int | float] = field(default_factory=dict)
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def fluid(self) -> ParticleSet:
        return self.sets["fluid"]

    @property
    def wall(self) -> ParticleSet:
        return self.sets["wall"]

    def particle_count(self) -> int:
        """All particles, walls included."""
        return sum(len(s) for s in self.sets.values())
