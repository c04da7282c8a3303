"""Time integration kernels and the adaptive time step.

Two schemes, each with one rate evaluation per step (``numerics.integrator``):

``symplectic`` (kick-drift-kick leapfrog, velocity Verlet; e.g. Monaghan 2005 sec. 6):
    v^(n+1/2)   = v^n + dt/2 a^n          rho^(n+1/2) = rho^n + dt/2 (drho/dt)^n
    x^(n+1)     = x^n + dt v^(n+1/2)      rho*        = rho^n + dt (drho/dt)^n  (for the EOS)
    a^(n+1), (drho/dt)^(n+1) from (x^(n+1), v^(n+1/2), rho*)
    v^(n+1)     = v^(n+1/2) + dt/2 a^(n+1)
    rho^(n+1)   = rho^(n+1/2) + dt/2 (drho/dt)^(n+1)

``predictor_corrector`` (the default; Monaghan 1989, midpoint form; rates of the last
midpoint reused as the predictor's):
    y* = y^n + dt/2 f^n,  f* = f(y*),  y^(n+1/2) = y^n + dt/2 f*,  y^(n+1) = 2 y^(n+1/2) - y^n

Seen in the 2D hydrostatic tank with wall-force walls: the leapfrog, whose equation of
state sees the Euler-predicted rho*, grows a near-wall oscillation at cfl = 0.25 that
is gone at cfl = 0.1; the predictor-corrector is stable at 0.25, hence the default.

The time step is cfl times the smallest step limit of the physics modules
(physics/module.py; the fluid's in physics/timestep.py).

Each stage of a step is one parallel loop per particle set, in place: a loop's launch
on 2 threads costs about as much as the loop itself for 20k particles, and with the
kicks, drifts, copies and extrapolations as separate loops (nine per set in the
midpoint scheme) the integration phase of benchmark case a took 196 us per step on 2
threads, more than its 153 us on one (90 and 131 us fused, with the step's other
per-particle loops made parallel: solver/simulation.py). Every kernel evaluates the
scheme's expressions in the order of the equations above, so the fused forms give the
same bits as the stage-by-stage ones (tests/unit/test_integrator.py).
"""

from numba import njit, prange


@njit(parallel=True, cache=True)
def kick_velocity(v, acc, half_dt):
    """v += half_dt a (in place)."""
    n, dim = v.shape
    for i in prange(n):
        for d in range(dim):
            v[i, d] += half_dt * acc[i, d]


@njit(parallel=True, cache=True)
def kick_drift(x, v, acc, half_dt, dt):
    """Leapfrog's first half: v += half_dt a, then x += dt v (in place)."""
    n, dim = v.shape
    for i in prange(n):
        for d in range(dim):
            vi = v[i, d] + half_dt * acc[i, d]
            v[i, d] = vi
            x[i, d] += dt * vi


@njit(parallel=True, cache=True)
def predict_midpoint(x, v, acc, v0, half_dt):
    """Predictor of the midpoint scheme: v += half_dt a and x += half_dt v0 (in place;
    ``v0`` is the velocity at the start of the step)."""
    n, dim = v.shape
    for i in prange(n):
        for d in range(dim):
            v[i, d] += half_dt * acc[i, d]
            x[i, d] += half_dt * v0[i, d]


@njit(parallel=True, cache=True)
def correct_midpoint(x, v, acc, x0, v0, half_dt):
    """Corrector of the midpoint scheme from the start values ``x0``, ``v0`` and the
    midpoint acceleration: v_h = v0 + half_dt a, x_h = x0 + half_dt v_h, then
    x = 2 x_h - x0 and v = 2 v_h - v0 (in place)."""
    n, dim = v.shape
    for i in prange(n):
        for d in range(dim):
            vh = v0[i, d] + half_dt * acc[i, d]
            xh = x0[i, d] + half_dt * vh
            x[i, d] = 2.0 * xh - x0[i, d]
            v[i, d] = 2.0 * vh - v0[i, d]


@njit(parallel=True, cache=True)
def kick_density(rho, drho, half_dt):
    """rho += half_dt drho (in place)."""
    for i in prange(rho.shape[0]):
        rho[i] += half_dt * drho[i]


@njit(parallel=True, cache=True)
def kick_from(y, y_half, rate, half_dt):
    """y = y_half + half_dt rate: leapfrog's second half of an integrated field."""
    for i in prange(y.shape[0]):
        y[i] = y_half[i] + half_dt * rate[i]


@njit(parallel=True, cache=True)
def correct_midpoint_field(y, y0, rate, half_dt):
    """Corrector of an integrated field: y = 2 (y0 + half_dt rate) - y0 (in place)."""
    for i in prange(y.shape[0]):
        yh = y0[i] + half_dt * rate[i]
        y[i] = 2.0 * yh - y0[i]


@njit(parallel=True, cache=True)
def half_and_predict(rho, drho, dt, rho_half):
    """rho_half = rho + dt/2 drho and, in place, rho = rho + dt drho (the EOS input)."""
    for i in prange(rho.shape[0]):
        r = rho[i]
        rho_half[i] = r + 0.5 * dt * drho[i]
        rho[i] = r + dt * drho[i]
