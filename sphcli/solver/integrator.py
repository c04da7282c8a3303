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
def kick_density(rho, drho, half_dt):
    """rho += half_dt drho (in place)."""
    for i in prange(rho.shape[0]):
        rho[i] += half_dt * drho[i]


@njit(parallel=True, cache=True)
def drift(x, v, dt):
    """x += dt v (in place)."""
    n, dim = x.shape
    for i in prange(n):
        for d in range(dim):
            x[i, d] += dt * v[i, d]


@njit(parallel=True, cache=True)
def half_and_predict(rho, drho, dt, rho_half):
    """rho_half = rho + dt/2 drho and, in place, rho = rho + dt drho (the EOS input)."""
    for i in prange(rho.shape[0]):
        r = rho[i]
        rho_half[i] = r + 0.5 * dt * drho[i]
        rho[i] = r + dt * drho[i]


@njit(parallel=True, cache=True)
def extrapolate(y, y0):
    """y = 2 y - y0, the last stage of the midpoint predictor-corrector (in place)."""
    flat = y.reshape(-1)
    flat0 = y0.reshape(-1)
    for i in prange(flat.shape[0]):
        flat[i] = 2.0 * flat[i] - flat0[i]
