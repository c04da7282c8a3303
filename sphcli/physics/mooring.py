"""Mooring lines: lumped-mass elastic cables between a fixed anchor and a fairlead on a
rigid body, solved by MoorDyn v2 (the ``moordyn`` package, the solver DualSPHysics
couples as MoorDyn+).

The model is MoorDyn's lumped-mass cable (Hall & Goupee, "Validation of a lumped-mass
mooring line model with DeepCwind semisubmersible model test data", Ocean Engineering
104 (2015) 590; MoorDyn v2 documentation, moordyn.readthedocs.io). A line of unstretched
length L is cut into N segments of length l = L / N; node 0 is the anchor (fixed), node
N the fairlead (moved by the body). Each segment j pulls its two nodes along its unit
direction q_j with

    T_j = EA max(0, eps_j) q_j,   eps_j = |r_{j+1} - r_j| / l - 1,   EA = E pi d^2 / 4

(tension only: a slack segment carries nothing; no bending stiffness), plus an
internal damping C_j = c d(eps_j)/dt q_j set from a damping ratio zeta of the segments'
axial mode (MoorDyn's negative ``BA``; zeta = 1 by default, which keeps segment ringing
down while damping the bulk stretch mode only by about zeta sqrt(m_line / M) / N for a
body of mass M). Every inner node i moves as

    (m_i + a_i) d^2 r_i / dt^2 = T_i - T_{i-1} + C_i - C_{i-1} + W_i + D_i + B_i

with m_i = w l the node's mass (w = ``mass_per_length`` [kg/m], the dry mass), a_i the
Morison added mass (normal coefficient 1.0, axial 0.0), W_i = -(w - rho_w pi d^2 / 4) l g
e_z its submerged weight below the still-water level and its dry weight w l g above it,
D_i the Morison drag in still water (normal 1.2, axial 0.2, on the diameter d; MoorDyn
tells wet nodes from dry ones, and a dry node has no buoyancy, drag or added mass: a
line above the water moves as one in air, tests/unit/test_mooring.py), and B_i the
seabed contact, a stiff vertical spring and dashpot (MoorDyn's kbot = 3e6 Pa/m, cbot =
3e5 Pa s/m, on the contact area d l) under nodes below the seabed, sliding without
friction.

Coupling (MoorDyn's "coupled point"): ``forces(t, dt, x, v)`` takes the fairleads'
world positions and velocities at the start of the step; MoorDyn moves each fairlead as
x + v (t' - t) over [t, t + dt], sub-stepping its own explicit 2nd-order Runge-Kutta
with dtM <= ``cfl`` T_seg, T_seg = 2 pi l sqrt(w / EA) the period of one segment's axial
mode (one sub-step of dt when dt is shorter), and returns the cable's force on each
fairlead at t + dt (dt = 0 returns the forces of the present state without advancing
it: those of the initial equilibrium before the first step). The body therefore sees
the force of its predicted fairlead position: an explicit coupling with a one-step lag,
as in DualSPHysics' MoorDyn+, stable while the body's step resolves the moorings'
stiffness, dt < 2 sqrt(M / sum EA / L).
Measured with 20 segments and zeta = 1, 0.5, 0.1, MoorDyn's RK2 stays stable up to
cfl = 0.15 and blows up from 0.2 (0.3 for zeta = 0.5); the default is 0.05.

Coordinates: ours are world coordinates with the vertical last ((x, y) in 2D with y up,
(x, y, z) in 3D with z up) and gravity ``gravity`` [m/s^2] pointing down it; MoorDyn's
z = 0 is the still-water level and its seabed is at z = -WtrDpth. A 2-D point (x, y)
maps to MoorDyn's (x, 0, y - water_level): a 2-D line is a real cable in a vertical
plane and its force is that of one cable [N] (a body per unit depth takes it as the
force per metre of span of its lines' spacing). With ``water_density`` 0 (or
``water_level`` None) the lines hang in air: no buoyancy, added mass or drag. Each line
is its own MoorDyn system, so each line has its own seabed (``seabed``: its height); a
line without one gets a seabed below anything it can reach.

Restarts are bit-exact: ``save()`` returns MoorDyn's serialised state of each line as a
uint8 array (``MoorDyn_Serialize``) with the last forces and tensions, for
``state.extra``; ``load()`` restores them, and the forces that follow equal those of a
straight run to the last bit (tests/unit/test_mooring.py).

Cost per ``forces`` call, measured with 4 lines of 20 segments (one thread): 26 us with
dt <= dtM (MoorDyn takes one RK2 sub-step of dt), 40, 53 and 91 us for dt = 1.02, 2.04
and 5.1 dtM (ceil(dt / dtM) sub-steps: about 3 us per sub-step and line); ``save`` 0.6
ms (57 kB), ``load`` 0.15 ms; construction (MoorDyn's static solve for each line's
initial equilibrium) 8 to 25 ms per line.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import os
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import moordyn
import numpy as np

#: MoorDyn's Morison coefficients for a line: normal drag, normal added mass, axial drag,
#: axial added mass (MoorDyn's defaults for chain and wire, on the diameter d)
DRAG_NORMAL = 1.2
ADDED_MASS_NORMAL = 1.0
DRAG_AXIAL = 0.2
ADDED_MASS_AXIAL = 0.0

#: the key prefix of this module's entries in ``state.extra``
EXTRA_PREFIX = "mooring_"
#: the entry of the lines' tensions (n_lines, 2) in ``state.extra``, read by probes
MOORING_TENSIONS = f"{EXTRA_PREFIX}tensions"


class MooringError(RuntimeError):
    """MoorDyn refused a line or went unstable; the message carries MoorDyn's output."""


@dataclass(frozen=True)
class MooringLine:
    """One mooring line, as the case gives it (CASE_FORMAT.md, ``moorings``).

    ``fairlead`` and ``anchor`` are world coordinates [m] ((x, y) in 2D, (x, y, z) in
    3D); the fairlead is where it is at t = 0 and moves with ``body`` after that.
    ``length`` is unstretched [m]; ``seabed`` the seabed height [m] under the line, None
    for a line that never reaches one; ``youngs_modulus`` [Pa] and ``diameter`` [m] give
    EA = E pi d^2 / 4 and the buoyancy and drag; ``mass_per_length`` [kg/m] is the dry
    mass, the submerged weight follows from it and d; ``segments`` the number of
    lumped-mass segments."""

    name: str
    body: str
    fairlead: tuple[float, ...]
    anchor: tuple[float, ...]
    length: float
    youngs_modulus: float
    diameter: float
    mass_per_length: float
    segments: int = 20
    seabed: float | None = None

    @property
    def area(self) -> float:
        """Cross-section pi d^2 / 4 [m^2]."""
        return math.pi * self.diameter**2 / 4.0

    @property
    def axial_stiffness(self) -> float:
        """EA [N]."""
        return self.youngs_modulus * self.area

    @property
    def spring_constant(self) -> float:
        """EA / L [N/m]: the line's stiffness against stretching at its fairlead."""
        return self.axial_stiffness / self.length

    @property
    def segment_period(self) -> float:
        """T_seg = 2 pi l sqrt(w / EA) [s]: the period of one segment's axial mode."""
        seg = self.length / self.segments
        return 2.0 * math.pi * seg * math.sqrt(self.mass_per_length / self.axial_stiffness)

    def span(self) -> float:
        """Straight distance from anchor to fairlead at t = 0 [m]."""
        return math.dist(self.fairlead, self.anchor)


def check_line(line: MooringLine, dim: int) -> list[str]:
    """The errors in one line's input, as messages naming the line and the key (empty
    when it is sound); the case loader raises them."""
    who = f"mooring {line.name!r}"
    errors = []
    for key in ("fairlead", "anchor"):
        if len(getattr(line, key)) != dim:
            errors.append(f"{who}: `{key}` needs {dim} coordinates in a {dim}-D case")
    for key in ("length", "youngs_modulus", "diameter", "mass_per_length"):
        value = getattr(line, key)
        if not (math.isfinite(value) and value > 0.0):
            errors.append(f"{who}: `{key}` must be positive, got {value}")
    if line.segments < 1:
        errors.append(f"{who}: `segments` must be at least 1, got {line.segments}")
    if errors:
        return errors
    span = line.span()
    if span == 0.0:
        errors.append(f"{who}: `fairlead` and `anchor` are the same point")
    if line.seabed is None and line.length > span:
        errors.append(
            f"{who}: `length` {line.length:g} m is longer than the {span:g} m from anchor "
            "to fairlead and no `seabed` is given: the slack line would hang with nothing "
            "to rest on; give `seabed` (its height) or shorten the line"
        )
    if line.seabed is not None:
        for key in ("anchor", "fairlead"):
            height = getattr(line, key)[dim - 1]
            if height < line.seabed - 1e-6 * line.length:
                errors.append(
                    f"{who}: the `{key}` at height {height:g} m is below the `seabed` at "
                    f"{line.seabed:g} m"
                )
    return errors


def fairlead_warning(line: MooringLine, surface: np.ndarray, tolerance: float) -> str | None:
    """A warning when the fairlead lies farther than ``tolerance`` [m] (say two particle
    spacings) from every point of ``surface`` (n, dim), the body's surface particles at
    t = 0; None when it is near."""
    pts = np.asarray(surface, dtype=np.float64)
    if len(pts) == 0:
        return f"mooring {line.name!r}: body {line.body!r} has no surface particles"
    gap = float(np.sqrt(np.min(np.sum((pts - np.asarray(line.fairlead)) ** 2, axis=1))))
    if gap <= tolerance:
        return None
    return (
        f"mooring {line.name!r}: the `fairlead` {list(line.fairlead)} is {gap:.3g} m from "
        f"the nearest surface particle of body {line.body!r} (more than {tolerance:.3g} m):"
        " it is fixed to the body all the same, as if on a rigid arm"
    )


@contextlib.contextmanager
def _c_output():
    """Send what the C library prints to stdout and stderr (MoorDyn's banner and its
    errors) to a temporary file; yields a function that reads it back."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    sys.stderr.flush()
    with tempfile.TemporaryFile() as tmp:
        saved = (os.dup(1), os.dup(2))
        try:
            os.dup2(tmp.fileno(), 1)
            os.dup2(tmp.fileno(), 2)

            def read() -> str:
                libc.fflush(None)
                tmp.seek(0)
                return tmp.read().decode(errors="replace")

            yield read
        finally:
            libc.fflush(None)
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def _num(x: float) -> str:
    """A float as MoorDyn reads it back to the last bit."""
    return repr(float(x))


class Moorings:
    """The mooring lines of a case, each a MoorDyn system.

    ``lines``: the lines (checked with ``check_line``); ``dim``: 2 or 3;
    ``gravity``: its magnitude [m/s^2], down the last axis; ``water_density`` [kg/m^3]
    and ``water_level`` (the still-water surface height [m]; None or a density of 0:
    no water); ``cfl``: MoorDyn's sub-step as a fraction of the shortest segment period
    (see the module docstring); ``damping_ratio``: zeta of the segments' axial damping.
    """

    def __init__(
        self,
        lines: Sequence[MooringLine],
        dim: int,
        gravity: float,
        water_density: float = 1000.0,
        water_level: float | None = 0.0,
        cfl: float = 0.05,
        damping_ratio: float = 1.0,
    ):
        if dim not in (2, 3):
            raise ValueError(f"dim must be 2 or 3, got {dim}")
        self.lines = tuple(lines)
        names = [line.name for line in self.lines]
        if len(set(names)) != len(names):
            raise ValueError(f"mooring names must be unique, got {names}")
        for line in self.lines:
            errors = check_line(line, dim)
            if errors:
                raise ValueError("; ".join(errors))
        self.dim = dim
        self.gravity = float(gravity)
        wet = water_level is not None and water_density > 0.0
        self.water_density = float(water_density) if wet else 0.0
        if wet:
            self.z_ref = float(water_level)
        else:
            # no water: put MoorDyn's surface above everything the lines can reach
            tops = [max(ln.fairlead[-1], ln.anchor[-1]) + ln.length for ln in self.lines]
            self.z_ref = max(tops, default=0.0) + 1.0
        self.cfl = float(cfl)
        self.damping_ratio = float(damping_ratio)
        self.dt_mooring = np.array([cfl * ln.segment_period for ln in self.lines])
        n = len(self.lines)
        self._forces = np.zeros((n, dim))
        self._tensions = np.zeros((n, 2))
        self._systems = []
        self._handles = []
        try:
            for line, dtm in zip(self.lines, self.dt_mooring, strict=True):
                self._systems.append(self._create(line, float(dtm)))
        except BaseException:
            self.close()
            raise
        self._handles = [moordyn.GetLine(s, 1) for s in self._systems]
        self._stale = True  # tensions are read from MoorDyn when asked for

    # -- MoorDyn's side ---------------------------------------------------------------

    def _to_md(self, p: Sequence[float]) -> list[float]:
        """World point -> MoorDyn's (x, y, z), z = 0 at the still-water level."""
        if self.dim == 2:
            return [float(p[0]), 0.0, float(p[1]) - self.z_ref]
        return [float(p[0]), float(p[1]), float(p[2]) - self.z_ref]

    def _seabed_depth(self, line: MooringLine) -> float:
        """MoorDyn's WtrDpth: the seabed's depth below MoorDyn's z = 0 [m]."""
        if line.seabed is not None:
            depth = self.z_ref - line.seabed
            if depth <= 0.0:
                raise ValueError(
                    f"mooring {line.name!r}: the `seabed` at {line.seabed:g} m is not below "
                    f"the water level {self.z_ref:g} m"
                )
            return depth
        lowest = min(line.fairlead[-1], line.anchor[-1]) - line.length - 1.0
        return self.z_ref - lowest

    def _input_file(self, line: MooringLine, dtm: float) -> str:
        """MoorDyn v2's input file for one line: anchor point 1 fixed, fairlead point 2
        coupled."""
        ea = line.axial_stiffness
        a = self._to_md(line.anchor)
        f = self._to_md(line.fairlead)
        rows = [
            "--------------------- MoorDyn Input File ---------------------",
            f"sphcli mooring {line.name}",
            "---------------------- LINE TYPES ----------------------",
            "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
            "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)",
            f"cable {_num(line.diameter)} {_num(line.mass_per_length)} {_num(ea)} "
            f"{_num(-self.damping_ratio)} 0.0 {DRAG_NORMAL} {ADDED_MASS_NORMAL} "
            f"{DRAG_AXIAL} {ADDED_MASS_AXIAL}",
            "---------------------- POINTS ----------------------",
            "ID Attachment X Y Z M V CdA CA",
            "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)",
            f"1 Fixed {_num(a[0])} {_num(a[1])} {_num(a[2])} 0 0 0 0",
            f"2 Coupled {_num(f[0])} {_num(f[1])} {_num(f[2])} 0 0 0 0",
            "---------------------- LINES ----------------------",
            "ID LineType AttachA AttachB UnstrLen NumSegs Outputs",
            "(#) (name) (#) (#) (m) (-) (-)",
            f"1 cable 1 2 {_num(line.length)} {int(line.segments)} -",
            "---------------------- OPTIONS ----------------------",
            f"{_num(dtm)} dtM",
            f"{_num(self._seabed_depth(line))} WtrDpth",
            f"{_num(self.water_density)} WtrDnsty",
            f"{_num(self.gravity)} g",
            "60.0 TmaxIC",
            "0 writeLog",
            "1 disableOutput",
            "1 disableOutTime",
            "---------------------- END ----------------------",
        ]
        return "\n".join(rows) + "\n"

    def _create(self, line: MooringLine, dtm: float):
        """A MoorDyn system for ``line``, at rest in its static equilibrium."""
        x = self._to_md(line.fairlead)
        with tempfile.TemporaryDirectory(prefix="sphcli_moordyn_") as tmp, _c_output() as out:
            path = Path(tmp) / "line.txt"
            path.write_text(self._input_file(line, dtm))
            try:
                system = moordyn.Create(str(path))
            except RuntimeError as err:
                raise MooringError(f"mooring {line.name!r}: MoorDyn: {out()}") from err
            moordyn.SetVerbosity(system, moordyn.LEVEL_ERR)
            code = moordyn.Init(system, x, [0.0, 0.0, 0.0])
            if code != 0:
                moordyn.Close(system)
                raise MooringError(f"mooring {line.name!r}: MoorDyn_Init failed ({code}): {out()}")
        return system

    def _read_tensions(self) -> np.ndarray:
        out = np.zeros((len(self.lines), 2))
        for k, h in enumerate(self._handles):
            out[k, 0] = moordyn.GetLineFairTen(h)
            out[k, 1] = math.sqrt(sum(c * c for c in moordyn.GetLineNodeTen(h, 0)))
        return out

    # -- the API the time loop calls ------------------------------------------------

    def forces(
        self, time: float, dt: float, fairlead_x: np.ndarray, fairlead_v: np.ndarray
    ) -> np.ndarray:
        """Advance every line from ``time`` to ``time + dt`` [s] with its fairlead at
        ``fairlead_x`` [m] moving at ``fairlead_v`` [m/s] (world, (n_lines, dim), at the
        start of the step); returns the cables' forces on the fairleads at the end of
        the step (n_lines, dim) [N]. Call it once per step, in time order; dt = 0 reads
        the present forces without advancing."""
        dim = self.dim
        out = self._forces
        for k, system in enumerate(self._systems):
            x = self._to_md(fairlead_x[k])
            v = fairlead_v[k]
            v = [float(v[0]), 0.0, float(v[1])] if dim == 2 else [float(c) for c in v[:3]]
            f = moordyn.Step(system, x, v, float(time), float(dt))
            if dim == 2:
                out[k, 0] = f[0]
                out[k, 1] = f[2]
            else:
                out[k, :] = f
        if not np.all(np.isfinite(out)):
            bad = [
                ln.name
                for ln, row in zip(self.lines, out, strict=True)
                if not all(np.isfinite(row))
            ]
            raise MooringError(
                f"moorings {bad} went unstable at t = {time:g} s: lower `cfl` "
                f"({self.cfl:g}) or the step"
            )
        self._stale = True
        return out.copy()

    def tensions(self) -> np.ndarray:
        """(n_lines, 2): the tension at the fairlead and at the anchor [N] after the last
        step (at t = 0: of the initial equilibrium), for a ``mooring`` probe."""
        if self._stale:
            self._tensions = self._read_tensions()
            self._stale = False
        return self._tensions.copy()

    def save(self) -> dict[str, np.ndarray]:
        """This module's entries for ``state.extra``: ``mooring_state_<name>``, each
        line's MoorDyn state (uint8), and ``mooring_forces`` and ``mooring_tensions``,
        the last forces and tensions."""
        out = {
            f"{EXTRA_PREFIX}state_{line.name}": np.frombuffer(
                moordyn.Serialize(s), dtype=np.uint8
            ).copy()
            for line, s in zip(self.lines, self._systems, strict=True)
        }
        out[f"{EXTRA_PREFIX}forces"] = self._forces.copy()
        out[f"{EXTRA_PREFIX}tensions"] = self.tensions()
        return out

    def load(self, extra: dict[str, np.ndarray]) -> None:
        """Restore the state ``save`` gave (from ``state.extra``)."""
        for line, s in zip(self.lines, self._systems, strict=True):
            key = f"{EXTRA_PREFIX}state_{line.name}"
            if key not in extra:
                raise KeyError(f"checkpoint has no state of mooring {line.name!r} ({key})")
            data = np.ascontiguousarray(extra[key], dtype=np.uint8).tobytes()
            if len(data) != len(moordyn.Serialize(s)):
                raise ValueError(
                    f"checkpoint's state of mooring {line.name!r} does not fit the line "
                    "(its `segments` changed?)"
                )
            moordyn.Deserialize(s, data)
        self._forces[...] = extra[f"{EXTRA_PREFIX}forces"]
        self._tensions[...] = extra[f"{EXTRA_PREFIX}tensions"]
        self._stale = False

    def spring_constants(self) -> np.ndarray:
        """EA / L of each line [N/m], for the body's step limit dt < 2 sqrt(M / sum)."""
        return np.array([line.spring_constant for line in self.lines])

    def close(self) -> None:
        """Free MoorDyn's systems (also done when the object is collected)."""
        systems, self._systems, self._handles = self._systems, [], []
        for s in systems:
            moordyn.Close(s)

    def __del__(self):
        with contextlib.suppress(Exception):
            self.close()
