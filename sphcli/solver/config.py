"""The solver's resolved configuration: numbers and tables only, no case models.

``setup.build_simulation`` turns a validated case into a ``SolverConfig`` plus the
initial ``SimulationState``; the time loop reads nothing else.
"""

from dataclasses import dataclass, field

import numpy as np

from sphcli.physics.kernels import kernel_tag


@dataclass
class MaterialTable:
    """Per-material constants, indexed by the particle's ``material`` id.

    ``visc_pair[a, b]`` is the harmonic-mean pair viscosity 4 mu_a mu_b / (mu_a + mu_b)
    [Pa s] of the viscous term (the seed's harmonic mean), computed once here.
    """

    names: list[str]
    rho0: np.ndarray  # rest density [kg/m^3]
    sound_speed: np.ndarray  # c_s [m/s]
    gamma: np.ndarray  # Tait exponent [-]
    viscosity: np.ndarray  # dynamic viscosity mu [Pa s]; 0 for a viscosity law (rheology)
    p_background: np.ndarray  # background pressure [Pa]

    b_coef: np.ndarray = field(init=False)  # Tait P0 = rho0 c_s^2 / gamma [Pa]
    visc_pair: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.b_coef = self.rho0 * self.sound_speed**2 / self.gamma
        mu_a = self.viscosity[:, None]
        mu_b = self.viscosity[None, :]
        total = mu_a + mu_b
        safe = np.where(total > 0.0, total, 1.0)
        self.visc_pair = np.ascontiguousarray(np.where(total > 0.0, 4.0 * mu_a * mu_b / safe, 0.0))

    def index(self, name: str) -> int:
        return self.names.index(name)


@dataclass
class WallMotion:
    """Prescribed motion of one wall body (solver/motion.py has the formulas).

    ``kind``: ``linear`` (``signals``: one velocity component each [m/s]),
    ``oscillation`` (``signals[0]``: amplitude [m]; ``vector``: unit direction;
    ``frequency`` [Hz]), ``rotation`` (``signals[0]``: angular velocity [rad/s] about
    ``axis`` through ``center``), ``table`` (``times`` [s] from ``start``,
    ``positions`` [m], ``angles`` [degrees] or None), ``ground`` (``signals[0]``: a
    `sphcli.solver.motion.GroundMotion`, an acceleration table integrated twice) or
    ``wave_paddle`` (``signals[0]``: a `sphcli.solver.motion.WavePaddle`,
    ``IrregularPaddle`` or ``SolitaryPaddle``, whose ``kind`` says how it moves: a
    piston along the unit ``vector``, a flap about the unit ``axis`` through
    ``center``, a point of its hinge line). Other ``signals`` are
    `sphcli.solver.motion.TimeSignal`. Active between ``start`` and ``stop`` (held
    before and after).
    """

    body: int
    kind: str
    signals: list = field(default_factory=list)
    vector: np.ndarray = field(default_factory=lambda: np.zeros(3))
    center: np.ndarray = field(default_factory=lambda: np.zeros(3))
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    frequency: float = 0.0
    times: np.ndarray | None = None
    positions: np.ndarray | None = None
    angles: np.ndarray | None = None
    start: float = 0.0
    stop: float = float("inf")


@dataclass
class SolverConfig:
    """Everything the time loop needs besides the state."""

    dim: int
    spacing: float
    h: float
    kernel: int
    support: float
    norm: float
    gravity: np.ndarray  # (3,) padded
    domain_lo: np.ndarray
    domain_hi: np.ndarray
    periodic: np.ndarray  # bool per axis
    materials: MaterialTable
    alpha: float
    delta: float
    eta2: float
    xi: float
    integrator: str
    reorder_interval: int
    wall_force_d: float
    cfl: float
    dt_max: float | None
    dt_min: float | None
    end: float
    gravity_ramp: float = 0.0
    shifting: float = 0.0
    #: Morris' viscous term in place of Cleary's (``numerics.viscous_term``, physics/fluid.py)
    morris_viscosity: bool = True
    #: delta-SPH's linear part from the renormalised pressure gradient, not rho g
    #: (``numerics.density_diffusion_correction``, physics/fluid.py)
    renormalised_diffusion: bool = False
    motions: list[WallMotion] = field(default_factory=list)
    inlets: list = field(default_factory=list)  # solver.inlets.InletSource
    outlets: list = field(default_factory=list)  # solver.outlets.OutletSink
    body_names: list[str] = field(default_factory=list)
    #: physics beyond the fluid and walls: callables (config, state) -> PhysicsModule
    #: (physics/module.py), in the order their stages run
    extra_modules: list = field(default_factory=list)
    #: physics/thermal.HeatConfig when a material carries heat, else None
    heat: object = None
    #: physics/rheology.ViscosityTable when a material has a viscosity law, else None
    rheology: object = None
    #: physics/solid.SolidConfig when the case has solid bodies, else None
    solid: object = None

    def gravity_at(self, t: float) -> np.ndarray:
        """Gravity at time t, ramped in smoothly over ``gravity_ramp`` seconds:
        g(t) = g [sin(pi (t / T - 1/2)) + 1] / 2 for t < T (Adami et al. 2012)."""
        if self.gravity_ramp <= 0.0 or t >= self.gravity_ramp:
            return self.gravity
        return self.gravity * 0.5 * (np.sin(np.pi * (t / self.gravity_ramp - 0.5)) + 1.0)

    @property
    def kern(self) -> tuple[tuple[int, ...], float, float, float]:
        """(kernel tag, h, sigma_d / h^d, support) for the pair kernels (physics/pairs.py;
        the tag: physics/kernels.py ``kernel_tag``)."""
        return (kernel_tag(self.kernel), self.h, self.norm, self.support)

    @property
    def scheme(self) -> tuple[float, float, float, float, float, bool]:
        """(xi, eta^2, alpha, delta, spacing, Morris viscosity) for the fluid pair kernels."""
        return (self.xi, self.eta2, self.alpha, self.delta, self.spacing, self.morris_viscosity)

    @property
    def nu_max(self) -> float:
        return float(np.max(self.materials.viscosity / self.materials.rho0))

    @property
    def c_max(self) -> float:
        return float(np.max(self.materials.sound_speed))
