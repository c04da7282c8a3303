"""Reference solutions and digitised data for the validation benchmarks.

Every formula and table is the one written in ``/work/shared/VALIDATION.md`` (section
numbers below); ``test_analytic.py`` checks the series against its worked values.
"""

import math

import numpy as np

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
#: H4: initial height, and heights at t = 1, 2, 3 s [m]
SPHERIC2_H4 = {0.0: 0.548, 1.0: 0.426, 2.0: 0.279, 3.0: 0.130}
