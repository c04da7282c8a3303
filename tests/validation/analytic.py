"""Reference solutions and digitised data for the validation benchmarks.

Every formula and table is the one written in ``/work/shared/VALIDATION.md`` (section
numbers below); ``test_analytic.py`` checks the series against its worked values, and
``tests/unit/test_analytic_heat_rheology.py`` the heat-conduction, Stefan and
non-Newtonian channel solutions of section 6 and the rheology block.
"""

import math

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import erf, erfc, erfcx

# ---------------------------------------------------------------------------- section 3


def hydrostatic_pressure(rho0: float, g: float, depth) -> np.ndarray:
    """p = rho0 g d [Pa] at depth d [m] below the free surface (p_atm = 0)."""
    return rho0 * g * np.asarray(depth, dtype=float)


def tait_density(rho0: float, c0: float, gamma: float, p) -> np.ndarray:
    """Equilibrium density of the Tait EOS at pressure p [kg/m^3]:
    rho0 (1 + gamma p / (rho0 c0^2))^(1/gamma)."""
    return rho0 * (1.0 + gamma * np.asarray(p, dtype=float) / (rho0 * c0**2)) ** (1.0 / gamma)


# ---------------------------------------------------------------------------- section 4
# Morris, Fox & Zhu, JCP 136 (1997) 214; series as in VALIDATION.md section 4.

MORRIS = {"L": 1.0e-3, "nu": 1.0e-6, "rho": 1000.0, "F": 2.0e-4, "v0": 2.5e-5}


def poiseuille(y, t, L=1.0e-3, nu=1.0e-6, F=2.0e-4, terms=200) -> np.ndarray:
    """Start-up Poiseuille flow between walls at y = 0 and y = L, body force F [m/s^2]:

    v_x = F/(2 nu) y (L - y)
          - sum_{n>=0} 4 F L^2 / (nu pi^3 (2n+1)^3) sin(pi y (2n+1) / L)
                       exp(-(2n+1)^2 pi^2 nu t / L^2)
    """
    y = np.asarray(y, dtype=float)
    u = F / (2.0 * nu) * y * (L - y)
    for n in range(terms):
        m = 2 * n + 1
        u = u - (
            4.0
            * F
            * L**2
            / (nu * math.pi**3 * m**3)
            * np.sin(math.pi * y * m / L)
            * math.exp(-(m**2) * math.pi**2 * nu * t / L**2)
        )
    return u


def couette(y, t, L=1.0e-3, nu=1.0e-6, v0=2.5e-5, terms=400) -> np.ndarray:
    """Start-up Couette flow, upper plate (y = L) at v0 from t = 0:

    v_x = v0 y / L + sum_{n>=1} (2 v0 / (n pi)) (-1)^n sin(n pi y / L) exp(-nu n^2 pi^2 t / L^2)
    """
    y = np.asarray(y, dtype=float)
    u = v0 * y / L
    for n in range(1, terms + 1):
        u = u + (
            2.0
            * v0
            / (n * math.pi)
            * (-1) ** n
            * np.sin(n * math.pi * y / L)
            * math.exp(-nu * n**2 * math.pi**2 * t / L**2)
        )
    return u


# ---------------------------------------------------------------------------- section 5


def taylor_green_rate(nu: float, L: float = 1.0) -> float:
    """Kinetic-energy decay rate 16 pi^2 nu / L^2 [1/s]: E_k(t) = E_k(0) exp(-rate t)."""
    return 16.0 * math.pi**2 * nu / L**2


def taylor_green_velocity(x, y, t, U=1.0, nu=0.01, L=1.0) -> tuple[np.ndarray, np.ndarray]:
    """u = -U e^{bt} cos(2 pi x/L) sin(2 pi y/L), v = U e^{bt} sin(2 pi x/L) cos(2 pi y/L),
    b = -8 pi^2 nu / L^2."""
    b = -8.0 * math.pi**2 * nu / L**2
    k = 2.0 * math.pi / L
    e = U * math.exp(b * t)
    return -e * np.cos(k * x) * np.sin(k * y), e * np.sin(k * x) * np.cos(k * y)


def taylor_green_umax(t, U=1.0, nu=0.01, L=1.0) -> np.ndarray:
    """|u|_max(t) = U exp(-8 pi^2 nu t / L^2)."""
    return U * np.exp(-8.0 * math.pi**2 * nu * np.asarray(t, dtype=float) / L**2)


# ---------------------------------------------------------------------------- section 1a
# Martin & Moyce (1952), n^2 = 2, Figure 3, digitised in pypr/pysph
# pysph/examples/db_exp_data.py. Columns: T = t sqrt(2 g / a), Z = z / a.

MARTIN_MOYCE_1125 = np.array(
    [
        (0.849, 1.245),
        (1.212, 1.443),
        (1.602, 1.884),
        (2.283, 2.689),
        (2.950, 3.728),
        (3.598, 4.528),
        (3.905, 4.999),
        (4.592, 5.841),
        (4.961, 6.271),
        (5.316, 6.717),
    ]
)
MARTIN_MOYCE_225 = np.array(
    [
        (0.832, 1.217),
        (1.219, 1.474),
        (1.997, 2.292),
        (2.547, 2.995),
        (3.345, 4.134),
        (4.034, 4.944),
        (4.418, 5.881),
        (5.091, 6.980),
        (5.685, 7.945),
        (6.306, 8.966),
        (6.822, 9.986),
        (7.439, 10.963),
        (8.031, 11.977),
        (8.633, 13.005),
        (9.237, 13.970),
    ]
)


def martin_moyce(t_min: float = 0.0, t_max: float = math.inf) -> np.ndarray:
    """Both n^2 = 2 series (a = 1.125 in and 2.25 in), rows (T, Z), T in [t_min, t_max]."""
    data = np.concatenate([MARTIN_MOYCE_1125, MARTIN_MOYCE_225])
    data = data[np.argsort(data[:, 0])]
    keep = (data[:, 0] >= t_min) & (data[:, 0] <= t_max)
    return data[keep]


# ---------------------------------------------------------------------------- section 2
# SPHERIC Test 2 (Kleefsman et al. 2005), summary of the raw MARIN file.

SPHERIC2_PROBES = {
    # name: position (height gauges: x, y; pressure: x, y, z)
    "H1": (0.496, 0.5),
    "H2": (0.992, 0.5),
    "H3": (1.488, 0.5),
    "H4": (2.638, 0.5),
    "P1": (0.8245, 0.5, 0.021),
    "P3": (0.8245, 0.5, 0.101),
}
SPHERIC2_SUMMARY = {
    # name: (first arrival [s], maximum, time of maximum [s]); pressure [Pa], height [m]
    "P1": (0.393, 11.24e3, 0.415),
    "P3": (0.423, 6.56e3, 0.459),
    "H3": (0.194, 0.301, 2.27),
    "H2": (0.358, 0.341, 1.79),
    "H1": (0.918, 0.403, 1.61),
}
#: P1 10 ms-averaged maximum [Pa]
SPHERIC2_P1_MAX_10MS = 10.1e3
#: Heights of H2 and H4 at t = 0.5, 1 and 2 s [m] (issue 11's validation 5): each the mean
#: of the raw file's 21 samples within ``SPHERIC2_WINDOW`` of the time, from its second and
#: fourth height columns (H2 and H4 in either column order). VALIDATION.md's summary table
#: gives these H4 values (0.426, 0.279, 0.130 m) but labels them 1, 2 and 3 s; the file has
#: them at 0.5, 1 and 2 s (H4 reads 0.5467 m at t = 0, 0.4261 m at 0.5000 s, 0.2789 m at
#: 1.0000 s and 0.1295 m at 2.0000 s).
SPHERIC2_HEIGHTS = {
    "H2": {0.5: 0.0988, 1.0: 0.1791, 2.0: 0.2860},
    "H4": {0.5: 0.4271, 1.0: 0.2788, 2.0: 0.1296},
}
#: half-width of the averaging window of ``SPHERIC2_HEIGHTS`` [s]
SPHERIC2_WINDOW = 0.01


# ---------------------------------------------------------------------------- section 6
# Heat conduction and solidification (VALIDATION.md 6a-6c; Carslaw & Jaeger, Conduction
# of Heat in Solids, 2nd ed. 1959, ch. 2 and ch. 11).


def slabs_contact_temperature(x, t, T1, T2, k1, k2, rhoc1, rhoc2) -> np.ndarray:
    """Two semi-infinite media touching at x = 0 at t = 0 [K] (VALIDATION.md 6a): medium 1
    (x < 0) at T1, medium 2 (x > 0) at T2, conductivities k [W/m/K], rho c [J/m^3/K].

    e = sqrt(k rho c), alpha = k / (rho c), T_i = (e1 T1 + e2 T2) / (e1 + e2) (constant):
    x < 0: T = T_i + (T1 - T_i) erf(|x| / (2 sqrt(alpha1 t)))
    x > 0: T = T_i + (T2 - T_i) erf(x / (2 sqrt(alpha2 t))),       t > 0 [s], x [m].
    """
    if not t > 0.0:
        raise ValueError(f"t must be > 0, got {t}")
    x = np.asarray(x, dtype=float)
    e1, e2 = math.sqrt(k1 * rhoc1), math.sqrt(k2 * rhoc2)
    ti = (e1 * T1 + e2 * T2) / (e1 + e2)
    a1, a2 = k1 / rhoc1, k2 / rhoc2
    left = ti + (T1 - ti) * erf(np.abs(x) / (2.0 * math.sqrt(a1 * t)))
    right = ti + (T2 - ti) * erf(np.abs(x) / (2.0 * math.sqrt(a2 * t)))
    return np.where(x < 0.0, left, right)


def convective_wall_temperature(x, t, T_inf, T0, alpha, h, k) -> np.ndarray:
    """Semi-infinite body x >= 0 at T0 cooled (or heated) from t = 0 through its face by
    a heat-transfer coefficient h [W/m^2/K] to T_inf, -k dT/dx = h (T_inf - T) at x = 0
    (Carslaw & Jaeger 1959, sec. 2.7; Incropera's case 3):

    (T - T0) / (T_inf - T0) = erfc(u) - exp(h x / k + h^2 alpha t / k^2)
                              erfc(u + h sqrt(alpha t) / k),   u = x / (2 sqrt(alpha t))

    evaluated with the scaled complementary error function erfcx to stay finite."""
    from scipy.special import erfcx

    if not t > 0.0:
        raise ValueError(f"t must be > 0, got {t}")
    x = np.asarray(x, dtype=float)
    root = math.sqrt(alpha * t)
    u = x / (2.0 * root)
    b = h * root / k
    # exp(2 u b + b^2) erfc(u + b) = exp(-u^2) erfcx(u + b)
    return T0 + (T_inf - T0) * (erfc(u) - np.exp(-(u**2)) * erfcx(u + b))


def held_wall_temperature(x, t, Tw, T0, alpha) -> np.ndarray:
    """Semi-infinite body x >= 0 at T0 whose face x = 0 is held at Tw from t = 0 [K]:

    T = T0 + (Tw - T0) erfc(x / (2 sqrt(alpha t))),   alpha [m^2/s], t > 0 [s]

    (Carslaw & Jaeger 1959, ch. 2); the wall heat flux is
    k (Tw - T0) / sqrt(pi alpha t).
    """
    if not t > 0.0:
        raise ValueError(f"t must be > 0, got {t}")
    x = np.asarray(x, dtype=float)
    return T0 + (Tw - T0) * erfc(x / (2.0 * math.sqrt(alpha * t)))


def _bracket_root(f, lo: float, hi: float) -> float:
    """brentq of f on [lo, hi], hi doubled until f changes sign."""
    flo = f(lo)
    while np.sign(f(hi)) == np.sign(flo):
        hi *= 2.0
        if hi > 1e3:
            raise ValueError("no root bracketed below 1e3")
    return float(brentq(f, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=200))


def stefan_lambda(St: float) -> float:
    """Root lambda of lambda e^{lambda^2} erf(lambda) = St / sqrt(pi), St > 0
    (one-phase Stefan problem, VALIDATION.md 6b; small St: lambda ~ sqrt(St / 2))."""
    if not St > 0.0:
        raise ValueError(f"the Stefan number must be > 0, got {St}")
    target = St / math.sqrt(math.pi)
    return _bracket_root(lambda lam: lam * math.exp(lam * lam) * erf(lam) - target, 0.0, 1.0)


def stefan_front(t, St: float, alpha_l: float) -> np.ndarray:
    """Melting front s(t) = 2 lambda sqrt(alpha_l t) [m] of the one-phase Stefan problem
    (VALIDATION.md 6b), St = c_l (T_w - T_m) / L_f, alpha_l [m^2/s], t [s]."""
    return 2.0 * stefan_lambda(St) * np.sqrt(alpha_l * np.asarray(t, dtype=float))


def stefan_temperature(x, t, Tw, Tm, St: float, alpha_l: float) -> np.ndarray:
    """One-phase Stefan temperature [K]: wall x = 0 held at Tw > Tm, solid at Tm:

    T = Tw - (Tw - Tm) erf(x / (2 sqrt(alpha_l t))) / erf(lambda)   for 0 <= x < s(t),
    T = Tm beyond the front s(t) = 2 lambda sqrt(alpha_l t)           (VALIDATION.md 6b).
    """
    if not t > 0.0:
        raise ValueError(f"t must be > 0, got {t}")
    x = np.asarray(x, dtype=float)
    lam = stefan_lambda(St)
    eta = x / (2.0 * math.sqrt(alpha_l * t))
    return np.where(eta < lam, Tw - (Tw - Tm) * erf(eta) / math.erf(lam), Tm)


def neumann_lambda(k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti) -> float:
    """Root lambda of the two-phase Neumann problem (solidification from a wall at
    Tw < Tm into liquid at Ti >= Tm, equal densities rho; VALIDATION.md 6c):

    e^{-lambda^2} / erf(lambda)
      - (k_l / k_s) nu (Ti - Tm) / (Tm - Tw) e^{-nu^2 lambda^2} / erfc(nu lambda)
      = lambda sqrt(pi) / St_s,

    nu = sqrt(alpha_s / alpha_l), St_s = c_s (Tm - Tw) / L, alpha = k / (rho c).
    The left side falls monotonically from +inf, so the root is unique; e^{-y^2}/erfc(y)
    is evaluated as 1 / erfcx(y) to stay finite for large nu lambda.
    """
    if not Tw < Tm <= Ti:
        raise ValueError(f"need Tw < Tm <= Ti, got {Tw}, {Tm}, {Ti}")
    nu = math.sqrt((k_s / (rho * c_s)) / (k_l / (rho * c_l)))
    st = c_s * (Tm - Tw) / L
    b = (k_l / k_s) * nu * (Ti - Tm) / (Tm - Tw)

    def f(lam):
        return math.exp(-lam * lam) / erf(lam) - b / erfcx(nu * lam) - lam * math.sqrt(math.pi) / st

    return _bracket_root(f, 1e-12, 1.0)


def neumann_front(t, k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti) -> np.ndarray:
    """Solidification front s(t) = 2 lambda sqrt(alpha_s t) [m] (VALIDATION.md 6c)."""
    lam = neumann_lambda(k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti)
    return 2.0 * lam * np.sqrt(k_s / (rho * c_s) * np.asarray(t, dtype=float))


def neumann_temperature(x, t, k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti) -> np.ndarray:
    """Two-phase Neumann temperature [K] (VALIDATION.md 6c), front s = 2 lambda sqrt(alpha_s t):

    solid  (x < s): T = Tw + (Tm - Tw) erf(x / (2 sqrt(alpha_s t))) / erf(lambda)
    liquid (x > s): T = Ti - (Ti - Tm) erfc(x / (2 sqrt(alpha_l t))) / erfc(nu lambda)
    """
    if not t > 0.0:
        raise ValueError(f"t must be > 0, got {t}")
    x = np.asarray(x, dtype=float)
    lam = neumann_lambda(k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti)
    a_s, a_l = k_s / (rho * c_s), k_l / (rho * c_l)
    nu = math.sqrt(a_s / a_l)
    eta_s = x / (2.0 * math.sqrt(a_s * t))
    solid = Tw + (Tm - Tw) * erf(eta_s) / math.erf(lam)
    liquid = Ti - (Ti - Tm) * erfc(x / (2.0 * math.sqrt(a_l * t))) / math.erfc(nu * lam)
    return np.where(eta_s < lam, solid, liquid)


# ---------------------------------------------------------------------------- rheology
# Steady plane-channel flows of generalised Newtonian fluids (Bird, Armstrong & Hassager,
# Dynamics of Polymeric Liquids vol. 1, 2nd ed. 1987, ch. 4; Bird, Stewart & Lightfoot,
# Transport Phenomena, 2nd ed. 2002, section 8.3). Walls at y = 0 and y = 2H,
# as the poiseuille series above with L = 2H; centre line yc = H; G [Pa/m = N/m^3] is
# the driving force per volume (rho F, or -dp/dx); the stress is tau = -G (y - yc).


def power_law_channel_velocity(y, H, G, K, n) -> np.ndarray:
    """Steady power-law fluid (mu = K gdot^(n-1)) between walls y = 0 and y = 2H [m/s]:

    u(y) = n / (n + 1) (G / K)^(1/n) [H^((n+1)/n) - |y - H|^((n+1)/n)],

    from K |du/dy|^n = G |y - H|; n = 1 is Newtonian Poiseuille G / (2K) y (2H - y).
    """
    y = np.asarray(y, dtype=float)
    p = (n + 1.0) / n
    return n / (n + 1.0) * (G / K) ** (1.0 / n) * (H**p - np.abs(y - H) ** p)


def bingham_channel_velocity(y, H, G, mu_p, tau_y) -> np.ndarray:
    """Steady ideal Bingham fluid (|tau| = tau_y + mu_p gdot where it flows) between walls
    y = 0 and y = 2H [m/s]. Plug half-width y0 = tau_y / G; outside the plug

    u(y) = G / (2 mu_p) [(H - y0)^2 - (|y - H| - y0)^2],

    inside (|y - H| <= y0) the plug velocity G (H - y0)^2 / (2 mu_p); no flow when
    y0 >= H. tau_y = 0 is Newtonian Poiseuille.
    """
    y = np.asarray(y, dtype=float)
    y0 = tau_y / G
    if y0 >= H:
        return np.zeros_like(y)
    s = np.maximum(np.abs(y - H) - y0, 0.0)
    return G / (2.0 * mu_p) * ((H - y0) ** 2 - s**2)


def arrhenius_couette_velocity(y, L, V, T1, T2, mu_ref, T_ref, T_act) -> np.ndarray:
    """Steady Couette flow, wall y = 0 at rest, wall y = L at V [m/s], with viscosity
    mu(T) = mu_ref exp(T_act (1/T - 1/T_ref)) and T linear from T1 (y = 0) to T2 (y = L) [K]:

    u(y) = V int_0^y dy' / mu(T(y')) / int_0^L dy' / mu(T(y')),

    since the shear stress mu du/dy is uniform across the gap (no pressure gradient;
    viscous heating neglected). Integrals by scipy.integrate.quad; mu_ref cancels.
    T_act = 0 gives the linear profile V y / L.
    """

    def fluidity(s):
        temp = T1 + (T2 - T1) * s / L
        return math.exp(-T_act * (1.0 / temp - 1.0 / T_ref)) / mu_ref

    y = np.asarray(y, dtype=float)
    total = quad(fluidity, 0.0, L, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    flat = [quad(fluidity, 0.0, yy, epsabs=0.0, epsrel=1e-13, limit=200)[0] for yy in y.ravel()]
    return V * np.asarray(flat).reshape(y.shape) / total
