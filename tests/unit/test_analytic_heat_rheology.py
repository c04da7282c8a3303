"""Reference solutions of tests/validation/analytic.py for heat conduction, Stefan and
Neumann problems and non-Newtonian channel flows: worked values of VALIDATION.md
section 6, the equations they solve (by finite differences), and their known limits."""

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.special import exp1

from sphcli.physics import rheology as R

_PATH = Path(__file__).resolve().parents[1] / "validation" / "analytic.py"
_SPEC = importlib.util.spec_from_file_location("_validation_analytic", _PATH)
A = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(A)

X5 = np.array([-0.1, -0.05, 0.0, 0.05, 0.1])

# ice / water of VALIDATION.md 6c: k_s, k_l, c_s, c_l, rho, L, Tw, Tm, Ti
ICE = (2.22, 0.56, 2050.0, 4217.0, 917.0, 333.4e3, -10.0, 0.0, 5.0)


def _dx(f, x, eps):
    return (f(x + eps) - f(x - eps)) / (2.0 * eps)


def _kernel_mu(spec, gdot):
    """rheology.law_viscosity of one material at each shear rate (T unused)."""
    t = R.build_viscosity_table([spec])
    args = (t.params, 0, t.table_x, t.table_y, t.table_offsets)
    return np.array([R.law_viscosity(int(t.law[0]), *args, g, 0.0) for g in gdot])


# --- 6a: slabs in contact, held wall ------------------------------------------------


def test_slabs_worked_values():
    # equal properties, alpha = 1, t = 1, T1 = 0, T2 = 1
    got = A.slabs_contact_temperature(X5, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    np.testing.assert_allclose(got, [0.47181, 0.48590, 0.5, 0.51410, 0.52819], atol=1e-5)
    # k2 / k1 = 10, rho c = 1 in both, t = 0.01
    got = A.slabs_contact_temperature(X5, 0.01, 0.0, 1.0, 1.0, 10.0, 1.0, 1.0)
    np.testing.assert_allclose(got, [0.36430, 0.54981, 0.75975, 0.78113, 0.80226], atol=1e-5)


def test_slabs_solve_the_problem():
    T1, T2, k1, k2, c1, c2 = 300.0, 400.0, 2.0, 15.0, 3e6, 1e6

    def temp(x, t):
        return A.slabs_contact_temperature(x, t, T1, T2, k1, k2, c1, c2)

    ti = temp(0.0, 5.0)
    assert temp(0.0, 50.0) == pytest.approx(ti, rel=1e-15)  # interface T constant
    # heat equation on each side
    t, dt, dx = 5.0, 1e-3, 1e-5
    for x, alpha in ((-2e-3, k1 / c1), (3e-3, k2 / c2)):
        dtdt = (temp(x, t + dt) - temp(x, t - dt)) / (2 * dt)
        d2 = (temp(x + dx, t) - 2 * temp(x, t) + temp(x - dx, t)) / dx**2
        assert dtdt == pytest.approx(alpha * d2, rel=1e-4)
    # flux continuity k1 dT/dx(0-) = k2 dT/dx(0+)
    h = 1e-8
    left = k1 * (temp(0.0, t) - temp(-h, t)) / h
    right = k2 * (temp(h, t) - temp(0.0, t)) / h
    assert left == pytest.approx(right, rel=1e-5)
    # far field keeps the initial temperatures
    assert temp(-1.0, t) == pytest.approx(T1) and temp(1.0, t) == pytest.approx(T2)
    with pytest.raises(ValueError):
        temp(0.0, 0.0)


def test_held_wall():
    x = np.linspace(0.0, 0.1, 11)  # 5.5 diffusion lengths at the far end
    Tw, T0, alpha, t = 350.0, 290.0, 1.4e-7, 600.0
    got = A.held_wall_temperature(x, t, Tw, T0, alpha)
    assert got[0] == Tw and got[-1] == pytest.approx(T0, abs=1e-9)
    assert np.all(np.diff(got) < 0)
    # the contact solution with a medium 1 of huge effusivity holds the face at T1
    slab = A.slabs_contact_temperature(x, t, Tw, T0, 1e20, 0.6, 1.0, 0.6 / alpha)
    np.testing.assert_allclose(got, slab, rtol=0, atol=1e-4)
    # heat equation
    xm, dt, dx = 2e-3, 1.0, 1e-5

    def temp(xx, tt):
        return A.held_wall_temperature(xx, tt, Tw, T0, alpha)

    dtdt = (temp(xm, t + dt) - temp(xm, t - dt)) / (2 * dt)
    d2 = (temp(xm + dx, t) - 2 * temp(xm, t) + temp(xm - dx, t)) / dx**2
    assert dtdt == pytest.approx(alpha * d2, rel=1e-4)


# --- 6b: one-phase Stefan -------------------------------------------------------------


@pytest.mark.parametrize(
    ("st", "lam"), [(0.01, 0.070593), (0.1, 0.220016), (0.5, 0.464786), (1.0, 0.620063)]
)
def test_stefan_lambda_table(st, lam):
    got = A.stefan_lambda(st)
    assert abs(got - lam) < 1e-6
    assert got * math.exp(got**2) * math.erf(got) == pytest.approx(st / math.sqrt(math.pi))


def test_stefan_small_st_and_errors():
    assert A.stefan_lambda(1e-6) == pytest.approx(math.sqrt(0.5e-6), rel=1e-6)
    assert A.stefan_lambda(50.0) > 1.0  # the bracket widens
    with pytest.raises(ValueError, match="Stefan number"):
        A.stefan_lambda(0.0)


def test_stefan_water_example():
    k, rho, c, lf, dT = 0.56, 1000.0, 4217.0, 333.4e3, 10.0
    alpha, st = k / (rho * c), c * dT / lf
    assert alpha == pytest.approx(1.328e-7, rel=1e-3) and st == pytest.approx(0.12648, rel=1e-4)
    assert A.stefan_lambda(st) == pytest.approx(0.24642, abs=1e-5)
    s = A.stefan_front(np.array([3600.0, 36000.0]), st, alpha)
    np.testing.assert_allclose(s, [10.8e-3, 34.1e-3], atol=0.05e-3)
    # profile: wall, front, beyond, and the Stefan condition -k dT/dx = rho L ds/dt
    Tw, Tm, t = 10.0, 0.0, 3600.0

    def temp(x):
        return A.stefan_temperature(x, t, Tw, Tm, st, alpha)

    sf = float(A.stefan_front(t, st, alpha))
    assert temp(0.0) == Tw and temp(sf * (1 - 1e-12)) == pytest.approx(Tm, abs=1e-9)
    assert temp(2 * sf) == Tm
    flux = -k * (temp(sf * (1 - 1e-9)) - temp(sf * (1 - 1e-9) - 1e-7)) / 1e-7
    speed = A.stefan_lambda(st) * math.sqrt(alpha / t)
    assert flux == pytest.approx(rho * lf * speed, rel=1e-4)


# --- 6c: two-phase Neumann --------------------------------------------------------------


def test_neumann_ice_water():
    k_s, k_l, c_s, c_l, rho, lf, Tw, Tm, Ti = ICE
    assert k_s / (rho * c_s) == pytest.approx(1.1809e-6, rel=1e-4)
    assert k_l / (rho * c_l) == pytest.approx(1.4482e-7, rel=1e-4)
    assert c_s * (Tm - Tw) / lf == pytest.approx(0.06149, rel=1e-3)
    assert A.neumann_lambda(*ICE) == pytest.approx(0.164165, abs=1e-6)
    assert float(A.neumann_front(3600.0, *ICE)) == pytest.approx(21.4e-3, abs=0.05e-3)
    # one-phase limit: liquid at Tm, the one-phase Stefan root at St_s
    one = ICE[:-1] + (Tm,)
    assert A.neumann_lambda(*one) == pytest.approx(0.173584, abs=1e-6)
    assert A.neumann_lambda(*one) == pytest.approx(A.stefan_lambda(c_s * (Tm - Tw) / lf), 1e-12)
    with pytest.raises(ValueError):
        A.neumann_lambda(*ICE[:-1], -1.0)


def test_neumann_profile_solves_the_problem():
    k_s, k_l, c_s, c_l, rho, lf, Tw, Tm, Ti = ICE
    t = 3600.0

    def temp(x, tt=t):
        return A.neumann_temperature(x, tt, *ICE)

    s = float(A.neumann_front(t, *ICE))
    assert temp(0.0) == pytest.approx(Tw) and temp(1.0) == pytest.approx(Ti)
    assert temp(s * (1 - 1e-12)) == pytest.approx(Tm, abs=1e-9)
    assert temp(s * (1 + 1e-12)) == pytest.approx(Tm, abs=1e-9)
    # Stefan condition k_s dTs/dx - k_l dTl/dx = rho L ds/dt
    h = 1e-7
    gs = (temp(s - 1e-12) - temp(s - h)) / h
    gl = (temp(s + h) - temp(s + 1e-12)) / h
    lam = A.neumann_lambda(*ICE)
    speed = lam * math.sqrt(k_s / (rho * c_s) / t)
    assert k_s * gs - k_l * gl == pytest.approx(rho * lf * speed, rel=1e-4)
    # heat equation in each phase
    dt, dx = 1.0, 1e-5
    for x, alpha in ((0.5 * s, k_s / (rho * c_s)), (2.0 * s, k_l / (rho * c_l))):
        dtdt = (temp(x, t + dt) - temp(x, t - dt)) / (2 * dt)
        d2 = (temp(x + dx) - 2 * temp(x) + temp(x - dx)) / dx**2
        assert dtdt == pytest.approx(alpha * d2, rel=2e-3)


# --- channel flows --------------------------------------------------------------------

H, G = 0.5e-3, 200.0  # half-width [m], body force per volume [N/m^3]
Y = np.linspace(0.0, 2 * H, 41)


def test_power_law_n1_is_poiseuille():
    K, rho = 1e-3, 1000.0
    got = A.power_law_channel_velocity(Y, H, G, K, 1.0)
    ref = A.poiseuille(Y, math.inf, L=2 * H, nu=K / rho, F=G / rho)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("n", [0.4, 0.7, 1.6])
def test_power_law_channel_stress_balance(n):
    K = 0.3
    u = A.power_law_channel_velocity(Y, H, G, K, n)
    assert abs(u[0]) < 1e-15 and abs(u[-1]) < 1e-15 and np.argmax(u) == 20
    umax = n / (n + 1) * (G / K) ** (1 / n) * H ** ((n + 1) / n)
    assert u[20] == pytest.approx(umax, rel=1e-14)
    # mu(gdot) gdot = G |y - H|, with mu from the rheology kernel
    ys = np.array([0.1, 0.3, 0.45, 0.55, 0.8, 0.95]) * 2 * H
    gdot = np.abs(_dx(lambda yy: A.power_law_channel_velocity(yy, H, G, K, n), ys, 1e-9))
    mu = _kernel_mu({"law": "power_law", "consistency": K, "index": n}, gdot)
    np.testing.assert_allclose(mu * gdot, G * np.abs(ys - H), rtol=1e-5)


def test_bingham_without_yield_is_poiseuille():
    mu = 0.05
    got = A.bingham_channel_velocity(Y, H, G, mu, 0.0)
    np.testing.assert_allclose(got, A.power_law_channel_velocity(Y, H, G, mu, 1.0), rtol=1e-13)


def test_bingham_channel():
    mu_p, tau_y = 0.05, 0.04  # y0 = 2e-4 = 0.4 H
    y0 = tau_y / G
    u = A.bingham_channel_velocity(Y, H, G, mu_p, tau_y)
    plug = np.abs(Y - H) <= y0
    assert np.all(u[plug] == pytest.approx(G * (H - y0) ** 2 / (2 * mu_p), rel=1e-14))
    assert abs(u[0]) < 1e-15 and abs(u[-1]) < 1e-15 and np.all(u >= 0)
    # sheared zone: tau_y + mu_p gdot = G |y - H|; the Papanastasiou kernel with a large m
    # gives the same stress there
    ys = np.array([0.02, 0.1, 0.25, 0.75, 0.9]) * 2 * H
    gdot = np.abs(_dx(lambda yy: A.bingham_channel_velocity(yy, H, G, mu_p, tau_y), ys, 1e-9))
    np.testing.assert_allclose(tau_y + mu_p * gdot, G * np.abs(ys - H), rtol=1e-6)
    spec = {"law": "bingham", "plastic_viscosity": mu_p, "yield_stress": tau_y}
    mu = _kernel_mu(dict(spec, regularisation=1e3), gdot)
    np.testing.assert_allclose(mu * gdot, G * np.abs(ys - H), rtol=1e-6)
    # yield stress beyond the wall stress G H: no flow
    assert np.all(A.bingham_channel_velocity(Y, H, G, mu_p, 1.01 * G * H) == 0.0)


# --- Couette with an Arrhenius viscosity ------------------------------------------------

CL, CV = 1e-3, 0.02


def test_arrhenius_couette_without_activation_is_linear():
    y = np.linspace(0.0, CL, 11)
    got = A.arrhenius_couette_velocity(y, CL, CV, 300.0, 360.0, 1e-3, 300.0, 0.0)
    np.testing.assert_allclose(got, CV * y / CL, rtol=1e-12, atol=1e-16)
    # uniform temperature: linear too, whatever the activation
    same = A.arrhenius_couette_velocity(y, CL, CV, 330.0, 330.0, 1e-3, 300.0, 2000.0)
    np.testing.assert_allclose(same, CV * y / CL, rtol=1e-12, atol=1e-16)


def test_arrhenius_couette_closed_form_and_stress():
    T1, T2, Ta = 300.0, 360.0, 2500.0
    y = np.linspace(0.0, CL, 21)
    got = A.arrhenius_couette_velocity(y, CL, CV, T1, T2, 1e-3, 300.0, Ta)

    # int e^{-a/T} dT = T e^{-a/T} - a E1(a/T), T linear in y
    def prim(temp):
        return temp * np.exp(-Ta / temp) - Ta * exp1(Ta / temp)

    temp = T1 + (T2 - T1) * y / CL
    ref = CV * (prim(temp) - prim(T1)) / (prim(T2) - prim(T1))
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-15)
    assert got[0] == 0.0 and got[-1] == pytest.approx(CV, rel=1e-13)
    # the hot (less viscous) side shears more; the stress mu du/dy is uniform
    ym = np.linspace(0.1, 0.9, 5) * CL

    def vel(yy):
        return A.arrhenius_couette_velocity(yy, CL, CV, T1, T2, 1e-3, 300.0, Ta)

    mu = 1e-3 * np.exp(Ta * (1.0 / (T1 + (T2 - T1) * ym / CL) - 1.0 / 300.0))
    stress = mu * _dx(vel, ym, 1e-8)
    np.testing.assert_allclose(stress, stress[0], rtol=1e-6)
