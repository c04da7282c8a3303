"""Frames: one binary VTU file per output time plus a ParaView ``.pvd`` time series.

Run-directory layout (CASE_FORMAT.md)::

    <run_dir>/<name>.pvd                 lists every complete frame with its time
    <run_dir>/frames/<name>_NNNNNN.vtu   all particle sets as vertex points
    <run_dir>/frames/<name>_grains_NNNNNN.vtu   the grains (physics/grains.py), part 1
    <run_dir>/frames/<name>_bubbles_NNNNNN.vtu  the bubbles (physics/bubbles.py), part 2

Every frame holds the points of all particle sets concatenated (3 coordinates, 2D
padded with z = 0), the requested fields under their case names (``velocity`` as a
3-component vector, ``pressure``, ``density``, ``material``, ``stress`` as a
9-component tensor, row-major xx, xy, xz, yx, ..., zz, which ParaView reads as a
tensor; 2D tensors are padded with zeros, so a plane-strain stress shows no zz part:
``von_mises`` includes it), always ``kind``
(which set a point belongs to, see ``SET_KINDS``) and ``id``, and the simulation time
as VTK field data ``TIME`` (ParaView shows it as the time of a lone file). The state's
counters (particles that left the domain, inflow and outflow) are field data too, one
value each, named ``counter:<name>``; ``read_frame`` returns them as ``_counters``.
The rigid bodies' state rows (physics/rigid.py) and the moorings' tensions are field
data ``RIGID_BODIES`` and ``MOORING_TENSIONS``, returned as ``_rigid`` (``{"state":
rows, "tensions": rows}``).

The VTU is written by a small writer of our own (inline base64 binary, no
compression) because meshio's VTU writer drops field data, so ``TIME`` would be lost;
the files are read back with meshio, which keeps them readable by any VTU consumer.
Each file is written under a temporary name and renamed into place, and the pvd is
rewritten the same way afterwards, so the pvd only ever lists complete files.
"""

from __future__ import annotations

import base64
import os
import re
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Iterator, Mapping
from pathlib import Path

import meshio
import numpy as np

from sphcli.physics.bubbles import sphere_diameter

#: kind number of the known particle sets; other sets follow in ``state.sets`` order
SET_KINDS = ("fluid", "wall", "solid")

#: the point sets written beside the particles, each in a file of its own per frame
#: (``frames/<name>_<set>_NNNNNN.vtu``, ``FrameWriter.write_points``): set -> its part
#: in the pvd
POINT_SETS = {"grains": 1, "bubbles": 2}

#: case field name -> state array name (fields not listed use the same name)
FIELD_ARRAYS = {"velocity": "v", "pressure": "p", "density": "rho"}

#: state array name -> frame (case) name
ARRAY_FIELDS = {a: f for f, a in FIELD_ARRAYS.items()}

_VTK_TYPES = {
    np.dtype(np.float64): "Float64",
    np.dtype(np.float32): "Float32",
    np.dtype(np.int64): "Int64",
    np.dtype(np.int32): "Int32",
    np.dtype(np.uint8): "UInt8",
}
_VTK_VERTEX = 1
_TIME_RTOL = 1e-12


def set_kinds(set_names) -> dict[str, int]:
    """The ``kind`` number of each set: ``SET_KINDS`` first, unknown sets after, in order."""
    kinds = {name: i for i, name in enumerate(SET_KINDS)}
    nxt = len(SET_KINDS)
    out = {}
    for name in set_names:
        if name not in kinds:
            kinds[name] = nxt
            nxt += 1
        out[name] = kinds[name]
    return out


def kind_names(max_kind: int) -> dict[int, str]:
    """Inverse of ``set_kinds`` for frames: kinds beyond ``SET_KINDS`` become ``kind<k>``."""
    return {k: (SET_KINDS[k] if k < len(SET_KINDS) else f"kind{k}") for k in range(max_kind + 1)}


def _within(t: float, limit: float) -> bool:
    return t <= limit + _TIME_RTOL * max(abs(limit), abs(t))


# ---------------------------------------------------------------------------- VTU


#: bytes of data base64-encoded at a time (a multiple of 3, so the pieces join into one
#: stream): a frame's largest text is then this, not the whole field (4/3 of it)
ENCODE_CHUNK = 3 << 18


def _data_array(name: str, data: np.ndarray) -> Iterator[bytes]:
    """The parts of one inline binary DataArray: a UInt64 byte count and the data,
    base64-encoded as one stream (VTK's uncompressed inline layout), encoded a chunk
    at a time as they are written."""
    data = np.ascontiguousarray(data)
    if data.dtype.byteorder not in ("=", "|"):
        data = data.astype(data.dtype.newbyteorder("="))
    if data.dtype == np.bool_:
        data = data.astype(np.uint8)
    vtk_type = _VTK_TYPES.get(data.dtype)
    if vtk_type is None:
        data = data.astype(np.float64)
        vtk_type = "Float64"
    ncomp = f' NumberOfComponents="{data.shape[1]}"' if data.ndim == 2 else ""
    raw = memoryview(data.reshape(-1).view(np.uint8))
    header = np.uint64(len(raw)).tobytes()
    yield f'<DataArray type="{vtk_type}" Name="{name}"{ncomp} format="binary">'.encode()
    # header plus one byte is 9 bytes, a whole number of base64 groups: the rest
    # encodes on its own, chunk by chunk, without copying the data into one buffer
    yield base64.b64encode(header + bytes(raw[:1]))
    for start in range(1, len(raw), ENCODE_CHUNK):
        yield base64.b64encode(raw[start : start + ENCODE_CHUNK])
    yield b"</DataArray>\n"


COUNTER_PREFIX = "counter:"
#: field data name -> (key in ``state.extra``, key in the ``_rigid`` entry read back): the
#: rigid bodies' state rows (physics/rigid.py) and the moorings' tensions
#: (physics/mooring.py)
BODY_FIELD_DATA = {
    "RIGID_BODIES": ("rigid", "state"),
    "MOORING_TENSIONS": ("mooring_tensions", "tensions"),
}


def write_vtu(
    path: str | os.PathLike,
    points: np.ndarray | Callable[[], np.ndarray],
    point_data: Mapping[str, np.ndarray] | Iterable[tuple[str, np.ndarray]],
    time: float,
    counters: dict | None = None,
    field_arrays: Mapping[str, np.ndarray] | None = None,
) -> None:
    """Write vertex points with point data, and ``TIME``, the ``counters`` (as
    ``counter:<name>``, float64) and ``field_arrays`` (by name, float64: the rigid
    bodies' state rows and the moorings' tensions) as field data, as a binary VTU.

    The points come first, then the point data. Each array is encoded and written
    before the next is taken, so with ``points`` a function that builds them and
    ``point_data`` an iterator that builds its arrays one by one
    (``FrameWriter.frame_fields``) a frame holds one array and a chunk of its text at
    a time: writing a frame of bench case c at 10^6 particles (3D) peaks at 24.5 MiB
    above the state (tracemalloc), where the points, a field and all of its text alive
    together took 92 MiB.
    """
    pts = np.ascontiguousarray(points() if callable(points) else points, dtype=np.float64)
    n = pts.shape[0]
    order = "LittleEndian" if sys.byteorder == "little" else "BigEndian"
    with open(path, "wb") as f:
        f.write(b'<?xml version="1.0"?>\n')
        f.write(
            f'<VTKFile type="UnstructuredGrid" version="1.0" byte_order="{order}" '
            'header_type="UInt64">\n<UnstructuredGrid>\n<FieldData>\n'.encode()
        )
        f.writelines(_data_array("TIME", np.array([time], dtype=np.float64)))
        for key, value in (counters or {}).items():
            f.writelines(_data_array(COUNTER_PREFIX + key, np.array([value], dtype=np.float64)))
        for key, value in (field_arrays or {}).items():
            f.writelines(_data_array(key, np.ascontiguousarray(value, dtype=np.float64)))
        f.write(f'</FieldData>\n<Piece NumberOfPoints="{n}" NumberOfCells="{n}">\n'.encode())
        f.write(b"<Points>\n")
        f.writelines(_data_array("Points", pts))
        del pts
        f.write(b"</Points>\n<PointData>\n")
        items = point_data.items() if isinstance(point_data, Mapping) else point_data
        for key, value in items:
            f.writelines(_data_array(key, value))
            del value  # freed before the iterator builds the next field
        f.write(b"</PointData>\n<Cells>\n")
        f.writelines(_data_array("connectivity", np.arange(n, dtype=np.int64)))
        f.writelines(_data_array("offsets", np.arange(1, n + 1, dtype=np.int64)))
        f.writelines(_data_array("types", np.full(n, _VTK_VERTEX, dtype=np.uint8)))
        f.write(b"</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")


# ---------------------------------------------------------------------------- PVD


def _read_pvd(pvd: Path, part: int = 0) -> list[tuple[float, str]]:
    """(time, file) of the pvd's data sets of ``part`` (0: the particles, else the
    ``POINT_SETS`` part of a point set)."""
    if not pvd.is_file():
        return []
    root = ET.parse(pvd).getroot()
    return [
        (float(ds.attrib["timestep"]), ds.attrib["file"])
        for ds in root.iter("DataSet")
        if int(ds.attrib.get("part", "0")) == part
    ]


def _write_pvd(
    pvd: Path,
    entries: list[tuple[float, str]],
    point_entries: Mapping[str, list[tuple[float, str]]] | None = None,
) -> None:
    """The pvd of the particle frames (part 0) and the point sets' frames (their
    ``POINT_SETS`` part: ParaView shows those of a time as the blocks of one data set)."""
    parts = [(0, entries)] + [(POINT_SETS[k], v) for k, v in (point_entries or {}).items()]
    lines = [
        '<?xml version="1.0"?>',
        '<VTKFile type="Collection" version="0.1">',
        "  <Collection>",
    ]
    lines += [
        f'    <DataSet timestep="{float(t)!r}" group="" part="{part}" file="{f}"/>'
        for part, listed in parts
        for t, f in listed
    ]
    lines += ["  </Collection>", "</VTKFile>", ""]
    tmp = pvd.with_name(pvd.name + ".tmp")
    tmp.write_text("\n".join(lines))
    os.replace(tmp, pvd)


# ---------------------------------------------------------------------------- writer


class FrameWriter:
    """Writes ``frames/<name>_<index:06d>.vtu`` and keeps ``<name>.pvd`` up to date.

    ``fields`` are case field names (``velocity``, ``pressure``, ``density``,
    ``material``, ``mass``, ``body``, ``id``, or any state array name). A field a set
    lacks is written as NaN (float) or 0 (integer) for that set's points.
    """

    def __init__(self, run_dir: str | os.PathLike, name: str, fields: list[str]):
        self.run_dir = Path(run_dir)
        self.name = name
        self.fields = list(dict.fromkeys(f for f in fields if f not in ("kind", "id")))
        self.frames_dir = self.run_dir / "frames"
        self.pvd_path = self.run_dir / f"{name}.pvd"
        self.entries: list[tuple[float, str]] = []
        #: the point sets' frames (``write_points``) by set, their parts of the pvd
        self.point_entries: dict[str, list[tuple[float, str]]] = {k: [] for k in POINT_SETS}
        self.index = 0
        self._pattern = re.compile(rf"^{re.escape(name)}_(\d+)\.vtu$")
        sets = "|".join(POINT_SETS)
        self._point_pattern = re.compile(rf"^{re.escape(name)}_(?:{sets})_(\d+)\.vtu$")

    @classmethod
    def resume(
        cls, run_dir: str | os.PathLike, name: str, fields: list[str], time: float
    ) -> FrameWriter:
        """Continue the frames of a run restarted at ``time``.

        Keeps the pvd entries with timestep <= ``time``, deletes the files of later
        entries and any unlisted frame file of a higher index, and continues the
        numbering after the kept frames.
        """
        w = cls(run_dir, name, fields)
        kept, dropped = [], []
        for t, f in _read_pvd(w.pvd_path):
            (kept if _within(t, time) else dropped).append((t, f))
        for label, part in POINT_SETS.items():
            for t, f in _read_pvd(w.pvd_path, part=part):
                (w.point_entries[label] if _within(t, time) else dropped).append((t, f))
        for _, f in dropped:
            (w.run_dir / f).unlink(missing_ok=True)
        w.entries = kept
        indices = [w._index_of(Path(f).name) for _, f in kept]
        w.index = max((i for i in indices if i is not None), default=-1) + 1
        if w.frames_dir.is_dir():
            for p in w.frames_dir.iterdir():
                i = w._index_of(p.name)
                point = w._point_pattern.match(p.name)
                if point is not None:  # a point set's frame: its index is in group 1
                    i = int(point.group(1))
                if (i is not None and i >= w.index) or (
                    p.name.startswith(f"{name}_") and p.name.endswith(".vtu.tmp")
                ):
                    p.unlink(missing_ok=True)
        if w.pvd_path.is_file() or kept:
            _write_pvd(w.pvd_path, kept, w.point_entries)
        return w

    def _index_of(self, filename: str) -> int | None:
        m = self._pattern.match(filename)
        return int(m.group(1)) if m else None

    def frame_points(self, state) -> np.ndarray:
        """The points (n, 3) of a frame of ``state``: every set, in ``state.sets`` order."""
        sets = list(state.sets.values())
        points = np.zeros((sum(len(s) for s in sets), 3), dtype=np.float64)
        start = 0
        for s in sets:
            points[start : start + len(s), : state.dim] = s.arrays["x"]
            start += len(s)
        return points

    def frame_fields(self, state) -> Iterator[tuple[str, np.ndarray]]:
        """(name, array) of each point-data field of a frame of ``state``, built one at a
        time (a frame holds one field beside its points, not all of them). Every field
        is checked here, before the first is built, so a bad field writes nothing."""
        sets = list(state.sets.values())
        specs = []
        for field in [*self.fields, "id"]:
            key = FIELD_ARRAYS.get(field, field)
            proto = next((s.arrays[key] for s in sets if key in s.arrays), None)
            if proto is None:
                raise KeyError(f"frame field {field!r}: no particle set has an array {key!r}")
            specs.append((field, key, proto))
        return self._build_fields(state, sets, specs)

    @staticmethod
    def _build_fields(state, sets, specs) -> Iterator[tuple[str, np.ndarray]]:
        n_total = sum(len(s) for s in sets)
        dim = state.dim
        for field, key, proto in specs:
            tensor = proto.ndim == 3
            vector = proto.ndim == 2
            ncomp = 3 if vector and proto.shape[1] == dim else (proto.shape[1] if vector else 0)
            shape = (n_total, 9) if tensor else (n_total, ncomp) if vector else (n_total,)
            integer = np.issubdtype(proto.dtype, np.integer)
            fill = 0 if integer else np.nan
            out = np.full(shape, fill, dtype=np.int64 if integer else np.float64)
            start = 0
            for s in sets:
                sl = slice(start, start + len(s))
                start += len(s)
                arr = s.arrays.get(key)
                if arr is None or not len(s):
                    continue
                if tensor:
                    block = np.zeros((len(s), 3, 3), dtype=out.dtype)
                    block[:, : arr.shape[1], : arr.shape[2]] = arr
                    out[sl] = block.reshape(len(s), 9)
                elif vector:
                    out[sl, : arr.shape[1]] = arr
                    out[sl, arr.shape[1] :] = 0.0
                else:
                    out[sl] = arr
            yield field, out
            del out  # before the next field's array is made
        kinds = set_kinds(state.sets)
        yield (
            "kind",
            np.concatenate(
                [np.full(len(s), kinds[s.name], dtype=np.int64) for s in sets]
                or [np.zeros(0, dtype=np.int64)]
            ),
        )

    def write(self, state) -> Path:
        """Write the next frame of ``state``; returns the VTU path."""
        self.frames_dir.mkdir(parents=True, exist_ok=True)
        filename = f"{self.name}_{self.index:06d}.vtu"
        path = self.frames_dir / filename
        tmp = path.with_name(filename + ".tmp")
        fields = self.frame_fields(state)
        write_vtu(
            tmp,
            lambda: self.frame_points(state),
            fields,
            float(state.time),
            state.counters,
            {k: state.extra[e] for k, (e, _) in BODY_FIELD_DATA.items() if e in state.extra},
        )
        os.replace(tmp, path)
        self.entries.append((float(state.time), f"frames/{filename}"))
        if "grain_x" in state.extra:
            self.point_entries["grains"].append((float(state.time), self.write_grains(state)))
        if "bubbles_x" in state.extra:
            self.point_entries["bubbles"].append((float(state.time), self.write_bubbles(state)))
        _write_pvd(self.pvd_path, self.entries, self.point_entries)
        self.index += 1
        return path

    def write_grains(self, state) -> str:
        """``frames/<name>_grains_<index>.vtu`` of the grains (physics/grains.py) as their
        spheres (a rod of spheres shows as its spheres): centres, with ``diameter``,
        ``velocity``, ``angular_velocity``, and the ``body`` and ``id`` of their grain;
        returns its path relative to the run directory."""
        ex = state.extra
        owner = ex["sphere_owner"]
        n = len(owner)
        points = np.zeros((n, 3))
        points[:, : state.dim] = ex["sphere_x"]
        velocity = np.zeros((n, 3))
        velocity[:, : state.dim] = ex["sphere_v"]
        fields = {
            "diameter": ex["sphere_diameter"],
            "velocity": velocity,
            "angular_velocity": ex["grain_w"][owner],
            "body": ex["grain_body"][owner],
            "id": ex["grain_id"][owner],
        }
        return self.write_points(state, "grains", points, fields)

    def write_bubbles(self, state) -> str:
        """``frames/<name>_bubbles_<index>.vtu`` of the bubbles (physics/bubbles.py, in
        ``state.extra``): their centres, with ``diameter`` [m], ``velocity`` and ``id``;
        returns its path relative to the run directory."""
        ex = state.extra
        fields = {
            "diameter": sphere_diameter(ex["bubbles_volume"]),
            "velocity": ex["bubbles_v"],
            "id": ex["bubbles_id"],
        }
        return self.write_points(state, "bubbles", ex["bubbles_x"], fields)

    def write_points(self, state, label: str, points: np.ndarray, fields: dict) -> str:
        """``frames/<name>_<label>_<index>.vtu`` of the point set ``label`` (of
        ``POINT_SETS``): ``points`` (n, 3) with ``fields``, the time and the counters;
        returns its path relative to the run directory."""
        filename = f"{self.name}_{label}_{self.index:06d}.vtu"
        path = self.frames_dir / filename
        tmp = path.with_name(filename + ".tmp")
        write_vtu(tmp, points, fields, float(state.time), state.counters)
        os.replace(tmp, path)
        return f"frames/{filename}"


# ---------------------------------------------------------------------------- reading


def list_frames(run_dir: str | os.PathLike, name: str | None = None) -> list[tuple[float, Path]]:
    """``(time, vtu path)`` of every frame listed in the run's pvd (``<name>.pvd``).

    Without ``name`` the run directory must hold one pvd (several: the first by name).
    """
    run_dir = Path(run_dir)
    if name is not None:
        pvd = run_dir / f"{name}.pvd"
    else:
        found = sorted(run_dir.glob("*.pvd"))
        if not found:
            return []
        pvd = found[0]
    return [(t, run_dir / f) for t, f in _read_pvd(pvd)]


def _read_vtu(path) -> tuple[np.ndarray, dict, dict]:
    """Points, point data and field data of a VTU file, read with meshio; a piece with
    no points (a point set empty at that time: no bubbles born yet), which meshio cannot
    read (it looks up the type of the first cell), is read by ``_read_empty_vtu``."""
    try:
        mesh = meshio.read(path, file_format="vtu")
    except IndexError:
        return _read_empty_vtu(path)
    return mesh.points, dict(mesh.point_data or {}), dict(mesh.field_data)


def _read_empty_vtu(path) -> tuple[np.ndarray, dict, dict]:
    """A VTU of ``write_vtu``'s layout whose piece has no points: empty points and
    point data, and the field data decoded (inline binary, a UInt64 byte count before
    the data, ``_data_array``)."""
    root = ET.parse(path).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    if piece is None or piece.get("NumberOfPoints") != "0":
        raise ValueError(f"{path}: meshio could not read it and it is not an empty piece")
    dtypes = {name: dtype for dtype, name in _VTK_TYPES.items()}

    def decode(element) -> np.ndarray:
        raw = base64.b64decode(element.text or "")[8:]
        data = np.frombuffer(raw, dtype=dtypes[element.get("type")])
        components = int(element.get("NumberOfComponents", "1"))
        return data.reshape(-1, components) if components > 1 else data

    field_data = {
        a.get("Name"): decode(a) for a in root.iterfind("UnstructuredGrid/FieldData/DataArray")
    }
    point_data = {a.get("Name"): decode(a) for a in piece.iterfind("PointData/DataArray")}
    return np.zeros((0, 3)), point_data, field_data


def read_frame(path: str | os.PathLike) -> tuple[float, dict[str, np.ndarray]]:
    """Read a frame: ``(time, arrays)`` with ``x`` (n, 3), ``kind`` and the point data.

    Point data keep their frame names (``velocity``, ``pressure``, ...). The time is
    the ``TIME`` field data (NaN if the file has none); counters, where the file has
    them, come as ``arrays["_counters"]`` (name -> float).
    """
    points, point_data, field_data = _read_vtu(path)
    time = float("nan")
    if "TIME" in field_data:
        time = float(np.asarray(field_data["TIME"]).ravel()[0])
    arrays = {"x": np.asarray(points, dtype=np.float64)}
    for key, value in point_data.items():
        arrays[key] = np.asarray(value)
    if "kind" not in arrays:
        arrays["kind"] = np.zeros(len(arrays["x"]), dtype=np.int64)
    counters = {
        key[len(COUNTER_PREFIX) :]: float(np.asarray(value).ravel()[0])
        for key, value in field_data.items()
        if key.startswith(COUNTER_PREFIX)
    }
    if counters:
        arrays["_counters"] = counters
    bodies = {
        entry: np.atleast_2d(np.asarray(field_data[key], dtype=float))
        for key, (_, entry) in BODY_FIELD_DATA.items()
        if key in field_data
    }
    if bodies:
        arrays["_rigid"] = bodies
    return time, arrays
