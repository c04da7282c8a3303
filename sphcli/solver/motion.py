"""Prescribed motion of wall bodies (and held solid particles): positions and
velocities at time t.

Each motion maps the wall particles' reference positions ``x0`` (their place at t = 0)
to x(t) and sets v(t) = dx/dt, so the fluid sees the wall's true velocity in the
no-slip and continuity terms. Before ``start`` a wall rests at ``x0``; after ``stop``
it rests where the motion left it. With t' = clip(t, start, stop) and
tau = t' - start:

    linear       x = x0 + int_start^t' u(s) ds
                 v = u(t')
    oscillation  x = x0 + A(t') sin(2 pi f tau) e
                 v = [A'(t') sin(2 pi f tau) + 2 pi f A(t') cos(2 pi f tau)] e
    rotation     x = c + R(phi) (x0 - c),   phi = int_start^t' omega(s) ds
                 v = omega(t') k x (x - c)
    table        x = p(tau) + R(tau) R(0)^T (x0 - p(0))
                 v = p'(tau) + w(tau) x (x - p(tau))
    ground       x = x0 + u(tau),   v = u'(tau)     (u from an acceleration table)
    wave_paddle  piston: x = x0 + X(tau) e,   v = X'(tau) e
                 flap:   x = c + R(theta) (x0 - c),   v = theta' a x (x - c)
                         tan theta = X(tau) / d
                 (X of a regular, an irregular or focused, or a solitary paddle;
                 an irregular one moves as a piston or a flap, a solitary one as a
                 piston)

(v = 0 outside [start, stop)). Rotation, table and flap motion turn the wall normals
too.

Time-varying values (a velocity component, an amplitude, an angular velocity or rpm)
are numbers or expressions in t, the simulation time (`TimeSignal`). An expression's
integral is Gauss-Legendre quadrature (8 points) on panels of fixed width from
``start``, kept as a running sum, and its derivative a central difference; both are
pure functions of t, so a restarted run moves its walls exactly as before.

Table motion (CASE_FORMAT.md: "CSV of time and position, and in 3D orientation"): a
CSV file (commas or whitespace; a header line and ``#`` comments are skipped) with
one row per time, times strictly increasing and counted from ``start``:

    2D   t, x, y                    or   t, x, y, angle_z
    3D   t, x, y, z                 or   t, x, y, z, angle_x, angle_y, angle_z

Positions [m] are those of a reference point of the body, angles [degrees] its
orientation as rotations about the fixed axes x, then y, then z,
R = Rz(angle_z) Ry(angle_y) Rx(angle_x): the convention of a mesh's ``rotate``. Both
are interpolated linearly between rows and held beyond the first and last row; the
body moves by the change of pose since tau = 0, so it starts where it was built. The
velocity is the table's derivative: the slope p' of the current segment and the
angular velocity of the interpolated angles,
w = angle_z' e_z + angle_y' Rz e_y + angle_x' Rz Ry e_x (rad/s).

Ground motion (a table with ``kind: acceleration``, an earthquake record): rows
``t, ax, ay`` (3D ``t, ax, ay, az``) [m/s^2] from t = 0, the acceleration linear
between rows and the body at rest at t = 0, so on row interval i, s = tau - t_i,
T = t_(i+1) - t_i, its displacement u and velocity u' are the exact double integral

    u'(tau) = v_i + a_i s + (a_(i+1) - a_i) s^2 / (2 T)
    u(tau)  = u_i + v_i s + a_i s^2 / 2 + (a_(i+1) - a_i) s^3 / (6 T)

with v_(i+1) = v_i + T (a_i + a_(i+1)) / 2, u_(i+1) = u_i + v_i T + T^2 (2 a_i +
a_(i+1)) / 6 from u_0 = v_0 = 0 (``GroundMotion``). After the last row the
acceleration is 0: the body moves on at its last velocity (a record that ends at rest
stops; ``stop`` ends the motion where it is).

Wave paddle (a wave maker, CASE_FORMAT.md "Waves, rigid bodies, moorings"; linear
wave-maker theory of Biesel & Suquet, La Houille Blanche 6 (1951) 147, as given by
Dean & Dalrymple, "Water wave mechanics for engineers and scientists" (1991) ch. 6):
a paddle in still water of depth h [m] moved sinusoidally with stroke S (peak to peak,
at the still-water surface) makes, far from it, a progressive linear wave of height H
with H / S the transfer function of the paddle (VALIDATION.md section 9):

    piston   H / S = 4 sinh^2 kh / (sinh 2kh + 2kh)
    flap     H / S = 4 (sinh kh / kh) (kh sinh kh - cosh kh + 1) / (sinh 2kh + 2kh)

(flap hinged at the bed), with k the root of the linear dispersion relation
omega^2 = g k tanh kh, omega = 2 pi / T (``wave_number``: Newton's method on
kh tanh kh = omega^2 h / g). The stroke S = H / (H / S) for the target height H.
The paddle's displacement at the still-water surface, with a ramp over T_r seconds so
that it starts from rest without a transient of short waves, is

    X(tau)  = (S / 2) r(tau) sin(omega tau)
    X'(tau) = (S / 2) [r'(tau) sin(omega tau) + omega r(tau) cos(omega tau)]
    r(tau)  = (1 - cos(pi tau / T_r)) / 2  for tau < T_r, else 1

(r rises from 0 to 1 with zero slope at both ends). A piston moves every particle by
X along the wave direction e. A flap turns about its hinge line (through the hinge
point c, along a = up x e, so that a positive angle moves its top along e) by the
angle theta whose displacement at the still-water surface, d = h above the hinge, is
X: theta = atan(X / d), theta' = d X' / (d^2 + X^2).

Irregular waves (``kind: irregular``; Hasselmann et al., "Measurements of wind-wave
growth and swell decay during the Joint North Sea Wave Project (JONSWAP)", Dtsch.
Hydrogr. Z. A8 (1973) 12; in the form of DNV-RP-C205 (2010) section 3.5.5): the
JONSWAP spectrum of significant height H_s [m], peak frequency f_p = 1 / T_p [Hz] and
peak enhancement gamma (default 3.3; gamma = 1 is Pierson-Moskowitz), u = f / f_p,

    S(f) = C(gamma) (5/16) H_s^2 T_p u^-5 exp(-(5/4) u^-4) gamma^r     [m^2 s]
    r    = exp(-(u - 1)^2 / (2 sigma^2)),  sigma = 0.07 (u <= 1), 0.09 (u > 1)

(``jonswap``) with C(gamma) = 1 / int_0^inf 5 u^-5 exp(-(5/4) u^-4) gamma^r du
computed by quadrature (``jonswap_norm``; DNV's fit is 1 - 0.287 ln gamma), so that
the whole spectrum has H_m0 = 4 sqrt(m0) = H_s, m0 = int S df. It is cut to N
(``components``, default 100) bands of equal width df = (b - a) f_p / N between
a f_p and b f_p (``band``, default [0.5, 3]: below 0.5 f_p it holds ~1e-9 of m0, above
3 f_p ~1 %, so the sea made has H_m0 ~0.5 % under H_s), f_i at the middle of band i,
with amplitudes a_i = sqrt(2 S(f_i) df) and phases phi_i uniform in [0, 2 pi) from
numpy's ``default_rng(seed)`` (deterministic amplitudes, random phases). The linear
sea far from the paddle and its paddle motion are

    eta(x, t) = sum_i a_i cos(k_i x - omega_i t + phi_i)
    X(tau)    = r(tau) sum_i (a_i / R_i) sin(omega_i tau - phi_i)

with omega_i = 2 pi f_i, k_i from the dispersion relation and R_i = (H / S)(k_i h) of
the paddle, piston or flap (``paddle``): each component's paddle amplitude is its wave
amplitude over Biesel's ratio (a height over a stroke is an amplitude over an
amplitude); a displacement sin(omega tau) makes a far wave cos(kx - omega t), in
phase with the paddle's velocity. r is the ramp above (default two peak periods).
100 components: the signal repeats after 1 / df = 0.4 N T_p = 40 T_p, longer than an
SPH flume runs, and costs 100 sines a step; m0 is the midpoint rule's, whose error
(O(df^2)) is far below the cut-off's.

A focused group (``focus``: crests meeting at distance x_f from the paddle at time t_f;
Baldock, Swan & Taylor, "A laboratory study of nonlinear surface waves on water",
Phil. Trans. R. Soc. Lond. A 354 (1996) 649; Ning, Zang, Liu, Eatock Taylor, Teng &
Taylor, "Free-surface evolution and wave kinematics for nonlinear uni-directional
focused wave groups", Ocean Eng. 36 (2009) 1226) takes the spectrum's shape for its
amplitudes and no random phases:

    a_i   = A S(f_i) / sum_j S(f_j),     phi_i = omega_i t_f - k_i x_f

so every component has a crest at (x_f, t_f), where the linear elevation is
A = sum_i a_i (``crest``), independent of N (amplitudes sqrt(2 S df) would sum to a
crest growing as sqrt(N)); H_s then plays no part. t_f counts from the motion's start
here (the case gives simulation time). The group leaves the paddle about
x_f / c_g(f_p) before t_f, which should be after the ramp; it repeats every 1 / df.

Solitary wave (``kind: solitary``; Goring, "Tsunamis: the propagation of long waves
onto a shelf", Report KH-R-38, Caltech (1978), ch. 3): a piston that makes the first-
order solitary wave eta = H sech^2(kappa (c t - x)), kappa = sqrt(3 H / (4 h^3)),
c = sqrt(g (h + H)), moves with the depth-averaged velocity under its crest,
dX/dt = c eta(X, t) / (h + eta(X, t)), whose exact solution is implicit:

    Y(s) = (S / 2) tanh(theta),   theta = kappa (c s - Y(s)),   S = 2 H / (kappa h)
                                                                  = sqrt(16 H h / 3)
    X(tau)  = Y(tau - T_0) - Y(-T_0),    X'(tau) = c eta / (h + eta),  eta = H sech^2 theta

(Y centred on the mid-stroke, solved by Newton's method each call: F(Y) = Y -
(S/2) tanh(kappa (c s - Y)) rises monotonically, F' = 1 + (H / h) sech^2 theta). The
paddle pushes once through its stroke S (total) and stops; its speed peaks at
c H / (h + H) as the crest passes its mid-stroke at tau = T_0 = (theta_0 / kappa + S / 2)
/ c, theta_0 = arccosh(sqrt(1000)), so that at tau = 0 the wave's elevation at the
paddle is 1e-3 H (the offset Y(-T_0) ~ -S/2 (1 - 2.5e-4) makes X(0) = 0). No ramp.
First-order theory: H / h up to ~0.78 (McCowan's breaking limit); the wave sheds a
small trailing tail as it evolves towards the Euler solitary wave.
"""

from __future__ import annotations

import numpy as np

from sphcli.case.expressions import Expression
from sphcli.geometry.mesh import rotation_matrix
from sphcli.io.tables import parse_time_table
from sphcli.solver.config import WallMotion
from sphcli.solver.state import ParticleSet

#: Gauss-Legendre nodes and weights on [0, 1] (8 points: exact for degree 15)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_X = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W
#: panels evaluated together when the running integral grows (a fixed block size, so
#: every panel is computed the same way however far a run has gone)
_BLOCK = 256


class TimeSignal:
    """A scalar function of the simulation time t [s]: a number or an expression in t,
    times ``scale``.

    ``integral(t)`` is int_start^t f(s) ds: exact for a number, else Gauss-Legendre on
    panels of width ``panel`` [s] counted from ``start``, their running sums cached;
    ``derivative(t)`` is 0 for a number, else (f(t + d) - f(t - d)) / 2d with
    d = 1e-3 ``panel``.
    """

    def __init__(self, value: float | str, start: float, panel: float, scale: float = 1.0):
        self.start = float(start)
        self.panel = float(panel)
        self.scale = float(scale)
        if isinstance(value, str):
            self.expression: Expression | None = Expression(value, allowed=("t",))
            self.constant = 0.0
        else:
            self.expression = None
            self.constant = float(value) * self.scale
        self._sums = np.zeros(1)  # _sums[j]: integral over the first j panels

    @property
    def is_constant(self) -> bool:
        return self.expression is None

    def _f(self, t: np.ndarray) -> np.ndarray:
        assert self.expression is not None
        return self.scale * self.expression.evaluate(t=t)

    def __call__(self, t: float) -> float:
        if self.expression is None:
            return self.constant
        return float(self._f(np.array([t]))[0])

    def derivative(self, t: float) -> float:
        if self.expression is None:
            return 0.0
        d = 1e-3 * self.panel
        f = self._f(np.array([t - d, t + d]))
        return float((f[1] - f[0]) / (2.0 * d))

    def integral(self, t: float) -> float:
        s = t - self.start
        if s <= 0.0:
            return 0.0
        if self.expression is None:
            return self.constant * s
        k = int(s // self.panel)
        while len(self._sums) <= k:
            j = len(self._sums) - 1 + np.arange(_BLOCK)
            nodes = self.start + (j[:, None] + _GL_X[None, :]) * self.panel
            panels = self.panel * (self._f(nodes) @ _GL_W)
            self._sums = np.concatenate([self._sums, self._sums[-1] + np.cumsum(panels)])
        rest = s - k * self.panel
        nodes = self.start + k * self.panel + rest * _GL_X
        return float(self._sums[k] + rest * (self._f(nodes) @ _GL_W))


# ---------------------------------------------------------------------------- tables

TABLE_COLUMNS = {
    2: {3: "t, x, y", 4: "t, x, y, angle_z"},
    3: {4: "t, x, y, z", 7: "t, x, y, z, angle_x, angle_y, angle_z"},
}


def parse_motion_table(text: str, dim: int) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(times (n,), positions (n, dim), angles (n, 3) in degrees or None) of a table.

    Raises ``ValueError`` with what is wrong and what is expected (module docstring).
    """
    data = parse_time_table(text, TABLE_COLUMNS[dim], origin="the motion's start")
    times = data[:, 0]
    positions = np.ascontiguousarray(data[:, 1 : 1 + dim])
    angles = None
    if data.shape[1] > 1 + dim:
        angles = np.zeros((len(data), 3))
        if dim == 2:
            angles[:, 2] = data[:, 3]
        else:
            angles[:, :] = data[:, 4:7]
    return times, positions, angles


GROUND_COLUMNS = {2: {3: "t, ax, ay"}, 3: {4: "t, ax, ay, az"}}


def parse_ground_motion(text: str, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """(times (n,), accelerations (n, dim)) of a ground-motion (acceleration) table,
    which must start at t = 0, where the body is at rest. Raises ``ValueError`` with
    what is wrong and what is expected."""
    data = parse_time_table(text, GROUND_COLUMNS[dim], origin="the motion's start")
    if data[0, 0] != 0.0:
        raise ValueError(
            "a ground-motion (acceleration) table starts at t = 0, where the body is at"
            f" rest; its first row is at t = {data[0, 0]:g} s (times count from the"
            " motion's start: shift the record, or give start)"
        )
    return np.ascontiguousarray(data[:, 0]), np.ascontiguousarray(data[:, 1 : 1 + dim])


class GroundMotion:
    """Displacement [m] and velocity [m/s] at time tau [s] (from the motion's start) of a
    body at rest at tau = 0 under the piecewise-linear acceleration of a table: the
    exact double integral of the module docstring."""

    def __init__(self, times: np.ndarray, acc: np.ndarray):
        self.times = times
        self.acc = acc
        span = np.diff(times)[:, None]
        a0, a1 = acc[:-1], acc[1:]
        dv = span * (a0 + a1) / 2.0
        self.vel = np.concatenate([np.zeros((1, acc.shape[1])), np.cumsum(dv, axis=0)])
        du = self.vel[:-1] * span + span * span * (2.0 * a0 + a1) / 6.0
        self.disp = np.concatenate([np.zeros((1, acc.shape[1])), np.cumsum(du, axis=0)])

    def __call__(self, tau: float) -> tuple[np.ndarray, np.ndarray]:
        times = self.times
        if tau <= 0.0:
            return np.zeros(self.acc.shape[1]), np.zeros(self.acc.shape[1])
        if tau >= times[-1]:
            s = tau - times[-1]
            return self.disp[-1] + self.vel[-1] * s, self.vel[-1].copy()
        i = int(np.searchsorted(times, tau, side="right")) - 1
        s = tau - times[i]
        a0 = self.acc[i]
        jerk = (self.acc[i + 1] - a0) / (times[i + 1] - times[i])
        vel = self.vel[i] + a0 * s + jerk * s * s / 2.0
        disp = self.disp[i] + self.vel[i] * s + a0 * s * s / 2.0 + jerk * s**3 / 6.0
        return disp, vel


# ---------------------------------------------------------------------------- waves


def wave_number(omega: float, depth: float, g: float) -> float:
    """k [1/m] of the linear dispersion relation omega^2 = g k tanh(k h) (Dean &
    Dalrymple 1991, eq. 3.34) for angular frequency ``omega`` [rad/s], depth ``h`` [m]
    and |g| [m/s^2]: Newton's method on F(x) = x tanh x - y, x = k h, y = omega^2 h / g,
    from Eckart's approximation x0 = y / sqrt(tanh y), to |dx| <= 1e-15 x."""
    if not (omega > 0.0 and depth > 0.0 and g > 0.0):
        raise ValueError(
            f"wave_number needs omega, depth and g > 0 (got {omega:g}, {depth:g}, {g:g})"
        )
    y = omega * omega * depth / g
    x = y / np.sqrt(np.tanh(y))
    for _ in range(100):
        th = np.tanh(x)
        dx = (x * th - y) / (th + x * (1.0 - th * th))
        x -= dx
        if abs(dx) <= 1e-15 * x:
            return float(x / depth)
    raise ValueError(f"the dispersion relation did not converge (omega^2 h / g = {y:g})")


def biesel_ratio(kind: str, kh: float) -> float:
    """Wave height over paddle stroke H / S [-] of a ``piston`` or a ``flap`` hinged at
    the bed at relative depth ``kh`` (Biesel & Suquet 1951; module docstring)."""
    denominator = np.sinh(2.0 * kh) + 2.0 * kh
    if kind == "piston":
        return float(4.0 * np.sinh(kh) ** 2 / denominator)
    if kind == "flap":
        sh = np.sinh(kh)
        return float(4.0 * (sh / kh) * (kh * sh - np.cosh(kh) + 1.0) / denominator)
    raise ValueError(f"unknown paddle kind {kind!r} (piston or flap)")


def _ramp(tau: float, ramp: float) -> tuple[float, float]:
    """(r, r') of the ramp (1 - cos(pi tau / T_r)) / 2, 1 after T_r (module docstring)."""
    if tau >= ramp:
        return 1.0, 0.0
    a = np.pi / ramp
    return 0.5 * (1.0 - np.cos(a * tau)), 0.5 * a * np.sin(a * tau)


class _Paddle:
    """A wave maker's motion: ``surface(tau)`` gives (X, X'), the displacement [m] at the
    still-water surface and its rate [m/s] at ``tau`` [s] after the motion's start;
    ``kind`` (piston or flap) says how the wall follows it."""

    kind: str
    depth: float

    def surface(self, tau: float) -> tuple[float, float]:
        raise NotImplementedError

    def angle(self, tau: float) -> tuple[float, float]:
        """(theta, theta') of a flap [rad, rad/s]: tan theta = X / h."""
        x, dx = self.surface(tau)
        d = self.depth
        return float(np.arctan2(x, d)), float(d * dx / (d * d + x * x))


class WavePaddle(_Paddle):
    """A piston or flap wave maker for a target wave: ``height`` H [m], ``period`` T [s]
    in water of ``depth`` h [m] under gravity ``g`` (|g| [m/s^2]), ramped in over
    ``ramp`` T_r [s] (module docstring). ``k`` [1/m], ``ratio`` H / S and ``stroke`` S
    [m] are those of linear theory."""

    def __init__(
        self, kind: str, height: float, period: float, depth: float, ramp: float, g: float
    ):
        self.kind = kind
        self.omega = 2.0 * np.pi / period
        self.depth = float(depth)
        self.ramp = float(ramp)
        self.k = wave_number(self.omega, self.depth, g)
        self.ratio = biesel_ratio(kind, self.k * self.depth)
        self.stroke = float(height) / self.ratio

    def surface(self, tau: float) -> tuple[float, float]:
        """(X, X'): the paddle's displacement [m] at the still-water surface and its rate
        [m/s] at ``tau`` [s] after the motion's start."""
        r, dr = _ramp(tau, self.ramp)
        s, c = np.sin(self.omega * tau), np.cos(self.omega * tau)
        half = 0.5 * self.stroke
        return float(half * r * s), float(half * (dr * s + self.omega * r * c))


#: JONSWAP spectral widths sigma below and above the peak (Hasselmann et al. 1973)
JONSWAP_SIGMA = (0.07, 0.09)


def _jonswap_shape(u: np.ndarray, gamma: float) -> np.ndarray:
    """5 u^-5 exp(-(5/4) u^-4) gamma^r at u = f / f_p (unnormalised; module docstring)."""
    u = np.asarray(u, dtype=float)
    sigma = np.where(u <= 1.0, JONSWAP_SIGMA[0], JONSWAP_SIGMA[1])
    r = np.exp(-0.5 * ((u - 1.0) / sigma) ** 2)
    with np.errstate(divide="ignore", over="ignore"):
        pm = 5.0 * u**-5 * np.exp(-1.25 * u**-4)
    return np.where(u > 0.0, pm, 0.0) * gamma**r


def jonswap_norm(gamma: float) -> float:
    """C(gamma) = 1 / int_0^inf 5 u^-5 exp(-(5/4) u^-4) gamma^r du [-] (1 for gamma = 1).

    The Pierson-Moskowitz part integrates to 1 exactly; the peak's excess
    5 u^-5 exp(-(5/4) u^-4) (gamma^r - 1), below 1e-7 of it outside 0.3 < u < 3, by the
    trapezoidal rule with du = 1e-4 (relative error ~1e-9)."""
    if gamma < 1.0:
        raise ValueError(f"the JONSWAP peak enhancement gamma must be >= 1 (got {gamma:g})")
    u = np.linspace(0.3, 3.0, 27001)
    excess = _jonswap_shape(u, gamma) - _jonswap_shape(u, 1.0)
    return float(1.0 / (1.0 + np.trapezoid(excess, u)))


def jonswap(
    f: np.ndarray, significant_height: float, peak_period: float, gamma: float = 3.3
) -> np.ndarray:
    """The JONSWAP spectral density S(f) [m^2 s] at frequencies ``f`` [Hz] of a sea of
    ``significant_height`` H_s = 4 sqrt(m0) [m] and ``peak_period`` T_p [s] (DNV-RP-C205
    section 3.5.5 with the exact normalisation C(gamma); module docstring)."""
    u = np.asarray(f, dtype=float) * peak_period
    scale = jonswap_norm(gamma) * significant_height**2 * peak_period / 16.0
    return scale * _jonswap_shape(u, gamma)


class IrregularPaddle(_Paddle):
    """A piston or flap (``kind``) making a linear JONSWAP sea, random-phased or focused
    (module docstring): ``peak_period`` T_p [s], ``gamma``, ``components`` N between
    ``band`` = (a, b) times f_p, in water of ``depth`` h [m] under |g| ``g`` [m/s^2],
    ramped in over ``ramp`` [s]. Give ``significant_height`` H_s [m] and ``seed`` for a
    random sea, or ``focus`` = (t_f [s] from the motion's start, x_f [m] from the paddle,
    crest A [m]) for a focused group.

    Arrays per component: ``frequency`` f_i [Hz], ``omega`` [rad/s], ``k`` [1/m],
    ``amplitude`` a_i [m] (of the wave), ``phase`` phi_i [rad], ``ratio`` (H / S)_i and
    ``paddle_amplitude`` a_i / (H / S)_i [m]; ``df`` [Hz]; ``hm0`` = 4 sqrt(sum a_i^2 / 2)
    [m], the significant height of the sea it makes.
    """

    def __init__(
        self,
        kind: str,
        peak_period: float,
        depth: float,
        ramp: float,
        g: float,
        *,
        significant_height: float | None = None,
        gamma: float = 3.3,
        components: int = 100,
        band: tuple[float, float] = (0.5, 3.0),
        seed: int = 1,
        focus: tuple[float, float, float] | None = None,
    ):
        if (significant_height is None) == (focus is None):
            raise ValueError("give significant_height for a random sea, or focus, not both")
        if not 0.0 < band[0] < band[1]:
            raise ValueError(f"band must be 0 < a < b (got {band})")
        self.kind = kind
        self.depth = float(depth)
        self.ramp = float(ramp)
        fp = 1.0 / peak_period
        self.df = (band[1] - band[0]) * fp / components
        self.frequency = band[0] * fp + (np.arange(components) + 0.5) * self.df
        self.omega = 2.0 * np.pi * self.frequency
        self.k = np.array([wave_number(w, self.depth, g) for w in self.omega])
        self.ratio = np.array([biesel_ratio(kind, k * self.depth) for k in self.k])
        if focus is None:
            density = jonswap(self.frequency, significant_height, peak_period, gamma)
            self.amplitude = np.sqrt(2.0 * density * self.df)
            self.phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, components)
        else:
            time, position, crest = focus
            shape = jonswap(self.frequency, 1.0, peak_period, gamma)
            self.amplitude = crest * shape / shape.sum()
            self.phase = self.omega * time - self.k * position
        self.paddle_amplitude = self.amplitude / self.ratio
        self.hm0 = float(4.0 * np.sqrt(0.5 * np.sum(self.amplitude**2)))

    def elevation(self, x: float, t: float) -> float:
        """The linear far-field elevation eta(x, t) [m] at ``x`` [m] from the paddle and
        ``t`` [s] from the motion's start, without the ramp (module docstring)."""
        arg = self.k * x - self.omega * t + self.phase
        return float(np.sum(self.amplitude * np.cos(arg)))

    def surface(self, tau: float) -> tuple[float, float]:
        """(X, X'): the paddle's displacement [m] at the still-water surface and its rate
        [m/s] at ``tau`` [s] after the motion's start."""
        r, dr = _ramp(tau, self.ramp)
        arg = self.omega * tau - self.phase
        x = float(np.sum(self.paddle_amplitude * np.sin(arg)))
        dx = float(np.sum(self.paddle_amplitude * self.omega * np.cos(arg)))
        return r * x, dr * x + r * dx


#: elevation at the paddle, over H, where a solitary paddle starts (module docstring)
SOLITARY_ONSET = 1e-3


def _sech2(theta: float) -> float:
    """sech^2 theta without overflow: 4 e^(-2|theta|) / (1 + e^(-2|theta|))^2."""
    e = np.exp(-2.0 * abs(theta))
    return float(4.0 * e / (1.0 + e) ** 2)


class SolitaryPaddle(_Paddle):
    """Goring's (1978) piston for a solitary wave of ``height`` H [m] in ``depth`` h [m]
    under |g| ``g`` [m/s^2] (module docstring): ``kappa`` [1/m], ``celerity`` c [m/s],
    ``stroke`` S = sqrt(16 H h / 3) [m] (total), ``delay`` T_0 [s] (the crest passes the
    paddle's mid-stroke). A pure function of tau: Newton's method each call."""

    kind = "piston"

    def __init__(self, height: float, depth: float, g: float):
        self.height = float(height)
        self.depth = float(depth)
        self.kappa = float(np.sqrt(3.0 * height / (4.0 * depth**3)))
        self.celerity = float(np.sqrt(g * (depth + height)))
        self.stroke = float(np.sqrt(16.0 * height * depth / 3.0))
        theta0 = float(np.arccosh(1.0 / np.sqrt(SOLITARY_ONSET)))
        self.delay = (theta0 / self.kappa + 0.5 * self.stroke) / self.celerity
        self._offset = 0.0
        self._offset = self._centred(0.0)[0]

    def _centred(self, tau: float) -> tuple[float, float]:
        """(Y, theta): the root of Y = (S / 2) tanh(kappa (c s - Y)), s = tau - T_0."""
        half, kappa = 0.5 * self.stroke, self.kappa
        cs = self.celerity * (tau - self.delay)
        y = half * np.tanh(kappa * cs)
        for _ in range(100):
            theta = kappa * (cs - y)
            dy = (y - half * np.tanh(theta)) / (1.0 + half * kappa * _sech2(theta))
            y -= dy
            if abs(dy) <= 1e-15 * half:
                break
        return float(y), float(kappa * (cs - y))

    def surface(self, tau: float) -> tuple[float, float]:
        """(X, X'): the paddle's displacement [m] and velocity [m/s] at ``tau`` [s] after
        the motion's start."""
        y, theta = self._centred(tau)
        eta = self.height * _sech2(theta)
        return y - self._offset, self.celerity * eta / (self.depth + eta)


def _angular_velocity(angles_deg: np.ndarray, rates_deg: np.ndarray) -> np.ndarray:
    """w [rad/s] of R = Rz(c) Ry(b) Rx(a) for angles (a, b, c) changing at ``rates``:
    w = c' e_z + b' Rz e_y + a' Rz Ry e_x."""
    da, db, dc = np.radians(rates_deg)
    rz = rotation_matrix([0.0, 0.0, angles_deg[2]])
    ry = rotation_matrix([0.0, angles_deg[1], 0.0])
    return dc * np.array([0.0, 0.0, 1.0]) + db * rz[:, 1] + da * (rz @ ry)[:, 0]


def table_pose(motion: WallMotion, tau: float, active: bool):
    """(p(tau), R(tau) R(0)^T, p'(tau), w(tau)) of a table motion; p' = w = 0 when not
    ``active`` or outside the table's time range."""
    times = motion.times
    pos = motion.positions
    dim = pos.shape[1]
    p = np.array([np.interp(tau, times, pos[:, d]) for d in range(dim)])
    p0 = np.array([np.interp(0.0, times, pos[:, d]) for d in range(dim)])
    rel = np.eye(3)
    omega = np.zeros(3)
    inside = active and times[0] <= tau < times[-1]
    i = min(max(int(np.searchsorted(times, tau, side="right")) - 1, 0), len(times) - 2)
    span = times[i + 1] - times[i]
    dp = (pos[i + 1] - pos[i]) / span if inside else np.zeros(dim)
    if motion.angles is not None:
        ang = motion.angles
        a = np.array([np.interp(tau, times, ang[:, d]) for d in range(3)])
        a0 = np.array([np.interp(0.0, times, ang[:, d]) for d in range(3)])
        rel = rotation_matrix(a) @ rotation_matrix(a0).T
        if inside:
            omega = _angular_velocity(a, (ang[i + 1] - ang[i]) / span)
    return p, p0, rel, dp, omega


# ---------------------------------------------------------------------------- motion


def spin(omega: np.ndarray, rel: np.ndarray, dim: int) -> np.ndarray:
    """omega x rel for points ``rel`` (n, dim); in 2D only omega_z counts."""
    if dim == 2:
        return omega[2] * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
    return np.cross(omega, rel)


def move_particles(x0: np.ndarray, motion: WallMotion, t: float, dim: int):
    """(x, v, R, Omega) of points with reference positions ``x0`` (n, dim) under
    ``motion`` at time ``t`` (the formulas of the module docstring); R is the rotation
    (dim x dim) that turns their normals and Omega (3,) the angular velocity [rad/s],
    both None for a motion without rotation."""
    active = motion.start <= t < motion.stop
    tc = min(max(t, motion.start), motion.stop)
    tau = tc - motion.start
    rot = None
    spin_rate = None
    if motion.kind == "linear":
        disp = np.array([s.integral(tc) for s in motion.signals])
        x = x0 + disp
        u = np.array([s(tc) for s in motion.signals]) if active else np.zeros(dim)
        v = np.broadcast_to(u, x.shape)
    elif motion.kind == "oscillation":
        e = motion.vector[:dim]
        amp = motion.signals[0]
        w = 2.0 * np.pi * motion.frequency
        a = amp(tc)
        x = x0 + a * np.sin(w * tau) * e
        speed = 0.0
        if active:
            speed = a * w * np.cos(w * tau) + amp.derivative(tc) * np.sin(w * tau)
        v = np.broadcast_to(speed * e, x.shape)
    elif motion.kind == "rotation":
        c = motion.center[:dim]
        omega = motion.signals[0]
        rot = _rotation_matrix(motion.axis, omega.integral(tc))[:dim, :dim]
        rel = (x0 - c) @ rot.T
        x = c + rel
        rate = omega(tc) if active else 0.0
        spin_rate = rate * motion.axis / np.linalg.norm(motion.axis)
        v = spin(spin_rate, rel, dim)
    elif motion.kind == "table":
        p, p0, rel_rot, dp, w = table_pose(motion, tau, active)
        rot = rel_rot[:dim, :dim]
        rel = (x0 - p0) @ rot.T
        x = p + rel
        spin_rate = w
        v = dp + spin(w, rel, dim)
    elif motion.kind == "ground":
        disp, vel = motion.signals[0](tau)
        x = x0 + disp
        v = np.broadcast_to(vel if active else np.zeros(dim), x.shape)
    elif motion.kind == "wave_paddle" and motion.signals[0].kind == "flap":
        c = motion.center[:dim]
        theta, rate = motion.signals[0].angle(tau)
        rot = _rotation_matrix(motion.axis, theta)[:dim, :dim]
        rel = (x0 - c) @ rot.T
        x = c + rel
        spin_rate = (rate if active else 0.0) * motion.axis
        v = spin(spin_rate, rel, dim)
    elif motion.kind == "wave_paddle":
        e = motion.vector[:dim]
        disp, speed = motion.signals[0].surface(tau)
        x = x0 + disp * e
        v = np.broadcast_to((speed if active else 0.0) * e, x.shape)
    else:
        raise ValueError(f"unknown motion kind {motion.kind!r}")
    return x, v, rot, spin_rate


def apply_wall_motion(wall: ParticleSet, motions: list[WallMotion], t: float, dim: int) -> None:
    """Set ``x`` and ``v`` (and ``normal`` and ``dv_dn`` = Omega x n where it turns) of
    the wall particles of every moving body at time ``t``."""
    for motion in motions:
        sel = wall["body"] == motion.body
        x, v, rot, spin_rate = move_particles(wall["x0"][sel], motion, t, dim)
        if rot is not None:
            normal = wall["normal0"][sel] @ rot.T
            wall["normal"][sel] = normal
            wall["dv_dn"][sel] = spin(spin_rate, normal, dim)
        wall["x"][sel] = x
        wall["v"][sel] = v


def _rotation_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation by ``angle`` about unit ``axis`` (3x3)."""
    a = axis / np.linalg.norm(axis)
    k = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)
